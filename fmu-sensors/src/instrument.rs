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
mod tests;
