//! The coarse plant over one communication step: the shared RK4 of
//! [`printer_physics::integrate`] on [`crate::dynamics::evaluate`], the motors' torques
//! advanced once per sub-step ([`crate::motor`]), the wind force a function of time and the
//! slack cables watched at every stage.
//!
//! RK4 at the default internal step (10 sub-steps per 5 ms) keeps the fastest modes (drum and
//! cable modes, up to some hundreds of rad/s near the site's edges: omega h far inside RK4's
//! stability limit of 2.8) accurate to far better than a micrometre after 10 s (test
//! `integration_error_against_a_100x_finer_step`).

use std::cell::Cell;
use std::convert::Infallible;

use printer_physics::actuator::Drive;
use printer_physics::integrate;

use crate::dynamics::{evaluate, Inputs, State, DRUM, VEL};
use crate::motor::Motors;
use crate::plant::Plant;

/// The end of one communication step.
#[derive(Clone, Copy, Debug)]
pub struct Step {
    /// The state at its end.
    pub state: State<f64>,
    /// Per cable: slack at any stage of any sub-step.
    pub slack: [bool; 4],
    /// A motor's limit (torque, slew rate or speed) cut in during the step.
    pub motor_limited: bool,
}

/// Motors that deliver every command at once: the thesis's (3-6).
pub const IDEAL_MOTORS: Motors = Motors {
    drive: Drive::IDEAL,
    omega_max: f64::INFINITY,
    gain: 0.0,
};

/// Advances `x` from `t` over `h` with torques `tau` delivered at once and held, and the wind
/// force `wind(t)`, in sub-steps of at most `internal_step`.
pub fn advance(
    p: &Plant,
    x: &State<f64>,
    tau: [f64; 4],
    wind: &mut impl FnMut(f64) -> [f64; 2],
    t: f64,
    h: f64,
    internal_step: f64,
) -> Step {
    let mut delivered = tau;
    let motors = (&IDEAL_MOTORS, &mut delivered);
    advance_driven(p, motors, x, tau, wind, t, h, internal_step)
}

/// [`advance`] with the torque `command`s held and delivered by `motors`, whose delivered
/// torques (`motors.1`, at `t` on entry) it advances to `t + h`.
#[allow(clippy::too_many_arguments)]
pub fn advance_driven(
    p: &Plant,
    (motors, delivered): (&Motors, &mut [f64; 4]),
    x: &State<f64>,
    command: [f64; 4],
    wind: &mut impl FnMut(f64) -> [f64; 2],
    t: f64,
    h: f64,
    internal_step: f64,
) -> Step {
    let mut slack = [false; 4];
    let applied = Cell::new([0.0; 4]);
    let limited = Cell::new(false);
    let mut substep = |_t: f64, dt: f64| {
        let (mean, cut) = motors.advance(delivered, &command, dt);
        applied.set(mean);
        limited.set(limited.get() | cut);
    };
    let mut rate = |s: f64, y: &State<f64>| {
        let mut tau = applied.get();
        for (i, t) in tau.iter_mut().enumerate() {
            let (at_speed, cut) = motors.at_speed(*t, y[VEL + DRUM + i]);
            *t = at_speed;
            limited.set(limited.get() | cut);
        }
        let ev = evaluate(p, y, &Inputs { tau, wind: wind(s) });
        for (seen, cable) in slack.iter_mut().zip(&ev.cables) {
            *seen |= cable.slack;
        }
        Ok::<_, Infallible>(ev.rate)
    };
    let Ok(state) = integrate::advance_with(&mut rate, &mut substep, t, x, h, internal_step);
    Step {
        state,
        slack,
        motor_limited: limited.get(),
    }
}
