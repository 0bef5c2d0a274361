//! A run's trace: the engine's time series of the outputs the campaign's figures draw. Only
//! runs that appear in a figure keep one (a thesis campaign has about a hundred runs of up to
//! 400 s).

use cosim::observe::{Series, TimeSeries};

/// A trace keeps every 10th communication point: at the 5 ms step that is 20 Hz, ten samples
/// per period of the fastest motion the figures show (the fine stage's swing of a few Hz), and
/// a 400 s run keeps 8 000 points per channel, more than a 1000-pixel-wide figure can show.
/// Peaks between samples are not lost to the report: its tables come from every point.
pub const TRACE_EVERY: u64 = 10;

/// The most points a trace keeps: every 10th point of a run of up to 819 s, longer than any
/// campaign run, so no trace is thinned further.
const TRACE_POINTS: usize = 1 << 14;

/// The recorded outputs of one run.
pub type Trace = Series;

/// The observer recording the trace of `channels` over a run of `points` communication points.
pub(super) fn tracer(channels: &[&'static str], points: u64) -> TimeSeries {
    TimeSeries::new(channels.iter().copied(), TRACE_EVERY, TRACE_POINTS).expecting(points)
}
