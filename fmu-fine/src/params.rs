//! Parameters of the fine stage (SPEC 3) with their defaults, and their validation.
//!
//! Each field is one FMU parameter (the thesis's symbol as its name), declared beside it with
//! `#[derive(Variables)]`; its start value is [`Params::default`]'s. Validation happens once,
//! at initialization, so that a step never meets a plate wider than its base or a massless
//! body (whose mass matrix would be singular).

use fmi_export::Variables;
use printer_physics::actuator::{Drive, LEG_MOTOR};
use printer_physics::nominal::{FineDesign, Leg, Plate, FINE};
use printer_physics::platform::Geometry;
use printer_physics::platform_dynamics::Plant;
use printer_physics::platform_energy::Masses;
use serde::{Deserialize, Serialize};

use crate::vars::GeometryParams;

/// Every parameter of the fine plant. Units: m, rad, kg, kg m^2, N s/m, m/s^2, s.
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Variables)]
#[fmi(parameter)]
pub struct Params {
    /// The platform's dimensions r_A, sigma_A, h_A, r_B, sigma_B, h_B and h_AB, defaults
    /// [`Geometry::default`]: held whole so that each is defined once, in `printer_physics`, for
    /// the plant and the controller's nominal model alike.
    #[fmi(with = GeometryParams)]
    pub geometry: Geometry,
    /// Plate mass m_B, 4 kg.
    #[fmi(name = "m_B", unit = "kg", description = "plate mass")]
    pub m_b: f64,
    /// Plate principal inertias about its X_B, Y_B, Z_B axes, 1 kg m^2 each (Table 4-6).
    #[fmi(names = ["I_Bx", "I_By", "I_Bz"], unit = "kg.m2", descriptions = ["plate inertia about X_B", "plate inertia about Y_B", "plate inertia about Z_B"])]
    pub i_b: [f64; 3],
    /// Mass of a leg's fixed part m_1, 0.7 kg (Table 4-4).
    #[fmi(unit = "kg", description = "mass of a leg's fixed part, at l_1/2 from the base point")]
    pub m_1: f64,
    /// Mass of a leg's moving part m_2, 0.3 kg.
    #[fmi(unit = "kg", description = "mass of a leg's moving part, at l_2/2 from the plate point")]
    pub m_2: f64,
    /// Length of the fixed part l_1, 0.3 m; its mass sits at l_1/2 from A_i.
    #[fmi(unit = "m", description = "length of a leg's fixed part")]
    pub l_1: f64,
    /// Length of the moving part l_2, 0.3 m; its mass sits at l_2/2 from B_i.
    #[fmi(unit = "m", description = "length of a leg's moving part")]
    pub l_2: f64,
    /// Leg damping f_p on the leg's length rate, 50 N s/m.
    #[fmi(unit = "N.s/m", description = "leg damping on the leg's extension rate")]
    pub f_p: f64,
    /// Gravity, 9.81 m/s^2.
    #[fmi(unit = "m/s2", description = "gravity")]
    pub g: f64,
    /// Shortest allowed leg, 0.2 m (SPEC 3).
    #[fmi(unit = "m", description = "shortest allowed leg")]
    pub leg_length_min: f64,
    /// Longest allowed leg, 0.6 m = l_1 + l_2 (SPEC 3).
    #[fmi(unit = "m", description = "longest allowed leg")]
    pub leg_length_max: f64,
    /// Longest internal integration step, s.
    #[fmi(unit = "s", description = "longest internal RK4 step")]
    pub max_substep: f64,
    /// Largest force a leg's motor delivers (N); 1e30 for none.
    #[fmi(unit = "N", description = "leg force limit (the leg motor's peak force; fmu-fine/README.md names the class)")]
    pub leg_f_max: f64,
    /// Time constant of a leg force's lag behind its command (s); 0 for none.
    #[fmi(unit = "s", description = "leg motor current-loop lag: delivered force follows the command as a first-order lag")]
    pub leg_time_constant: f64,
}

impl Default for Params {
    /// The platform as designed ([`FINE`]), with this plant's own stroke and sub-step.
    fn default() -> Self {
        Params {
            geometry: FINE.geometry,
            m_b: FINE.plate.m_b,
            i_b: FINE.plate.i_b,
            m_1: FINE.leg.m_1,
            m_2: FINE.leg.m_2,
            l_1: FINE.leg.l_1,
            l_2: FINE.leg.l_2,
            f_p: FINE.leg.f_p,
            g: FINE.g,
            leg_length_min: 0.2,
            leg_length_max: 0.6,
            max_substep: DEFAULT_SUBSTEP,
            leg_f_max: LEG_MOTOR.max,
            leg_time_constant: LEG_MOTOR.time_constant,
        }
    }
}

