//! The thesis campaigns on ideal instruments and drives, the sensor budget's and the
//! pre-tension's runs, and a sweep's report (its weakest specifications and figures) from
//! made-up metrics.

use std::time::Duration;

use super::{known, DEFAULTS};
use crate::campaign::budget::FACTORS;
use crate::campaign::catalog::{
    find, RunSpec, DUAL_STAGE, DUAL_STAGE_BEFORE, DUAL_STAGE_REALISTIC,
};
use crate::campaign::setups::ideal;
use crate::campaign::{write_report, Limited, Metrics, RunFailure, RunResult, FIGURES};
use crate::observe::{ErrorStats, SummaryReport};

fn value<'a>(run: &'a RunSpec, component: &str, variable: &str) -> Option<&'a str> {
    run.settings
        .iter()
        .find(|(c, v, _)| c == component && v == variable)
        .map(|(_, _, x)| x.as_str())
}

#[test]
fn the_ideal_instruments_and_drives_are_the_ideal_scenarios_own() {
    let ideal = ideal().unwrap();
    let named: Vec<String> = ideal
        .iter()
        .map(|(c, v, x)| format!("{c}.{v}={x}"))
        .collect();
    assert_eq!(
        named,
        [
            "Sensors.ideal=true",
            "Coarse.motor_tau_max=1e30",
            "Coarse.motor_tau_rate_max=1e30",
            "Coarse.motor_time_constant=0",
            "Coarse.motor_omega_max=1e30",
            "Fine.leg_f_max=1e30",
            "Fine.leg_time_constant=0",
            "Controller.tau_max=20000",
            "Controller.tau_pre_min=2000",
            "Controller.start_delay=0",
        ]
    );
}

#[test]
fn the_thesis_experiments_run_ideal_but_for_the_realistic_dual_stage() {
    let ideal = ideal().unwrap();
    let has_ideal = |r: &RunSpec| ideal.iter().all(|s| r.settings.contains(s));
    let quick = find("quick").unwrap().runs(&mut known()).unwrap();
    assert!(quick.iter().all(has_ideal));
    let thesis = find("thesis").unwrap().runs(&mut known()).unwrap();
    let group = |g: &str| -> Vec<&RunSpec> { thesis.iter().filter(|r| r.group == g).collect() };
    let realistic = group(DUAL_STAGE_REALISTIC);
    assert_eq!(realistic.len(), 9);
    for r in &thesis {
        let touched = ideal
            .iter()
            .any(|(c, v, _)| r.settings.iter().any(|(rc, rv, _)| rc == c && rv == v));
        assert_eq!(touched, r.group != DUAL_STAGE_REALISTIC, "{}", r.name);
        assert_eq!(has_ideal(r), touched, "{}", r.name);
    }
    // The same tracks, speeds and set-ups as the ideal dual stage.
    for (ideal_run, real) in group(DUAL_STAGE).iter().zip(&realistic) {
        let without: Vec<_> = ideal_run
            .settings
            .iter()
            .filter(|s| !ideal.contains(s))
            .cloned()
            .collect();
        assert_eq!(without, real.settings, "{}", real.name);
        // The realistic run waits the start delay at the track's start, the ideal one does not.
        assert_eq!(ideal_run.stop + 1.0, real.stop);
    }
    // What can still be undone of the controller before the improvements.
    for r in group(DUAL_STAGE_BEFORE) {
        assert_eq!(value(r, "Controller", "fine_ff_dynamics"), Some("false"));
        assert_eq!(value(r, "Controller", "f_p_ff_B"), Some("0"));
        assert_eq!(value(r, "Controller", "identify_anchors"), Some("false"));
        assert_eq!(value(r, "Controller", "fine_pi_sampled"), None);
    }
}

