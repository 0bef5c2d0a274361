//! The campaign catalog (names, stop times, twins, the seeded misalignments, the controller
//! variants), the figure gallery against it, and a report whose figures' runs failed. The
//! printer system's figures come from [`Known`] here; `tests/campaign.rs` reads the real ones.

use std::time::Duration;

use cosim::master::Ports;
use cosim::observe::{Observer, TIME};

use super::catalog::{
    find, RunSpec, CAMPAIGNS, DUAL_STAGE, DUAL_STAGE_BEFORE, MISALIGNED_IDENTIFIED,
    MISALIGNED_NOMINAL, TRACKS,
};
use super::facts::Facts;
use super::figure::{Curve, Figure, PanelSpec};
use super::trace::tracer;
use super::{
    write_report, CampaignError, Gallery, Limited, Metrics, RunFailure, RunResult, FIGURES,
};
use crate::observe::Summary;

/// Track lengths (m) at which [`Known`] puts the durations, and its anchors (m): round values
/// that show where they end up.
const LENGTHS: [f64; 4] = [39.0, 22.0, 27.0, 33.0];
const ANCHORS: [[f64; 2]; 4] = [[-4.0, -3.0], [-4.0, 3.0], [4.0, 3.0], [4.0, -3.0]];

/// The Controller's start delay [`Known`] gives (s).
const START_DELAY: f64 = 1.0;

