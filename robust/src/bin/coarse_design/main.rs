//! `coarse_design`: the coarse stage's H-infinity design (SPEC section 5) in one run.
//!
//! 1. Linearizes the coarse plant (fmu-coarse, default parameters, 1 % structural damping) at the
//!    origin and on the 1 m grid over the 9 m x 6 m site, each at its own pre-tension
//!    equilibrium.
//! 2. Synthesizes the controller, one of two variants:
//!    - nominal (thesis 5-4-9, the default): the generalized plant (5-21) with the weights of
//!      SPEC 5 (thesis (5-59)-(5-61), the inverse of (5-62), input weight 1e-4 / N m), central
//!      controller at 1.01 gamma_opt;
//!    - robust (`--robust`, thesis 5-4-10): the uncertain plant (5-52) (uncertainty channel
//!      with W_Delta of (5-45)) with the relaxed W_e of (5-67), by DK-iteration with constant
//!      D scales (`robust_design::dk`), K-steps at 1.001 gamma_opt; reports every
//!      iteration's gamma and mu peaks, and ||N22||;
//!
//!    and reports NS, NP, the sensitivity peak and the bandwidth.
//! 3. Computes the output-multiplicative uncertainty bound over the full grid and over the inner
//!    area (|x| <= 3.5, |y| <= 2), compares it with W_Delta (5-45), and reports RS (mu of
//!    W T for the 2x2 diagonal uncertainty) for W = W_Delta and for the full-grid bound, and
//!    RP (mu of N with the performance channel W_e S W_r closed by a full 2x2 block; peak and
//!    the bands where it is >= 1) for the same three weights, and, as a direct check, the
//!    stability and ||W_e S_p W_r|| of the loop on every grid plant G_p.
//! 4. Runs the nonlinear plant in closed loop with the discrete controller at the origin and the
//!    four corners; reports the cable tensions over the grid against `--tension-limit`.
//! 5. Discretizes the controller for 5 ms (Tustin), checks the discrete loop with the ZOH plant,
//!    and writes `hinf.json` (or `hinf_robust.json`) in the controller FMU's format
//!    (crate `hinf-file`).
//!
//! Options: `--pose X Y` designs at another pose (a controller per region, or one point of a
//! gain-scheduling grid: SPEC 5 shows one LTI controller cannot be proven robust over the whole
//! site), `--order R` reduces the controller by balanced truncation, `--plots DIR` draws
//! sensitivity.png, uncertainty.png, mu.png (RS and RP bounds, Fig. 5-16 style) and
//! weights.png (prefixed `robust_` with `--robust`, so both variants' plots can sit side by
//! side), `--plant-out` writes the generalized plant the controller was synthesized on,
//! `--dk-iterations N` caps the DK-iteration's K-steps.

mod controller_file;
mod dk_report;
mod grid;
mod nonlinear;
mod plots;
mod synthesis;
mod variant;

use anyhow::{Context, Result};
use clap::Parser;
use controller_file::controller_file;
use dk_report::{dk_figures, WrittenMu};
use fmu_coarse::linearize::linearize;
use fmu_coarse::params::Params;
use fmu_coarse::setup::damped_plant;
use robust_design::coarse::{generalized_plant, nominal, plant_model};
use robust_design::discretize::{loop_spectral_radius, tustin, zoh};
use robust_design::linalg::spectral_radius;
use robust_design::ss::PlantFile;
use serde_json::{json, Value};
use std::path::PathBuf;
use std::time::Instant;
use synthesis::{reduce, synthesize};
use variant::Variant;

/// Sample time of the discrete controller (s): the co-simulation's 5 ms step.
const TS: f64 = 0.005;

#[derive(Parser, Debug)]
#[command(about = "H-infinity design of the printer's coarse stage (SPEC section 5)")]
struct Args {
    /// Where to write the controller file (`hinf.json` of the controller FMU).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Input weight per N m.
    #[arg(long, default_value_t = 1e-4)]
    wu: f64,
    /// Use W_y (5-62) as printed instead of its inverse.
    #[arg(long)]
    wy_as_printed: bool,
    /// Also write the generalized plant the controller was synthesized on (JSON format of
    /// `robust_design::ss`; with `--robust`, (5-52) with the kept K-step's D scales) here.
    #[arg(long)]
    plant_out: Option<PathBuf>,
    /// The robust design (thesis 5-4-10): DK-iteration on the uncertain plant (5-52) with
    /// W_e (5-67), instead of the nominal mixed-sensitivity synthesis on (5-21).
    #[arg(long)]
    robust: bool,
    /// Most K-steps of the DK-iteration (`--robust`).
    #[arg(long, default_value_t = 30)]
    dk_iterations: usize,
    /// Reduce the controller to this order by balanced truncation (it must be stable).
    #[arg(long)]
    order: Option<usize>,
    /// Design pose (x, y) in m: the origin (nominal), or another pose for a controller per
    /// region / a gain-scheduling grid (SPEC 5: one LTI controller is not robust over the site).
    #[arg(long, num_args = 2, value_names = ["X", "Y"], default_values_t = [0.0, 0.0], allow_negative_numbers = true)]
    pose: Vec<f64>,
    /// Largest cable tension the site may need (N); poses of the grid above it are reported.
    #[arg(long, default_value_t = 150e3)]
    tension_limit: f64,
    /// Draw PNG plots (S and T, the uncertainty bound and weights) into this directory.
    #[arg(long)]
    plots: Option<PathBuf>,
    /// Skip the nonlinear closed-loop runs.
    #[arg(long)]
    no_nonlinear: bool,
    /// Skip the grid (uncertainty and RS).
    #[arg(long)]
    no_grid: bool,
}

