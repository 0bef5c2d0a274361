//! What the controller knows of the plant: estimates from the instruments' readings.
pub mod kinematic;
