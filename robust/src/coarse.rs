//! The coarse stage's design problem (thesis section 5-4, SPEC section 5): the generalized plant
//! (5-21) with the thesis's weights plus an input weight, the uncertain plant (5-52) that adds
//! the output-multiplicative uncertainty channel (for DK-iteration, `dk.rs`), the uncertainty
//! bound over the site (5-42)-(5-44), and the nominal and robust analysis of a controller.
//!
//! Signals: d (2, wind force), r (2, reference), u (4, drum torques); z1 = W_y G u,
//! z2 = W_e e, z3 = w_u u, measured e = W_r r - G_d W_d d - G u (5-21); in (5-52) also
//! u_Delta (2, entering at the plant output) and y_Delta = W_Delta G u (2). The controller is
//! `u = K e` (positive feedback on e, the sign convention of `hinf.rs`), i.e. it sees the
//! tracking error, as the controller FMU does.

use crate::dk::DkOptions;
use crate::hinf::HinfOptions;
use crate::norm::{freq_response, hinf_norm, NormError};
use crate::ss::{GeneralizedPlant, ModelError, StateSpace};
use crate::weights::{series, Tf};
use fmu_coarse::linearize::LinearModel;
use nalgebra::{Complex, DMatrix};

/// The weights of the design.
#[derive(Debug, Clone)]
pub struct Weights {
    /// Performance weight on the error, W_e.
    pub we: Tf,
    /// Disturbance (wind force) weight, W_d.
    pub wd: Tf,
    /// Reference weight, W_r (constant).
    pub wr: f64,
    /// Output weight on G u, W_y.
    pub wy: Tf,
    /// Input weight per N m (needed for D12 to have full column rank, SPEC 5).
    pub wu: f64,
}

impl Weights {
    /// The thesis's weights as printed: W_e (5-59), W_d (5-60), W_r (5-61), W_y (5-62), and the
    /// input weight `wu`.
    pub fn thesis_printed(wu: f64) -> Self {
        Self {
            we: Tf::first_order_power(1.0 / 0.3f64.sqrt(), 5.0, 1.0, 5.0 * 0.01f64.sqrt(), 2),
            wd: Tf::first_order_power(1.0 / 0.02, 20.0, 1.0, 20.0 * 100.0, 1),
            wr: 0.1,
            wy: Tf::first_order_power(1.0 / 0.2f64.sqrt(), 5.0, 1.0, 5.0 * 0.01f64.sqrt(), 2),
            wu,
        }
    }

    /// SPEC section 5's working choice: (5-62) inverted (0.01 at low, 0.2 at high frequency;
    /// as printed it forces gamma > 1 for any tracking controller), input weight 1e-4 / N m.
    pub fn spec() -> Self {
        let mut w = Self::thesis_printed(1e-4);
        w.wy = w.wy.inverse();
        w
    }

    /// The robust design's weights (thesis section 5-4-10): [`Weights::spec`] with the relaxed
    /// performance weight (5-67), `W_e = (s/0.5 + 5) / (s + 5 * 0.08)` (12.5 at low, 2 at high
    /// frequency: a tracking error of 0.08 admitted instead of the 0.01 of (5-59)), the change
    /// the thesis found to lower mu most.
    pub fn robust() -> Self {
        Self {
            we: Tf::first_order_power(1.0 / 0.5, 5.0, 1.0, 5.0 * 0.08, 1),
            ..Self::spec()
        }
    }
}

/// The generalized plant (5-21) plus z3 = w_u u, for a linear model of the coarse stage.
/// Inputs `[d; r; u]` (2 + 2 + 4), outputs `[z1; z2; z3; e]` (2 + 2 + 4 + 2).
pub fn generalized_plant(lm: &LinearModel, w: &Weights) -> Result<GeneralizedPlant, ModelError> {
    build_plant(lm, w, None)
}

