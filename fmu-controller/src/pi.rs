//! Proportional-integral action in task space, shared by the coarse stage (5-1) and the fine
//! stage (7-2): u = J (K_P e + K_I int e), with J the stage's Jacobian transpose applied by the
//! caller.
//!
//! The integral runs in the task coordinates (x_A, y_A for the coarse stage; the six plate
//! coordinates for the fine stage), advanced once per communication step with the error held,
//! which is the exact integral of the held signal.
//!
//! Anti-windup, two layers: (1) each integral term is clamped to +-`integral_max` (in the units
//! of K_I int e, before the Jacobian); (2) conditional integration: while the actuators'
//! command is saturated, an integral that would grow further in magnitude is frozen.
//! Clamping the state rather than the output keeps the integrator ready to unwind at once when
//! the error changes sign.

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// Gains and integral state of an N-axis PI.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pi<const N: usize> {
    /// Proportional gains, the diagonal of K_P.
    pub kp: SVector<f64, N>,
    /// Integral gains, the diagonal of K_I.
    pub ki: SVector<f64, N>,
    /// Bound of each integral term |K_I int e| (anti-windup).
    pub integral_max: f64,
    /// int e dt per axis.
    integral: SVector<f64, N>,
}

impl<const N: usize> Pi<N> {
    /// A PI at rest (zero integral).
    pub fn new(kp: SVector<f64, N>, ki: SVector<f64, N>, integral_max: f64) -> Self {
        Pi {
            kp,
            ki,
            integral_max,
            integral: SVector::zeros(),
        }
    }

    /// K_P e + K_I int e for error `e`, in task space.
    pub fn output(&self, e: &SVector<f64, N>) -> SVector<f64, N> {
        self.kp.component_mul(e) + self.ki.component_mul(&self.integral)
    }

    /// The integral term K_I int e alone.
    pub fn integral_term(&self) -> SVector<f64, N> {
        self.ki.component_mul(&self.integral)
    }

    /// Integrates the held error `e` over `h` \[s\]. With `saturated`, an axis whose integral
    /// would grow in magnitude keeps its value (conditional integration); every axis is then
    /// clamped to |K_I int e| <= `integral_max`.
    pub fn advance(&mut self, e: &SVector<f64, N>, h: f64, saturated: bool) {
        for j in 0..N {
            let next = self.integral[j] + e[j] * h;
            let grows = next.abs() > self.integral[j].abs();
            if !(saturated && grows) {
                self.integral[j] = next;
            }
            if self.ki[j] > 0.0 {
                let bound = self.integral_max / self.ki[j];
                self.integral[j] = self.integral[j].clamp(-bound, bound);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    /// K_P = 500 and K_I = 2000 on both axes, the integral term bounded by
    /// `integral_max`.
    fn gains_500_2000(integral_max: f64) -> Pi<2> {
        Pi::new(
            Vector2::new(500.0, 500.0),
            Vector2::new(2000.0, 2000.0),
            integral_max,
        )
    }

    #[test]
    fn integrates_a_held_error_exactly() {
        let mut pi = gains_500_2000(1e9);
        let e = Vector2::new(0.01, -0.02);
        for _ in 0..200 {
            pi.advance(&e, 0.005, false);
        }
        // One second of error: K_P e + K_I e t.
        let u = pi.output(&e);
        assert!(
            (u - Vector2::new(5.0 + 20.0, -10.0 - 40.0)).norm() < 1e-9,
            "{u}"
        );
    }

    #[test]
    fn the_integral_term_stays_within_its_bound() {
        let mut pi = gains_500_2000(300.0);
        for _ in 0..10_000 {
            pi.advance(&Vector2::new(0.5, -0.5), 0.005, false);
        }
        assert_eq!(pi.integral_term(), Vector2::new(300.0, -300.0));
        // It unwinds at once when the error turns: one step of -0.5 m takes 5 N m off.
        pi.advance(&Vector2::new(-0.5, 0.5), 0.005, false);
        assert!((pi.integral_term().x - 295.0).abs() < 1e-9);
    }

    #[test]
    fn saturation_freezes_growth_but_not_unwinding() {
        let mut pi = Pi::new(Vector2::new(1.0, 1.0), Vector2::new(1.0, 1.0), 1e9);
        pi.advance(&Vector2::new(1.0, 1.0), 1.0, false);
        pi.advance(&Vector2::new(1.0, -1.0), 1.0, true);
        assert_eq!(pi.integral_term(), Vector2::new(1.0, 0.0));
    }
}
