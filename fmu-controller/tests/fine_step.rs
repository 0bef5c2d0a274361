//! The fine stage's PI (7-2) with the gains of (8-1), plus the derivative term, on the fine
//! plant (crate `fmu-fine`, through its FMI instance): a 1 cm step of the nozzle reference,
//! the law fed the plate's true pose and rates (the estimator and the instruments are the
//! closed-loop tests' subject).

mod common;

use common::{Fmu, STEP};
use fmu_controller::fine::{
    base_pose, leg_forces, plate_error, plate_error_rate, KD_DEFAULT, KI_8_1, KP_8_1,
};
use fmu_controller::nominal::Nominal;
use fmu_controller::pi::Pi;
use fmu_fine::FineStage;
use nalgebra::{Vector2, Vector3, Vector6};

const PLATE: [&str; 6] = ["x_B", "y_B", "z_B", "alpha_B", "beta_B", "zeta_B"];
const RATE: [&str; 6] = ["vx_B", "vy_B", "vz_B", "dalpha_B", "dbeta_B", "dzeta_B"];
const FORCE: [&str; 6] = ["f_1", "f_2", "f_3", "f_4", "f_5", "f_6"];
/// Size of the step in x_B [m].
const STEP_X: f64 = 0.01;

/// The response to the step: 2 % settling time [s], overshoot [1], final largest error.
struct Response {
    settle: f64,
    overshoot: f64,
    last: f64,
}

/// The plate starts at rest at its nominal pose under a still base (which also drops it under
/// gravity until the integral holds it); the reference is 1 cm away in x, level, at the
/// nominal height. 20 s at the 5 ms step.
fn step_response(kd: Vector6<f64>) -> Response {
    let n = Nominal::default();
    let mut plant = Fmu::<FineStage>::new(None);
    let base = [("z_A", n.z_a), ("x_A", 0.0), ("y_A", 0.0)];
    assert_eq!(plant.set_reals(&base), fmi_export::Status::Ok);
    assert!(
        plant.initialize() <= fmi_export::Status::Warning,
        "{}",
        plant.log.text()
    );
    let mut pi = Pi::new(Vector6::from(KP_8_1), Vector6::from(KI_8_1), 500.0);
    let pose = base_pose(Vector3::new(0.0, 0.0, n.z_a), 0.0, 0.0, 0.0);
    let mut history = Vec::new();
    for k in 0..4000 {
        let q = Vector6::from_fn(|i, _| plant.get(PLATE[i]));
        let rate = Vector6::from_fn(|i, _| plant.get(RATE[i]));
        let e = plate_error(STEP_X, 0.0, n.plate_height(), &q);
        let e_rate = plate_error_rate(&Vector2::zeros(), &rate);
        let f = leg_forces(&n, (&pi, &kd), &pose, &q, (&e, &e_rate));
        let forces: Vec<(&str, f64)> = FORCE.iter().copied().zip(f.iter().copied()).collect();
        assert_eq!(plant.set_reals(&forces), fmi_export::Status::Ok);
        assert!(plant.inst.do_step(k as f64 * STEP, STEP) <= fmi_export::Status::Warning);
        pi.advance(&e, STEP, false);
        history.push((k as f64 * STEP, e));
    }
    let settle = history
        .iter()
        .rposition(|(_, e)| e[0].abs() > 0.02 * STEP_X)
        .map_or(0.0, |k| history[k].0 + STEP);
    let overshoot = history.iter().map(|(_, e)| -e[0]).fold(0.0, f64::max) / STEP_X;
    let last = history.last().map_or(f64::NAN, |(_, e)| e.amax());
    Response {
        settle,
        overshoot,
        last,
    }
}

#[test]
fn a_1_cm_step_settles_within_5_s_with_under_5_percent_overshoot() {
    let r = step_response(Vector6::from(KD_DEFAULT));
    println!(
        "fine 1 cm step, default K_D: 2 % settling {:.3} s, overshoot {:.1} %, largest error \
         after 20 s {:.2e}",
        r.settle,
        r.overshoot * 100.0,
        r.last
    );
    // The default K_D damps the tilt swing more than critically: a slow, smooth approach.
    assert!(r.settle < 5.0, "settles at {} s", r.settle);
    assert!(r.overshoot < 0.05, "{}", r.overshoot);
    assert!(r.last < 2e-4, "{}", r.last);
}

#[test]
fn without_the_derivative_term_the_plate_keeps_swinging() {
    // K_D = 0 is the thesis's PI (7-2) as printed: the x-beta swing grows.
    let r = step_response(Vector6::zeros());
    println!(
        "fine 1 cm step, K_D = 0: 2 % band left last at {:.3} s, final error {:.2e}",
        r.settle, r.last
    );
    assert!(r.settle > 19.0 && r.last > 0.005, "{} {}", r.settle, r.last);
}