/// The uncertain generalized plant (5-52) plus z3 = w_u u: the plant (5-21) with the
/// output-multiplicative uncertainty channel of (5-42) opened, for DK-iteration.
/// Inputs `[u_Delta; d; r; u]` (2 + 2 + 2 + 4), outputs `[y_Delta; z1; z2; z3; e]`
/// (2 + 2 + 2 + 4 + 2).
///
/// The perturbation enters at the plant output, `y = G u + G_d W_d d + u_Delta`, so
/// `e = W_r r - G_d W_d d - u_Delta - G u` (the argument of T and S in (5-46)-(5-51)), and
/// `y_Delta = W_Delta G u` ((5-50): `W_Delta G K (I + G K)^-1 (..)` is `W_Delta` times the
/// torque path's output `G u`). Closing `u_Delta = Delta y_Delta` gives `G_p = (I + W_Delta
/// Delta) G` of (5-42). The wind path G_d W_d d is not perturbed: the bound (5-44) that
/// W_Delta covers measures how the grid plants' torque path G_p differs from G, nothing else.
/// With the controller `u = K e` the closed loop is N of (5-52) (plus the z3 row).
pub fn uncertain_plant(
    lm: &LinearModel,
    w: &Weights,
    w_delta: &Tf,
) -> Result<GeneralizedPlant, ModelError> {
    build_plant(lm, w, Some(w_delta))
}

/// Both plants: (5-21) without, (5-52) with the uncertainty channel (one code path, so that
/// the robust design's plant is the nominal one plus the channel and nothing else).
fn build_plant(
    lm: &LinearModel,
    w: &Weights,
    w_delta: Option<&Tf>,
) -> Result<GeneralizedPlant, ModelError> {
    let n = lm.a.nrows();
    let (wd, we, wy) = (w.wd.to_ss(2), w.we.to_ss(2), w.wy.to_ss(2));
    // Without the channel, an empty weight: no states and no outputs, of the 2 plant outputs.
    let wdel = w_delta.map_or_else(
        || StateSpace {
            a: DMatrix::zeros(0, 0),
            b: DMatrix::zeros(0, 2),
            c: DMatrix::zeros(0, 0),
            d: DMatrix::zeros(0, 2),
        },
        |t| t.to_ss(2),
    );
    let k = wdel.noutputs();
    let (nd, ne, ny, nl) = (wd.nstates(), we.nstates(), wy.nstates(), wdel.nstates());
    // States: x_u (G driven by u), x_d (G_d driven by W_d d), W_d, W_e, W_y, W_Delta.
    let (ou, od, owd, owe, owy) = (0, n, 2 * n, 2 * n + nd, 2 * n + nd + ne);
    let owl = owy + ny;
    let ns = owl + nl;
    // Inputs [u_Delta; d; r; u], outputs [y_Delta; z1; z2; z3; e]; u_Delta, y_Delta have k.
    let (iw_d, iw_r, iu) = (k, k + 2, k + 4);
    let (nin, nout) = (k + 8, k + 10);
    let (oz1, oz2, oz3, oe) = (k, k + 2, k + 4, k + 8);
    let mut a = DMatrix::zeros(ns, ns);
    let mut b = DMatrix::zeros(ns, nin);
    let mut c = DMatrix::zeros(nout, ns);
    let mut d = DMatrix::zeros(nout, nin);
    let cg = &lm.c;
    a.view_mut((ou, ou), (n, n)).copy_from(&lm.a);
    b.view_mut((ou, iu), (n, 4)).copy_from(&lm.b);
    a.view_mut((od, od), (n, n)).copy_from(&lm.a);
    a.view_mut((od, owd), (n, nd)).copy_from(&(&lm.b_d * &wd.c));
    b.view_mut((od, iw_d), (n, 2)).copy_from(&(&lm.b_d * &wd.d));
    a.view_mut((owd, owd), (nd, nd)).copy_from(&wd.a);
    b.view_mut((owd, iw_d), (nd, 2)).copy_from(&wd.b);
    // e = W_r r - C x_d - C x_u - u_Delta.
    let mut ce = DMatrix::zeros(2, ns);
    ce.view_mut((0, ou), (2, n)).copy_from(&(-cg));
    ce.view_mut((0, od), (2, n)).copy_from(&(-cg));
    let mut de = DMatrix::zeros(2, nin);
    de.view_mut((0, iw_r), (2, 2)).fill_with_identity();
    de *= w.wr;
    de.view_mut((0, 0), (2, k))
        .copy_from(&(-DMatrix::<f64>::identity(2, k)));
    a.view_mut((owe, 0), (ne, ns)).copy_from(&(&we.b * &ce));
    // C x terms of e have no W_e columns, so the W_e block is still zero here.
    a.view_mut((owe, owe), (ne, ne)).copy_from(&we.a);
    b.view_mut((owe, 0), (ne, nin)).copy_from(&(&we.b * &de));
    a.view_mut((owy, ou), (ny, n)).copy_from(&(&wy.b * cg));
    a.view_mut((owy, owy), (ny, ny)).copy_from(&wy.a);
    // y_Delta = W_Delta C x_u (5-50).
    a.view_mut((owl, ou), (nl, n)).copy_from(&(&wdel.b * cg));
    a.view_mut((owl, owl), (nl, nl)).copy_from(&wdel.a);
    c.view_mut((0, ou), (k, n)).copy_from(&(&wdel.d * cg));
    c.view_mut((0, owl), (k, nl)).copy_from(&wdel.c);
    // z1 = W_y C x_u.
    c.view_mut((oz1, ou), (2, n)).copy_from(&(&wy.d * cg));
    c.view_mut((oz1, owy), (2, ny)).copy_from(&wy.c);
    // z2 = W_e e.
    c.view_mut((oz2, 0), (2, ns)).copy_from(&(&we.d * &ce));
    c.view_mut((oz2, owe), (2, ne)).copy_from(&we.c);
    d.view_mut((oz2, 0), (2, nin)).copy_from(&(&we.d * &de));
    // z3 = w_u u.
    d.view_mut((oz3, iu), (4, 4)).fill_with_identity();
    d.view_mut((oz3, iu), (4, 4)).scale_mut(w.wu);
    // e.
    c.view_mut((oe, 0), (2, ns)).copy_from(&ce);
    d.view_mut((oe, 0), (2, nin)).copy_from(&de);
    GeneralizedPlant::new(StateSpace::new(a, b, c, d)?, k + 4, 4, k + 8, 2)
}

