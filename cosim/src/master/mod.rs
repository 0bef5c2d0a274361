//! The master: the slave interface and its description, the system's wiring, the evaluation
//! order and the fixed-step algorithm (libcosim's model interface + algorithm layers). It knows
//! no model format: importers adapt theirs to [`SlaveDescription`] and [`Slave`].

mod algorithm;
mod description;
mod error;
mod experiment;
mod graph;
pub mod mock;
mod reading;
mod slave;
mod values;
mod wiring;

#[cfg(test)]
mod tests;

pub use algorithm::Simulation;
pub use description::{Causality, Dependencies, SlaveDescription, VarType, Variable};
pub use error::{ConfigError, RunError};
pub use experiment::{Algorithm, Component, Experiment, RunStats};
pub use reading::Handle;
pub use slave::{Slave, SlaveError, SlaveResult, StateIndex, Status};
pub use values::{Connection, ParamSetting, Ports, Value, VarRef};
