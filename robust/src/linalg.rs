//! Small dense linear-algebra helpers shared by the solvers: eigenvalues with an iteration
//! limit, Parlett-Reinsch balancing of a state-space model, and a deterministic test generator.

use crate::ss::StateSpace;
use nalgebra::{Complex, ComplexField, DMatrix, Schur, SymmetricEigen};
use thiserror::Error;

/// Failure of an eigenvalue computation.
#[derive(Debug, Error, PartialEq)]
pub enum EigenError {
    /// The QR iteration of the real Schur decomposition did not converge.
    #[error("real Schur decomposition of a {0}x{0} matrix did not converge")]
    NoConvergence(usize),
}

/// Eigenvalues of a real square matrix through its real Schur form (Golub-Van Loan 7.5), with
/// an iteration limit so that a pathological matrix yields an error instead of a hang.
pub fn eigenvalues(m: &DMatrix<f64>) -> Result<Vec<Complex<f64>>, EigenError> {
    if m.nrows() == 0 {
        return Ok(Vec::new());
    }
    // Balance first (as LAPACK's geev does with gebal): the QR iteration converges on
    // matrices whose rows and columns span many orders of magnitude only after it.
    let n = m.nrows();
    let (balanced, _) = balance(&StateSpace {
        a: m.clone(),
        b: DMatrix::zeros(n, 0),
        c: DMatrix::zeros(0, n),
        d: DMatrix::zeros(0, 0),
    });
    // nalgebra's QR iteration has no exceptional shifts and deflates only below
    // eps (|t_nn| + |t_mm|); it was seen to stall on block-structured closed loops (a plant
    // copied twice in a generalized plant), on the balanced matrix but not on the original, or
    // the other way round. So: both matrices, then a looser deflation tolerance (1e-12, still
    // far below what the stability and imaginary-axis tests resolve), then a random orthogonal
    // similarity (same eigenvalues and 2-norm) that breaks the exact zeros.
    let rotated = || {
        let q = SplitMix64::new(0x5eed).matrix(n, n).qr().q();
        q.transpose() * &balanced.a * q
    };
    for eps in [f64::EPSILON, 1e-12] {
        for m in [balanced.a.clone(), m.clone(), rotated()] {
            if let Some(schur) = Schur::try_new(m, eps, 300 * n.max(10)) {
                return Ok(schur.complex_eigenvalues().iter().copied().collect());
            }
        }
    }
    Err(EigenError::NoConvergence(n))
}

/// Largest real part of the eigenvalues (the spectral abscissa); `-inf` for an empty matrix.
pub fn spectral_abscissa(m: &DMatrix<f64>) -> Result<f64, EigenError> {
    Ok(eigenvalues(m)?
        .iter()
        .map(|l| l.re)
        .fold(f64::NEG_INFINITY, f64::max))
}

/// Largest modulus of the eigenvalues (the spectral radius); `0` for an empty matrix.
pub fn spectral_radius(m: &DMatrix<f64>) -> Result<f64, EigenError> {
    Ok(eigenvalues(m)?.iter().map(|z| z.norm()).fold(0.0, f64::max))
}

/// Largest singular value of a complex matrix, as the square root of the largest eigenvalue of
/// the smaller Gram matrix (Hermitian QR iteration). nalgebra 0.35's SVD is not used: on some
/// of the design's closed-loop matrices its factors do not reconstruct the matrix.
/// Squaring costs nothing for the largest singular value (its relative accuracy stays ~eps).
pub fn sigma_max_c(m: &DMatrix<Complex<f64>>) -> f64 {
    gram_sigma_max(m)
}

/// Largest singular value of a real matrix (see [`sigma_max_c`]).
pub fn sigma_max(m: &DMatrix<f64>) -> f64 {
    gram_sigma_max(m)
}

/// [`sigma_max_c`] for real or complex entries (a real matrix's adjoint is its transpose).
fn gram_sigma_max<T: ComplexField<RealField = f64>>(m: &DMatrix<T>) -> f64 {
    if m.is_empty() {
        return 0.0;
    }
    let g = if m.nrows() <= m.ncols() {
        m * m.adjoint()
    } else {
        m.adjoint() * m
    };
    SymmetricEigen::new(g).eigenvalues.max().max(0.0).sqrt()
}

/// Thin SVD `M = U diag(s) V'` of a tall (rows >= cols) matrix from the eigenvectors of M'M,
/// singular values in descending order; `U = M V diag(1/s)` needs full column rank, so the
/// caller checks `s` first (a zero singular value gives a non-finite U column).
/// Accuracy of small singular values is ~eps * cond(M)^2, enough for rank tests at 1e-7.
pub fn thin_svd_tall(m: &DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>, DMatrix<f64>) {
    let k = m.ncols();
    let eig = SymmetricEigen::new(m.transpose() * m);
    let mut order: Vec<usize> = (0..k).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[j].total_cmp(&eig.eigenvalues[i]));
    let s: Vec<f64> = order
        .iter()
        .map(|&i| eig.eigenvalues[i].max(0.0).sqrt())
        .collect();
    let v = DMatrix::from_fn(k, k, |r, c| eig.eigenvectors[(r, order[c])]);
    let mut u = m * &v;
    for (c, &sc) in s.iter().enumerate() {
        u.column_mut(c).scale_mut(1.0 / sc);
    }
    (u, s, v)
}

