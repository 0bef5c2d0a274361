//! Step 5 of the run: the controller file in the controller FMU's format (fmu-controller `hinf`
//! module), the continuous and the discrete controller with the design's figures.

use crate::variant::Variant;
use crate::{Args, TS};
use robust_design::coarse::Weights;
use robust_design::hinf::HinfDesign;
use robust_design::ss::{matrix_to_rows, StateSpace};
use serde_json::{json, Value};

/// The file for the written controller `k` (the synthesized or the reduced one) and its
/// discretization `kd`, with `figures` under `design`.
pub fn controller_file(
    args: &Args,
    weights: &Weights,
    design: &HinfDesign,
    k: &StateSpace,
    kd: &StateSpace,
    figures: &Value,
) -> Value {
    let variant = args.variant();
    let [px, py] = [args.pose[0], args.pose[1]];
    json!({
        "format": "printer-hinf-controller",
        "version": 1,
        "description": format!(
            "robust-design coarse_design, {} design: {} at ({px}, {py}) m, W_e {}, W_d (5-60), \
             W_r = 0.1, W_y = {} (5-62), input weight {:e} per N m; {}",
            variant.name(),
            match variant {
                Variant::Nominal => "generalized plant (5-21)",
                Variant::Robust => "uncertain generalized plant (5-52), W_Delta (5-45)",
            },
            variant.we_equation(),
            if args.wy_as_printed { "as printed" } else { "inverse of" }, weights.wu,
            match variant {
                Variant::Nominal => "central controller at 1.01 gamma_opt".to_string(),
                Variant::Robust => format!(
                    "DK-iteration with constant D scales, central controller at {:.4} gamma_opt of the kept K-step",
                    design.gamma / design.gamma_opt),
            }),
        "inputs": [{"name": "e_x", "unit": "m"}, {"name": "e_y", "unit": "m"}],
        "outputs": (1..=4).map(|i| json!({"name": format!("tau_{i}"), "unit": "N.m"})).collect::<Vec<_>>(),
        "continuous": {"a": matrix_to_rows(&k.a), "b": matrix_to_rows(&k.b), "c": matrix_to_rows(&k.c), "d": matrix_to_rows(&k.d)},
        "discrete": {"sample_time": TS, "method": "tustin",
                     "a": matrix_to_rows(&kd.a), "b": matrix_to_rows(&kd.b), "c": matrix_to_rows(&kd.c), "d": matrix_to_rows(&kd.d)},
        // `gamma`: the closed-loop norm the written controller achieves (the FMU file's meaning).
        "design": {"gamma": if args.order.is_some() { figures["reduction"]["closed_loop_norm"].clone() } else { json!(design.checks.closed_loop_norm) },
                   "gamma_design": design.gamma, "gamma_optimal": design.gamma_opt, "order": k.nstates(), "figures": figures},
    })
}
