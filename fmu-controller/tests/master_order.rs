//! The Controller's results under the master's orders: Gauss-Seidel (the plants, then the
//! instruments, then the Controller), Jacobi (every FMU from the same inputs, libcosim's),
//! and Gauss-Seidel with the Controller first; the default scenario (the spiral at 0.3 m/s
//! in turbulent wind, every controller term on), 60 s, the printer system in-process.
//!
//! A sampled controller reads at do_step(t) the frame the instruments show at t, and its
//! commands act from t + h, so what it sees and what it commands cannot depend on the order
//! the master calls it in. What can differ is the plants' own coupling: the fine plant takes
//! the coarse plant's pose as its base, at t + h from a Gauss-Seidel master that stepped the
//! coarse plant first, at t from a Jacobi one; and an instrument whose latency is shorter
//! than a step (the encoders' and the load cells' 1 ms) cannot be given the plant's newest
//! instant by a Jacobi master, so it shows the sample before.

mod common;

use common::{Hardware, Printer, Run};
use cosim::master::Algorithm;

/// The default run's length [s].
const SECONDS: f64 = 60.0;

/// The instruments' readings: the frames the Controller samples.
fn frames(group: &str) -> Vec<String> {
    let names = |list: &[&str]| list.iter().map(|n| format!("Sensors.{n}")).collect();
    match group {
        "unit" => names(&[
            "x_A_meas",
            "y_A_meas",
            "z_A_meas",
            "phi_A_meas",
            "theta_A_meas",
            "psi_A_meas",
            "tracker_A_stamp",
        ]),
        "plate" => names(&[
            "x_B_meas",
            "y_B_meas",
            "z_B_meas",
            "alpha_B_meas",
            "beta_B_meas",
            "zeta_B_meas",
            "tracker_B_stamp",
        ]),
        "drums" => names(&[
            "phi_m_1_meas",
            "phi_m_2_meas",
            "phi_m_3_meas",
            "phi_m_4_meas",
            "encoder_stamp",
        ]),
        "cells" => names(&[
            "tension_1_meas",
            "tension_2_meas",
            "tension_3_meas",
            "tension_4_meas",
            "loadcell_stamp",
        ]),
        "frame" => names(&["frame_time"]),
        "torques" => (1..=4).map(|i| format!("Controller.tau_{i}")).collect(),
        "forces" => (1..=6).map(|i| format!("Controller.f_{i}")).collect(),
        "coarse" => ["Coarse.x_A", "Coarse.y_A", "Coarse.psi_A"]
            .map(String::from)
            .to_vec(),
        _ => unreachable!("{group}"),
    }
}

const GROUPS: [&str; 8] = [
    "unit", "plate", "drums", "cells", "frame", "torques", "forces", "coarse",
];

/// The default scenario, recording every group.
fn default_run(p: Printer) -> Printer {
    let all: Vec<String> = GROUPS.iter().flat_map(|g| frames(g)).collect();
    let names: Vec<&str> = all.iter().map(String::as_str).collect();
    p.scenario("spiral-wind").record(&names)
}

/// Largest difference of the group's channels between two runs, and whether every value is
/// the same bit for bit.
fn compare(a: &Run, b: &Run, group: &str) -> (f64, bool) {
    let (mut worst, mut same) = (0.0_f64, true);
    for name in frames(group) {
        for (x, y) in a.channel(&name).iter().zip(b.channel(&name)) {
            worst = worst.max((x - y).abs());
            same &= x.to_bits() == y.to_bits();
        }
    }
    (worst, same)
}

/// Largest distance between the nozzle's positions of two runs at the same instant [m].
fn nozzle_apart(a: &Run, b: &Run) -> f64 {
    let (xa, ya, xb, yb) = (
        a.channel("Fine.x_B"),
        a.channel("Fine.y_B"),
        b.channel("Fine.x_B"),
        b.channel("Fine.y_B"),
    );
    (0..xa.len())
        .map(|k| (xa[k] - xb[k]).hypot(ya[k] - yb[k]))
        .fold(0.0, f64::max)
}

fn report(what: &str, a: &Run, b: &Run) {
    for group in GROUPS {
        let (worst, same) = compare(a, b, group);
        println!("{what}: {group}: largest difference {worst:.3e}, bit for bit {same}");
    }
    println!(
        "{what}: nozzle max {:.3e} m vs {:.3e} m, trajectories apart by {:.3e} m",
        a.max_nozzle(),
        b.max_nozzle(),
        nozzle_apart(a, b)
    );
}

