//! Integration inside the step: the position after 10 s of a representative torque
//! profile differs by less than 1e-6 m from a reference run with a 100x smaller step.

mod common;

use common::{plant, run};
use fmu_coarse::params::Params;
use fmu_coarse::wind::{force, Turbulence};

/// Torques of a moving closed loop: the equilibrium, a 300 N m wave per drum and a 200 N m step
/// on drum 1 after 2 s, held over each 5 ms step like a controller's output.
fn profile(eq: [f64; 4]) -> impl Fn(f64) -> [f64; 4] {
    move |t| {
        std::array::from_fn(|j| {
            let wave = 300.0 * (std::f64::consts::PI * t + j as f64).sin();
            let step = if t >= 2.0 && j == 0 { 200.0 } else { 0.0 };
            eq[j] + wave + step
        })
    }
}

fn final_pose(p: &Params, internal: f64) -> [f64; 6] {
    let s = plant(p);
    let mut turb = Turbulence::new(3, 9.0, 2.0, 18.0, 0.0);
    let drag = s.plant.drag;
    let x = run(
        &s,
        &s.start,
        2000,
        internal,
        profile(s.equilibrium.tau),
        |t| force(drag, turb.speed(t), 0.785),
        |_, _| {},
    );
    std::array::from_fn(|j| x[j])
}

fn error_against_finer(p: &Params) -> (f64, f64) {
    let coarse = final_pose(p, p.internal_step);
    let fine = final_pose(p, p.internal_step / 100.0);
    let position = (0..3)
        .map(|j| (coarse[j] - fine[j]).abs())
        .fold(0.0, f64::max);
    let angle = (3..6)
        .map(|j| (coarse[j] - fine[j]).abs())
        .fold(0.0, f64::max);
    (position, angle)
}

/// The run of `p` ends within 1e-6 m and 1e-6 rad of the 100x finer one.
fn assert_within_a_micron(case: &str, p: &Params) {
    let (pos, ang) = error_against_finer(p);
    println!("{case}: position error {pos:e} m, angle error {ang:e} rad");
    assert!(pos < 1e-6, "position error {pos:e} m");
    assert!(ang < 1e-6, "angle error {ang:e} rad");
}

#[test]
fn integration_error_against_a_100x_finer_step() {
    let p = Params {
        phi_start: 0.02,
        theta_start: -0.02,
        psi_start: 0.02,
        ..Params::default()
    };
    assert_within_a_micron("defaults", &p);
}

#[test]
fn integration_error_off_centre_with_support_deflection() {
    let p = Params {
        deflection_enabled: true,
        x_start: 3.0,
        y_start: 2.0,
        phi_start: 0.02,
        ..Params::default()
    };
    assert_within_a_micron("deflection at (3, 2)", &p);
}