#[test]
fn the_sensor_sweep_varies_one_factor_at_a_time_around_the_defaults() {
    let runs = find("sensors").unwrap().runs(&mut known()).unwrap();
    // The run at the defaults and every grid point but the default's.
    let points: usize = FACTORS.iter().map(|f| f.grid.len() - 1).sum();
    assert_eq!(runs.len(), 1 + points);
    assert_eq!(points, 54);
    let defaults = &runs[0];
    assert_eq!(defaults.name, "defaults");
    // The dual-stage group's full story at 0.5 m/s: the same track, disturbances and set-up.
    let thesis = find("thesis").unwrap().runs(&mut known()).unwrap();
    let dual = thesis
        .iter()
        .find(|r| r.name == "realistic dual-stage full_story 0.5")
        .unwrap();
    assert!(dual.settings.iter().all(|s| defaults.settings.contains(s)));
    assert_eq!(defaults.stop, 1.0 + 33.0 / 0.5 + 2.0);
    for (name, v) in [
        ("tracker_noise", "50e-6"),
        ("tracker_latency", "5e-3"),
        ("tracker_rate", "1000"),
        ("encoder_counts", "8192"),
        ("loadcell_noise", "20"),
        ("loadcell_bias", "100"),
    ] {
        assert_eq!(value(defaults, "Sensors", name), Some(v), "{name}");
    }
    assert_eq!(value(defaults, "Coarse", "motor_tau_max"), Some("12e3"));
    assert_eq!(value(defaults, "Controller", "tau_max"), Some("12e3"));
    assert_eq!(
        value(defaults, "Coarse", "motor_time_constant"),
        Some("1e-3")
    );
    assert_eq!(DEFAULTS.len(), FACTORS.len());
    for r in &runs[1..] {
        let f = FACTORS.iter().find(|f| f.name == r.group).unwrap();
        assert_eq!(r.settings.len(), dual.settings.len() + f.targets.len());
        assert!(dual.settings.iter().all(|s| r.settings.contains(s)));
        assert_eq!(r.stop, defaults.stop);
    }
    let noise = FACTORS[0].points(runs.iter());
    assert_eq!(noise.len(), 10);
    assert_eq!(noise[3], (50.0, "defaults".to_string()));
    assert_eq!(noise[0], (5.0, "tracker noise 5 um".to_string()));
    let torque = FACTORS
        .iter()
        .find(|f| f.name == "motor torque limit")
        .unwrap();
    let weak = runs
        .iter()
        .find(|r| r.name == "motor torque limit 9 kN m")
        .unwrap();
    assert_eq!(value(weak, "Coarse", "motor_tau_max"), Some("9e3"));
    assert_eq!(value(weak, "Controller", "tau_max"), Some("9e3"));
    assert_eq!(torque.points(runs.iter()).len(), torque.grid.len());
}

#[test]
fn the_pretension_runs_set_the_controller_and_the_plant_alike() {
    let runs = find("pretension").unwrap().runs(&mut known()).unwrap();
    assert_eq!(runs.len(), 4 * 6 + 4);
    for r in &runs[..24] {
        let level = value(r, "Controller", "tau_pre_min").unwrap();
        assert_eq!(value(r, "Coarse", "tau_pre"), Some(level), "{}", r.name);
        assert_eq!(value(r, "Controller", "speed"), Some("0.5"));
        assert!(r.name.ends_with(&format!(" {level} N m")), "{}", r.name);
    }
    let started = runs
        .iter()
        .find(|r| r.name.ends_with("plant started at its default"))
        .unwrap();
    assert_eq!(value(started, "Controller", "tau_pre_min"), Some("1000"));
    assert_eq!(value(started, "Coarse", "tau_pre"), None);
    let ideal = runs
        .iter()
        .filter(|r| value(r, "Sensors", "ideal").is_some());
    assert_eq!(ideal.count(), 2);
    // The last setting wins: no run may set the level twice (the ideal scenario's floor after
    // the run's), nor take the ideal scenario's start without a delay.
    for r in &runs {
        let set = |v: &str| {
            r.settings
                .iter()
                .filter(|(c, x, _)| c == "Controller" && x == v)
                .count()
        };
        assert_eq!(set("tau_pre_min"), 1, "{}", r.name);
        assert_eq!(set("start_delay"), 0, "{}", r.name);
    }
}

