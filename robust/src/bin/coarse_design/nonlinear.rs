//! Step 4 of the run: the nonlinear plant in closed loop with the discrete controller at the
//! origin and the four corners of the site.

use crate::TS;
use anyhow::Result;
use fmu_coarse::params::Params;
use fmu_coarse::plant::Plant;
use robust_design::coarse_sim::{nonlinear_run, RunSetup, CHECK_POSES};
use robust_design::ss::StateSpace;
use serde_json::{json, Value};
use std::time::Instant;

/// The runs' errors and whether each converges, for the discrete controller `kd`.
pub fn figures(plant: &Plant, params: &Params, kd: &StateSpace) -> Result<Value> {
    let t2 = Instant::now();
    let mut runs = Vec::new();
    let setup = RunSetup {
        ts: TS,
        offset: [0.01, 0.01],
        duration: 8.0,
        internal_step: params.internal_step,
    };
    for pose in CHECK_POSES {
        let r = nonlinear_run(plant, params.tau_pre, kd, pose, &setup)?;
        runs.push(
            json!({"x": r.x, "y": r.y, "initial_error": r.initial_error, "max_error": r.max_error,
                         "late_error": r.late_error, "converging": r.converging}),
        );
    }
    Ok(json!({"runs": runs, "seconds": t2.elapsed().as_secs_f64(),
        "setup": "unit displaced by (1 cm, 1 cm) from each pose's pre-tension equilibrium, 8 s, Tustin controller at 5 ms"}))
}
