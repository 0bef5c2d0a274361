//! The K-step: H-infinity synthesis on the D-scaled plant.

use crate::hinf::{gamma_bracket, hinf_at, HinfDesign, HinfOptions, SynthesisError};
use crate::ss::GeneralizedPlant;

/// The plant with the uncertainty outputs `0..k` multiplied by `d_i` and the uncertainty
/// inputs `0..k` divided by `d_i`: its closed loop with any K is `D N D^-1`.
pub fn scale_plant(p: &GeneralizedPlant, d: &[f64]) -> GeneralizedPlant {
    let mut sys = p.sys.clone();
    for (i, &di) in d.iter().enumerate() {
        sys.c.row_mut(i).scale_mut(di);
        sys.d.row_mut(i).scale_mut(di);
        sys.b.column_mut(i).scale_mut(1.0 / di);
        sys.d.column_mut(i).scale_mut(1.0 / di);
    }
    GeneralizedPlant { sys, ..p.clone() }
}

/// K-step: the gamma iteration on the (scaled) plant, then the central controller at
/// `gamma_factor * gamma_opt`. Close to the optimum the Riccati tests are not reliable in
/// floating point (on (5-52), just above gamma_opt they pass "feasible" controllers whose
/// closed loop exceeds gamma, and a little further an X that is not stabilizing), so a
/// controller counts only if its closed loop is stable and within its gamma; otherwise the
/// distance to the optimum is doubled, up to 64 times.
pub(super) fn k_step(
    p: &GeneralizedPlant,
    opts: &HinfOptions,
) -> Result<HinfDesign, SynthesisError> {
    let (lo, hi) = gamma_bracket(p, opts)?;
    let excess = (opts.gamma_factor - 1.0).max(opts.rel_tol);
    let mut last = None;
    for i in 0..7 {
        let gamma = hi * (1.0 + excess * 2f64.powi(i));
        match hinf_at(p, gamma, opts.balance) {
            Ok(mut d) if d.checks.closed_loop_norm <= gamma * (1.0 + 1e-6) => {
                (d.gamma_opt, d.gamma_lower) = (hi, lo);
                return Ok(d);
            }
            Ok(d) => {
                last = Some(SynthesisError::Infeasible {
                    gamma,
                    reason: format!("closed-loop norm {} exceeds it", d.checks.closed_loop_norm),
                })
            }
            Err(e) => last = Some(e),
        }
    }
    Err(last.expect("seven attempts were made"))
}
