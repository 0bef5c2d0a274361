//! The improved fine stage against the one before it, both stages in the loop in the
//! orchestrator's Gauss-Seidel order (the plants step first, the controller's `do_step(t)`
//! gets their outputs at t + h).
//!
//! Before: the PI (7-2) with the derivative term integrated the error of `do_step`'s inputs,
//! ref(t) - q_B(t + h), which holds the plate one step (v h = 2.5 mm at 0.5 m/s) behind the
//! track, and the feed-forward was m (a_ref, g). Improved (the defaults): the PI integrates
//! the error its leg forces were computed from (`fine_pi_sampled`) and the feed-forward is the
//! fine plant's inverse dynamics (`fine_ff_dynamics`), the coarse terms run on the anchors
//! identified online (`identify_anchors`); and, switched on here with the plant's
//! f_p = 50 N s/m (`f_p_ff_B`, off by default), the leg dampers' pull by the base's motion is
//! cancelled.

mod common;

use common::{controller, nozzle_loop, nozzle_loop_in, Coarse, Fmu, NozzleRun, Order};
use fmi_export::Status;
use fmu_controller::Controller;

/// The first 40 s of the square at 0.5 m/s: the run up +Y, the first corners and sides.
const SECONDS: f64 = 40.0;

/// The controller on the square at 0.5 m/s as it was before the improvement.
fn before() -> Fmu<Controller> {
    let mut c = Fmu::<Controller>::new(None);
    assert_eq!(c.set_string("trajectory", "square"), Status::Ok);
    assert_eq!(
        c.set_reals(&[("speed", 0.5), ("f_p_ff_B", 0.0)]),
        Status::Ok
    );
    for name in ["fine_pi_sampled", "fine_ff_dynamics", "identify_anchors"] {
        assert_eq!(c.set_bool(name, false), Status::Ok);
    }
    assert!(c.initialize() <= Status::Warning, "{}", c.log.text());
    c
}

/// The improved controller on the square at 0.5 m/s, cancelling `f_p` [N s/m] of the legs'
/// damping from the base's motion.
fn improved(f_p: f64) -> Fmu<Controller> {
    improved_with(&[("f_p_ff_B", f_p)])
}

/// The improved controller on the square at 0.5 m/s with the real parameters `settings`.
fn improved_with(settings: &[(&str, f64)]) -> Fmu<Controller> {
    let mut c = Fmu::<Controller>::new(None);
    assert_eq!(c.set_string("trajectory", "square"), Status::Ok);
    assert_eq!(c.set_reals(&[("speed", 0.5)]), Status::Ok);
    assert_eq!(c.set_reals(settings), Status::Ok);
    assert!(c.initialize() <= Status::Warning, "{}", c.log.text());
    c
}

fn report(what: &str, before: &NozzleRun, after: &NozzleRun) {
    println!(
        "square 0.5 m/s, {SECONDS} s, Gauss-Seidel, {what}: e_A {:.3e} m; e_B {:.3e} m before \
         ({:.3e} m after 1 s), {:.3e} m improved ({:.3e} m after 1 s)",
        after.e_a, before.e_b, before.e_b_late, after.e_b, after.e_b_late
    );
}

#[test]
fn under_gauss_seidel_the_improved_fine_stage_removes_the_one_step_lag() {
    let lagging = nozzle_loop_in(
        &mut before(),
        Coarse::nominal(),
        SECONDS,
        Order::GaussSeidel,
    );
    let fixed = nozzle_loop_in(
        &mut improved(0.0),
        Coarse::nominal(),
        SECONDS,
        Order::GaussSeidel,
    );
    report("nominal plant", &lagging, &fixed);
    // The lag: close to v h = 2.5 mm along the track.
    assert!(lagging.e_b > 2.0e-3, "{}", lagging.e_b);
    // Without it the nozzle stays within 0.5 mm, several times closer.
    assert!(fixed.e_b < 0.5e-3, "{}", fixed.e_b);
    assert!(
        lagging.e_b > 5.0 * fixed.e_b,
        "{} vs {}",
        lagging.e_b,
        fixed.e_b
    );
    // The coarse stage is untouched by the fine stage's laws.
    assert_eq!(lagging.e_a, fixed.e_a);
}

