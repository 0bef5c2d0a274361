//! The campaigns: `quick` (the qualitative findings of the thesis experiments in a few seconds
//! of simulation per run, for the test command), `thesis` (every experiment of SPEC section
//! 6), `sensors` (the instrument and drive budget, [`super::budget`]) and `pretension` (thesis
//! recommendation 1, [`super::pretension`]), each with the figures it draws
//! ([`super::gallery`]) and its findings. A run that drives a whole track stops when the
//! Controller says the track ends ([`Facts::track_end`]), plus a settling time.
//!
//! The quick and thesis campaigns reproduce the thesis's experiments, so they run on its
//! assumption of ideal measurement (5-1-1) and ideal drives, and from its start: its
//! pre-tension floor, the track from t = 0 ([`ideal`]); only the thesis campaign's group
//! [`DUAL_STAGE_REALISTIC`] runs the same dual-stage runs with the realistic instruments and
//! drives and the Controller's own start (its floor and start delay), the system's defaults.

use super::facts::Facts;
use super::gallery::{self, Gallery};
use super::setups::{ideal, misalignments, BEFORE, NOMINAL_GEOMETRY, QUICK_MISALIGNMENT};
use super::variant::{Variant, DUAL, NOMINAL_FF_PI, OPEN_LOOP, QUICK_STAGES, THESIS_STAGES};
use super::{budget, pretension, said, CampaignError, Figure, RunResult};

/// (component, variable, value), applied after the system description's values.
pub type Setting = (String, String, String);

/// One run: the printer system with these settings, to this stop time.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSpec {
    /// The report table it belongs to.
    pub group: &'static str,
    /// Unique within the campaign.
    pub name: String,
    /// Its settings, in the order they are applied.
    pub settings: Vec<Setting>,
    /// Stop time (s).
    pub stop: f64,
    /// The run without wind that this one's wind deflection is measured against: the wind
    /// rejection figure is the largest distance between the two coarse positions, which holds
    /// whether or not the controller tracks the reference at all (open loop it does not).
    pub calm_twin: Option<String>,
    /// Whether the coarse position is kept for a twin comparison.
    pub keep_path: bool,
    /// The outputs kept (decimated, [`super::trace::TRACE_EVERY`]) for the figures that draw
    /// this run; empty for the runs no figure draws, which then keep no history at all.
    pub trace: Vec<&'static str>,
}

/// The runs of a campaign.
type Build = fn(&mut dyn Facts) -> Result<Vec<RunSpec>, CampaignError>;
/// The figures of a campaign, drawn from its runs.
type Draw = fn(&[RunSpec], &mut dyn Facts) -> Result<Vec<Figure>, CampaignError>;
/// The report's section of a campaign's findings, from its results.
pub type Findings = fn(&[RunResult]) -> String;

/// A named campaign.
#[derive(Debug, Clone, Copy)]
pub struct Campaign {
    /// The name given on the command line.
    pub name: &'static str,
    /// What it runs.
    pub description: &'static str,
    build: Build,
    figures: Draw,
    not_drawn: &'static [(&'static str, &'static str)],
    findings: Findings,
}

impl Campaign {
    /// The campaign's runs, each tracing what its figures draw, and the figures; what they
    /// need of the printer system (track durations, anchors) comes from `facts`.
    pub fn plan(&self, facts: &mut dyn Facts) -> Result<(Vec<RunSpec>, Gallery), CampaignError> {
        let mut runs = (self.build)(facts)?;
        let figures = (self.figures)(&runs, facts)?;
        for run in &mut runs {
            for channel in figures.iter().flat_map(|f| f.channels(&run.name)) {
                if !run.trace.contains(&channel) {
                    run.trace.push(channel);
                }
            }
        }
        let gallery = Gallery {
            figures,
            not_drawn: self.not_drawn,
            findings: self.findings,
        };
        Ok((runs, gallery))
    }

    /// The campaign's runs (those of [`Campaign::plan`]).
    pub fn runs(&self, facts: &mut dyn Facts) -> Result<Vec<RunSpec>, CampaignError> {
        Ok(self.plan(facts)?.0)
    }
}

