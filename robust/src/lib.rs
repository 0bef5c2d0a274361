//! Robust control design numerics (SPEC section 5), pure functions on nalgebra
//! `DMatrix<f64>`.
//!
//! In the plant-controller loop this crate works offline, before any run: it linearizes the
//! coarse plant (crate `fmu-coarse`), synthesizes the coarse stage's H-infinity controller and
//! writes it as the controller FMU's `hinf.json` (crate `hinf-file`), which the controller
//! then runs every step. Its modules:
//!
//! - [`ss`]: state-space models, partitioned generalized plants, lower LFT, the JSON formats;
//! - [`riccati`]: CARE with indefinite quadratic term (matrix sign function + Newton), Lyapunov;
//! - [`norm`]: H-infinity norm (Boyd-Balakrishnan / Bruinsma-Steinbuch);
//! - [`hinf`], [`regular`]: H-infinity synthesis by gamma iteration (Glover-Doyle 1988), with
//!   normalization of D12/D21 and loop shifting of D22;
//! - [`discretize`]: Tustin and exact ZOH (Pade [13/13] scaling and squaring);
//! - [`mu`]: D-scaled mu upper bound for complex (scalar or full) blocks;
//! - [`dk`]: mu-synthesis by DK-iteration with constant D scales (the robust design);
//! - [`reduce`]: balanced truncation;
//! - [`weights`], [`coarse`], [`coarse_sim`], [`plots`]: the coarse stage's design problem on
//!   fmu-coarse's linearization, its nonlinear closed-loop check, and PNG plots.
//!
//! Binaries: `hinfsyn` (any generalized plant JSON -> gamma and controller JSON) and
//! `coarse_design` (the coarse stage's full design run, writing the controller FMU's
//! `hinf.json`, or with `--robust` its `hinf_robust.json`).

pub mod coarse;
pub mod coarse_sim;
pub mod discretize;
pub mod dk;
pub mod hinf;
pub mod linalg;
pub mod mu;
pub mod norm;
pub mod plots;
pub mod reduce;
pub mod regular;
pub mod riccati;
pub mod ss;
pub mod weights;
