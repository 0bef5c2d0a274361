//! The campaign `pretension`, thesis recommendation 1: can the pre-tension lower the peak
//! tensions and torques without losing accuracy? The Controller's least pre-tension torque
//! `tau_pre_min` is swept on the four tracks at 0.5 m/s with the realistic instruments and
//! drives, turbulent wind, a seeded misalignment and support deflection, the plant's start
//! pre-tension `Coarse.tau_pre` set alike (so the unit starts in the balance the Controller
//! holds). A group on the full story asks what a lower pre-tension's accuracy depends on:
//! ideal instruments and drives, the feed-forward's stiffness term off, the plant started at
//! its own default start pre-tension (the thesis's) while the Controller holds the lowered
//! floor.

use std::fmt::Write as _;

use super::catalog::{base, full_track, set, spec, RunSpec, Setting, TRACKS};
use super::facts::Facts;
use super::setups::{ideal, misalignments};
use super::variant::DUAL;
use super::{budget, CampaignError, RunResult};

/// The least pre-tension torques swept (N m): the Controller's default among them, the last
/// the thesis's, which the report compares every level with.
pub const LEVELS: [f64; 6] = [500.0, 750.0, 1000.0, 1250.0, 1500.0, 2000.0];
/// The speed of every run (m/s).
const SPEED: f64 = 0.5;
/// The report's group of each track, in [`TRACKS`]' order.
const GROUPS: [&str; 4] = [
    "pre-tension on the spiral (0.5 m/s)",
    "pre-tension on the circle (0.5 m/s)",
    "pre-tension on the square (0.5 m/s)",
    "pre-tension on the full story (0.5 m/s)",
];
/// The group of the full-story runs that vary one assumption at a lowered pre-tension.
pub const DEPENDS: &str = "what a lowered pre-tension's accuracy depends on (full story, 0.5 m/s)";
/// The pre-tension those runs lower to (N m).
const LOWERED: f64 = 1000.0;
/// The Controller's parameters of the ideal scenario that set the thesis's start rather than
/// its instruments and drives.
const THESIS_START: [&str; 2] = ["tau_pre_min", "start_delay"];

/// The name of the run of `track` at `level`.
pub(super) fn name(track: &str, level: f64) -> String {
    format!("{track} {level} N m")
}

/// The settings of `track` with every disturbance and the pre-tension `level` in the
/// Controller and, if `plant`, in the plant's start.
fn settings(track: &str, level: f64, plant: bool) -> Vec<Setting> {
    let mut s = base(track, SPEED, DUAL, true);
    s.push(set("Coarse", "deflection_enabled", true));
    s.extend(misalignments()[budget::SETUP - 1].iter().cloned());
    s.push(set("Controller", "tau_pre_min", level));
    if plant {
        s.push(set("Coarse", "tau_pre", level));
    }
    s
}

/// The campaign's runs: every track at every level, then the full story's dependencies.
pub fn runs(facts: &mut dyn Facts) -> Result<Vec<RunSpec>, CampaignError> {
    let mut runs = Vec::new();
    for (track, group) in TRACKS.into_iter().zip(GROUPS) {
        let stop = full_track(facts, track, SPEED)?;
        for level in LEVELS {
            runs.push(spec(
                group,
                name(track, level),
                settings(track, level, true),
                stop,
            ));
        }
    }
    let track = "full_story";
    let stop = full_track(facts, track, SPEED)?;
    // The ideal scenario also sets the thesis's start (its floor, no start delay); this group
    // varies the instruments and drives only, so the level and the start stay the runs' own.
    let ideal: Vec<Setting> = ideal()?
        .into_iter()
        .filter(|(c, v, _)| !(c == "Controller" && THESIS_START.contains(&v.as_str())))
        .collect();
    let thesis = LEVELS[LEVELS.len() - 1];
    for (level, what, extra, plant) in [
        (LOWERED, "ideal instruments and drives", ideal.clone(), true),
        (thesis, "ideal instruments and drives", ideal, true),
        (
            LOWERED,
            "no stiffness term",
            vec![set("Controller", "ff_stiffness_gain", 0)],
            true,
        ),
        (LOWERED, "plant started at its default", Vec::new(), false),
    ] {
        let mut s = settings(track, level, plant);
        s.extend(extra);
        let run = format!("{}, {what}", name(track, level));
        runs.push(spec(DEPENDS, run, s, stop));
    }
    Ok(runs)
}

/// The report's section: per track, each level's peaks and errors against the thesis's.
pub fn findings(results: &[RunResult]) -> String {
    let mut s = String::from(
        "\n## Peaks and accuracy against the least pre-tension\n\nPer track, each level of \
         `tau_pre_min` (= `Coarse.tau_pre`) against the thesis's (the last level): peak \
         cable tension, peak commanded torque and its ratio to the level (the tension \
         distribution's geometric factor: the far cables at the floor, the near ones pulled \
         up to balance them), max coarse and nozzle error, slack events. A failed run's row \
         says FAILED.\n\n| run | peak tension kN | vs thesis's | peak torque kN m | torque / \
         level | coarse max mm | nozzle max mm | nozzle max while printing mm | slack events \
         |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    let thesis = LEVELS[LEVELS.len() - 1];
    for track in TRACKS {
        let find = |level: f64| {
            results
                .iter()
                .find(|r| r.spec.name == name(track, level))
                .map(|r| r.outcome.as_ref())
        };
        let reference = find(thesis)
            .and_then(Result::ok)
            .and_then(|m| m.summary.peak_tension);
        for level in LEVELS {
            let Some(outcome) = find(level) else {
                continue;
            };
            let Ok(m) = outcome else {
                let _ = writeln!(s, "| {} | FAILED ||||||||", name(track, level));
                continue;
            };
            let e = |x: Option<f64>| x.map_or_else(|| "-".into(), |v| format!("{:.3}", v * 1e3));
            let peak = m.summary.peak_tension;
            let _ = writeln!(
                s,
                "| {} | {} | {} | {:.2} | {:.2} | {} | {} | {} | {} |",
                name(track, level),
                peak.map_or_else(|| "-".into(), |t| format!("{:.1}", t * 1e-3)),
                peak.zip(reference).map_or_else(
                    || "-".into(),
                    |(t, r)| format!("{:+.0} %", (t / r - 1.0) * 1e2)
                ),
                m.peak_torque * 1e-3,
                m.peak_torque / level,
                e(m.summary.coarse_error.map(|e| e.max)),
                e(m.summary.nozzle_error.map(|e| e.max)),
                e(m.nozzle_printing()),
                m.summary
                    .slack_events
                    .map_or_else(|| "-".into(), |n| n.to_string()),
            );
        }
    }
    s
}
