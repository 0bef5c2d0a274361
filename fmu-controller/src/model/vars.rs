//! The controller's inputs and outputs, with SPEC 7's names: the coarse and fine plants'
//! outputs as inputs under the same names, the commands and the coarse command's terms as
//! outputs, each declared on its field with the inputs it depends on at the same instant.

use fmi_export::Variables;
use printer_physics::interface::{PLATE_POSE, PLATE_RATE, UNIT_POSE};
use serde::{Deserialize, Serialize};

use super::params::{Params, ParamsRefs};
use crate::nominal::Nominal;

/// The measurements: the plants' outputs, under their names.
#[derive(Clone, Copy, Debug, PartialEq, Variables)]
#[fmi(input)]
pub struct Inputs {
    /// x_A .. psi_A.
    #[fmi(table = UNIT_POSE)]
    pub pose: [f64; 6],
    /// phi_m_1..4 \[rad\].
    #[fmi(
        name = "phi_m",
        unit = "rad",
        description = "drum {i} angle, l_{i} = l_0 - r_m phi_m_{i} (feed-forward 5-76)"
    )]
    pub drum_angle: [f64; 4],
    /// omega_m_1..4 \[rad/s\].
    #[fmi(
        name = "omega_m",
        unit = "rad/s",
        description = "drum {i} rate (predicts the drum angle for the feed-forward)"
    )]
    pub drum_rate: [f64; 4],
    /// tension_1..4 \[N\].
    #[fmi(
        unit = "N",
        description = "cable {i} tension at the drum, a load cell (identifies anchor {i}; 0 if unconnected)"
    )]
    pub tension: [f64; 4],
    /// F_wind_x, F_wind_y \[N\].
    #[fmi(
        names = ["F_wind_x", "F_wind_y"],
        unit = "N",
        descriptions = [
            "measured wind force x on the unit (feed-forward; 0 if unconnected)",
            "measured wind force y on the unit (feed-forward; 0 if unconnected)",
        ]
    )]
    pub wind: [f64; 2],
    /// x_B .. zeta_B.
    #[fmi(table = PLATE_POSE)]
    pub plate: [f64; 6],
    /// vx_B .. dzeta_B.
    #[fmi(table = PLATE_RATE)]
    pub plate_rate: [f64; 6],
}

impl Default for Inputs {
    /// The unit and the plate at rest at their nominal heights.
    fn default() -> Self {
        let nominal = Nominal::default();
        let mut pose = [0.0; 6];
        pose[2] = nominal.z_a;
        let mut plate = [0.0; 6];
        plate[2] = nominal.plate_height();
        Inputs {
            pose,
            drum_angle: [0.0; 4],
            drum_rate: [0.0; 4],
            tension: [0.0; 4],
            wind: [0.0; 2],
            plate,
            plate_rate: [0.0; 6],
        }
    }
}

/// The identified offset of one anchor from its nominal position.
#[derive(Clone, Copy, Debug, Default, PartialEq, Variables)]
#[fmi(output)]
pub struct AnchorOffset {
    /// x \[m\].
    #[fmi(
        name = "anchor_dx_hat",
        unit = "m",
        description = "identified offset x of anchor {i} from its nominal position (0 unless identify_anchors)"
    )]
    pub dx: f64,
    /// y \[m\].
    #[fmi(
        name = "anchor_dy_hat",
        unit = "m",
        description = "identified offset y of anchor {i} from its nominal position (0 unless identify_anchors)"
    )]
    pub dy: f64,
}

/// The commands, the errors and the coarse command's terms.
#[derive(Clone, Copy, Debug, Default, PartialEq, Variables)]
#[fmi(output)]
pub struct Outputs {
    /// tau_1..4, the total drum torques \[N m\].
    #[fmi(
        unit = "N.m",
        description = "drum {i} torque command, tau_pre + tau_hinf + tau_ff + tau_pi, limited",
        depends = ["pose", "phi_m", "omega_m", "wind"]
    )]
    pub tau: [f64; 4],
    /// f_1..6, the leg forces \[N\].
    #[fmi(
        name = "f",
        unit = "N",
        description = "leg {i} force command (7-2), positive extends it",
        depends = ["pose", "plate", "plate_rate"]
    )]
    pub force: [f64; 6],
    /// x_ref, y_ref \[m\].
    #[fmi(
        names = ["x_ref", "y_ref"],
        unit = "m",
        descriptions = ["reference track x (4-6)", "reference track y (4-6)"]
    )]
    pub reference: [f64; 2],
    /// e_A \[m\].
    #[fmi(
        name = "e_A",
        unit = "m",
        description = "coarse error norm |(x_A - x_ref, y_A - y_ref)|",
        depends = ["x_A", "y_A"]
    )]
    pub e_a: f64,
    /// e_B \[m\].
    #[fmi(
        name = "e_B",
        unit = "m",
        description = "nozzle error norm |(x_B - x_ref, y_B - y_ref)|",
        depends = ["x_B", "y_B"]
    )]
    pub e_b: f64,
    /// The pre-tension term \[N m\].
    #[fmi(
        unit = "N.m",
        description = "drum {i} torque: the pre-tension (4-3)-(4-9) term"
    )]
    pub tau_pre: [f64; 4],
    /// The feed-forward term \[N m\].
    #[fmi(
        unit = "N.m",
        description = "drum {i} torque: the feed-forward (5-76) term",
        depends = ["phi_m", "omega_m", "wind"]
    )]
    pub tau_ff: [f64; 4],
    /// The PI term \[N m\].
    #[fmi(
        unit = "N.m",
        description = "drum {i} torque: the PI (5-1) term",
        depends = ["pose"]
    )]
    pub tau_pi: [f64; 4],
    /// The H-infinity term \[N m\].
    #[fmi(
        unit = "N.m",
        description = "drum {i} torque: the H-infinity (5-4) term",
        depends = ["x_A", "y_A"]
    )]
    pub tau_hinf: [f64; 4],
    /// anchor_dx_hat_i, anchor_dy_hat_i.
    pub anchor_offsets: [AnchorOffset; 4],
}

/// What initialization computes for the master and the campaigns.
#[derive(Clone, Copy, Debug, Default, PartialEq, Variables)]
#[fmi(calculated_parameter)]
pub struct Calculated {
    /// How long the reference track takes at the set speed \[s\].
    #[fmi(
        unit = "s",
        description = "duration of the reference track at the set speed"
    )]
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
