//! Observers: what records a run (libcosim's observer layer). The master calls `start` once,
//! `record` at every communication point and `finish` exactly once, also when the run fails,
//! so whatever was computed reaches the disk.

mod csv;
mod progress;
mod series;

pub use csv::{column_names, CsvWriter};
pub use progress::Progress;
pub use series::{Series, TimeSeries, TIME};

use crate::master::{Ports, RunError};

/// Receives the outputs of every component at every communication point.
pub trait Observer {
    /// Called before the first point with the component names and their (not yet read)
    /// outputs, so columns can be resolved to indices once.
    fn start(&mut self, names: &[String], outputs: &[Ports]) -> std::io::Result<()>;
    /// Called at every communication point, including the start time.
    fn record(&mut self, time: f64, outputs: &[Ports]) -> std::io::Result<()>;
    /// Called once at the end; `error` says why the run stopped early, if it did.
    fn finish(&mut self, error: Option<&RunError>) -> std::io::Result<()>;
}
