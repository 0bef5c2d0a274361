//! Step 5 of the run: the controller file in the controller FMU's format (crate `hinf-file`),
//! the continuous and the discrete controller with the design's figures.

use crate::variant::Variant;
use crate::{Args, TS};
use hinf_file::{Design, Discrete, HinfFile, Realization};
use robust_design::coarse::Weights;
use robust_design::hinf::HinfDesign;
use robust_design::ss::{matrix_to_rows, StateSpace};
use serde_json::Value;

fn realization(sys: &StateSpace) -> Realization {
    Realization {
        a: matrix_to_rows(&sys.a),
        b: matrix_to_rows(&sys.b),
        c: matrix_to_rows(&sys.c),
        d: matrix_to_rows(&sys.d),
    }
}

/// The file for the written controller `k` (the synthesized or the reduced one) and its
/// discretization `kd`, with `figures` under `design`.
pub fn controller_file(
    args: &Args,
    weights: &Weights,
    design: &HinfDesign,
    k: &StateSpace,
    kd: &StateSpace,
    figures: Value,
) -> HinfFile {
    let variant = args.variant();
    let [px, py] = [args.pose[0], args.pose[1]];
    let description = format!(
        "robust-design coarse_design, {} design: {} at ({px}, {py}) m, W_e {}, W_d (5-60), \
         W_r = 0.1, W_y = {} (5-62), input weight {:e} per N m; {}",
        variant.name(),
        match variant {
            Variant::Nominal => "generalized plant (5-21)",
            Variant::Robust => "uncertain generalized plant (5-52), W_Delta (5-45)",
        },
        variant.we_equation(),
        if args.wy_as_printed {
            "as printed"
        } else {
            "inverse of"
        },
        weights.wu,
        match variant {
            Variant::Nominal => "central controller at 1.01 gamma_opt".to_string(),
            Variant::Robust => format!(
                "DK-iteration with constant D scales, central controller at {:.4} gamma_opt of the kept K-step",
                design.gamma / design.gamma_opt
            ),
        }
    );
    // The closed-loop norm the written controller achieves: the reduced one's when reduced
    // (none, written as null, when the reduction lost stability).
    let gamma = if args.order.is_some() {
        figures["reduction"]["closed_loop_norm"]
            .as_f64()
            .unwrap_or(f64::INFINITY)
    } else {
        design.checks.closed_loop_norm
    };
    HinfFile::new(
        description,
        realization(k),
        Discrete {
            realization: realization(kd),
            method: "tustin".to_owned(),
            sample_time: TS,
        },
        Design {
            figures,
            gamma,
            gamma_design: Some(design.gamma),
            gamma_optimal: Some(design.gamma_opt),
            order: k.nstates(),
        },
    )
}