/// The campaigns `orchestrator campaign NAME` accepts.
pub const CAMPAIGNS: &[Campaign] = &[
    Campaign {
        name: "quick",
        description:
            "spiral at 0.3 m/s for 25 s: each controller stage, fine stage, wind rejection",
        build: quick,
        figures: gallery::quick,
        not_drawn: &[],
        findings: said::thesis_says,
    },
    Campaign {
        name: "thesis",
        description: "every experiment of SPEC section 6",
        build: thesis,
        figures: gallery::thesis,
        not_drawn: gallery::THESIS_NOT_DRAWN,
        findings: said::thesis_says,
    },
    Campaign {
        name: "sensors",
        description: "instrument and drive budget: one factor at a time on the full story at \
                      0.5 m/s with wind, misalignment and deflection",
        build: budget::runs,
        figures: gallery::sensors,
        not_drawn: &[],
        findings: budget::findings,
    },
    Campaign {
        name: "pretension",
        description: "least pre-tension torque on the four tracks at 0.5 m/s: peak tensions \
                      and torques against accuracy",
        build: pretension::runs,
        figures: gallery::pretension,
        not_drawn: &[],
        findings: pretension::findings,
    },
];

/// Looks a campaign up by name.
pub fn find(name: &str) -> Option<&'static Campaign> {
    CAMPAIGNS.iter().find(|c| c.name == name)
}

/// The printing speeds of the thesis (m/s).
pub const SPEEDS: [f64; 3] = [0.1, 0.3, 0.5];

/// The Controller's reference tracks (its `trajectory` values), in the thesis's order.
pub const TRACKS: [&str; 4] = ["spiral", "circle", "square", "full_story"];

/// Time after the reference stops, so the error at the end of the track is seen settling.
const SETTLE: f64 = 2.0;

/// A setting of `c.v`.
pub(super) fn set(c: &str, v: &str, value: impl ToString) -> Setting {
    (c.into(), v.into(), value.to_string())
}

/// The settings of a track, speed, controller variant and wind.
pub(super) fn base(track: &str, speed: f64, v: Variant, wind: bool) -> Vec<Setting> {
    let flags = ["enable_hinf", "enable_ff", "enable_pi", "enable_fine"];
    let mut s = vec![
        set("Controller", "trajectory", track),
        set("Controller", "speed", speed),
        set("Coarse", "wind_mode", if wind { "model" } else { "off" }),
    ];
    s.extend(
        flags
            .iter()
            .zip(v.enable)
            .map(|(f, on)| set("Controller", f, on)),
    );
    s.extend(v.design.map(|d| set("Controller", "hinf_design", d)));
    s
}

pub(super) fn spec(
    group: &'static str,
    name: String,
    settings: Vec<Setting>,
    stop: f64,
) -> RunSpec {
    RunSpec {
        group,
        name,
        settings,
        stop,
        calm_twin: None,
        keep_path: false,
        trace: Vec::new(),
    }
}

/// The whole track at `speed`, plus the settling time.
pub(super) fn full_track(
    facts: &mut dyn Facts,
    track: &'static str,
    speed: f64,
) -> Result<f64, CampaignError> {
    Ok(facts.track_end(track, speed)? + SETTLE)
}

/// [`full_track`] for a run with the thesis's start (the `ideal` scenario's): the track from
/// t = 0, without the system's start delay.
fn thesis_track(
    facts: &mut dyn Facts,
    track: &'static str,
    speed: f64,
) -> Result<f64, CampaignError> {
    Ok(full_track(facts, track, speed)? - facts.parameter("Controller", "start_delay")?)
}

/// Open and closed loop, each with wind and calm, on the spiral at 0.3 m/s.
fn wind_rejection(stop: f64) -> Vec<RunSpec> {
    let mut runs = Vec::new();
    for (label, v) in [("open-loop", OPEN_LOOP), ("closed-loop", NOMINAL_FF_PI)] {
        let calm = format!("{label} calm");
        let mut windy = spec(
            "wind rejection",
            format!("{label} wind"),
            base("spiral", 0.3, v, true),
            stop,
        );
        windy.calm_twin = Some(calm.clone());
        windy.keep_path = true;
        let mut still = spec("wind rejection", calm, base("spiral", 0.3, v, false), stop);
        still.keep_path = true;
        runs.extend([windy, still]);
    }
    runs
}

fn quick(_facts: &mut dyn Facts) -> Result<Vec<RunSpec>, CampaignError> {
    const STOP: f64 = 25.0;
    let mut runs: Vec<RunSpec> = QUICK_STAGES
        .iter()
        .map(|v| {
            spec(
                "controller stages (spiral, 0.3 m/s, wind)",
                format!("{} spiral 0.3", v.label),
                base("spiral", 0.3, *v, true),
                STOP,
            )
        })
        .collect();
    for v in &QUICK_STAGES[..3] {
        let mut s = base("spiral", 0.3, *v, true);
        s.extend(QUICK_MISALIGNMENT.iter().map(|(v, x)| set("Coarse", v, x)));
        s.extend(
            NOMINAL_GEOMETRY
                .iter()
                .map(|(v, x)| set("Controller", v, x)),
        );
        runs.push(spec(
            "controller stages, misaligned anchors, the thesis's nominal geometry (spiral, \
             0.3 m/s, wind)",
            format!("{} misaligned", v.label),
            s,
            STOP,
        ));
    }
    runs.extend(wind_rejection(STOP));
    with_ideal(runs)
}

