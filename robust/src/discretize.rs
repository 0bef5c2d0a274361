//! Discretization of a continuous controller for the co-simulation's 5 ms step.
//!
//! * Tustin (bilinear) `s = (2/T)(z - 1)/(z + 1)`: maps the open left half-plane onto the open
//!   unit disc, so every stable pole stays stable however fast (Franklin-Powell-Workman,
//!   "Digital Control of Dynamic Systems", section 6.3.2), in the balanced state-space form
//!   `Ad = (I - aA)^-1 (I + aA)`, `Bd = (I - aA)^-1 B`, `Cd = T C (I - aA)^-1`,
//!   `Dd = D + a C (I - aA)^-1 B`, `a = T/2`.
//! * Exact zero-order hold: `[Ad Bd; 0 I] = expm([A B; 0 0] T)` (Franklin-Powell-Workman
//!   section 6.2; Van Loan 1978), poles `exp(p T)`, inside the unit disc for Re p < 0.
//!   The matrix exponential is Higham's (2005) scaling and squaring with the [13/13] Pade
//!   approximant.
//! * The check that matters after either: the spectral radius of the discrete loop of the ZOH
//!   plant and the discrete controller ([`loop_spectral_radius`]).

use crate::linalg::{spectral_radius, EigenError};
use crate::ss::{ModelError, StateSpace};
use nalgebra::DMatrix;
use thiserror::Error;

