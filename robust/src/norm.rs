//! H-infinity norm of a stable continuous-time system by the Hamiltonian bisection-free
//! level-set method of Boyd-Balakrishnan (1990) and Bruinsma-Steinbuch (1990):
//! gamma is a singular value of G(jw) iff `jw` is an eigenvalue of
//! `H(gamma) = [A - B R^-1 D'C, -gamma B R^-1 B'; gamma C' S^-1 C, -A' + C'D R^-1 B']`,
//! `R = D'D - gamma^2 I`, `S = DD' - gamma^2 I` (Bruinsma-Steinbuch eq. (5)). From a lower
//! bound gamma_lb, the imaginary-axis eigenvalues of H((1 + 2 tol) gamma_lb) bracket the
//! intervals where sigma_max exceeds that level; evaluating sigma_max at their midpoints raises
//! the lower bound (quadratic convergence); no imaginary eigenvalue proves the upper bound.

use crate::linalg::{balance, eigenvalues, sigma_max as linalg_sigma_max, sigma_max_c, EigenError};
use crate::ss::StateSpace;
use nalgebra::{Complex, DMatrix};
use thiserror::Error;

/// Why a norm could not be computed.
#[derive(Debug, Error, PartialEq)]
pub enum NormError {
    /// The system has a pole with non-negative real part: the H-infinity norm is infinite.
    #[error("system is not stable: pole with real part {0:e}")]
    Unstable(f64),
    /// A linear solve at some frequency failed (a pole on the imaginary axis).
    #[error("frequency response singular at w = {0}")]
    Singular(f64),
    /// Eigenvalue computation failed.
    #[error(transparent)]
    Eigen(#[from] EigenError),
}

/// The H-infinity norm with its bracket and the frequency of the peak.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HinfNorm {
    /// Lower bound: sigma_max(G(j w_peak)), attained.
    pub lower: f64,
    /// Upper bound proved by the Hamiltonian test, `<= (1 + 2 tol) lower`.
    pub upper: f64,
    /// Frequency of the peak (rad/s); `f64::INFINITY` if the peak is D at infinity.
    pub peak_frequency: f64,
}

/// Complex frequency response G(jw) = C (jwI - A)^-1 B + D.
pub fn freq_response(sys: &StateSpace, w: f64) -> Result<DMatrix<Complex<f64>>, NormError> {
    let n = sys.nstates();
    let dc = sys.d.map(|v| Complex::new(v, 0.0));
    if n == 0 {
        return Ok(dc);
    }
    let m = DMatrix::from_fn(n, n, |i, j| {
        Complex::new(-sys.a[(i, j)], if i == j { w } else { 0.0 })
    });
    let bc = sys.b.map(|v| Complex::new(v, 0.0));
    let x = m.lu().solve(&bc).ok_or(NormError::Singular(w))?;
    Ok(sys.c.map(|v| Complex::new(v, 0.0)) * x + dc)
}

/// A log-spaced grid of `n + 1` frequencies from `10^lo` to `10^hi` rad/s.
pub fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..=n)
        .map(|i| 10f64.powf(lo + (hi - lo) * i as f64 / n as f64))
        .collect()
}

/// Largest singular value of G(jw).
pub fn sigma_max(sys: &StateSpace, w: f64) -> Result<f64, NormError> {
    let g = freq_response(sys, w)?;
    Ok(sigma_max_c(&g))
}