/// `runs` on the thesis's ideal instruments and drives, from the thesis's start.
fn with_ideal(mut runs: Vec<RunSpec>) -> Result<Vec<RunSpec>, CampaignError> {
    let ideal = ideal()?;
    for r in &mut runs {
        r.settings.extend(ideal.iter().cloned());
    }
    Ok(runs)
}

/// The group of the misaligned set-ups under the thesis's controller, on the nominal anchors.
pub const MISALIGNED_NOMINAL: &str =
    "misalignment, nominal anchors (the thesis's controller; spiral, 0.5 m/s, 20 s)";
/// The same set-ups with the anchors identified online (`identify_anchors`).
pub const MISALIGNED_IDENTIFIED: &str = "misalignment, identified anchors (spiral, 0.5 m/s, 20 s)";
/// The dual-stage runs with every disturbance.
pub const DUAL_STAGE: &str = "dual stage (wind, misalignment, deflection)";
/// The same runs with the controller before the improvements.
pub const DUAL_STAGE_BEFORE: &str =
    "dual stage, the controller before the improvements (wind, misalignment, deflection)";
/// The dual-stage runs with the realistic instruments and drives (the system's defaults).
pub const DUAL_STAGE_REALISTIC: &str =
    "dual stage with the realistic instruments and drives (wind, misalignment, deflection)";

fn thesis(facts: &mut dyn Facts) -> Result<Vec<RunSpec>, CampaignError> {
    let mut runs = Vec::new();
    for v in THESIS_STAGES {
        let group = if v.design == Some("robust") {
            "controller stages, robust H-inf design (wind)"
        } else {
            "controller stages, nominal H-inf design (wind)"
        };
        for track in TRACKS {
            for speed in SPEEDS {
                let name = format!("{} {track} {speed}", v.label);
                let stop = thesis_track(facts, track, speed)?;
                runs.push(spec(group, name, base(track, speed, v, true), stop));
            }
        }
    }
    runs.extend(wind_rejection(30.0));
    let setups = misalignments();
    for (nominal, group, suffix) in [
        (true, MISALIGNED_NOMINAL, ""),
        (false, MISALIGNED_IDENTIFIED, " identified"),
    ] {
        for (k, offsets) in setups.iter().enumerate() {
            let mut s = base("spiral", 0.5, DUAL, true);
            s.extend(offsets.iter().cloned());
            if nominal {
                s.extend(
                    NOMINAL_GEOMETRY
                        .iter()
                        .map(|(v, x)| set("Controller", v, x)),
                );
            }
            let name = format!("set-up {}{suffix}", k + 1);
            runs.push(spec(group, name, s, 20.0));
        }
    }
    let mut s = base("spiral", 0.3, DUAL, true);
    s.push(set("Coarse", "deflection_enabled", true));
    let stop = thesis_track(facts, "spiral", 0.3)?;
    runs.push(spec(
        "support deflection (spiral, 0.3 m/s)",
        "deflection".into(),
        s,
        stop,
    ));
    // Every disturbance at once: each run gets one of the seeded set-ups (1 to 9), with the
    // improved controller (the defaults) and with the controller before the improvements, on
    // the thesis's ideal instruments and drives; then the improved controller again with the
    // realistic ones.
    let mut runs = with_ideal(runs)?;
    for (group, prefix, before, realistic) in [
        (DUAL_STAGE, "dual-stage", false, false),
        (DUAL_STAGE_BEFORE, "before dual-stage", true, false),
        (DUAL_STAGE_REALISTIC, "realistic dual-stage", false, true),
    ] {
        let mut setup = setups.iter();
        let mut group_runs = Vec::new();
        for track in &TRACKS[1..] {
            for speed in SPEEDS {
                let name = format!("{prefix} {track} {speed}");
                let mut s = base(track, speed, DUAL, true);
                s.push(set("Coarse", "deflection_enabled", true));
                s.extend(setup.next().into_iter().flatten().cloned());
                if before {
                    let undo = BEFORE.iter().chain(&NOMINAL_GEOMETRY);
                    s.extend(undo.map(|(v, x)| set("Controller", v, x)));
                }
                let stop = if realistic {
                    full_track(facts, track, speed)?
                } else {
                    thesis_track(facts, track, speed)?
                };
                group_runs.push(spec(group, name, s, stop));
            }
        }
        runs.extend(if realistic {
            group_runs
        } else {
            with_ideal(group_runs)?
        });
    }
    Ok(runs)
}
