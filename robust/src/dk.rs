//! mu-synthesis by DK-iteration with constant D scales (Doyle 1985; Skogestad-Postlethwaite
//! "Multivariable Feedback Control" 2nd ed. (SP) section 8.12.1; ZDG chapter 11), for the
//! robust design of the coarse stage (thesis section 5-4-10, on the uncertain plant (5-52)).
//!
//! Structure: the generalized plant's first `k` exogenous inputs and first `k` performance
//! outputs are scalar uncertainty channels (`u_Delta_i = delta_i y_Delta_i`); the remaining
//! inputs and outputs are the performance channel, closed by one full complex block Delta_P
//! (robust performance as robust stability, SP section 8.10; ZDG Theorem 11.8, the main loop
//! theorem). The scales `D = diag(d_1, .., d_k, I)` commute with that structure, so
//! `mu(N) <= ||D N D^-1||_inf` for the closed loop N = F_l(P, K) and any d_i > 0.
//!
//! - K-step: H-infinity synthesis (gamma iteration and central controller, `hinf.rs`; see
//!   `k_step`) on the scaled plant ([`scale_plant`]: outputs y_Delta times d_i, inputs
//!   u_Delta divided by d_i), whose closed loop is `D N D^-1`.
//! - D-step ([`static_scales`]): the constant d minimizing the peak over a frequency grid of
//!   `sigma_max(D N(jw) D^-1)`. `log sigma_max(e^S M e^-S)` is convex in the diagonal S
//!   (Sezginer-Overton 1990); so are its maximum over frequencies and its minimum over some of
//!   the coordinates, so nested golden-section searches on `log d_i` find the global minimum.
//!
//! Constant D instead of the usual frequency-dependent D(s), fitted by stable minimum-phase
//! transfer functions and absorbed into the plant: the scaled plant keeps its order (the
//! controller's is that of the plant), at the price of a more conservative bound, the peak of
//! one D for all frequencies. [`DkStep::mu_peak`] reports what a D per frequency would give
//! (the mu upper bound of `mu.rs`), i.e. how much a fitted D(s) could still gain.
//!
//! The iteration descends: K_j is a candidate of the next K-step, where its norm is the D-step's
//! peak nu_j (up to the grid), so `gamma_opt_{j+1} <= nu_j` and the next controller's norm is
//! within `gamma_factor` of that (more where `k_step` has to back off from the optimum); it
//! stops when nu stops falling and keeps the K of the lowest nu.

use crate::hinf::{gamma_bracket, hinf_at, HinfDesign, HinfOptions, SynthesisError};
use crate::mu::{mu_upper, MuError};
use crate::norm::{freq_response, NormError};
use crate::ss::{GeneralizedPlant, ModelError, StateSpace};
use nalgebra::{Complex, DMatrix};
use thiserror::Error;