/// Facts known in advance: a track ends the start delay and its length over the speed after
/// the start.
struct Known {
    asked: Vec<(&'static str, f64)>,
}

impl Facts for Known {
    fn track_end(&mut self, track: &'static str, speed: f64) -> Result<f64, CampaignError> {
        self.asked.push((track, speed));
        let i = TRACKS.iter().position(|t| *t == track).unwrap();
        Ok(START_DELAY + LENGTHS[i] / speed)
    }
    fn nominal_anchors(&mut self) -> Result<[[f64; 2]; 4], CampaignError> {
        Ok(ANCHORS)
    }
    fn parameter(&mut self, component: &str, variable: &str) -> Result<f64, CampaignError> {
        let name = format!("{component}.{variable}");
        if name == "Controller.start_delay" {
            return Ok(START_DELAY);
        }
        Ok(DEFAULTS
            .iter()
            .find(|(n, _)| *n == name)
            .unwrap_or_else(|| panic!("no default of {name}"))
            .1)
    }
}

/// The defaults [`Known`] gives the swept parameters (SI units).
const DEFAULTS: [(&str, f64); 8] = [
    ("Sensors.tracker_noise", 50e-6),
    ("Sensors.tracker_latency", 5e-3),
    ("Sensors.tracker_rate", 1000.0),
    ("Sensors.encoder_counts", 8192.0),
    ("Sensors.loadcell_noise", 20.0),
    ("Sensors.loadcell_bias", 100.0),
    ("Coarse.motor_tau_max", 12000.0),
    ("Coarse.motor_time_constant", 1e-3),
];

fn known() -> Known {
    Known { asked: Vec::new() }
}

#[test]
fn campaigns_have_unique_run_names_and_positive_stop_times() {
    for c in CAMPAIGNS {
        let runs = c.runs(&mut known()).unwrap();
        for (i, r) in runs.iter().enumerate() {
            assert!(
                runs[i + 1..].iter().all(|o| o.name != r.name),
                "{} twice",
                r.name
            );
            assert!(r.stop > 0.0, "{}", r.name);
            if let Some(twin) = &r.calm_twin {
                assert!(
                    runs.iter().any(|o| &o.name == twin && o.keep_path),
                    "{twin}"
                );
            }
        }
    }
    let mut facts = known();
    assert_eq!(find("quick").unwrap().runs(&mut facts).unwrap().len(), 11);
    assert!(
        facts.asked.is_empty(),
        "the quick campaign's runs have fixed stop times"
    );
    // 6 stages x 4 tracks x 3 speeds, 4 wind runs, 10 set-ups on the nominal and 10 on the
    // identified anchors, 1 deflection, 9 dual-stage with the improved controller, 9 with
    // the one before, 9 with the improved one and the realistic instruments and drives.
    let thesis = find("thesis").unwrap().runs(&mut facts).unwrap();
    assert_eq!(thesis.len(), 124);
    assert!(find("hurricane").is_none());
    // A whole track runs for the Controller's duration plus 2 s to settle, after the start
    // delay where the run keeps it.
    let stop = |name: &str| thesis.iter().find(|r| r.name == name).unwrap().stop;
    assert_eq!(stop("nominal hinf circle 0.3"), 22.0 / 0.3 + 2.0);
    assert_eq!(stop("dual-stage full_story 0.5"), 33.0 / 0.5 + 2.0);
    assert_eq!(stop("deflection"), 39.0 / 0.3 + 2.0);
    assert_eq!(
        stop("realistic dual-stage full_story 0.5"),
        1.0 + 33.0 / 0.5 + 2.0
    );
    assert_eq!(stop("set-up 3"), 20.0);
}

fn design(run: &RunSpec) -> Option<&str> {
    run.settings
        .iter()
        .find(|(c, v, _)| c == "Controller" && v == "hinf_design")
        .map(|(_, _, x)| x.as_str())
}

#[test]
fn only_the_chapter_6_stages_choose_an_hinf_design() {
    let quick = find("quick").unwrap().runs(&mut known()).unwrap();
    assert!(quick.iter().all(|r| design(r).is_none()), "quick sets none");
    for r in find("thesis").unwrap().runs(&mut known()).unwrap() {
        let expected = if r.name.starts_with("nominal hinf ") {
            Some("nominal")
        } else if r.name.starts_with("robust ") {
            Some("robust")
        } else {
            None
        };
        assert_eq!(design(&r), expected, "{}", r.name);
    }
}

#[test]
fn misalignments_are_seeded_and_within_half_a_metre() {
    let offsets = |runs: &[RunSpec]| -> Vec<f64> {
        runs.iter()
            .flat_map(|r| r.settings.iter())
            .filter(|(_, v, _)| v.starts_with("anchor_d"))
            .map(|(_, _, x)| x.parse().unwrap())
            .collect()
    };
    let runs = find("thesis").unwrap().runs(&mut known()).unwrap();
    let group =
        |g: &str| -> Vec<RunSpec> { runs.iter().filter(|r| r.group == g).cloned().collect() };
    let a = offsets(&group(MISALIGNED_NOMINAL));
    assert_eq!(a.len(), 80);
    // The same ten set-ups under the identification, and the first nine in the dual stage.
    assert_eq!(a, offsets(&group(MISALIGNED_IDENTIFIED)));
    assert_eq!(a[..72], offsets(&group(DUAL_STAGE)));
    assert_eq!(a[..72], offsets(&group(DUAL_STAGE_BEFORE)));
    // Seeded: the same on every call.
    assert_eq!(
        offsets(&runs),
        offsets(&find("thesis").unwrap().runs(&mut known()).unwrap())
    );
    assert!(a.iter().all(|x: &f64| x.abs() <= 0.5));
    assert!(a.iter().any(|x| x.abs() > 0.4), "spread over the range");
}

#[test]
fn figures_draw_runs_of_their_campaign_and_only_those_runs_keep_a_trace() {
    for c in CAMPAIGNS {
        let (runs, gallery) = c.plan(&mut known()).unwrap();
        assert!(!gallery.figures.is_empty(), "{}", c.name);
        for (i, f) in gallery.figures.iter().enumerate() {
            assert!(f.file.ends_with(".png"), "{}", f.file);
            assert!(
                gallery.figures[i + 1..].iter().all(|o| o.file != f.file),
                "{} twice",
                f.file
            );
            for name in f.runs() {
                let run = runs.iter().find(|r| r.name == name);
                let run = run.unwrap_or_else(|| panic!("{}: no run {name}", f.file));
                assert!(f.channels(name).iter().all(|c| run.trace.contains(c)));
            }
        }
        for r in &runs {
            let drawn = gallery.figures.iter().any(|f| f.runs().contains(&&*r.name));
            assert_eq!(drawn, !r.trace.is_empty(), "{}", r.name);
        }
    }
    let (runs, gallery) = find("thesis").unwrap().plan(&mut known()).unwrap();
    // Fig. 6-14 draws the system's nominal anchors and each set-up's offsets from them.
    let locations = gallery.figures.iter().find(|f| f.thesis == "6-14").unwrap();
    let points: Vec<&Vec<[f64; 2]>> = locations.panels[0]
        .curves
        .iter()
        .filter_map(|c| match c {
            Curve::Points { xy, .. } => Some(xy),
            _ => None,
        })
        .collect();
    assert_eq!(points[0], &ANCHORS.to_vec());
    let first = runs.iter().find(|r| r.name == "set-up 1").unwrap();
    let dx_1: f64 = first
        .settings
        .iter()
        .find(|s| s.1 == "anchor_dx_1")
        .unwrap()
        .2
        .parse()
        .unwrap();
    assert_eq!(points[1][0][0], ANCHORS[0][0] + dx_1);
    // 6-1 to 6-15, 6-17, 8-2 to 8-5, and 8-2 to 8-4 again with the controller before the
    // improvements and with the realistic instruments and drives; 6-16 is a schematic.
    assert_eq!(gallery.figures.len(), 26);
    assert_eq!(gallery.not_drawn[0].0, "6-16");
    // The runs of the stage tables, the misaligned set-ups and the wind twins that no figure
    // draws keep no trace.
    let traced = runs.iter().filter(|r| !r.trace.is_empty()).count();
    assert_eq!(traced, 65, "of {} runs", runs.len());
}

/// A run of `name` with a trace of e_A = t over 1 s, as a campaign run would leave it.
fn traced_run(name: &str) -> RunResult {
    let mut out = vec![Ports {
        real: vec![0.0],
        real_names: vec!["e_A".into()],
        ..Ports::default()
    }];
    let mut tracer = tracer(&["e_A"], 201);
    tracer.start(&["Controller".into()], &out).unwrap();
    for k in 0..=200 {
        let t = f64::from(k) * 0.005;
        out[0].real[0] = 1e-3 * t;
        tracer.record(t, &out).unwrap();
    }
    RunResult {
        spec: spec(name),
        outcome: Ok(Metrics {
            summary: Summary::new().report(),
            peak_torque: 0.0,
            wind_deflection: None,
            limited: Limited::default(),
        }),
        trace: Some(tracer.into_series()),
    }
}

fn spec(name: &str) -> RunSpec {
    RunSpec {
        group: "g",
        name: name.into(),
        settings: Vec::new(),
        stop: 1.0,
        calm_twin: None,
        keep_path: false,
        trace: vec!["e_A"],
    }
}

/// A figure of `output` of `run` over time.
fn error_figure(file: &str, run: &str, output: &'static str) -> Figure {
    Figure {
        file: file.into(),
        thesis: "6-2",
        title: "error".into(),
        caption: "The error.".into(),
        panels: vec![PanelSpec {
            title: String::new(),
            axes: ("t [s]", "e_A [mm]"),
            curves: vec![Curve::Trace {
                label: "e_A".into(),
                run: run.into(),
                x: TIME,
                y: output,
                scale: 1e3,
            }],
            equal_axes: false,
            log_axes: (false, false),
        }],
    }
}

#[test]
fn a_figure_whose_run_failed_is_a_line_in_the_report_and_the_others_are_drawn() {
    let dir = tempfile::tempdir().unwrap();
    let failed = RunResult {
        spec: spec("bad"),
        outcome: Err(RunFailure::Setup("unknown variable hinf_design".into())),
        trace: None,
    };
    let results = [traced_run("good"), failed];
    let gallery = Gallery {
        figures: vec![
            error_figure("good.png", "good", "e_A"),
            error_figure("bad.png", "bad", "e_A"),
            error_figure("missing.png", "good", "sag_1"),
        ],
        not_drawn: &[("6-16", "a schematic")],
        findings: |_| "\n## Findings of the test\n".into(),
    };
    // A file of an earlier campaign is not left to pass for this one's.
    std::fs::create_dir_all(dir.path().join(FIGURES)).unwrap();
    std::fs::write(dir.path().join(FIGURES).join("bad.png"), b"old").unwrap();
    let report = write_report(dir.path(), "test", &results, &gallery, Duration::ZERO).unwrap();
    let text = std::fs::read_to_string(report).unwrap();
    assert!(text.contains("![error](figures/good.png)"), "{text}");
    assert!(text.contains("\n## Findings of the test\n"), "{text}");
    assert!(
        text.contains("- error (`bad.png`) is not drawn: run(s) bad failed."),
        "{text}"
    );
    assert!(
        text.contains("- error (`missing.png`) is not drawn: run good has no output sag_1."),
        "{text}"
    );
    assert!(
        text.contains("- Fig. 6-16 is not drawn: a schematic."),
        "{text}"
    );
    let figures = dir.path().join(FIGURES);
    assert!(std::fs::read(figures.join("good.png"))
        .unwrap()
        .starts_with(b"\x89PNG"));
    assert!(!figures.join("bad.png").exists());
    assert!(!figures.join("missing.png").exists());
}

mod sweeps;
