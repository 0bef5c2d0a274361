//! The equations of motion from automatic differentiation against Newton-Euler, for a plate
//! with massless legs: p'' = sum(f_i e_i) / m_B - g e_z and
//! I w_b' + w_b x I w_b = Q_B^T sum(r_i x f_i e_i). This checks the Coriolis, centripetal
//! and gyroscopic terms, which energy conservation alone cannot single out.

use fmu_fine::params::Params;
use nalgebra::{Matrix3, Vector3, Vector6};
use printer_physics::platform::{
    angular_rate_map, base_points, nominal_plate_pose, wrench_map, BasePose,
};
use printer_physics::platform_dynamics::{acceleration, Base, Plant};
use printer_physics::platform_energy::Masses;
use printer_physics::rotation::q_b;

/// Body angular velocity from the Euler-angle rates, Q_B^T E(q) [alpha' beta' zeta']^T.
fn body_rate(q: &Vector6<f64>, qd: &Vector6<f64>) -> Vector3<f64> {
    q_b(q[3], q[4], q[5]).transpose() * angular_rate_map(q) * qd.fixed_rows::<3>(3)
}

#[test]
fn massless_legs_follow_newton_euler() {
    let params = Params::default();
    let geometry = params.geometry;
    let inertia = Vector3::new(0.8, 1.1, 1.5);
    let masses = Masses {
        m_1: 0.0,
        m_2: 0.0,
        i_b: inertia,
        ..params.masses()
    };
    let plant = Plant {
        masses,
        f_p: 0.0,
        ..params.plant()
    };
    let pose = BasePose::default();
    let a = base_points(&geometry, &pose);
    let base = Base {
        points: a,
        velocities: [Vector3::zeros(); 6],
    };
    let q =
        nominal_plate_pose(&geometry, &pose) + Vector6::new(0.03, -0.05, 0.02, 0.15, -0.12, 0.3);
    let qd = Vector6::new(0.2, -0.1, 0.3, 1.5, -2.0, 2.5);
    let f = Vector6::new(30.0, -10.0, 25.0, 5.0, -20.0, 40.0);
    let qdd = acceleration(&plant, &base, &q, &qd, &f).unwrap();

    let wrench = wrench_map(&a, &plant.b0, &q) * f;
    let linear = wrench.fixed_rows::<3>(0) / masses.m_b - Vector3::new(0.0, 0.0, masses.g);
    let rotation = q_b(q[3], q[4], q[5]);
    let i_b = Matrix3::from_diagonal(&inertia);
    let w = body_rate(&q, &qd);
    let moment = rotation.transpose() * wrench.fixed_rows::<3>(3);
    let w_dot_expected = i_b.try_inverse().unwrap() * (moment - w.cross(&(i_b * w)));
    // w_b' of the AD accelerations, by a central difference along the trajectory.
    let h = 1e-5;
    let ahead = body_rate(&(q + qd * h + qdd * (0.5 * h * h)), &(qd + qdd * h));
    let behind = body_rate(&(q - qd * h + qdd * (0.5 * h * h)), &(qd - qdd * h));
    let w_dot = (ahead - behind) / (2.0 * h);
    let linear_error = (qdd.fixed_rows::<3>(0) - linear).amax();
    let angular_error = (w_dot - w_dot_expected).amax() / w_dot_expected.amax();
    println!("linear error {linear_error:.1e} m/s2, angular error {angular_error:.1e} relative");
    assert!(linear_error < 1e-12);
    assert!(angular_error < 1e-7);
}
