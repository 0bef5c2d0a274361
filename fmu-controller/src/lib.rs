//! The printer's controller: what the 5 ms loop computes from the instruments' readings.
//!
//! In the plant-controller loop this crate sits after the instruments (the Sensors FMU, which
//! measures the coarse cable robot and the fine Stewart-Gough platform) and feeds the plants'
//! torque and force inputs (SPEC 4). It is a sampled controller: it reads the instruments' frame
//! at the start of each step and its commands act from the next. Its parts:
//! - [`trajectory`]: the four printing tracks of thesis 4-6 (SPEC 4), sampled at any instant
//!   with exact position, velocity and acceleration;
//! - [`nominal`]: the plant as the controller knows it (nominal geometry, SPEC 2.5);
//! - [`estimate`]: the plant's pose, rates and drum angles estimated from the instruments'
//!   time-stamped readings, predicted over their latency to the instant the commands act;
//! - [`anchors`]: the online identification of the anchors (the answer to misalignment);
//! - [`pretension`]: the tension distribution (4-3)-(4-9) that keeps every cable taut;
//! - [`feedforward`]: the semi feed-forward (5-72)-(5-76);
//! - [`pi`]: the task-space PI with anti-windup of (5-1) and (7-2);
//! - [`hinf`]: the H-infinity controller (5-4) read from the FMU's resources, and its file
//!   format;
//! - [`fine`]: the fine stage's PI (7-2) with the gains of (8-1), plus a derivative term and
//!   a feed-forward of the plate's weight and acceleration;
//! - [`Controller`]: the FMI model with SPEC 7's variable names, exported by
//!   `fmu-controller-export` as `Controller.fmu`.

pub mod anchors;
pub mod estimate;
pub mod feedforward;
pub mod fine;
pub mod hinf;
mod model;
pub mod nominal;
pub mod pi;
pub mod pretension;
pub mod trajectory;

pub use model::{Controller, LawError};