/// Diagonal state scaling `x = T x_b` with powers of two that balances the rows and columns of
/// `[A B; C 0]` (Parlett-Reinsch / LAPACK `gebal` applied to the system matrix, as MATLAB's
/// `ssbal`). The input-output map is unchanged, so a controller designed for the balanced
/// plant is a controller for the original one; but Riccati and Hamiltonian eigenvalue problems
/// of a plant whose states span many orders of magnitude become well conditioned.
/// Returns the balanced model and the diagonal of T.
pub fn balance(sys: &StateSpace) -> (StateSpace, Vec<f64>) {
    let n = sys.nstates();
    let mut t = vec![1.0_f64; n];
    let mut s = sys.clone();
    for _sweep in 0..100 {
        let mut changed = false;
        for (i, ti) in t.iter_mut().enumerate() {
            // Off-diagonal 1-norms of column i of [A; C] and row i of [A B].
            let col: f64 = (0..n)
                .filter(|&k| k != i)
                .map(|k| s.a[(k, i)].abs())
                .sum::<f64>()
                + s.c.column(i).iter().map(|v| v.abs()).sum::<f64>();
            let row: f64 = (0..n)
                .filter(|&k| k != i)
                .map(|k| s.a[(i, k)].abs())
                .sum::<f64>()
                + s.b.row(i).iter().map(|v| v.abs()).sum::<f64>();
            if col == 0.0 || row == 0.0 {
                continue;
            }
            // Power of two f with col f ~ row / f.
            let f = 2f64.powi(((row / col).log2() / 2.0).round() as i32);
            // Bounded total scaling: a state with an almost-zero coupling (an uncontrollable or
            // unobservable mode) would otherwise be scaled without limit.
            let within = (*ti * f).abs().log2().abs() <= 40.0;
            if f != 1.0 && within && (col * f + row / f) < 0.95 * (col + row) {
                changed = true;
                *ti *= f;
                s.a.column_mut(i).scale_mut(f);
                s.a.row_mut(i).scale_mut(1.0 / f);
                s.b.row_mut(i).scale_mut(1.0 / f);
                s.c.column_mut(i).scale_mut(f);
            }
        }
        if !changed {
            break;
        }
    }
    (s, t)
}

/// Deterministic pseudo-random numbers for tests and examples (SplitMix64, Steele et al. 2014):
/// reproducible without an extra dependency.
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator with a fixed seed.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Standard normal (Box-Muller).
    pub fn normal(&mut self) -> f64 {
        let u1 = self.uniform().max(1e-300);
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }

    /// An r x c matrix of standard normal entries.
    pub fn matrix(&mut self, r: usize, c: usize) -> DMatrix<f64> {
        DMatrix::from_fn(r, c, |_, _| self.normal())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn singular_values_of_known_matrices() {
        // [[3, 0], [4, 5]] has singular values sqrt(45) and sqrt(5).
        let m = DMatrix::from_row_slice(2, 2, &[3.0, 0.0, 4.0, 5.0]);
        assert!((sigma_max(&m) - 45f64.sqrt()).abs() < 1e-14 * 7.0);
        let mc = m.map(|v| Complex::new(0.0, v));
        assert!((sigma_max_c(&mc) - 45f64.sqrt()).abs() < 1e-14 * 7.0);
        let tall = DMatrix::from_row_slice(3, 2, &[3.0, 0.0, 4.0, 5.0, 0.0, 0.0]);
        let (u, s, v) = thin_svd_tall(&tall);
        assert!((s[0] - 45f64.sqrt()).abs() < 1e-13 && (s[1] - 5f64.sqrt()).abs() < 1e-13);
        let rec = &u * DMatrix::from_diagonal(&nalgebra::DVector::from_vec(s)) * v.transpose();
        assert!((rec - tall).norm() < 1e-13);
        assert!((u.transpose() * &u - DMatrix::identity(2, 2)).norm() < 1e-13);
    }

    #[test]
    fn balancing_keeps_the_transfer_function_and_evens_the_scales() {
        // States with scales 1e-6 .. 1e6.
        let a = DMatrix::from_row_slice(3, 3, &[-1.0, 1e6, 0.0, 0.0, -2.0, 1e6, 1e-12, 0.0, -3.0]);
        let b = DMatrix::from_row_slice(3, 1, &[0.0, 0.0, 1e6]);
        let c = DMatrix::from_row_slice(1, 3, &[1e-6, 0.0, 0.0]);
        let sys = StateSpace::new(a, b, c, DMatrix::zeros(1, 1)).unwrap();
        let (bal, t) = balance(&sys);
        // Markov parameters C A^k B are invariant under the similarity.
        let mut p0 = sys.b.clone();
        let mut p1 = bal.b.clone();
        for _ in 0..4 {
            let m0 = (&sys.c * &p0)[(0, 0)];
            let m1 = (&bal.c * &p1)[(0, 0)];
            assert!((m0 - m1).abs() <= 1e-12 * m0.abs().max(1e-300));
            p0 = &sys.a * p0;
            p1 = &bal.a * p1;
        }
        let max_off = |m: &DMatrix<f64>| m.iter().map(|v| v.abs()).fold(0.0, f64::max);
        assert!(
            max_off(&bal.a) < 1e3,
            "balanced A still spans {}",
            max_off(&bal.a)
        );
        assert!(t.iter().all(|v| *v > 0.0));
    }
}
