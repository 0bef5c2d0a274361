//! Parameters of the coarse stage (SPEC 2.1-2.5) with their defaults, units and checks.
//!
//! Each field is one FMU parameter (SPEC 7), declared beside it with `#[derive(Variables)]`:
//! its name, unit and description; its start value is [`Params::default`]'s, so the model
//! description and the physics cannot disagree. Arrays are the parameters `_1`..`_4`.
//! [`Params::validate`] refuses values the physics cannot use and names the parameter.

use fmi_export::{Choice, Variables};
use serde::{Deserialize, Serialize};

use printer_physics::actuator::{DRUM_MOTOR, DRUM_MOTOR_SPEED};
use printer_physics::nominal::{COARSE, PLATFORM};

mod validate;

pub use validate::ParamError;

/// Where the wind force comes from (parameter `wind_mode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum WindMode {
    /// No wind force.
    Off,
    /// The built-in seeded turbulence model ([`crate::wind`]).
    Model,
    /// The inputs `wind_speed` and `wind_direction`.
    External,
}

impl Choice for WindMode {
    const CHOICES: &'static str = "off, model, external";

    fn name(&self) -> &'static str {
        match self {
            WindMode::Off => "off",
            WindMode::Model => "model",
            WindMode::External => "external",
        }
    }

    fn parse(text: &str) -> Option<Self> {
        WindMode::parse(text)
    }
}

impl WindMode {
    /// Parses the parameter's text: `off`, `model` or `external`.
    pub fn parse(s: &str) -> Option<Self> {
        match s.trim().to_ascii_lowercase().as_str() {
            "off" | "none" => Some(WindMode::Off),
            "model" | "turbulence" => Some(WindMode::Model),
            "external" | "input" | "inputs" => Some(WindMode::External),
            _ => None,
        }
    }
}

