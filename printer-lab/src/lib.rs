//! The dual-stage 3D concrete printer's lab on the [`cosim`] engine. The engine closes the
//! plant-controller loop (the coarse plant, the fine plant and the controller as FMUs of one SSP
//! system); the lab says which loop to close and judges it: the printer's scenarios
//! ([`scenario`]), one run with its CSV, accuracy summary and plots ([`run`], [`observe`]), and
//! the thesis's experiments as campaigns of runs with their report and figures ([`campaign`]).
//! It links no model crate: what it needs of the printer (track durations, the nominal anchors)
//! it reads from the FMUs through the engine.

pub mod campaign;
pub mod observe;
pub mod run;
pub mod scenario;

/// The printer system the project ships, used when `run` gets neither `--ssp` nor `--fmu`
/// (written by `cargo xtask package`, next to the FMUs it references).
pub const DEFAULT_SSP: &str = "target/fmu/printer.ssp";
