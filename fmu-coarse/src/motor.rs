//! The drum motors as their drives deliver (3-6)'s torque: each motor's torque follows its
//! command through the drive's current loop ([`Drive`]: a lag, a torque limit, a slew-rate
//! limit), and the drive's speed limiter takes torque away once the drum turns faster than
//! `motor_omega_max`.
//!
//! The limiter is proportional beyond the limit, with the gain that brings an overspeed back
//! within `motor_time_constant` (or, for a faster lag, within four integration sub-steps, the
//! stiffest the RK4 sub-step takes): a drive's speed controller is stiffer, but one the
//! plant's integration resolves is what can be simulated without shortening the sub-step.

use printer_physics::actuator::Drive;
use serde::{Deserialize, Serialize};

use crate::params::Params;

/// The four drums' drives, all alike.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Motors {
    /// Current loop and limits of each motor.
    pub drive: Drive,
    /// Drum speed beyond which the limiter acts (rad/s).
    pub omega_max: f64,
    /// Torque the limiter takes away per rad/s of overspeed (N m s/rad).
    pub gain: f64,
}

impl Motors {
    /// The drives of `p`, for sub-steps of `dt` (s).
    pub fn new(p: &Params, dt: f64) -> Self {
        Motors {
            drive: Drive {
                max: p.motor_tau_max,
                rate_max: p.motor_tau_rate_max,
                time_constant: p.motor_time_constant,
            },
            omega_max: p.motor_omega_max,
            gain: p.i_m / p.motor_time_constant.max(4.0 * dt),
        }
    }

    /// Advances the delivered torques over a sub-step of `dt` towards the commands; returns
    /// the torques the drums see over it and whether a limit cut in.
    pub fn advance(
        &self,
        delivered: &mut [f64; 4],
        command: &[f64; 4],
        dt: f64,
    ) -> ([f64; 4], bool) {
        let mut mean = [0.0; 4];
        let mut limited = false;
        for i in 0..4 {
            let r = self.drive.advance(delivered[i], command[i], dt);
            delivered[i] = r.end;
            mean[i] = r.mean;
            limited |= r.limited;
        }
        (mean, limited)
    }

    /// The torque the drum gets from a motor delivering `tau` at drum speed `omega`, and
    /// whether the speed limiter acts.
    pub fn at_speed(&self, tau: f64, omega: f64) -> (f64, bool) {
        let excess = omega.abs() - self.omega_max;
        if excess > 0.0 {
            let limited = tau - self.gain * excess.copysign(omega);
            (limited.clamp(-self.drive.max, self.drive.max), true)
        } else {
            (tau, false)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_overspeeding_drum_loses_torque_in_proportion() {
        let m = Motors::new(&Params::default(), 5e-4);
        let (tau, limited) = m.at_speed(3000.0, m.omega_max - 1.0);
        assert_eq!((tau, limited), (3000.0, false));
        let (tau, limited) = m.at_speed(3000.0, m.omega_max + 0.5);
        assert!(limited);
        assert!((tau - (3000.0 - 0.5 * m.gain)).abs() < 1e-9);
        // Unwinding too fast (negative rate): the limiter adds torque to brake it.
        let (tau, _) = m.at_speed(3000.0, -(m.omega_max + 0.5));
        assert!((tau - (3000.0 + 0.5 * m.gain)).abs() < 1e-9);
    }
}
