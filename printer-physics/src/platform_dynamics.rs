//! Equations of motion of the Stewart-Gough platform's plate, derived from the mass points of
//! [`crate::platform_energy`] by
//! automatic differentiation.
//!
//! Euler-Lagrange (3-1) with L = T - V, T = 1/2 sum w_k |J_k qd|^2 (J_k = dr_k/dq) and V(q),
//! gives (3-65): M(q) qdd + b(q, qd) = G(q) f_leg with
//!   M = sum w_k J_k^T J_k,   b = sum w_k J_k^T (dJ_k/dt qd) + dV/dq.
//! This is Lagrange's equations for point masses, not a shortcut: dT/dqd = sum w J^T J qd, its
//! time derivative has the terms (dJ/dt)^T J qd + J^T (dJ/dt) qd + J^T J qdd, and
//! dT/dq = sum w (dJ/dt)^T J qd cancels the first (d(J qd)/dq_i = (dJ/dt) e_i by the symmetry
//! of second derivatives). Two forward-mode passes over [`Points::new`] give every term:
//! - dual numbers with six directions at q: each J_k, the gradient dV/dq, and the gradients
//!   of the leg lengths, which are the columns of G;
//! - second-order dual numbers along qd (q + s qd): d2 r_k/ds2 = (dJ_k/dt) qd.
//!
//! The leg forces act through G (virtual work, SPEC 3): the commanded force minus the damping
//! f_p dL/dt on the projected leg velocity, with the base velocity supplied by the caller.

use nalgebra::{Const, Matrix6, Vector3, Vector6};
use num_dual::{Dual2_64, DualSVec64};

use crate::platform_energy::{kinetic, potential, Masses, Points};

/// Why the equations of motion could not be solved.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// The mass matrix lost positive definiteness (a degenerate leg, L_i = 0, or NaN state).
    #[error("fine stage: mass matrix not positive definite at the current pose")]
    MassMatrix,
    /// The leg force map is singular, so no leg forces hold the plate (a singular pose).
    #[error("fine stage: leg force map singular at the current pose")]
    SingularForceMap,
}

/// The platform as the equations of motion see it in one evaluation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plant {
    /// Inertia data.
    pub masses: Masses,
    /// Plate points B_0i in the plate frame (3-46), (3-47).
    pub b0: [Vector3<f64>; 6],
    /// Leg damping f_p, N s/m.
    pub f_p: f64,
}

/// The base as one evaluation sees it: points A_i (3-42) and their velocities.
#[derive(Clone, Copy, Debug)]
pub struct Base {
    /// A_i in the global frame, m.
    pub points: [Vector3<f64>; 6],
    /// dA_i/dt, m/s (the backward difference over the last communication step).
    pub velocities: [Vector3<f64>; 6],
}

/// Mass matrix and velocity/gravity terms of (3-65) at one state.
#[derive(Clone, Copy, Debug)]
pub struct Terms {
    /// M(q) = sum w_k J_k^T J_k = d2T/dqd2.
    pub mass: Matrix6<f64>,
    /// b(q, qd) = sum w_k J_k^T (dJ_k/dt) qd + dV/dq = (dM/dt) qd - dT/dq + dV/dq.
    pub bias: Vector6<f64>,
}

/// The legs at one pose: what the leg forces and the leg damping need.
#[derive(Clone, Copy, Debug)]
pub struct LegState {
    /// L_i (3-48), m.
    pub lengths: [f64; 6],
    /// u_i = (A_i - B_i) / L_i (3-50).
    pub units: [Vector3<f64>; 6],
    /// G(q): column i is dL_i/dq with A fixed, (dB_i/dq)^T e_i by virtual work (SPEC 3).
    pub force_map: Matrix6<f64>,
}

/// Gradient in the six coordinates.
type Grad = DualSVec64<6>;

fn gradient(x: &Grad) -> Vector6<f64> {
    x.eps.unwrap_generic(Const::<6>, Const::<1>)
}

/// The points at q in dual numbers with the six coordinate directions.
fn first_order(plant: &Plant, a: &[Vector3<f64>; 6], q: &Vector6<f64>) -> Points<Grad> {
    let seeded = Vector6::from_fn(|k, _| Grad::from_re(q[k]).derivative(k));
    Points::new(&plant.masses, a, &plant.b0, &seeded)
}

