//! The DK-iteration's figures in the report, and the mu of the written controller.

use anyhow::Result;
use robust_design::coarse::{dk_grid, robust_dk_options};
use robust_design::dk::{closed_loop_responses, mu_rp, DkDesign};
use robust_design::norm::hinf_norm;
use robust_design::ss::{lft_lower, GeneralizedPlant, StateSpace};
use serde_json::{json, Value};

/// mu of (5-52) for the written controller (the full or the reduced one): its RP upper bound
/// with a D per frequency on `dk_grid`, from the D-scaled plant `p` (D commutes with the
/// structure, so the bound is that of the unscaled N), and ||N22||, the performance channel
/// [d; r] -> [z1; z2; z3] alone (the thesis's NP figure, 0.2216), which is the closed loop of
/// (5-21) with the same weights.
pub struct WrittenMu {
    pub mu: Vec<f64>,
    n22: f64,
}

impl WrittenMu {
    pub fn new(p: &GeneralizedPlant, nominal: &GeneralizedPlant, k: &StateSpace) -> Result<Self> {
        let mu = closed_loop_responses(p, k, &dk_grid())?
            .iter()
            .map(|m| mu_rp(m, 2))
            .collect::<Result<_, _>>()?;
        let n22 = hinf_norm(&lft_lower(nominal, k)?, 1e-6)?.upper;
        Ok(Self { mu, n22 })
    }
}

/// The DK-iteration's figures: every step, the kept one, and those of the written controller.
pub fn dk_figures(dk: &DkDesign, written: &WrittenMu) -> Value {
    let steps: Vec<Value> = dk
        .steps
        .iter()
        .map(|st| {
            json!({"d": st.d, "gamma_optimal": st.gamma_opt, "gamma_design": st.gamma_design,
                   "gamma": st.gamma,
                   "constant_d": st.scales.d, "mu_constant_d": st.scales.peak,
                   "mu_constant_d_frequency": st.scales.peak_frequency,
                   "mu_d_per_frequency": st.mu_peak.0,
                   "mu_d_per_frequency_frequency": st.mu_peak.1})
        })
        .collect();
    let kept = &dk.steps[dk.kept];
    let (i, peak) = written
        .mu
        .iter()
        .copied()
        .enumerate()
        .fold((0, 0.0), |a, (i, v)| if v > a.1 { (i, v) } else { a });
    json!({
        "method": format!(
            "DK-iteration with constant D scales D = diag(d_1, d_2, I), K-steps at {} gamma_opt \
             (further where the Riccati tests fail that close to the optimum)",
            robust_dk_options(1).hinf.gamma_factor),
        "uncertainty_weight": "W_Delta (5-45) on both outputs",
        "iterations": steps, "kept": dk.kept,
        "kept_mu_constant_d": kept.scales.peak,
        "kept_mu_d_per_frequency": kept.mu_peak.0,
        "mu_rp": peak, "mu_rp_frequency": dk_grid()[i],
        "n22_norm": written.n22,
    })
}
