//! Robustness over the site: the output-multiplicative uncertainty bound, and the RS and RP mu
//! bounds of the loop against it.

use super::Weights;
use crate::norm::{freq_response, NormError};
use crate::ss::StateSpace;
use nalgebra::{Complex, DMatrix};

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

/// The frequency bands (first, last grid frequency, rad/s) where the RP bound is >= 1.
pub fn bands_at_or_above_one(points: &[MuPoint]) -> Vec<[f64; 2]> {
    let mut bands: Vec<[f64; 2]> = Vec::new();
    let mut open = false;
    for p in points {
        match (p.rp >= 1.0, open) {
            (true, true) => bands.last_mut().expect("an open band")[1] = p.frequency,
            (true, false) => bands.push([p.frequency, p.frequency]),
            _ => {}
        }
        open = p.rp >= 1.0;
    }
    bands
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coarse::loop_maps;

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
