//! What a run is asked to do (the experiment, the components) and what it reports.

use std::time::Duration;

use super::slave::Slave;

/// How slaves exchange values within one communication step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// Slaves step one after another in evaluation order, each taking the newest outputs of the
    /// slaves before it: fewer delays in a chain, the default.
    #[default]
    GaussSeidel,
    /// All slaves step from the same inputs, then exchange (libcosim's fixed-step algorithm).
    Jacobi,
}

/// The experiment: start, stop and communication step (s), and the algorithm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    /// Start time (s).
    pub start: f64,
    /// Stop time (s); the run ends at the first communication point at or after it.
    pub stop: f64,
    /// Communication step (s).
    pub step: f64,
    /// Gauss-Seidel or Jacobi.
    pub algorithm: Algorithm,
}

/// What a completed run did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunStats {
    /// Communication steps taken.
    pub steps: u64,
    /// Simulated time at the end (s).
    pub end_time: f64,
    /// Wall-clock time of initialization and stepping.
    pub wall: Duration,
}

/// A named slave in the system.
pub struct Component {
    /// The component (instance) name.
    pub name: String,
    /// The model.
    pub slave: Box<dyn Slave>,
}
