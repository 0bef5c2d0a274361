//! The PNG plots of the run: S and T against the NP bound and the weights of the nominal loop,
//! and the grid's uncertainty bounds and RS and RP bounds.

use crate::dk_report::WrittenMu;
use crate::variant::Variant;
use anyhow::Result;
use nalgebra::{Complex, DMatrix, SymmetricEigen};
use robust_design::coarse::{dk_grid, loop_maps, MuPoint, Weights};
use robust_design::norm::{freq_response, log_grid, sigma_max, NormError};
use robust_design::plots::magnitude_plot;
use robust_design::ss::StateSpace;
use std::path::Path;

/// Singular values of a complex matrix from the eigenvalues of M^H M, descending.
fn singular_values(m: &DMatrix<Complex<f64>>) -> Vec<f64> {
    let mut s: Vec<f64> = SymmetricEigen::new(m.adjoint() * m)
        .eigenvalues
        .iter()
        .map(|v| v.max(0.0).sqrt())
        .collect();
    s.sort_by(|a, b| b.total_cmp(a));
    s
}

/// S and T singular values against the NP bound, and the weights (thesis Fig. 5-13 style).
pub fn draw_loop_plots(
    dir: &Path,
    variant: Variant,
    g: &StateSpace,
    k: &StateSpace,
    w: &Weights,
) -> Result<()> {
    let freqs = log_grid(-2.0, 4.0, 600);
    let (s, t) = loop_maps(g, k);
    let mut curves: Vec<(String, Vec<(f64, f64)>)> = vec![
        ("sigma_max(S)".into(), vec![]),
        ("sigma_min(S)".into(), vec![]),
        ("sigma_max(T)".into(), vec![]),
        ("sigma_min(T)".into(), vec![]),
        ("1 / |W_e W_r| (NP bound on S)".into(), vec![]),
    ];
    for &f in &freqs {
        let ss = singular_values(&freq_response(&s, f)?);
        let ts = singular_values(&freq_response(&t, f)?);
        curves[0].1.push((f, ss[0]));
        curves[1].1.push((f, ss[ss.len() - 1]));
        curves[2].1.push((f, ts[0]));
        curves[3].1.push((f, ts[ts.len() - 1]));
        curves[4].1.push((f, 1.0 / (w.we.eval(f).norm() * w.wr)));
    }
    magnitude_plot(
        &variant.plot(dir, "sensitivity.png"),
        &format!("{} design, nominal loop: S and T", variant.name()),
        &curves,
    )?;
    let weights: Vec<(String, Vec<(f64, f64)>)> = [
        (format!("|W_e| {}", variant.we_equation()), &w.we),
        ("|W_d| (5-60)".into(), &w.wd),
        ("|W_y| (5-62 or its inverse)".into(), &w.wy),
    ]
    .iter()
    .map(|(name, tf)| {
        (
            name.clone(),
            freqs.iter().map(|&f| (f, tf.eval(f).norm())).collect(),
        )
    })
    .chain(std::iter::once((
        "W_r (5-61)".to_string(),
        freqs.iter().map(|&f| (f, w.wr)).collect(),
    )))
    .collect();
    magnitude_plot(
        &variant.plot(dir, "weights.png"),
        &format!("{} design: weights", variant.name()),
        &weights,
    )?;
    Ok(())
}

/// What the grid's plots draw, on the grid's frequencies `freqs`.
pub struct GridCurves<'a> {
    pub freqs: &'a [f64],
    /// T of the nominal loop.
    pub t: &'a StateSpace,
    /// The uncertainty bound over the full grid and over the inner area, and |W_Delta|.
    pub l_full: &'a [f64],
    pub l_inner: &'a [f64],
    pub wdel: &'a [f64],
    /// RS and RP with the full-site and with the inner-area bound.
    pub mu_full: &'a [MuPoint],
    pub mu_inner: &'a [MuPoint],
}

/// The uncertainty bounds against W_Delta and 1 / sigma_max(T), and the RS and RP bounds
/// (Fig. 5-16 style; with the robust design, also the DK objective for the written controller).
pub fn draw_grid_plots(
    dir: &Path,
    variant: Variant,
    c: &GridCurves,
    written_mu: Option<&WrittenMu>,
) -> Result<()> {
    let freqs = c.freqs;
    let inv_t: Vec<(f64, f64)> = freqs
        .iter()
        .map(|&f| Ok((f, 1.0 / sigma_max(c.t, f)?)))
        .collect::<Result<_, NormError>>()?;
    let curve = |l: &[f64]| {
        freqs
            .iter()
            .copied()
            .zip(l.iter().copied())
            .collect::<Vec<_>>()
    };
    magnitude_plot(
        &variant.plot(dir, "uncertainty.png"),
        "output-multiplicative uncertainty (5-42)-(5-44) and W_Delta (5-45)",
        &[
            ("bound, full 9 m x 6 m grid".into(), curve(c.l_full)),
            ("bound, inner |x|<=3.5, |y|<=2".into(), curve(c.l_inner)),
            ("|W_Delta| (5-45)".into(), curve(c.wdel)),
            ("1 / sigma_max(T)".into(), inv_t),
        ],
    )?;
    // RS falls to 1e-10 at 1e4 rad/s; values below 1e-2 are left out so that the
    // axis shows the region around 1 that decides RS and RP.
    let rs_rp = |pts: &[MuPoint], rp: bool| -> Vec<(f64, f64)> {
        pts.iter()
            .map(|p| (p.frequency, if rp { p.rp } else { p.rs }))
            .filter(|&(_, v)| v >= 1e-2)
            .collect()
    };
    let mut curves = vec![
        ("RS, inner-area bound".into(), rs_rp(c.mu_inner, false)),
        ("RP, inner-area bound".into(), rs_rp(c.mu_inner, true)),
        ("RS, full-site bound".into(), rs_rp(c.mu_full, false)),
        ("RP, full-site bound".into(), rs_rp(c.mu_full, true)),
        ("1".into(), freqs.iter().map(|&f| (f, 1.0)).collect()),
    ];
    if let Some(w) = written_mu {
        curves.push((
            "RP of (5-52), W_Delta (5-45), [d; r] -> z (the DK objective)".into(),
            dk_grid().into_iter().zip(w.mu.iter().copied()).collect(),
        ));
    }
    magnitude_plot(
        &variant.plot(dir, "mu.png"),
        "mu upper bounds: RS (N11), RP (N, full Delta_P); < 1e-2 not drawn",
        &curves,
    )?;
    Ok(())
}