impl Args {
    /// The design `--robust` selects.
    fn variant(&self) -> Variant {
        if self.robust {
            Variant::Robust
        } else {
            Variant::Nominal
        }
    }
}

fn main() -> Result<()> {
    let args = Args::parse();
    if let Some(dir) = &args.plots {
        std::fs::create_dir_all(dir)?;
    }
    let t_all = Instant::now();
    let params = Params::default();
    let plant = damped_plant(&params).context("coarse plant setup")?;
    let [px, py] = [args.pose[0], args.pose[1]];
    let lm0 = linearize(&plant, px, py, params.tau_pre)
        .with_context(|| format!("linearization at ({px}, {py})"))?;
    let variant = args.variant();
    let mut weights = variant.weights();
    weights.wu = args.wu;
    if args.wy_as_printed {
        weights.wy = weights.wy.inverse();
    }
    let syn = synthesize(variant, &lm0, &weights, args.dk_iterations)?;
    let (p, design) = (&syn.plant, &syn.design);
    if let Some(path) = &args.plant_out {
        std::fs::write(path, serde_json::to_string(&PlantFile::from_plant(p))?)?;
    }
    let g = plant_model(&lm0);
    let (reduced, reduction) = match args.order {
        Some(r) => {
            let (sys, figures) = reduce(p, &design.controller, r)?;
            (Some(sys), figures)
        }
        None => (None, Value::Null),
    };
    let k = reduced.as_ref().unwrap_or(&design.controller);
    let nom = nominal(&g, k, &weights)?;
    let kd = tustin(k, TS)?;
    let gd = zoh(&g, TS)?;
    let rho_k = spectral_radius(&kd.a)?;
    let rho_loop = loop_spectral_radius(&gd, &kd)?;
    let mut figures = json!({
        "gamma_lower": design.gamma_lower,
        "closed_loop_norm": design.checks.closed_loop_norm,
        "x_residual": design.checks.x_residual,
        "y_residual": design.checks.y_residual,
        "spectral_radius_ratio": design.checks.spectral_radius_ratio,
        "ns_closed_loop_abscissa": nom.abscissa,
        "np_we_s_wr": nom.np,
        "s_peak": nom.s_peak.0, "s_peak_frequency": nom.s_peak.1,
        "s_low_frequency": nom.s_low,
        "bandwidth_s_0707": nom.bandwidth,
        "controller_fastest_pole": spectral_radius(&k.a)?,
        "discrete_controller_spectral_radius": rho_k,
        "discrete_loop_spectral_radius": rho_loop,
        "synthesis_seconds": syn.seconds,
        "reduction": reduction,
        "variant": variant.name(),
    });
    let written_mu = match &syn.dk {
        Some(dk) => {
            let w = WrittenMu::new(p, &generalized_plant(&lm0, &weights)?, k)?;
            figures["dk"] = dk_figures(dk, &w);
            Some(w)
        }
        None => None,
    };
    if !args.no_grid {
        figures["grid"] = grid::figures(
            &args,
            &plant,
            params.tau_pre,
            &g,
            k,
            &weights,
            written_mu.as_ref(),
        )?;
    }
    if let Some(dir) = &args.plots {
        plots::draw_loop_plots(dir, variant, &g, k, &weights)?;
    }
    if !args.no_nonlinear {
        figures["nonlinear"] = nonlinear::figures(&plant, &params, &kd)?;
    }
    figures["total_seconds"] = json!(t_all.elapsed().as_secs_f64());
    let file = controller_file(&args, &weights, design, k, &kd, figures);
    println!("{}", serde_json::to_string_pretty(&file.design)?);
    if let Some(out) = &args.out {
        std::fs::write(out, serde_json::to_string(&file)?)?;
    }
    Ok(())
}
