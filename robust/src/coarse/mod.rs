//! The coarse stage's design problem (thesis section 5-4, SPEC section 5): the generalized plant
//! (5-21) with the thesis's weights plus an input weight, the uncertain plant (5-52) that adds
//! the output-multiplicative uncertainty channel (for DK-iteration, [`crate::dk`]), the
//! uncertainty bound over the site (5-42)-(5-44), and the nominal and robust analysis of a
//! controller.
//!
//! Signals: d (2, wind force), r (2, reference), u (4, drum torques); z1 = W_y G u,
//! z2 = W_e e, z3 = w_u u, measured e = W_r r - G_d W_d d - G u (5-21); in (5-52) also
//! u_Delta (2, entering at the plant output) and y_Delta = W_Delta G u (2). The controller is
//! `u = K e` (positive feedback on e, the sign convention of `hinf.rs`), i.e. it sees the
//! tracking error, as the controller FMU does.

mod dk_settings;
mod nominal;
mod plant;
mod robust;
mod weights;

pub use dk_settings::{dk_grid, robust_dk_options};
pub use nominal::{loop_maps, nominal, weighted_sensitivity, Nominal};
pub use plant::{generalized_plant, plant_model, uncertain_plant};
pub use robust::{
    bands_at_or_above_one, robust_performance, robust_stability, rp_peak, uncertainty_bound,
    MuPoint,
};
pub use weights::{w_delta, Weights};
