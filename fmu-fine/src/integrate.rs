//! Time integration of the plate inside one communication step.
//!
//! The shared RK4 of [`printer_physics::integrate`] on (q, q') with equal sub-steps no longer
//! than the `max_substep` parameter (plants never integrate with the raw communication step).
//! Inputs (leg forces, base points and base velocity) are held over the step, as the FMI
//! master holds them; a pose where the equations of motion have no solution ends the step.

use nalgebra::{SVector, Vector6};
use printer_physics::integrate;
use printer_physics::platform_dynamics::{acceleration, Base, DynamicsError, Plant};

/// Plate state: pose q and rates q'.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// q = [x_B y_B z_B alpha beta zeta], m and rad.
    pub q: Vector6<f64>,
    /// dq/dt, m/s and rad/s.
    pub qd: Vector6<f64>,
}

/// (q, q') as one vector, the integrator's state.
type Stacked = SVector<f64, 12>;

fn stack(top: &Vector6<f64>, bottom: &Vector6<f64>) -> Stacked {
    Stacked::from_fn(|i, _| if i < 6 { top[i] } else { bottom[i - 6] })
}

fn halves(y: &Stacked) -> (Vector6<f64>, Vector6<f64>) {
    (y.fixed_rows::<6>(0).into(), y.fixed_rows::<6>(6).into())
}

/// Advances `state` by `h` with sub-steps of at most `max_substep`.
pub fn advance(
    plant: &Plant,
    base: &Base,
    f: &Vector6<f64>,
    state: &State,
    h: f64,
    max_substep: f64,
) -> Result<State, DynamicsError> {
    let mut rate = |_t: f64, y: &Stacked| {
        let (q, qd) = halves(y);
        Ok(stack(&qd, &acceleration(plant, base, &q, &qd, f)?))
    };
    let end = integrate::advance(&mut rate, 0.0, &stack(&state.q, &state.qd), h, max_substep)?;
    let (q, qd) = halves(&end);
    Ok(State { q, qd })
}
