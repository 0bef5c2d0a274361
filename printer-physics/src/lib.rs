//! Physics that more than one crate of the printer needs.
//!
//! In the plant-controller loop this crate is below all three FMUs: the coarse plant and the
//! controller's feed-forward both need the cable model; the fine plant and the controller's
//! task-space PI and inverse dynamics both need the Stewart-Gough platform's geometry and
//! equations of motion; both plants integrate with the same RK4; and the plants' defaults and
//! the controller's nominal model are the same design values ([`nominal`]). Keeping those
//! here, as pure functions on nalgebra types, is what stops the plants and the controller from
//! drifting apart. Every function is generic over `nalgebra::RealField` (or, for the
//! platform's energies, over num-dual's number types) where the plants differentiate it with
//! dual numbers.

pub mod actuator;
pub mod cable;
pub mod catenary;
pub mod integrate;
pub mod interface;
pub mod nominal;
pub mod platform;
pub mod platform_dynamics;
pub mod platform_energy;
pub mod platform_fk;
pub mod rotation;