/// The coarse plant's torque-to-position model G (D = 0) of a linear model.
pub fn plant_model(lm: &LinearModel) -> StateSpace {
    StateSpace {
        a: lm.a.clone(),
        b: lm.b.clone(),
        c: lm.c.clone(),
        d: DMatrix::zeros(lm.c.nrows(), lm.b.ncols()),
    }
}

/// Sensitivity S (r -> e) and complementary sensitivity T (r -> y) of the loop
/// `e = r - y`, `u = K e`, `y = G u` for a strictly proper G (Skogestad-Postlethwaite eq. (2.19)).
pub fn loop_maps(g: &StateSpace, k: &StateSpace) -> (StateSpace, StateSpace) {
    let (n, nk, p) = (g.nstates(), k.nstates(), g.noutputs());
    let mut a = DMatrix::zeros(n + nk, n + nk);
    a.view_mut((0, 0), (n, n))
        .copy_from(&(&g.a - &g.b * &k.d * &g.c));
    a.view_mut((0, n), (n, nk)).copy_from(&(&g.b * &k.c));
    a.view_mut((n, 0), (nk, n)).copy_from(&(-(&k.b * &g.c)));
    a.view_mut((n, n), (nk, nk)).copy_from(&k.a);
    let mut b = DMatrix::zeros(n + nk, p);
    b.view_mut((0, 0), (n, p)).copy_from(&(&g.b * &k.d));
    b.view_mut((n, 0), (nk, p)).copy_from(&k.b);
    let mut cs = DMatrix::zeros(p, n + nk);
    cs.view_mut((0, 0), (p, n)).copy_from(&(-&g.c));
    let s = StateSpace {
        a: a.clone(),
        b: b.clone(),
        c: cs.clone(),
        d: DMatrix::identity(p, p),
    };
    let t = StateSpace {
        a,
        b,
        c: -cs,
        d: DMatrix::zeros(p, p),
    };
    (s, t)
}

