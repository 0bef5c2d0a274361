//! The robust design (thesis section 5-4-10, SPEC 5): the uncertain plant (5-52) against the
//! plant (5-21) it extends, and the DK-iteration's controller against the nominal design on the
//! inner area of the site, the region where SPEC 5 says robustness can be proven.

use fmu_coarse::linearize::{linearize, LinearModel};
use fmu_coarse::params::Params;
use fmu_coarse::setup::damped_plant;
use robust_design::coarse::{
    generalized_plant, loop_maps, nominal, plant_model, robust_dk_options, robust_performance,
    robust_stability, rp_peak, uncertain_plant, uncertainty_bound, w_delta, Weights,
};
use robust_design::coarse_sim::{nonlinear_run, RunSetup};
use robust_design::discretize::{loop_spectral_radius, tustin, zoh};
use robust_design::dk::{closed_loop_responses, dk_iteration, mu_rp, scale_plant};
use robust_design::hinf::{hinfsyn, HinfOptions};
use robust_design::norm::{freq_response, hinf_norm};
use robust_design::reduce::balanced_truncation;
use robust_design::ss::{lft_lower, StateSpace};

fn origin() -> (LinearModel, fmu_coarse::plant::Plant, Params) {
    let params = Params::default();
    let plant = damped_plant(&params).unwrap();
    let lm = linearize(&plant, 0.0, 0.0, params.tau_pre).unwrap();
    (lm, plant, params)
}

#[test]
fn uncertain_plant_is_the_5_21_plant_plus_the_output_channel() {
    let (lm, _, _) = origin();
    let w = Weights::robust();
    let pu = uncertain_plant(&lm, &w, &w_delta()).unwrap();
    let p = generalized_plant(&lm, &w).unwrap();
    assert_eq!((pu.nw, pu.nu, pu.nz, pu.ny), (6, 4, 10, 2));
    let g = plant_model(&lm);
    for f in [1e-3, 0.3, 2.0, 26.0, 240.0, 5e3] {
        let full = freq_response(&pu.sys, f).unwrap();
        let reference = freq_response(&p.sys, f).unwrap();
        // u_Delta = 0 and y_Delta dropped: (5-21).
        let reduced = full.view((2, 2), (10, 8)).into_owned();
        let err = (&reduced - &reference).norm();
        assert!(err <= 1e-9 * reference.norm(), "w = {f}: {err:e}");
        // The channel of (5-50): y_Delta = W_Delta G u, nothing from d or r; u_Delta enters
        // at the plant output, so e gets -u_Delta and z2 = W_e e gets -W_e u_Delta.
        let wd = w_delta().eval(f);
        let wdg = freq_response(&g, f).unwrap() * wd;
        let y_delta_u = full.view((0, 6), (2, 4)).into_owned();
        assert!((&y_delta_u - &wdg).norm() <= 1e-9 * wdg.norm(), "w = {f}");
        assert!(full.view((0, 0), (2, 6)).norm() <= 1e-12 * wdg.norm());
        let we = w.we.eval(f);
        for i in 0..2 {
            for j in 0..2 {
                let (e, z2) = (full[(10 + i, j)], full[(4 + i, j)]);
                let delta = if i == j { 1.0 } else { 0.0 };
                assert!((e + delta).norm() <= 1e-12, "w = {f}: e <- u_Delta {e}");
                assert!(
                    (z2 + we * delta).norm() <= 1e-9 * we.norm(),
                    "w = {f}: {z2}"
                );
            }
        }
        // z1 = W_y G u and z3 = w_u u do not see u_Delta.
        assert!(full.view((2, 0), (2, 2)).norm() <= 1e-12);
        assert!(full.view((6, 0), (4, 2)).norm() <= 1e-12);
    }
}

