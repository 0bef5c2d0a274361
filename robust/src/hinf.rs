//! H-infinity synthesis by gamma iteration on the two Riccati equations.
//!
//! Formulas: the general (D11 != 0) state-space solution of Glover & Doyle, "State-space
//! formulae for all stabilizing controllers that satisfy an H-infinity norm bound and relations
//! to risk sensitivity", Systems & Control Letters 11 (1988) 167-172, extending
//! Doyle-Glover-Khargonekar-Francis (IEEE TAC 34, 1989); restated in Zhou-Doyle-Glover "Robust
//! and Optimal Control" (ZDG) chapter 17 (general H-infinity solutions), for a plant normalized
//! to `D12 = [0; I]`, `D21 = [0 I]`, `D22 = 0` (see `regular.rs`):
//!
//! * `X = Ric([A 0; -C1'C1 -A'] - [B; -C1'D1.] R^-1 [D1.'C1  B'])`,
//!   `R = D1.'D1. - diag(gamma^2 I, 0)`, `D1. = [D11 D12]`, and dually Y with
//!   `Rt = D.1 D.1' - diag(gamma^2 I, 0)`, `D.1 = [D11; D21]`;
//! * gamma is achievable iff `gamma > max(sigma[D1111 D1112], sigma[D1111' D1121'])`,
//!   X >= 0, Y >= 0 (both stabilizing) and `rho(XY) < gamma^2`;
//! * the central controller (Q = 0) is `K = [Ahat Bhat1; Chat1 Dhat11]` with the expressions in
//!   `central_controller`.
//!
//! D12 without full column rank or D21 without full row rank is a *singular* problem and is
//! refused with a typed error; D11 != 0 is handled by the formulas, D22 != 0 by loop shifting.

use crate::linalg::{balance, spectral_abscissa, EigenError};
use crate::norm::{hinf_norm, NormError};
use crate::regular::{denormalize, gamma_d11, inv, normalize};
use crate::riccati::care_with_floor;
use crate::ss::{lft_lower, GeneralizedPlant, ModelError, StateSpace};
use nalgebra::DMatrix;
use thiserror::Error;

