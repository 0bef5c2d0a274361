//! Static equilibrium with a requested pre-tension: the consistent initial state of the FMU and
//! the operating point of every linear model.
//!
//! At a horizontal position (x, y) with z = z_A_start, the unknowns are the crane's unstretched
//! length (so that the crane holds the unit at z_A_start), the angles phi, theta, psi, the drum
//! angles and, with deflection, the anchors' deflections. The cables' horizontal tensions are
//! the pre-tension distribution (4-3)-(4-9) of the current geometry
//! ([`printer_physics::cable::tension_distribution`] on the force rows: least norm, every drum
//! tension at least tau_pre / r_m), which balances F_x and F_y exactly; the drum angles follow
//! from the inverse catenary. A Newton iteration on (crane length, phi, theta, psi) then balances
//! F_z, M_x, M_y and M_z. With the nominal anchors the four cable lines meet in one point, so the
//! balanced forces already balance M_z and psi stays 0 (but for the little the crane's pull on
//! a tilted unit adds); misaligned anchors turn the unit a little, as they would the real one. The drum
//! torques of the equilibrium are r_m t_i, so constant torques keep it.

use nalgebra::{Matrix4, Vector2, Vector3, Vector4};

use printer_physics::cable::{tension_distribution, wrench_matrix, xy_rows};
use printer_physics::catenary::unstrained_length;
use printer_physics::rotation::q_a;

use crate::dynamics::{anchor_positions, crane, evaluate, Inputs, State, DEF, DRUM, VEL};
use crate::plant::Plant;

/// A static equilibrium.
#[derive(Clone, Debug)]
pub struct Equilibrium {
    /// The state (velocities zero).
    pub state: State<f64>,
    /// Drum torques that hold it (N m).
    pub tau: [f64; 4],
    /// Drum end tensions (N).
    pub tension: [f64; 4],
    /// Unstretched crane length that holds the unit at the anchors' height (m).
    pub crane_l0: f64,
    /// Largest remaining acceleration (m/s^2 or rad/s^2).
    pub residual: f64,
}

/// Why no equilibrium was found.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum EquilibriumError {
    /// Outside the wrench-closure workspace: no positive tensions balance the unit.
    #[error("no pre-tension equilibrium at x = {x} m, y = {y} m: no cable tensions of at least {t_min} N balance the unit there")]
    Unbalanced {
        /// Position x.
        x: f64,
        /// Position y.
        y: f64,
        /// Least tension asked for.
        t_min: f64,
    },
    /// The Newton iteration did not converge.
    #[error("the equilibrium at x = {x} m, y = {y} m did not converge (residual {residual:e})")]
    NoConvergence {
        /// Position x.
        x: f64,
        /// Position y.
        y: f64,
        /// Remaining residual.
        residual: f64,
    },
}

