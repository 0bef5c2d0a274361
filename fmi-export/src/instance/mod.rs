//! One FMU instance: the FMI 2.0 co-simulation state machine around a [`Model`], in safe Rust.
//!
//! Every FMI function maps onto one method here; the C layer only converts pointers. Tests and
//! in-process users drive models through the same code the exported FMUs run.

mod access;
mod state;

use std::path::PathBuf;

use crate::declare::Declare;
use crate::description;
use crate::model::{Context, LogLevel, LogSink, Model, ModelError, Severity};
use crate::rules::{self, Mode};
use crate::values::Values;
use crate::variable::{Causality, Start, Table, Variability};

pub use fmi_schema::fmi2::Status;

/// What get/set need to know of a variable, without its name.
#[derive(Clone, Copy)]
struct Slot {
    slot: usize,
    causality: Causality,
    variability: Variability,
    range: Option<(f64, f64)>,
}

/// A saved FMU state (`fmi2FMUstate`): everything needed to continue bit for bit, which is
/// also the part of an [`Instance`] that saving and restoring replace.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
pub struct Snapshot<M> {
    guid: String,
    model: M,
    values: Values,
    time: f64,
    mode: Mode,
    needs_init: bool,
    dirty: bool,
}

/// One instance of model `M` with its variable table, values and FMI state.
pub struct Instance<M: Model> {
    name: String,
    table: Table,
    state: Snapshot<M>,
    debug: bool,
    sink: Box<dyn LogSink>,
    resources: Option<PathBuf>,
}

fn fresh<M: Model>() -> Result<(M, Table, String), String> {
    let mut d = Declare::new();
    let model = M::declare(&mut d);
    let table = d.finish().map_err(|e| e.to_string())?;
    let guid = description::guid(&M::INFO, &table).map_err(|e| e.to_string())?;
    Ok((model, table, guid))
}

impl<M> Snapshot<M> {
    /// The state of a freshly instantiated model: its start values, before initialization.
    fn fresh(guid: String, model: M, table: &Table) -> Self {
        Snapshot {
            guid,
            model,
            values: Values::from_table(table),
            time: 0.0,
            mode: Mode::Instantiated,
            needs_init: true,
            dirty: true,
        }
    }
}

impl<M: Model> Instance<M> {
    /// Instantiates `M`; `None` (after logging why) if its variable table is invalid.
    pub fn new(
        name: &str,
        resources: Option<PathBuf>,
        sink: Box<dyn LogSink>,
        debug: bool,
    ) -> Option<Self> {
        let mut sink = sink;
        match fresh::<M>() {
            Ok((model, table, guid)) => Some(Instance {
                name: name.to_string(),
                state: Snapshot::fresh(guid, model, &table),
                table,
                debug,
                sink,
                resources,
            }),
            Err(e) => {
                sink.log(
                    LogLevel::Fatal,
                    "logStatusFatal",
                    &format!("fmi2Instantiate: {e}"),
                );
                None
            }
        }
    }

    /// The instance name given at instantiation.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The model's GUID, derived from its variable table.
    pub fn guid(&self) -> &str {
        &self.state.guid
    }

    /// The current communication point.
    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// The current FMI state.
    pub fn mode(&self) -> Mode {
        self.state.mode
    }

    /// The variable table.
    pub fn table(&self) -> &Table {
        &self.table
    }

    /// The model, for in-process inspection.
    pub fn model(&self) -> &M {
        &self.state.model
    }

    /// Marks the instance unusable after a panic in the model (caught by the C layer).
    pub fn panicked(&mut self, f: &str, what: &str) -> Status {
        let msg = format!("{f}: internal error (panic: {what}); the instance is unusable");
        self.sink.log(LogLevel::Fatal, "logStatusFatal", &msg);
        self.state.mode = Mode::Fatal;
        Status::Fatal
    }

    /// Logs an error that the C layer found (a null pointer, a bad argument).
    pub fn error(&mut self, message: &str) -> Status {
        self.sink.log(LogLevel::Error, "logStatusError", message);
        Status::Error
    }

    /// Checks that function `f` may be called in the current state, logging if not.
    pub fn allowed(&mut self, f: &str) -> bool {
        if rules::allowed(f, self.state.mode) {
            return true;
        }
        let msg = format!("{f}: not allowed in state {:?}", self.state.mode);
        self.error(&msg);
        false
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        if !self.allowed("fmi2SetDebugLogging") {
            return Status::Error;
        }
        if let Some(bad) = categories
            .iter()
            .find(|c| !description::LOG_CATEGORIES.contains(c))
        {
            let msg = format!("fmi2SetDebugLogging: unknown log category `{bad}`");
            return self.error(&msg);
        }
        self.debug = on;
        Status::Ok
    }

