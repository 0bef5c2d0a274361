//! A Kalman filter for one coordinate whose motion the controller does not model in full: its
//! deviation from a known reference moves with white-noise acceleration (position and
//! velocity; the acceleration is white noise of spectral density `q`), measured in position
//! with white noise of variance `r`.
//!
//! Why this model and not the local linear plant: the reference's own motion (track, speed,
//! corners) is known exactly, so only the deviation is estimated, and its dynamics (wind,
//! cable stiffness varying over the site, the platform's coupling) change with the pose; a
//! kinematic model of the deviation holds everywhere. The filter is multi-rate: it predicts
//! to each measurement's own time stamp and updates there, and the estimate at any later
//! instant is a prediction from the last measurement, which is how the instrument's latency is
//! compensated.
//!
//! Why no acceleration state: the controller predicts two to three samples ahead (latency plus
//! its own sampling delay), and a prediction that extrapolates an estimated acceleration over
//! that span turns the derivative terms it feeds into high-frequency gain; in the sampled loop
//! of the fine stage that is unstable for derivative gains a velocity-only prediction takes.

use nalgebra::{Matrix2, RowVector2, Vector2};
use serde::{Deserialize, Serialize};

/// The filter's tuning.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tuning {
    /// Spectral density of the deviation's acceleration (unit^2 / s^3).
    pub q: f64,
    /// Variance of the measurement noise (unit^2), quantization included.
    pub r: f64,
}

/// Estimate of one coordinate's deviation from its reference, at the time of the newest
/// measurement processed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Kinematic {
    tuning: Tuning,
    /// Time of the estimate (s).
    time: f64,
    /// Deviation and its rate.
    x: Vector2<f64>,
    p: Matrix2<f64>,
}

/// The transition over `dt` of position and velocity.
fn transition(dt: f64) -> Matrix2<f64> {
    Matrix2::new(1.0, dt, 0.0, 1.0)
}

/// The noise a white acceleration of unit density adds over `dt`.
fn process_noise(dt: f64) -> Matrix2<f64> {
    let d2 = dt * dt;
    Matrix2::new(d2 * dt / 3.0, d2 / 2.0, d2 / 2.0, dt)
}

impl Kinematic {
    /// A filter at `time` that believes the deviation is `x0` within standard deviations
    /// `sd` (position, velocity).
    pub fn new(tuning: Tuning, time: f64, x0: f64, sd: [f64; 2]) -> Self {
        Kinematic {
            tuning,
            time,
            x: Vector2::new(x0, 0.0),
            p: Matrix2::from_diagonal(&Vector2::from(sd.map(|s| s * s))),
        }
    }

    /// Time of the newest measurement processed (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Processes the measured deviation `z` taken at `stamp`; a stamp not after the last one
    /// processed changes nothing (the instrument held its sample).
    pub fn update(&mut self, stamp: f64, z: f64) {
        if stamp <= self.time {
            return;
        }
        let f = transition(stamp - self.time);
        self.x = f * self.x;
        self.p = f * self.p * f.transpose() + process_noise(stamp - self.time) * self.tuning.q;
        self.time = stamp;
        let h = RowVector2::new(1.0, 0.0);
        let s = self.p[(0, 0)] + self.tuning.r;
        let k = self.p.column(0) / s;
        self.x += k * (z - self.x[0]);
        // Joseph form: stays symmetric and positive through many updates.
        let a = Matrix2::identity() - k * h;
        self.p = a * self.p * a.transpose() + k * k.transpose() * self.tuning.r;
    }

    /// The deviation and its rate predicted at `time` (at or after the last measurement).
    pub fn at(&self, time: f64) -> (f64, f64) {
        let x = transition(time - self.time) * self.x;
        (x[0], x[1])
    }

    /// Standard deviation of the position estimate at the last measurement.
    pub fn position_sd(&self) -> f64 {
        self.p[(0, 0)].sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tuning() -> Tuning {
        Tuning { q: 1.0, r: 1e-8 }
    }

    #[test]
    fn it_converges_from_a_wrong_start_on_a_constant_velocity() {
        // Truth: deviation 2 mm + 1 mm/s t; the filter starts at 0 believing 5 mm sd.
        let mut f = Kinematic::new(tuning(), 0.0, 0.0, [5e-3, 1e-2]);
        for k in 1..=400 {
            let t = k as f64 * 0.005;
            f.update(t, 2e-3 + 1e-3 * t);
        }
        let (e, v) = f.at(2.0);
        assert!((e - 4e-3).abs() < 1e-7, "position {e}");
        assert!((v - 1e-3).abs() < 1e-5, "velocity {v}");
    }

    #[test]
    fn the_prediction_over_a_latency_is_exact_for_a_constant_velocity() {
        let mut f = Kinematic::new(tuning(), 0.0, 0.0, [1e-3, 1e-2]);
        let truth = |t: f64| 1e-3 + 0.02 * t;
        for k in 1..=1000 {
            let t = k as f64 * 0.001;
            f.update(t, truth(t));
        }
        // Measured up to 1 s; asked at 1.012 s (a 12 ms latency and step).
        let (e, v) = f.at(1.012);
        assert!((e - truth(1.012)).abs() < 1e-9, "position {e}");
        assert!((v - 0.02).abs() < 1e-7, "velocity {v}");
    }

    #[test]
    fn noise_is_smoothed_below_the_measurement_noise() {
        // White noise of 50 um on a resting coordinate: the estimate's error is smaller.
        let stream = fmu_sensors::noise::Stream::new(7, 0);
        let r = 50e-6_f64.powi(2);
        let mut f = Kinematic::new(Tuning { q: 1e-2, r }, 0.0, 0.0, [1e-3, 1e-2]);
        let mut sq = 0.0;
        let n = 20_000_u64;
        for k in 1..=n {
            let t = k as f64 * 0.005;
            f.update(t, 50e-6 * stream.normal(k));
            if k > 1000 {
                sq += f.at(t).0.powi(2);
            }
        }
        let rms = (sq / (n - 1000) as f64).sqrt();
        assert!(rms < 0.8 * 50e-6, "estimate rms {rms}");
        assert!(
            (f.position_sd() - rms).abs() < 0.3 * rms,
            "sd {} rms {rms}",
            f.position_sd()
        );
    }

    #[test]
    fn a_held_sample_changes_nothing() {
        let mut f = Kinematic::new(tuning(), 0.0, 0.0, [1e-3, 1e-2]);
        f.update(0.01, 1e-3);
        let before = f.clone();
        f.update(0.01, 5e-3);
        f.update(0.005, 5e-3);
        assert_eq!(f, before);
    }
}
