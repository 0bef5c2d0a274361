//! The coarse stage's inputs, outputs and calculated parameters, each variable declared on its
//! field (SPEC 7's names; the parameters are [`crate::params::Params`]' fields).
//!
//! The pose and rate names come from `printer_physics::interface`, the one table the fine
//! stage and the controller also declare them from.

use fmi_export::Variables;
use printer_physics::interface::{UNIT_POSE, UNIT_RATE};

/// What the controller (and the wind, when external) sets before each step.
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Copy, Debug, PartialEq, Variables)]
#[fmi(input)]
pub struct Inputs {
    /// Drum torques (N m), start 2000 each: the pre-tension at the origin.
    #[fmi(unit = "N.m", description = "drum torque (3-6); positive winds cable in")]
    pub tau: [f64; 4],
    /// Wind speed (m/s).
    #[fmi(unit = "m/s", description = "wind speed, used when wind_mode = external")]
    pub wind_speed: f64,
    /// Wind direction from +Y (rad).
    #[fmi(unit = "rad", description = "wind direction from +Y (4-10), (4-11), used when wind_mode = external")]
    pub wind_direction: f64,
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            tau: [2000.0; 4],
            wind_speed: 0.0,
            wind_direction: 0.0,
        }
    }
}

/// What the plant reports after each step.
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Variables)]
#[fmi(output)]
pub struct Outputs {
    /// x_A .. psi_A.
    #[fmi(table = UNIT_POSE)]
    pub pose: [f64; 6],
    /// vx_A .. dpsi_A.
    #[fmi(table = UNIT_RATE)]
    pub rate: [f64; 6],
    /// Drum angles (rad).
    #[fmi(unit = "rad", description = "drum angle; cable length l = l_0 - r_m phi_m")]
    pub phi_m: [f64; 4],
    /// Drum rates (rad/s).
    #[fmi(unit = "rad/s", description = "drum angular velocity")]
    pub omega_m: [f64; 4],
    /// Cable tensions at the drums (N).
    #[fmi(unit = "N", description = "cable tension at the drum, t_m of (3-6) (0 when slack)")]
    pub tension: [f64; 4],
    /// Horizontal cable tensions (N).
    #[fmi(name = "H", unit = "N", description = "horizontal cable tension of the catenary (3-13) (0 when slack)")]
    pub horizontal: [f64; 4],
    /// Mid-span sags (m).
    #[fmi(unit = "m", description = "mid-span sag of the cable below its chord (3-9)")]
    pub sag: [f64; 4],
    /// Support deflections (m).
    #[fmi(unit = "m", description = "support deflection of the anchor along its cable, towards the unit (0 when off)")]
    pub deflection: [f64; 4],
    /// Wind force on the unit (N).
    #[fmi(names = ["F_wind_x", "F_wind_y"], unit = "N", descriptions = ["wind force x at the centre of mass (4-10)", "wind force y at the centre of mass (4-11)"], depends = ["wind_speed", "wind_direction"])]
    pub f_wind: [f64; 2],
    /// Wind speed acting on the unit (m/s).
    #[fmi(name = "wind_speed_actual", unit = "m/s", description = "wind speed acting on the unit (model, input or 0)", depends = ["wind_speed"])]
    pub wind_now: f64,
    /// Crane cable tension (N).
    #[fmi(name = "crane_tension", unit = "N", description = "crane cable tension")]
    pub crane: f64,
    /// A cable went slack in the last step.
    #[fmi(description = "a cable was slack during the last step (it then carries no force)")]
    pub slack: bool,
    /// The plant's clock (s).
    #[fmi(name = "time_A", unit = "s", description = "the time these outputs hold at: a time stamp for the instruments, whatever order a master steps the FMUs in")]
    pub clock: f64,
    /// Torques the drum motors deliver (N m).
    #[fmi(unit = "N.m", description = "torque the drum motor delivers: its command after the drive's lag and limits")]
    pub motor_torque: [f64; 4],
    /// A motor limit cut in during the last step.
    #[fmi(description = "a drum motor's torque, slew-rate or speed limit cut in during the last step")]
    pub motor_limited: bool,
}

/// The start equilibrium, computed at initialization.
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Variables)]
#[fmi(calculated_parameter)]
pub struct Equilibrium {
    /// Drum torques that hold the unit at rest (N m).
    #[fmi(unit = "N.m", description = "drum torque of the start equilibrium (holds the unit at rest)")]
    pub tau_eq: [f64; 4],
    /// Cable tensions of the start equilibrium (N).
    #[fmi(unit = "N", description = "cable tension of the start equilibrium")]
    pub tension_eq: [f64; 4],
}

#[cfg(test)]
mod tests {
    use fmi_export::{Declare, Values};

    use crate::params::Params;

    #[test]
    fn every_parameter_is_declared_once_with_its_default() {
        let mut d = Declare::new();
        let refs = d.group::<Params>();
        let table = d.finish().expect("valid table");
        let v = Values::from_table(&table);
        assert_eq!(v.read(&refs), Ok(Params::default()));
        for name in [
            "anchor_dx_1",
            "anchor_dy_4",
            "deflection_enabled",
            "wind_mode",
            "wind_seed",
            "wind_mean",
            "x_A_start",
            "y_A_start",
        ] {
            assert!(table.by_name(name).is_some(), "{name}");
        }
    }

    #[test]
    fn an_unknown_wind_mode_is_refused_by_name() {
        let mut d = Declare::new();
        let refs = d.group::<Params>();
        let mut v = Values::from_table(&d.finish().expect("valid table"));
        v.set_string(refs.wind_mode.text(), "hurricane");
        assert_eq!(
            v.read(&refs).unwrap_err().to_string(),
            "parameter wind_mode: `hurricane` is not one of off, model, external"
        );
    }
}
