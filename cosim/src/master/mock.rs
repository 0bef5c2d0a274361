//! A scriptable in-memory slave, so the master algorithm is tested without any FMU (as
//! libcosim's mock_slave). Variables get value references 0, 1, 2, ... in declaration order;
//! the step and output closures see all Real values indexed by value reference.

use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

use super::description::{Causality, Dependencies, SlaveDescription, VarType, Variable};
use super::slave::{Slave, SlaveError, SlaveResult, StateIndex, Status};

/// Advances the state: `(time, step, values)`; values are indexed by value reference.
pub type StepFn = Box<dyn FnMut(f64, f64, &mut [f64])>;
/// Computes outputs from the current values (inputs, parameters, state) when they are read.
pub type OutputFn = Box<dyn FnMut(&mut [f64])>;

/// A shared record of calls, as "name.call@time" strings, to check evaluation order.
pub type CallLog = Rc<RefCell<Vec<String>>>;

/// What [`Slave::save_state`] keeps of a mock: its values (the closures' own captures are not
/// part of it).
#[derive(Debug, Clone, PartialEq)]
struct Saved {
    reals: Vec<f64>,
    ints: Vec<i32>,
}

/// A test double implementing [`Slave`] from closures.
pub struct MockSlave {
    name: String,
    model: SlaveDescription,
    reals: Vec<f64>,
    ints: Vec<i32>,
    states: Vec<Option<Saved>>,
    step: StepFn,
    output: OutputFn,
    fail_step_at: Option<(f64, Status)>,
    log: Option<CallLog>,
}

impl MockSlave {
    /// An empty mock whose calls are logged under `name`.
    pub fn new(name: &str) -> Self {
        MockSlave {
            name: name.to_string(),
            model: SlaveDescription {
                name: name.into(),
                variables: Vec::new(),
                output_dependencies: HashMap::new(),
            },
            reals: Vec::new(),
            ints: Vec::new(),
            states: Vec::new(),
            step: Box::new(|_, _, _| {}),
            output: Box::new(|_| {}),
            fail_step_at: None,
            log: None,
        }
    }

    fn add(mut self, name: &str, ty: VarType, causality: Causality, start: f64) -> Self {
        let vr = self.model.variables.len() as u32;
        self.model.variables.push(Variable {
            name: name.into(),
            value_reference: vr,
            ty,
            causality,
        });
        self.reals.push(start);
        self.ints.push(start as i32);
        self
    }

    /// Adds a Real input.
    pub fn input(self, name: &str) -> Self {
        self.add(name, VarType::Real, Causality::Input, 0.0)
    }

    /// Adds a Real parameter with a start value.
    pub fn parameter(self, name: &str, start: f64) -> Self {
        self.add(name, VarType::Real, Causality::Parameter, start)
    }

    /// Adds a Real output; `depends_on` lists the inputs it feeds through from (None: all).
    pub fn output(mut self, name: &str, depends_on: Option<&[&str]>) -> Self {
        let deps = match depends_on {
            None => Dependencies::All,
            Some(list) => {
                Dependencies::On(list.iter().filter_map(|n| self.model.index_of(n)).collect())
            }
        };
        self.model
            .output_dependencies
            .insert(self.model.variables.len(), deps);
        self.add(name, VarType::Real, Causality::Output, 0.0)
    }

    /// Sets the start value of the variable added last.
    pub fn start(mut self, value: f64) -> Self {
        if let (Some(r), Some(i)) = (self.reals.last_mut(), self.ints.last_mut()) {
            (*r, *i) = (value, value as i32);
        }
        self
    }

    /// Adds a variable of another type or causality (for wiring tests).
    pub fn variable(self, name: &str, ty: VarType, causality: Causality) -> Self {
        self.add(name, ty, causality, 0.0)
    }

    /// Sets the state update run by every `do_step`.
    pub fn on_step(mut self, f: impl FnMut(f64, f64, &mut [f64]) + 'static) -> Self {
        self.step = Box::new(f);
        self
    }

    /// Sets the output computation run before every read.
    pub fn on_output(mut self, f: impl FnMut(&mut [f64]) + 'static) -> Self {
        self.output = Box::new(f);
        self
    }