/// The 1 m grid's poses inside the inner area |x| <= 3.5, |y| <= 2 (40 poses).
fn inner_plants(plant: &fmu_coarse::plant::Plant, params: &Params) -> Vec<StateSpace> {
    (0..10)
        .flat_map(|ix| (0..7).map(move |iy| (-4.5 + ix as f64, -3.0 + iy as f64)))
        .filter(|(x, y)| x.abs() <= 3.5 && y.abs() <= 2.0)
        .map(|(x, y)| plant_model(&linearize(plant, x, y, params.tau_pre).unwrap()))
        .collect()
}

#[test]
fn dk_iteration_descends_from_the_unscaled_design() {
    let (lm, _, _) = origin();
    let pu = uncertain_plant(&lm, &Weights::robust(), &w_delta()).unwrap();
    // Three of the robust design's K-steps (it makes 16, `coarse_design --robust`): enough to
    // see the descent, at a fifth of the cost.
    let dk = dk_iteration(&pu, 2, &robust_dk_options(3)).unwrap();
    assert_eq!(dk.steps.len(), 3);
    // mu (D per frequency) <= constant-D peak <= the K-step's norm <= its gamma for every
    // step, and each K-step's optimum is below the previous D-step's peak (the previous K is a
    // candidate), up to the grid and the bisection tolerance.
    for (j, st) in dk.steps.iter().enumerate() {
        assert!(
            st.mu_peak.0 <= st.scales.peak * (1.0 + 1e-6),
            "step {j}: {st:?}"
        );
        assert!(
            st.scales.peak <= st.gamma * (1.0 + 1e-9),
            "step {j}: {st:?}"
        );
        assert!(
            st.gamma <= st.gamma_design * (1.0 + 1e-6),
            "step {j}: {st:?}"
        );
        if j > 0 {
            let prev = dk.steps[j - 1].scales.peak;
            assert!(
                st.gamma_opt <= prev * (1.0 + 2e-4),
                "step {j}: {st:?} vs {prev}"
            );
        }
    }
    // At D = I the H-infinity design on (5-52) has gamma 2.09 (the D11 floor
    // |W_e(inf)| = 2 from u_Delta to z2) but mu 0.9961, decided at low frequency; then 0.9911
    // and 0.9864, each D-step letting the next K-step trade a little more of S for T there.
    // Where a D-step lands in its flat directions depends on rounding (see `static_scales`),
    // hence the looser tolerance after the first step.
    let mu: Vec<f64> = dk.steps.iter().map(|st| st.mu_peak.0).collect();
    assert!(
        (dk.steps[0].gamma_opt - 2.086).abs() < 0.005,
        "{:?}",
        dk.steps[0]
    );
    assert!((mu[0] - 0.9961).abs() < 2e-4, "{mu:?}");
    assert!(
        (mu[1] - 0.9911).abs() < 2e-3 && (mu[2] - 0.9864).abs() < 2e-3,
        "{mu:?}"
    );
    assert!(mu[0] > mu[1] && mu[1] > mu[2], "{mu:?}");
    assert!(
        dk.steps.iter().all(|st| st.mu_peak.1 < 0.01),
        "{:?}",
        dk.steps
    );
    assert_eq!(dk.kept, 2);
}

/// The D scales of the robust design's kept K-step (the 16th), as `coarse_design --robust`
/// found them (`design.figures.dk.iterations[15].d` of `hinf_robust.json`).
const KEPT_D: [f64; 2] = [2.810113823839921, 2.7829374052574947];

