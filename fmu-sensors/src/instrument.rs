//! One instrument: it samples a plant signal at its own rate, delivers each sample a fixed
//! latency later, adds its errors (bias, seeded white noise, quantization) and may lose
//! samples, holding the last good one meanwhile.
//!
//! Sample `j` is taken at `s_j = t0 + j / rate` and arrives at `s_j + latency`; at time `t`
//! the instrument shows the newest sample that has arrived, as a zero-order hold. Its noise
//! and its loss depend only on `j` (counter-based streams), so the same seed gives the same
//! readings whatever the master's step or the order in which it asks for outputs.

use serde::{Deserialize, Serialize};

use crate::history::History;
use crate::noise::Stream;

/// Margin on sample-index arithmetic, in samples, so that a sample instant that falls on a
/// communication point (both multiples of 1 ms, say) is not lost to rounding.
const INDEX_EPS: f64 = 1e-9;

/// Samples searched back for one that was not lost, when several arrive within one call.
const SEARCH: u64 = 64;

/// The errors of one component of the signal.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ComponentError {
    /// Standard deviation of the white noise, in the signal's unit.
    pub noise: f64,
    /// Constant offset, in the signal's unit.
    pub bias: f64,
    /// Resolution: readings are whole multiples of it (0: no quantization).
    pub quantum: f64,
}

impl ComponentError {
    /// White noise only.
    pub fn noise(sd: f64) -> Self {
        ComponentError {
            noise: sd,
            bias: 0.0,
            quantum: 0.0,
        }
    }
}

/// When an instrument samples and how it loses samples.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Timing {
    /// Sample rate (Hz), > 0.
    pub rate: f64,
    /// Time from taking a sample to its arrival (s), >= 0.
    pub latency: f64,
    /// Probability that a burst of samples is lost, in [0, 1).
    pub dropout: f64,
    /// Samples per lost burst, >= 1.
    pub dropout_length: u32,
}

impl Timing {
    /// Samples at `rate` (Hz) arriving `latency` (s) later, none lost.
    pub fn every(rate: f64, latency: f64) -> Self {
        Timing {
            rate,
            latency,
            dropout: 0.0,
            dropout_length: 1,
        }
    }
}

/// The sample an instrument shows.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Shown {
    /// When it was taken (s).
    stamp: f64,
    /// Readings, one per component.
    values: Vec<f64>,
    /// It is the newest sample due (not a predecessor held over a loss).
    newest: bool,
    /// It is a sample that arrived (not the placeholder shown before any did).
    good: bool,
}

/// An instrument and the part of the signal's past it still needs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Instrument {
    timing: Timing,
    errors: Vec<ComponentError>,
    noise: Vec<Stream>,
    loss: Stream,
    t0: f64,
    history: History,
    /// Index of the sample due at the last read.
    due: Option<u64>,
    /// Index due at the read before it: the samples after it arrived at the last read.
    before: Option<u64>,
    shown: Shown,
    /// Time stamp of the newest good sample shown before the last read's arrivals.
    held: Option<f64>,
    /// Its readings.
    held_values: Vec<f64>,
    /// The history changed since `shown` was computed.
    stale: bool,
}

impl Instrument {
    /// An instrument starting at `t0`; `channel` separates its random streams from those of
    /// the other instruments under the same seed. `capacity` reports are kept without
    /// allocating.
    pub fn new(
        timing: Timing,
        errors: Vec<ComponentError>,
        seed: i32,
        channel: u64,
        t0: f64,
        capacity: usize,
    ) -> Self {
        let width = errors.len();
        let noise = (0..width as u64)
            .map(|c| Stream::new(seed, channel * 64 + c))
            .collect();
        let blank = Shown {
            stamp: t0,
            values: vec![0.0; width],
            newest: false,
            good: false,
        };
        Instrument {
            timing,
            errors,
            noise,
            loss: Stream::new(seed, channel * 64 + 63),
            t0,
            history: History::new(width, capacity),
            due: None,
            before: None,
            held: None,
            held_values: vec![0.0; width],
            shown: blank,
            stale: true,
        }
    }