/// The bound on how far apart the nozzle's trajectories under two masters may be [m]: a
/// third of the 1.5 mm the base moves in the one step by which the coupling's exchange
/// differs (v h at 0.3 m/s), which the fine loop rejects.
const APART: f64 = 0.5e-3;

/// Under either master the nozzle stays within 1 mm, and the two trajectories within
/// [`APART`] of each other.
fn assert_nozzles_within_1_mm_and_close(a: &Run, b: &Run) {
    for run in [a, b] {
        assert!(run.max_nozzle() < 1e-3, "{}", run.max_nozzle());
    }
    let apart = nozzle_apart(a, b);
    assert!(apart < APART, "{apart}");
}

#[test]
fn gauss_seidel_and_jacobi_give_the_controller_the_same_frames_and_the_nozzle_within_1_mm() {
    let gs = default_run(Printer::new(Hardware::Realistic)).run(SECONDS);
    let jacobi = default_run(Printer::new(Hardware::Realistic))
        .algorithm(Algorithm::Jacobi)
        .run(SECONDS);
    report("Gauss-Seidel vs Jacobi", &gs, &jacobi);
    // The frames are shown at the same instants with the trackers' samples of the same
    // instants (their 5 ms latency is a whole step).
    for stamp in ["frame_time", "tracker_A_stamp", "tracker_B_stamp"] {
        let name = format!("Sensors.{stamp}");
        assert_eq!(gs.channel(&name), jacobi.channel(&name), "{stamp}");
    }
    // The encoders and the load cells (1 ms) show under Jacobi the sample of the plant's
    // last report, 4 ms older than the one a Gauss-Seidel master hands over in time.
    for stamp in ["encoder_stamp", "loadcell_stamp"] {
        let name = format!("Sensors.{stamp}");
        let (a, b) = (gs.channel(&name), jacobi.channel(&name));
        for k in 1..a.len() {
            assert!(
                (a[k] - b[k] - 0.004).abs() < 1e-12,
                "{stamp} at {}",
                gs.time()[k]
            );
        }
    }
    // That older sample is all that separates the coarse loops.
    let (coarse, _) = compare(&gs, &jacobi, "coarse");
    assert!(coarse < APART, "{coarse}");
    assert_nozzles_within_1_mm_and_close(&gs, &jacobi);
}

#[test]
fn with_latencies_of_a_step_the_coarse_loop_is_the_same_bit_for_bit_under_either_master() {
    // Encoders and load cells 5 ms late like the trackers: every instrument can be given the
    // sample it shows by either master, and nothing the coarse loop reads or commands
    // differs. The plate's readings and the leg forces differ by the plants' coupling alone.
    let late = |p: Printer| {
        default_run(p)
            .set("Sensors.encoder_latency", 0.005)
            .set("Sensors.loadcell_latency", 0.005)
    };
    let gs = late(Printer::new(Hardware::Realistic)).run(SECONDS);
    let jacobi = late(Printer::new(Hardware::Realistic))
        .algorithm(Algorithm::Jacobi)
        .run(SECONDS);
    report("late instruments, Gauss-Seidel vs Jacobi", &gs, &jacobi);
    for group in ["frame", "unit", "drums", "cells", "torques", "coarse"] {
        let (worst, same) = compare(&gs, &jacobi, group);
        assert!(same, "{group}: {worst:e}");
    }
    let name = "Sensors.tracker_B_stamp";
    assert_eq!(gs.channel(name), jacobi.channel(name));
    assert_nozzles_within_1_mm_and_close(&gs, &jacobi);
}

#[test]
fn gauss_seidel_with_the_controller_first_keeps_the_nozzle_within_1_mm() {
    // The Controller steps first: the plants then take the commands it issued for t + h over
    // the step from t, one step earlier than under the other orders.
    let plants_first = default_run(Printer::new(Hardware::Realistic)).run(SECONDS);
    let controller_first = default_run(Printer::new(Hardware::Realistic))
        .controller_first()
        .run(SECONDS);
    report(
        "plants first vs Controller first",
        &plants_first,
        &controller_first,
    );
    let name = "Sensors.frame_time";
    assert_eq!(plants_first.channel(name), controller_first.channel(name));
    assert_nozzles_within_1_mm_and_close(&plants_first, &controller_first);
}
