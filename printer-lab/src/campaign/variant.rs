//! The controller variants the campaigns compare: which H-infinity design and which terms are
//! on, as the stages of thesis chapter 6 add them one by one.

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
pub(super) const THESIS_STAGES: [Variant; 6] = [
    NOMINAL_HINF,
    NOMINAL_FF,
    NOMINAL_FF_PI,
    ROBUST_HINF,
    ROBUST_FF,
    ROBUST_FF_PI,
];

/// The stages of the quick campaign. It leaves `hinf_design` at the FMU's default (the
/// nominal design), so its test runs on a Controller of any version.
pub(super) const QUICK_STAGES: [Variant; 4] = [
    Variant {
        design: None,
        ..NOMINAL_HINF
    },
    NOMINAL_FF,
    NOMINAL_FF_PI,
    DUAL,
];

/// Every coarse term off: the Controller then outputs the pre-tension only.
pub(super) const OPEN_LOOP: Variant = variant("open-loop", None, 0);