/// Why a discretization failed.
#[derive(Debug, Error, PartialEq)]
pub enum DiscretizeError {
    /// Sample time not positive and finite.
    #[error("sample time must be positive and finite, got {0}")]
    SampleTime(f64),
    /// `I - A T/2` is singular: A has an eigenvalue at 2/T (Tustin).
    #[error("I - A T/2 is singular (eigenvalue of A at 2/T)")]
    TustinSingular,
    /// The Pade denominator was singular (cannot happen for finite input after scaling).
    #[error("Pade denominator singular in expm")]
    ExpmSingular,
    /// Model error.
    #[error(transparent)]
    Model(#[from] ModelError),
}

/// Tustin (bilinear) discretization with sample time `ts`.
pub fn tustin(sys: &StateSpace, ts: f64) -> Result<StateSpace, DiscretizeError> {
    if !(ts > 0.0 && ts.is_finite()) {
        return Err(DiscretizeError::SampleTime(ts));
    }
    let n = sys.nstates();
    let a = 0.5 * ts;
    let i = DMatrix::<f64>::identity(n, n);
    let m = (&i - &sys.a * a)
        .try_inverse()
        .ok_or(DiscretizeError::TustinSingular)?;
    let ad = &m * (&i + &sys.a * a);
    let bd = &m * &sys.b;
    let cd = &sys.c * &m * ts;
    let dd = &sys.d + &sys.c * &m * &sys.b * a;
    Ok(StateSpace::new(ad, bd, cd, dd)?)
}

/// Matrix exponential by scaling and squaring with the [13/13] Pade approximant
/// (Higham 2005, Algorithm 2.3, with theta_13 = 5.37).
pub fn expm(m: &DMatrix<f64>) -> Result<DMatrix<f64>, DiscretizeError> {
    const B: [f64; 14] = [
        64764752532480000.0,
        32382376266240000.0,
        7771770303897600.0,
        1187353796428800.0,
        129060195264000.0,
        10559470521600.0,
        670442572800.0,
        33522128640.0,
        1323241920.0,
        40840800.0,
        960960.0,
        16380.0,
        182.0,
        1.0,
    ];
    let n = m.nrows();
    let norm1 = (0..n)
        .map(|j| m.column(j).iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let s = if norm1 > 5.37 {
        (norm1 / 5.37).log2().ceil() as i32
    } else {
        0
    };
    let a = m / 2f64.powi(s);
    let i = DMatrix::<f64>::identity(n, n);
    let a2 = &a * &a;
    let a4 = &a2 * &a2;
    let a6 = &a4 * &a2;
    let u = &a
        * (&a6 * (&a6 * B[13] + &a4 * B[11] + &a2 * B[9])
            + &a6 * B[7]
            + &a4 * B[5]
            + &a2 * B[3]
            + &i * B[1]);
    let v = &a6 * (&a6 * B[12] + &a4 * B[10] + &a2 * B[8])
        + &a6 * B[6]
        + &a4 * B[4]
        + &a2 * B[2]
        + &i * B[0];
    let mut r = (&v - &u)
        .lu()
        .solve(&(&v + &u))
        .ok_or(DiscretizeError::ExpmSingular)?;
    for _ in 0..s {
        r = &r * &r;
    }
    Ok(r)
}

/// Exact zero-order-hold discretization with sample time `ts`.
pub fn zoh(sys: &StateSpace, ts: f64) -> Result<StateSpace, DiscretizeError> {
    if !(ts > 0.0 && ts.is_finite()) {
        return Err(DiscretizeError::SampleTime(ts));
    }
    let (n, m) = (sys.nstates(), sys.ninputs());
    let mut big = DMatrix::zeros(n + m, n + m);
    big.view_mut((0, 0), (n, n)).copy_from(&(&sys.a * ts));
    big.view_mut((0, n), (n, m)).copy_from(&(&sys.b * ts));
    let e = expm(&big)?;
    Ok(StateSpace::new(
        e.view((0, 0), (n, n)).into_owned(),
        e.view((0, n), (n, m)).into_owned(),
        sys.c.clone(),
        sys.d.clone(),
    )?)
}

/// Spectral radius of the discrete loop of a discretized plant `gd` (D = 0, as the ZOH
/// plant of a strictly proper G) and a discrete controller `kd` in the loop `u = K e`,
/// `e = r - y` (positive feedback on e, the sign convention of `hinf.rs`): the loop is stable
/// iff it is < 1.
pub fn loop_spectral_radius(gd: &StateSpace, kd: &StateSpace) -> Result<f64, EigenError> {
    spectral_radius(&loop_state_matrix(gd, kd))
}

/// The state matrix of the loop `u = K e`, `e = r - y`, `y = G u` around a plant `g` without
/// feedthrough, states `(x_G, x_K)`: with r = 0, `e = -C x_G` and `u = Ck x_K + Dk e`. The
/// same algebra holds for continuous and discrete models.
pub fn loop_state_matrix(g: &StateSpace, k: &StateSpace) -> DMatrix<f64> {
    let (n, nk) = (g.nstates(), k.nstates());
    let mut a = DMatrix::zeros(n + nk, n + nk);
    a.view_mut((0, 0), (n, n))
        .copy_from(&(&g.a - &g.b * &k.d * &g.c));
    a.view_mut((0, n), (n, nk)).copy_from(&(&g.b * &k.c));
    a.view_mut((n, 0), (nk, n)).copy_from(&(-(&k.b * &g.c)));
    a.view_mut((n, n), (nk, nk)).copy_from(&k.a);
    a
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::eigenvalues;

    fn lag(p: f64) -> StateSpace {
        // p / (s + p): unit DC gain.
        StateSpace::new(
            DMatrix::from_element(1, 1, -p),
            DMatrix::from_element(1, 1, p),
            DMatrix::from_element(1, 1, 1.0),
            DMatrix::zeros(1, 1),
        )
        .unwrap()
    }

    #[test]
    fn fast_stable_pole_stays_inside_the_unit_circle() {
        let ts = 0.005;
        let t = tustin(&lag(2000.0), ts).unwrap();
        // Tustin: z = (1 - 5) / (1 + 5) = -2/3.
        assert!((t.a[(0, 0)] + 2.0 / 3.0).abs() < 1e-14);
        let z = zoh(&lag(2000.0), ts).unwrap();
        assert!((z.a[(0, 0)] - (-10f64).exp()).abs() < 1e-18);
        // Both keep the DC gain: C (I - Ad)^-1 Bd + Dd = 1.
        for d in [&t, &z] {
            let dc = d.c[(0, 0)] * d.b[(0, 0)] / (1.0 - d.a[(0, 0)]) + d.d[(0, 0)];
            assert!((dc - 1.0).abs() < 1e-12, "dc gain {dc}");
        }
    }

    #[test]
    fn expm_of_a_rotation_and_a_large_norm_matrix() {
        // expm([[0, w], [-w, 0]] t) = rotation by w t.
        let w = 37.0;
        let e = expm(&DMatrix::from_row_slice(2, 2, &[0.0, w, -w, 0.0])).unwrap();
        assert!((e[(0, 0)] - w.cos()).abs() < 1e-12 && (e[(0, 1)] - w.sin()).abs() < 1e-12);
        // Upper triangular [[a, 1], [0, b]]: off-diagonal (e^a - e^b)/(a - b).
        let (a, b) = (-3.0, -40.0);
        let e = expm(&DMatrix::from_row_slice(2, 2, &[a, 1.0, 0.0, b])).unwrap();
        let exact = (a.exp() - b.exp()) / (a - b);
        assert!((e[(0, 1)] - exact).abs() < 1e-14 * 10.0 * exact.abs().max(1e-300));
    }

    #[test]
    fn tustin_and_zoh_poles_of_a_random_stable_controller() {
        let mut rng = crate::linalg::SplitMix64::new(9);
        let n = 20;
        // Eigenvalues spread to -2000 rad/s, beyond the 628 rad/s Nyquist rate.
        let mut a = rng.matrix(n, n) * 0.1;
        for i in 0..n {
            a[(i, i)] = -(10f64.powf(4.0 * i as f64 / n as f64)) * 0.2;
        }
        let sys = StateSpace::new(a, rng.matrix(n, 2), rng.matrix(2, n), rng.matrix(2, 2)).unwrap();
        assert!(eigenvalues(&sys.a).unwrap().iter().all(|p| p.re < 0.0));
        for d in [tustin(&sys, 0.005).unwrap(), zoh(&sys, 0.005).unwrap()] {
            let rmax = spectral_radius(&d.a).unwrap();
            assert!(rmax < 1.0, "discrete pole radius {rmax}");
        }
        assert!(matches!(
            tustin(&sys, 0.0),
            Err(DiscretizeError::SampleTime(_))
        ));
    }
}