/// Nominal figures of a loop.
#[derive(Debug, Clone, Copy)]
pub struct Nominal {
    /// Largest real part of the closed-loop poles (NS: < 0).
    pub abscissa: f64,
    /// NP: `||W_e S W_r||_inf` (<= 1 required).
    pub np: f64,
    /// `||S||_inf` and its frequency (rad/s).
    pub s_peak: (f64, f64),
    /// `sigma_max(S)` at 1e-3 rad/s.
    pub s_low: f64,
    /// Lowest frequency where `sigma_max(S)` reaches 0.707 (rad/s), the bandwidth.
    pub bandwidth: f64,
}

/// The loop's closed-loop spectral abscissa (stable if < 0) and `||W_e S W_r||_inf` (the NP
/// figure; with a grid plant G_p in place of G, the performance that plant actually gets, a
/// direct check of RP on the grid that the mu test covers by a bound).
pub fn weighted_sensitivity(
    g: &StateSpace,
    k: &StateSpace,
    w: &Weights,
) -> Result<(f64, f64), NormError> {
    let (s, _) = loop_maps(g, k);
    let abscissa = crate::linalg::spectral_abscissa(&s.a)?;
    let mut swr = s;
    swr.b *= w.wr;
    swr.d *= w.wr;
    let np = if abscissa < 0.0 {
        hinf_norm(&series(&swr, &w.we.to_ss(2)), 1e-6)?.upper
    } else {
        f64::INFINITY
    };
    Ok((abscissa, np))
}

/// NS, NP, the sensitivity peak and the bandwidth of the nominal loop.
pub fn nominal(g: &StateSpace, k: &StateSpace, w: &Weights) -> Result<Nominal, NormError> {
    let (abscissa, np) = weighted_sensitivity(g, k, w)?;
    let (s, _) = loop_maps(g, k);
    let sn = hinf_norm(&s, 1e-6)?;
    let sig = |f: f64| crate::norm::sigma_max(&s, f);
    let s_low = sig(1e-3)?;
    // Scan upwards on a log grid, then bisect the crossing of 1/sqrt(2).
    let level = std::f64::consts::FRAC_1_SQRT_2;
    let mut bandwidth = f64::NAN;
    let mut lo = 1e-3;
    for i in 1..=600 {
        let hi = 1e-3 * 10f64.powf(i as f64 / 100.0);
        if sig(hi)? >= level {
            let (mut a, mut b) = (lo, hi);
            for _ in 0..60 {
                let m = (a * b).sqrt();
                if sig(m)? >= level {
                    b = m;
                } else {
                    a = m;
                }
            }
            bandwidth = b;
            break;
        }
        lo = hi;
    }
    Ok(Nominal {
        abscissa,
        np,
        s_peak: (sn.upper, sn.peak_frequency),
        s_low,
        bandwidth,
    })
}

/// Output-multiplicative uncertainty bound (5-42)-(5-44):
/// `l_O(w) = max_p sigma_max((G_p(jw) - G(jw)) G(jw)^+)`, with the right pseudo-inverse
/// `G^+ = G^H (G G^H)^-1` of the 2x4 plant, over the grid models `grid`.
pub fn uncertainty_bound(
    g: &StateSpace,
    grid: &[StateSpace],
    freqs: &[f64],
) -> Result<Vec<f64>, NormError> {
    freqs
        .iter()
        .map(|&f| {
            let g0 = freq_response(g, f)?;
            let gg = &g0 * g0.adjoint();
            let pinv = g0.adjoint() * gg.try_inverse().ok_or(NormError::Singular(f))?;
            let mut worst: f64 = 0.0;
            for gp in grid {
                let e: DMatrix<Complex<f64>> = (freq_response(gp, f)? - &g0) * &pinv;
                worst = worst.max(crate::linalg::sigma_max_c(&e));
            }
            Ok(worst)
        })
        .collect()
}

/// The thesis's uncertainty weight W_Delta (5-45):
/// `(s + 50/sqrt(1/0.95))^2 / (s/sqrt(60) + 50)^2` (0.95 at low, 60 at high frequency).
pub fn w_delta() -> Tf {
    Tf::first_order_power(
        1.0,
        50.0 / (1.0 / 0.95f64).sqrt(),
        1.0 / 60f64.sqrt(),
        50.0,
        2,
    )
}

