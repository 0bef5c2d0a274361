//! The equations of motion from the mass points' Jacobians against the previous derivation,
//! kept here as an independent oracle: the energies written with explicit velocities (the
//! plate's body rate from the rotation axes of Q_B, the legs' unit-vector rates
//! de/dt = (dB/dt - e (e . dB/dt)) / L), M from 21 dual evaluations of T along q', dM/dt from
//! their dual parts and dL/dq from a six-direction gradient of the Lagrangian. Both must give
//! the same M and b on random states, so the point-mass form loses nothing of the SPEC 3
//! energies.

mod common;

use common::{random_poses, Stream};
use fmu_fine::params::Params;
use nalgebra::{Const, Matrix3, Matrix6, RealField, Vector3, Vector6};
use num_dual::{Dual64, DualNum, DualSVec64};
use printer_physics::platform::generalized_force_map;
use printer_physics::platform_dynamics::{holding_forces, terms, Plant};
use printer_physics::platform_energy::Masses;
use printer_physics::rotation::{rot_x, rot_y, rot_z};

/// The number types of the oracle (it needs `RealField` for the shared rotations).
trait Real: DualNum<Primitive = f64> + RealField + Copy {}
impl<D: DualNum<Primitive = f64> + RealField + Copy> Real for D {}

fn lift<D: Real>(v: &Vector3<f64>) -> Vector3<D> {
    v.map(D::from)
}

/// Q_B (3-41) and the global axes its angles turn about: dQ_B/d angle_k = skew(w_k) Q_B.
fn rotation_axes<D: Real>(q: &Vector6<D>) -> (Matrix3<D>, [Vector3<D>; 3]) {
    let (ry, rz) = (rot_y(q[4]), rot_z(q[5]));
    let rzy = rz * ry;
    let rotation = rzy * rot_x(q[3]);
    let (zero, one) = (D::from(0.0), D::from(1.0));
    let axes = [
        rzy.column(0).into_owned(),
        rz.column(1).into_owned(),
        Vector3::new(zero, zero, one),
    ];
    (rotation, axes)
}

/// vee of the skew part of a^T b.
fn vee_of_product<D: Real>(a: &Matrix3<D>, b: &Matrix3<D>) -> Vector3<D> {
    let s = |r: usize, c: usize| a.column(r).dot(&b.column(c));
    let half = D::from(0.5);
    Vector3::new(
        (s(2, 1) - s(1, 2)) * half,
        (s(0, 2) - s(2, 0)) * half,
        (s(1, 0) - s(0, 1)) * half,
    )
}

/// T(q, q') with explicit velocities: plate translation and rotation, legs as two point masses.
fn kinetic<D: Real>(
    m: &Masses,
    a: &[Vector3<f64>; 6],
    b0: &[Vector3<f64>; 6],
    q: &Vector6<D>,
    qd: &Vector6<D>,
) -> D {
    let (rotation, axes) = rotation_axes(q);
    let p = Vector3::new(q[0], q[1], q[2]);
    let pd = Vector3::new(qd[0], qd[1], qd[2]);
    let rate_map = axes.map(|w| vee_of_product(&rotation, &(w.cross_matrix() * rotation)));
    let w = rate_map[0] * qd[3] + rate_map[1] * qd[4] + rate_map[2] * qd[5];
    let half = D::from(0.5);
    let mut t = pd.dot(&pd) * (half * m.m_b);
    for k in 0..3 {
        t += w[k] * w[k] * (half * m.i_b[k]);
    }
    for (ai, b0i) in a.iter().zip(b0) {
        let arm = rotation * lift::<D>(b0i);
        let d = p + arm - lift::<D>(ai);
        let inverse_length = d.norm().recip();
        let unit = d * inverse_length;
        let bd = pd
            + axes[0].cross(&arm) * qd[3]
            + axes[1].cross(&arm) * qd[4]
            + axes[2].cross(&arm) * qd[5];
        let ed = (bd - unit * unit.dot(&bd)) * inverse_length;
        let v2 = bd - ed * D::from(m.c_2);
        t += ed.dot(&ed) * (half * m.m_1 * m.c_1 * m.c_1) + v2.dot(&v2) * (half * m.m_2);
    }
    t
}

/// V(q): plate and leg masses at their true heights.
fn potential<D: Real>(
    m: &Masses,
    a: &[Vector3<f64>; 6],
    b0: &[Vector3<f64>; 6],
    q: &Vector6<D>,
) -> D {
    let (rotation, _) = rotation_axes(q);
    let p = Vector3::new(q[0], q[1], q[2]);
    let mut height_mass = q[2] * m.m_b;
    for (ai, b0i) in a.iter().zip(b0) {
        let b = p + rotation * lift::<D>(b0i);
        let d = b - lift::<D>(ai);
        let ez = d[2] / d.norm();
        height_mass += (D::from(ai.z) + ez * m.c_1) * m.m_1 + (b[2] - ez * m.c_2) * m.m_2;
    }
    height_mass * m.g
}

type Grad = DualSVec64<6>;

