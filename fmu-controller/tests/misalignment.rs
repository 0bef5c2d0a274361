//! A misaligned, deflecting support: the controller's improvements over the thesis's against
//! the controller before them, in the printer system with the realistic instruments and
//! drives, on the square at 0.5 m/s.
//!
//! Before: the nominal anchors (`identify_anchors` off), the fine feed-forward m (a_ref, g)
//! (`fine_ff_dynamics` off) and no feed-forward of the base's motion into the leg dampers
//! (`f_p_ff_B = 0`). Improved (the defaults): the anchors identified online from the load
//! cells, the encoders and the unit's tracker, the fine plant's inverse dynamics, and the
//! dampers' pull by the base's motion cancelled.

mod common;

use common::{Hardware, Printer, Run};

/// The first 40 s of the square at 0.5 m/s: the run up +Y, the first corners and sides.
const SECONDS: f64 = 40.0;

/// Anchors off by 0.2 m (drum 1 in x, drum 2 in y) and 0.1 m (drums 3 and 4).
const OFFSETS: [(&str, f64); 4] = [
    ("Coarse.anchor_dx_1", 0.2),
    ("Coarse.anchor_dy_2", -0.2),
    ("Coarse.anchor_dx_3", 0.1),
    ("Coarse.anchor_dy_4", 0.1),
];

/// The true offsets (dx, dy) of each anchor.
const TRUTH: [(f64, f64); 4] = [(0.2, 0.0), (0.0, -0.2), (0.1, 0.0), (0.0, 0.1)];

/// The square at 0.5 m/s on the misaligned anchors, the support rigid or deflecting.
fn misaligned(deflecting: bool) -> Printer {
    let mut p = Printer::new(Hardware::Realistic)
        .track("square", 0.5)
        .set("Coarse.deflection_enabled", deflecting);
    for (target, offset) in OFFSETS {
        p = p.set(target, offset);
    }
    p
}

/// The controller before the improvements.
fn before(p: Printer) -> Printer {
    p.set("Controller.identify_anchors", false)
        .set("Controller.fine_ff_dynamics", false)
        .set("Controller.f_p_ff_B", 0.0)
}

/// Largest errors: coarse, nozzle, nozzle after the first second (past the start transient
/// of a plant that starts away from the equilibrium the controller believes in), coarse
/// after the first ten seconds (past that and the anchors' identification) [m].
fn errors(run: &Run) -> [f64; 4] {
    let (coarse, nozzle) = (run.coarse_error(), run.nozzle_error());
    [
        run.max_from(&coarse, 0.0),
        run.max_from(&nozzle, 0.0),
        run.max_from(&nozzle, 1.0),
        run.max_from(&coarse, 10.0),
    ]
}

#[test]
fn with_a_misaligned_deflecting_support_the_improved_controller_stays_within_1_mm() {
    let old = errors(&before(misaligned(true)).run(SECONDS));
    let new = errors(&misaligned(true).run(SECONDS));
    let undamped = errors(
        &misaligned(true)
            .set("Controller.f_p_ff_B", 0.0)
            .run(SECONDS),
    );
    for (what, e) in [
        ("before", &old),
        ("improved", &new),
        ("f_p_ff_B = 0", &undamped),
    ] {
        println!(
            "square 0.5 m/s, {SECONDS} s, misaligned, deflecting, {what}: e_A {:.3e} m \
             ({:.3e} m after 10 s); e_B {:.3e} m ({:.3e} m after 1 s)",
            e[0], e[3], e[1], e[2]
        );
    }
    // On the nominal anchors the coarse error passes a decimetre, the platform's +-0.1 m
    // stroke, and the nozzle leaves 1 mm, after the start transient too.
    assert!(old[0] > 0.1, "{}", old[0]);
    assert!(old[1] > 0.01 && old[2] > 1.5e-3, "{} {}", old[1], old[2]);
    // On the identified anchors the coarse error stays well inside the stroke (the deflecting
    // anchors move with the tension, which the identification does not model), and the
    // nozzle within 1 mm from the start, closer with the dampers' pull cancelled than
    // without.
    for e in [&new, &undamped] {
        assert!(e[0] < 0.05, "{}", e[0]);
        assert!(e[1] < 1.0e-3, "{}", e[1]);
    }
    assert!(new[1] < undamped[1], "{} vs {}", new[1], undamped[1]);
    assert!(old[1] > 20.0 * new[1], "{} vs {}", old[1], new[1]);
}

#[test]
fn the_misaligned_anchors_are_identified_and_the_feed_forward_follows_the_yaw() {
    // The support rigid: 40 s of the square at 0.5 m/s turn every cable far enough for both
    // components of each offset.
    let anchors: Vec<String> = (1..=4)
        .flat_map(|i| {
            [
                format!("Controller.anchor_dx_hat_{i}"),
                format!("Controller.anchor_dy_hat_{i}"),
            ]
        })
        .collect();
    let names: Vec<&str> = anchors.iter().map(String::as_str).collect();
    let run = misaligned(false).record(&names).run(SECONDS);
    let mut worst: f64 = 0.0;
    for (i, (dx, dy)) in TRUTH.iter().enumerate() {
        let found = (run.last(names[2 * i]), run.last(names[2 * i + 1]));
        worst = worst.max((found.0 - dx).hypot(found.1 - dy));
    }
    let slow_yaw = errors(&run)[3];
    // The unit turns on these anchors; spanned at a level unit the feed-forward holds it off
    // the track (ff_yaw_filter = 0), spanned at its slow yaw (the default) less.
    let level = errors(
        &misaligned(false)
            .set("Controller.ff_yaw_filter", 0.0)
            .run(SECONDS),
    )[3];
    println!(
        "identified anchors: worst miss {worst:.3e} m; coarse error after 10 s: {slow_yaw:.3e} m \
         at the slow yaw, {level:.3e} m level"
    );
    // Within 1 % of the largest offset.
    assert!(worst < 2e-3, "{worst}");
    assert!(slow_yaw < 2e-3, "{slow_yaw}");
    assert!(level > 1.5 * slow_yaw, "{level}");
}
