//! Mock-slave tests of the master: evaluation order, Gauss-Seidel against Jacobi, algebraic
//! loops ([`algorithm`]); wiring errors and what happens to results when a run fails
//! ([`errors`]); reading variables and saving states ([`state`]). The helpers below build the
//! small systems they share.

mod algorithm;
mod errors;
mod state;

use std::sync::atomic::AtomicBool;

use super::mock::MockSlave;
use super::*;
use crate::observe::Observer;

pub(super) fn conn(a: &str, b: &str) -> Connection {
    let split = |s: &str| {
        let (c, v) = s.split_once('.').unwrap();
        VarRef::new(c, v)
    };
    Connection {
        from: split(a),
        to: split(b),
    }
}

pub(super) fn comp(name: &str, slave: MockSlave) -> Component {
    Component {
        name: name.into(),
        slave: Box::new(slave),
    }
}

pub(super) fn exp(stop: f64, step: f64, algorithm: Algorithm) -> Experiment {
    Experiment {
        start: 0.0,
        stop,
        step,
        algorithm,
    }
}

/// Records the first Real output of every component at every point.
#[derive(Default)]
pub(super) struct Recorder {
    pub(super) rows: Vec<(f64, Vec<f64>)>,
    pub(super) finished_with: Option<Option<String>>,
}

impl Observer for Recorder {
    fn start(&mut self, _: &[String], _: &[Ports]) -> std::io::Result<()> {
        Ok(())
    }
    fn record(&mut self, time: f64, outputs: &[Ports]) -> std::io::Result<()> {
        self.rows.push((
            time,
            outputs
                .iter()
                .map(|p| p.real.first().copied().unwrap_or(f64::NAN))
                .collect(),
        ));
        Ok(())
    }
    fn finish(&mut self, error: Option<&RunError>) -> std::io::Result<()> {
        self.finished_with = Some(error.map(|e| e.to_string()));
        Ok(())
    }
}

/// A clock: output y = time at the end of each step (no inputs).
pub(super) fn clock() -> MockSlave {
    MockSlave::new("clock")
        .output("y", Some(&[]))
        .on_step(|t, h, v| v[0] = t + h)
}

/// An integrator of its input: x += u h; x does not feed through from u.
pub(super) fn integrator() -> MockSlave {
    MockSlave::new("int")
        .input("u")
        .output("x", Some(&[]))
        .on_step(|_, h, v| v[1] += v[0] * h)
}

pub(super) fn run(
    components: Vec<Component>,
    connections: &[Connection],
    e: Experiment,
) -> (Result<RunStats, RunError>, Recorder) {
    let mut sim = Simulation::new(components, connections, &[], e).unwrap();
    let mut rec = Recorder::default();
    let result = sim.run(&mut [&mut rec], &AtomicBool::new(false));
    (result, rec)
}
