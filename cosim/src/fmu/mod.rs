//! FMU import: unpack the archive, read its model description, load its binary and create
//! instances that free themselves (libcosim's "FMU import" layer). [`adapt`] gives the master
//! its view of an FMU; the FMI types of this module stay here.

mod adapt;
mod archive;
mod convert;
mod error;
mod ffi;
mod model;
mod schema;

pub use adapt::slave_description;
pub use archive::{FmuArchive, PLATFORM};
pub use error::FmuError;
pub use ffi::{Fmu, FmuInstance};
pub use model::{
    Causality, CoSimulation, DefaultExperiment, ModelDescription, VarType, Variability, Variable,
};

#[cfg(test)]
mod model_tests;