/// Every parameter of the plant. Units are SI; defaults are those of SPEC 2.1-2.5.
///
/// The wind source, its seed and the deflection switch come last: the value references of
/// the Real parameters come first, as in every earlier version of the FMU.
// One line of attributes per parameter, so that the struct reads as the parameter table.
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Variables)]
#[fmi(parameter)]
pub struct Params {
    /// Mass of the printing unit m_A (kg), 250.
    #[fmi(name = "m_A", unit = "kg", description = "mass of the printing unit (Table 4-3)")]
    pub m_a: f64,
    /// Radius of the (cylindrical) unit r_A (m), 0.4.
    #[fmi(name = "r_A", unit = "m", description = "radius of the cylindrical unit")]
    pub r_a: f64,
    /// Height of the unit h_A (m), 1.5.
    #[fmi(name = "h_A", unit = "m", description = "height of the unit; inertias m(3r^2+h^2)/12, m r^2/2")]
    pub h_a: f64,
    /// Cable density rho_c (kg/m^3), 1000.
    #[fmi(unit = "kg/m3", description = "cable density (Table 4-1)")]
    pub rho_c: f64,
    /// Cable radius r_c (m), 0.01.
    #[fmi(unit = "m", description = "cable radius")]
    pub r_c: f64,
    /// Cable Young's modulus E_c (Pa), 60e9 (already halved, Table 4-1).
    #[fmi(name = "E_c", unit = "Pa", description = "cable Young's modulus (already halved, Table 4-1)")]
    pub e_c: f64,
    /// Drum radius r_m (m), 0.1 (SPEC erratum of Table 4-2).
    #[fmi(unit = "m", description = "drum radius (0.1 m: SPEC erratum of Table 4-2)")]
    pub r_m: f64,
    /// Drum inertia I_m (kg m^2), 1.
    #[fmi(name = "I_m", unit = "kg.m2", description = "drum inertia")]
    pub i_m: f64,
    /// Drum friction f_m (N m s/rad), 50.
    #[fmi(unit = "N.m.s/rad", description = "drum friction")]
    pub f_m: f64,
    /// Split-point offset c (m), 0.8 + r_A = 1.2.
    #[fmi(unit = "m", description = "split-point offset c from the centre of mass towards the cable's anchor")]
    pub c_split: f64,
    /// Split attachment height offset d (m), 0.3 h_A = 0.45. The split parts are rigid (SPEC
    /// 2.2), so this only documents the geometry; it does not enter the dynamics.
    #[fmi(unit = "m", description = "height offset d of the split parts' attachments (rigid split parts: no effect on the dynamics)")]
    pub d_split: f64,
    /// Nominal anchor x positions (m).
    #[fmi(unit = "m", description = "nominal anchor (drum) x position, numbered clockwise from bottom-left")]
    pub anchor_x: [f64; 4],
    /// Nominal anchor y positions (m).
    #[fmi(unit = "m", description = "nominal anchor y position")]
    pub anchor_y: [f64; 4],
    /// Misalignment of each anchor in x (m) (known to the plant only).
    #[fmi(unit = "m", description = "anchor misalignment in x, known to the plant only")]
    pub anchor_dx: [f64; 4],
    /// Misalignment of each anchor in y (m).
    #[fmi(unit = "m", description = "anchor misalignment in y")]
    pub anchor_dy: [f64; 4],
    /// Reference length l_0 of l = l_0 - r_m phi (m), 7.00.
    #[fmi(unit = "m", description = "reference cable length of l = l_0 - r_m phi_m")]
    pub l_0: f64,
    /// Pre-tension: least drum torque of the start equilibrium (N m), 2000 (20 kN).
    #[fmi(unit = "N.m", description = "pre-tension: least drum torque of the start equilibrium (4-4-3)")]
    pub tau_pre: f64,
    /// Crane cable stiffness (N/m): a 5 m Dyneema cable, EA / 5 = 3.77e6.
    #[fmi(unit = "N/m", description = "crane cable stiffness (a 5 m Dyneema cable)")]
    pub crane_stiffness: f64,
    /// Crane cable length from its tip to the top of the unit (m), 5.
    #[fmi(unit = "m", description = "crane cable length from its tip to the top of the unit")]
    pub crane_length: f64,
    /// Structural damping as a fraction of critical on the crane's axial mode and the unit's
    /// rotations (1), 0.01; 0 reproduces the thesis.
    #[fmi(unit = "1", description = "fraction of critical damping on the crane's axial mode and the unit's rotations (0: the thesis)")]
    pub structural_damping: f64,
    /// Gravity (m/s^2), 9.81.
    #[fmi(unit = "m/s2", description = "gravity")]
    pub g: f64,
    /// Air density (kg/m^3), 1.225.
    #[fmi(unit = "kg/m3", description = "air density")]
    pub rho_air: f64,
    /// Drag coefficient C_w (1), 1.2.
    #[fmi(name = "C_w", unit = "1", description = "drag coefficient of the unit (4-12)")]
    pub c_w: f64,
    /// Mean wind speed of the model (m/s), 9.
    #[fmi(unit = "m/s", description = "mean wind speed of the turbulence model")]
    pub wind_mean: f64,
    /// Standard deviation of the model's wind speed (m/s), 2.
    #[fmi(unit = "m/s", description = "standard deviation of the turbulence model's wind speed")]
    pub wind_std: f64,
    /// Turbulence length scale of the model (m), 18 (time constant L / mean = 2 s).
    #[fmi(unit = "m", description = "turbulence length scale (time constant = length / mean speed)")]
    pub wind_length_scale: f64,
    /// Direction of the model's wind from the +Y axis (4-10), (4-11) (rad), pi/4.
    #[fmi(unit = "rad", description = "direction of the model's wind, from +Y (4-10), (4-11)")]
    pub wind_direction_mean: f64,
    /// Support mass m_b (kg), 2500.
    #[fmi(unit = "kg", description = "support-structure mass per anchor (6-5-3)")]
    pub m_b: f64,
    /// Support damping d_b (N s/m), 15000.
    #[fmi(unit = "N.s/m", description = "support-structure damping")]
    pub d_b: f64,
    /// Support stiffness k_b (N/m), 5.8e5.
    #[fmi(unit = "N/m", description = "support-structure stiffness (6-2)")]
    pub k_b: f64,
    /// Start position x of the centre of mass (m).
    #[fmi(name = "x_A_start", unit = "m", description = "start position x of the centre of mass (a pre-tension equilibrium)")]
    pub x_start: f64,
    /// Start position y (m).
    #[fmi(name = "y_A_start", unit = "m", description = "start position y")]
    pub y_start: f64,
    /// Height of the centre of mass and of the anchors (m), 1.5.
    #[fmi(name = "z_A_start", unit = "m", description = "height of the centre of mass and of the anchors")]
    pub z_start: f64,
    /// Start angle phi added to the equilibrium (rad).
    #[fmi(name = "phi_A_start", unit = "rad", description = "start angle phi added to the equilibrium")]
    pub phi_start: f64,
    /// Start angle theta (rad).
    #[fmi(name = "theta_A_start", unit = "rad", description = "start angle theta added to the equilibrium")]
    pub theta_start: f64,
    /// Start angle psi (rad).
    #[fmi(name = "psi_A_start", unit = "rad", description = "start angle psi added to the equilibrium")]
    pub psi_start: f64,
    /// Largest internal integration step (s), 5e-4 (10 RK4 sub-steps per 5 ms).
    #[fmi(unit = "s", description = "longest internal RK4 step")]
    pub internal_step: f64,
    /// Horizontal tension below which a cable counts as slack (N), 100.
    #[fmi(unit = "N", description = "horizontal tension below which a cable counts as slack and carries nothing")]
    pub slack_tension: f64,
    /// Wind source.
    #[fmi(choice, description = "wind source: off, model (seeded turbulence) or external (inputs wind_speed, wind_direction)")]
    pub wind_mode: WindMode,
    /// Seed of the turbulence model.
    #[fmi(description = "seed of the turbulence model: same seed, same wind on every platform")]
    pub wind_seed: i32,
    /// Support-structure deflection on (8 more states).
    #[fmi(description = "support-structure deflection: each anchor a guided mass-spring-damper (6-5-3)")]
    pub deflection_enabled: bool,
    /// Largest torque a drum motor delivers (N m); 1e30 for none.
    #[fmi(unit = "N.m", description = "drum motor torque limit (the drive's short-time maximum; fmu-coarse/README.md names the class)")]
    pub motor_tau_max: f64,
    /// Largest rate of change of a motor's torque (N m/s); 1e30 for none.
    #[fmi(unit = "N.m/s", description = "drum motor torque slew-rate limit")]
    pub motor_tau_rate_max: f64,
    /// Time constant of the torque's lag behind its command (s); 0 for none.
    #[fmi(unit = "s", description = "drum motor current-loop lag: delivered torque follows the command as a first-order lag")]
    pub motor_time_constant: f64,
    /// Drum speed beyond which the drive's speed limiter takes torque away (rad/s); 1e30 for none.
    #[fmi(unit = "rad/s", description = "drum motor speed limit")]
    pub motor_omega_max: f64,
}

