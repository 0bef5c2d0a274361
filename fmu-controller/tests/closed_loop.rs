//! The closed-loop tests of the coarse stage: the printer system in-process (the Controller
//! reading the instruments, the fine stage off), no wind.

mod common;

use common::{Hardware, Printer};
use fmu_controller::trajectory::{TrackKind, Trajectory};

/// The coarse stage alone on `track` at `speed` [m/s].
fn coarse_only(hardware: Hardware, track: &str, speed: f64) -> Printer {
    Printer::new(hardware)
        .track(track, speed)
        .set("Controller.enable_fine", false)
}

/// The whole of `kind` at `speed`, with a second of rest after it [s].
fn duration(kind: TrackKind, speed: f64) -> f64 {
    Trajectory::new(kind, speed).expect("in range").duration() + 1.0
}

#[test]
fn pi_and_feed_forward_track_the_circle_within_half_a_millimetre_and_far_better_than_pi_alone() {
    let duration = duration(TrackKind::Circle, 0.1);
    for hardware in [Hardware::Ideal, Hardware::Realistic] {
        let on = coarse_only(hardware, "circle", 0.1).run(duration);
        let off = coarse_only(hardware, "circle", 0.1)
            .set("Controller.enable_ff", false)
            .run(duration);
        let (lo, hi) = on.torque_range();
        println!(
            "{hardware:?}, circle 0.1 m/s, {duration:.1} s: PI + FF max e_A = {:.3e} m \
             (torques {lo:.0}..{hi:.0} N m); PI alone {:.3e} m",
            on.max_coarse(),
            off.max_coarse()
        );
        // The thesis's PI alone: the coarse accuracy of the order of centimetres (6-1).
        assert!(
            off.max_coarse() > 0.01 && off.max_coarse() < 0.05,
            "PI alone: {} m",
            off.max_coarse()
        );
        // With the feed-forward, well under the nozzle's 1 mm whatever the instruments.
        assert!(on.max_coarse() < 0.5e-3, "PI + FF: {} m", on.max_coarse());
        assert!(
            off.max_coarse() > 100.0 * on.max_coarse(),
            "FF off {} m vs on {} m",
            off.max_coarse(),
            on.max_coarse()
        );
        // Every cable stays pulled: no torque command reaches the lower limit of 0 N m.
        assert!(
            lo > 1000.0 && off.torque_range().0 > 1000.0,
            "{lo} {}",
            off.torque_range().0
        );
    }
}

#[test]
fn the_literal_5_76_is_unstable_at_the_5_ms_step() {
    // Why `ff_lookahead` and `ff_stiffness_gain` exist: the stiffness term at the angles of the
    // sampling instant, with unit gain, feeds the drums back with the cables' stiffness, a
    // loop the 5 ms hold destabilizes.
    // Unstable: the error grows past 5 cm, or the plants give up on the growing motion
    // before the 20 s are over.
    let run = |literal: bool| {
        let mut p = coarse_only(Hardware::Ideal, "circle", 0.1);
        if literal {
            p = p
                .set("Controller.ff_lookahead", 0.0)
                .set("Controller.ff_stiffness_gain", 1.0);
        }
        let (run, failed) = p.attempt(20.0, |_, slave| slave);
        (run.max_coarse(), failed)
    };
    let ((literal, failed), (shipped, fine)) = (run(true), run(false));
    println!(
        "circle, 20 s: max e_A {literal:.3e} m literal (5-76) ({failed:?}), {shipped:.3e} m as \
         shipped"
    );
    assert!(fine.is_none(), "{fine:?}");
    assert!(failed.is_some() || literal > 0.05, "{literal}");
    assert!(
        failed.is_some() || literal > 100.0 * shipped,
        "{literal} vs {shipped}"
    );
}

#[test]
fn the_full_story_at_0_5_m_s_stays_within_5_mm_with_every_cable_pulled() {
    // The track that runs closest to the anchors, where the cables are shortest and stiffest.
    let duration = duration(TrackKind::FullStory, 0.5);
    let run = coarse_only(Hardware::Realistic, "full_story", 0.5).run(duration);
    let (lo, hi) = run.torque_range();
    println!(
        "full story 0.5 m/s: PI + FF max e_A = {:.3e} m (torques {lo:.0}..{hi:.0} N m)",
        run.max_coarse()
    );
    assert!(run.max_coarse() < 0.005, "{}", run.max_coarse());
    // Every torque above half the pre-tension's floor (tau_pre_min, 1250 N m).
    assert!(lo > 625.0, "{lo}");
}
