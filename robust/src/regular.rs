//! Regularity of the H-infinity problem (ZDG section 17.2, "relaxing assumptions";
//! Safonov-Limebeer-Chiang 1989, "Simplifying the H-infinity theory via loop-shifting"):
//! an orthogonal change of z and w and an invertible change of u and y bring any plant with
//! D12 of full column rank and D21 of full row rank to `D12 = [0; I]`, `D21 = [0 I]`, which the
//! formulas of `hinf.rs` assume; D22 is removed by loop shifting and restored afterwards.
//! Neither change alters the closed-loop norm: the z, w changes are orthogonal, and the u, y
//! changes and the loop shift are undone in the controller.

use crate::hinf::SynthesisError;
use crate::linalg::{sigma_max, thin_svd_tall};
use crate::ss::{GeneralizedPlant, StateSpace};
use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// Plant normalized to D12 = [0; I], D21 = [0 I]; `u = tu ut`, `yt = ty y`, `D22t = ty D22 tu`.
pub(crate) struct Normalized {
    /// The normalized plant, with D22 set to zero.
    pub(crate) p: GeneralizedPlant,
    tu: DMatrix<f64>,
    ty: DMatrix<f64>,
    d22: DMatrix<f64>,
}

/// Orthonormal basis of the orthogonal complement of the (orthonormal) columns of `u`.
fn complement(u: &DMatrix<f64>) -> DMatrix<f64> {
    let n = u.nrows();
    let eig = SymmetricEigen::new(DMatrix::identity(n, n) - u * u.transpose());
    let cols: Vec<usize> = (0..n).filter(|&i| eig.eigenvalues[i] > 0.5).collect();
    DMatrix::from_fn(n, cols.len(), |i, j| eig.eigenvectors[(i, cols[j])])
}

/// `[U_perp U]`: the orthonormal columns of `u` completed to an orthogonal matrix, the
/// complement first.
fn completed(u: &DMatrix<f64>) -> DMatrix<f64> {
    let (n, k) = u.shape();
    let mut t = DMatrix::zeros(n, n);
    t.view_mut((0, 0), (n, n - k)).copy_from(&complement(u));
    t.view_mut((0, n - k), (n, k)).copy_from(u);
    t
}

/// Normalizes D12 and D21, or names the assumption that fails.
pub(crate) fn normalize(p: &GeneralizedPlant) -> Result<Normalized, SynthesisError> {
    let (nw, nu, nz, ny) = (p.nw, p.nu, p.nz, p.ny);
    if nz < nu || nw < ny {
        return Err(SynthesisError::Dimension(format!(
            "need nz >= nu and nw >= ny, got nz={nz}, nu={nu}, nw={nw}, ny={ny}"
        )));
    }
    let rank_deficient =
        |s: &[f64]| s.is_empty() || s[s.len() - 1].is_nan() || s[s.len() - 1] <= 1e-7 * s[0];
    // D12 = U12 S12 V12' (thin): z~ = [U12_perp U12]' z, u = V12 S12^-1 u~.
    let (u12, s12, v12) = thin_svd_tall(&p.d12());
    if nu > 0 && rank_deficient(&s12) {
        return Err(SynthesisError::D12RankDeficient { nz, nu, sv: s12 });
    }
    let theta_z = completed(&u12);
    let inv_diag = |s: &[f64]| {
        DMatrix::from_diagonal(&DVector::from_iterator(s.len(), s.iter().map(|v| 1.0 / v)))
    };
    let tu = &v12 * inv_diag(&s12);
    // D21' = V21 S21 U21' (thin): w = [V21_perp V21] w~, y~ = S21^-1 U21' y.
    let (v21, s21, u21) = thin_svd_tall(&p.d21().transpose());
    if ny > 0 && rank_deficient(&s21) {
        return Err(SynthesisError::D21RankDeficient { ny, nw, sv: s21 });
    }
    let theta_w = completed(&v21);
    let ty = inv_diag(&s21) * u21.transpose();
    let b = {
        let mut b = DMatrix::zeros(p.sys.nstates(), nw + nu);
        b.columns_mut(0, nw).copy_from(&(p.b1() * &theta_w));
        b.columns_mut(nw, nu).copy_from(&(p.b2() * &tu));
        b
    };
    let c = {
        let mut c = DMatrix::zeros(nz + ny, p.sys.nstates());
        c.rows_mut(0, nz).copy_from(&(theta_z.transpose() * p.c1()));
        c.rows_mut(nz, ny).copy_from(&(&ty * p.c2()));
        c
    };
    let mut d = DMatrix::zeros(nz + ny, nw + nu);
    d.view_mut((0, 0), (nz, nw))
        .copy_from(&(theta_z.transpose() * p.d11() * &theta_w));
    d.view_mut((nz - nu, nw), (nu, nu)).fill_with_identity();
    d.view_mut((nz, nw - ny), (ny, ny)).fill_with_identity();
    let d22 = &ty * p.d22() * &tu;
    let sys = StateSpace::new(p.sys.a.clone(), b, c, d)?;
    Ok(Normalized {
        p: GeneralizedPlant::new(sys, nw, nu, nz, ny)?,
        tu,
        ty,
        d22,
    })
}

/// The D11 bound of Glover-Doyle (1988) (Parrott's matrix dilation theorem, ZDG chapter 2): gamma must exceed
/// `max(sigma[D1111 D1112], sigma[D1111; D1121])` for a normalized plant.
pub(crate) fn gamma_d11(p: &GeneralizedPlant) -> f64 {
    let d11 = p.d11();
    let rows = d11.rows(0, p.nz - p.nu).into_owned();
    let cols = d11.columns(0, p.nw - p.ny).into_owned();
    sigma_max(&rows).max(sigma_max(&cols))
}

/// Inverse that accepts 0x0 matrices.
pub(crate) fn inv(m: DMatrix<f64>) -> Option<DMatrix<f64>> {
    if m.is_empty() {
        Some(m)
    } else {
        m.try_inverse()
    }
}

/// Undoes the normalization: loop shift for D22, then `K = tu Kt ty`.
pub(crate) fn denormalize(k: &StateSpace, nz: &Normalized) -> Result<StateSpace, SynthesisError> {
    // u~ = Kt (y~ - D22 u~): M = (I + Dk D22)^-1.
    let nu = k.noutputs();
    let m = inv(DMatrix::identity(nu, nu) + &k.d * &nz.d22).ok_or(SynthesisError::IllPosed)?;
    let ny = k.ninputs();
    let a = &k.a - &k.b * &nz.d22 * &m * &k.c;
    let b = &k.b * (DMatrix::identity(ny, ny) - &nz.d22 * &m * &k.d);
    let c = &m * &k.c;
    let d = &m * &k.d;
    Ok(StateSpace::new(
        a,
        b * &nz.ty,
        &nz.tu * c,
        &nz.tu * d * &nz.ty,
    )?)
}
