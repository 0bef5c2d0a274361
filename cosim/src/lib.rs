//! A generic FMI 2.0 co-simulation engine. It sits outside any plant-controller loop and closes
//! it: it loads co-simulation FMUs, wires them as an SSP system description says and steps them
//! at a fixed communication step, so a plant FMU and a controller FMU run as one closed loop.
//! Any standard co-simulation FMU for linux64 loads; the engine knows no model by name.
//!
//! Layers, as libcosim splits them: [`ssp`] (system description and parameter sets), [`fmu`]
//! (FMU import, RAII instance, adapted to the master's types), [`master`] (slave trait and
//! description, mock, wiring, evaluation order, algorithm, state saving), [`observe`] (CSV,
//! time series, progress). [`execution`] assembles a run from a system, parameter sets and an
//! experiment; [`inspect`] lists an FMU's variables.

pub mod execution;
pub mod fmu;
pub mod inspect;
pub mod master;
pub mod observe;
pub mod ssp;
pub mod xml;
