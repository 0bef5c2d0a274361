//! The printer's instruments, between the plants and the controller: what the controller can
//! know of the plant is what these report (SPEC 7: every controller input comes from here).
//!
//! - [`noise`]: counter-based seeded noise, the same on every platform;
//! - [`history`]: the plant signal's recent past, for sampling between communication points;
//! - [`instrument`]: one instrument (rate, latency, noise, bias, quantization, dropouts);
//! - [`params`]: the parameters with the product classes' defaults (`README.md`);
//! - [`Sensors`]: the FMI model, exported by `fmu-sensors-export` as `Sensors.fmu`.

pub mod history;
pub mod instrument;
mod model;
pub mod noise;
pub mod params;
mod vars;

pub use model::Sensors;
