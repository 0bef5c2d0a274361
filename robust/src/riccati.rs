//! Continuous algebraic Riccati and Lyapunov equations.
//!
//! The H-infinity X and Y equations (ZDG Theorem 16.4; the general form of Glover-Doyle 1988 in
//! `hinf.rs`) are `A'X + XA - XGX + Q = 0` with an *indefinite* G
//! (e.g. `G = B2 B2' - B1 B1'/gamma^2`), so Kleinman/Newton from a stabilizing guess is not
//! available and the LQR tricks relying on G >= 0 do not apply. We compute the stable invariant
//! subspace of the Hamiltonian `H = [A -G; -Q -A']` with the matrix sign function, scaled by
//! the determinant (Roberts 1971; Byers 1987 "Solving the algebraic Riccati equation with the
//! matrix sign function"; Kenney-Laub 1995), then refine the solution by Newton steps
//! (Benner-Byers 1998), each a Lyapunov equation solved again by the sign function.
//! The sign function needs only LU inverses, is insensitive to eigenvalue clustering, and
//! fails detectably when H has eigenvalues on the imaginary axis (no stabilizing solution).

use crate::linalg::{spectral_abscissa, EigenError};
use nalgebra::DMatrix;
use thiserror::Error;

/// Why a Riccati or Lyapunov equation has no (computable) stabilizing solution.
#[derive(Debug, Error, PartialEq)]
pub enum RiccatiError {
    /// Input matrices do not conform.
    #[error("dimension mismatch: {0}")]
    Dimension(String),
    /// The sign iteration met a singular matrix or did not converge: the Hamiltonian has
    /// eigenvalues on (or numerically at) the imaginary axis.
    #[error("Hamiltonian has eigenvalues on the imaginary axis (sign iteration: {0})")]
    ImaginaryAxis(String),
    /// The stable invariant subspace is not a graph [I; X]: no stabilizing solution.
    #[error("stable invariant subspace is not complementary to [0; I] (U1 singular)")]
    NotComplementary,
    /// The best X found leaves a relative residual above 1e-6.
    #[error("no accurate solution: relative residual {0:e}")]
    Inaccurate(f64),
    /// The computed X does not make A - G X stable.
    #[error("solution not stabilizing: spectral abscissa of A - G X is {0:e}")]
    NotStabilizing(f64),
    /// Eigenvalue computation failed.
    #[error(transparent)]
    Eigen(#[from] EigenError),
}

/// A stabilizing Riccati solution and its quality.
#[derive(Debug, Clone)]
pub struct CareSolution {
    /// The symmetric stabilizing solution X.
    pub x: DMatrix<f64>,
    /// Relative residual (see [`relative_residual`]).
    pub residual: f64,
    /// Spectral abscissa of A - G X (negative).
    pub abscissa: f64,
    /// Newton refinement steps accepted.
    pub newton_steps: usize,
}

/// `||A'X + XA - XGX + Q||_F / (2||A'X||_F + ||XGX||_F + ||Q||_F)`: the backward-error style
/// normalization used by SLICOT SB02RD and Benner's benchmarks, invariant to scaling X.
pub fn relative_residual(
    a: &DMatrix<f64>,
    g: &DMatrix<f64>,
    q: &DMatrix<f64>,
    x: &DMatrix<f64>,
) -> f64 {
    residual_with_floor(a, g, q, x, 0.0)
}

/// [`relative_residual`] with `floor` added to the denominator: the size of the data Q was
/// computed from (e.g. ||C1||^2 when Q = C1'(I - ...)C1 cancels to rounding level, where X is
/// zero in exact arithmetic and the plain relative residual compares rounding with rounding).
fn residual_with_floor(
    a: &DMatrix<f64>,
    g: &DMatrix<f64>,
    q: &DMatrix<f64>,
    x: &DMatrix<f64>,
    floor: f64,
) -> f64 {
    let atx = a.transpose() * x;
    let xgx = x * g * x;
    let r = &atx + atx.transpose() - &xgx + q;
    let den = 2.0 * atx.norm() + xgx.norm() + q.norm() + floor;
    if den == 0.0 {
        0.0
    } else {
        r.norm() / den
    }
}

/// The inverse of a sign-iteration iterate Z and its scale c = |det Z|^(-1/N) (determinantal
/// scaling, Byers 1987; 1 when `scale` is off), computed from the LU factors in logarithms so
/// that large plants do not overflow. `what` names the iterate in the error.
fn scaled_inverse(
    z: &DMatrix<f64>,
    scale: bool,
    what: &str,
) -> Result<(DMatrix<f64>, f64), RiccatiError> {
    let n = z.nrows();
    let lu = z.clone().lu();
    let u = lu.u();
    let logdet: f64 = (0..n).map(|i| u[(i, i)].abs().ln()).sum();
    let inv = lu
        .try_inverse()
        .ok_or_else(|| RiccatiError::ImaginaryAxis(format!("singular {what}")))?;
    let c = if scale {
        (-logdet / n as f64).exp()
    } else {
        1.0
    };
    Ok((inv, c))
}

/// One scaled Newton sign step; returns `(c Z + (c Z)^-1)/2` and the scale c.
fn sign_step(z: &DMatrix<f64>, scale: bool) -> Result<(DMatrix<f64>, f64), RiccatiError> {
    let (inv, c) = scaled_inverse(z, scale, "iterate")?;
    if !c.is_finite() || inv.iter().any(|v| !v.is_finite()) {
        return Err(RiccatiError::ImaginaryAxis("non-finite iterate".into()));
    }
    Ok(((z * c + inv / c) * 0.5, c))
}

/// Matrix sign function of a square matrix without imaginary-axis eigenvalues.
pub fn matrix_sign(h: &DMatrix<f64>) -> Result<DMatrix<f64>, RiccatiError> {
    let mut z = h.clone();
    let mut scale = true;
    for _ in 0..100 {
        let (next, _) = sign_step(&z, scale)?;
        let change = (&next - &z).norm() / next.norm();
        z = next;
        // Scaling speeds up the start but spoils the final quadratic convergence.
        if change < 1e-2 {
            scale = false;
        }
        if change < 1e-13 {
            return Ok(z);
        }
    }
    // Quadratic convergence stalls only if eigenvalues sit on the imaginary axis.
    let resid = (&z * &z - DMatrix::identity(z.nrows(), z.nrows())).norm();
    if resid < 1e-8 * z.norm().max(1.0) {
        Ok(z)
    } else {
        Err(RiccatiError::ImaginaryAxis(format!(
            "no convergence, ||Z^2 - I|| = {resid:e}"
        )))
    }
}

/// Solves the Lyapunov equation `F' X + X F + Q = 0` for a stable F by the sign-function
/// iteration `F <- (cF + (cF)^-1)/2`, `Q <- (cQ + F^-T Q F^-1 / c)/2`, which keeps
/// `F_k' X + X F_k + Q_k = 0` invariant while F_k -> -I, so X = Q_inf / 2 (Roberts 1971;
/// Benner-Quintana-Orti 1999).
pub fn lyap(f: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<DMatrix<f64>, RiccatiError> {
    let n = f.nrows();
    if f.ncols() != n || q.shape() != (n, n) {
        return Err(RiccatiError::Dimension(format!(
            "F {:?}, Q {:?}",
            f.shape(),
            q.shape()
        )));
    }
    let mut fk = f.clone();
    let mut qk = q.clone();
    let mut scale = true;
    for _ in 0..100 {
        let (inv, c) = scaled_inverse(&fk, scale, "Lyapunov iterate")?;
        let fnext = (&fk * c + &inv / c) * 0.5;
        qk = (&qk * c + inv.transpose() * &qk * &inv / c) * 0.5;
        let change = (&fnext - &fk).norm() / fnext.norm();
        fk = fnext;
        if change < 1e-2 {
            scale = false;
        }
        if change < 1e-13 {
            break;
        }
    }
    if (&fk + DMatrix::identity(n, n)).norm() > 1e-6 * (n as f64).sqrt() {
        return Err(RiccatiError::ImaginaryAxis(
            "Lyapunov operator F is not stable".into(),
        ));
    }
    let x = qk * 0.5;
    Ok((&x + x.transpose()) * 0.5)
}

/// The stabilizing solution of `A'X + XA - XGX + Q = 0` (G, Q symmetric, possibly indefinite),
/// i.e. X = Ric(H) of ZDG section 13.1 for `H = [A -G; -Q -A']`.
pub fn care(
    a: &DMatrix<f64>,
    g: &DMatrix<f64>,
    q: &DMatrix<f64>,
) -> Result<CareSolution, RiccatiError> {
    care_with_floor(a, g, q, 0.0)
}

/// [`care`] with the residual measured against `floor` too (see `residual_with_floor`); the
/// reported residual is that one.
pub fn care_with_floor(
    a: &DMatrix<f64>,
    g: &DMatrix<f64>,
    q: &DMatrix<f64>,
    floor: f64,
) -> Result<CareSolution, RiccatiError> {
    let n = a.nrows();
    if a.ncols() != n || g.shape() != (n, n) || q.shape() != (n, n) {
        return Err(RiccatiError::Dimension(format!(
            "A {:?}, G {:?}, Q {:?}",
            a.shape(),
            g.shape(),
            q.shape()
        )));
    }
    if n == 0 {
        return Ok(CareSolution {
            x: DMatrix::zeros(0, 0),
            residual: 0.0,
            abscissa: f64::NEG_INFINITY,
            newton_steps: 0,
        });
    }
    let mut h = DMatrix::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(a);
    h.view_mut((0, n), (n, n)).copy_from(&(-g));
    h.view_mut((n, 0), (n, n)).copy_from(&(-q));
    h.view_mut((n, n), (n, n)).copy_from(&(-a.transpose()));
    let s = matrix_sign(&h)?;
    // Stable subspace = null(S + I) = range [I; X], so [S12; S22 + I] X = -[S11 + I; S21]
    // (Roberts 1971), solved in the least-squares sense by Householder QR (backward stable).
    // (An orthonormal basis from an SVD of (I - S)/2 would be neater, but nalgebra 0.35's SVD
    // loses accuracy on such oblique projectors: the basis it gives does not reconstruct them.)
    let mut lhs = DMatrix::zeros(2 * n, n);
    lhs.view_mut((0, 0), (n, n))
        .copy_from(&s.view((0, n), (n, n)));
    lhs.view_mut((n, 0), (n, n))
        .copy_from(&(s.view((n, n), (n, n)) + DMatrix::identity(n, n)));
    let mut rhs = DMatrix::zeros(2 * n, n);
    rhs.view_mut((0, 0), (n, n))
        .copy_from(&(-(s.view((0, 0), (n, n)) + DMatrix::identity(n, n))));
    rhs.view_mut((n, 0), (n, n))
        .copy_from(&(-s.view((n, 0), (n, n))));
    let qr = lhs.qr();
    let x0 = qr
        .r()
        .solve_upper_triangular(&(qr.q().transpose() * rhs))
        .filter(|x| x.iter().all(|v| v.is_finite()))
        .ok_or(RiccatiError::NotComplementary)?;
    let mut x = (&x0 + x0.transpose()) * 0.5;
    let mut res = residual_with_floor(a, g, q, &x, floor);
    let mut steps = 0;
    // Newton refinement: (A - GX)' D + D (A - GX) = -R(X), kept while the residual falls.
    for _ in 0..8 {
        if res < 1e-15 {
            break;
        }
        let ac = a - g * &x;
        let atx = a.transpose() * &x;
        let rx = &atx + atx.transpose() - &x * g * &x + q;
        let Ok(dx) = lyap(&ac, &rx) else { break };
        let xn = &x + dx;
        let xn = (&xn + xn.transpose()) * 0.5;
        let rn = residual_with_floor(a, g, q, &xn, floor);
        if rn.is_nan() || rn >= res {
            break;
        }
        x = xn;
        res = rn;
        steps += 1;
    }
    if res.is_nan() || res >= 1e-6 {
        // Sign function and Newton both failed to produce a solution: the Hamiltonian is too
        // close to having imaginary-axis eigenvalues (or the subspace is not a graph).
        return Err(RiccatiError::Inaccurate(res));
    }
    let abscissa = spectral_abscissa(&(a - g * &x))?;
    if abscissa >= 0.0 {
        return Err(RiccatiError::NotStabilizing(abscissa));
    }
    Ok(CareSolution {
        x,
        residual: res,
        abscissa,
        newton_steps: steps,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::SplitMix64;

    #[test]
    fn scalar_riccati_has_the_closed_form_root() {
        // 2 a x - g x^2 + q = 0, stabilizing root x = (a + sqrt(a^2 + g q)) / g.
        let (a, g, q) = (1.5, 2.0, 3.0);
        let s = care(
            &DMatrix::from_element(1, 1, a),
            &DMatrix::from_element(1, 1, g),
            &DMatrix::from_element(1, 1, q),
        )
        .unwrap();
        let exact = (a + (a * a + g * q).sqrt()) / g;
        assert!((s.x[(0, 0)] - exact).abs() < 1e-13 * exact);
    }

    #[test]
    fn random_lqr_and_indefinite_problems_up_to_40_states() {
        let mut rng = SplitMix64::new(6);
        for &n in &[2usize, 5, 10, 20, 30, 40] {
            for kind in 0..3 {
                // Random A with some unstable eigenvalues, B2 (m=3), B1 (2), C (3).
                let a = rng.matrix(n, n) * (1.0 / (n as f64).sqrt());
                let b2 = rng.matrix(n, 3);
                let b1 = rng.matrix(n, 2);
                let c = rng.matrix(3, n);
                let g = match kind {
                    0 => &b2 * b2.transpose(),
                    // Indefinite: the H-infinity X equation at a comfortable gamma = 100.
                    1 => &b2 * b2.transpose() - &b1 * b1.transpose() * 1e-4,
                    // Badly scaled states: similarity by diag(10^k) of an LQR problem.
                    _ => &b2 * b2.transpose(),
                };
                let (a, g, q) = if kind == 2 {
                    let t = DMatrix::from_fn(n, n, |i, j| {
                        if i == j {
                            10f64.powi((i % 7) as i32 - 3)
                        } else {
                            0.0
                        }
                    });
                    let ti = t.clone().try_inverse().unwrap();
                    let ct = &c * &t;
                    (
                        &ti * &a * &t,
                        &ti * &g * ti.transpose(),
                        ct.transpose() * ct,
                    )
                } else {
                    (a, g, c.transpose() * &c)
                };
                let s = care(&a, &g, &q).unwrap_or_else(|e| panic!("n={n} kind={kind}: {e}"));
                assert!(
                    s.residual < 1e-9,
                    "n={n} kind={kind}: residual {:e}",
                    s.residual
                );
                assert!(s.abscissa < 0.0);
                assert!((&s.x - s.x.transpose()).norm() <= 1e-12 * s.x.norm());
            }
        }
    }

    #[test]
    fn imaginary_axis_hamiltonian_is_a_typed_error() {
        // A = 0, G = 0, Q = 0 (uncontrollable integrator): H has a double eigenvalue at 0.
        let z = DMatrix::zeros(1, 1);
        assert!(care(&z, &z, &z).is_err());
        // Undamped oscillator, no control: H has eigenvalues +-j.
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -1.0, 0.0]);
        let e = care(&a, &DMatrix::zeros(2, 2), &DMatrix::identity(2, 2)).unwrap_err();
        assert!(matches!(
            e,
            RiccatiError::ImaginaryAxis(_) | RiccatiError::NotComplementary
        ));
    }

    #[test]
    fn lyapunov_solution_satisfies_the_equation() {
        let mut rng = SplitMix64::new(7);
        let n = 25;
        let f = rng.matrix(n, n) - DMatrix::identity(n, n) * 8.0;
        let c = rng.matrix(2, n);
        let q = c.transpose() * c;
        let x = lyap(&f, &q).unwrap();
        let r = f.transpose() * &x + &x * &f + &q;
        assert!(r.norm() < 1e-11 * (2.0 * (f.norm() * x.norm()) + q.norm()));
    }
}
