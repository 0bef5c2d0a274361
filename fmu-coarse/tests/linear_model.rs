//! The linear model (SPEC 5.1): stable at the origin, the frequency response of Fig. 5-5/5-8,
//! agreement with the nonlinear plant for a small torque step, and the 1 m grid.

use fmu_coarse::dynamics::{evaluate, Inputs, N};
use fmu_coarse::integrate::advance;
use fmu_coarse::linearize::{linearize, LinearModel};
use fmu_coarse::params::Params;
use fmu_coarse::setup::damped_plant;
use nalgebra::{DVector, SMatrix, SVector};
use printer_physics::integrate::rk4;
use std::convert::Infallible;

fn origin(params: &Params) -> LinearModel {
    let plant = damped_plant(params).unwrap();
    linearize(&plant, 0.0, 0.0, params.tau_pre).unwrap()
}

#[test]
fn dimensions_are_those_of_spec_2_6() {
    let lm = origin(&Params::default());
    assert_eq!((lm.a.nrows(), lm.a.ncols()), (20, 20));
    assert_eq!((lm.b.nrows(), lm.b.ncols()), (20, 4));
    assert_eq!((lm.b_d.nrows(), lm.b_d.ncols()), (20, 2));
    assert_eq!((lm.c.nrows(), lm.c.ncols()), (2, 20));
    let p = Params {
        deflection_enabled: true,
        ..Params::default()
    };
    assert_eq!(origin(&p).a.nrows(), 28);
}

#[test]
fn stable_at_the_origin_with_the_poles_of_spec_5() {
    let lm = origin(&Params::default());
    let poles = lm.poles();
    let slowest = poles.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
    assert!(slowest < -0.2, "rightmost pole {slowest}");
    // SPEC 5 findings (independent model): real poles near 0.26, 1.4, 15, 26 rad/s.
    for target in [0.26, 1.4, 15.0, 26.0] {
        let near = poles
            .iter()
            .any(|z| z.im.abs() < 1e-9 && (-z.re - target).abs() < 0.1 * target);
        assert!(near, "no real pole near -{target}: {poles:?}");
    }
    // Rotations about X, Y, Z and the crane's axial mode near 25, 37, 75, 123 rad/s, damped
    // 1 % of critical; the drum modes between 150 and 250 rad/s.
    for target in [25.0, 37.0, 75.0, 123.0] {
        let z = poles
            .iter()
            .find(|z| (z.norm() - target).abs() < 0.05 * target)
            .expect("mode");
        let zeta = -z.re / z.norm();
        assert!(
            (zeta - 0.01).abs() < 0.002,
            "damping {zeta} at {target} rad/s"
        );
    }
    let drums = poles
        .iter()
        .filter(|z| z.norm() > 150.0 && z.norm() < 250.0)
        .count();
    assert_eq!(drums, 8, "{poles:?}");
}

#[test]
fn without_structural_damping_the_rotations_are_undamped() {
    let p = Params {
        structural_damping: 0.0,
        ..Params::default()
    };
    let lm = origin(&p);
    let rightmost = lm
        .poles()
        .iter()
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(rightmost.abs() < 1e-6, "rightmost pole {rightmost}");
}

#[test]
fn frequency_response_is_flat_at_low_frequency_and_resonates_between_100_and_1000() {
    let lm = origin(&Params::default());
    // Flat below the first pole (0.26 rad/s): the drums' friction limits how fast the unit
    // moves under constant torques (see the README on "flat to about 10 rad/s").
    let g0 = lm.gain(1e-3);
    assert!(
        (lm.gain(0.05) / g0 - 1.0).abs() < 0.05,
        "{} vs {g0}",
        lm.gain(0.05)
    );
    // DC gain: the geometric stiffness of four 20 kN cables in x, 4 t u_y^2 / l = 3.5 kN/m,
    // against a differential torque pair: about 4.7e-3 m per N m on the largest direction.
    assert!((g0 - 4.7e-3).abs() < 0.3e-3, "{g0}");
    // Resonances: local maxima of the gain between 100 and 1000 rad/s.
    let w: Vec<f64> = (0..400)
        .map(|k| 10f64.powf(1.0 + 3.0 * k as f64 / 399.0))
        .collect();
    let g: Vec<f64> = w.iter().map(|&x| lm.gain(x)).collect();
    let peaks: Vec<f64> = (1..w.len() - 1)
        .filter(|&k| g[k] > g[k - 1] && g[k] > g[k + 1])
        .map(|k| w[k])
        .collect();
    println!("DC gain {g0:e} m/(N m), resonance peaks at {peaks:?} rad/s");
    assert!(
        !peaks.is_empty() && peaks.iter().all(|&x| x > 100.0 && x < 1000.0),
        "peaks at {peaks:?}"
    );
    // Roll-off between: 1/omega then 1/omega^2.
    assert!(lm.gain(10.0) < 0.05 * g0);
}

