//! The coarse stage's design (SPEC section 5) on fmu-coarse's linearization: the nominal gamma,
//! sensitivity and bandwidth SPEC 5 reports from an independent trial, the uncertainty bound
//! over the site, RS on the inner area, RP (which fails there at low frequency), the discrete
//! loop, and the nonlinear plant in closed loop at the origin and the four corners.

use fmu_coarse::linearize::linearize;
use fmu_coarse::params::Params;
use fmu_coarse::setup::damped_plant;
use robust_design::coarse::{
    generalized_plant, loop_maps, nominal, plant_model, robust_performance, robust_stability,
    rp_peak, uncertainty_bound, Weights,
};
use robust_design::coarse_sim::{nonlinear_run, RunSetup, CHECK_POSES};
use robust_design::discretize::tustin;
use robust_design::hinf::{hinfsyn, HinfOptions};
use robust_design::linalg::eigenvalues;
use robust_design::norm::hinf_norm;
use robust_design::reduce::balanced_truncation;
use robust_design::ss::lft_lower;

#[test]
fn nominal_design_reproduces_spec_5_and_holds_on_the_nonlinear_plant() {
    let params = Params::default();
    let plant = damped_plant(&params).unwrap();
    let lm = linearize(&plant, 0.0, 0.0, params.tau_pre).unwrap();
    let w = Weights::spec();
    let p = generalized_plant(&lm, &w).unwrap();
    let d = hinfsyn(&p, &HinfOptions::default()).unwrap();
    // SPEC 5 (python-control + slycot on an independent linearization): gamma = 0.355;
    // |S| peaks near 1.05 at 33 rad/s, crosses 0.707 near 3.7 rad/s, 0.036 at low frequency.
    assert!(
        (d.gamma_opt - 0.355).abs() < 0.01 * 0.355,
        "{}",
        d.gamma_opt
    );
    assert!((d.gamma / d.gamma_opt - 1.01).abs() < 1e-9);
    assert!(d.checks.closed_loop_norm <= d.gamma * (1.0 + 1e-6));
    let g = plant_model(&lm);
    let nom = nominal(&g, &d.controller, &w).unwrap();
    assert!(nom.abscissa < 0.0);
    assert!(nom.np < 1.0, "NP: ||We S Wr|| = {}", nom.np);
    assert!((nom.s_peak.0 - 1.05).abs() < 0.03, "{:?}", nom.s_peak);
    assert!((nom.s_peak.1 - 33.0).abs() < 3.0, "{:?}", nom.s_peak);
    assert!((nom.bandwidth - 3.7).abs() < 0.2, "{}", nom.bandwidth);
    assert!((nom.s_low - 0.036).abs() < 0.002, "{}", nom.s_low);
    // At 1.01 gamma_opt the fastest controller pole is the W_d copy at 2000 rad/s (SPEC 5),
    // not the near-infinite pole of the optimum; Tustin keeps it stable.
    let fastest = eigenvalues(&d.controller.a)
        .unwrap()
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max);
    assert!(fastest < 2100.0, "fastest controller pole {fastest}");
    // Balanced truncation to 12 states keeps the design (Hankel singular values fall from 456
    // to 0.26 after the 12th): closed-loop norm within 0.1 % of the full controller's.
    let red = balanced_truncation(&d.controller, 12).unwrap();
    let cl = lft_lower(&p, &red.sys).unwrap();
    let n12 = hinf_norm(&cl, 1e-6).unwrap().upper;
    assert!(
        n12 <= d.checks.closed_loop_norm * 1.001,
        "{n12} vs {}",
        d.checks.closed_loop_norm
    );
    let kd = tustin(&d.controller, 0.005).unwrap();
    let setup = RunSetup {
        ts: 0.005,
        offset: [0.01, 0.01],
        duration: 4.0,
        internal_step: params.internal_step,
    };
    for pose in CHECK_POSES {
        let r = nonlinear_run(&plant, params.tau_pre, &kd, pose, &setup).unwrap();
        assert!(r.converging, "{r:?}");
        assert!(r.late_error < 0.05 * r.initial_error, "{r:?}");
    }
}

/// The 1 m grid over the 9 m x 6 m site (70 poses) and the inner area |x| <= 3.5, |y| <= 2.
fn grid() -> Vec<(f64, f64)> {
    (0..10)
        .flat_map(|ix| (0..7).map(move |iy| (-4.5 + ix as f64, -3.0 + iy as f64)))
        .collect()
}

