//! `coarse_design`: the coarse stage's H-infinity design (issue 6, SPEC section 5) in one run.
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
//!    (fmu-controller `hinf` module).
//!
//! Options: `--pose X Y` designs at another pose (a controller per region, or one point of a
//! gain-scheduling grid: SPEC 5 shows one LTI controller cannot be proven robust over the whole
//! site), `--order R` reduces the controller by balanced truncation, `--plots DIR` draws
//! sensitivity.png, uncertainty.png, mu.png (RS and RP bounds, Fig. 5-16 style) and
//! weights.png (prefixed `robust_` with `--robust`, so both variants' plots can sit side by
//! side), `--plant-out` writes the generalized plant the controller was synthesized on,
//! `--dk-iterations N` caps the DK-iteration's K-steps.

use anyhow::{Context, Result};
use clap::Parser;
use fmu_coarse::linearize::{linearize, LinearModel};
use fmu_coarse::params::Params;
use fmu_coarse::setup::damped_plant;
use robust_design::coarse::{
    dk_grid, generalized_plant, loop_maps, nominal, plant_model, robust_dk_options,
    robust_performance, robust_stability, rp_peak, uncertain_plant, uncertainty_bound, w_delta,
    weighted_sensitivity, MuPoint, Weights,
};
use robust_design::coarse_sim::{nonlinear_run, RunSetup};
use robust_design::discretize::{loop_spectral_radius, tustin, zoh};
use robust_design::dk::{closed_loop_responses, dk_iteration, mu_rp, scale_plant, DkDesign};
use robust_design::hinf::{hinfsyn, HinfDesign, HinfOptions};
use robust_design::linalg::eigenvalues;
use robust_design::norm::{freq_response, hinf_norm};
use robust_design::plots::magnitude_plot;
use robust_design::reduce::balanced_truncation;
use robust_design::ss::{lft_lower, matrix_to_rows, GeneralizedPlant, PlantFile, StateSpace};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::time::Instant;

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

fn spectral_radius(a: &nalgebra::DMatrix<f64>) -> Result<f64> {
    Ok(eigenvalues(a)?.iter().map(|z| z.norm()).fold(0.0, f64::max))
}

/// The frequency bands (first, last grid frequency, rad/s) where the RP bound is >= 1.
fn bands_at_or_above_one(points: &[MuPoint]) -> Vec<[f64; 2]> {
    let mut bands: Vec<[f64; 2]> = Vec::new();
    let mut open = false;
    for p in points {
        match (p.rp >= 1.0, open) {
            (true, true) => bands.last_mut().expect("an open band")[1] = p.frequency,
            (true, false) => bands.push([p.frequency, p.frequency]),
            _ => {}
        }
        open = p.rp >= 1.0;
    }
    bands
}

/// Singular values of a complex matrix from the eigenvalues of M^H M, descending.
fn singular_values(m: &nalgebra::DMatrix<nalgebra::Complex<f64>>) -> Vec<f64> {
    let mut s: Vec<f64> = nalgebra::SymmetricEigen::new(m.adjoint() * m)
        .eigenvalues
        .iter()
        .map(|v| v.max(0.0).sqrt())
        .collect();
    s.sort_by(|a, b| b.total_cmp(a));
    s
}

/// The two designs: which plant, weights and names each uses.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Variant {
    /// Thesis 5-4-9: (5-21), W_e (5-59), one H-infinity synthesis.
    Nominal,
    /// Thesis 5-4-10: (5-52), W_e (5-67), DK-iteration.
    Robust,
}

impl Variant {
    fn weights(self) -> Weights {
        match self {
            Variant::Nominal => Weights::spec(),
            Variant::Robust => Weights::robust(),
        }
    }
    /// The thesis equation of W_e.
    fn we_equation(self) -> &'static str {
        match self {
            Variant::Nominal => "(5-59)",
            Variant::Robust => "(5-67)",
        }
    }
    fn name(self) -> &'static str {
        match self {
            Variant::Nominal => "nominal",
            Variant::Robust => "robust",
        }
    }
    /// A plot's file: the robust variant's are prefixed so they do not overwrite the nominal's.
    fn plot(self, dir: &Path, name: &str) -> PathBuf {
        match self {
            Variant::Nominal => dir.join(name),
            Variant::Robust => dir.join(format!("robust_{name}")),
        }
    }
}

