//! The fixed-step master algorithm: initialization, then Gauss-Seidel or Jacobi steps at a
//! constant communication step, recording every communication point.
//!
//! Everything the loop touches is allocated in [`Simulation::new`]; a step only copies numbers
//! along precomputed links and calls the slaves. Between initialization and the run, any
//! variable can be read by name ([`Simulation::resolve`], [`Simulation::read`]): what a slave
//! computes from its parameters is then known before the first step.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use super::description::SlaveDescription;
use super::error::{ConfigError, RunError};
use super::experiment::{Algorithm, Component, Experiment, RunStats};
use super::graph::evaluation_order;
use super::slave::{Slave, SlaveResult};
use super::values::{Connection, ParamSetting, Ports, Value};
use super::wiring::{wire, Link};
use crate::observe::Observer;

/// A system ready to run: slaves, resolved links, evaluation order.
pub struct Simulation {
    pub(super) names: Vec<String>,
    pub(super) slaves: Vec<Box<dyn Slave>>,
    outputs: Vec<Ports>,
    inputs: Vec<Ports>,
    links: Vec<[Vec<Link>; 3]>,
    settings: Vec<Vec<(u32, Value)>>,
    order: Vec<usize>,
    pub(super) experiment: Experiment,
    steps: u64,
    initialized: bool,
}

impl Simulation {
    /// Resolves the connections and parameters and checks for algebraic loops.
    pub fn new(
        components: Vec<Component>,
        connections: &[Connection],
        params: &[ParamSetting],
        experiment: Experiment,
    ) -> Result<Self, ConfigError> {
        let Experiment {
            start, stop, step, ..
        } = experiment;
        if !(step.is_finite()
            && step > 0.0
            && start.is_finite()
            && stop.is_finite()
            && stop >= start)
        {
            return Err(ConfigError::Experiment(format!(
                "start {start} s, stop {stop} s, step {step} s"
            )));
        }
        // Round up, forgiving the rounding error of a stop time meant as a whole number of steps.
        let steps = ((stop - start) / step - 1e-9).ceil().max(0.0) as u64;
        let models: Vec<(&str, &SlaveDescription)> = components
            .iter()
            .map(|c| (c.name.as_str(), c.slave.description()))
            .collect();
        let (wiring, resolved) = wire(&models, connections, params)?;
        let order = evaluation_order(&models, &resolved)?;
        let (mut outputs, mut inputs, mut links, mut settings) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for w in wiring {
            outputs.push(w.outputs);
            inputs.push(w.inputs);
            links.push([w.real_links, w.int_links, w.bool_links]);
            settings.push(w.settings);
        }
        let (names, slaves) = components.into_iter().map(|c| (c.name, c.slave)).unzip();
        Ok(Simulation {
            names,
            slaves,
            outputs,
            inputs,
            links,
            settings,
            order,
            experiment,
            steps,
            initialized: false,
        })
    }

    /// Component names, in declaration order (the index used by [`Simulation::outputs`]).
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Current output values of every component.
    pub fn outputs(&self) -> &[Ports] {
        &self.outputs
    }

    /// The Gauss-Seidel evaluation order, as component indices.
    pub fn order(&self) -> &[usize] {
        &self.order
    }

    /// Number of communication steps the run will take.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The experiment it runs.
    pub fn experiment(&self) -> &Experiment {
        &self.experiment
    }

    /// Sets the parameters and initializes every slave, exchanging values along the
    /// connections; a run then starts from there. Does nothing the second time.
    pub fn initialize(&mut self) -> Result<(), RunError> {
        if !self.initialized {
            self.initialize_slaves()?;
            self.initialized = true;
        }
        Ok(())
    }

    /// Runs to the stop time, initializing first unless [`Simulation::initialize`] did.
    /// Observers see every communication point and are finished (their files flushed) whether
    /// the run succeeds or not; `cancel` is polled once per step.
    pub fn run(
        &mut self,
        observers: &mut [&mut dyn Observer],
        cancel: &AtomicBool,
    ) -> Result<RunStats, RunError> {
        let began = Instant::now();
        let result = self.simulate(observers, cancel, began);
        let mut finished = Ok(());
        for o in observers.iter_mut() {
            finished = finished.and(o.finish(result.as_ref().err()));
        }
        let stats = result?;
        finished?;
        Ok(stats)
    }

    fn simulate(
        &mut self,
        observers: &mut [&mut dyn Observer],
        cancel: &AtomicBool,
        began: Instant,
    ) -> Result<RunStats, RunError> {
        let Experiment {
            start,
            step,
            algorithm,
            ..
        } = self.experiment;
        for o in observers.iter_mut() {
            o.start(&self.names, &self.outputs)?;
        }
        self.initialize()?;
        for o in observers.iter_mut() {
            o.record(start, &self.outputs)?;
        }
        let mut time = start;
        for k in 0..self.steps {
            if cancel.load(Ordering::Relaxed) {
                return Err(RunError::Interrupted { time });
            }
            match algorithm {
                Algorithm::GaussSeidel => self.step_gauss_seidel(time, step)?,
                Algorithm::Jacobi => self.step_jacobi(time, step)?,
            }
            time = self.time_at(k + 1);
            for o in observers.iter_mut() {
                o.record(time, &self.outputs)?;
            }
        }
        for i in 0..self.slaves.len() {
            let r = self.slaves[i].terminate();
            self.check(i, time, r)?;
        }
        Ok(RunStats {
            steps: self.steps,
            end_time: time,
            wall: began.elapsed(),
        })
    }