#[test]
fn every_grid_point_has_a_pretension_equilibrium() {
    // A property of fmu-coarse / printer-physics (equilibrium solver, tension distribution),
    // checked here because the uncertainty bound of SPEC 5 is defined over all 70 poses.
    let params = Params::default();
    let plant = damped_plant(&params).unwrap();
    let failed: Vec<String> = grid()
        .into_iter()
        .filter_map(|(x, y)| {
            linearize(&plant, x, y, params.tau_pre)
                .err()
                .map(|e| format!("({x}, {y}): {e}"))
        })
        .collect();
    assert!(
        failed.is_empty(),
        "no equilibrium at {} of 70 poses: {failed:#?}",
        failed.len()
    );
}

#[test]
fn uncertainty_over_the_site_and_robust_stability_on_the_inner_area() {
    let params = Params::default();
    let plant = damped_plant(&params).unwrap();
    let lm0 = linearize(&plant, 0.0, 0.0, params.tau_pre).unwrap();
    let g = plant_model(&lm0);
    let mut full = Vec::new();
    let mut inner = Vec::new();
    // Poses without an equilibrium are the subject of the test above; the bound uses the rest.
    for (x, y) in grid() {
        if let Ok(lm) = linearize(&plant, x, y, params.tau_pre) {
            let gm = plant_model(&lm);
            if x.abs() <= 3.5 && y.abs() <= 2.0 {
                inner.push(gm.clone());
            }
            full.push(gm);
        }
    }
    assert!(
        full.len() >= 60 && inner.len() >= 30,
        "{} / {}",
        full.len(),
        inner.len()
    );
    // SPEC 5: about 1.32 at low frequency, 0.88 at 1 rad/s over the full grid; 0.97 inner.
    let lf = uncertainty_bound(&g, &full, &[1e-3, 1.0]).unwrap();
    let li = uncertainty_bound(&g, &inner, &[1e-3]).unwrap();
    assert!((lf[0] - 1.32).abs() < 0.02, "{lf:?}");
    assert!((lf[1] - 0.88).abs() < 0.02, "{lf:?}");
    assert!((li[0] - 0.97).abs() < 0.02, "{li:?}");
    // RS: the nominal controller against the inner-area bound itself (mu < 1), and not against
    // the full-site bound (its low-frequency value > 1 makes mu > 1 for a tracking loop).
    let p = generalized_plant(&lm0, &Weights::spec()).unwrap();
    let d = hinfsyn(&p, &HinfOptions::default()).unwrap();
    let (_, t) = loop_maps(&g, &d.controller);
    let freqs: Vec<f64> = (0..=300)
        .map(|i| 10f64.powf(-2.0 + 5.0 * i as f64 / 300.0))
        .collect();
    let bi = uncertainty_bound(&g, &inner, &freqs).unwrap();
    let bf = uncertainty_bound(&g, &full, &freqs).unwrap();
    let rs_inner = robust_stability(&t, &bi, &freqs).unwrap();
    let rs_full = robust_stability(&t, &bf, &freqs).unwrap();
    assert!(rs_inner.0 < 1.0, "{rs_inner:?}");
    assert!(rs_full.0 > 1.2, "{rs_full:?}");
    // RP fails even on the inner area: at low frequency l T is about 0.93 and W_e S W_r about
    // 0.36, and N is nearly rank one there, so mu is about their sum, 1.29; over the site 1.63.
    let (s, _) = loop_maps(&g, &d.controller);
    let rp_inner = robust_performance(&s, &t, &bi, &Weights::spec(), &freqs).unwrap();
    let rp_full = robust_performance(&s, &t, &bf, &Weights::spec(), &freqs).unwrap();
    for p in rp_inner.iter().chain(&rp_full) {
        // mu of the whole N is at least that of its (1,1) block (SP section 8.10).
        assert!(p.rp >= p.rs * (1.0 - 1e-9), "{p:?}");
    }
    let (pi, pf) = (rp_peak(&rp_inner).unwrap(), rp_peak(&rp_full).unwrap());
    assert!(
        (pi.rp - 1.29).abs() < 0.01 && pi.frequency == 0.01,
        "{pi:?}"
    );
    assert!(
        (pf.rp - 1.63).abs() < 0.01 && pf.frequency == 0.01,
        "{pf:?}"
    );
    // Above about 0.9 rad/s RP holds on the inner area.
    assert!(rp_inner.iter().all(|p| p.frequency < 0.92 || p.rp < 1.0));
}