fn leg_state(points: &Points<Grad>, a: &[Vector3<f64>; 6]) -> LegState {
    let lengths = points.legs.map(|leg| leg.length.re);
    LegState {
        lengths,
        units: std::array::from_fn(|i| (a[i] - points.legs[i].plate.map(|x| x.re)) / lengths[i]),
        force_map: Matrix6::from_columns(&std::array::from_fn::<_, 6, _>(|i| {
            gradient(&points.legs[i].length)
        })),
    }
}

/// The leg state at pose `q`, from the same pass as the equations of motion.
pub fn legs(plant: &Plant, a: &[Vector3<f64>; 6], q: &Vector6<f64>) -> LegState {
    leg_state(&first_order(plant, a, q), a)
}

/// M, b of (3-65) and the legs at (q, qd), from the two passes of the module docs.
fn evaluate(
    plant: &Plant,
    a: &[Vector3<f64>; 6],
    q: &Vector6<f64>,
    qd: &Vector6<f64>,
) -> (Terms, LegState) {
    let m = &plant.masses;
    let first = first_order(plant, a, q);
    let along = Vector6::from_fn(|k, _| Dual2_64::new(q[k], qd[k], 0.0));
    let second = Points::new(m, a, &plant.b0, &along);
    // M = sum w g g^T and b = sum w g (dJ/dt qd) + dV/dq over the gradients g of every point
    // coordinate (the rows of the J_k), in plain arrays; M's lower triangle only, mirrored
    // below (this loop is a quarter of an evaluation).
    let mut mass = [[0.0; 6]; 6];
    let mut bias: [f64; 6] = gradient(&first.potential(m)).into();
    for ((w, r), (_, curve)) in first.weighted(m).iter().zip(&second.weighted(m)) {
        for c in 0..3 {
            let g: [f64; 6] = gradient(&r[c]).into();
            let wg = g.map(|x| x * w);
            for (i, (row, wgi)) in mass.iter_mut().zip(wg).enumerate() {
                for (mij, gj) in row.iter_mut().zip(g).take(i + 1) {
                    *mij += wgi * gj;
                }
            }
            for (bi, wgi) in bias.iter_mut().zip(wg) {
                *bi += wgi * curve[c].v2;
            }
        }
    }
    let (mass, bias) = (
        Matrix6::from_fn(|i, j| mass[i.max(j)][i.min(j)]),
        Vector6::from(bias),
    );
    (Terms { mass, bias }, leg_state(&first, a))
}

/// M and b at (q, qd), see the module docs.
pub fn terms(plant: &Plant, a: &[Vector3<f64>; 6], q: &Vector6<f64>, qd: &Vector6<f64>) -> Terms {
    evaluate(plant, a, q, qd).0
}

/// Leg length rates dL_i/dt = u_i . (dA_i/dt - dB_i/dt) (SPEC 3, replacing (3-49)), with
/// dB_i/dt . (-u_i) = G_i . qd.
pub fn leg_rates(legs: &LegState, base: &Base, qd: &Vector6<f64>) -> Vector6<f64> {
    Vector6::from_fn(|i, _| {
        legs.force_map.column(i).dot(qd) + legs.units[i].dot(&base.velocities[i])
    })
}

/// The plate's acceleration qdd under leg forces `f` (N, positive extends the leg).
pub fn acceleration(
    plant: &Plant,
    base: &Base,
    q: &Vector6<f64>,
    qd: &Vector6<f64>,
    f: &Vector6<f64>,
) -> Result<Vector6<f64>, DynamicsError> {
    let (terms, legs) = evaluate(plant, &base.points, q, qd);
    let leg_force = f - leg_rates(&legs, base, qd) * plant.f_p;
    let rhs = legs.force_map * leg_force - terms.bias;
    let qdd = cholesky_solve(&terms.mass, &rhs).ok_or(DynamicsError::MassMatrix)?;
    if qdd.iter().all(|x| x.is_finite()) {
        Ok(qdd)
    } else {
        Err(DynamicsError::MassMatrix)
    }
}