    /// Records the true signal as the plant reported it at `time`.
    pub fn record(&mut self, time: f64, values: &[f64]) {
        self.history.record(time, values);
        self.stale = true;
    }

    fn instant(&self, j: u64) -> f64 {
        self.t0 + j as f64 / self.timing.rate
    }

    fn lost(&self, j: u64) -> bool {
        let t = &self.timing;
        t.dropout > 0.0 && self.loss.uniform(j / u64::from(t.dropout_length)) < t.dropout
    }

    /// The newest sample index that has arrived by `now` and whose instant the signal's
    /// history reaches (a master that steps this instrument before the plant cannot give it
    /// the plant's future).
    fn due_at(&self, now: f64) -> u64 {
        let rate = self.timing.rate;
        let arrived = ((now - self.timing.latency - self.t0) * rate + INDEX_EPS).floor();
        let reached = self
            .history
            .newest()
            .map_or(0.0, |t| ((t - self.t0) * rate + INDEX_EPS).floor());
        arrived.min(reached).max(0.0) as u64
    }

    /// Writes sample `j` with its errors into `shown`.
    fn take(&mut self, j: u64) {
        let stamp = self.instant(j);
        self.history.at(stamp, &mut self.shown.values);
        self.shown.stamp = stamp;
        for ((v, e), s) in self
            .shown
            .values
            .iter_mut()
            .zip(&self.errors)
            .zip(&self.noise)
        {
            *v += e.bias + e.noise * s.normal(j);
            if e.quantum > 0.0 {
                *v = e.quantum * (*v / e.quantum).round();
            }
        }
    }

    /// Shows the newest of the samples that arrived at this read and were not lost, or
    /// holds the last good one.
    fn refresh(&mut self, newest: u64) {
        let first = match self.before {
            Some(b) => (b + 1).max(newest.saturating_sub(SEARCH)),
            None => 0,
        };
        match (first..=newest).rev().find(|&k| !self.lost(k)) {
            Some(k) => {
                self.take(k);
                self.shown.newest = k == newest;
                self.shown.good = true;
            }
            None => match self.held {
                Some(stamp) => {
                    self.shown.stamp = stamp;
                    self.shown.values.copy_from_slice(&self.held_values);
                    self.shown.newest = false;
                    self.shown.good = true;
                }
                None => {
                    self.take(0);
                    self.shown.newest = false;
                    self.shown.good = false;
                }
            },
        }
        self.stale = false;
        self.history.forget_before(self.instant(first));
    }

