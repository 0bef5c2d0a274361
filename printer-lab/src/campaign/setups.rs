//! The plant and controller set-ups the campaigns perturb: the seeded misalignments of thesis
//! 6-5-2, the quick campaign's fixed one, the Controller's settings that restore the thesis's
//! geometry and its controller before the improvements, and the thesis's ideal instruments and
//! drives.

use super::catalog::{set, Setting};
use super::CampaignError;
use crate::scenario;

/// The Controller's settings of the thesis's geometry: the nominal anchors, the feed-forward
/// spanned at a level unit.
pub(super) const NOMINAL_GEOMETRY: [(&str, &str); 2] =
    [("identify_anchors", "false"), ("ff_yaw_filter", "0")];

/// The fixed misalignment of the quick campaign (m). Its runs keep the thesis's nominal
/// geometry ([`NOMINAL_GEOMETRY`]): the feed-forward then works from a wrong cable geometry,
/// which is what the PI's integral action is there for. (With the plant matching the model,
/// or the anchors identified, the feed-forward alone leaves less error than the PI adds.)
pub(super) const QUICK_MISALIGNMENT: [(&str, f64); 3] = [
    ("anchor_dx_1", 0.2),
    ("anchor_dy_2", -0.2),
    ("anchor_dx_3", 0.15),
];

/// The Controller's settings that undo those of its fine-stage improvements over the thesis
/// that can still be undone (with [`NOMINAL_GEOMETRY`], those of the coarse stage): the fine
/// feed-forward is m (a_ref, g), without the leg damping's pull. The thesis's fine PI
/// integrated the error of the inputs of whichever step the master gave it; a sampled
/// controller integrates that of the frame it samples, so that order dependence has no setting
/// any more. The derivative term stays: without it the gains (8-1) leave the plate slowly
/// unstable (`fmu-fine/tests/pi_step.rs`).
pub(super) const BEFORE: [(&str, &str); 2] = [("fine_ff_dynamics", "false"), ("f_p_ff_B", "0")];

/// The scenario whose settings beyond the default run's are the thesis's assumption of ideal
/// measurement (5-1-1) and ideal drives, and the thesis's start (its pre-tension floor, no
/// start delay).
const IDEAL: &str = "ideal";

/// The thesis's ideal instruments and drives and its start: every setting of the `ideal`
/// scenario that the default scenario (the same run with the realistic instruments and
/// drives) does not make, so the scenario file stays their one source.
pub(super) fn ideal() -> Result<Vec<Setting>, CampaignError> {
    let settings = |name: &str| {
        scenario::find(name)
            .ok_or(CampaignError::NoScenario(name.into()))?
            .settings()
            .map_err(CampaignError::from)
    };
    let default = settings(scenario::DEFAULT_SCENARIO)?;
    Ok(settings(IDEAL)?
        .into_iter()
        .filter(|s| !default.iter().any(|d| d.target == s.target))
        .map(|s| (s.target.component, s.target.variable, s.value))
        .collect())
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

/// The ten seeded set-ups of thesis 6-5-2: each anchor offset uniform in +-0.5 m (rounded to
/// 0.1 mm, so the report's settings reproduce them exactly), as Coarse settings.
pub(super) fn misalignments() -> Vec<Vec<Setting>> {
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