/// Why a synthesis cannot be carried out.
#[derive(Debug, Error)]
pub enum SynthesisError {
    /// Problem sizes violate nz >= nu or nw >= ny.
    #[error("dimension: {0}")]
    Dimension(String),
    /// D12 is not of full column rank: some control input is free of cost in z.
    #[error(
        "D12 ({nz}x{nu}) lacks full column rank (singular values {sv:?}): add an input weight to z"
    )]
    D12RankDeficient {
        /// Rows of D12.
        nz: usize,
        /// Columns of D12.
        nu: usize,
        /// Its singular values.
        sv: Vec<f64>,
    },
    /// D21 is not of full row rank: some measurement is free of noise.
    #[error(
        "D21 ({ny}x{nw}) lacks full row rank (singular values {sv:?}): add measurement noise to w"
    )]
    D21RankDeficient {
        /// Rows of D21.
        ny: usize,
        /// Columns of D21.
        nw: usize,
        /// Its singular values.
        sv: Vec<f64>,
    },
    /// No gamma up to the given limit passes the Riccati tests.
    #[error("no achievable gamma up to {0:e} (is (A, B2) stabilizable and (C2, A) detectable?)")]
    NoFeasibleGamma(f64),
    /// The requested gamma is not achievable.
    #[error("gamma = {gamma} not achievable: {reason}")]
    Infeasible {
        /// The gamma tried.
        gamma: f64,
        /// Which condition failed.
        reason: String,
    },
    /// The loop shift for D22 is ill-posed (I + D22 Kt(inf) singular).
    #[error("ill-posed loop shift: I + D22 Dk is singular")]
    IllPosed,
    /// Model error.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// Norm computation failed.
    #[error(transparent)]
    Norm(#[from] NormError),
    /// Eigenvalue computation failed.
    #[error(transparent)]
    Eigen(#[from] EigenError),
}

/// Options for [`hinfsyn`].
#[derive(Debug, Clone, Copy)]
pub struct HinfOptions {
    /// Relative width of the final gamma bracket.
    pub rel_tol: f64,
    /// The controller is designed at `gamma_factor * gamma_opt` (SPEC 5: 1.01 avoids the
    /// near-infinite controller pole that sits at the optimum).
    pub gamma_factor: f64,
    /// Largest gamma tried before giving up.
    pub gamma_max: f64,
    /// Balance the plant's states before synthesis.
    pub balance: bool,
}

impl Default for HinfOptions {
    fn default() -> Self {
        Self {
            rel_tol: 1e-4,
            gamma_factor: 1.01,
            gamma_max: 1e9,
            balance: true,
        }
    }
}

/// Independent checks of a design.
#[derive(Debug, Clone, Copy)]
pub struct Checks {
    /// Relative residual of the X Riccati equation.
    pub x_residual: f64,
    /// Relative residual of the Y Riccati equation.
    pub y_residual: f64,
    /// `rho(XY) / gamma^2` (must be < 1).
    pub spectral_radius_ratio: f64,
    /// Largest real part of the closed-loop poles (must be < 0).
    pub closed_loop_abscissa: f64,
    /// H-infinity norm of the closed loop (upper bound by the Hamiltonian test),
    /// `f64::INFINITY` if the loop is unstable.
    pub closed_loop_norm: f64,
}

/// Result of a synthesis.
#[derive(Debug, Clone)]
pub struct HinfDesign {
    /// Smallest achievable gamma found (upper end of the final bracket).
    pub gamma_opt: f64,
    /// Lower end of the final bracket (infeasible or the D11 bound).
    pub gamma_lower: f64,
    /// Gamma of the returned controller.
    pub gamma: f64,
    /// Central controller (inputs y, outputs u, `u = K y`).
    pub controller: StateSpace,
    /// Checks.
    pub checks: Checks,
}

fn infeasible(gamma: f64, reason: impl Into<String>) -> SynthesisError {
    SynthesisError::Infeasible {
        gamma,
        reason: reason.into(),
    }
}

/// Central controller of Glover-Doyle (1988) for a normalized plant (D22 = 0) at `gamma`,
/// with the Riccati residuals and rho(XY)/gamma^2.
fn central_controller(
    p: &GeneralizedPlant,
    gamma: f64,
) -> Result<(StateSpace, f64, f64, f64), SynthesisError> {
    let (n, nw, nu, nz, ny) = (p.sys.nstates(), p.nw, p.nu, p.nz, p.ny);
    let g2 = gamma * gamma;
    if gamma <= gamma_d11(p) {
        return Err(infeasible(gamma, "gamma below the D11 bound"));
    }
    let (a, b, c, b1, c1) = (&p.sys.a, &p.sys.b, &p.sys.c, p.b1(), p.c1());
    let d1dot = p.sys.d.rows(0, nz).into_owned();
    let ddot1 = p.sys.d.columns(0, nw).into_owned();
    let mut r = d1dot.transpose() * &d1dot;
    for i in 0..nw {
        r[(i, i)] -= g2;
    }
    let mut rt = &ddot1 * ddot1.transpose();
    for i in 0..nz {
        rt[(i, i)] -= g2;
    }
    let ri = inv(r).ok_or_else(|| infeasible(gamma, "R singular"))?;
    let rti = inv(rt).ok_or_else(|| infeasible(gamma, "R~ singular"))?;
    let ax = a - b * &ri * d1dot.transpose() * &c1;
    let gx = b * &ri * b.transpose();
    let qx = c1.transpose() * (DMatrix::identity(nz, nz) - &d1dot * &ri * d1dot.transpose()) * &c1;
    let ay = a.transpose() - c.transpose() * &rti * &ddot1 * b1.transpose();
    let gy = c.transpose() * &rti * c;
    let qy = &b1 * (DMatrix::identity(nw, nw) - ddot1.transpose() * &rti * &ddot1) * b1.transpose();
    let sym = |m: DMatrix<f64>| (&m + m.transpose()) * 0.5;
    let (qx, qy) = (sym(qx), sym(qy));
    let xs = care_with_floor(&ax, &sym(gx), &qx, c1.norm_squared())
        .map_err(|e| infeasible(gamma, format!("X: {e}")))?;
    let ys = care_with_floor(&ay, &sym(gy), &qy, b1.norm_squared())
        .map_err(|e| infeasible(gamma, format!("Y: {e}")))?;
    let (x, y) = (&xs.x, &ys.x);
    // X >= 0 up to rounding: relative to X itself and, for an X that is zero in exact
    // arithmetic (e.g. D12 square, so z can be zeroed), to the size of its data C1'C1 / ||A||.
    let xscale = (c1.norm().powi(2) + qx.norm()) / ax.norm().max(1e-300);
    let yscale = (b1.norm().powi(2) + qy.norm()) / ay.norm().max(1e-300);
    for (name, m, scale) in [("X", x, xscale), ("Y", y, yscale)] {
        if n > 0 {
            let emin = m.symmetric_eigenvalues().min();
            if emin < -1e-6 * m.norm() - 1e-10 * scale {
                return Err(infeasible(
                    gamma,
                    format!("{name} not positive semidefinite ({emin:e})"),
                ));
            }
        }
    }
    let rho = crate::linalg::eigenvalues(&(x * y))?
        .iter()
        .map(|l| l.norm())
        .fold(0.0, f64::max);
    if rho >= g2 * (1.0 - 1e-10) {
        return Err(infeasible(gamma, format!("rho(XY) = {rho:e} >= gamma^2")));
    }
    // F = -R^-1 (D1.'C1 + B'X) = [F11; F12; F2], L = -(B1 D.1' + Y C') Rt^-1 = [L11 L12 L2].
    let f = -(&ri * (d1dot.transpose() * &c1 + b.transpose() * x));
    let l = -((&b1 * ddot1.transpose() + y * c.transpose()) * &rti);
    let (f12, f2) = (f.rows(nw - ny, ny), f.rows(nw, nu));
    let (l12, l2) = (l.columns(nz - nu, nu), l.columns(nz, ny));
    let d11 = p.d11();
    let (p1m2, m1p2) = (nz - nu, nw - ny);
    let d1111 = d11.view((0, 0), (p1m2, m1p2)).into_owned();
    let d1112 = d11.view((0, m1p2), (p1m2, ny)).into_owned();
    let d1121 = d11.view((p1m2, 0), (nu, m1p2)).into_owned();
    let d1122 = d11.view((p1m2, m1p2), (nu, ny)).into_owned();
    let w1 = inv(DMatrix::identity(p1m2, p1m2) * g2 - &d1111 * d1111.transpose())
        .ok_or_else(|| infeasible(gamma, "gamma^2 I - D1111 D1111' singular"))?;
    let w2 = inv(DMatrix::identity(m1p2, m1p2) * g2 - d1111.transpose() * &d1111)
        .ok_or_else(|| infeasible(gamma, "gamma^2 I - D1111' D1111 singular"))?;
    let dh11 = -(&d1121 * d1111.transpose() * &w1 * &d1112) - d1122;
    let dh12 = (DMatrix::identity(nu, nu) - &d1121 * &w2 * d1121.transpose())
        .cholesky()
        .ok_or_else(|| infeasible(gamma, "Dhat12 factor not positive definite"))?
        .unpack();
    let dh21 = (DMatrix::identity(ny, ny) - d1112.transpose() * &w1 * &d1112)
        .cholesky()
        .ok_or_else(|| infeasible(gamma, "Dhat21 factor not positive definite"))?
        .unpack()
        .transpose();
    let zh = inv(DMatrix::identity(n, n) - y * x / g2)
        .ok_or_else(|| infeasible(gamma, "I - Y X / gamma^2 singular"))?;
    let dh12i = inv(dh12.clone()).ok_or_else(|| infeasible(gamma, "Dhat12 singular"))?;
    let dh21i = inv(dh21.clone()).ok_or_else(|| infeasible(gamma, "Dhat21 singular"))?;
    let bh2 = &zh * (p.b2() + l12) * &dh12;
    let ch2 = -(&dh21 * (p.c2() + f12));
    let bh1 = -(&zh * l2) + &bh2 * &dh12i * &dh11;
    let ch1 = f2 + &dh11 * &dh21i * &ch2;
    let ah = a + b * &f + &bh1 * &dh21i * &ch2;
    Ok((
        StateSpace::new(ah, bh1, ch1, dh11)?,
        xs.residual,
        ys.residual,
        rho / g2,
    ))
}

/// Synthesizes the central H-infinity controller at `gamma` (no iteration; the returned
/// `gamma_opt` and `gamma_lower` are `gamma` itself, as nothing is known about the optimum).
pub fn hinf_at(
    p: &GeneralizedPlant,
    gamma: f64,
    balance_states: bool,
) -> Result<HinfDesign, SynthesisError> {
    let work = if balance_states {
        let (sys, _) = balance(&p.sys);
        GeneralizedPlant::new(sys, p.nw, p.nu, p.nz, p.ny)?
    } else {
        p.clone()
    };
    let nz = normalize(&work)?;
    let (kt, xr, yr, ratio) = central_controller(&nz.p, gamma)?;
    // Kept in the balanced plant's coordinates: balancing the controller itself can scale its
    // uncontrollable states without bound.
    let k = denormalize(&kt, &nz)?;
    let cl = lft_lower(p, &k)?;
    let abscissa = spectral_abscissa(&cl.a)?;
    let norm = if abscissa < 0.0 {
        hinf_norm(&cl, 1e-7)?.upper
    } else {
        f64::INFINITY
    };
    Ok(HinfDesign {
        gamma_opt: gamma,
        gamma_lower: gamma,
        gamma,
        controller: k,
        checks: Checks {
            x_residual: xr,
            y_residual: yr,
            spectral_radius_ratio: ratio,
            closed_loop_abscissa: abscissa,
            closed_loop_norm: norm,
        },
    })
}

/// Gamma iteration (bisection on the existence conditions): `(lower, upper)`, the largest gamma
/// found infeasible (or the D11 bound) and the smallest found achievable, `upper - lower <=
/// rel_tol * upper`.
pub fn gamma_bracket(
    p: &GeneralizedPlant,
    opts: &HinfOptions,
) -> Result<(f64, f64), SynthesisError> {
    let work = if opts.balance {
        GeneralizedPlant::new(balance(&p.sys).0, p.nw, p.nu, p.nz, p.ny)?
    } else {
        p.clone()
    };
    let nz = normalize(&work)?;
    let feasible = |g: f64| central_controller(&nz.p, g).is_ok();
    let mut lo = gamma_d11(&nz.p);
    let mut hi = (2.0 * lo).max(1.0);
    while !feasible(hi) {
        lo = hi;
        hi *= 4.0;
        if hi > opts.gamma_max {
            return Err(SynthesisError::NoFeasibleGamma(opts.gamma_max));
        }
    }
    for _ in 0..200 {
        if hi - lo <= opts.rel_tol * hi || hi < 1e-300 {
            break;
        }
        let mid = if lo == 0.0 {
            hi / 4.0
        } else if hi / lo > 4.0 {
            (hi * lo).sqrt()
        } else {
            0.5 * (hi + lo)
        };
        if feasible(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok((lo, hi))
}

/// Gamma iteration ([`gamma_bracket`]) and the central controller at
/// `gamma_factor * gamma_opt`, with independent checks on the *original* plant.
pub fn hinfsyn(p: &GeneralizedPlant, opts: &HinfOptions) -> Result<HinfDesign, SynthesisError> {
    let (lo, hi) = gamma_bracket(p, opts)?;
    let gamma = hi * opts.gamma_factor.max(1.0);
    let mut d = hinf_at(p, gamma, opts.balance)?;
    d.gamma_opt = hi;
    d.gamma_lower = lo;
    Ok(d)
}