    /// Communication point `k`, computed rather than accumulated so 78 000 steps do not drift.
    /// With a whole number of steps per second (200 for 5 ms) it divides by that rate, which
    /// rounds correctly: t = 51703.075 s, not the neighbouring double 51703.075000000004.
    fn time_at(&self, k: u64) -> f64 {
        let Experiment { start, step, .. } = self.experiment;
        let rate = (1.0 / step).round();
        if (rate * step - 1.0).abs() < 1e-12 {
            start + k as f64 / rate
        } else {
            start + k as f64 * step
        }
    }

    fn initialize_slaves(&mut self) -> Result<(), RunError> {
        let Experiment { start, stop, .. } = self.experiment;
        for i in 0..self.slaves.len() {
            let r = self.slaves[i].setup_experiment(start, Some(stop));
            self.check(i, start, r)?;
            for (vr, value) in &self.settings[i] {
                let slave = &mut self.slaves[i];
                let r = match value {
                    Value::Real(v) => slave.set_real(&[*vr], &[*v]),
                    Value::Integer(v) => slave.set_integer(&[*vr], &[*v]),
                    Value::Boolean(v) => slave.set_boolean(&[*vr], &[i32::from(*v)]),
                    Value::String(v) => slave.set_string(&[*vr], &[v.as_str()]),
                };
                self.check(i, start, r)?;
            }
            let r = self.slaves[i].enter_initialization_mode();
            self.check(i, start, r)?;
        }
        // One pass per slave propagates values along the longest feedthrough chain.
        for _ in 0..self.slaves.len() {
            for k in 0..self.order.len() {
                let i = self.order[k];
                self.transfer_and_set(i, start)?;
                self.get_outputs(i, start)?;
            }
        }
        for i in 0..self.slaves.len() {
            let r = self.slaves[i].exit_initialization_mode();
            self.check(i, start, r)?;
        }
        for k in 0..self.order.len() {
            let i = self.order[k];
            self.get_outputs(i, start)?;
            self.transfer_and_set(i, start)?;
        }
        Ok(())
    }

    fn step_gauss_seidel(&mut self, time: f64, step: f64) -> Result<(), RunError> {
        for k in 0..self.order.len() {
            let i = self.order[k];
            self.transfer_and_set(i, time)?;
            let r = self.slaves[i].do_step(time, step);
            self.check(i, time, r)?;
            self.get_outputs(i, time + step)?;
        }
        Ok(())
    }

    fn step_jacobi(&mut self, time: f64, step: f64) -> Result<(), RunError> {
        for i in 0..self.slaves.len() {
            let r = self.slaves[i].do_step(time, step);
            self.check(i, time, r)?;
        }
        for i in 0..self.slaves.len() {
            self.get_outputs(i, time + step)?;
        }
        for k in 0..self.order.len() {
            let i = self.order[k];
            self.transfer_and_set(i, time + step)?;
        }
        Ok(())
    }

    /// Copies the linked outputs into slave `i`'s inputs and sets them.
    fn transfer_and_set(&mut self, i: usize, time: f64) -> Result<(), RunError> {
        let [real, int, boolean] = &self.links[i];
        let inputs = &mut self.inputs[i];
        for l in real {
            inputs.real[l.to] = self.outputs[l.slave].real[l.from];
        }
        for l in int {
            inputs.int[l.to] = self.outputs[l.slave].int[l.from];
        }
        for l in boolean {
            inputs.bool[l.to] = self.outputs[l.slave].bool[l.from];
        }
        let slave = &mut self.slaves[i];
        let mut r = Ok(());
        if !inputs.real.is_empty() {
            r = r.and_then(|()| slave.set_real(&inputs.real_vrs, &inputs.real));
        }
        if !inputs.int.is_empty() {
            r = r.and_then(|()| slave.set_integer(&inputs.int_vrs, &inputs.int));
        }
        if !inputs.bool.is_empty() {
            r = r.and_then(|()| slave.set_boolean(&inputs.bool_vrs, &inputs.bool));
        }
        self.check(i, time, r)
    }

    /// Reads slave `i`'s outputs and rejects NaN or infinite Reals.
    fn get_outputs(&mut self, i: usize, time: f64) -> Result<(), RunError> {
        let out = &mut self.outputs[i];
        let slave = &mut self.slaves[i];
        let mut r = Ok(());
        if !out.real.is_empty() {
            r = r.and_then(|()| slave.get_real(&out.real_vrs, &mut out.real));
        }
        if !out.int.is_empty() {
            r = r.and_then(|()| slave.get_integer(&out.int_vrs, &mut out.int));
        }
        if !out.bool.is_empty() {
            r = r.and_then(|()| slave.get_boolean(&out.bool_vrs, &mut out.bool));
        }
        self.check(i, time, r)?;
        let out = &self.outputs[i];
        if let Some(j) = out.real.iter().position(|v| !v.is_finite()) {
            return Err(RunError::NonFinite {
                component: self.names[i].clone(),
                variable: out.real_names[j].clone(),
                time,
                value: out.real[j],
            });
        }
        Ok(())
    }

    pub(super) fn check(&self, i: usize, time: f64, result: SlaveResult) -> Result<(), RunError> {
        result.map_err(|source| RunError::Slave {
            component: self.names[i].clone(),
            time,
            cause: source,
        })
    }
}
