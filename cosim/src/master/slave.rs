//! The model interface the master algorithm drives, as libcosim's `slave`: an FMU instance in
//! production (the importer's `FmuInstance`) and [`super::mock::MockSlave`] in tests, so the
//! algorithm is tested without any shared library.
//!
//! Call sequence (FMI 2.0 co-simulation): `setup_experiment` -> parameters and start values via
//! `set_*` -> `enter_initialization_mode` -> `set_*`/`get_*` -> `exit_initialization_mode` ->
//! repeatedly { `set_*` inputs, `do_step`, `get_*` outputs } -> `terminate`. A state can be
//! saved after instantiation and restored any number of times until it is released.

use std::fmt;

use super::description::SlaveDescription;

/// A status other than fmi2OK/fmi2Warning: the call did not do what was asked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// fmi2Discard: the step was not completed (the master does not retry smaller steps).
    Discard,
    /// fmi2Error: the instance is unusable until reset.
    Error,
    /// fmi2Fatal: no further call is allowed, not even freeing the instance.
    Fatal,
    /// fmi2Pending: asynchronous stepping, which this master does not use.
    Pending,
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        })
    }
}

/// A failed call into a slave: which function, its status and the slave's last log message.
#[derive(Debug, Clone, thiserror::Error)]
#[error("{call} returned {status}{}", message.as_ref().map(|m| format!(" ({m})")).unwrap_or_default())]
pub struct SlaveError {
    /// The FMI function that failed, e.g. "fmi2DoStep".
    pub call: &'static str,
    /// Its status.
    pub status: Status,
    /// The last message the slave logged with status warning or worse, if any.
    pub message: Option<String>,
}

/// Result of a slave call.
pub type SlaveResult = Result<(), SlaveError>;

/// A state saved by [`Slave::save_state`]: an index into the slave's own store of states (as
/// libcosim's `state_index`), so the master never holds a model's memory itself.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct StateIndex(pub usize);

/// One simulation unit as the master sees it. Value references and types come from
/// [`Slave::description`]; booleans travel as FMI integers (0/1) so no conversion buffer is
/// needed.
pub trait Slave {
    /// The variables, their causalities and the direct feedthrough.
    fn description(&self) -> &SlaveDescription;
    /// fmi2SetupExperiment, without a tolerance (the FMU's own default applies).
    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> SlaveResult;
    /// fmi2EnterInitializationMode.
    fn enter_initialization_mode(&mut self) -> SlaveResult;
    /// fmi2ExitInitializationMode.
    fn exit_initialization_mode(&mut self) -> SlaveResult;
    /// fmi2SetReal.
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> SlaveResult;
    /// fmi2GetReal.
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> SlaveResult;
    /// fmi2SetInteger (also enumerations).
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> SlaveResult;
    /// fmi2GetInteger (also enumerations).
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> SlaveResult;
    /// fmi2SetBoolean, 0 = false, anything else = true.
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> SlaveResult;
    /// fmi2GetBoolean.
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> SlaveResult;
    /// fmi2SetString; only used for parameters, before the stepping loop.
    fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> SlaveResult;
    /// fmi2DoStep from `time` to `time + step`, with new inputs (noSetFMUStatePriorToCurrentPoint).
    fn do_step(&mut self, time: f64, step: f64) -> SlaveResult;
    /// fmi2Terminate.
    fn terminate(&mut self) -> SlaveResult;
    /// fmi2GetFMUstate: saves the whole state (parameters, state variables, time) and returns
    /// its index.
    fn save_state(&mut self) -> Result<StateIndex, SlaveError>;
    /// fmi2SetFMUstate: puts the slave back into a saved state, which stays saved.
    fn restore_state(&mut self, state: StateIndex) -> SlaveResult;
    /// fmi2FreeFMUstate: forgets a saved state; its index is not valid afterwards.
    fn release_state(&mut self, state: StateIndex) -> SlaveResult;
}