/// Solves M x = r ((3-65) for qdd) with the symmetric positive definite mass matrix by
/// Cholesky, M = L L^T; `None` when a pivot is not positive (M not positive definite, or NaN).
/// Written out for the fixed 6x6 size because it runs at every stage of every sub-step, and
/// nalgebra's generic factorization and solve are slower at this fixed size.
fn cholesky_solve(m: &Matrix6<f64>, r: &Vector6<f64>) -> Option<Vector6<f64>> {
    let mut l = Matrix6::zeros();
    for j in 0..6 {
        let pivot = m[(j, j)] - (0..j).map(|k| l[(j, k)] * l[(j, k)]).sum::<f64>();
        if pivot.is_nan() || pivot <= 0.0 {
            return None;
        }
        let d = pivot.sqrt();
        l[(j, j)] = d;
        for i in j + 1..6 {
            l[(i, j)] = (m[(i, j)] - (0..j).map(|k| l[(i, k)] * l[(j, k)]).sum::<f64>()) / d;
        }
    }
    let mut x = *r;
    for i in 0..6 {
        x[i] = (x[i] - (0..i).map(|k| l[(i, k)] * x[k]).sum::<f64>()) / l[(i, i)];
    }
    for i in (0..6).rev() {
        x[i] = (x[i] - (i + 1..6).map(|k| l[(k, i)] * x[k]).sum::<f64>()) / l[(i, i)];
    }
    Some(x)
}

/// Inverse statics: the leg forces whose generalized forces balance gravity at rest,
/// G(q) f = dV/dq (the rest case of (3-65)).
pub fn holding_forces(
    plant: &Plant,
    a: &[Vector3<f64>; 6],
    q: &Vector6<f64>,
) -> Result<Vector6<f64>, DynamicsError> {
    let first = first_order(plant, a, q);
    let dv_dq = gradient(&first.potential(&plant.masses));
    leg_state(&first, a)
        .force_map
        .lu()
        .solve(&dv_dq)
        .ok_or(DynamicsError::SingularForceMap)
}

/// Total mechanical energy T + V, J (for the conservation tests and diagnostics).
pub fn energy(plant: &Plant, a: &[Vector3<f64>; 6], q: &Vector6<f64>, qd: &Vector6<f64>) -> f64 {
    kinetic(&plant.masses, a, &plant.b0, q, qd) + potential(&plant.masses, a, &plant.b0, q)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cholesky_solve_agrees_with_nalgebra_and_refuses_indefinite_matrices() {
        let a = Matrix6::from_fn(|i, j| ((3 * i + 5 * j) % 7) as f64 - 3.0);
        let spd = a * a.transpose() + Matrix6::identity();
        let r = Vector6::new(1.0, -2.0, 0.5, 3.0, -1.5, 2.0);
        let ours = cholesky_solve(&spd, &r).unwrap();
        let theirs = spd.cholesky().unwrap().solve(&r);
        assert!((ours - theirs).amax() < 1e-12 * theirs.amax());
        let mut indefinite = spd;
        indefinite[(4, 4)] = -1.0;
        assert_eq!(cholesky_solve(&indefinite, &r), None);
        assert_eq!(cholesky_solve(&(spd * f64::NAN), &r), None);
    }
    use crate::platform::{
        base_points, generalized_force_map, nominal_plate_pose, BasePose, Geometry,
    };

    #[test]
    fn leg_state_matches_the_shared_force_map() {
        let geometry = Geometry::default();
        let pose = BasePose {
            theta: -0.04,
            psi: 0.3,
            ..BasePose::default()
        };
        let a = base_points(&geometry, &pose);
        let plant = crate::nominal::FINE.plant();
        let q = nominal_plate_pose(&geometry, &pose)
            + Vector6::new(-0.04, 0.06, 0.02, 0.12, 0.1, -0.15);
        let legs = legs(&plant, &a, &q);
        let shared = crate::platform::legs(&a, &plant.b0, &q);
        assert!((legs.force_map - generalized_force_map(&a, &plant.b0, &q)).amax() < 1e-15);
        for i in 0..6 {
            assert!((legs.lengths[i] - shared.lengths[i]).abs() < 1e-15);
            assert!((legs.units[i] - shared.units[i]).norm() < 1e-15);
        }
    }
}
