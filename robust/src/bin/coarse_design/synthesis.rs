//! Step 2 of the run: the synthesis of the controller (one H-infinity synthesis or the
//! DK-iteration), and its reduction by balanced truncation.

use crate::variant::Variant;
use anyhow::{Context, Result};
use fmu_coarse::linearize::LinearModel;
use robust_design::coarse::{
    generalized_plant, robust_dk_options, uncertain_plant, w_delta, Weights,
};
use robust_design::dk::{dk_iteration, scale_plant, DkDesign};
use robust_design::hinf::{hinfsyn, HinfDesign, HinfOptions};
use robust_design::linalg::spectral_abscissa;
use robust_design::norm::hinf_norm;
use robust_design::reduce::balanced_truncation;
use robust_design::ss::{lft_lower, GeneralizedPlant, StateSpace};
use serde_json::{json, Value};
use std::time::Instant;

/// A synthesized controller and the plant its gamma refers to.
pub struct Synthesis {
    /// Nominal: (5-21); robust: (5-52) scaled with the kept K-step's D.
    pub plant: GeneralizedPlant,
    pub design: HinfDesign,
    /// The DK-iteration (robust only).
    pub dk: Option<DkDesign>,
    pub seconds: f64,
}

/// The nominal synthesis on (5-21), or the DK-iteration on (5-52) with W_Delta (5-45).
pub fn synthesize(
    variant: Variant,
    lm: &LinearModel,
    w: &Weights,
    dk_iterations: usize,
) -> Result<Synthesis> {
    let t0 = Instant::now();
    let (plant, design, dk) = match variant {
        Variant::Nominal => {
            let p = generalized_plant(lm, w)?;
            let design = hinfsyn(&p, &HinfOptions::default())?;
            (p, design, None)
        }
        Variant::Robust => {
            let p = uncertain_plant(lm, w, &w_delta())?;
            let dk = dk_iteration(&p, 2, &robust_dk_options(dk_iterations))
                .context("DK-iteration on (5-52)")?;
            for (j, st) in dk.steps.iter().enumerate() {
                eprintln!(
                    "DK {j}: d = {:.4?}, gamma = {:.5} (opt {:.5}), constant-D mu bound {:.5} \
                     at {:.3} rad/s, mu bound (D per frequency) {:.5} at {:.3} rad/s",
                    st.d,
                    st.gamma,
                    st.gamma_opt,
                    st.scales.peak,
                    st.scales.peak_frequency,
                    st.mu_peak.0,
                    st.mu_peak.1
                );
            }
            let plant = scale_plant(&p, &dk.steps[dk.kept].d);
            (plant, dk.design.clone(), Some(dk))
        }
    };
    Ok(Synthesis {
        plant,
        design,
        dk,
        seconds: t0.elapsed().as_secs_f64(),
    })
}

/// The controller reduced to `order` states by balanced truncation (`--order`) and the
/// figures of the reduction: the Hankel singular values, the error bound, and the closed loop
/// on `p` (its norm only where it is stable).
pub fn reduce(
    p: &GeneralizedPlant,
    controller: &StateSpace,
    order: usize,
) -> Result<(StateSpace, Value)> {
    let red = balanced_truncation(controller, order)?;
    let cl = lft_lower(p, &red.sys)?;
    let abscissa = spectral_abscissa(&cl.a)?;
    let norm = if abscissa < 0.0 {
        hinf_norm(&cl, 1e-6)?.upper
    } else {
        f64::INFINITY
    };
    let figures = json!({
        "full_order": controller.nstates(), "order": order,
        "hankel_singular_values": red.hsv, "error_bound": red.bound,
        "closed_loop_abscissa": abscissa,
        "closed_loop_norm": if norm.is_finite() { json!(norm) } else { json!(null) },
    });
    Ok((red.sys, figures))
}
