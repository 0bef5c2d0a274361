//! The campaigns: `quick` (the qualitative findings in a few seconds of simulation per
//! run, for the test command) and `thesis` (every experiment of SPEC section 6), each with the
//! figures it draws ([`super::gallery`]).

use fmu_controller::trajectory::{TrackKind, Trajectory};

use super::gallery::{self, Gallery};
use super::{CampaignError, Figure};

/// One run: the printer system with these settings, to this stop time.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSpec {
    /// The report table it belongs to.
    pub group: &'static str,
    /// Unique within the campaign.
    pub name: String,
    /// (component, variable, value), applied after the system description's values.
    pub settings: Vec<(String, String, String)>,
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

/// A named campaign.
#[derive(Debug, Clone, Copy)]
pub struct Campaign {
    /// The name given on the command line.
    pub name: &'static str,
    /// What it runs.
    pub description: &'static str,
    build: fn() -> Result<Vec<RunSpec>, CampaignError>,
    figures: fn(&[RunSpec]) -> Vec<Figure>,
    not_drawn: &'static [(&'static str, &'static str)],
}

impl Campaign {
    /// The campaign's runs, each tracing what its figures draw, and the figures.
    pub fn plan(&self) -> Result<(Vec<RunSpec>, Gallery), CampaignError> {
        let mut runs = (self.build)()?;
        let figures = (self.figures)(&runs);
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
        };
        Ok((runs, gallery))
    }

    /// The campaign's runs (those of [`Campaign::plan`]).
    pub fn runs(&self) -> Result<Vec<RunSpec>, CampaignError> {
        Ok(self.plan()?.0)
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
    },
    Campaign {
        name: "thesis",
        description: "every experiment of SPEC section 6",
        build: thesis,
        figures: gallery::thesis,
        not_drawn: gallery::THESIS_NOT_DRAWN,
    },
];

/// Looks a campaign up by name.
pub fn find(name: &str) -> Option<&'static Campaign> {
    CAMPAIGNS.iter().find(|c| c.name == name)
}

/// A controller configuration: which H-infinity design and which terms are on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variant {
    /// Run names start with it.
    pub label: &'static str,
    /// The Controller's `hinf_design`; `None` leaves the FMU's default, the nominal design.
    pub design: Option<&'static str>,
    /// enable_hinf, enable_ff, enable_pi, enable_fine.
    pub enable: [bool; 4],
}

const fn variant(label: &'static str, design: Option<&'static str>, n: usize) -> Variant {
    // The first n of H-infinity, feed-forward, PI, fine stage: each stage adds one.
    Variant {
        label,
        design,
        enable: [n > 0, n > 1, n > 2, n > 3],
    }
}

/// Thesis section 6-1: the nominal H-infinity design alone.
pub const NOMINAL_HINF: Variant = variant("nominal hinf", Some("nominal"), 1);
/// Section 6-2: the robust design alone.
pub const ROBUST_HINF: Variant = variant("robust hinf", Some("robust"), 1);
/// Section 6-3: the robust design with feed-forward.
pub const ROBUST_FF: Variant = variant("robust hinf+ff", Some("robust"), 2);
/// Section 6-4: the robust design with feed-forward and PI.
pub const ROBUST_FF_PI: Variant = variant("robust hinf+ff+pi", Some("robust"), 3);
/// Feed-forward on the FMU's default (nominal) design: the stages the misalignment,
/// deflection and dual-stage runs build on.
pub const NOMINAL_FF: Variant = variant("nominal hinf+ff", None, 2);
/// [`NOMINAL_FF`] with PI: the coarse stage of the dual-stage runs.
pub const NOMINAL_FF_PI: Variant = variant("nominal hinf+ff+pi", None, 3);
/// [`NOMINAL_FF_PI`] with the fine stage: the dual stage (thesis chapter 8).
pub const DUAL: Variant = variant("nominal hinf+ff+pi+fine", None, 4);

/// The stages of the thesis campaign, run on every track at every speed.
const THESIS_STAGES: [Variant; 6] = [
    NOMINAL_HINF,
    NOMINAL_FF,
    NOMINAL_FF_PI,
    ROBUST_HINF,
    ROBUST_FF,
    ROBUST_FF_PI,
];

