//! The robust design's DK-iteration settings and frequency grid.

use crate::dk::DkOptions;
use crate::hinf::HinfOptions;
use crate::norm::log_grid;

/// The robust design's frequency grid: 100 points a decade from 1e-3 rad/s, where mu of (5-52)
/// has flattened to its DC value, to 1e4 rad/s; enough for the D-step (the K-step's gamma is
/// the exact norm).
pub fn dk_grid() -> Vec<f64> {
    log_grid(-3.0, 4.0, 700)
}

/// The DK-iteration settings of the robust design (thesis 5-4-10) on (5-52), at most
/// `max_iterations` K-steps.
///
/// Each DK step lowers mu only a little on this problem (mu is decided at low frequency, where
/// `mu ~ |W_Delta T| + |W_e S W_r|`, and every D-step lets the next K-step trade a little more
/// of S for T). K-steps at 1.01 gamma_opt (the nominal design's factor) give back more than
/// that (mu rises after the first step and the iteration stops); at 1.001 it descends,
/// and the fastest controller pole is still the W_d copy at 2000 rad/s, not the near-infinite
/// pole of the optimum. It stops when mu stops decreasing (a step gains less than 0.01 %).
pub fn robust_dk_options(max_iterations: usize) -> DkOptions {
    DkOptions {
        hinf: HinfOptions {
            gamma_factor: 1.001,
            ..HinfOptions::default()
        },
        freqs: dk_grid(),
        max_iterations,
        rel_tol: 1e-4,
    }
}
