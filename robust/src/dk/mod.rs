//! mu-synthesis by DK-iteration with constant D scales (Doyle 1985; Skogestad-Postlethwaite
//! "Multivariable Feedback Control" 2nd ed. (SP) section 8.12.1; ZDG chapter 11), for the
//! robust design of the coarse stage (thesis section 5-4-10, on the uncertain plant (5-52)).
//!
//! Structure: the generalized plant's first `k` exogenous inputs and first `k` performance
//! outputs are scalar uncertainty channels (`u_Delta_i = delta_i y_Delta_i`); the remaining
//! inputs and outputs are the performance channel, closed by one full complex block Delta_P
//! (robust performance as robust stability, SP section 8.10; ZDG Theorem 11.8, the main loop
//! theorem). The scales `D = diag(d_1, .., d_k, I)` commute with that structure, so
//! `mu(N) <= ||D N D^-1||_inf` for the closed loop N = F_l(P, K) and any d_i > 0.
//!
//! - K-step: H-infinity synthesis (gamma iteration and central controller, `hinf.rs`; see
//!   `k_step`) on the scaled plant ([`scale_plant`]: outputs y_Delta times d_i, inputs
//!   u_Delta divided by d_i), whose closed loop is `D N D^-1`.
//! - D-step ([`static_scales`]): the constant d minimizing the peak over a frequency grid of
//!   `sigma_max(D N(jw) D^-1)`. `log sigma_max(e^S M e^-S)` is convex in the diagonal S
//!   (Sezginer-Overton 1990); so are its maximum over frequencies and its minimum over some of
//!   the coordinates, so nested golden-section searches on `log d_i` find the global minimum.
//!
//! Constant D instead of the usual frequency-dependent D(s), fitted by stable minimum-phase
//! transfer functions and absorbed into the plant: the scaled plant keeps its order (the
//! controller's is that of the plant), at the price of a more conservative bound, the peak of
//! one D for all frequencies. [`DkStep::mu_peak`] reports what a D per frequency would give
//! (the mu upper bound of `mu.rs`), i.e. how much a fitted D(s) could still gain.
//!
//! The iteration descends: K_j is a candidate of the next K-step, where its norm is the D-step's
//! peak nu_j (up to the grid), so `gamma_opt_{j+1} <= nu_j` and the next controller's norm is
//! within `gamma_factor` of that (more where `k_step` has to back off from the optimum); it
//! stops when nu stops falling and keeps the K of the lowest nu.

mod closed_loop;
mod d_step;
mod error;
mod iteration;
mod k_step;
#[cfg(test)]
mod tests;

pub use closed_loop::{closed_loop_responses, mu_rp};
pub use d_step::{static_scales, StaticScales};
pub use error::DkError;
pub use iteration::{dk_iteration, DkDesign, DkOptions, DkStep};
pub use k_step::scale_plant;