/// The stages of the quick campaign. It leaves `hinf_design` at the FMU's default (the
/// nominal design), so its test runs on a Controller of any version.
const QUICK_STAGES: [Variant; 4] = [
    Variant {
        design: None,
        ..NOMINAL_HINF
    },
    NOMINAL_FF,
    NOMINAL_FF_PI,
    DUAL,
];

/// Every coarse term off: the Controller then outputs the pre-tension only.
const OPEN_LOOP: Variant = variant("open-loop", None, 0);

/// The printing speeds of the thesis (m/s).
pub const SPEEDS: [f64; 3] = [0.1, 0.3, 0.5];

/// Time after the reference stops, so the error at the end of the track is seen settling.
const SETTLE: f64 = 2.0;

fn set(c: &str, v: &str, value: impl ToString) -> (String, String, String) {
    (c.into(), v.into(), value.to_string())
}

/// The Controller's name of a track.
pub fn track_name(kind: TrackKind) -> &'static str {
    match kind {
        TrackKind::Spiral => "spiral",
        TrackKind::Circle => "circle",
        TrackKind::Square => "square",
        TrackKind::FullStory => "full_story",
    }
}

/// The settings of a track, speed, controller variant and wind.
fn base(kind: TrackKind, speed: f64, v: Variant, wind: bool) -> Vec<(String, String, String)> {
    let flags = ["enable_hinf", "enable_ff", "enable_pi", "enable_fine"];
    let mut s = vec![
        set("Controller", "trajectory", track_name(kind)),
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

fn spec(
    group: &'static str,
    name: String,
    settings: Vec<(String, String, String)>,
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
fn full_track(name: &str, kind: TrackKind, speed: f64) -> Result<f64, CampaignError> {
    Trajectory::new(kind, speed)
        .map(|t| t.duration() + SETTLE)
        .map_err(|cause| CampaignError::Track {
            run: name.to_string(),
            cause,
        })
}

/// Open and closed loop, each with wind and calm, on the spiral at 0.3 m/s.
fn wind_rejection(stop: f64) -> Vec<RunSpec> {
    let mut runs = Vec::new();
    for (label, v) in [("open-loop", OPEN_LOOP), ("closed-loop", NOMINAL_FF_PI)] {
        let calm = format!("{label} calm");
        let mut windy = spec(
            "wind rejection",
            format!("{label} wind"),
            base(TrackKind::Spiral, 0.3, v, true),
            stop,
        );
        windy.calm_twin = Some(calm.clone());
        windy.keep_path = true;
        let mut still = spec(
            "wind rejection",
            calm,
            base(TrackKind::Spiral, 0.3, v, false),
            stop,
        );
        still.keep_path = true;
        runs.extend([windy, still]);
    }
    runs
}

/// The fixed misalignment of the quick campaign (m). Its runs keep the thesis's nominal
/// geometry ([`NOMINAL_GEOMETRY`]): the feed-forward then works from a wrong cable geometry,
/// which is what the PI's integral action is there for. (With the plant matching the model,
/// or the anchors identified, the feed-forward alone leaves less error than the PI adds.)
/// The Controller's settings of the thesis's geometry: the nominal anchors, the feed-forward
/// spanned at a level unit.
const NOMINAL_GEOMETRY: [(&str, &str); 2] = [("identify_anchors", "false"), ("ff_yaw_filter", "0")];

const QUICK_MISALIGNMENT: [(&str, f64); 3] = [
    ("anchor_dx_1", 0.2),
    ("anchor_dy_2", -0.2),
    ("anchor_dx_3", 0.15),
];

fn quick() -> Result<Vec<RunSpec>, CampaignError> {
    const STOP: f64 = 25.0;
    let mut runs: Vec<RunSpec> = QUICK_STAGES
        .iter()
        .map(|v| {
            spec(
                "controller stages (spiral, 0.3 m/s, wind)",
                format!("{} spiral 0.3", v.label),
                base(TrackKind::Spiral, 0.3, *v, true),
                STOP,
            )
        })
        .collect();
    for v in &QUICK_STAGES[..3] {
        let mut s = base(TrackKind::Spiral, 0.3, *v, true);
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
    Ok(runs)
}

/// SplitMix64: a seeded, dependency-free generator, so the misalignment set-ups are the same
/// on every machine (their values are also listed in the report).
struct SplitMix(u64);

impl SplitMix {
    /// Uniform in [-1, 1).
    fn symmetric(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

/// Seed of the misalignment set-ups.
pub const MISALIGNMENT_SEED: u64 = 9;

/// The group of the misaligned set-ups under the thesis's controller, on the nominal anchors.
pub const MISALIGNED_NOMINAL: &str =
    "misalignment, nominal anchors (the thesis's controller; spiral, 0.5 m/s, 20 s)";
/// The same set-ups with the anchors identified online (`identify_anchors`).
pub const MISALIGNED_IDENTIFIED: &str = "misalignment, identified anchors (spiral, 0.5 m/s, 20 s)";
/// The dual-stage runs with every disturbance.
pub const DUAL_STAGE: &str = "dual stage (wind, misalignment, deflection)";
/// The same runs with the controller before the improvements ([`BEFORE`]).
pub const DUAL_STAGE_BEFORE: &str =
    "dual stage, the controller before the improvements (wind, misalignment, deflection)";

/// The Controller's settings that undo its fine-stage improvements over the thesis (with
/// [`NOMINAL_GEOMETRY`], those of the coarse stage): the fine PI (7-2) integrates the error of
/// `do_step`'s inputs, the fine feed-forward is m (a_ref, g). The derivative term stays:
/// without it the gains (8-1) leave the plate slowly unstable (`fmu-fine/tests/pi_step.rs`).
const BEFORE: [(&str, &str); 2] = [("fine_pi_sampled", "false"), ("fine_ff_dynamics", "false")];

/// The ten seeded set-ups of thesis 6-5-2: each anchor offset uniform in +-0.5 m (rounded to
/// 0.1 mm, so the report's settings reproduce them exactly), as Coarse settings.
fn misalignments() -> Vec<Vec<(String, String, String)>> {
    let mut rng = SplitMix(MISALIGNMENT_SEED);
    (0..10)
        .map(|_| {
            let mut s = Vec::new();
            for i in 1..=4 {
                for axis in ["dx", "dy"] {
                    let offset = (0.5 * rng.symmetric() * 1e4).round() / 1e4;
                    s.push(set("Coarse", &format!("anchor_{axis}_{i}"), offset));
                }
            }
            s
        })
        .collect()
}

fn thesis() -> Result<Vec<RunSpec>, CampaignError> {
    let tracks = [
        TrackKind::Spiral,
        TrackKind::Circle,
        TrackKind::Square,
        TrackKind::FullStory,
    ];
    let mut runs = Vec::new();
    for v in THESIS_STAGES {
        let group = if v.design == Some("robust") {
            "controller stages, robust H-inf design (wind)"
        } else {
            "controller stages, nominal H-inf design (wind)"
        };
        for kind in tracks {
            for speed in SPEEDS {
                let name = format!("{} {} {speed}", v.label, track_name(kind));
                let stop = full_track(&name, kind, speed)?;
                runs.push(spec(group, name, base(kind, speed, v, true), stop));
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
            let mut s = base(TrackKind::Spiral, 0.5, DUAL, true);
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
    let mut s = base(TrackKind::Spiral, 0.3, DUAL, true);
    s.push(set("Coarse", "deflection_enabled", true));
    let stop = full_track("deflection", TrackKind::Spiral, 0.3)?;
    runs.push(spec(
        "support deflection (spiral, 0.3 m/s)",
        "deflection".into(),
        s,
        stop,
    ));
    // Every disturbance at once: each run gets one of the seeded set-ups (1 to 9), with the
    // improved controller (the defaults) and with the controller before the improvements.
    for (group, prefix, before) in [
        (DUAL_STAGE, "dual-stage", false),
        (DUAL_STAGE_BEFORE, "before dual-stage", true),
    ] {
        let mut setup = setups.iter();
        for kind in &tracks[1..] {
            for speed in SPEEDS {
                let name = format!("{prefix} {} {speed}", track_name(*kind));
                let mut s = base(*kind, speed, DUAL, true);
                s.push(set("Coarse", "deflection_enabled", true));
                s.extend(setup.next().into_iter().flatten().cloned());
                if before {
                    let undo = BEFORE.iter().chain(&NOMINAL_GEOMETRY);
                    s.extend(undo.map(|(v, x)| set("Controller", v, x)));
                }
                let stop = full_track(&name, *kind, speed)?;
                runs.push(spec(group, name, s, stop));
            }
        }
    }
    Ok(runs)
}
