//! The fine stage's inputs and outputs, and the platform's dimensions as parameters, each
//! variable declared on its field (SPEC 7's names; the other parameters are
//! [`crate::params::Params`]' fields).
//!
//! The unit's and the plate's pose names come from `printer_physics::interface`, the one table
//! the coarse stage and the controller also declare them from.

use fmi_export::Variables;
use printer_physics::cable::NOMINAL_HEIGHT;
use printer_physics::interface::{PLATE_POSE, PLATE_RATE, UNIT_POSE};
use printer_physics::platform::{base_points, nominal_plate_pose, BasePose, Geometry};

use crate::params::Params;
use printer_physics::platform_dynamics::holding_forces;

/// [`Geometry`] as FMU parameters: `printer_physics` knows no FMI, so this mirror declares its
/// fields (and converts field by field, so the two cannot drift apart).
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Copy, Debug, PartialEq, Variables)]
#[fmi(parameter, remote = Geometry)]
pub struct GeometryParams {
    /// r_A.
    #[fmi(name = "r_A", unit = "m", description = "base-plate radius (the printing unit's)")]
    pub r_a: f64,
    /// sigma_A.
    #[fmi(name = "sigma_A", unit = "rad", description = "angle between the two base points of a leg pair")]
    pub sigma_a: f64,
    /// h_A.
    #[fmi(name = "h_A", unit = "m", description = "printing-unit height; the base plate is h_A/2 under its centre of mass")]
    pub h_a: f64,
    /// r_B.
    #[fmi(name = "r_B", unit = "m", description = "moving-plate radius, smaller than r_A")]
    pub r_b: f64,
    /// sigma_B.
    #[fmi(name = "sigma_B", unit = "rad", description = "angle between the two plate points of a leg pair")]
    pub sigma_b: f64,
    /// h_B.
    #[fmi(name = "h_B", unit = "m", description = "plate thickness; the legs attach to its upper face")]
    pub h_b: f64,
    /// h_AB.
    #[fmi(name = "h_AB", unit = "m", description = "vertical gap between base and plate attachment points at the nominal pose (7-3)")]
    pub h_ab: f64,
}

/// The base (the coarse stage's pose) and the leg forces (the controller's).
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Copy, Debug, PartialEq, Variables)]
#[fmi(input)]
pub struct Inputs {
    /// x_A .. psi_A: the printing unit's pose; the base plate sits h_A/2 under it.
    #[fmi(table = UNIT_POSE)]
    pub base_pose: [f64; 6],
    /// f_1 .. f_6 (N).
    #[fmi(name = "f", unit = "N", description = "force of leg {i}, positive extends it; starts at the force that holds the plate at its nominal pose under the default base")]
    pub force: [f64; 6],
}

impl Default for Inputs {
    /// The unit at its nominal height and the forces that hold the plate there.
    fn default() -> Self {
        let mut base_pose = [0.0; 6];
        base_pose[2] = NOMINAL_HEIGHT;
        Inputs {
            base_pose,
            force: default_leg_forces(),
        }
    }
}

/// Start values of the leg forces: the inverse-statics forces that hold the plate at its
/// nominal pose under the default base pose with the default parameters, so that a simulation
/// with every input at its default rests instead of falling through its stroke. Computed, not
/// typed in, so that they follow the defaults; the default geometry is far from singular
/// (tests/fmu.rs checks the rest), and zero forces are the fallback if it ever were.
fn default_leg_forces() -> [f64; 6] {
    let params = Params::default();
    let geometry = &params.geometry;
    let pose = BasePose::default();
    let nominal = nominal_plate_pose(geometry, &pose);
    holding_forces(&params.plant(), &base_points(geometry, &pose), &nominal)
        .map_or([0.0; 6], Into::into)
}

/// The plate (the nozzle) and the legs, after each step.
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Variables)]
#[fmi(output)]
pub struct Outputs {
    /// x_B .. zeta_B.
    #[fmi(table = PLATE_POSE)]
    pub pose: [f64; 6],
    /// vx_B .. dzeta_B.
    #[fmi(table = PLATE_RATE)]
    pub rate: [f64; 6],
    /// Leg lengths (m).
    #[fmi(unit = "m", description = "length of leg {i}, |A_i - B_i| (3-48)")]
    pub leg_length: [f64; 6],
    /// Leg extension rates (m/s).
    #[fmi(unit = "m/s", description = "extension rate of leg {i}, u . (dA/dt - dB/dt)")]
    pub leg_velocity: [f64; 6],
    /// A leg or the plate is outside its stroke.
    #[fmi(description = "a leg is outside [leg_length_min, leg_length_max] or the plate outside +-0.1 m / +-10 deg of its nominal pose")]
    pub stroke_exceeded: bool,
    /// The plant's clock (s).
    #[fmi(name = "time_B", unit = "s", description = "the time these outputs hold at: a time stamp for the instruments, whatever order a master steps the FMUs in")]
    pub clock: f64,
    /// Forces the legs' motors deliver (N).
    #[fmi(unit = "N", description = "force leg {i}'s motor delivers: its command after the drive's lag and limit")]
    pub leg_force: [f64; 6],
    /// A leg's force limit cut in during the last step.
    #[fmi(description = "a leg motor's force limit cut in during the last step")]
    pub leg_limited: bool,
}
