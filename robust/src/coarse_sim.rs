//! Closed loop of the *nonlinear* coarse plant (fmu-coarse's equations of motion and RK4
//! integrator, the code its FMU runs) with the discrete H-infinity controller, at a pose's
//! pre-tension equilibrium: the check that the designed controller stabilizes the nonlinear
//! coarse plant in closed loop, with pre-tension, at the origin and at the four corners.
//!
//! The controller runs at the 5 ms step with direct feedthrough, as in the controller FMU:
//! `u[k] = C x[k] + D e[k]`, `x[k+1] = A x[k] + B e[k]`, `e = (x, y) - (x_A, y_A)`, the torques
//! `tau = tau_eq + u` held over the step.

use crate::ss::StateSpace;
use fmu_coarse::equilibrium::{self, EquilibriumError};
use fmu_coarse::integrate::advance;
use fmu_coarse::plant::Plant;
use nalgebra::DVector;

/// Result of one nonlinear closed-loop run.
#[derive(Debug, Clone, Copy)]
pub struct NonlinearRun {
    /// Pose (m).
    pub x: f64,
    /// Pose (m).
    pub y: f64,
    /// Position error at t = 0 (m).
    pub initial_error: f64,
    /// Largest position error over the run (m).
    pub max_error: f64,
    /// Largest position error over the last quarter of the run (m).
    pub late_error: f64,
    /// All states stayed finite and the late error is below half the initial one.
    pub converging: bool,
}

/// The poses a design is checked at in closed loop: the origin it is designed at and the four
/// corners of the site, the farthest from it (m).
pub const CHECK_POSES: [[f64; 2]; 5] = [
    [0.0, 0.0],
    [4.5, 3.0],
    [-4.5, 3.0],
    [-4.5, -3.0],
    [4.5, -3.0],
];

/// How a run is made.
#[derive(Debug, Clone, Copy)]
pub struct RunSetup {
    /// Controller sample time (s).
    pub ts: f64,
    /// Initial displacement of the unit from the equilibrium (m).
    pub offset: [f64; 2],
    /// Length of the run (s).
    pub duration: f64,
    /// The plant integrator's internal step (s), `Params::internal_step`.
    pub internal_step: f64,
}

/// Runs the loop from the pre-tension equilibrium (least drum torque `tau_pre`) at `pose`
/// with the unit displaced by `setup.offset`.
pub fn nonlinear_run(
    plant: &Plant,
    tau_pre: f64,
    kd: &StateSpace,
    pose: [f64; 2],
    setup: &RunSetup,
) -> Result<NonlinearRun, EquilibriumError> {
    let RunSetup {
        ts,
        offset,
        duration,
        internal_step,
    } = *setup;
    let eq = equilibrium::solve(plant, pose[0], pose[1], tau_pre)?;
    let mut p = plant.clone();
    p.crane_l0 = eq.crane_l0;
    let mut s = eq.state;
    s[0] += offset[0];
    s[1] += offset[1];
    let mut xk = DVector::zeros(kd.nstates());
    let steps = (duration / ts).round() as usize;
    let initial_error = offset[0].hypot(offset[1]);
    let (mut max_error, mut late_error) = (0.0_f64, 0.0_f64);
    let mut finite = true;
    for k in 0..steps {
        let e = DVector::from_vec(vec![pose[0] - s[0], pose[1] - s[1]]);
        let err = e.norm();
        max_error = max_error.max(err);
        if k >= 3 * steps / 4 {
            late_error = late_error.max(err);
        }
        let u = &kd.c * &xk + &kd.d * &e;
        xk = &kd.a * &xk + &kd.b * &e;
        let tau: [f64; 4] = std::array::from_fn(|i| eq.tau[i] + u[i]);
        s = advance(
            &p,
            &s,
            tau,
            &mut |_| [0.0; 2],
            k as f64 * ts,
            ts,
            internal_step,
        )
        .state;
        if s.iter().any(|v| !v.is_finite()) || err > 1e3 {
            finite = false;
            break;
        }
    }
    Ok(NonlinearRun {
        x: pose[0],
        y: pose[1],
        initial_error,
        max_error,
        late_error,
        converging: finite && late_error < 0.5 * initial_error,
    })
}