impl Default for Params {
    /// The printer as designed ([`COARSE`]; the unit's radius and height are the platform's
    /// base, [`PLATFORM`]), with this plant's own models of the crane, the damping, the wind,
    /// the support structure and the integration.
    fn default() -> Self {
        let d = COARSE;
        let crane_length = 5.0;
        Params {
            m_a: d.m_a,
            r_a: PLATFORM.r_a,
            h_a: PLATFORM.h_a,
            rho_c: d.cable.rho_c,
            r_c: d.cable.r_c,
            e_c: d.cable.e_c,
            r_m: d.drum.r_m,
            i_m: d.drum.i_m,
            f_m: d.drum.f_m,
            c_split: d.c_split,
            d_split: d.d_split,
            anchor_x: d.anchors.map(|a| a[0]),
            anchor_y: d.anchors.map(|a| a[1]),
            anchor_dx: [0.0; 4],
            anchor_dy: [0.0; 4],
            l_0: d.l_0,
            tau_pre: d.tau_pre,
            // The crane is a cable of the horizontal cables' material: EA / length.
            crane_stiffness: d.cable.e_c * std::f64::consts::PI * d.cable.r_c * d.cable.r_c
                / crane_length,
            crane_length,
            structural_damping: 0.01,
            g: d.g,
            rho_air: 1.225,
            c_w: 1.2,
            wind_mode: WindMode::Off,
            wind_seed: 1,
            wind_mean: 9.0,
            wind_std: 2.0,
            wind_length_scale: 18.0,
            wind_direction_mean: std::f64::consts::FRAC_PI_4,
            deflection_enabled: false,
            m_b: 2500.0,
            d_b: 15000.0,
            k_b: 5.8e5,
            x_start: 0.0,
            y_start: 0.0,
            z_start: d.height,
            phi_start: 0.0,
            theta_start: 0.0,
            psi_start: 0.0,
            internal_step: 5e-4,
            slack_tension: d.slack_tension,
            motor_tau_max: DRUM_MOTOR.max,
            motor_tau_rate_max: DRUM_MOTOR.rate_max,
            motor_time_constant: DRUM_MOTOR.time_constant,
            motor_omega_max: DRUM_MOTOR_SPEED,
        }
    }
}

impl Params {
    /// Anchor i's actual position (nominal plus misalignment) in the horizontal plane.
    pub fn anchor(&self, i: usize) -> [f64; 2] {
        [
            self.anchor_x[i] + self.anchor_dx[i],
            self.anchor_y[i] + self.anchor_dy[i],
        ]
    }
}
