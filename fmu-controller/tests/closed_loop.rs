//! The closed-loop test of the coarse stage: the controller (through its FMI instance) and the nominal
//! coarse plant (crate `fmu-coarse`) in-process, no wind, the circle at 0.1 m/s.

mod common;

use common::{closed_loop, closed_loop_with, controller, Coarse};
use fmu_controller::trajectory::{TrackKind, Trajectory};

/// The whole circle at 0.1 m/s, with a second of rest after it.
fn circle_duration() -> f64 {
    Trajectory::new(TrackKind::Circle, 0.1)
        .expect("in range")
        .duration()
        + 1.0
}

#[test]
fn pi_and_feed_forward_track_the_circle_within_5_cm_and_better_than_pi_alone() {
    let duration = circle_duration();
    let mut with_ff = controller("circle", 0.1, &[("enable_fine", false)]);
    let on = closed_loop(&mut with_ff, duration);
    let mut without_ff = controller(
        "circle",
        0.1,
        &[("enable_fine", false), ("enable_ff", false)],
    );
    let off = closed_loop(&mut without_ff, duration);
    println!(
        "circle 0.1 m/s, {duration:.1} s: PI + FF max e_A = {:.3e} m at {:.2} s (torques {:.0}..{:.0} N m); \
         PI alone {:.3e} m at {:.2} s",
        on.max_error, on.at, on.min_tau, on.max_tau, off.max_error, off.at
    );
    assert!(on.max_error < 0.05, "PI + FF: {} m", on.max_error);
    assert!(
        off.max_error > 2.0 * on.max_error,
        "FF off {} m vs on {} m",
        off.max_error,
        on.max_error
    );
    // Every cable stays pulled: no torque command reaches the lower limit of 0 N m.
    assert!(
        on.min_tau > 1000.0 && off.min_tau > 1000.0,
        "{} {}",
        on.min_tau,
        off.min_tau
    );
}

#[test]
fn the_literal_5_76_is_unstable_at_the_5_ms_step() {
    // Why `ff_lookahead` and `ff_stiffness_gain` exist: the stiffness term at the angles of the
    // sampling instant, with unit gain, feeds the drums back with the cables' stiffness, a
    // loop the 5 ms hold destabilizes.
    let mut literal = common::Fmu::<fmu_controller::Controller>::new(None);
    let status = [
        literal.set_string("trajectory", "circle"),
        literal.set_reals(&[("ff_lookahead", 0.0), ("ff_stiffness_gain", 1.0)]),
        literal.set_bool("enable_fine", false),
        literal.initialize(),
    ];
    assert!(
        status.iter().all(|&s| s <= fmi_export::Status::Warning),
        "{status:?}"
    );
    let run = closed_loop(&mut literal, 20.0);
    println!("literal (5-76): max e_A = {:.3e} m in 20 s", run.max_error);
    assert!(run.max_error > 0.005, "{}", run.max_error);
}

#[test]
fn the_measured_wind_force_is_anticipated() {
    // A steady push of (300, -100) N (about a 14 m/s wind on the unit) during the first 5 s of
    // the circle, with the wind force wired into the feed-forward and without. Blind, the
    // stiffness term (gain g) still holds the unit, but about (1 + g) / g |f| / k off the
    // track (k ~ 7.5e6 N/m, the cables' stiffness in x).
    let run = |measured: bool| {
        let mut plant = Coarse::nominal();
        plant.wind = [300.0, -100.0];
        plant.wind_measured = measured;
        let mut c = controller("circle", 0.1, &[("enable_fine", false)]);
        closed_loop_with(&mut c, plant, 5.0)
    };
    let (wired, blind) = (run(true), run(false));
    println!(
        "(300, -100) N wind, 5 s of the circle: max e_A {:.3e} m with F_wind wired, {:.3e} m without",
        wired.max_error, blind.max_error
    );
    assert!(
        blind.max_error > 5e-5 && blind.max_error < 5e-4,
        "{}",
        blind.max_error
    );
    assert!(
        wired.max_error < 0.25 * blind.max_error,
        "{} vs {}",
        wired.max_error,
        blind.max_error
    );
}

#[test]
fn the_full_story_at_0_5_m_s_stays_within_5_mm_with_every_cable_pulled() {
    // The track that runs closest to the anchors, where the cables are shortest and stiffest.
    let track = Trajectory::new(TrackKind::FullStory, 0.5).expect("in range");
    let mut c = controller("full_story", 0.5, &[("enable_fine", false)]);
    let run = closed_loop(&mut c, track.duration() + 1.0);
    println!(
        "full story 0.5 m/s: PI + FF max e_A = {:.3e} m at {:.2} s (torques {:.0}..{:.0} N m)",
        run.max_error, run.at, run.min_tau, run.max_tau
    );
    assert!(run.max_error < 0.005, "{}", run.max_error);
    assert!(run.min_tau > 1000.0, "{}", run.min_tau);
}
