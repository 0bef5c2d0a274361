//! The controller's inputs and outputs, with SPEC 7's names: the coarse and fine plants'
//! outputs as inputs under the same names, the commands and the coarse command's terms as
//! outputs, each declared with the inputs it depends on at the same instant.

use fmi_export::{Declare, RealRef, VarHandle};
use printer_physics::interface::{PLATE_POSE, PLATE_RATE, UNIT_POSE};
use serde::{Deserialize, Serialize};

use super::params::{declare_params, Params};
use crate::nominal::Nominal;

/// Handles of the inputs.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct Inputs {
    /// x_A .. psi_A.
    pub pose: [RealRef; 6],
    /// phi_m_1..4.
    pub drum_angle: [RealRef; 4],
    /// omega_m_1..4.
    pub drum_rate: [RealRef; 4],
    /// tension_1..4.
    pub tension: [RealRef; 4],
    /// F_wind_x, F_wind_y.
    pub wind: [RealRef; 2],
    /// x_B .. zeta_B.
    pub plate: [RealRef; 6],
    /// vx_B .. dzeta_B.
    pub plate_rate: [RealRef; 6],
}

/// Handles of the outputs.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct Outputs {
    /// tau_1..4, the total drum torques.
    pub tau: [RealRef; 4],
    /// f_1..6, the leg forces.
    pub force: [RealRef; 6],
    /// x_ref, y_ref.
    pub reference: [RealRef; 2],
    /// e_A, e_B.
    pub error: [RealRef; 2],
    /// tau_pre_i, tau_ff_i, tau_pi_i, tau_hinf_i: the coarse terms.
    pub terms: [[RealRef; 4]; 4],
    /// anchor_dx_hat_i, anchor_dy_hat_i: the identified anchor offsets.
    pub anchor_offsets: [[RealRef; 2]; 4],
}

/// All handles.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct Vars {
    /// Inputs.
    pub inputs: Inputs,
    /// Outputs.
    pub outputs: Outputs,
    /// Parameters.
    pub params: Params,
    /// `track_duration`: how long the reference track takes at the set speed, so a master
    /// knows when to stop without a copy of the track geometry.
    pub track_duration: RealRef,
}

fn indexed<const N: usize>(
    d: &mut Declare,
    prefix: &str,
    mut make: impl FnMut(&mut Declare, String, usize) -> RealRef,
) -> [RealRef; N] {
    std::array::from_fn(|i| make(d, format!("{prefix}_{}", i + 1), i + 1))
}

fn declare_inputs(d: &mut Declare, nominal: &Nominal) -> Inputs {
    let start = |name: &str| match name {
        "z_A" => nominal.z_a,
        "z_B" => nominal.plate_height(),
        _ => 0.0,
    };
    let pose = UNIT_POSE.map(|(n, u, desc)| d.input_real(n, u, start(n), desc));
    let drum_angle = indexed(d, "phi_m", |d, n, i| {
        let desc = format!("drum {i} angle, l_{i} = l_0 - r_m phi_m_{i} (feed-forward 5-76)");
        d.input_real(&n, "rad", 0.0, &desc)
    });
    let drum_rate = indexed(d, "omega_m", |d, n, i| {
        let desc = format!("drum {i} rate (predicts the drum angle for the feed-forward)");
        d.input_real(&n, "rad/s", 0.0, &desc)
    });
    let tension = indexed(d, "tension", |d, n, i| {
        let desc = format!(
            "cable {i} tension at the drum, a load cell (identifies anchor {i}; 0 if unconnected)"
        );
        d.input_real(&n, "N", 0.0, &desc)
    });
    let wind = [("F_wind_x", "x"), ("F_wind_y", "y")].map(|(n, axis)| {
        let desc =
            format!("measured wind force {axis} on the unit (feed-forward; 0 if unconnected)");
        d.input_real(n, "N", 0.0, &desc)
    });
    let plate = PLATE_POSE.map(|(n, u, desc)| d.input_real(n, u, start(n), desc));
    let plate_rate = PLATE_RATE.map(|(n, u, desc)| d.input_real(n, u, 0.0, desc));
    Inputs {
        pose,
        drum_angle,
        drum_rate,
        tension,
        wind,
        plate,
        plate_rate,
    }
}

