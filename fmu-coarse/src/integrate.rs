//! The coarse plant over one communication step: the shared RK4 of
//! [`printer_physics::integrate`] on [`crate::dynamics::evaluate`], the torques held, the wind
//! force a function of time and the slack cables watched at every stage.
//!
//! RK4 at the default internal step (10 sub-steps per 5 ms) keeps the fastest modes (drum and
//! cable modes, up to some hundreds of rad/s near the site's edges: omega h far inside RK4's
//! stability limit of 2.8) accurate to far better than a micrometre after 10 s (test
//! `integration_error_against_a_100x_finer_step`).

use std::convert::Infallible;

use printer_physics::integrate;

use crate::dynamics::{evaluate, Inputs, State};
use crate::plant::Plant;

/// The end of one communication step.
#[derive(Clone, Copy, Debug)]
pub struct Step {
    /// The state at its end.
    pub state: State<f64>,
    /// Per cable: slack at any stage of any sub-step.
    pub slack: [bool; 4],
}

/// Advances `x` from `t` over `h` with torques `tau` held and the wind force `wind(t)`, in
/// sub-steps of at most `internal_step`.
pub fn advance(
    p: &Plant,
    x: &State<f64>,
    tau: [f64; 4],
    wind: &mut impl FnMut(f64) -> [f64; 2],
    t: f64,
    h: f64,
    internal_step: f64,
) -> Step {
    let mut slack = [false; 4];
    let mut rate = |s: f64, y: &State<f64>| {
        let ev = evaluate(p, y, &Inputs { tau, wind: wind(s) });
        for (seen, cable) in slack.iter_mut().zip(&ev.cables) {
            *seen |= cable.slack;
        }
        Ok::<_, Infallible>(ev.rate)
    };
    let Ok(state) = integrate::advance(&mut rate, t, x, h, internal_step);
    Step { state, slack }
}