    /// Advances to `now` (times must not go back) and returns what the instrument shows:
    /// the sample's time stamp (s), its readings, and whether it is the newest sample due.
    pub fn read(&mut self, now: f64) -> (f64, &[f64], bool) {
        let j = self.due_at(now);
        if self.due != Some(j) {
            if self.due.is_some() && self.shown.good {
                self.held = Some(self.shown.stamp);
                self.held_values.copy_from_slice(&self.shown.values);
            }
            self.before = self.due;
            self.due = Some(j);
            self.stale = true;
        }
        if self.stale {
            self.refresh(j);
        }
        (self.shown.stamp, &self.shown.values, self.shown.newest)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const H: f64 = 0.005;

    fn timing(rate: f64, latency: f64) -> Timing {
        Timing::every(rate, latency)
    }

    fn exact() -> ComponentError {
        ComponentError::noise(0.0)
    }

    /// Feeds `signal` at the communication points of `steps` steps and reads after each.
    fn run(
        inst: &mut Instrument,
        steps: usize,
        signal: impl Fn(f64) -> f64,
    ) -> Vec<(f64, f64, f64, bool)> {
        (0..=steps)
            .map(|k| {
                let t = k as f64 * H;
                inst.record(t, &[signal(t)]);
                let (stamp, v, newest) = inst.read(t);
                (t, stamp, v[0], newest)
            })
            .collect()
    }

    #[test]
    fn a_step_at_a_communication_point_appears_exactly_one_latency_later() {
        for latency in [0.0, 0.005, 0.01, 0.05] {
            let mut inst = Instrument::new(timing(1000.0, latency), vec![exact()], 1, 0, 0.0, 64);
            let out = run(&mut inst, 60, |t| if t >= 0.1 - 1e-12 { 1.0 } else { 0.0 });
            let first = out.iter().find(|o| o.2 == 1.0).expect("the step arrives");
            assert!(
                (first.0 - (0.1 + latency)).abs() < 1e-12,
                "latency {latency}: at {}",
                first.0
            );
            assert!((first.1 - 0.1).abs() < 1e-12, "stamped {}", first.1);
        }
    }

    #[test]
    fn any_latency_delays_a_ramp_by_exactly_that_latency_plus_the_hold() {
        for latency in [0.0, 0.0013, 0.0049, 0.0123, 0.0371] {
            let rate = 1000.0;
            let mut inst = Instrument::new(timing(rate, latency), vec![exact()], 1, 0, 0.0, 64);
            for (t, stamp, v, _) in run(&mut inst, 40, |t| t).into_iter().skip(10) {
                // The sample shown is the ramp at its own instant, taken no later than
                // `latency` and no earlier than `latency + 1 / rate` before now.
                assert!((v - stamp).abs() < 1e-12);
                let age = t - stamp;
                assert!(
                    age >= latency - 1e-12 && age < latency + 1.0 / rate,
                    "{latency}: {age}"
                );
            }
        }
    }

    #[test]
    fn a_slow_instrument_holds_each_sample_until_the_next() {
        // 40 Hz: a new sample every 25 ms, five communication steps.
        let mut inst = Instrument::new(timing(40.0, 0.0), vec![exact()], 1, 0, 0.0, 64);
        let out = run(&mut inst, 40, |t| t);
        for (t, stamp, v, newest) in out {
            let expected = (t * 40.0 + 1e-9).floor() / 40.0;
            assert!((stamp - expected).abs() < 1e-12, "at {t}: stamp {stamp}");
            assert!((v - expected).abs() < 1e-12, "at {t}: {v}");
            assert!(newest);
        }
    }

    #[test]
    fn samples_between_communication_points_interpolate_the_plant() {
        // A ramp is exact under linear interpolation: a 1 kHz sample at 3 ms reads 3 ms.
        let mut inst = Instrument::new(timing(1000.0, 0.0022), vec![exact()], 1, 0, 0.0, 64);
        let out = run(&mut inst, 10, |t| 2.0 * t);
        let (t, stamp, v, _) = out[4];
        assert!((t - 0.02).abs() < 1e-12);
        assert!((stamp - 0.017).abs() < 1e-12, "stamp {stamp}");
        assert!((v - 0.034).abs() < 1e-12, "value {v}");
    }

    #[test]
    fn readings_are_whole_multiples_of_the_quantum() {
        let q = std::f64::consts::TAU / 8192.0;
        let e = ComponentError {
            noise: 0.0,
            bias: 0.0,
            quantum: q,
        };
        let mut inst = Instrument::new(timing(1000.0, 0.0), vec![e], 1, 0, 0.0, 64);
        // 0.1 rad/s moves 0.65 quanta per 5 ms step: every count shows up, in order.
        let out = run(&mut inst, 400, |t| 0.1 * t);
        let mut levels = Vec::new();
        for (_, stamp, v, _) in &out {
            let counts = v / q;
            assert!((counts - counts.round()).abs() < 1e-9);
            assert!((v - 0.1 * stamp).abs() <= q / 2.0 + 1e-12);
            levels.push(counts.round() as i64);
        }
        assert!(levels.windows(2).all(|w| w[1] - w[0] <= 1 && w[1] >= w[0]));
        levels.dedup();
        let span = 0.1 * 2.0 / q;
        assert_eq!(
            levels.len(),
            span.round() as usize + 1,
            "counts 0 to round(span)"
        );
    }

    #[test]
    fn noise_has_its_mean_its_sigma_and_is_white_at_the_sample_rate() {
        let e = ComponentError {
            noise: 5e-5,
            bias: 2e-5,
            quantum: 0.0,
        };
        // One sample per communication step (200 Hz) so that every sample is seen.
        let mut inst = Instrument::new(timing(200.0, 0.0), vec![e], 42, 0, 0.0, 64);
        let out = run(&mut inst, 100_000, |_| 1.0);
        let errors: Vec<f64> = out.iter().map(|o| o.2 - 1.0).collect();
        let n = errors.len() as f64;
        let mean = errors.iter().sum::<f64>() / n;
        let var = errors.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
        assert!((mean - 2e-5).abs() < 4.0 * 5e-5 / n.sqrt(), "mean {mean}");
        assert!(
            (var.sqrt() / 5e-5 - 1.0).abs() < 4.0 / (2.0 * n).sqrt(),
            "sigma {}",
            var.sqrt()
        );
        // Whiteness: the autocorrelation at lags 1..10 is within the 4-sigma band of
        // 1/sqrt(n) of a white sequence.
        for lag in 1..=10 {
            let r = errors
                .windows(lag + 1)
                .map(|w| (w[0] - mean) * (w[lag] - mean))
                .sum::<f64>()
                / (n * var);
            assert!(r.abs() < 4.0 / n.sqrt(), "lag {lag}: {r}");
        }
    }

    #[test]
    fn lost_samples_hold_the_last_good_one_at_the_configured_rate() {
        let t = Timing {
            rate: 200.0,
            latency: 0.0,
            dropout: 0.1,
            dropout_length: 5,
        };
        let mut inst = Instrument::new(t, vec![exact()], 3, 0, 0.0, 64);
        let out = run(&mut inst, 20_000, |t| t);
        let lost = out.iter().filter(|o| !o.3).count() as f64 / out.len() as f64;
        // Bursts of 5 samples lost with probability 0.1: 10 % of the samples.
        assert!((lost - 0.1).abs() < 0.02, "lost share {lost}");
        for w in out.windows(2) {
            let (_, s1, v1, newest1) = w[1];
            if !newest1 {
                assert_eq!(s1, w[0].1, "a lost sample holds its predecessor's stamp");
                assert_eq!(v1, w[0].2);
            } else {
                assert!((v1 - s1).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn readings_do_not_depend_on_how_often_they_are_read() {
        let e = ComponentError::noise(1e-3);
        let mk = || Instrument::new(timing(1000.0, 0.0037), vec![e], 9, 2, 0.0, 64);
        let (mut every, mut twice) = (mk(), mk());
        for k in 0..400 {
            let t = k as f64 * H;
            let x = (3.0 * t).sin();
            every.record(t, &[x]);
            twice.record(t, &[x + 1.0]);
            twice.read(t);
            // The master sets the inputs again at the same instant: the newer ones count.
            twice.record(t, &[x]);
            let (sa, va, _) = every.read(t);
            let (sa, va) = (sa, va[0]);
            let (sb, vb, _) = twice.read(t);
            assert_eq!(
                (sa.to_bits(), va.to_bits()),
                (sb.to_bits(), vb[0].to_bits())
            );
        }
    }

    #[test]
    fn an_instrument_cannot_sample_beyond_the_plant_reports_it_has() {
        // Latency 0 and the plant's report for this instant not yet there (a master that
        // steps the instruments first): it shows the newest sample the history reaches.
        let mut inst = Instrument::new(timing(1000.0, 0.0), vec![exact()], 1, 0, 0.0, 64);
        inst.record(0.0, &[0.0]);
        inst.record(0.005, &[5.0]);
        let (stamp, v, _) = inst.read(0.010);
        assert!((stamp - 0.005).abs() < 1e-12);
        assert!((v[0] - 5.0).abs() < 1e-12);
    }
}