    /// Makes `do_step` return `status` once the step's start time reaches `time`.
    pub fn fail_step_at(mut self, time: f64, status: Status) -> Self {
        self.fail_step_at = Some((time, status));
        self
    }

    /// Records this slave's calls in `log`.
    pub fn log_to(mut self, log: &CallLog) -> Self {
        self.log = Some(Rc::clone(log));
        self
    }

    fn note(&self, call: &str, time: Option<f64>) {
        if let Some(log) = &self.log {
            let entry = match time {
                Some(t) => format!("{}.{call}@{t}", self.name),
                None => format!("{}.{call}", self.name),
            };
            log.borrow_mut().push(entry);
        }
    }

    fn no_state(call: &'static str, state: StateIndex) -> SlaveError {
        SlaveError {
            call,
            status: Status::Error,
            message: Some(format!("no saved state {}", state.0)),
        }
    }
}

/// Writes `values` at their value references (a mock's value reference is its index).
fn store<T: Copy>(all: &mut [T], vrs: &[u32], values: &[T]) -> SlaveResult {
    for (&vr, &v) in vrs.iter().zip(values) {
        all[vr as usize] = v;
    }
    Ok(())
}

/// Reads `values` from their value references.
fn load<T: Copy>(all: &[T], vrs: &[u32], values: &mut [T]) -> SlaveResult {
    for (&vr, v) in vrs.iter().zip(values) {
        *v = all[vr as usize];
    }
    Ok(())
}

impl Slave for MockSlave {
    fn description(&self) -> &SlaveDescription {
        &self.model
    }
    fn setup_experiment(&mut self, _start: f64, _stop: Option<f64>) -> SlaveResult {
        self.note("setup", None);
        Ok(())
    }
    fn enter_initialization_mode(&mut self) -> SlaveResult {
        self.note("enter_init", None);
        Ok(())
    }
    fn exit_initialization_mode(&mut self) -> SlaveResult {
        self.note("exit_init", None);
        Ok(())
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> SlaveResult {
        store(&mut self.reals, vrs, values)
    }
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> SlaveResult {
        (self.output)(&mut self.reals);
        load(&self.reals, vrs, values)
    }
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> SlaveResult {
        store(&mut self.ints, vrs, values)
    }
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> SlaveResult {
        load(&self.ints, vrs, values)
    }
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> SlaveResult {
        self.set_integer(vrs, values)
    }
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> SlaveResult {
        self.get_integer(vrs, values)
    }
    fn set_string(&mut self, _vrs: &[u32], _values: &[&str]) -> SlaveResult {
        Ok(())
    }
    fn do_step(&mut self, time: f64, step: f64) -> SlaveResult {
        self.note("step", Some(time));
        if let Some((at, status)) = self.fail_step_at {
            if time >= at - 1e-12 {
                return Err(SlaveError {
                    call: "fmi2DoStep",
                    status,
                    message: Some(format!("{} failed on purpose", self.name)),
                });
            }
        }
        (self.step)(time, step, &mut self.reals);
        Ok(())
    }
    fn terminate(&mut self) -> SlaveResult {
        self.note("terminate", None);
        Ok(())
    }
    fn save_state(&mut self) -> Result<StateIndex, SlaveError> {
        self.states.push(Some(Saved {
            reals: self.reals.clone(),
            ints: self.ints.clone(),
        }));
        Ok(StateIndex(self.states.len() - 1))
    }
    fn restore_state(&mut self, state: StateIndex) -> SlaveResult {
        let saved = self.states.get(state.0).and_then(Option::as_ref);
        let saved = saved.ok_or_else(|| Self::no_state("fmi2SetFMUstate", state))?;
        self.reals.clone_from(&saved.reals);
        self.ints.clone_from(&saved.ints);
        Ok(())
    }
    fn release_state(&mut self, state: StateIndex) -> SlaveResult {
        match self.states.get_mut(state.0) {
            Some(slot @ Some(_)) => {
                *slot = None;
                Ok(())
            }
            _ => Err(Self::no_state("fmi2FreeFMUstate", state)),
        }
    }
}