    /// `fmi2SetupExperiment`: the start time becomes the first communication point.
    pub fn setup_experiment(&mut self, start: f64) -> Status {
        if !self.allowed("fmi2SetupExperiment") {
            return Status::Error;
        }
        if !start.is_finite() {
            return self.error(&format!(
                "fmi2SetupExperiment: start time {start} is not finite"
            ));
        }
        self.state.time = start;
        self.state.needs_init = true;
        Status::Ok
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Status {
        if !self.allowed("fmi2EnterInitializationMode") {
            return Status::Error;
        }
        self.state.mode = Mode::InitializationMode;
        self.state.needs_init = true;
        Status::Ok
    }

    /// `fmi2ExitInitializationMode`: the initial state is computed if still pending.
    pub fn exit_initialization_mode(&mut self) -> Status {
        if !self.allowed("fmi2ExitInitializationMode") {
            return Status::Error;
        }
        let status = self.update("fmi2ExitInitializationMode");
        if status <= Status::Warning {
            self.state.mode = Mode::StepComplete;
        }
        status
    }

    /// `fmi2DoStep` from `t` to `t + h`; `t` must be the instance's current time.
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        if !self.allowed("fmi2DoStep") {
            return Status::Error;
        }
        if !(h.is_finite() && h > 0.0) {
            return self.error(&format!(
                "fmi2DoStep: step size {h} must be positive and finite"
            ));
        }
        let tol = 1e-9 * t.abs().max(1.0);
        if !t.is_finite() || (t - self.state.time).abs() > tol {
            let msg = format!(
                "fmi2DoStep: communication point {t} does not follow the last one ({})",
                self.state.time
            );
            return self.error(&msg);
        }
        let mut cx = Context::new(self.sink.as_mut(), self.debug, self.resources.as_deref());
        let result = self.state.model.step(t, h, &mut self.state.values, &mut cx);
        let warned = cx.warned;
        match result {
            Ok(()) => {
                self.state.time = t + h;
                self.state.dirty = true;
                if warned {
                    Status::Warning
                } else {
                    Status::Ok
                }
            }
            Err(e) => self.fail("fmi2DoStep", e),
        }
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Status {
        if !self.allowed("fmi2Terminate") {
            return Status::Error;
        }
        self.state.mode = Mode::Terminated;
        Status::Ok
    }

    /// `fmi2Reset`: back to the freshly instantiated model with its start values.
    pub fn reset(&mut self) -> Status {
        if !self.allowed("fmi2Reset") {
            return Status::Error;
        }
        match fresh::<M>() {
            Ok((model, table, guid)) => {
                self.state = Snapshot::fresh(guid, model, &table);
                self.table = table;
                Status::Ok
            }
            Err(e) => self.fail("fmi2Reset", ModelError::fatal(e)),
        }
    }

    fn fail(&mut self, f: &str, e: ModelError) -> Status {
        let (level, status, mode) = match e.severity {
            Severity::Error => (LogLevel::Error, Status::Error, Mode::Error),
            Severity::Fatal => (LogLevel::Fatal, Status::Fatal, Mode::Fatal),
        };
        self.sink
            .log(level, level.category(), &format!("{f}: {}", e.message));
        self.state.mode = mode;
        status
    }

    /// Brings calculated values up to date before a read (or the exit from initialization).
    fn update(&mut self, f: &str) -> Status {
        let computing = matches!(
            self.state.mode,
            Mode::InitializationMode | Mode::StepComplete
        );
        if !computing || !(self.state.dirty || self.state.needs_init) {
            return Status::Ok;
        }
        let in_init = self.state.mode == Mode::InitializationMode;
        let mut cx = Context::new(self.sink.as_mut(), self.debug, self.resources.as_deref());
        let mut result = Ok(());
        if in_init && self.state.needs_init {
            result = self
                .state
                .model
                .initialize(self.state.time, &mut self.state.values, &mut cx);
        }
        if result.is_ok() {
            result = self
                .state
                .model
                .outputs(self.state.time, &mut self.state.values, &mut cx);
        }
        let warned = cx.warned;
        match result {
            Ok(()) => {
                self.state.needs_init = false;
                self.state.dirty = false;
                if warned {
                    Status::Warning
                } else {
                    Status::Ok
                }
            }
            Err(e) if in_init => {
                // A bad parameter is the user's to fix: report it, stay in initialization mode.
                let msg = format!("{f}: {}", e.message);
                self.error(&msg);
                if e.severity == Severity::Fatal {
                    self.state.mode = Mode::Fatal;
                    return Status::Fatal;
                }
                Status::Error
            }
            Err(e) => self.fail(f, e),
        }
    }

    /// The start value of a variable, as the model description declares it.
    pub fn start_of(&self, vr: u32) -> Option<&Start> {
        self.table.get(vr).map(|v| &v.start)
    }
}