/// Default internal step: 2.5 ms, two RK4 steps per 5 ms communication step. The fastest plant
/// mode is the leg damping (rate about 6 f_p / m), so lambda h stays far inside RK4's
/// stability limit; `substep_convergence` in the tests bounds the error against a ten times
/// finer step (a single 5 ms step would integrate with the raw communication step).
pub const DEFAULT_SUBSTEP: f64 = 2.5e-3;

/// A parameter that cannot be used, named as in the model description.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("parameter {name}: {why}")]
pub struct ParamError {
    /// The parameter's FMI name.
    pub name: &'static str,
    /// The rule it breaks.
    pub why: String,
}

fn require(ok: bool, name: &'static str, why: &str) -> Result<(), ParamError> {
    if ok {
        Ok(())
    } else {
        Err(ParamError {
            name,
            why: why.to_string(),
        })
    }
}

impl Params {
    /// These parameters in the shape of the design values, so that the plant derives its
    /// equations' constants with the formulas the controller's nominal model uses.
    pub fn design(&self) -> FineDesign {
        FineDesign {
            geometry: self.geometry,
            plate: Plate {
                m_b: self.m_b,
                i_b: self.i_b,
            },
            leg: Leg {
                m_1: self.m_1,
                m_2: self.m_2,
                l_1: self.l_1,
                l_2: self.l_2,
                f_p: self.f_p,
            },
            g: self.g,
        }
    }

    /// The legs' drives: lag and force limit, no slew-rate limit of their own.
    pub fn leg_drive(&self) -> Drive {
        Drive {
            max: self.leg_f_max,
            rate_max: f64::INFINITY,
            time_constant: self.leg_time_constant,
        }
    }

    /// The inertial data the energies need.
    pub fn masses(&self) -> Masses {
        self.design().masses()
    }

    /// The platform as the equations of motion see it with these parameters.
    pub fn plant(&self) -> Plant {
        self.design().plant()
    }

    /// Checks every rule; the first broken one is reported with the parameter's name.
    pub fn validate(&self) -> Result<(), ParamError> {
        let geometry = &self.geometry;
        let positive = [
            ("r_A", geometry.r_a),
            ("h_A", geometry.h_a),
            ("r_B", geometry.r_b),
            ("h_AB", geometry.h_ab),
            ("m_B", self.m_b),
            ("I_Bx", self.i_b[0]),
            ("I_By", self.i_b[1]),
            ("I_Bz", self.i_b[2]),
            ("m_1", self.m_1),
            ("m_2", self.m_2),
            ("l_1", self.l_1),
            ("l_2", self.l_2),
            ("leg_length_min", self.leg_length_min),
            ("max_substep", self.max_substep),
            ("leg_f_max", self.leg_f_max),
        ];
        for (name, value) in positive {
            require(
                value.is_finite() && value > 0.0,
                name,
                "must be positive and finite",
            )?;
        }
        let non_negative = [
            ("h_B", geometry.h_b),
            ("f_p", self.f_p),
            ("g", self.g),
            ("leg_time_constant", self.leg_time_constant),
        ];
        for (name, value) in non_negative {
            require(
                value.is_finite() && value >= 0.0,
                name,
                "must be non-negative and finite",
            )?;
        }
        let pair_limit = 2.0 * std::f64::consts::FRAC_PI_3;
        for (name, value) in [("sigma_A", geometry.sigma_a), ("sigma_B", geometry.sigma_b)] {
            require(
                value > 0.0 && value < pair_limit,
                name,
                "must lie between 0 and 2 pi/3 (the pairs must not overlap)",
            )?;
        }
        require(
            geometry.r_b < geometry.r_a,
            "r_B",
            "must be smaller than r_A",
        )?;
        require(
            self.leg_length_max.is_finite() && self.leg_length_max > self.leg_length_min,
            "leg_length_max",
            "must be finite and larger than leg_length_min",
        )?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_bad_values_are_named() {
        assert_eq!(Params::default().validate(), Ok(()));
        let wide = Params {
            geometry: Geometry {
                r_b: 0.4,
                ..Geometry::default()
            },
            ..Params::default()
        };
        assert_eq!(wide.validate().unwrap_err().name, "r_B");
        let massless = Params {
            m_2: 0.0,
            ..Params::default()
        };
        assert_eq!(
            massless.validate().unwrap_err().to_string(),
            "parameter m_2: must be positive and finite"
        );
        let inverted = Params {
            leg_length_max: 0.1,
            ..Params::default()
        };
        assert_eq!(inverted.validate().unwrap_err().name, "leg_length_max");
    }
}