/// Why a DK-iteration failed.
#[derive(Debug, Error)]
pub enum DkError {
    /// More uncertainty channels than exogenous inputs or performance outputs.
    #[error("{k} uncertainty channels, but the plant has {nw} exogenous inputs and {nz} performance outputs")]
    Structure {
        /// Uncertainty channels.
        k: usize,
        /// Exogenous inputs.
        nw: usize,
        /// Performance outputs.
        nz: usize,
    },
    /// A K-step failed.
    #[error("K-step: {0}")]
    Synthesis(#[from] SynthesisError),
    /// The closed loop could not be formed.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A frequency response failed.
    #[error(transparent)]
    Norm(#[from] NormError),
    /// A mu bound failed.
    #[error(transparent)]
    Mu(#[from] MuError),
}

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

/// The constant scales of a D-step and the peak they reach on the grid.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticScales {
    /// d_1 .. d_k (the performance block's scale is 1: only ratios matter).
    pub d: Vec<f64>,
    /// `max_w sigma_max(D N(jw) D^-1)` over the grid.
    pub peak: f64,
    /// Grid frequency of that peak (rad/s).
    pub peak_frequency: f64,
}

/// Per frequency, `N^H D^2 N` split as `sum_i d_i^2 r_i^H r_i + R^H R` (rows r_i of the
/// uncertainty outputs, R the rest), so that a trial D costs one small Hermitian eigenproblem.
struct Grams {
    rows: Vec<DMatrix<Complex<f64>>>,
    rest: DMatrix<Complex<f64>>,
}

impl Grams {
    fn new(n: &DMatrix<Complex<f64>>, k: usize) -> Self {
        let rows = (0..k)
            .map(|i| {
                let r = n.rows(i, 1);
                r.adjoint() * r
            })
            .collect();
        let r = n.rows(k, n.nrows() - k);
        Self {
            rows,
            rest: r.adjoint() * r,
        }
    }

    /// `sigma_max(D N D^-1)` at `s = log d`.
    fn sigma(&self, s: &[f64]) -> f64 {
        let mut g = self.rest.clone();
        for (h, &si) in self.rows.iter().zip(s) {
            g += h * Complex::new((2.0 * si).exp(), 0.0);
        }
        let scale = |j: usize| s.get(j).map_or(1.0, |v| (-v).exp());
        for j in 0..g.ncols() {
            for i in 0..g.nrows() {
                g[(i, j)] *= scale(i) * scale(j);
            }
        }
        g.symmetric_eigenvalues().max().max(0.0).sqrt()
    }
}

/// Largest `|log d_i|` searched: the D-step never needs scales beyond 1e6 here (the coarse
/// stage's are within 1e-2 .. 1e2), and a wider bracket only costs golden-section steps.
const LOG_D_MAX: f64 = 13.8;
/// Width of the final golden-section bracket in `log d` (0.1 % in d).
const LOG_D_TOL: f64 = 1e-3;

/// Golden-section search of a convex function on `[lo, hi]`; returns the best point seen.
fn golden<T>(mut f: impl FnMut(f64) -> (f64, T), lo: f64, hi: f64) -> (f64, T) {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (lo, hi);
    let (mut x1, mut x2) = (b - r * (b - a), a + r * (b - a));
    let (mut f1, mut f2) = (f(x1), f(x2));
    while b - a > LOG_D_TOL {
        if f1.0 <= f2.0 {
            (b, x2) = (x2, x1);
            x1 = b - r * (b - a);
            f2 = std::mem::replace(&mut f1, f(x1));
        } else {
            (a, x1) = (x1, x2);
            x2 = a + r * (b - a);
            f1 = std::mem::replace(&mut f2, f(x2));
        }
    }
    if f1.0 <= f2.0 {
        f1
    } else {
        f2
    }
}

/// Minimizes the convex `f` over the coordinates after `prefix` (nested golden sections);
/// returns the value and the whole argument.
fn nested_min(f: &dyn Fn(&[f64]) -> f64, prefix: &mut Vec<f64>, k: usize) -> (f64, Vec<f64>) {
    if prefix.len() == k {
        return (f(prefix), prefix.clone());
    }
    golden(
        |x| {
            prefix.push(x);
            let r = nested_min(f, prefix, k);
            prefix.pop();
            r
        },
        -LOG_D_MAX,
        LOG_D_MAX,
    )
}

/// Indices of the local maxima of a profile over the grid (ends included).
fn local_maxima(p: &[f64]) -> Vec<usize> {
    (0..p.len())
        .filter(|&i| (i == 0 || p[i] >= p[i - 1]) && (i + 1 == p.len() || p[i] >= p[i + 1]))
        .collect()
}

/// Index and value of the largest entry.
fn argmax(p: &[f64]) -> (usize, f64) {
    p.iter().copied().enumerate().fold(
        (0, f64::NEG_INFINITY),
        |a, (i, v)| if v > a.1 { (i, v) } else { a },
    )
}

/// D-step: the constant scales minimizing the grid peak of `sigma_max(D N(jw) D^-1)` for the
/// closed-loop responses `n` at `freqs`, `k` scalar uncertainty channels first. `start` (the
/// scales of the K-step) and the identity are candidates too, so the result is never above
/// either's peak, however coarse the search.
///
/// Where some channels alone decide the peak (the coarse stage's x and y channels are nearly
/// decoupled at low frequency, and the worse one decides), the others' scales are free in an
/// interval, and the result lies somewhere in it. Tie-breaks were tried and rejected: pulling
/// the free scales towards `start` (penalty 1e-6 per (log d)^2) or to a Frobenius balance made
/// the iteration stall at mu 0.986 instead of 0.966 (measured), since the next K-step gains
/// only where the free channel's scale has moved too.
///
/// The search runs on an active set of frequencies, the local maxima of the profile at
/// `start`, grown by the full grid's local maxima above the set's minimum until the full grid
/// peaks no higher at the set's minimizer: then that minimizer is the full grid's too (its
/// full-grid peak equals a minimum over fewer frequencies, which cannot exceed the full one).
pub fn static_scales(
    freqs: &[f64],
    n: &[DMatrix<Complex<f64>>],
    k: usize,
    start: &[f64],
) -> StaticScales {
    let grams: Vec<Grams> = n.iter().map(|m| Grams::new(m, k)).collect();
    let profile = |s: &[f64]| grams.iter().map(|g| g.sigma(s)).collect::<Vec<f64>>();
    let s_start: Vec<f64> = start.iter().map(|d| d.ln()).collect();
    let mut active = local_maxima(&profile(&s_start));
    let (mut best, mut s) = loop {
        let set_peak = |s: &[f64]| {
            active
                .iter()
                .map(|&i| grams[i].sigma(s))
                .fold(0.0, f64::max)
        };
        let (v, s) = nested_min(&set_peak, &mut Vec::with_capacity(k), k);
        let full = profile(&s);
        let (_, peak) = argmax(&full);
        if peak <= v * (1.0 + 1e-12) {
            break (peak, s);
        }
        let grown: Vec<usize> = local_maxima(&full)
            .into_iter()
            .filter(|&i| full[i] > v && !active.contains(&i))
            .collect();
        active.extend(grown);
    };
    for candidate in [vec![0.0; k], s_start] {
        let v = argmax(&profile(&candidate)).1;
        if v < best {
            (best, s) = (v, candidate);
        }
    }
    let (i, _) = argmax(&profile(&s));
    StaticScales {
        d: s.iter().map(|v| v.exp()).collect(),
        peak: best,
        peak_frequency: freqs[i],
    }
}

/// The D-scaled mu upper bound (a D per frequency, `mu.rs`) of `n` for `k` scalar blocks and
/// one full performance block. `mu_upper` takes square blocks; the rectangular performance
/// block (performance outputs x remaining inputs) is made square by zero rows or columns,
/// which changes neither mu (only the block's part that meets non-zero entries acts) nor the
/// bound (D restricted to the non-zero part is the same).
pub fn mu_rp(n: &DMatrix<Complex<f64>>, k: usize) -> Result<f64, MuError> {
    let (nz, nw) = (n.nrows() - k, n.ncols() - k);
    let m = k + nz.max(nw);
    let mut padded = DMatrix::zeros(m, m);
    padded.view_mut((0, 0), n.shape()).copy_from(n);
    let mut blocks = vec![1; k];
    blocks.push(nz.max(nw));
    Ok(mu_upper(&padded, &blocks)?.upper)
}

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

/// Closed-loop frequency responses `N(jw) = P11 + P12 K (I - P22 K)^-1 P21` of `p` with `k`
/// (`u = K y`, as [`crate::ss::lft_lower`]) on the grid, from the responses of P and K: two
/// solves of the plant's and the controller's order instead of one of their sum, a quarter of
/// the work.
pub fn closed_loop_responses(
    p: &GeneralizedPlant,
    k: &StateSpace,
    freqs: &[f64],
) -> Result<Vec<DMatrix<Complex<f64>>>, DkError> {
    if k.ninputs() != p.ny || k.noutputs() != p.nu {
        return Err(ModelError::Dimension(format!(
            "controller is {}x{} (outputs x inputs), plant needs {}x{}",
            k.noutputs(),
            k.ninputs(),
            p.nu,
            p.ny
        ))
        .into());
    }
    let (nw, nz) = (p.nw, p.nz);
    freqs
        .iter()
        .map(|&f| {
            let pf = freq_response(&p.sys, f)?;
            let kf = freq_response(k, f)?;
            let p22k = pf.view((nz, nw), (p.ny, p.nu)) * &kf;
            let lhs = DMatrix::identity(p.ny, p.ny) - p22k;
            let y = lhs
                .lu()
                .solve(&pf.view((nz, 0), (p.ny, nw)).into_owned())
                .ok_or(NormError::Singular(f))?;
            Ok(pf.view((0, 0), (nz, nw)) + pf.view((0, nw), (nz, p.nu)) * &kf * y)
        })
        .collect()
}

/// K-step: the gamma iteration on the (scaled) plant, then the central controller at
/// `gamma_factor * gamma_opt`. Close to the optimum the Riccati tests are not reliable in
/// floating point (measured on (5-52) at one D: at 1.0001 gamma_opt a "feasible" controller
/// whose closed loop exceeds gamma, at 1.0005 and 1.001 an X that is not stabilizing, at
/// 1.002 a valid design), so a controller counts only if its closed loop is stable and within
/// its gamma; otherwise the distance to the optimum is doubled, up to 64 times.
fn k_step(p: &GeneralizedPlant, opts: &HinfOptions) -> Result<HinfDesign, SynthesisError> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::{sigma_max_c, SplitMix64};
    use crate::ss::lft_lower;

    fn cmatrix(rng: &mut SplitMix64, r: usize, c: usize) -> DMatrix<Complex<f64>> {
        DMatrix::from_fn(r, c, |_, _| Complex::new(rng.normal(), rng.normal()))
    }

    /// `diag(d, I) M diag(d, I)^-1` for the first `d.len()` rows and columns.
    fn scaled(m: &DMatrix<Complex<f64>>, d: &[f64]) -> DMatrix<Complex<f64>> {
        let at = |i: usize| d.get(i).copied().unwrap_or(1.0);
        DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)] * (at(i) / at(j)))
    }

    fn peak(n: &[DMatrix<Complex<f64>>], d: &[f64]) -> f64 {
        n.iter()
            .map(|m| sigma_max_c(&scaled(m, d)))
            .fold(0.0, f64::max)
    }

    /// Responses of the coarse problem's shape (2 uncertainty channels, 8 performance outputs,
    /// 4 performance inputs) that a common D0 = diag(30, 0.05, I) balances: N = D0^-1 M D0.
    fn badly_scaled(seed: u64) -> (Vec<DMatrix<Complex<f64>>>, Vec<f64>, f64) {
        let mut rng = SplitMix64::new(seed);
        let d0 = [30.0, 0.05];
        let inv: Vec<f64> = d0.iter().map(|d| 1.0 / d).collect();
        let m: Vec<_> = (0..6).map(|_| cmatrix(&mut rng, 10, 6)).collect();
        let balanced = peak(&m, &[1.0, 1.0]);
        (
            m.iter().map(|m| scaled(m, &inv)).collect(),
            d0.to_vec(),
            balanced,
        )
    }

    #[test]
    fn constant_scales_lie_between_the_per_frequency_bound_and_the_unscaled_peak() {
        let freqs = [0.1, 0.3, 1.0, 3.0, 10.0, 30.0];
        for seed in [1, 2, 3] {
            let (n, d0, balanced) = badly_scaled(seed);
            let unscaled = peak(&n, &[1.0, 1.0]);
            let per_frequency = n.iter().map(|m| mu_rp(m, 2).unwrap()).fold(0.0, f64::max);
            let sc = static_scales(&freqs, &n, 2, &[1.0, 1.0]);
            // The reported peak is that of the reported scales, evaluated independently.
            let direct = peak(&n, &sc.d);
            assert!(
                (direct - sc.peak).abs() <= 1e-9 * direct,
                "{sc:?} vs {direct}"
            );
            // mu <= per-frequency bound <= constant-D bound <= any one D's peak: the identity
            // and D0 (which gives the balanced responses back).
            assert!(
                sc.peak >= per_frequency * (1.0 - 1e-9),
                "{sc:?} < {per_frequency}"
            );
            assert!(sc.peak <= balanced * (1.0 + 1e-9), "{sc:?} > {balanced}");
            assert!(sc.peak < 0.2 * unscaled, "{sc:?} vs unscaled {unscaled}");
            // The convex search finds the minimum that a grid of d over four decades around
            // D0 sees (0.05 steps in log d), or better.
            let grid_min = (0..=160)
                .flat_map(|i| (0..=160).map(move |j| (i, j)))
                .map(|(i, j)| {
                    let d = [
                        d0[0] * (-4.0 + 0.05 * i as f64).exp(),
                        d0[1] * (-4.0 + 0.05 * j as f64).exp(),
                    ];
                    peak(&n, &d)
                })
                .fold(f64::INFINITY, f64::min);
            assert!(
                sc.peak <= grid_min * (1.0 + 1e-9),
                "{sc:?} vs grid {grid_min}"
            );
            assert!(freqs.contains(&sc.peak_frequency));
        }
    }

    #[test]
    fn at_one_frequency_the_constant_scales_reach_the_mu_bound() {
        // One frequency: a constant D is a D per frequency, and for three blocks the D-scaled
        // bound is mu itself (Doyle 1982), so golden sections and `mu_upper`'s BFGS (on the
        // padded square matrix) must agree.
        for seed in [4, 5, 6] {
            let (n, _, _) = badly_scaled(seed);
            let sc = static_scales(&[1.0], &n[..1], 2, &[1.0, 1.0]);
            let mu = mu_rp(&n[0], 2).unwrap();
            assert!((sc.peak - mu).abs() <= 1e-5 * mu, "{sc:?} vs {mu}");
        }
    }

    #[test]
    fn the_scaled_plants_closed_loop_is_d_n_d_inverse() {
        let mut rng = SplitMix64::new(7);
        let n = 5;
        let a = rng.matrix(n, n) - DMatrix::identity(n, n) * 3.0;
        let sys = StateSpace::new(a, rng.matrix(n, 5), rng.matrix(5, n), rng.matrix(5, 5)).unwrap();
        // Inputs [u_Delta (2); w (2); u (1)], outputs [y_Delta (2); z (2); y (1)].
        let p = GeneralizedPlant::new(sys, 4, 1, 4, 1).unwrap();
        let k = StateSpace::new(
            DMatrix::from_element(1, 1, -2.0),
            DMatrix::from_element(1, 1, 1.0),
            DMatrix::from_element(1, 1, 0.3),
            DMatrix::from_element(1, 1, 0.1),
        )
        .unwrap();
        let d = [7.0, 0.2];
        let freqs = [0.0, 0.7, 4.0];
        let n0 = closed_loop_responses(&p, &k, &freqs).unwrap();
        let nd = closed_loop_responses(&scale_plant(&p, &d), &k, &freqs).unwrap();
        let cl = lft_lower(&p, &k).unwrap();
        for ((m0, md), &f) in n0.iter().zip(&nd).zip(&freqs) {
            // The frequency-domain LFT is the state-space closed loop's response.
            let state_space = freq_response(&cl, f).unwrap();
            assert!((m0 - &state_space).norm() <= 1e-12 * state_space.norm());
            let expected = scaled(m0, &d);
            assert!((md - &expected).norm() <= 1e-12 * expected.norm());
        }
    }
}
