//! An actuator between a command and the plant: a drum motor's torque, a leg's force.
//!
//! A servo drive's current loop makes the delivered torque (or force) follow the command as a
//! first-order lag; the drive's current and voltage limits bound its magnitude and its rate of
//! change. The thesis's plants take the command as delivered at once (3-6), which is the
//! [`Drive::IDEAL`] case and reproduces them exactly.
//!
//! The plants advance the actuator once per integration sub-step and apply its mean over the
//! sub-step: exact for the lag when no limit is reached (the exponential's integral), and the
//! trapezoid of the start and end values when a limit cuts in (exact for a slew-limited ramp).

use serde::{Deserialize, Serialize};

/// Limits and lag of one actuator.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Drive {
    /// Largest magnitude it delivers (command unit), > 0; infinite for none.
    pub max: f64,
    /// Largest rate of change (command unit per second), > 0; infinite for none.
    pub rate_max: f64,
    /// Time constant of the lag (s), >= 0; 0 delivers the command at once.
    pub time_constant: f64,
}

/// The drum motors as bought: a direct-drive torque motor on its servo drive, of the class
/// `fmu-coarse/README.md` names with its figures; the plant's defaults and the controller's
/// command limit.
pub const DRUM_MOTOR: Drive = Drive {
    max: 12_000.0,
    rate_max: 2.4e6,
    time_constant: 1e-3,
};

/// The drum motors' speed limit (rad/s): 150 rpm.
pub const DRUM_MOTOR_SPEED: f64 = 150.0 * std::f64::consts::TAU / 60.0;

/// The platform's legs as bought: a tubular linear motor on its servo drive, of the class
/// `fmu-fine/README.md` names.
pub const LEG_MOTOR: Drive = Drive {
    max: 200.0,
    rate_max: f64::INFINITY,
    time_constant: 1e-3,
};

/// What an actuator did over one sub-step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Response {
    /// The value delivered at the end of the sub-step.
    pub end: f64,
    /// Its mean over the sub-step, the value the plant applies.
    pub mean: f64,
    /// A limit (magnitude or rate) cut the response.
    pub limited: bool,
}

impl Drive {
    /// The thesis's actuator: the command, delivered at once.
    pub const IDEAL: Drive = Drive {
        max: f64::INFINITY,
        rate_max: f64::INFINITY,
        time_constant: 0.0,
    };

    /// Whether this drive delivers every command at once and in full.
    pub fn is_ideal(&self) -> bool {
        self.max == f64::INFINITY && self.rate_max == f64::INFINITY && self.time_constant == 0.0
    }

    /// Advances the delivered value `y` over `dt` towards the command `u`.
    pub fn advance(&self, y: f64, u: f64, dt: f64) -> Response {
        if self.is_ideal() {
            return Response {
                end: u,
                mean: u,
                limited: false,
            };
        }
        let target = u.clamp(-self.max, self.max);
        let mut limited = target != u;
        let (mut end, mut mean) = if self.time_constant > 0.0 {
            let r = dt / self.time_constant;
            let decay = (-r).exp();
            // (1 - e^-r) / r, by its series near 0 where the quotient loses digits.
            let lag_mean = if r < 1e-6 {
                1.0 - 0.5 * r
            } else {
                -(-r).exp_m1() / r
            };
            (
                target + (y - target) * decay,
                target + (y - target) * lag_mean,
            )
        } else {
            (target, target)
        };
        let step = self.rate_max * dt;
        if (end - y).abs() > step {
            end = y + step.copysign(end - y);
            mean = 0.5 * (y + end);
            limited = true;
        }
        Response { end, mean, limited }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lag(t: f64) -> Drive {
        Drive {
            max: f64::INFINITY,
            rate_max: f64::INFINITY,
            time_constant: t,
        }
    }

    #[test]
    fn the_ideal_drive_delivers_the_command_bit_for_bit() {
        for u in [0.0, -1.5e4, 2_000.123_456_789, f64::MIN_POSITIVE] {
            let r = Drive::IDEAL.advance(7.0, u, 5e-4);
            assert_eq!(
                (r.end.to_bits(), r.mean.to_bits(), r.limited),
                (u.to_bits(), u.to_bits(), false)
            );
        }
    }

    #[test]
    fn a_lag_follows_a_step_as_its_exponential_at_every_sub_step() {
        let d = lag(2e-3);
        let (mut y, dt) = (0.0, 5e-4);
        let mut impulse = 0.0;
        for k in 1..=40 {
            let r = d.advance(y, 1000.0, dt);
            y = r.end;
            impulse += r.mean * dt;
            let t = k as f64 * dt;
            let exact = 1000.0 * (1.0 - (-t / 2e-3).exp());
            assert!((y - exact).abs() < 1e-9, "t {t}: {y} vs {exact}");
            // The applied mean integrates to the exact impulse u (t - T (1 - e^(-t/T))).
            let exact_impulse = 1000.0 * (t - 2e-3 * (1.0 - (-t / 2e-3).exp()));
            assert!((impulse - exact_impulse).abs() < 1e-9, "impulse at {t}");
            assert!(!r.limited);
        }
    }

    #[test]
    fn a_rate_limit_turns_a_step_into_a_ramp() {
        let d = Drive {
            max: f64::INFINITY,
            rate_max: 1e6,
            time_constant: 0.0,
        };
        let (mut y, dt) = (0.0, 5e-4);
        for k in 1..=4 {
            let r = d.advance(y, 2000.0, dt);
            y = r.end;
            // 1e6 N m/s over 0.5 ms is 500 N m per sub-step: 2000 N m after 2 ms.
            assert!((y - (500.0 * k as f64).min(2000.0)).abs() < 1e-9);
            assert_eq!(r.limited, k <= 3 || y < 2000.0);
        }
        assert!(!d.advance(y, 2000.0, dt).limited);
    }

    #[test]
    fn the_magnitude_limit_caps_the_delivered_value_and_says_so() {
        let d = Drive {
            max: 7000.0,
            rate_max: f64::INFINITY,
            time_constant: 1e-3,
        };
        let mut y = 0.0;
        let mut limited = true;
        for _ in 0..200 {
            let r = d.advance(y, -9000.0, 5e-4);
            y = r.end;
            limited &= r.limited;
        }
        assert!((y + 7000.0).abs() < 1e-6, "{y}");
        assert!(limited);
    }
}