/// A log-spaced grid of `n + 1` frequencies from `10^lo` to `10^hi` rad/s.
fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..=n)
        .map(|i| 10f64.powf(lo + (hi - lo) * i as f64 / n as f64))
        .collect()
}

/// S and T singular values against the NP bound, and the weights (thesis Fig. 5-13 style).
fn draw_loop_plots(
    dir: &Path,
    variant: Variant,
    g: &StateSpace,
    k: &StateSpace,
    w: &Weights,
) -> Result<()> {
    let freqs = log_grid(-2.0, 4.0, 600);
    let (s, t) = loop_maps(g, k);
    let mut curves: Vec<(String, Vec<(f64, f64)>)> = vec![
        ("sigma_max(S)".into(), vec![]),
        ("sigma_min(S)".into(), vec![]),
        ("sigma_max(T)".into(), vec![]),
        ("sigma_min(T)".into(), vec![]),
        ("1 / |W_e W_r| (NP bound on S)".into(), vec![]),
    ];
    for &f in &freqs {
        let ss = singular_values(&freq_response(&s, f)?);
        let ts = singular_values(&freq_response(&t, f)?);
        curves[0].1.push((f, ss[0]));
        curves[1].1.push((f, ss[ss.len() - 1]));
        curves[2].1.push((f, ts[0]));
        curves[3].1.push((f, ts[ts.len() - 1]));
        curves[4].1.push((f, 1.0 / (w.we.eval(f).norm() * w.wr)));
    }
    magnitude_plot(
        &variant.plot(dir, "sensitivity.png"),
        &format!("{} design, nominal loop: S and T", variant.name()),
        &curves,
    )?;
    let weights: Vec<(String, Vec<(f64, f64)>)> = [
        (format!("|W_e| {}", variant.we_equation()), &w.we),
        ("|W_d| (5-60)".into(), &w.wd),
        ("|W_y| (5-62 or its inverse)".into(), &w.wy),
    ]
    .iter()
    .map(|(name, tf)| {
        (
            name.clone(),
            freqs.iter().map(|&f| (f, tf.eval(f).norm())).collect(),
        )
    })
    .chain(std::iter::once((
        "W_r (5-61)".to_string(),
        freqs.iter().map(|&f| (f, w.wr)).collect(),
    )))
    .collect();
    magnitude_plot(
        &variant.plot(dir, "weights.png"),
        &format!("{} design: weights", variant.name()),
        &weights,
    )?;
    Ok(())
}

/// A synthesized controller and the plant its gamma refers to.
struct Synthesis {
    /// Nominal: (5-21); robust: (5-52) scaled with the kept K-step's D.
    plant: GeneralizedPlant,
    design: HinfDesign,
    /// The DK-iteration (robust only).
    dk: Option<DkDesign>,
    seconds: f64,
}

