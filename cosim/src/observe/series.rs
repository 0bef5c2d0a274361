//! Time series of chosen outputs, kept in memory for plots and traces. The memory stays bounded
//! whatever the length of the run: a series keeps every `every`-th communication point, and
//! once it holds `capacity` points it drops every other one and keeps every `2 every`-th point
//! from then on. The kept points are always evenly spaced, so a long run is drawn from fewer
//! points rather than cut short. (Statistics that must see every point belong in an observer
//! of their own, which accumulates instead of storing.)

use std::io;

use super::Observer;
use crate::master::{Ports, RunError};

/// The name of the time axis of a [`Series`] (and the first column of the CSV results).
pub const TIME: &str = "time";

/// The recorded channels of one run, each as long as its time axis.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Series {
    time: Vec<f64>,
    names: Vec<String>,
    columns: Vec<Vec<f64>>,
}

impl Series {
    /// The times of the kept points.
    pub fn time(&self) -> &[f64] {
        &self.time
    }

    /// The values of a recorded channel (or the time axis, [`TIME`]) at the kept points; `None`
    /// if the system had no such output.
    pub fn channel(&self, name: &str) -> Option<&[f64]> {
        if name == TIME {
            return Some(&self.time);
        }
        let i = self.names.iter().position(|n| n == name)?;
        Some(&self.columns[i])
    }

    /// The channels found, in the order asked for.
    pub fn names(&self) -> &[String] {
        &self.names
    }
}

/// Where a channel's value is in the outputs.
#[derive(Debug, Clone, Copy)]
enum Source {
    Real(usize, usize),
    Int(usize, usize),
    Bool(usize, usize),
}

/// The observer that records a [`Series`].
#[derive(Debug)]
pub struct TimeSeries {
    wanted: Vec<String>,
    sources: Vec<Source>,
    every: u64,
    capacity: usize,
    reserve: usize,
    seen: u64,
    series: Series,
}

/// Finds `name` among the outputs: as `component.variable` first, then as an output name of
/// any component (the first in declaration order that has one).
fn find(names: &[String], outputs: &[Ports], name: &str) -> Option<Source> {
    let in_ports = |s: usize, var: &str| {
        let p = &outputs[s];
        let at = |list: &[String]| list.iter().position(|n| n == var);
        at(&p.real_names)
            .map(|i| Source::Real(s, i))
            .or_else(|| at(&p.int_names).map(|i| Source::Int(s, i)))
            .or_else(|| at(&p.bool_names).map(|i| Source::Bool(s, i)))
    };
    let qualified = name.split_once('.').and_then(|(component, var)| {
        let s = names.iter().position(|n| n == component)?;
        in_ports(s, var)
    });
    qualified.or_else(|| (0..outputs.len()).find_map(|s| in_ports(s, name)))
}

/// Drops the entries at odd positions.
fn keep_even(values: &mut Vec<f64>) {
    let mut position = 0usize;
    values.retain(|_| {
        position += 1;
        position % 2 == 1
    });
}

impl TimeSeries {
    /// Records `channels` (see [`Series::channel`]; an output the system does not have is left
    /// out) at every `every`-th point, keeping at most `capacity` points (at least two).
    pub fn new<S: Into<String>>(
        channels: impl IntoIterator<Item = S>,
        every: u64,
        capacity: usize,
    ) -> Self {
        TimeSeries {
            wanted: channels.into_iter().map(Into::into).collect(),
            sources: Vec::new(),
            every: every.max(1),
            capacity: capacity.max(2),
            reserve: 0,
            seen: 0,
            series: Series::default(),
        }
    }

    /// Reserves room for a run of `points` communication points, so a run that fits the
    /// capacity never reallocates while stepping.
    pub fn expecting(mut self, points: u64) -> Self {
        let kept = usize::try_from(points.div_ceil(self.every)).unwrap_or(usize::MAX);
        self.reserve = kept.min(self.capacity);
        self
    }

    /// Every how many communication points a point is kept now.
    pub fn stride(&self) -> u64 {
        self.every
    }

    /// What has been recorded so far.
    pub fn series(&self) -> &Series {
        &self.series
    }

    /// The recorded series.
    pub fn into_series(self) -> Series {
        self.series
    }

    /// Keeps every other point and doubles the stride.
    fn thin_out(&mut self) {
        keep_even(&mut self.series.time);
        self.series.columns.iter_mut().for_each(keep_even);
        self.every *= 2;
    }
}