#[test]
fn the_robust_design_is_robust_on_the_inner_area_where_the_nominal_is_not() {
    let (lm, plant, params) = origin();
    let w = Weights::robust();
    let pu = uncertain_plant(&lm, &w, &w_delta()).unwrap();
    let scaled = scale_plant(&pu, &KEPT_D);
    // One DK step on the plant scaled with the kept D: the kept K-step itself.
    let opts = robust_dk_options(1);
    let dk = dk_iteration(&scaled, 2, &opts).unwrap();
    let (st, k) = (&dk.steps[0], &dk.design.controller);
    assert_eq!(k.nstates(), 52);
    // mu of (5-52) with W_Delta (5-45): 0.9663 (the thesis's dksyn: 0.9927); the D-step finds
    // no scales much better than those it was designed with.
    assert!((st.mu_peak.0 - 0.9663).abs() < 2e-4, "{st:?}");
    assert!((st.gamma - 0.9663).abs() < 2e-4, "{st:?}");
    assert!(st.scales.d.iter().all(|d| (d - 1.0).abs() < 0.05), "{st:?}");

    // Nominal loop: stable, NP with W_e (5-67) (||W_e S W_r|| = 0.227), ||N22|| = 0.246 (the
    // thesis: 0.2216), |S| = 0.054 at low frequency (0.036 for the nominal design) and S
    // crossing 0.707 near 6.5 rad/s (3.7).
    let g = plant_model(&lm);
    let nom = nominal(&g, k, &w).unwrap();
    assert!(nom.abscissa < 0.0, "{nom:?}");
    assert!((nom.np - 0.227).abs() < 0.003, "{nom:?}");
    assert!((nom.s_low - 0.054).abs() < 0.002, "{nom:?}");
    assert!((nom.bandwidth - 6.46).abs() < 0.15, "{nom:?}");
    let n22 = hinf_norm(
        &lft_lower(&generalized_plant(&lm, &w).unwrap(), k).unwrap(),
        1e-6,
    )
    .unwrap()
    .upper;
    assert!((n22 - 0.2464).abs() < 0.003, "{n22}");

    // Against the nominal design on the inner area's own uncertainty bound: RS 0.916 against
    // 0.933 (both at low frequency, where the robust loop tracks a little less), and RP, which
    // fails for the nominal design (1.29), holds (0.983).
    let nominal_k = hinfsyn(
        &generalized_plant(&lm, &Weights::spec()).unwrap(),
        &HinfOptions::default(),
    )
    .unwrap()
    .controller;
    let freqs: Vec<f64> = (0..=300)
        .map(|i| 10f64.powf(-2.0 + 5.0 * i as f64 / 300.0))
        .collect();
    let bound = uncertainty_bound(&g, &inner_plants(&plant, &params), &freqs).unwrap();
    let (s, t) = loop_maps(&g, k);
    let (_, tn) = loop_maps(&g, &nominal_k);
    let rs = robust_stability(&t, &bound, &freqs).unwrap();
    let rs_nominal = robust_stability(&tn, &bound, &freqs).unwrap();
    assert!((rs.0 - 0.916).abs() < 0.003, "{rs:?}");
    assert!((rs_nominal.0 - 0.933).abs() < 0.003, "{rs_nominal:?}");
    assert!(rs.0 < rs_nominal.0 - 0.01, "{rs:?} vs {rs_nominal:?}");
    let rp = rp_peak(&robust_performance(&s, &t, &bound, &w, &freqs).unwrap()).unwrap();
    assert!(rp.rp < 1.0 && (rp.rp - 0.983).abs() < 0.003, "{rp:?}");

    // Balanced truncation to 12 states (the shipped order) keeps mu and the discrete loop.
    let red = balanced_truncation(k, 12).unwrap().sys;
    let mu_red = closed_loop_responses(&scaled, &red, &opts.freqs)
        .unwrap()
        .iter()
        .map(|m| mu_rp(m, 2).unwrap())
        .fold(0.0, f64::max);
    assert!((mu_red - st.mu_peak.0).abs() < 1e-4, "{mu_red} vs {st:?}");
    let kd = tustin(&red, 0.005).unwrap();
    let rho = loop_spectral_radius(&zoh(&g, 0.005).unwrap(), &kd).unwrap();
    assert!(rho < 1.0, "discrete loop {rho}");
    // And the nonlinear plant at a corner of the site, outside the proven area.
    let setup = RunSetup {
        ts: 0.005,
        offset: [0.01, 0.01],
        duration: 4.0,
        internal_step: params.internal_step,
    };
    let run = nonlinear_run(&plant, params.tau_pre, &kd, [4.5, -3.0], &setup).unwrap();
    assert!(
        run.converging && run.late_error < 0.05 * run.initial_error,
        "{run:?}"
    );
}
