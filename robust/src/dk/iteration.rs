//! The DK-iteration: alternating K-steps and D-steps until the D-step's peak stops falling.

use super::closed_loop::{closed_loop_responses, mu_rp};
use super::d_step::{static_scales, StaticScales};
use super::k_step::{k_step, scale_plant};
use super::DkError;
use crate::hinf::{HinfDesign, HinfOptions};
use crate::ss::GeneralizedPlant;

/// Options of [`dk_iteration`].
#[derive(Debug, Clone)]
pub struct DkOptions {
    /// Options of each K-step.
    pub hinf: HinfOptions,
    /// Frequency grid of the D-steps and of the reported mu (rad/s).
    pub freqs: Vec<f64>,
    /// Most K-steps.
    pub max_iterations: usize,
    /// Stop when the D-step's peak falls by less than this fraction.
    pub rel_tol: f64,
}

/// One K-step and the D-step on its closed loop.
#[derive(Debug, Clone)]
pub struct DkStep {
    /// The scales the K-step was designed with.
    pub d: Vec<f64>,
    /// Optimal gamma of the scaled plant.
    pub gamma_opt: f64,
    /// The gamma the central controller was computed at (see `k_step`).
    pub gamma_design: f64,
    /// Closed-loop norm of the scaled plant with the controller (>= mu bound of N).
    pub gamma: f64,
    /// The D-step: the best constant scales for this closed loop and their peak on the grid.
    pub scales: StaticScales,
    /// The mu upper bound with a D per frequency, on the grid.
    pub mu: Vec<f64>,
    /// Its peak and the frequency of the peak.
    pub mu_peak: (f64, f64),
}

/// Result of a DK-iteration.
#[derive(Debug, Clone)]
pub struct DkDesign {
    /// The K-step whose closed loop has the lowest constant-D peak.
    pub design: HinfDesign,
    /// All steps, in order.
    pub steps: Vec<DkStep>,
    /// Index of the kept step.
    pub kept: usize,
}

/// DK-iteration with constant D scales on `p`, whose first `k` exogenous inputs and
/// performance outputs are scalar uncertainty channels; starts from D = I and makes at least
/// one K-step.
pub fn dk_iteration(p: &GeneralizedPlant, k: usize, opts: &DkOptions) -> Result<DkDesign, DkError> {
    if k > p.nw || k > p.nz {
        return Err(DkError::Structure {
            k,
            nw: p.nw,
            nz: p.nz,
        });
    }
    let mut d = vec![1.0; k];
    let mut steps: Vec<DkStep> = Vec::new();
    let mut kept: Option<(usize, HinfDesign)> = None;
    for j in 0..opts.max_iterations.max(1) {
        let design = k_step(&scale_plant(p, &d), &opts.hinf)?;
        let n = closed_loop_responses(p, &design.controller, &opts.freqs)?;
        let scales = static_scales(&opts.freqs, &n, k, &d);
        let mu = n
            .iter()
            .map(|m| mu_rp(m, k))
            .collect::<Result<Vec<f64>, _>>()?;
        let mu_peak =
            mu.iter().zip(&opts.freqs).fold(
                (0.0, 0.0),
                |acc, (&v, &f)| if v > acc.0 { (v, f) } else { acc },
            );
        let best = kept.as_ref().map(|(i, _)| steps[*i].scales.peak);
        let improved = best.is_none_or(|b| scales.peak < b * (1.0 - opts.rel_tol));
        let next = scales.d.clone();
        steps.push(DkStep {
            d: d.clone(),
            gamma_opt: design.gamma_opt,
            gamma_design: design.gamma,
            gamma: design.checks.closed_loop_norm,
            scales,
            mu,
            mu_peak,
        });
        if best.is_none_or(|b| steps[j].scales.peak < b) {
            kept = Some((j, design));
        }
        if !improved {
            break;
        }
        d = next;
    }
    let (kept, design) = kept.expect("the first K-step is always kept");
    Ok(DkDesign {
        design,
        steps,
        kept,
    })
}
