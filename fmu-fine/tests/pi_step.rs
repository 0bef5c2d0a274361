//! The plant under the thesis's task-space PI (7-2) with the gains (8-1), u = L (K_P e + K_I
//! int e), L the transpose of the leg force map, sampled at the 5 ms communication step.
//!
//! Finding: with (8-1) as printed the loop is not asymptotically stable. The plate's swing (a
//! coupled tilt/translation mode near 4.1 rad/s, slow because I_B = 1 kg m^2 is turned by
//! 0.12 m lever arms) is lightly damped by the legs, and the tilt integral gains of 1500 add
//! enough phase lag to make it grow at 0.048 1/s (doubling in 14 s); the thesis itself reports
//! that "the moving plate B is going to swing" (8-1). Proportional action alone is stable, and
//! halving the alpha/beta integral gains restores stability (slowest pair -0.019 1/s).

use fmu_fine::integrate::{advance, State};
use fmu_fine::params::Params;
use nalgebra::{Matrix6, SMatrix, SVector, Vector3, Vector6};
use printer_physics::platform::{base_points, generalized_force_map, nominal_plate_pose, BasePose};
use printer_physics::platform_dynamics::{acceleration, holding_forces, Base, Plant};

fn gains() -> (Matrix6<f64>, Matrix6<f64>) {
    let kp = Matrix6::from_diagonal(&Vector6::new(
        3500.0, 3500.0, 2500.0, 2500.0, 2500.0, 1500.0,
    ));
    let ki = Matrix6::from_diagonal(&Vector6::new(
        2500.0, 2500.0, 1500.0, 1500.0, 1500.0, 1500.0,
    ));
    (kp, ki)
}

struct Loop {
    plant: Plant,
    base: Base,
    reference: Vector6<f64>,
}

fn setup() -> Loop {
    let params = Params::default();
    let geometry = params.geometry;
    let plant = params.plant();
    let pose = BasePose::default();
    let base = Base {
        points: base_points(&geometry, &pose),
        velocities: [Vector3::zeros(); 6],
    };
    Loop {
        plant,
        base,
        reference: nominal_plate_pose(&geometry, &pose),
    }
}

/// Largest real part of the linearized continuous-time closed loop (pose, rates, integral) at
/// its equilibrium, by central differences of the closed-loop vector field.
fn slowest_mode(kp: &Matrix6<f64>, ki: &Matrix6<f64>) -> (f64, f64) {
    let l = setup();
    let map = |q: &Vector6<f64>| generalized_force_map(&l.base.points, &l.plant.b0, q).transpose();
    let hold = holding_forces(&l.plant, &l.base.points, &l.reference).unwrap();
    let z_eq = ki.try_inverse().unwrap() * map(&l.reference).try_inverse().unwrap() * hold;
    let field = |x: &SVector<f64, 18>| {
        let (q, qd, z): (Vector6<f64>, Vector6<f64>, Vector6<f64>) = (
            x.fixed_rows::<6>(0).into(),
            x.fixed_rows::<6>(6).into(),
            x.fixed_rows::<6>(12).into(),
        );
        let e = l.reference - q;
        let qdd = acceleration(&l.plant, &l.base, &q, &qd, &(map(&q) * (kp * e + ki * z))).unwrap();
        let mut out = SVector::<f64, 18>::zeros();
        out.fixed_rows_mut::<6>(0).copy_from(&qd);
        out.fixed_rows_mut::<6>(6).copy_from(&qdd);
        out.fixed_rows_mut::<6>(12).copy_from(&e);
        out
    };
    let mut x0 = SVector::<f64, 18>::zeros();
    x0.fixed_rows_mut::<6>(0).copy_from(&l.reference);
    x0.fixed_rows_mut::<6>(12).copy_from(&z_eq);
    assert!(field(&x0).amax() < 1e-12, "not an equilibrium");
    let jacobian = SMatrix::<f64, 18, 18>::from_fn(|_, _| 0.0);
    let jacobian = (0..18).fold(jacobian, |mut j, k| {
        let (mut xp, mut xm) = (x0, x0);
        xp[k] += 1e-6;
        xm[k] -= 1e-6;
        j.set_column(k, &((field(&xp) - field(&xm)) / 2e-6));
        j
    });
    let eig = jacobian.complex_eigenvalues();
    let worst = eig.iter().max_by(|a, b| a.re.total_cmp(&b.re)).unwrap();
    (worst.re, worst.im.abs())
}

#[test]
fn thesis_pi_gains_leave_a_slowly_growing_swing() {
    let (kp, ki) = gains();
    let (re, im) = slowest_mode(&kp, &ki);
    println!("(8-1): slowest closed-loop pair {re:.4} +- {im:.3}j 1/s");
    assert!((re - 0.048).abs() < 0.005 && (im - 4.14).abs() < 0.05);
    let mut halved = ki;
    halved[(3, 3)] *= 0.5;
    halved[(4, 4)] *= 0.5;
    let (re, im) = slowest_mode(&kp, &halved);
    println!("alpha/beta integral gains halved: {re:.4} +- {im:.3}j 1/s");
    assert!(re < -0.01);
}

#[test]
fn sampled_step_response_follows_in_translation_and_swings_up_as_predicted() {
    let l = setup();
    let (kp, ki) = gains();
    // Step of 20 mm in x and y and 2 degrees in zeta from rest at the nominal pose, no gravity
    // feed-forward: the integral takes up the weight, as in the thesis's loop.
    let target = l.reference + Vector6::new(0.02, 0.02, 0.0, 0.0, 0.0, 2f64.to_radians());
    let mut s = State {
        q: l.reference,
        qd: Vector6::zeros(),
    };
    let mut integral = Vector6::zeros();
    let (mut translation_late, mut swing) = (0.0f64, [0.0f64; 3]);
    for k in 0..3000 {
        let e = target - s.q;
        integral += e * 0.005;
        let f = generalized_force_map(&l.base.points, &l.plant.b0, &s.q).transpose()
            * (kp * e + ki * integral);
        s = advance(
            &l.plant,
            &l.base,
            &f,
            &s,
            0.005,
            Params::default().max_substep,
        )
        .unwrap();
        let err = target - s.q;
        if k >= 400 {
            translation_late = translation_late.max(err.fixed_rows::<2>(0).amax());
        }
        let window = k / 1000;
        swing[window] = swing[window].max(err.fixed_rows::<2>(3).amax());
    }
    let growth = swing[2] / swing[1];
    println!("x/y error after 2 s below {translation_late:.2e} m; tilt swing envelope {:.4?} rad per 5 s, growth {growth:.3}", swing);
    assert!(translation_late < 3e-3, "x/y error {translation_late}");
    // The linear analysis predicts exp(0.048 * 5 s) = 1.27 per 5 s window.
    assert!(growth > 1.05 && growth < 1.6, "swing growth {growth}");
}
