//! What the plant refuses: [`Params::validate`] and the error that names the parameter.

use super::Params;

/// A parameter value the plant refuses.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("parameter {name} = {value}: {why}")]
pub struct ParamError {
    /// The FMU parameter's name.
    pub name: String,
    /// Its value.
    pub value: f64,
    /// The rule it breaks.
    pub why: &'static str,
}

impl Params {
    /// Checks every value; the first bad one is reported by name.
    pub fn validate(&self) -> Result<(), ParamError> {
        let err = |name: &str, value: f64, why| {
            Err(ParamError {
                name: name.to_string(),
                value,
                why,
            })
        };
        let positive = [
            ("m_A", self.m_a),
            ("r_A", self.r_a),
            ("h_A", self.h_a),
            ("rho_c", self.rho_c),
            ("r_c", self.r_c),
            ("E_c", self.e_c),
            ("r_m", self.r_m),
            ("I_m", self.i_m),
            ("c_split", self.c_split),
            ("l_0", self.l_0),
            ("tau_pre", self.tau_pre),
            ("crane_stiffness", self.crane_stiffness),
            ("crane_length", self.crane_length),
            ("g", self.g),
            ("wind_length_scale", self.wind_length_scale),
            ("m_b", self.m_b),
            ("k_b", self.k_b),
            ("internal_step", self.internal_step),
            ("slack_tension", self.slack_tension),
            ("motor_tau_max", self.motor_tau_max),
            ("motor_tau_rate_max", self.motor_tau_rate_max),
            ("motor_omega_max", self.motor_omega_max),
        ];
        for (name, v) in positive {
            if !(v > 0.0 && v.is_finite()) {
                return err(name, v, "must be positive and finite");
            }
        }
        let non_negative = [
            ("f_m", self.f_m),
            ("d_split", self.d_split),
            ("structural_damping", self.structural_damping),
            ("rho_air", self.rho_air),
            ("C_w", self.c_w),
            ("wind_mean", self.wind_mean),
            ("wind_std", self.wind_std),
            ("d_b", self.d_b),
            ("motor_time_constant", self.motor_time_constant),
        ];
        for (name, v) in non_negative {
            if !(v >= 0.0 && v.is_finite()) {
                return err(name, v, "must be zero or positive and finite");
            }
        }
        if self.structural_damping >= 1.0 {
            return err(
                "structural_damping",
                self.structural_damping,
                "must be below 1 (critical)",
            );
        }
        let finite = [
            ("z_A_start", self.z_start),
            ("x_A_start", self.x_start),
            ("y_A_start", self.y_start),
            ("wind_direction_mean", self.wind_direction_mean),
        ];
        for (name, v) in finite {
            if !v.is_finite() {
                return err(name, v, "must be finite");
            }
        }
        for (name, v) in [
            ("phi_A_start", self.phi_start),
            ("theta_A_start", self.theta_start),
            ("psi_A_start", self.psi_start),
        ] {
            if v.is_nan() || v.abs() >= 1.0 {
                return err(name, v, "must be a finite angle below 1 rad in magnitude");
            }
        }
        if self.internal_step > 0.1 {
            return err("internal_step", self.internal_step, "must be at most 0.1 s");
        }
        for i in 0..4 {
            let names = [
                (format!("anchor_x_{}", i + 1), self.anchor_x[i]),
                (format!("anchor_y_{}", i + 1), self.anchor_y[i]),
                (format!("anchor_dx_{}", i + 1), self.anchor_dx[i]),
                (format!("anchor_dy_{}", i + 1), self.anchor_dy[i]),
            ];
            for (name, v) in &names {
                if !v.is_finite() {
                    return err(name, *v, "must be finite");
                }
            }
            let [x, y] = [self.anchor_x[i], self.anchor_y[i]];
            if (x * x + y * y).sqrt() <= self.c_split + self.r_a {
                let name = format!("anchor_x_{}", i + 1);
                return err(
                    &name,
                    x,
                    "anchor must lie farther from the origin than c_split + r_A",
                );
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        Params::default().validate().unwrap();
    }

    #[test]
    fn bad_values_are_named() {
        let p = Params {
            r_m: 0.0,
            ..Params::default()
        };
        let e = p.validate().unwrap_err();
        assert_eq!(e.name, "r_m");
        assert!(e.to_string().contains("r_m"));
        let p = Params {
            m_a: -1.0,
            ..Params::default()
        };
        assert_eq!(p.validate().unwrap_err().name, "m_A");
        let p = Params {
            e_c: f64::NAN,
            ..Params::default()
        };
        assert_eq!(p.validate().unwrap_err().name, "E_c");
    }
}