#[test]
fn linear_and_nonlinear_agree_for_a_small_torque_step() {
    let params = Params::default();
    let lm = origin(&params);
    let eq = lm.equilibrium.clone();
    // A 1 % step on drums 3 and 4 (the +x side), held for 1 s.
    let mut tau = eq.tau;
    tau[2] += 20.0;
    tau[3] += 20.0;
    let du = DVector::from_vec((0..4).map(|i| tau[i] - eq.tau[i]).collect());
    let dt = 5e-4;
    let mut x = eq.state;
    // The same RK4 on dz/dt = A z + B du, over the 20 states of the plant without deflection.
    assert_eq!(lm.n(), 20);
    let a = SMatrix::<f64, 20, 20>::from_column_slice(lm.a.as_slice());
    let bu = SVector::<f64, 20>::from_column_slice((&lm.b * &du).as_slice());
    let mut linear = |_t: f64, z: &SVector<f64, 20>| Ok::<_, Infallible>(a * z + bu);
    let mut z = SVector::<f64, 20>::zeros();
    let (mut worst, mut largest): (f64, f64) = (0.0, 0.0);
    for k in 0..2000 {
        let t = k as f64 * dt;
        x = advance(&lm.plant, &x, tau, &mut |_| [0.0; 2], t, dt, dt).state;
        let Ok(next) = rk4(&mut linear, t, &z, dt);
        z = next;
        for j in 0..2 {
            worst = worst.max((x[j] - eq.state[j] - z[j]).abs());
            largest = largest.max(z[j].abs());
        }
    }
    assert!(largest > 1e-4, "the step should move the unit: {largest}");
    println!("linear vs nonlinear: {worst:e} m of {largest:e} m");
    assert!(
        worst < 0.01 * largest,
        "linear and nonlinear differ by {worst:e} of {largest:e}"
    );
}

#[test]
fn every_point_of_the_1_m_grid_has_a_stable_linear_model() {
    // SPEC 5: 70 points over 9 m x 6 m, each at its own pre-tension equilibrium.
    let plant = damped_plant(&Params::default()).unwrap();
    let (mut count, mut most_tension, mut fastest): (usize, f64, f64) = (0, 0.0, 0.0);
    for i in 0..10 {
        for j in 0..7 {
            let (x, y) = (-4.5 + i as f64, -3.0 + j as f64);
            let lm = linearize(&plant, x, y, 2000.0).unwrap_or_else(|e| panic!("({x}, {y}): {e}"));
            let poles = lm.poles();
            let rightmost = poles.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
            assert!(rightmost < 0.0, "({x}, {y}): pole at {rightmost}");
            // The equilibrium holds: zero rates with the equilibrium torques.
            let r = evaluate(
                &lm.plant,
                &lm.equilibrium.state,
                &Inputs {
                    tau: lm.equilibrium.tau,
                    wind: [0.0; 2],
                },
            )
            .rate;
            assert!((0..N).all(|k| r[k].abs() < 1e-6), "({x}, {y}) not at rest");
            most_tension =
                most_tension.max(lm.equilibrium.tension.iter().cloned().fold(0.0, f64::max));
            fastest = fastest.max(poles.iter().map(|z| z.norm()).fold(0.0, f64::max));
            count += 1;
        }
    }
    assert_eq!(count, 70);
    println!("grid: largest tension {most_tension:.0} N, fastest pole {fastest:.0} rad/s");
    // SPEC 5: up to about 100 kN near y = +-3 m.
    assert!(
        most_tension > 80e3 && most_tension < 130e3,
        "{most_tension}"
    );
    // RK4 at the default 0.5 ms stays far inside its stability limit (|lambda| h < 2.8).
    assert!(
        fastest * Params::default().internal_step < 1.0,
        "fastest pole {fastest} rad/s"
    );
}
