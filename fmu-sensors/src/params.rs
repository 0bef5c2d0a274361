//! The instruments' parameters (SPEC 7's names), with defaults from the product classes
//! `README.md` names, and their checks.
//!
//! The defaults are no better than the class achieves outdoors at the site's ranges: they are
//! what a prototype would measure with, not what a datasheet promises in a laboratory.

use fmi_export::Variables;
use serde::{Deserialize, Serialize};

/// Longest latency an instrument may have (s): the signal's history is kept that far back.
pub const MAX_LATENCY: f64 = 10.0;

/// Every parameter of the Sensors FMU.
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Variables)]
#[fmi(parameter)]
pub struct Params {
    /// Position noise of both trackers, 1 sigma per axis (m).
    #[fmi(unit = "m", min = 0.0, max = 1.0, description = "laser tracker position noise, 1 sigma per axis (both trackers)")]
    pub tracker_noise: f64,
    /// Orientation noise of both 6-DoF probes, 1 sigma per angle (rad).
    #[fmi(unit = "rad", min = 0.0, max = 1.0, description = "6-DoF probe angle noise, 1 sigma per angle")]
    pub tracker_angle_noise: f64,
    /// Sample rate of the trackers (Hz).
    #[fmi(unit = "Hz", description = "laser tracker sample rate")]
    pub tracker_rate: f64,
    /// Time from a tracker's sample to its arrival at the controller (s).
    #[fmi(unit = "s", min = 0.0, max = MAX_LATENCY, description = "laser tracker latency: a sample arrives this long after it is taken")]
    pub tracker_latency: f64,
    /// Probability that a burst of tracker samples is lost (line of sight broken).
    #[fmi(unit = "1", min = 0.0, max = 0.99, description = "probability that a burst of tracker samples is lost (the last good one is held)")]
    pub tracker_dropout: f64,
    /// Samples per lost burst.
    #[fmi(description = "tracker samples per lost burst")]
    pub tracker_dropout_length: i32,
    /// Counts per revolution of the drum encoders.
    #[fmi(description = "drum encoder counts per revolution (the angle's quantization step is 2 pi / counts)")]
    pub encoder_counts: i32,
    /// Sample rate of the encoders as the controller reads them (Hz).
    #[fmi(unit = "Hz", description = "drum encoder sample rate")]
    pub encoder_rate: f64,
    /// Latency of the encoders (s).
    #[fmi(unit = "s", min = 0.0, max = MAX_LATENCY, description = "drum encoder latency")]
    pub encoder_latency: f64,
    /// Load-cell noise, 1 sigma (N).
    #[fmi(unit = "N", min = 0.0, max = 1e6, description = "load cell noise, 1 sigma")]
    pub loadcell_noise: f64,
    /// Load-cell zero offset, the same on every cell (N).
    #[fmi(unit = "N", description = "load cell bias (zero-point offset), on every cell")]
    pub loadcell_bias: f64,
    /// Sample rate of the load cells (Hz).
    #[fmi(unit = "Hz", description = "load cell sample rate")]
    pub loadcell_rate: f64,
    /// Latency of the load cells (s).
    #[fmi(unit = "s", min = 0.0, max = MAX_LATENCY, description = "load cell latency")]
    pub loadcell_latency: f64,
    /// Seed of every instrument's noise and losses.
    #[fmi(description = "seed of the instruments' noise and losses: same seed, same readings on every platform")]
    pub sensor_seed: i32,
    /// Pass the true signals through unchanged.
    #[fmi(description = "ideal instruments: every output is its input, bit for bit, at the same instant")]
    pub ideal: bool,
    /// Stamp the signals with the plants' clocks.
    #[fmi(description = "time-stamp the plant signals with the plants' clocks time_A and time_B (exact under any master order); false: with this FMU's own time at each step")]
    pub use_plant_clocks: bool,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            tracker_noise: 50e-6,
            tracker_angle_noise: 0.01_f64.to_radians(),
            tracker_rate: 1000.0,
            tracker_latency: 5e-3,
            tracker_dropout: 0.0,
            tracker_dropout_length: 1,
            encoder_counts: 8192,
            encoder_rate: 1000.0,
            encoder_latency: 1e-3,
            loadcell_noise: 20.0,
            loadcell_bias: 100.0,
            loadcell_rate: 1000.0,
            loadcell_latency: 1e-3,
            sensor_seed: 1,
            ideal: false,
            use_plant_clocks: true,
        }
    }
}

/// A parameter the instruments cannot use.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("parameter {name} = {value}: {why}")]
pub struct ParamError {
    /// The parameter's FMI name.
    pub name: &'static str,
    /// Its value.
    pub value: f64,
    /// The rule it breaks.
    pub why: &'static str,
}

impl Params {
    /// Checks the rules the ranges of the model description do not express.
    pub fn validate(&self) -> Result<(), ParamError> {
        let fail = |name, value, why| Err(ParamError { name, value, why });
        for (name, v) in [
            ("tracker_rate", self.tracker_rate),
            ("encoder_rate", self.encoder_rate),
            ("loadcell_rate", self.loadcell_rate),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return fail(name, v, "must be a positive sample rate");
            }
        }
        for (name, v) in [
            ("tracker_noise", self.tracker_noise),
            ("tracker_angle_noise", self.tracker_angle_noise),
            ("loadcell_noise", self.loadcell_noise),
        ] {
            if !(v >= 0.0 && v.is_finite()) {
                return fail(name, v, "must be zero or positive");
            }
        }
        if !self.loadcell_bias.is_finite() {
            return fail("loadcell_bias", self.loadcell_bias, "must be finite");
        }
        if self.encoder_counts <= 0 {
            return fail(
                "encoder_counts",
                f64::from(self.encoder_counts),
                "must be at least 1",
            );
        }
        if self.tracker_dropout_length <= 0 {
            return fail(
                "tracker_dropout_length",
                f64::from(self.tracker_dropout_length),
                "must be at least 1",
            );
        }
        Ok(())
    }
}
