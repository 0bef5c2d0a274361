//! What the instruments show at one instant (a frame), and the choice of the frame a digital
//! controller that samples at t would read.
//!
//! A master hands this FMU the instruments' frame of t + h before stepping it from t when it
//! steps the plants and the instruments first (Gauss-Seidel), and the frame of t when it
//! exchanges after every FMU stepped (Jacobi). Keeping the last two frames and reading the
//! one shown at t makes the controller's inputs the same under either.

use serde::{Deserialize, Serialize};

/// One instrument's sample: when it was taken and what it reads.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Reading<const N: usize> {
    /// Time the sample was taken (s).
    pub stamp: f64,
    /// The readings.
    #[serde(with = "super::arrays")]
    pub values: [f64; N],
}

/// Everything the instruments show at `time`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Frame {
    /// When the instruments showed it (s).
    pub time: f64,
    /// The unit's tracker: x_A .. psi_A.
    pub unit: Reading<6>,
    /// The platform's tracker: x_B .. zeta_B.
    pub plate: Reading<6>,
    /// The drum encoders.
    pub drums: Reading<4>,
    /// The load cells.
    pub tensions: Reading<4>,
}

/// The last two frames received.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Frames {
    newest: Option<Frame>,
    before: Option<Frame>,
}

/// Whether two times (s) are the same communication point.
fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(1.0)
}

impl Frames {
    /// Receives a frame; one of the same time as the newest replaces it.
    pub fn push(&mut self, frame: Frame) {
        match self.newest {
            Some(n) if same(n.time, frame.time) => {}
            Some(_) => self.before = self.newest,
            None => {}
        }
        self.newest = Some(frame);
    }

    /// The newest frame shown at or before `time`.
    pub fn as_of(&self, time: f64) -> Option<&Frame> {
        let shown = |f: &&Frame| f.time <= time || same(f.time, time);
        self.newest
            .as_ref()
            .filter(shown)
            .or(self.before.as_ref().filter(shown))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(time: f64) -> Frame {
        let r6 = Reading {
            stamp: time,
            values: [time; 6],
        };
        let r4 = Reading {
            stamp: time,
            values: [time; 4],
        };
        Frame {
            time,
            unit: r6,
            plate: r6,
            drums: r4,
            tensions: r4,
        }
    }

    #[test]
    fn the_frame_of_t_is_read_whether_it_came_last_or_before() {
        let mut gauss_seidel = Frames::default();
        gauss_seidel.push(frame(0.0));
        gauss_seidel.push(frame(0.005));
        let mut jacobi = Frames::default();
        jacobi.push(frame(0.0));
        assert_eq!(gauss_seidel.as_of(0.0), jacobi.as_of(0.0));
        gauss_seidel.push(frame(0.010));
        jacobi.push(frame(0.005));
        assert_eq!(gauss_seidel.as_of(0.005), jacobi.as_of(0.005));
        assert_eq!(jacobi.as_of(0.005).map(|f| f.time), Some(0.005));
    }

    #[test]
    fn a_frame_of_the_same_instant_replaces_the_newest() {
        let mut f = Frames::default();
        f.push(frame(0.0));
        f.push(frame(0.005));
        let mut again = frame(0.005);
        again.unit.values[0] = 9.0;
        f.push(again);
        assert_eq!(f.as_of(0.005).map(|f| f.unit.values[0]), Some(9.0));
        assert_eq!(f.as_of(0.001).map(|f| f.time), Some(0.0));
    }
}