fn declare_outputs(d: &mut Declare, i: &Inputs) -> Outputs {
    let pose: Vec<&dyn VarHandle> = i.pose.iter().map(|h| h as &dyn VarHandle).collect();
    let ff_in: Vec<&dyn VarHandle> = (i.drum_angle.iter().chain(&i.drum_rate).chain(&i.wind))
        .map(|h| h as &dyn VarHandle)
        .collect();
    let all_coarse: Vec<&dyn VarHandle> = pose.iter().chain(&ff_in).copied().collect();
    let xy: [&dyn VarHandle; 2] = [&i.pose[0], &i.pose[1]];
    let tau = indexed(d, "tau", |d, n, k| {
        let desc =
            format!("drum {k} torque command, tau_pre + tau_hinf + tau_ff + tau_pi, limited");
        let h = d.output_real(&n, "N.m", &desc);
        d.depends(h, &all_coarse);
        h
    });
    let plate_in: Vec<&dyn VarHandle> = (pose.iter().copied())
        .chain(
            i.plate
                .iter()
                .chain(&i.plate_rate)
                .map(|h| h as &dyn VarHandle),
        )
        .collect();
    let force: [RealRef; 6] = std::array::from_fn(|k| {
        let desc = format!("leg {} force command (7-2), positive extends it", k + 1);
        let h = d.output_real(&format!("f_{}", k + 1), "N", &desc);
        d.depends(h, &plate_in);
        h
    });
    let reference = [("x_ref", "x"), ("y_ref", "y")].map(|(n, axis)| {
        let h = d.output_real(n, "m", &format!("reference track {axis} (4-6)"));
        d.depends(h, &[]);
        h
    });
    let e_a = d.output_real("e_A", "m", "coarse error norm |(x_A - x_ref, y_A - y_ref)|");
    d.depends(e_a, &xy);
    let e_b = d.output_real("e_B", "m", "nozzle error norm |(x_B - x_ref, y_B - y_ref)|");
    d.depends(e_b, &[&i.plate[0], &i.plate[1]]);
    let terms = [
        ("tau_pre", "pre-tension (4-3)-(4-9)", Vec::new()),
        ("tau_ff", "feed-forward (5-76)", ff_in.clone()),
        ("tau_pi", "PI (5-1)", pose.clone()),
        ("tau_hinf", "H-infinity (5-4)", xy.to_vec()),
    ]
    .map(|(prefix, what, deps)| {
        indexed(d, prefix, |d, n, k| {
            let h = d.output_real(&n, "N.m", &format!("drum {k} torque: the {what} term"));
            d.depends(h, &deps);
            h
        })
    });
    let anchor_offsets = std::array::from_fn(|i| {
        ["x", "y"].map(|axis| {
            let desc = format!(
                "identified offset {axis} of anchor {} from its nominal position (0 unless \
                 identify_anchors)",
                i + 1
            );
            let h = d.output_real(&format!("anchor_d{axis}_hat_{}", i + 1), "m", &desc);
            d.depends(h, &[]);
            h
        })
    });
    Outputs {
        tau,
        force,
        reference,
        error: [e_a, e_b],
        terms,
        anchor_offsets,
    }
}

/// Declares every variable.
pub fn declare(d: &mut Declare, nominal: &Nominal) -> Vars {
    let inputs = declare_inputs(d, nominal);
    let outputs = declare_outputs(d, &inputs);
    let params = declare_params(d, nominal);
    let track_duration = d.calculated_parameter_real(
        "track_duration",
        "s",
        "duration of the reference track at the set speed, ramps included (4-6)",
    );
    Vars {
        inputs,
        outputs,
        params,
        track_duration,
    }
}
