//! Time integration of the plate inside one communication step.
//!
//! The shared RK4 of [`printer_physics::integrate`] on (q, q') with equal sub-steps no longer
//! than the `max_substep` parameter (plants never integrate with the raw communication step).
//! Inputs (leg forces, base points and base velocity) are held over the step, as the FMI
//! master holds them; a pose where the equations of motion have no solution ends the step.

use std::cell::Cell;

use nalgebra::{SVector, Vector6};
use printer_physics::actuator::Drive;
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

/// Advances `state` by `h` with sub-steps of at most `max_substep`, the leg forces `f`
/// delivered at once.
pub fn advance(
    plant: &Plant,
    base: &Base,
    f: &Vector6<f64>,
    state: &State,
    h: f64,
    max_substep: f64,
) -> Result<State, DynamicsError> {
    let mut delivered = *f;
    let legs = (&Drive::IDEAL, &mut delivered);
    advance_driven(plant, base, legs, f, state, h, max_substep).map(|(s, _)| s)
}

/// [`advance`] with the force `command`s held and delivered by the legs' `drive`, whose
/// delivered forces (`legs.1`, at the start on entry) it advances over the step; also says
/// whether a force limit cut in.
pub fn advance_driven(
    plant: &Plant,
    base: &Base,
    (drive, delivered): (&Drive, &mut Vector6<f64>),
    command: &Vector6<f64>,
    state: &State,
    h: f64,
    max_substep: f64,
) -> Result<(State, bool), DynamicsError> {
    let applied = Cell::new(Vector6::zeros());
    let mut limited = false;
    let mut substep = |_t: f64, dt: f64| {
        let mut mean = Vector6::zeros();
        for i in 0..6 {
            let r = drive.advance(delivered[i], command[i], dt);
            delivered[i] = r.end;
            mean[i] = r.mean;
            limited |= r.limited;
        }
        applied.set(mean);
    };
    let mut rate = |_t: f64, y: &Stacked| {
        let (q, qd) = halves(y);
        Ok(stack(
            &qd,
            &acceleration(plant, base, &q, &qd, &applied.get())?,
        ))
    };
    let start = stack(&state.q, &state.qd);
    let end = integrate::advance_with(&mut rate, &mut substep, 0.0, &start, h, max_substep)?;
    let (q, qd) = halves(&end);
    Ok((State { q, qd }, limited))
}