/// The robust design's frequency grid: 100 points a decade from 1e-3 rad/s, where mu of (5-52)
/// has flattened to its DC value, to 1e4 rad/s; enough for the D-step (the K-step's gamma is
/// the exact norm).
pub fn dk_grid() -> Vec<f64> {
    (0..=700)
        .map(|i| 10f64.powf(-3.0 + 7.0 * i as f64 / 700.0))
        .collect()
}

/// The DK-iteration settings of the robust design (thesis 5-4-10) on (5-52), at most
/// `max_iterations` K-steps.
///
/// Each DK step lowers mu by 0.01-0.5 % on this problem (mu is decided at low frequency, where
/// `mu ~ |W_Delta T| + |W_e S W_r|`, and every D-step lets the next K-step trade a little more
/// of S for T). K-steps at 1.01 gamma_opt (the nominal design's factor) give back more than
/// that (measured: mu 0.9965, then 0.9997, and the iteration stops); at 1.001 it descends,
/// and the fastest controller pole is still the W_d copy at 2000 rad/s, not the near-infinite
/// pole of the optimum. It stops when mu stops decreasing (a step gains less than 0.01 %).
pub fn robust_dk_options(max_iterations: usize) -> DkOptions {
    DkOptions {
        hinf: HinfOptions {
            gamma_factor: 1.001,
            ..HinfOptions::default()
        },
        freqs: dk_grid(),
        max_iterations,
        rel_tol: 1e-4,
    }
}

/// RS test (Skogestad-Postlethwaite eq. (8.128)): the peak over `freqs` of the D-scaled mu upper
/// bound of `weight(w) T(jw)` for a 2x2 diagonal complex uncertainty; RS holds if it is < 1.
/// Returns (peak, frequency of the peak).
pub fn robust_stability(
    t: &StateSpace,
    weight: &[f64],
    freqs: &[f64],
) -> Result<(f64, f64), crate::mu::MuError> {
    let mut peak = (0.0, 0.0);
    for (&f, &wt) in freqs.iter().zip(weight) {
        let m = freq_response(t, f)? * Complex::new(wt, 0.0);
        let mu = crate::mu::mu_upper(&m, &[1, 1])?.upper;
        if mu > peak.0 {
            peak = (mu, f);
        }
    }
    Ok(peak)
}

/// The RS and RP mu bounds of the loop at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MuPoint {
    /// Frequency (rad/s).
    pub frequency: f64,
    /// RS: D-scaled bound of mu(N11) = mu(l T) for the 2x2 diagonal uncertainty.
    pub rs: f64,
    /// RP: D-scaled bound of mu(N) for {delta_1, delta_2 scalar; Delta_P full 2x2}.
    pub rp: f64,
}

