//! The nominal loop: S and T, and its NS and NP figures, sensitivity peak and bandwidth.

use super::Weights;
use crate::discretize::loop_state_matrix;
use crate::norm::{hinf_norm, NormError};
use crate::ss::StateSpace;
use crate::weights::series;
use nalgebra::DMatrix;

/// Sensitivity S (r -> e) and complementary sensitivity T (r -> y) of the loop
/// `e = r - y`, `u = K e`, `y = G u` for a strictly proper G (Skogestad-Postlethwaite eq. (2.19)).
pub fn loop_maps(g: &StateSpace, k: &StateSpace) -> (StateSpace, StateSpace) {
    let (n, nk, p) = (g.nstates(), k.nstates(), g.noutputs());
    let a = loop_state_matrix(g, k);
    let mut b = DMatrix::zeros(n + nk, p);
    b.view_mut((0, 0), (n, p)).copy_from(&(&g.b * &k.d));
    b.view_mut((n, 0), (nk, p)).copy_from(&k.b);
    let mut cs = DMatrix::zeros(p, n + nk);
    cs.view_mut((0, 0), (p, n)).copy_from(&(-&g.c));
    let s = StateSpace {
        a: a.clone(),
        b: b.clone(),
        c: cs.clone(),
        d: DMatrix::identity(p, p),
    };
    let t = StateSpace {
        a,
        b,
        c: -cs,
        d: DMatrix::zeros(p, p),
    };
    (s, t)
}

/// Nominal figures of a loop.
#[derive(Debug, Clone, Copy)]
pub struct Nominal {
    /// Largest real part of the closed-loop poles (NS: < 0).
    pub abscissa: f64,
    /// NP: `||W_e S W_r||_inf` (<= 1 required).
    pub np: f64,
    /// `||S||_inf` and its frequency (rad/s).
    pub s_peak: (f64, f64),
    /// `sigma_max(S)` at 1e-3 rad/s.
    pub s_low: f64,
    /// Lowest frequency where `sigma_max(S)` reaches 0.707 (rad/s), the bandwidth.
    pub bandwidth: f64,
}

/// The loop's closed-loop spectral abscissa (stable if < 0) and `||W_e S W_r||_inf` (the NP
/// figure; with a grid plant G_p in place of G, the performance that plant actually gets, a
/// direct check of RP on the grid that the mu test covers by a bound).
pub fn weighted_sensitivity(
    g: &StateSpace,
    k: &StateSpace,
    w: &Weights,
) -> Result<(f64, f64), NormError> {
    let (s, _) = loop_maps(g, k);
    let abscissa = crate::linalg::spectral_abscissa(&s.a)?;
    let mut swr = s;
    swr.b *= w.wr;
    swr.d *= w.wr;
    let np = if abscissa < 0.0 {
        hinf_norm(&series(&swr, &w.we.to_ss(2)), 1e-6)?.upper
    } else {
        f64::INFINITY
    };
    Ok((abscissa, np))
}

/// NS, NP, the sensitivity peak and the bandwidth of the nominal loop.
pub fn nominal(g: &StateSpace, k: &StateSpace, w: &Weights) -> Result<Nominal, NormError> {
    let (abscissa, np) = weighted_sensitivity(g, k, w)?;
    let (s, _) = loop_maps(g, k);
    let sn = hinf_norm(&s, 1e-6)?;
    let sig = |f: f64| crate::norm::sigma_max(&s, f);
    let s_low = sig(1e-3)?;
    // Scan upwards on a log grid, then bisect the crossing of 1/sqrt(2).
    let level = std::f64::consts::FRAC_1_SQRT_2;
    let mut bandwidth = f64::NAN;
    let mut lo = 1e-3;
    for i in 1..=600 {
        let hi = 1e-3 * 10f64.powf(i as f64 / 100.0);
        if sig(hi)? >= level {
            let (mut a, mut b) = (lo, hi);
            for _ in 0..60 {
                let m = (a * b).sqrt();
                if sig(m)? >= level {
                    b = m;
                } else {
                    a = m;
                }
            }
            bandwidth = b;
            break;
        }
        lo = hi;
    }
    Ok(Nominal {
        abscissa,
        np,
        s_peak: (sn.upper, sn.peak_frequency),
        s_low,
        bandwidth,
    })
}
