//! Step 3 of the run: the 1 m grid over the 9 m x 6 m site, each pose linearized at its own
//! pre-tension equilibrium; the output-multiplicative uncertainty bound over it against
//! W_Delta, RS and RP of the loop for the three weights, and the direct check of the loop on
//! every grid plant.

use crate::dk_report::WrittenMu;
use crate::plots::{draw_grid_plots, GridCurves};
use crate::Args;
use anyhow::Result;
use fmu_coarse::linearize::linearize;
use fmu_coarse::plant::Plant;
use robust_design::coarse::{
    bands_at_or_above_one, loop_maps, plant_model, robust_performance, robust_stability, rp_peak,
    uncertainty_bound, w_delta, weighted_sensitivity, MuPoint, Weights,
};
use robust_design::norm::log_grid;
use robust_design::ss::StateSpace;
use serde_json::{json, Value};
use std::time::Instant;

/// The grid's linear models and what the linearization found at each pose.
struct Site {
    /// G of every pose that linearized.
    full: Vec<StateSpace>,
    /// Per model of `full`: inside the inner area (|x| <= 3.5, |y| <= 2).
    full_inner: Vec<bool>,
    /// The models of the inner area.
    inner: Vec<StateSpace>,
    /// The poses whose linearization failed, and why.
    failed: Vec<String>,
    /// Per pose: the largest cable tension and the drum torques at equilibrium.
    tensions: Vec<Value>,
    /// The poses whose largest tension exceeds the tension limit.
    over_limit: Vec<String>,
}

impl Site {
    fn linearize(plant: &Plant, tau_pre: f64, tension_limit: f64) -> Self {
        let mut full = Vec::new();
        let mut inner = Vec::new();
        let mut full_inner = Vec::new();
        let mut failed = Vec::new();
        let mut tensions = Vec::new();
        let mut over_limit = Vec::new();
        for ix in 0..10 {
            for iy in 0..7 {
                let (x, y) = (-4.5 + ix as f64, -3.0 + iy as f64);
                match linearize(plant, x, y, tau_pre) {
                    Ok(lm) => {
                        let tmax = lm
                            .equilibrium
                            .tension
                            .iter()
                            .fold(0.0_f64, |a, &t| a.max(t));
                        tensions.push(json!({"x": x, "y": y, "max_tension": tmax,
                                             "drum_torques": lm.equilibrium.tau}));
                        if tmax > tension_limit {
                            over_limit.push(format!("({x}, {y}): {tmax:.0} N"));
                        }
                        let gm = plant_model(&lm);
                        let is_inner = x.abs() <= 3.5 && y.abs() <= 2.0;
                        if is_inner {
                            inner.push(gm.clone());
                        }
                        full_inner.push(is_inner);
                        full.push(gm);
                    }
                    Err(e) => failed.push(format!("({x}, {y}): {e}")),
                }
            }
        }
        Self {
            full,
            full_inner,
            inner,
            failed,
            tensions,
            over_limit,
        }
    }
}

/// The grid's figures for the loop of the design plant `g` and the controller `k`; draws the
/// uncertainty and mu plots with `--plots`.
pub fn figures(
    args: &Args,
    plant: &Plant,
    tau_pre: f64,
    g: &StateSpace,
    k: &StateSpace,
    weights: &Weights,
    written_mu: Option<&WrittenMu>,
) -> Result<Value> {
    let t1 = Instant::now();
    // 2000 points over 1e-2 .. 1e4 rad/s: fine enough for the lightly damped cable modes.
    let freqs = log_grid(-2.0, 4.0, 2000);
    let site = Site::linearize(plant, tau_pre, args.tension_limit);
    let (full, inner) = (&site.full, &site.inner);
    let l_full = uncertainty_bound(g, full, &freqs)?;
    let l_inner = uncertainty_bound(g, inner, &freqs)?;
    let wdel: Vec<f64> = freqs.iter().map(|&f| w_delta().eval(f).norm()).collect();
    let ratio = |l: &[f64]| l.iter().zip(&wdel).map(|(a, b)| a / b).fold(0.0, f64::max);
    let peak = |l: &[f64]| {
        l.iter().zip(&freqs).fold(
            (0.0, 0.0),
            |acc, (&v, &f)| if v > acc.0 { (v, f) } else { acc },
        )
    };
    let (s, t) = loop_maps(g, k);
    let rs_wdelta = robust_stability(&t, &wdel, &freqs)?;
    let rs_full = robust_stability(&t, &l_full, &freqs)?;
    let rs_inner = robust_stability(&t, &l_inner, &freqs)?;
    let mu_wdelta = robust_performance(&s, &t, &wdel, weights, &freqs)?;
    let mu_full = robust_performance(&s, &t, &l_full, weights, &freqs)?;
    let mu_inner = robust_performance(&s, &t, &l_inner, weights, &freqs)?;
    if let Some(dir) = &args.plots {
        let curves = GridCurves {
            freqs: &freqs,
            t: &t,
            l_full: &l_full,
            l_inner: &l_inner,
            wdel: &wdel,
            mu_full: &mu_full,
            mu_inner: &mu_inner,
        };
        draw_grid_plots(dir, args.variant(), &curves, written_mu)?;
    }
    // Direct check on the grid plants themselves: stable, and ||W_e S_p W_r|| per plant.
    let mut grid_np = (0.0_f64, 0.0_f64, 0usize, 0usize);
    for (gm, is_inner) in full.iter().zip(&site.full_inner) {
        let (abscissa, np) = weighted_sensitivity(gm, k, weights)?;
        let unstable = usize::from(abscissa >= 0.0);
        grid_np.1 = grid_np.1.max(np);
        grid_np.3 += unstable;
        if *is_inner {
            grid_np.0 = grid_np.0.max(np);
            grid_np.2 += unstable;
        }
    }
    let rp = |pts: &[MuPoint]| {
        let peak = rp_peak(pts);
        json!({
            "peak": peak.map(|p| p.rp), "peak_frequency": peak.map(|p| p.frequency),
            "bands_at_or_above_1": bands_at_or_above_one(pts),
        })
    };
    Ok(json!({
        "points": full.len(), "inner_points": inner.len(), "failed": site.failed,
        "tension_limit": args.tension_limit, "over_tension_limit": site.over_limit, "tensions": site.tensions,
        "bound_full_low_frequency": l_full[0], "bound_full_at_1rad": l_full[667],
        "bound_full_peak": peak(&l_full).0, "bound_full_peak_frequency": peak(&l_full).1,
        "bound_inner_low_frequency": l_inner[0], "bound_inner_peak": peak(&l_inner).0,
        "worst_ratio_full_over_wdelta": ratio(&l_full),
        "worst_ratio_inner_over_wdelta": ratio(&l_inner),
        "rs_mu_peak_wdelta": rs_wdelta.0, "rs_mu_peak_wdelta_frequency": rs_wdelta.1,
        "rs_mu_peak_full_bound": rs_full.0, "rs_mu_peak_full_bound_frequency": rs_full.1,
        "rs_mu_peak_inner_bound": rs_inner.0, "rs_mu_peak_inner_bound_frequency": rs_inner.1,
        "rp_mu_wdelta": rp(&mu_wdelta), "rp_mu_full_bound": rp(&mu_full),
        "rp_mu_inner_bound": rp(&mu_inner),
        "grid_we_s_wr_worst_inner": grid_np.0, "grid_we_s_wr_worst_full": grid_np.1,
        "grid_unstable_inner": grid_np.2, "grid_unstable_full": grid_np.3,
        "seconds": t1.elapsed().as_secs_f64(),
    }))
}
