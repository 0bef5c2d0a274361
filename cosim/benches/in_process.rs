//! A [`Slave`] over an fmi-export `Instance` called in-process (no dlopen, no C ABI): running
//! the same system through the master with these slaves and with the packaged FMUs separates
//! the cost of the FMI calls from the master's own.

use std::path::{Path, PathBuf};

use cosim::fmu::{slave_description, ModelDescription};
use cosim::master::{Slave, SlaveDescription, SlaveError, SlaveResult, StateIndex, Status};
use fmi_export::{Instance, MemorySink, Model, Snapshot, Status as ExportStatus};

/// An in-process model instance behind the master's slave interface.
pub struct InProcess<M: Model> {
    instance: Instance<M>,
    description: SlaveDescription,
    states: Vec<Option<Snapshot<M>>>,
}

impl<M: Model> InProcess<M> {
    /// Instantiates `M` with the model description its variable table generates.
    pub fn new(name: &str) -> Self {
        Self::with_resources(name, None)
    }

    /// [`InProcess::new`] with the FMU's resources folder (what an importer passes as
    /// `fmuResourceLocation`).
    pub fn with_resources(name: &str, resources: Option<PathBuf>) -> Self {
        let xml = fmi_export::description::model_description::<M>().expect("valid variable table");
        let model = ModelDescription::parse(&xml, Path::new("in-process"))
            .expect("valid model description");
        let instance = Instance::new(name, resources, Box::new(MemorySink::default()), false)
            .expect("instantiates");
        InProcess {
            instance,
            description: slave_description(&model),
            states: Vec::new(),
        }
    }
}

fn no_state(call: &'static str, state: StateIndex) -> SlaveError {
    SlaveError {
        call,
        status: Status::Error,
        message: Some(format!("no saved state {}", state.0)),
    }
}

/// The master's status of a failed call (`None`: the call succeeded).
fn failed(s: ExportStatus) -> Option<Status> {
    match s {
        ExportStatus::Ok | ExportStatus::Warning => None,
        ExportStatus::Discard => Some(Status::Discard),
        ExportStatus::Error => Some(Status::Error),
        _ => Some(Status::Fatal),
    }
}

fn check(call: &'static str, s: ExportStatus) -> SlaveResult {
    match failed(s) {
        None => Ok(()),
        Some(status) => Err(SlaveError {
            call,
            status,
            message: None,
        }),
    }
}

impl<M: Model> Slave for InProcess<M> {
    fn description(&self) -> &SlaveDescription {
        &self.description
    }
    fn setup_experiment(&mut self, start: f64, _stop: Option<f64>) -> SlaveResult {
        check("fmi2SetupExperiment", self.instance.setup_experiment(start))
    }
    fn enter_initialization_mode(&mut self) -> SlaveResult {
        check(
            "fmi2EnterInitializationMode",
            self.instance.enter_initialization_mode(),
        )
    }
    fn exit_initialization_mode(&mut self) -> SlaveResult {
        check(
            "fmi2ExitInitializationMode",
            self.instance.exit_initialization_mode(),
        )
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> SlaveResult {
        check("fmi2SetReal", self.instance.set_real(vrs, values))
    }
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> SlaveResult {
        check("fmi2GetReal", self.instance.get_real(vrs, values))
    }
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> SlaveResult {
        check("fmi2SetInteger", self.instance.set_integer(vrs, values))
    }
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> SlaveResult {
        check("fmi2GetInteger", self.instance.get_integer(vrs, values))
    }
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> SlaveResult {
        check("fmi2SetBoolean", self.instance.set_boolean(vrs, values))
    }
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> SlaveResult {
        check("fmi2GetBoolean", self.instance.get_boolean(vrs, values))
    }
    fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> SlaveResult {
        check("fmi2SetString", self.instance.set_string(vrs, values))
    }
    fn do_step(&mut self, time: f64, step: f64) -> SlaveResult {
        check("fmi2DoStep", self.instance.do_step(time, step))
    }
    fn terminate(&mut self) -> SlaveResult {
        check("fmi2Terminate", self.instance.terminate())
    }
    fn save_state(&mut self) -> Result<StateIndex, SlaveError> {
        let snapshot = self.instance.snapshot().map_err(|s| SlaveError {
            call: "fmi2GetFMUstate",
            status: failed(s).unwrap_or(Status::Error),
            message: None,
        })?;
        self.states.push(Some(snapshot));
        Ok(StateIndex(self.states.len() - 1))
    }
    fn restore_state(&mut self, state: StateIndex) -> SlaveResult {
        let call = "fmi2SetFMUstate";
        let snapshot = self.states.get(state.0).and_then(Option::as_ref);
        let snapshot = snapshot.ok_or_else(|| no_state(call, state))?;
        check(call, self.instance.restore(snapshot))
    }
    fn release_state(&mut self, state: StateIndex) -> SlaveResult {
        match self.states.get_mut(state.0) {
            Some(slot @ Some(_)) => {
                *slot = None;
                Ok(())
            }
            _ => Err(no_state("fmi2FreeFMUstate", state)),
        }
    }
}
