//! The Sensors FMU's inputs (the true plant signals, under the plants' names) and outputs
//! (what the instruments report: the same names with `_meas`, and when each sample was
//! taken).
//!
//! Every output declares that it depends on the inputs of the same instant: with no latency
//! (or `ideal`) an instrument reports the signal it is given, so a master must set the plants'
//! outputs before it reads these.

use fmi_export::Variables;
use printer_physics::cable::NOMINAL_HEIGHT;
use printer_physics::interface::{
    DRUM_ANGLE_MEAS, PLATE_POSE, PLATE_POSE_MEAS, TENSION_MEAS, UNIT_POSE, UNIT_POSE_MEAS,
};

/// The inputs: what the instruments measure.
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Copy, Debug, PartialEq, Variables)]
#[fmi(input)]
pub struct Inputs {
    /// The unit's pose, the target of the unit's tracker.
    #[fmi(table = UNIT_POSE)]
    pub unit: [f64; 6],
    /// The coarse plant's clock.
    #[fmi(name = "time_A", unit = "s", description = "the coarse plant's clock: the time its outputs hold at")]
    pub clock_a: f64,
    /// Drum angles, what the encoders count.
    #[fmi(name = "phi_m", unit = "rad", description = "drum {i} angle")]
    pub drum: [f64; 4],
    /// Cable tensions at the drums, what the load cells weigh.
    #[fmi(name = "tension", unit = "N", description = "cable {i} tension at its drum")]
    pub tension: [f64; 4],
    /// The plate's pose, the target of the platform's tracker.
    #[fmi(table = PLATE_POSE)]
    pub plate: [f64; 6],
    /// The fine plant's clock.
    #[fmi(name = "time_B", unit = "s", description = "the fine plant's clock: the time its outputs hold at")]
    pub clock_b: f64,
}

impl Default for Inputs {
    /// The unit at its nominal height, the plate under it, the drums at rest.
    fn default() -> Self {
        let mut unit = [0.0; 6];
        unit[2] = NOMINAL_HEIGHT;
        Inputs {
            unit,
            clock_a: 0.0,
            drum: [0.0; 4],
            tension: [0.0; 4],
            plate: [0.0; 6],
            clock_b: 0.0,
        }
    }
}

/// The outputs: what the instruments report.
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Variables)]
#[fmi(output)]
pub struct Outputs {
    /// The unit's pose as its tracker reports it.
    #[fmi(table = UNIT_POSE_MEAS, depends = ["unit", "time_A"])]
    pub unit: [f64; 6],
    /// When that sample was taken (s).
    #[fmi(name = "tracker_A_stamp", unit = "s", description = "time the unit tracker's sample shown was taken", depends = ["unit", "time_A"])]
    pub unit_stamp: f64,
    /// Whether it is the newest sample due.
    #[fmi(name = "tracker_A_valid", description = "the unit tracker's newest sample arrived (false while a lost one's predecessor is held)", depends = ["unit", "time_A"])]
    pub unit_valid: bool,
    /// The plate's pose as its tracker reports it.
    #[fmi(table = PLATE_POSE_MEAS, depends = ["plate", "time_B"])]
    pub plate: [f64; 6],
    /// When that sample was taken (s).
    #[fmi(name = "tracker_B_stamp", unit = "s", description = "time the platform tracker's sample shown was taken", depends = ["plate", "time_B"])]
    pub plate_stamp: f64,
    /// Whether it is the newest sample due.
    #[fmi(name = "tracker_B_valid", description = "the platform tracker's newest sample arrived", depends = ["plate", "time_B"])]
    pub plate_valid: bool,
    /// The drum angles as the encoders count them.
    #[fmi(table = DRUM_ANGLE_MEAS, depends = ["phi_m", "time_A"])]
    pub drum: [f64; 4],
    /// When that sample was taken (s).
    #[fmi(name = "encoder_stamp", unit = "s", description = "time the encoders' sample shown was taken", depends = ["phi_m", "time_A"])]
    pub drum_stamp: f64,
    /// The tensions as the load cells weigh them.
    #[fmi(table = TENSION_MEAS, depends = ["tension", "time_A"])]
    pub tension: [f64; 4],
    /// When that sample was taken (s).
    #[fmi(name = "loadcell_stamp", unit = "s", description = "time the load cells' sample shown was taken", depends = ["tension", "time_A"])]
    pub tension_stamp: f64,
    /// This FMU's time when it showed these readings (s).
    #[fmi(name = "frame_time", unit = "s", description = "the time these readings are shown at: a controller that samples at t uses the frame of t")]
    pub frame_time: f64,
}
