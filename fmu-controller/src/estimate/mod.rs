//! What the controller knows of the plant: estimates from the instruments' readings.
//!
//! No instrument measures a velocity, and every reading is late by its instrument's latency.
//! The estimator keeps one [`Kinematic`] filter per measured coordinate: the unit's pose and
//! the plate's pose as deviations from where the controller sends them (the reference track,
//! known exactly), the drum angles as they are. Each filter updates at its samples' own time
//! stamps (multi-rate: a sample held over a loss, or a slow instrument's repeated sample,
//! changes nothing) and is asked for the pose and its rate at the instant the commands will
//! act, a prediction over the latency and the controller's own sampling delay. The load cells'
//! tensions are used as read (the anchor identification filters them).

mod frame;
pub mod kinematic;

pub use frame::{Frame, Frames, Reading};
pub use kinematic::{Kinematic, Tuning};
use serde::{Deserialize, Serialize};

/// A coordinate's reference and its rate at an instant.
pub type Motion<const N: usize> = ([f64; N], [f64; N]);

/// The sample period the filters' tuning assumes (s): the controller's 5 ms step, at which it
/// sees a new sample of every instrument faster than 200 Hz.
const DESIGN_PERIOD: f64 = 0.005;

/// How fast each group of filters follows its measurements (rad/s): the trade between the
/// noise let through and the lag behind a deviation that changes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Bandwidths {
    /// The unit's pose.
    pub unit: f64,
    /// The plate's pose.
    pub plate: f64,
    /// The drum angles.
    pub drums: f64,
}

/// A filter of bandwidth `omega` that starts at `x0` at `time`.
fn filter(omega: f64, time: f64, x0: f64) -> Kinematic {
    // The steady-state gain depends on q / r only: with r = 1 the acceleration density that
    // puts the filter's corner at omega for samples every DESIGN_PERIOD is omega^4
    // DESIGN_PERIOD.
    let tuning = Tuning {
        q: omega.powi(4) * DESIGN_PERIOD,
        r: 1.0,
    };
    Kinematic::new(tuning, time, x0, [1.0, omega])
}

/// The filters of one instrument's coordinates.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Group<const N: usize> {
    #[serde(with = "arrays")]
    filters: [Kinematic; N],
}

impl<const N: usize> Group<N> {
    fn new(omega: f64, first: &Reading<N>, reference: &[f64; N]) -> Self {
        Group {
            filters: std::array::from_fn(|i| {
                filter(omega, first.stamp, first.values[i] - reference[i])
            }),
        }
    }

    fn update(&mut self, reading: &Reading<N>, reference: &[f64; N]) {
        for (i, f) in self.filters.iter_mut().enumerate() {
            f.update(reading.stamp, reading.values[i] - reference[i]);
        }
    }

    fn at(&self, time: f64, (pose, rate): Motion<N>) -> Motion<N> {
        let mut out = (pose, rate);
        for (i, f) in self.filters.iter().enumerate() {
            let (e, de) = f.at(time);
            out.0[i] += e;
            out.1[i] += de;
        }
        out
    }

    fn time(&self) -> f64 {
        self.filters[0].time()
    }
}

/// The controller's estimate of the plant.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Estimator {
    unit: Group<6>,
    plate: Group<6>,
    drums: Group<4>,
    tensions: Reading<4>,
}

impl Estimator {
    /// Starts every filter at the first frame's readings. `unit` and `plate` give the
    /// references the poses deviate from, at any instant.
    pub fn new(
        bandwidths: Bandwidths,
        first: &Frame,
        unit: impl Fn(f64) -> Motion<6>,
        plate: impl Fn(f64) -> Motion<6>,
    ) -> Self {
        Estimator {
            unit: Group::new(bandwidths.unit, &first.unit, &unit(first.unit.stamp).0),
            plate: Group::new(bandwidths.plate, &first.plate, &plate(first.plate.stamp).0),
            drums: Group::new(bandwidths.drums, &first.drums, &[0.0; 4]),
            tensions: first.tensions,
        }
    }

    /// Processes the samples of `frame` that are newer than those processed.
    pub fn observe(
        &mut self,
        frame: &Frame,
        unit: impl Fn(f64) -> Motion<6>,
        plate: impl Fn(f64) -> Motion<6>,
    ) {
        self.unit.update(&frame.unit, &unit(frame.unit.stamp).0);
        self.plate.update(&frame.plate, &plate(frame.plate.stamp).0);
        self.drums.update(&frame.drums, &[0.0; 4]);
        if frame.tensions.stamp > self.tensions.stamp {
            self.tensions = frame.tensions;
        }
    }

    /// The unit's pose and its rate at `time`, `reference` being the unit's reference then.
    pub fn unit(&self, time: f64, reference: Motion<6>) -> Motion<6> {
        self.unit.at(time, reference)
    }

    /// The plate's pose and its rate at `time`.
    pub fn plate(&self, time: f64, reference: Motion<6>) -> Motion<6> {
        self.plate.at(time, reference)
    }

    /// The drum angles and their rates at `time`.
    pub fn drums(&self, time: f64) -> Motion<4> {
        self.drums.at(time, ([0.0; 4], [0.0; 4]))
    }

    /// The newest load-cell sample.
    pub fn tensions(&self) -> &Reading<4> {
        &self.tensions
    }

    /// Time of the newest tracker sample of the unit processed (s).
    pub fn unit_time(&self) -> f64 {
        self.unit.time()
    }
}

/// Serde for arrays of any length (serde's own impls stop at 32 and are not generic over
/// the length), as sequences.
mod arrays {
    use serde::de::DeserializeOwned;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer, T: Serialize, const N: usize>(
        a: &[T; N],
        s: S,
    ) -> Result<S::Ok, S::Error> {
        a.as_slice().serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>, T: DeserializeOwned, const N: usize>(
        d: D,
    ) -> Result<[T; N], D::Error> {
        let v = Vec::<T>::deserialize(d)?;
        let len = v.len();
        v.try_into()
            .map_err(|_| serde::de::Error::invalid_length(len, &"an array of its length"))
    }
}