/// The nominal synthesis on (5-21), or the DK-iteration on (5-52) with W_Delta (5-45).
fn synthesize(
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

/// mu of (5-52) for the written controller (the full or the reduced one): its RP upper bound
/// with a D per frequency on `dk_grid`, from the D-scaled plant `p` (D commutes with the
/// structure, so the bound is that of the unscaled N), and ||N22||, the performance channel
/// [d; r] -> [z1; z2; z3] alone (the thesis's NP figure, 0.2216), which is the closed loop of
/// (5-21) with the same weights.
struct WrittenMu {
    mu: Vec<f64>,
    n22: f64,
}

impl WrittenMu {
    fn new(p: &GeneralizedPlant, nominal: &GeneralizedPlant, k: &StateSpace) -> Result<Self> {
        let mu = closed_loop_responses(p, k, &dk_grid())?
            .iter()
            .map(|m| mu_rp(m, 2))
            .collect::<Result<_, _>>()?;
        let n22 = hinf_norm(&lft_lower(nominal, k)?, 1e-6)?.upper;
        Ok(Self { mu, n22 })
    }
}

/// The DK-iteration's figures: every step, the kept one, and those of the written controller.
fn dk_figures(dk: &DkDesign, written: &WrittenMu) -> Value {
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
    let variant = if args.robust {
        Variant::Robust
    } else {
        Variant::Nominal
    };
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
    let mut reduction = Value::Null;
    let reduced;
    let k = match args.order {
        Some(r) => {
            let red = balanced_truncation(&design.controller, r)?;
            let cl = lft_lower(p, &red.sys)?;
            let abscissa = robust_design::linalg::spectral_abscissa(&cl.a)?;
            let norm = if abscissa < 0.0 {
                hinf_norm(&cl, 1e-6)?.upper
            } else {
                f64::INFINITY
            };
            reduction = json!({
                "full_order": design.controller.nstates(), "order": r,
                "hankel_singular_values": red.hsv, "error_bound": red.bound,
                "closed_loop_abscissa": abscissa,
                "closed_loop_norm": if norm.is_finite() { json!(norm) } else { json!(null) },
            });
            reduced = red.sys;
            &reduced
        }
        None => &design.controller,
    };
    let nom = nominal(&g, k, &weights)?;
    let ts = 0.005;
    let kd = tustin(k, ts)?;
    let gd = zoh(&g, ts)?;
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
        "controller_fastest_pole": eigenvalues(&k.a)?.iter().map(|z| z.norm()).fold(0.0, f64::max),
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
        let t1 = Instant::now();
        // 2000 points over 1e-2 .. 1e4 rad/s: fine enough for the lightly damped cable modes.
        let freqs = log_grid(-2.0, 4.0, 2000);
        let mut full = Vec::new();
        let mut inner = Vec::new();
        let mut full_inner = Vec::new();
        let mut failed = Vec::new();
        let mut tensions = Vec::new();
        let mut over_limit = Vec::new();
        for ix in 0..10 {
            for iy in 0..7 {
                let (x, y) = (-4.5 + ix as f64, -3.0 + iy as f64);
                match linearize(&plant, x, y, params.tau_pre) {
                    Ok(lm) => {
                        let tmax = lm
                            .equilibrium
                            .tension
                            .iter()
                            .fold(0.0_f64, |a, &t| a.max(t));
                        tensions.push(json!({"x": x, "y": y, "max_tension": tmax,
                                             "drum_torques": lm.equilibrium.tau}));
                        if tmax > args.tension_limit {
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
        let l_full = uncertainty_bound(&g, &full, &freqs)?;
        let l_inner = uncertainty_bound(&g, &inner, &freqs)?;
        let wdel: Vec<f64> = freqs.iter().map(|&f| w_delta().eval(f).norm()).collect();
        let ratio = |l: &[f64]| l.iter().zip(&wdel).map(|(a, b)| a / b).fold(0.0, f64::max);
        let peak = |l: &[f64]| {
            l.iter().zip(&freqs).fold(
                (0.0, 0.0),
                |acc, (&v, &f)| if v > acc.0 { (v, f) } else { acc },
            )
        };
        let (s, t) = loop_maps(&g, k);
        let rs_wdelta = robust_stability(&t, &wdel, &freqs)?;
        let rs_full = robust_stability(&t, &l_full, &freqs)?;
        let rs_inner = robust_stability(&t, &l_inner, &freqs)?;
        let mu_wdelta = robust_performance(&s, &t, &wdel, &weights, &freqs)?;
        let mu_full = robust_performance(&s, &t, &l_full, &weights, &freqs)?;
        let mu_inner = robust_performance(&s, &t, &l_inner, &weights, &freqs)?;
        if let Some(dir) = &args.plots {
            let inv_t: Vec<(f64, f64)> = freqs
                .iter()
                .map(|&f| Ok((f, 1.0 / robust_design::norm::sigma_max(&t, f)?)))
                .collect::<Result<_, robust_design::norm::NormError>>()?;
            let curve = |l: &[f64]| {
                freqs
                    .iter()
                    .copied()
                    .zip(l.iter().copied())
                    .collect::<Vec<_>>()
            };
            magnitude_plot(
                &variant.plot(dir, "uncertainty.png"),
                "output-multiplicative uncertainty (5-42)-(5-44) and W_Delta (5-45)",
                &[
                    ("bound, full 9 m x 6 m grid".into(), curve(&l_full)),
                    ("bound, inner |x|<=3.5, |y|<=2".into(), curve(&l_inner)),
                    ("|W_Delta| (5-45)".into(), curve(&wdel)),
                    ("1 / sigma_max(T)".into(), inv_t),
                ],
            )?;
            // RS falls to 1e-10 at 1e4 rad/s; values below 1e-2 are left out so that the
            // axis shows the region around 1 that decides RS and RP.
            let rs_rp = |pts: &[MuPoint], rp: bool| -> Vec<(f64, f64)> {
                pts.iter()
                    .map(|p| (p.frequency, if rp { p.rp } else { p.rs }))
                    .filter(|&(_, v)| v >= 1e-2)
                    .collect()
            };
            let mut curves = vec![
                ("RS, inner-area bound".into(), rs_rp(&mu_inner, false)),
                ("RP, inner-area bound".into(), rs_rp(&mu_inner, true)),
                ("RS, full-site bound".into(), rs_rp(&mu_full, false)),
                ("RP, full-site bound".into(), rs_rp(&mu_full, true)),
                ("1".into(), freqs.iter().map(|&f| (f, 1.0)).collect()),
            ];
            if let Some(w) = &written_mu {
                curves.push((
                    "RP of (5-52), W_Delta (5-45), [d; r] -> z (the DK objective)".into(),
                    dk_grid().into_iter().zip(w.mu.iter().copied()).collect(),
                ));
            }
            magnitude_plot(
                &variant.plot(dir, "mu.png"),
                "mu upper bounds: RS (N11), RP (N, full Delta_P); < 1e-2 not drawn",
                &curves,
            )?;
        }
        // Direct check on the grid plants themselves: stable, and ||W_e S_p W_r|| per plant.
        let mut grid_np = (0.0_f64, 0.0_f64, 0usize, 0usize);
        for (gm, is_inner) in full.iter().zip(&full_inner) {
            let (abscissa, np) = weighted_sensitivity(gm, k, &weights)?;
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
        figures["grid"] = json!({
            "points": full.len(), "inner_points": inner.len(), "failed": failed,
            "tension_limit": args.tension_limit, "over_tension_limit": over_limit, "tensions": tensions,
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
        });
    }
    if let Some(dir) = &args.plots {
        draw_loop_plots(dir, variant, &g, k, &weights)?;
    }
    if !args.no_nonlinear {
        let t2 = Instant::now();
        let mut runs = Vec::new();
        let setup = RunSetup {
            ts,
            offset: [0.01, 0.01],
            duration: 8.0,
            internal_step: params.internal_step,
        };
        for pose in [
            [0.0, 0.0],
            [4.5, 3.0],
            [-4.5, 3.0],
            [-4.5, -3.0],
            [4.5, -3.0],
        ] {
            let r = nonlinear_run(&plant, params.tau_pre, &kd, pose, &setup)?;
            runs.push(json!({"x": r.x, "y": r.y, "initial_error": r.initial_error, "max_error": r.max_error,
                             "late_error": r.late_error, "converging": r.converging}));
        }
        figures["nonlinear"] = json!({"runs": runs, "seconds": t2.elapsed().as_secs_f64(),
            "setup": "unit displaced by (1 cm, 1 cm) from each pose's pre-tension equilibrium, 8 s, Tustin controller at 5 ms"});
    }
    figures["total_seconds"] = json!(t_all.elapsed().as_secs_f64());
    let file = json!({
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
        "discrete": {"sample_time": ts, "method": "tustin",
                     "a": matrix_to_rows(&kd.a), "b": matrix_to_rows(&kd.b), "c": matrix_to_rows(&kd.c), "d": matrix_to_rows(&kd.d)},
        // `gamma`: the closed-loop norm the written controller achieves (the FMU file's meaning).
        "design": {"gamma": if args.order.is_some() { figures["reduction"]["closed_loop_norm"].clone() } else { json!(design.checks.closed_loop_norm) },
                   "gamma_design": design.gamma, "gamma_optimal": design.gamma_opt, "order": k.nstates(), "figures": figures},
    });
    println!("{}", serde_json::to_string_pretty(&file["design"])?);
    if let Some(out) = &args.out {
        std::fs::write(out, serde_json::to_string(&file)?)?;
    }
    Ok(())
}
