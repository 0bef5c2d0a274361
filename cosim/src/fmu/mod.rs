//! FMU import: unpack the archive, read its model description, load its binary and create
//! instances that free themselves (libcosim's "FMU import" layer). [`adapt`] gives the master
//! its view of an FMU; the FMI types it reads and names are fmi-schema's.

mod adapt;
mod archive;
mod convert;
mod error;
mod ffi;
mod model;

pub use adapt::slave_description;
pub use archive::{FmuArchive, PLATFORM};
pub use error::FmuError;
pub use ffi::{Fmu, FmuInstance};
pub use fmi_schema::fmi2::{Causality, Variability, VariableType};
pub use model::{CoSimulation, DefaultExperiment, ModelDescription, Variable};

#[cfg(test)]
mod model_tests;
