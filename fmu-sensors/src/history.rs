//! The recent past of a signal as the plant reported it at communication points, so that an
//! instrument can sample it at its own instants: between two reports the signal is taken as
//! linear in time (the plants' outputs are smooth over one communication step).

use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

/// A sampling instant this close to a report, as a share of the reports' interval, is the
/// report's own: a plant's clock t + h can be an ulp off the instant k h an instrument samples
/// at, and a master that has not yet handed over the next report holds this one there, so
/// interpolating towards the next would make the reading depend on the master's order.
const SAME_INSTANT: f64 = 1e-9;

/// Time-stamped reports of a signal of `width` components, oldest first, times increasing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct History {
    width: usize,
    times: VecDeque<f64>,
    /// `width` values per report, in the order of `times`.
    values: VecDeque<f64>,
}

impl History {
    /// An empty history with room for `capacity` reports before it allocates again.
    pub fn new(width: usize, capacity: usize) -> Self {
        History {
            width,
            times: VecDeque::with_capacity(capacity),
            values: VecDeque::with_capacity(capacity * width),
        }
    }

    /// Records `values` at `time`. A report at the time of the newest replaces it (the master
    /// set new inputs for the same instant); one older than the newest is ignored, since
    /// the plant's clock does not run backwards.
    pub fn record(&mut self, time: f64, values: &[f64]) {
        debug_assert_eq!(values.len(), self.width);
        match self.times.back() {
            Some(&last) if time < last => {}
            Some(&last) if time == last => {
                let start = self.values.len() - self.width;
                for (slot, v) in self.values.range_mut(start..).zip(values) {
                    *slot = *v;
                }
            }
            _ => {
                self.times.push_back(time);
                self.values.extend(values.iter().copied());
            }
        }
    }

    /// Forgets reports that no sample at or after `time` can need: all but the newest one at
    /// or before it.
    pub fn forget_before(&mut self, time: f64) {
        while self.times.len() >= 2 && self.times[1] <= time {
            self.times.pop_front();
            for _ in 0..self.width {
                self.values.pop_front();
            }
        }
    }

    /// Time of the newest report.
    pub fn newest(&self) -> Option<f64> {
        self.times.back().copied()
    }

    /// Time of the oldest report kept.
    pub fn oldest(&self) -> Option<f64> {
        self.times.front().copied()
    }

    /// The signal at `time`, interpolated linearly between the two reports around it and
    /// held constant outside the reports kept. Writes nothing when the history is empty.
    pub fn at(&self, time: f64, out: &mut [f64]) {
        let n = self.times.len();
        if n == 0 {
            return;
        }
        let w = self.width;
        // Index of the first report after `time`.
        let after = self.times.partition_point(|&t| t <= time);
        if after == 0 || after == n {
            let k = if after == 0 { 0 } else { n - 1 };
            for (c, o) in out.iter_mut().enumerate().take(w) {
                *o = self.values[k * w + c];
            }
            return;
        }
        let (t0, t1) = (self.times[after - 1], self.times[after]);
        let f = (time - t0) / (t1 - t0);
        for (c, o) in out.iter_mut().enumerate().take(w) {
            let v0 = self.values[(after - 1) * w + c];
            let v1 = self.values[after * w + c];
            *o = if f < SAME_INSTANT {
                v0
            } else {
                v0 + f * (v1 - v0)
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_between_reports_and_holds_outside() {
        let mut h = History::new(2, 4);
        h.record(0.0, &[0.0, 10.0]);
        h.record(1.0, &[2.0, 10.0]);
        h.record(2.0, &[2.0, 0.0]);
        let mut out = [0.0; 2];
        h.at(0.25, &mut out);
        assert_eq!(out, [0.5, 10.0]);
        h.at(1.5, &mut out);
        assert_eq!(out, [2.0, 5.0]);
        h.at(-1.0, &mut out);
        assert_eq!(out, [0.0, 10.0]);
        h.at(7.0, &mut out);
        assert_eq!(out, [2.0, 0.0]);
        h.at(1.0, &mut out);
        assert_eq!(out, [2.0, 10.0]);
    }

    #[test]
    fn a_report_at_the_same_time_replaces_and_an_older_one_is_ignored() {
        let mut h = History::new(1, 4);
        h.record(0.0, &[1.0]);
        h.record(0.0, &[3.0]);
        h.record(-0.5, &[9.0]);
        let mut out = [0.0];
        h.at(0.0, &mut out);
        assert_eq!(out, [3.0]);
        assert_eq!((h.oldest(), h.newest()), (Some(0.0), Some(0.0)));
    }

    #[test]
    fn forgetting_keeps_the_report_a_later_sample_interpolates_from() {
        let mut h = History::new(1, 4);
        for k in 0..5 {
            h.record(f64::from(k), &[f64::from(k)]);
        }
        h.forget_before(2.5);
        assert_eq!(h.oldest(), Some(2.0));
        let mut out = [0.0];
        h.at(2.5, &mut out);
        assert_eq!(out, [2.5]);
    }
}
