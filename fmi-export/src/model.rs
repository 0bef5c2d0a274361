//! What a model implements: a small, FMI-free trait.
//!
//! Call sequence, driven by the layer's state machine ([`crate::Instance`]):
//! 1. [`Model::declare`] on instantiation and on reset: the variable table and a fresh model;
//! 2. [`Model::initialize`] in initialization mode, whenever a value read or the exit from
//!    initialization mode follows a change of parameters or start values (so it must be
//!    idempotent: it computes the initial state from the values, not from a previous call);
//! 3. [`Model::outputs`] before any read that follows a set, a step or initialization;
//! 4. [`Model::step`] once per communication step, with the inputs held over the step.
//!
//! The model never sees raw pointers, `fmi2Status` or callbacks; it reports through
//! [`Context`] and [`ModelError`].

use std::fmt::Display;
use std::path::Path;

use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::declare::Declare;
use crate::values::Values;

/// Static facts about a model, written into its model description.
#[derive(Clone, Copy, Debug)]
pub struct ModelInfo {
    /// `modelName`.
    pub model_name: &'static str,
    /// `modelIdentifier`: also the name of the shared library in the FMU.
    pub model_identifier: &'static str,
    /// One paragraph for users.
    pub description: &'static str,
    /// `version`.
    pub version: &'static str,
    /// `DefaultExperiment/@stopTime`.
    pub default_stop_time: f64,
    /// `DefaultExperiment/@stepSize`.
    pub default_step: f64,
}

impl ModelInfo {
    /// A co-simulation model of that name (also its identifier) with the project's default
    /// experiment: 10 s at the 5 ms communication step.
    pub const fn new(name: &'static str, version: &'static str, description: &'static str) -> Self {
        ModelInfo {
            model_name: name,
            model_identifier: name,
            description,
            version,
            default_stop_time: 10.0,
            default_step: 0.005,
        }
    }
}

/// What a model's calls return: done, or why not.
pub type Outcome = Result<(), ModelError>;

/// A model that the layer can export as an FMI 2.0 co-simulation FMU.
///
/// `Clone + Serialize + DeserializeOwned` give FMU-state snapshots and their serialized form:
/// a model must keep all of its state in itself (no globals, no caches outside it).
pub trait Model: Clone + Send + Serialize + DeserializeOwned + 'static {
    /// Name, identifier and default experiment.
    const INFO: ModelInfo;

    /// Declares every variable and returns a fresh model holding the handles.
    fn declare(d: &mut Declare) -> Self;

    /// Validates the parameters in `v` and computes the consistent initial state.
    fn initialize(&mut self, start_time: f64, v: &mut Values, cx: &mut Context) -> Outcome;

    /// Writes the outputs and other calculated variables from the state and the inputs.
    fn outputs(&mut self, time: f64, v: &mut Values, cx: &mut Context) -> Outcome;

    /// Advances the state from `t` to `t + h` with the inputs in `v`.
    fn step(&mut self, t: f64, h: f64, v: &mut Values, cx: &mut Context) -> Outcome;
}

/// How bad a model's failure is, mapped onto `fmi2Error` / `fmi2Fatal`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// This call failed; the instance may be reset or restored from a saved state.
    Error,
    /// The instance is unusable; only freeing it is allowed.
    Fatal,
}

/// A model's failure, with the message the importer's log receives.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelError {
    /// `fmi2Error` or `fmi2Fatal`.
    pub severity: Severity,
    /// What went wrong, naming the variable where there is one.
    pub message: String,
}

impl ModelError {
    /// A failure of this call (`fmi2Error`).
    pub fn new(message: impl Display) -> Self {
        ModelError {
            severity: Severity::Error,
            message: message.to_string(),
        }
    }

    /// A parameter that cannot be used, named in the message.
    pub fn invalid_parameter(name: &str, why: impl Display) -> Self {
        Self::new(format_args!("parameter {name}: {why}"))
    }

    /// An unrecoverable failure (`fmi2Fatal`).
    pub fn fatal(message: impl Display) -> Self {
        ModelError {
            severity: Severity::Fatal,
            message: message.to_string(),
        }
    }
}

impl Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

/// Status of a log message, as the importer's logger receives it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum LogLevel {
    /// Debug information (category `logEvents`), only when debug logging is on.
    Info,
    /// Something the user should know; the call returns `fmi2Warning`.
    Warning,
    /// The call failed.
    Error,
    /// The instance is unusable.
    Fatal,
}

impl LogLevel {
    /// The log category of the model description this level is reported under.
    pub fn category(self) -> &'static str {
        match self {
            LogLevel::Info => "logEvents",
            LogLevel::Warning => "logStatusWarning",
            LogLevel::Error => "logStatusError",
            LogLevel::Fatal => "logStatusFatal",
        }
    }
}

/// Where log lines go: the importer's logger callback, or a test's buffer.
pub trait LogSink: Send {
    /// Receives one message.
    fn log(&mut self, level: LogLevel, category: &str, message: &str);
}

/// A sink that keeps the messages, for tests and in-process use.
#[derive(Clone, Debug, Default)]
pub struct MemorySink {
    /// Every message received, in order.
    pub messages: Vec<(LogLevel, String)>,
}

impl LogSink for MemorySink {
    fn log(&mut self, level: LogLevel, _category: &str, message: &str) {
        self.messages.push((level, message.to_string()));
    }
}

/// What a model may use of its surroundings during a call.
pub struct Context<'a> {
    sink: &'a mut dyn LogSink,
    debug: bool,
    resources: Option<&'a Path>,
    pub(crate) warned: bool,
}

impl<'a> Context<'a> {
    pub(crate) fn new(sink: &'a mut dyn LogSink, debug: bool, resources: Option<&'a Path>) -> Self {
        Context {
            sink,
            debug,
            resources,
            warned: false,
        }
    }

    /// Logs a warning; the current call then returns `fmi2Warning`.
    pub fn warning(&mut self, message: impl Display) {
        self.warned = true;
        let level = LogLevel::Warning;
        self.sink.log(level, level.category(), &message.to_string());
    }

    /// Logs debug information when the importer enabled debug logging.
    pub fn info(&mut self, message: impl Display) {
        if self.debug {
            let level = LogLevel::Info;
            self.sink.log(level, level.category(), &message.to_string());
        }
    }

    /// The FMU's `resources` folder, when the importer gave one.
    pub fn resources(&self) -> Option<&Path> {
        self.resources
    }
}