/// M and b of the previous derivation: T is a quadratic form in q', so M_ii = 2 T(e_i) and
/// M_ij = T(e_i + e_j) - T(e_i) - T(e_j), with q + eps q' giving dM/dt in the dual parts.
fn oracle_terms(
    m: &Masses,
    a: &[Vector3<f64>; 6],
    b0: &[Vector3<f64>; 6],
    q: &Vector6<f64>,
    qd: &Vector6<f64>,
) -> (Matrix6<f64>, Vector6<f64>) {
    let q_flow: Vector6<Dual64> = Vector6::from_fn(|k, _| Dual64::new(q[k], qd[k]));
    let unit = |k: usize| Vector6::from_fn(|i, _| Dual64::from(f64::from(u8::from(i == k))));
    let t = |v: &Vector6<Dual64>| kinetic(m, a, b0, &q_flow, v);
    let (mut mass, mut mass_rate) = (Matrix6::zeros(), Matrix6::zeros());
    for i in 0..6 {
        let ti = t(&unit(i));
        (mass[(i, i)], mass_rate[(i, i)]) = (2.0 * ti.re, 2.0 * ti.eps);
        for j in 0..i {
            let mixed = t(&(unit(i) + unit(j))) - ti - t(&unit(j));
            (mass[(i, j)], mass[(j, i)]) = (mixed.re, mixed.re);
            (mass_rate[(i, j)], mass_rate[(j, i)]) = (mixed.eps, mixed.eps);
        }
    }
    let q_g: Vector6<Grad> = Vector6::from_fn(|k, _| Grad::from_re(q[k]).derivative(k));
    let lagrangian = kinetic(m, a, b0, &q_g, &qd.map(Grad::from_re)) - potential(m, a, b0, &q_g);
    let dl_dq = lagrangian.eps.unwrap_generic(Const::<6>, Const::<1>);
    (mass, mass_rate * qd - dl_dq)
}

#[test]
fn rotation_axes_give_the_dual_number_derivatives_of_q_b() {
    let q = Vector6::new(0.0, 0.0, 0.0, 0.3, -0.4, 1.1);
    let (rotation, axes) = rotation_axes(&q);
    for (k, w) in axes.iter().enumerate() {
        let seeded: Vector6<Dual64> =
            Vector6::from_fn(|i, _| Dual64::new(q[i], f64::from(u8::from(i == k + 3))));
        let by_dual = rotation_axes(&seeded).0.map(|x| x.eps);
        assert!(
            (w.cross_matrix() * rotation - by_dual).norm() < 1e-15,
            "angle {k}"
        );
    }
}

#[test]
fn point_jacobians_give_the_equations_of_the_energy_derivation() {
    let params = Params::default();
    let geometry = params.geometry;
    let mut r = Stream(0x2545_f491_4f6c_dd1d);
    let (mut worst_mass, mut worst_bias, mut worst_hold) = (0.0f64, 0.0f64, 0.0f64);
    for n in 0..100 {
        // Anisotropic plates (inertias 0.5..1.5 kg m^2); every fourth state has massless legs,
        // every third no gravity (b is then the velocity terms alone).
        let legs = if n % 4 == 0 { 0.0 } else { 1.0 };
        let masses = Masses {
            i_b: Vector3::from_fn(|_, _| 1.0 + 0.5 * r.next()),
            m_1: legs * params.m_1,
            m_2: legs * params.m_2,
            g: if n % 3 == 1 { 0.0 } else { params.g },
            ..params.masses()
        };
        let plant = Plant {
            masses,
            ..params.plant()
        };
        let (_, a, q) = random_poses(&mut r, &geometry);
        let qd = Vector6::from_fn(|k, _| if k < 3 { 0.5 } else { 3.0 } * r.next());
        let ours = terms(&plant, &a, &q, &qd);
        let (mass, bias) = oracle_terms(&masses, &a, &plant.b0, &q, &qd);
        worst_mass = worst_mass.max((ours.mass - mass).amax() / mass.amax());
        worst_bias = worst_bias.max((ours.bias - bias).amax() / bias.amax());
        if masses.g > 0.0 {
            // Inverse statics from the old gradient of V and the shared force map.
            let q_g: Vector6<Grad> = Vector6::from_fn(|k, _| Grad::from_re(q[k]).derivative(k));
            let dv_dq = potential(&masses, &a, &plant.b0, &q_g)
                .eps
                .unwrap_generic(Const::<6>, Const::<1>);
            let hold = generalized_force_map(&a, &plant.b0, &q)
                .lu()
                .solve(&dv_dq)
                .unwrap();
            let ours_hold = holding_forces(&plant, &a, &q).unwrap();
            worst_hold = worst_hold.max((ours_hold - hold).amax() / hold.amax());
        }
    }
    println!("point Jacobians against the energy derivation: M {worst_mass:.1e}, b {worst_bias:.1e}, holding forces {worst_hold:.1e} (relative)");
    assert!(worst_mass < 1e-12 && worst_bias < 1e-12 && worst_hold < 1e-12);
}
