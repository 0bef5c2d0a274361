//! Helpers shared by the physics tests: run the plant without the FMI layer.
#![allow(dead_code)]

use fmu_coarse::dynamics::State;
use fmu_coarse::integrate::advance;
use fmu_coarse::params::Params;
use fmu_coarse::setup::{setup, Setup};

/// Communication step of the co-simulation [s].
pub const STEP: f64 = 0.005;

/// The setup of `params`, which must succeed.
pub fn plant(params: &Params) -> Setup {
    setup(params).expect("valid parameters")
}

/// Runs `steps` communication steps from `x` with torques `tau(t)` and wind force `wind(t)`,
/// calling `each(t_end, state)` after every step.
pub fn run(
    s: &Setup,
    x: &State<f64>,
    steps: usize,
    internal: f64,
    tau: impl Fn(f64) -> [f64; 4],
    mut wind: impl FnMut(f64) -> [f64; 2],
    mut each: impl FnMut(f64, &State<f64>),
) -> State<f64> {
    let mut y = *x;
    for i in 0..steps {
        let t = i as f64 * STEP;
        y = advance(&s.plant, &y, tau(t), &mut wind, t, STEP, internal).state;
        each(t + STEP, &y);
    }
    y
}

/// No wind.
pub fn calm(_t: f64) -> [f64; 2] {
    [0.0; 2]
}