impl Observer for TimeSeries {
    fn start(&mut self, names: &[String], outputs: &[Ports]) -> io::Result<()> {
        for name in &self.wanted {
            if let Some(source) = find(names, outputs, name) {
                self.sources.push(source);
                self.series.names.push(name.clone());
                self.series.columns.push(Vec::with_capacity(self.reserve));
            }
        }
        self.series.time.reserve(self.reserve);
        Ok(())
    }

    fn record(&mut self, time: f64, outputs: &[Ports]) -> io::Result<()> {
        if self.seen % self.every == 0 && self.series.time.len() == self.capacity {
            self.thin_out();
        }
        if self.seen % self.every == 0 {
            self.series.time.push(time);
            for (column, source) in self.series.columns.iter_mut().zip(&self.sources) {
                column.push(match *source {
                    Source::Real(s, i) => outputs[s].real[i],
                    Source::Int(s, i) => f64::from(outputs[s].int[i]),
                    Source::Bool(s, i) => f64::from(outputs[s].bool[i]),
                });
            }
        }
        self.seen += 1;
        Ok(())
    }

    fn finish(&mut self, _error: Option<&RunError>) -> io::Result<()> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two components: `a` with Real outputs x, y and Boolean b; `c` with Real output x.
    fn outputs() -> (Vec<String>, Vec<Ports>) {
        let a = Ports {
            real: vec![0.0, 0.0],
            real_names: vec!["x".into(), "y".into()],
            bool: vec![0],
            bool_names: vec!["b".into()],
            ..Ports::default()
        };
        let c = Ports {
            real: vec![0.0],
            real_names: vec!["x".into()],
            ..Ports::default()
        };
        (vec!["a".into(), "c".into()], vec![a, c])
    }

    /// Records points 0..n with y = k, c.x = -k and b = k odd.
    fn record(t: &mut TimeSeries, n: u32) {
        let (names, mut out) = outputs();
        t.start(&names, &out).unwrap();
        for k in 0..n {
            out[0].real[1] = f64::from(k);
            out[0].bool[0] = i32::from(k % 2 == 1);
            out[1].real[0] = -f64::from(k);
            t.record(f64::from(k) * 0.005, &out).unwrap();
        }
        t.finish(None).unwrap();
    }

    #[test]
    fn every_tenth_point_of_the_outputs_present_is_kept() {
        let mut t = TimeSeries::new(["y", "sag_1"], 10, 1000).expecting(101);
        record(&mut t, 101);
        let s = t.into_series();
        let y: Vec<f64> = (0..=10).map(|k| f64::from(k * 10)).collect();
        assert_eq!(s.channel("y"), Some(y.as_slice()));
        assert_eq!(s.channel(TIME).unwrap().len(), 11);
        assert!((s.time()[10] - 0.5).abs() < 1e-12);
        assert_eq!(s.channel("sag_1"), None, "not an output");
        assert_eq!(s.channel("x"), None, "not asked for");
        assert_eq!(s.names(), ["y"]);
    }

    #[test]
    fn qualified_names_pick_the_component_and_bare_names_the_first_one() {
        let mut t = TimeSeries::new(["c.x", "x", "a.b"], 1, 100);
        record(&mut t, 4);
        let s = t.into_series();
        assert_eq!(s.channel("c.x"), Some(&[0.0, -1.0, -2.0, -3.0][..]));
        assert_eq!(s.channel("x"), Some(&[0.0; 4][..]), "a's x");
        assert_eq!(
            s.channel("a.b"),
            Some(&[0.0, 1.0, 0.0, 1.0][..]),
            "a Boolean as 0 / 1"
        );
    }

    #[test]
    fn a_long_run_is_thinned_to_evenly_spaced_points_within_the_capacity() {
        let mut t = TimeSeries::new(["y"], 1, 64).expecting(100_000);
        record(&mut t, 100_000);
        assert_eq!(t.stride(), 2048, "thinned last at point 64 x 1024");
        let s = t.into_series();
        let y = s.channel("y").unwrap();
        assert!(y.len() <= 64 && y.len() > 32, "{} points", y.len());
        for (k, v) in y.iter().enumerate() {
            assert_eq!(*v, (k * 2048) as f64, "point {k}");
        }
        assert_eq!(s.time().len(), y.len());
        assert_eq!(s.time()[1], 2048.0 * 0.005);
    }
}
