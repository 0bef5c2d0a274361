//! The accuracy goal: the nozzle within 1 mm on all four tracks at 0.1, 0.3 and 0.5 m/s, in
//! turbulent wind, with the anchors misaligned by up to 0.5 m, the support deflecting, the
//! realistic instruments and drives, and more than one set of seeds (wind, instrument noise
//! and misalignment each differ between the set-ups). The printer system in-process, each
//! track from its start to a second after its end.
//!
//! Judged, as the campaigns judge it, while the Controller's `printing` is on: a misaligned
//! set-up starts with the controller's pre-tension off the plant's balance, and the
//! transient it costs passes while the reference still rests at the track's start
//! (`start_delay`), before the extruder starts.

mod common;

use common::{Hardware, Printer};
use fmu_controller::trajectory::{TrackKind, Trajectory};

/// The Controller's default `start_delay` [s], which these runs keep.
const START_DELAY: f64 = 1.0;

/// One set of seeds: the wind's, the instruments' and the misalignment (anchor_dx_i,
/// anchor_dy_i) [m].
struct Setup {
    wind_seed: i32,
    sensor_seed: i32,
    dx: [f64; 4],
    dy: [f64; 4],
}

/// Two set-ups whose anchors are off by up to 0.5 m in each axis, in different directions.
const SETUPS: [Setup; 2] = [
    Setup {
        wind_seed: 1,
        sensor_seed: 1,
        dx: [0.5, -0.32, 0.21, -0.47],
        dy: [-0.41, 0.36, -0.5, 0.12],
    },
    Setup {
        wind_seed: 7,
        sensor_seed: 4,
        dx: [-0.28, 0.5, -0.44, 0.09],
        dy: [0.33, -0.15, 0.48, -0.5],
    },
];

/// Runs every track at `speed` on set-up `k`; asserts the goal and prints each run's figures.
fn goal(speed: f64, k: usize) {
    let s = &SETUPS[k];
    let mut failed = Vec::new();
    for kind in TrackKind::ALL {
        let track = kind.name();
        let duration =
            START_DELAY + Trajectory::new(kind, speed).expect("in range").duration() + 1.0;
        let mut p = Printer::new(Hardware::Realistic)
            .track(track, speed)
            .set("Controller.enable_hinf", true)
            .set("Coarse.wind_mode", "model")
            .set("Coarse.wind_seed", s.wind_seed)
            .set("Coarse.deflection_enabled", true)
            .set("Sensors.sensor_seed", s.sensor_seed);
        for i in 0..4 {
            p = p
                .set(&format!("Coarse.anchor_dx_{}", i + 1), s.dx[i])
                .set(&format!("Coarse.anchor_dy_{}", i + 1), s.dy[i]);
        }
        let run = p.run(duration);
        let (coarse, nozzle) = (run.max_coarse(), run.nozzle_error());
        let first = run
            .channel("Controller.printing")
            .iter()
            .position(|p| *p != 0.0);
        let starts = first.map(|i| run.time()[i]);
        assert!(
            starts.is_some_and(|t| (t - START_DELAY).abs() < 1e-9),
            "{starts:?}"
        );
        let (start_up, printing) = (run.max_from(&nozzle, 0.0), run.max_printing(&nozzle));
        println!(
            "set-up {k}, {track} at {speed} m/s, {duration:.0} s: coarse max {:.2} mm, \
             nozzle max {:.3} mm, while printing {:.3} mm",
            coarse * 1e3,
            start_up * 1e3,
            printing * 1e3
        );
        // The coarse stage keeps the unit inside the platform's +-0.1 m compensation range;
        // the fine stage holds the nozzle within the requirement while it prints, and within
        // twice that while it waits at the start.
        if !(coarse < 0.1 && printing <= 1e-3 && start_up <= 2e-3) {
            failed.push(format!(
                "{track}: coarse {coarse} m, nozzle {start_up} m ({printing} m while printing)"
            ));
        }
    }
    assert!(failed.is_empty(), "set-up {k} at {speed} m/s: {failed:?}");
}

#[test]
fn the_nozzle_stays_within_1_mm_at_0_1_m_s_set_up_0() {
    goal(0.1, 0);
}

#[test]
fn the_nozzle_stays_within_1_mm_at_0_1_m_s_set_up_1() {
    goal(0.1, 1);
}

#[test]
fn the_nozzle_stays_within_1_mm_at_0_3_m_s() {
    goal(0.3, 0);
    goal(0.3, 1);
}

#[test]
fn the_nozzle_stays_within_1_mm_at_0_5_m_s() {
    goal(0.5, 0);
    goal(0.5, 1);
}
