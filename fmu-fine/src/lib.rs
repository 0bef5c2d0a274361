//! The fine-stage plant: the Stewart-Gough platform under the printing unit, carrying the nozzle.
//!
//! In the plant-controller loop it takes the coarse stage's pose (the base) and the
//! controller's six leg forces, and returns the plate's pose, velocities, leg lengths and leg
//! rates. The physics is the thesis's 3-4 as SPEC 3 corrects it, shared with the controller's
//! inverse dynamics in `printer_physics`: `platform_energy` holds the Lagrangian as weighted
//! mass points r_k(q) (plate centre, plate axes for the rotation, two points per leg),
//! `platform_dynamics` differentiates their position functions automatically into Lagrange's
//! equations for point masses, and `platform` holds the geometry. This crate adds the plant's
//! parameters ([`params`], defaults from `printer_physics::nominal`), [`integrate`], which
//! steps the equations with the shared RK4, the stroke check ([`stroke`]) and [`FineStage`],
//! the FMI model that `fmu-fine-export` exports.
//!
//! # Modelling choices where thesis and SPEC are silent
//! - h_AB is the vertical distance between base and plate attachment points at the nominal
//!   pose ((7-3) sizes it as the vertical extent of a 45-degree leg). With B_0i on the plate's
//!   upper face (3-46), the plate centre sits h_A/2 + h_AB + h_B/2 = 0.94 m under the unit's
//!   centre of mass; the legs are then 0.342 m long, as SPEC 3 measured.
//! - A positive leg force f_i extends leg i (pushes the plate away from the base).
//! - The base points are constants of each evaluation (remark in 3-4-2), held over a step at
//!   the pose the master set; the leg masses move with the plate only. The base velocity enters
//!   only the leg damping, as the backward difference of the base points over the previous
//!   communication step (zero on the first step).
//! - `stroke_exceeded` bounds all six coordinates relative to the nominal pose under the base
//!   (in the base frame): +-0.1 m and +-10 degrees (7-4), and each leg to
//!   `leg_length_min..=leg_length_max`. The flag does not stop the simulation; its rising
//!   edge logs a warning.
//! - The leg forces `f_1..f_6` start at the inverse-statics forces of the nominal pose under
//!   the default base with the default parameters (computed when the model is declared), so a
//!   simulation with every default rests; the legs hold the hanging plate in tension.
//! - Beyond SPEC 7's names the FMU outputs the rates `vx_B`, `vy_B`, `vz_B`, `dalpha_B`,
//!   `dbeta_B`, `dzeta_B` and `leg_velocity_1..6`, and has the parameter `max_substep`.
//!
//! # A finding for the controller
//! Under the task-space PI (7-2) with the gains (8-1) as printed, the linearized closed loop
//! has a growing swing pair (tests/pi_step.rs): I_B = 1 kg m^2 turned through 0.12 m lever
//! arms makes the tilt slow and lightly damped, and the tilt integral gains add the phase lag
//! that destabilizes it. Halving K_I for alpha and beta makes it decay.

pub mod integrate;
mod model;
pub mod params;
pub mod stroke;
mod vars;

pub use model::FineStage;