/// A run that succeeded with this max nozzle error (m), the same while printing.
fn measured(spec: RunSpec, nozzle: f64) -> RunResult {
    let e = ErrorStats {
        max: nozzle,
        ..ErrorStats::default()
    };
    RunResult {
        spec,
        outcome: Ok(Metrics {
            summary: SummaryReport {
                coarse_error: Some(e),
                nozzle_error: Some(e),
                nozzle_printing: Some(e),
                peak_tension: Some(1e5),
                slack_events: Some(0),
                simulated: 68.0,
                points: 13601,
                wall: Duration::ZERO,
                failure: None,
            },
            peak_torque: 1e4,
            wind_deflection: None,
            limited: Limited {
                motor: Some(false),
                leg: Some(true),
            },
        }),
        trace: None,
    }
}

#[test]
fn a_sweep_report_states_the_weakest_specification_and_draws_its_figures() {
    let (runs, gallery) = find("sensors").unwrap().plan(&mut known()).unwrap();
    let noise = &FACTORS[0];
    let results: Vec<RunResult> = runs
        .into_iter()
        .map(|spec| {
            // The tracker noise costs 1 um of nozzle error per um; the 9 kN m motors fail.
            let um = (spec.group == noise.name)
                .then(|| spec.name.split(' ').nth(2)?.parse::<f64>().ok())
                .flatten()
                .unwrap_or(50.0);
            if spec.name == "motor torque limit 9 kN m" {
                return RunResult {
                    spec,
                    outcome: Err(RunFailure::Stopped("a cable went slack".into())),
                    trace: None,
                };
            }
            measured(spec, 0.2e-3 + um * 1e-6)
        })
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let report = write_report(dir.path(), "sensors", &results, &gallery, Duration::ZERO).unwrap();
    let text = std::fs::read_to_string(report).unwrap();
    // 200 um gives 0.4 mm, 500 um 0.7 mm: 0.5 mm a third of the way in log10, at
    // 200 * 2.5^(1/3) = 271 um; 1 mm first fails at 1000 um (1.2 mm).
    assert!(
        text.contains(
            "| tracker noise (um) | 5, 10, 20, 50, 70, 100, 200, 500, 1000, 2000 | 50 um: 0.250 \
             mm | 200 um (0.400 mm) | 500 um: 0.700 mm | 271 um | 500 um (0.700 mm) |"
        ),
        "{text}"
    );
    // Strongest first: 15 kN m down to 10 kN m hold, 9 kN m failed, 8 kN m holds again.
    let torque =
        "| motor torque limit (kN m) | 15, 13, 12, 11, 10, 9, 8, 7, 6, 5 | 12 kN m: 0.250 \
                  mm | 10 kN m (0.250 mm); holds again at 8 kN m (0.250 mm) | 9 kN m: FAILED | \
                  - | 10 kN m (0.250 mm); holds again at 8 kN m (0.250 mm) |";
    assert!(text.contains(torque), "{text}");
    assert!(
        text.contains("| encoder counts (counts/rev) | 1048576, 65536, 8192, 4096, 1024, 512"),
        "{text}"
    );
    assert!(
        text.contains("| 256 counts/rev (0.250 mm), the whole grid |"),
        "{text}"
    );
    assert!(text.contains("| motor torque limit 9 kN m | FAILED: stopped: a cable went slack"));
    assert!(text.contains(" | leg | "), "{text}");
    for f in &gallery.figures {
        let png = std::fs::read(dir.path().join(FIGURES).join(&f.file)).unwrap();
        assert!(png.starts_with(b"\x89PNG"), "{}", f.file);
        assert!(
            text.contains(&format!("]({FIGURES}/{})", f.file)),
            "{}",
            f.file
        );
    }
    assert_eq!(gallery.figures.len(), FACTORS.len());
}
