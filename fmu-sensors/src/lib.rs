//! The printer's instruments, between the plants and the controller: what the controller can
//! know of the plant is what these report.
pub mod history;
pub mod instrument;
pub mod noise;
