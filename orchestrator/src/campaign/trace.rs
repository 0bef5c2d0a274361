//! A run's trace: a decimated record of the outputs the campaign's figures draw. Only runs that
//! appear in a figure keep one (a thesis campaign has about a hundred runs of up to 400 s).

use crate::master::{Ports, RunError};
use crate::observe::Observer;

/// A trace keeps every 10th communication point: at the 5 ms step that is 20 Hz, ten samples
/// per period of the fastest motion the figures show (the fine stage's swing of a few Hz), and
/// a 400 s run keeps 8 000 points per channel, more than a 1000-pixel-wide figure can show.
/// Peaks between samples are not lost to the report: its tables come from every point.
pub const TRACE_EVERY: u64 = 10;

/// The name of the time axis in a trace (always recorded; not an output).
pub const TIME: &str = "time";

/// The recorded channels of one run, each as long as its time axis.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trace {
    time: Vec<f64>,
    names: Vec<&'static str>,
    columns: Vec<Vec<f64>>,
}

impl Trace {
    /// The values of an output (or [`TIME`]) at the kept points, if the run had that output.
    pub fn channel(&self, name: &str) -> Option<&[f64]> {
        if name == TIME {
            return Some(&self.time);
        }
        let i = self.names.iter().position(|n| *n == name)?;
        Some(&self.columns[i])
    }
}

/// The observer that records a [`Trace`] of the named outputs.
#[derive(Debug)]
pub(super) struct Tracer {
    wanted: Vec<&'static str>,
    at: Vec<(usize, usize)>,
    capacity: usize,
    seen: u64,
    trace: Trace,
}

impl Tracer {
    /// Records `channels` over a run of `points` communication points.
    pub fn new(channels: &[&'static str], points: u64) -> Self {
        Tracer {
            wanted: channels.to_vec(),
            at: Vec::new(),
            capacity: usize::try_from(points.div_ceil(TRACE_EVERY)).unwrap_or(0),
            seen: 0,
            trace: Trace::default(),
        }
    }

    /// The trace; an output the system does not have is absent from it.
    pub fn into_trace(self) -> Trace {
        self.trace
    }
}

impl Observer for Tracer {
    fn start(&mut self, _names: &[String], outputs: &[Ports]) -> std::io::Result<()> {
        for &name in &self.wanted {
            let found = outputs
                .iter()
                .enumerate()
                .find_map(|(s, p)| p.real_names.iter().position(|n| n == name).map(|i| (s, i)));
            if let Some(at) = found {
                self.at.push(at);
                self.trace.names.push(name);
                self.trace.columns.push(Vec::with_capacity(self.capacity));
            }
        }
        self.trace.time.reserve(self.capacity);
        Ok(())
    }

    fn record(&mut self, time: f64, outputs: &[Ports]) -> std::io::Result<()> {
        if self.seen % TRACE_EVERY == 0 {
            self.trace.time.push(time);
            for (column, &(s, i)) in self.trace.columns.iter_mut().zip(&self.at) {
                column.push(outputs[s].real[i]);
            }
        }
        self.seen += 1;
        Ok(())
    }

    fn finish(&mut self, _error: Option<&RunError>) -> std::io::Result<()> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_trace_keeps_every_tenth_point_of_the_outputs_present() {
        let mut out = vec![Ports {
            real: vec![0.0, 0.0],
            real_names: vec!["e_A".into(), "x_A".into()],
            ..Ports::default()
        }];
        let mut t = Tracer::new(&["x_A", "sag_1"], 101);
        t.start(&["Coarse".into()], &out).unwrap();
        for k in 0..101 {
            out[0].real = vec![-1.0, f64::from(k)];
            t.record(f64::from(k) * 0.005, &out).unwrap();
        }
        t.finish(None).unwrap();
        let trace = t.into_trace();
        let x: Vec<f64> = (0..=10).map(|k| f64::from(k * 10)).collect();
        assert_eq!(trace.channel("x_A"), Some(x.as_slice()));
        assert_eq!(trace.channel(TIME).unwrap().len(), 11);
        assert!((trace.channel(TIME).unwrap()[10] - 0.5).abs() < 1e-12);
        assert_eq!(trace.channel("sag_1"), None);
        assert_eq!(trace.channel("e_A"), None, "not asked for");
    }
}