/// RS and RP per frequency for output-multiplicative uncertainty `G_p = (I + l Delta) G` with
/// `Delta = diag(delta_1, delta_2)`, `|delta_i| <= 1`, and the performance channel
/// `W_e S W_r` (r -> W_e e) of NP, closed by a full complex 2x2 block Delta_P.
///
/// With `w_Delta` entering at the plant output and `z_Delta = l G u`, the loop `e = W_r r - y`,
/// `u = K e` gives the N Delta structure (Skogestad-Postlethwaite section 8.3, N for output
/// multiplicative uncertainty; ZDG section 11.1)
///
/// ```text
/// [z_Delta]   [ -l T    l T W_r   ] [w_Delta]
/// [z_P    ] = [ -W_e S  W_e S W_r ] [r      ]
/// ```
///
/// and RP holds iff `mu(N(jw)) < 1` for all w with `Delta_hat = diag(Delta, Delta_P)` (SP
/// section 8.10, testing RP with mu; ZDG section 11.3, the main loop theorem). The bound uses
/// D = diag(d_1, d_2, d_P I_2) (SP eq. (8.87); only ratios matter, d_P = 1), which is exact for
/// three blocks (Doyle 1982). Only magnitudes of the scalar weights enter: a phase on a block
/// row is a unitary matrix of the structure and leaves mu unchanged (SP section 8.8,
/// properties of mu for complex perturbations; ZDG section 11.2).
pub fn robust_performance(
    s: &StateSpace,
    t: &StateSpace,
    weight: &[f64],
    w: &Weights,
    freqs: &[f64],
) -> Result<Vec<MuPoint>, crate::mu::MuError> {
    freqs
        .iter()
        .zip(weight)
        .map(|(&f, &l)| {
            let (sf, tf) = (freq_response(s, f)?, freq_response(t, f)?);
            let we = Complex::new(w.we.eval(f).norm(), 0.0);
            let (l, wr) = (Complex::new(l, 0.0), Complex::new(w.wr, 0.0));
            let mut n = DMatrix::zeros(4, 4);
            n.view_mut((0, 0), (2, 2)).copy_from(&(&tf * (-l)));
            n.view_mut((0, 2), (2, 2)).copy_from(&(&tf * (l * wr)));
            n.view_mut((2, 0), (2, 2)).copy_from(&(&sf * (-we)));
            n.view_mut((2, 2), (2, 2)).copy_from(&(&sf * (we * wr)));
            let rs = crate::mu::mu_upper(&n.view((0, 0), (2, 2)).into_owned(), &[1, 1])?.upper;
            let rp = crate::mu::mu_upper(&n, &[1, 1, 2])?.upper;
            Ok(MuPoint {
                frequency: f,
                rs,
                rp,
            })
        })
        .collect()
}

/// The point of largest RP bound.
pub fn rp_peak(points: &[MuPoint]) -> Option<MuPoint> {
    points.iter().copied().max_by(|a, b| a.rp.total_cmp(&b.rp))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rp_of_two_decoupled_channels_is_the_siso_sum() {
        // G = I/(s+1), K = 5 I/s: S = s (s+1) I/(s^2+s+5), T = 5 I/(s^2+s+5), channels decoupled.
        // Per channel N is rank one, and for a rank-one N the D-scaled bound is exact and equals
        // |l T| + |W_e S W_r| (SP section 8.10, the SISO RP condition |w_P S| + |w_I T| < 1);
        // the full Delta_P coupling the two channels' performance does not raise it.
        let id = DMatrix::identity(2, 2);
        let g = StateSpace::new(-&id, id.clone(), id.clone(), DMatrix::zeros(2, 2)).unwrap();
        let k = StateSpace::new(
            DMatrix::zeros(2, 2),
            id.clone() * 5.0,
            id.clone(),
            DMatrix::zeros(2, 2),
        )
        .unwrap();
        let (s, t) = loop_maps(&g, &k);
        let w = Weights::spec();
        let freqs = [0.01, 0.3, 2.0, 2.3, 10.0, 100.0];
        let l = [0.9, 0.5, 0.3, 2.0, 1.0, 40.0];
        let pts = robust_performance(&s, &t, &l, &w, &freqs).unwrap();
        for (p, (&f, &li)) in pts.iter().zip(freqs.iter().zip(&l)) {
            let jw = Complex::new(0.0, f);
            let den = jw * jw + jw + 5.0;
            let (sv, tv) = ((jw * (jw + 1.0) / den).norm(), (5.0 / den).norm());
            let rs = li * tv;
            let rp = rs + w.we.eval(f).norm() * sv * w.wr;
            assert_eq!(p.frequency, f);
            assert!((p.rs - rs).abs() <= 1e-9 * rs, "{p:?} vs rs {rs}");
            // Two identical channels give a double top singular value at every D (sigma_max is
            // not differentiable there); the BFGS of `mu_upper` still reaches the infimum.
            assert!((p.rp - rp).abs() <= 1e-9 * rp, "{p:?} vs rp {rp}");
        }
        // RP fails worst at 2.3 rad/s, near the loop's resonance (sqrt 5), where l = 2.
        let peak = rp_peak(&pts).unwrap();
        assert_eq!(peak.frequency, 2.3);
        assert!(peak.rp > 1.0);
    }
}