/// The state at (x, y) with angles (phi, theta, psi) whose cables carry the pre-tension
/// distribution.
fn configure(
    p: &Plant,
    xy: [f64; 2],
    angles: [f64; 3],
    tau_pre: f64,
) -> Result<(State<f64>, [f64; 4]), EquilibriumError> {
    let unbalanced = EquilibriumError::Unbalanced {
        x: xy[0],
        y: xy[1],
        t_min: tau_pre / p.r_m,
    };
    let mut x = State::<f64>::zeros();
    x[0] = xy[0];
    x[1] = xy[1];
    x[2] = p.anchors[0].z;
    x[3] = angles[0];
    x[4] = angles[1];
    x[5] = angles[2];
    let q = q_a(angles[0], angles[1], angles[2]);
    let pos = Vector3::new(x[0], x[1], x[2]);
    let cable = p.cable();
    let t_min = tau_pre / p.r_m;
    let mut h = Vector4::from_element(t_min);
    let mut lengths = [p.l_0; 4];
    // Fixed point over the anchors' deflection (a few iterations; none without deflection).
    for _ in 0..100 {
        let anchors = anchor_positions(p, &x);
        let w = wrench_matrix(&pos, &q, &p.c0, &anchors);
        let cr = crane(p, &x, &q, &Vector3::zeros());
        let f = cr.dir * cr.tension;
        let load = Vector2::new(f.x, f.y);
        let bounds = Vector4::from_fn(|i, _| {
            (t_min * t_min - (p.w * lengths[i] / 2.0).powi(2))
                .max(0.0)
                .sqrt()
        });
        h = tension_distribution(&xy_rows(&w), &load, &bounds).ok_or(unbalanced.clone())?;
        let mut change: f64 = 0.0;
        for i in 0..4 {
            let c = pos + q * p.c0[i];
            let d = c - anchors[i];
            let l = unstrained_length(d.norm(), h[i], &cable).ok_or(unbalanced.clone())?;
            // The bounds depend on the lengths through the cable weight: iterate once more.
            change = change.max((l - lengths[i]).abs());
            lengths[i] = l;
            if p.deflection {
                let xb = h[i] * (d / d.norm()).dot(&p.guides[i]) / p.k_b;
                change = change.max((xb - x[DEF + i]).abs());
                x[DEF + i] = xb;
            }
        }
        if change < 1e-14 {
            break;
        }
    }
    for i in 0..4 {
        x[DRUM + i] = (p.l_0 - lengths[i]) / p.r_m;
    }
    Ok((x, h.into()))
}

/// Residual (z, phi, theta, psi accelerations) of a configured state.
fn residual(p: &Plant, x: &State<f64>) -> Vector4<f64> {
    let r = evaluate(p, x, &Inputs::zero()).rate;
    Vector4::new(r[VEL + 2], r[VEL + 3], r[VEL + 4], r[VEL + 5])
}

/// The pre-tension equilibrium at (x, y); `tau_pre` is the least drum torque (N m).
pub fn solve(plant: &Plant, x: f64, y: f64, tau_pre: f64) -> Result<Equilibrium, EquilibriumError> {
    let mut p = plant.clone();
    let mut v = Vector4::new(p.crane_l0, 0.0, 0.0, 0.0);
    let eval =
        |p: &mut Plant, v: &Vector4<f64>| -> Result<(State<f64>, Vector4<f64>), EquilibriumError> {
            p.crane_l0 = v[0];
            let (s, _) = configure(p, [x, y], [v[1], v[2], v[3]], tau_pre)?;
            let r = residual(p, &s);
            Ok((s, r))
        };
    let (mut state, mut r) = eval(&mut p, &v)?;
    for _ in 0..30 {
        if r.amax() < 1e-12 {
            break;
        }
        let mut jac = Matrix4::zeros();
        let steps = [1e-8; 4];
        for j in 0..4 {
            let mut vp = v;
            vp[j] += steps[j];
            let mut vm = v;
            vm[j] -= steps[j];
            let (_, rp) = eval(&mut p, &vp)?;
            let (_, rm) = eval(&mut p, &vm)?;
            jac.set_column(j, &((rp - rm) / (2.0 * steps[j])));
        }
        let Some(dv) = jac.lu().solve(&(-r)) else {
            break;
        };
        // Backtracking keeps the iteration from leaving the basin on odd geometries.
        let mut lambda = 1.0;
        loop {
            let vn = v + dv * lambda;
            let (sn, rn) = eval(&mut p, &vn)?;
            if rn.amax() < r.amax() || lambda < 1e-3 {
                v = vn;
                state = sn;
                r = rn;
                break;
            }
            lambda *= 0.5;
        }
    }
    p.crane_l0 = v[0];
    let ev = evaluate(&p, &state, &Inputs::zero());
    let residual = (0..6).map(|j| ev.rate[VEL + j].abs()).fold(0.0, f64::max);
    if residual.is_nan() || residual >= 1e-6 {
        return Err(EquilibriumError::NoConvergence { x, y, residual });
    }
    let tension: [f64; 4] = std::array::from_fn(|i| ev.cables[i].t);
    Ok(Equilibrium {
        state,
        tau: tension.map(|t| t * p.r_m),
        tension,
        crane_l0: v[0],
        residual,
    })
}