#[test]
fn with_a_misaligned_deflecting_support_the_improved_controller_stays_within_1_mm() {
    // Anchors off by 0.2 m (drum 1 in x, drum 2 in y) and 0.1 m (drums 3 and 4), support
    // deflection on.
    let plant = || {
        let mut p = fmu_coarse::params::Params {
            deflection_enabled: true,
            ..Default::default()
        };
        (p.anchor_dx[0], p.anchor_dy[1]) = (0.2, -0.2);
        (p.anchor_dx[2], p.anchor_dy[3]) = (0.1, 0.1);
        Coarse::with(p)
    };
    let old = nozzle_loop_in(&mut before(), plant(), SECONDS, Order::GaussSeidel);
    let new = nozzle_loop_in(&mut improved(50.0), plant(), SECONDS, Order::GaussSeidel);
    let undamped = nozzle_loop_in(&mut improved(0.0), plant(), SECONDS, Order::GaussSeidel);
    report("misaligned, deflecting", &old, &new);
    report("misaligned, deflecting, f_p_ff_B = 0", &old, &undamped);
    println!("coarse error before: {:.3e} m", old.e_a);
    // On the nominal anchors the coarse error reaches 0.2 m, twice the platform's +-0.1 m
    // stroke, and the plant starts away from the equilibrium the controller believes in: the
    // unit jumps more than a decimetre in the first tenth of a second.
    assert!(old.e_a > 0.1, "{}", old.e_a);
    assert!(old.e_b_late > 2.0e-3, "{}", old.e_b_late);
    // On the identified anchors the coarse error is that of the jump alone (this plant starts
    // in the nominal equilibrium, not its own), and the nozzle stays within half a millimetre
    // after the first second; in it, closer with the dampers' pull cancelled than without.
    for run in [&new, &undamped] {
        assert!(run.e_a < 0.04, "{}", run.e_a);
        assert!(run.e_b_late < 0.5e-3, "{}", run.e_b_late);
    }
    assert!(new.e_b < 1.0e-3, "{}", new.e_b);
    assert!(undamped.e_b < 3.0e-3, "{}", undamped.e_b);
    assert!(old.e_b > 20.0 * new.e_b, "{} vs {}", old.e_b, new.e_b);
}

#[test]
fn where_the_inputs_of_do_step_are_those_of_the_outputs_the_sampled_pi_changes_nothing() {
    let mut thesis = controller("square", 0.5, &[("fine_pi_sampled", false)]);
    let before = nozzle_loop(&mut thesis, 10.0);
    let mut sampled = controller("square", 0.5, &[]);
    let after = nozzle_loop(&mut sampled, 10.0);
    // Equal but for rounding: this loop's times k h and the instance's accumulated ones differ
    // in the last bit, and the reference with them.
    assert!(
        (before.e_b - after.e_b).abs() < 1e-12,
        "{} vs {}",
        before.e_b,
        after.e_b
    );
    assert_eq!(before.e_a, after.e_a);
}

#[test]
fn the_misaligned_anchors_are_identified_and_the_feed_forward_follows_the_yaw() {
    // The anchors of the misaligned test above, the support rigid: 40 s of the square at
    // 0.5 m/s turn every cable far enough for both components of each offset.
    let mut p = fmu_coarse::params::Params::default();
    (p.anchor_dx[0], p.anchor_dy[1]) = (0.2, -0.2);
    (p.anchor_dx[2], p.anchor_dy[3]) = (0.1, 0.1);
    let truth = [(0.2, 0.0), (0.0, -0.2), (0.1, 0.0), (0.0, 0.1)];
    let mut c = improved(0.0);
    let run = nozzle_loop_in(&mut c, Coarse::with(p), SECONDS, Order::GaussSeidel);
    let mut worst: f64 = 0.0;
    for (i, (dx, dy)) in truth.iter().enumerate() {
        let found = (
            c.get(&format!("anchor_dx_hat_{}", i + 1)),
            c.get(&format!("anchor_dy_hat_{}", i + 1)),
        );
        worst = worst.max((found.0 - dx).hypot(found.1 - dy));
    }
    println!(
        "identified anchors: worst miss {worst:.3e} m; e_A {:.3e} m",
        run.e_a
    );
    assert!(worst < 1e-3, "{worst}");
    // The unit turns on these anchors; spanned at a level unit the feed-forward holds it off
    // the track (ff_yaw_filter = 0), spanned at its slow yaw (the default) much less.
    let mut level = improved_with(&[("ff_yaw_filter", 0.0)]);
    let mut p = fmu_coarse::params::Params::default();
    (p.anchor_dx[0], p.anchor_dy[1]) = (0.2, -0.2);
    (p.anchor_dx[2], p.anchor_dy[3]) = (0.1, 0.1);
    let flat = nozzle_loop_in(&mut level, Coarse::with(p), SECONDS, Order::GaussSeidel);
    println!(
        "coarse error after 10 s: {:.3e} m at the slow yaw, {:.3e} m level",
        run.e_a_late, flat.e_a_late
    );
    assert!(run.e_a_late < 2e-3, "{}", run.e_a_late);
    assert!(flat.e_a_late > 3.0 * run.e_a_late, "{}", flat.e_a_late);
}
