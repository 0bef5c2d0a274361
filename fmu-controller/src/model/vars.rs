//! The controller's inputs and outputs, with SPEC 7's names: the instruments' readings (the
//! Sensors FMU's outputs, `_meas`, with their time stamps) as inputs, the commands and the
//! coarse command's terms as outputs. No output depends on an input of the same instant: the
//! controller samples at the start of each step and its commands act from the next.

use fmi_export::Variables;
use printer_physics::interface::{DRUM_ANGLE_MEAS, PLATE_POSE_MEAS, TENSION_MEAS, UNIT_POSE_MEAS};
use serde::{Deserialize, Serialize};

use super::params::{Params, ParamsRefs};
use crate::estimate::{Frame, Reading};
use crate::nominal::Nominal;

/// What the instruments show (the Sensors FMU's outputs, under their names).
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Copy, Debug, PartialEq, Variables)]
#[fmi(input)]
pub struct Inputs {
    /// x_A_meas .. psi_A_meas: the unit's tracker.
    #[fmi(table = UNIT_POSE_MEAS)]
    pub unit: [f64; 6],
    /// When the unit's sample was taken \[s\].
    #[fmi(name = "tracker_A_stamp", unit = "s", description = "time the unit tracker's sample was taken (the latency is compensated from it)")]
    pub unit_stamp: f64,
    /// x_B_meas .. zeta_B_meas: the platform's tracker.
    #[fmi(table = PLATE_POSE_MEAS)]
    pub plate: [f64; 6],
    /// When the plate's sample was taken \[s\].
    #[fmi(name = "tracker_B_stamp", unit = "s", description = "time the platform tracker's sample was taken")]
    pub plate_stamp: f64,
    /// phi_m_1_meas .. phi_m_4_meas: the drum encoders \[rad\].
    #[fmi(table = DRUM_ANGLE_MEAS)]
    pub drum: [f64; 4],
    /// When the encoders' sample was taken \[s\].
    #[fmi(name = "encoder_stamp", unit = "s", description = "time the encoders' sample was taken")]
    pub drum_stamp: f64,
    /// tension_1_meas .. tension_4_meas: the load cells \[N\].
    #[fmi(table = TENSION_MEAS)]
    pub tension: [f64; 4],
    /// When the load cells' sample was taken \[s\].
    #[fmi(name = "loadcell_stamp", unit = "s", description = "time the load cells' sample was taken")]
    pub tension_stamp: f64,
    /// When the instruments showed these readings \[s\].
    #[fmi(name = "frame_time", unit = "s", description = "time the instruments showed these readings: the controller samples the frame of each step's start")]
    pub frame_time: f64,
}

impl Default for Inputs {
    /// The unit and the plate at rest at their nominal heights.
    fn default() -> Self {
        let nominal = Nominal::default();
        let mut unit = [0.0; 6];
        unit[2] = nominal.z_a;
        let mut plate = [0.0; 6];
        plate[2] = nominal.plate_height();
        Inputs {
            unit,
            unit_stamp: 0.0,
            plate,
            plate_stamp: 0.0,
            drum: [0.0; 4],
            drum_stamp: 0.0,
            tension: [0.0; 4],
            tension_stamp: 0.0,
            frame_time: 0.0,
        }
    }
}

impl Inputs {
    /// The readings as one frame.
    pub fn frame(&self) -> Frame {
        Frame {
            time: self.frame_time,
            unit: Reading {
                stamp: self.unit_stamp,
                values: self.unit,
            },
            plate: Reading {
                stamp: self.plate_stamp,
                values: self.plate,
            },
            drums: Reading {
                stamp: self.drum_stamp,
                values: self.drum,
            },
            tensions: Reading {
                stamp: self.tension_stamp,
                values: self.tension,
            },
        }
    }
}

/// The identified offset of one anchor from its nominal position.
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, Variables)]
#[fmi(output)]
pub struct AnchorOffset {
    /// x \[m\].
    #[fmi(name = "anchor_dx_hat", unit = "m", description = "identified offset x of anchor {i} from its nominal position (0 unless identify_anchors)")]
    pub dx: f64,
    /// y \[m\].
    #[fmi(name = "anchor_dy_hat", unit = "m", description = "identified offset y of anchor {i} from its nominal position (0 unless identify_anchors)")]
    pub dy: f64,
}

/// The commands, the errors and the coarse command's terms.
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, Variables)]
#[fmi(output)]
pub struct Outputs {
    /// tau_1..4, the total drum torques \[N m\].
    #[fmi(unit = "N.m", description = "drum {i} torque command, tau_pre + tau_hinf + tau_ff + tau_pi, limited")]
    pub tau: [f64; 4],
    /// f_1..6, the leg forces \[N\].
    #[fmi(name = "f", unit = "N", description = "leg {i} force command (7-2), positive extends it")]
    pub force: [f64; 6],
    /// x_ref, y_ref \[m\].
    #[fmi(names = ["x_ref", "y_ref"], unit = "m", descriptions = ["reference track x (4-6)", "reference track y (4-6)"])]
    pub reference: [f64; 2],
    /// e_A \[m\].
    #[fmi(name = "e_A", unit = "m", description = "coarse error norm |(x_A - x_ref, y_A - y_ref)| as the controller estimates it")]
    pub e_a: f64,
    /// e_B \[m\].
    #[fmi(name = "e_B", unit = "m", description = "nozzle error norm |(x_B - x_ref, y_B - y_ref)| as the controller estimates it")]
    pub e_b: f64,
    /// The pre-tension term \[N m\].
    #[fmi(unit = "N.m", description = "drum {i} torque: the pre-tension (4-3)-(4-9) term")]
    pub tau_pre: [f64; 4],
    /// The feed-forward term \[N m\].
    #[fmi(unit = "N.m", description = "drum {i} torque: the feed-forward (5-76) term")]
    pub tau_ff: [f64; 4],
    /// The PI term \[N m\].
    #[fmi(unit = "N.m", description = "drum {i} torque: the PI (5-1) term")]
    pub tau_pi: [f64; 4],
    /// The H-infinity term \[N m\].
    #[fmi(unit = "N.m", description = "drum {i} torque: the H-infinity (5-4) term")]
    pub tau_hinf: [f64; 4],
    /// anchor_dx_hat_i, anchor_dy_hat_i.
    pub anchor_offsets: [AnchorOffset; 4],
    /// The reference moves along the track: the extruder's command.
    #[fmi(description = "the reference moves along the track (from start_delay to start_delay + track_duration): the extruder's command; the nozzle error that counts is the one while printing")]
    pub printing: bool,
}

/// What initialization computes for the master and the campaigns.
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Variables)]
#[fmi(calculated_parameter)]
pub struct Calculated {
    /// How long the reference track takes at the set speed \[s\].
    #[fmi(unit = "s", description = "duration of the reference track at the set speed")]
    pub track_duration: f64,
}

/// All handles.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct Vars {
    /// Inputs.
    pub inputs: InputsRefs,
    /// Outputs.
    pub outputs: OutputsRefs,
    /// Parameters.
    pub params: ParamsRefs,
    /// Calculated parameters.
    pub calculated: CalculatedRefs,
}

impl Vars {
    /// Declares every variable, in value-reference order.
    pub fn declare(d: &mut fmi_export::Declare) -> Self {
        Vars {
            inputs: d.group::<Inputs>(),
            outputs: d.group::<Outputs>(),
            params: d.group::<Params>(),
            calculated: d.group::<Calculated>(),
        }
    }
}