/// The Hamiltonian H(gamma) of Bruinsma-Steinbuch; gamma must exceed sigma_max(D).
fn hamiltonian(sys: &StateSpace, gamma: f64) -> Option<DMatrix<f64>> {
    let (a, b, c, d) = (&sys.a, &sys.b, &sys.c, &sys.d);
    let n = a.nrows();
    let (p, m) = d.shape();
    let r = d.transpose() * d - DMatrix::identity(m, m) * (gamma * gamma);
    let s = d * d.transpose() - DMatrix::identity(p, p) * (gamma * gamma);
    let ri = r.try_inverse()?;
    let si = s.try_inverse()?;
    let h11 = a - b * &ri * d.transpose() * c;
    let mut h = DMatrix::zeros(2 * n, 2 * n);
    h.view_mut((0, n), (n, n))
        .copy_from(&(-(b * &ri * b.transpose()) * gamma));
    h.view_mut((n, 0), (n, n))
        .copy_from(&(c.transpose() * si * c * gamma));
    h.view_mut((n, n), (n, n)).copy_from(&(-h11.transpose()));
    h.view_mut((0, 0), (n, n)).copy_from(&h11);
    Some(h)
}

/// H-infinity norm of a stable system to relative tolerance `tol` (e.g. 1e-6).
/// The states are balanced first (the norm is invariant under a similarity), so that the
/// Hamiltonian's imaginary-axis eigenvalues are computed accurately for badly scaled systems.
pub fn hinf_norm(sys: &StateSpace, tol: f64) -> Result<HinfNorm, NormError> {
    let (balanced, _) = balance(sys);
    let sys = &balanced;
    let poles = eigenvalues(&sys.a)?;
    if let Some(p) = poles.iter().find(|p| p.re >= 0.0) {
        return Err(NormError::Unstable(p.re));
    }
    // Initial lower bound: D (w = inf), DC gain, and sigma_max at the pole frequencies
    // (Bruinsma-Steinbuch step 1, extended to all poles for robustness with many resonances).
    let mut lower = linalg_sigma_max(&sys.d);
    let mut peak = f64::INFINITY;
    let mut candidates = vec![0.0];
    candidates.extend(poles.iter().map(|p| p.norm()));
    for &w in &candidates {
        let s = sigma_max(sys, w)?;
        if s > lower {
            lower = s;
            peak = w;
        }
    }
    if sys.nstates() == 0 || lower == 0.0 {
        return Ok(HinfNorm {
            lower,
            upper: lower,
            peak_frequency: peak,
        });
    }
    for _ in 0..50 {
        let gamma = (1.0 + 2.0 * tol) * lower;
        let Some(h) = hamiltonian(sys, gamma) else {
            // gamma is a singular value of D: nudge the level up.
            lower *= 1.0 + tol;
            continue;
        };
        let scale = h.norm().max(1.0);
        let mut ws: Vec<f64> = eigenvalues(&h)?
            .iter()
            .filter(|l| l.re.abs() <= 1e-8 * scale.max(l.norm()) && l.im >= 0.0)
            .map(|l| l.im)
            .collect();
        ws.sort_by(f64::total_cmp);
        ws.dedup_by(|a, b| (*a - *b).abs() <= 1e-10 * b.abs().max(1e-300));
        if ws.is_empty() {
            return Ok(HinfNorm {
                lower,
                upper: gamma,
                peak_frequency: peak,
            });
        }
        // Candidate peaks: midpoints of consecutive crossings (geometric where both > 0),
        // and each crossing itself (a single crossing when the interval reaches w = 0).
        let mut mids: Vec<f64> = ws
            .windows(2)
            .map(|p| {
                if p[0] > 0.0 {
                    (p[0] * p[1]).sqrt()
                } else {
                    0.5 * p[1]
                }
            })
            .collect();
        mids.extend(ws.iter().copied());
        let old = lower;
        for w in mids {
            let s = sigma_max(sys, w)?;
            if s > lower {
                lower = s;
                peak = w;
            }
        }
        if lower <= old * (1.0 + 0.5 * tol) {
            // Crossings were spurious (eigenvalues numerically close to the axis):
            // the level cannot be raised, so gamma is an upper bound to within tol.
            return Ok(HinfNorm {
                lower,
                upper: gamma,
                peak_frequency: peak,
            });
        }
    }
    Ok(HinfNorm {
        lower,
        upper: (1.0 + 2.0 * tol) * lower,
        peak_frequency: peak,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn siso(a: &[f64], b: &[f64], c: &[f64], d: f64) -> StateSpace {
        let n = b.len();
        StateSpace::new(
            DMatrix::from_row_slice(n, n, a),
            DMatrix::from_row_slice(n, 1, b),
            DMatrix::from_row_slice(1, n, c),
            DMatrix::from_element(1, 1, d),
        )
        .unwrap()
    }

    #[test]
    fn first_order_lag_peaks_at_dc() {
        // 3 / (s + 2): norm 1.5 at w = 0.
        let n = hinf_norm(&siso(&[-2.0], &[1.0], &[3.0], 0.0), 1e-8).unwrap();
        assert!((n.lower - 1.5).abs() < 1e-12);
        assert!(n.upper <= 1.5 * (1.0 + 3e-8));
        // (s + 10)/(s + 1) = 1 + 9/(s+1): peak 10 at dc.
        let n = hinf_norm(&siso(&[-1.0], &[1.0], &[9.0], 1.0), 1e-8).unwrap();
        assert!((n.lower - 10.0).abs() < 1e-10);
        // (s + 1)/(s + 10): peak 1 at infinity, approached but not attained.
        let n = hinf_norm(&siso(&[-10.0], &[1.0], &[-9.0], 1.0), 1e-8).unwrap();
        assert!((n.upper - 1.0).abs() < 1e-7, "{n:?}");
    }

    #[test]
    fn lightly_damped_second_order_matches_the_analytic_peak() {
        // wn^2 / (s^2 + 2 zeta wn s + wn^2): peak 1 / (2 zeta sqrt(1 - zeta^2)) at
        // wn sqrt(1 - 2 zeta^2).
        for &(wn, zeta) in &[(10.0, 0.01), (200.0, 0.001), (0.3, 0.2)] {
            let sys = siso(
                &[0.0, 1.0, -wn * wn, -2.0 * zeta * wn],
                &[0.0, wn * wn],
                &[1.0, 0.0],
                0.0,
            );
            let n = hinf_norm(&sys, 1e-9).unwrap();
            let exact = 1.0 / (2.0 * zeta * (1.0 - zeta * zeta).sqrt());
            let wp = wn * (1.0 - 2.0 * zeta * zeta).sqrt();
            assert!((n.lower - exact).abs() < 1e-8 * exact, "{n:?} vs {exact}");
            assert!(n.upper >= exact * (1.0 - 1e-12) && n.upper <= exact * (1.0 + 3e-9));
            assert!((n.peak_frequency - wp).abs() < 1e-3 * wp);
        }
    }

    #[test]
    fn mimo_norm_bounds_a_dense_frequency_sweep() {
        let mut rng = crate::linalg::SplitMix64::new(3);
        let n = 12;
        let a = rng.matrix(n, n) - DMatrix::identity(n, n) * 4.5;
        let sys = StateSpace::new(a, rng.matrix(n, 3), rng.matrix(2, n), rng.matrix(2, 3)).unwrap();
        let r = hinf_norm(&sys, 1e-7).unwrap();
        let sweep = (0..4000)
            .map(|k| sigma_max(&sys, 10f64.powf(-3.0 + 6.0 * k as f64 / 4000.0)).unwrap())
            .fold(0.0, f64::max);
        assert!(r.upper >= sweep * (1.0 - 1e-12));
        assert!(r.lower <= r.upper && r.upper <= r.lower * (1.0 + 3e-7));
        assert!(r.lower >= sweep * (1.0 - 1e-3), "sweep {sweep} vs {r:?}");
    }

    #[test]
    fn unstable_system_is_refused() {
        assert!(matches!(
            hinf_norm(&siso(&[1.0], &[1.0], &[1.0], 0.0), 1e-6),
            Err(NormError::Unstable(_))
        ));
    }
}
