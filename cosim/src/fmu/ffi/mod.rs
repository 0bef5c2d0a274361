//! The dlopen wrapper: loads an FMU's shared library, resolves the fmi2 functions and wraps an
//! fmi2Component in [`FmuInstance`], which frees itself on drop. This is the only module of the
//! engine with `unsafe` (the attribute below covers its files); everything above it sees the
//! safe [`crate::master::Slave`] trait.
#![allow(unsafe_code)]

mod callbacks;
mod instance;
mod library;

pub use instance::FmuInstance;
pub use library::Fmu;
