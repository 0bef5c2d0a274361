//! The coarse-stage plant of the printer (thesis 3-3, 4-4; SPEC 2): the 250 kg printing unit
//! hanging from a crane and pulled in the horizontal plane by four sagging Dyneema cables wound
//! on torque-driven drums, with wind, anchor misalignment and support-structure deflection.
//!
//! In the plant-controller loop it receives the four drum torques from the controller FMU and
//! returns the unit's pose, the drum angles and rates, the cable tensions and sags; the fine
//! stage takes the pose as the base of its Stewart-Gough platform.
//!
//! Layers, each usable without FMI:
//! - [`params`]: every parameter with its default (the design values of
//!   `printer_physics::nominal`, which the controller's model shares) and check;
//! - [`plant`]: the constants derived from them;
//! - [`dynamics`]: the equations of motion (generic over the scalar, for dual numbers);
//! - [`energy`]: stored energy and the power of the non-potential terms;
//! - [`equilibrium`], [`setup`]: pre-tension equilibria and consistent initialization;
//! - [`integrate`]: a communication step in the shared RK4's sub-steps, watching for slack;
//! - [`wind`]: drag force and the seeded turbulence model;
//! - [`linearize`]: A, B, B_d, C at any pose, for the controller design tools;
//! - [`model`], [`vars`]: the FMI model ([`CoarseStage`]) on the `fmi-export` layer.
//!
//! The design tools' entry point, a linear model at any pose at its own pre-tension
//! equilibrium:
//! ```
//! use fmu_coarse::{linearize::linearize, params::Params, setup::setup};
//! let s = setup(&Params::default()).unwrap();
//! // At the origin every drum holds 2000 N m (20 kN), SPEC 2.1.
//! assert!((s.equilibrium.tau[0] - 2000.0).abs() < 1e-6);
//! let lm = linearize(&s.plant, 1.0, 0.5, 2000.0).unwrap();
//! assert_eq!((lm.a.nrows(), lm.b.ncols(), lm.b_d.ncols(), lm.c.nrows()), (20, 4, 2, 2));
//! assert!(lm.poles().iter().all(|z| z.re < 0.0));
//! ```

pub mod dynamics;
pub mod energy;
pub mod equilibrium;
pub mod integrate;
pub mod linearize;
pub mod model;
pub mod motor;
pub mod params;
pub mod plant;
pub mod setup;
pub mod vars;
pub mod wind;

pub use model::CoarseStage;
