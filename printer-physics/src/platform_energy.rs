//! The mechanical model of the platform: its mass points and their energies, (3-51)-(3-61) as
//! SPEC 3 corrects them.
//!
//! The whole model is [`Points::new`] (where each mass sits, as a function of q) and the
//! weights of [`Points::weighted`]: T = 1/2 sum_k w_k |dr_k/dt|^2 and V = g sum_k m_k z_k.
//! [`crate::platform_dynamics`] obtains the mass matrix, the Coriolis/centripetal and the gravity terms
//! from these position functions by automatic differentiation, and [`kinetic`] and
//! [`potential`] evaluate the energies from the same functions, so a change here changes the
//! equations of motion and the energies together. Everything is generic over the number type
//! for that reason. The base points A_i are constants of one evaluation (remark in 3-4-2), so
//! the leg masses move with the plate only.
//!
//! The points and their weights:
//! - the plate's centre p_B with m_B: translation (3-51);
//! - the plate's axes Q_B e_x, Q_B e_y, Q_B e_z with s_k = tr(I_B)/2 - I_k: rotation (3-54)
//!   with the body rate from Q_B, w_b = vee(Q_B^T dQ_B/dt) (SPEC 3, replacing (3-52),
//!   (3-53), (3-55)). Since dQ_B/dt e_k = Q_B (w_b x e_k), |dQ_B/dt e_k|^2 = |w_b|^2 - w_k^2,
//!   and sum_k s_k = tr(I_B)/2, the axes' term sum_k s_k |dQ_B/dt e_k|^2 / 2 is exactly
//!   w_b^T I_B w_b / 2 (the "non-standard moment of inertia" tr(I)/2 1 - I of Lie-group
//!   mechanics). The s_k are weights, not masses: one is negative when the inertias violate the
//!   triangle inequality, and the identity still holds. They carry no weight in V;
//! - for each leg, m_1 at A_i + c_1 e_i and m_2 at B_i - c_2 e_i on the leg line, with
//!   e_i = (B_i - A_i) / L_i (SPEC 3, replacing (3-56)-(3-61)), at their true heights in V.

use nalgebra::{Vector3, Vector6};
use num_dual::{Dual, DualNum};

/// Inertial data of the plate and the legs ([`crate::nominal::FineDesign::masses`] builds it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Masses {
    /// Plate mass m_B, kg.
    pub m_b: f64,
    /// Plate principal inertias about X_B, Y_B, Z_B, kg m^2.
    pub i_b: Vector3<f64>,
    /// Mass of a leg's fixed part m_1, kg, a point at `c_1` from A_i on the leg line.
    pub m_1: f64,
    /// Mass of a leg's moving part m_2, kg, a point at `c_2` from B_i on the leg line.
    pub m_2: f64,
    /// l_1 / 2, m.
    pub c_1: f64,
    /// l_2 / 2, m.
    pub c_2: f64,
    /// Gravity, m/s^2, along -Z.
    pub g: f64,
}

impl Masses {
    /// Weights s_k = tr(I_B)/2 - I_k of the plate's axes, which turn the rotational energy
    /// w_b^T I_B w_b / 2 into point form (see the module docs).
    pub fn axis_weights(&self) -> Vector3<f64> {
        let half_trace = 0.5 * self.i_b.sum();
        self.i_b.map(|i| half_trace - i)
    }
}

/// A number type the model can be evaluated in: f64 or any num-dual type, nested ones
/// included (which is why this asks for no more than arithmetic, sin_cos and sqrt).
pub trait Scalar: DualNum<Primitive = f64> + nalgebra::Scalar + Copy {}
impl<D: DualNum<Primitive = f64> + nalgebra::Scalar + Copy> Scalar for D {}

#[inline]
fn lift<D: Scalar>(v: &Vector3<f64>) -> Vector3<D> {
    v.map(D::from)
}

#[inline]
fn scaled<D: Scalar>(v: &Vector3<D>, c: f64) -> Vector3<D> {
    v.map(|x| x * c)
}

/// The columns of Q_B = Qz(zeta) Qy(beta) Qx(alpha) (3-41): the columns of Qx turned by Qy,
/// then by Qz, which costs less than two 3x3 products in dual numbers (the model's hottest
/// part). [`crate::rotation::q_b`] forms the same matrix but needs a `RealField`,
/// which nested dual numbers are not; the unit test `plate_rotation_is_q_b` keeps the two
/// equal.
#[inline]
pub fn plate_rotation<D: Scalar>(alpha: D, beta: D, zeta: D) -> [Vector3<D>; 3] {
    let ((sa, ca), (sb, cb), (sz, cz)) = (alpha.sin_cos(), beta.sin_cos(), zeta.sin_cos());
    let (o, z) = (D::one(), D::zero());
    let turn = |v: Vector3<D>| {
        let (x, y) = (cb * v.x + sb * v.z, v.y);
        Vector3::new(cz * x - sz * y, sz * x + cz * y, cb * v.z - sb * v.x)
    };
    [
        turn(Vector3::new(o, z, z)),
        turn(Vector3::new(z, ca, sa)),
        turn(Vector3::new(z, -sa, ca)),
    ]
}

/// Where one leg's masses are, with its plate point and length.
#[derive(Clone, Copy, Debug)]
pub struct Leg<D: Scalar> {
    /// Plate point B_i = p_B + Q_B B_0i (3-43).
    pub plate: Vector3<D>,
    /// Leg length L_i = |B_i - A_i| (3-48); its gradient is column i of the leg force map.
    pub length: D,
    /// The fixed part's mass m_1, at A_i + c_1 e_i.
    pub lower: Vector3<D>,
    /// The moving part's mass m_2, at B_i - c_2 e_i.
    pub upper: Vector3<D>,
}

/// Where the platform's masses are at plate pose q.
#[derive(Clone, Copy, Debug)]
pub struct Points<D: Scalar> {
    /// Plate centre p_B.
    pub centre: Vector3<D>,
    /// Plate axes Q_B e_x, Q_B e_y, Q_B e_z (the columns of Q_B).
    pub axes: [Vector3<D>; 3],
    /// The six legs.
    pub legs: [Leg<D>; 6],
}

/// Number of weighted points of [`Points::weighted`]: centre, three axes, two per leg.
pub const POINT_COUNT: usize = 16;

impl<D: Scalar> Points<D> {
    /// The points at plate pose `q` with base points `a` (global), plate points `b0` (plate
    /// frame) and the leg mass offsets of `m`.
    #[inline]
    pub fn new(m: &Masses, a: &[Vector3<f64>; 6], b0: &[Vector3<f64>; 6], q: &Vector6<D>) -> Self {
        let centre = Vector3::new(q[0], q[1], q[2]);
        let axes = plate_rotation(q[3], q[4], q[5]);
        // Filled in place: building the array with `from_fn` moves these dual-number structs
        // (some kilobytes each in the gradient pass) around, which is slower.
        let rest = Leg {
            plate: centre,
            length: D::zero(),
            lower: centre,
            upper: centre,
        };
        let mut legs = [rest; 6];
        for (i, leg) in legs.iter_mut().enumerate() {
            let b = &b0[i];
            let plate =
                centre + scaled(&axes[0], b.x) + scaled(&axes[1], b.y) + scaled(&axes[2], b.z);
            let base = lift::<D>(&a[i]);
            let d = plate - base;
            let length = d.dot(&d).sqrt();
            let unit = d * length.recip();
            *leg = Leg {
                plate,
                length,
                lower: base + scaled(&unit, m.c_1),
                upper: plate - scaled(&unit, m.c_2),
            };
        }
        Points { centre, axes, legs }
    }

    /// The kinetic weights and the points they weigh, T = 1/2 sum w_k |dr_k/dt|^2 (3-60): m_B
    /// (3-51), the axis weights s_k (3-54), then m_1 and m_2 of each leg (SPEC 3).
    #[inline]
    pub fn weighted(&self, m: &Masses) -> [(f64, &Vector3<D>); POINT_COUNT] {
        let s = m.axis_weights();
        std::array::from_fn(|k| match k {
            0 => (m.m_b, &self.centre),
            1..=3 => (s[k - 1], &self.axes[k - 1]),
            _ if k % 2 == 0 => (m.m_1, &self.legs[(k - 4) / 2].lower),
            _ => (m.m_2, &self.legs[(k - 4) / 2].upper),
        })
    }

    /// Potential energy V (3-61 as SPEC 3 corrects it): plate and leg masses at their true
    /// heights.
    pub fn potential(&self, m: &Masses) -> D {
        let legs = self.legs.iter().fold(D::zero(), |sum, leg| {
            sum + leg.lower.z * m.m_1 + leg.upper.z * m.m_2
        });
        (self.centre.z * m.m_b + legs) * m.g
    }
}

/// Kinetic energy T(q, qd) (3-60) = 1/2 sum w_k |dr_k/dt|^2 over [`Points::weighted`], with
/// the velocities dr_k/dt = (dr_k/dq) qd as the dual parts of the points at q + eps qd.
pub fn kinetic<D: Scalar>(
    m: &Masses,
    a: &[Vector3<f64>; 6],
    b0: &[Vector3<f64>; 6],
    q: &Vector6<D>,
    qd: &Vector6<D>,
) -> D {
    let flow: Vector6<Dual<D>> = Vector6::from_fn(|k, _| Dual::new(q[k], qd[k]));
    Points::new(m, a, b0, &flow)
        .weighted(m)
        .iter()
        .fold(D::zero(), |t, (w, r)| {
            let v = r.map(|x| x.eps);
            t + v.dot(&v) * (0.5 * w)
        })
}

/// Potential energy V(q), see [`Points::potential`].
pub fn potential<D: Scalar>(
    m: &Masses,
    a: &[Vector3<f64>; 6],
    b0: &[Vector3<f64>; 6],
    q: &Vector6<D>,
) -> D {
    Points::new(m, a, b0, q).potential(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::platform::{base_points, legs, nominal_plate_pose, BasePose, Geometry};
    use crate::rotation::q_b;
    use nalgebra::Matrix3;
    use num_dual::Dual64;

    fn masses(m_1: f64, m_2: f64, i_b: Vector3<f64>) -> Masses {
        Masses {
            m_b: 4.0,
            i_b,
            m_1,
            m_2,
            c_1: 0.15,
            c_2: 0.15,
            g: 9.81,
        }
    }

    #[test]
    fn plate_rotation_is_q_b() {
        for (a, b, z) in [(0.3, -0.4, 1.1), (-2.0, 0.7, -0.2), (0.0, 0.0, 0.0)] {
            let columns = plate_rotation(a, b, z);
            assert!((Matrix3::from_columns(&columns) - q_b(a, b, z)).amax() < 1e-16);
        }
    }

    #[test]
    fn points_agree_with_the_shared_inverse_kinematics() {
        let geometry = Geometry::default();
        let pose = BasePose {
            phi: 0.03,
            psi: 0.4,
            ..BasePose::default()
        };
        let (a, b0) = (base_points(&geometry, &pose), geometry.plate_points_local());
        let q =
            nominal_plate_pose(&geometry, &pose) + Vector6::new(0.05, -0.02, 0.03, 0.1, -0.15, 0.2);
        let m = masses(0.7, 0.3, Vector3::new(1.0, 1.0, 1.0));
        let points = Points::new(&m, &a, &b0, &q);
        let shared = legs(&a, &b0, &q);
        for (i, leg) in points.legs.iter().enumerate() {
            assert!((leg.length - shared.lengths[i]).abs() < 1e-15);
            // m_1 at c_1 from A_i and m_2 at c_2 from B_i, both on the leg line.
            assert!((leg.lower - (a[i] - shared.units[i] * m.c_1)).norm() < 1e-15);
            assert!((leg.upper - (leg.plate + shared.units[i] * m.c_2)).norm() < 1e-15);
        }
    }

    #[test]
    fn the_axes_carry_the_rigid_body_rotational_energy() {
        // Massless legs, a resting centre and an anisotropic plate: T = w_b^T I_B w_b / 2 with
        // w_b = vee(Q_B^T dQ_B/dt), dQ_B/dt by dual numbers through the shared Q_B.
        let i_b = Vector3::new(0.8, 1.1, 1.5);
        let m = masses(0.0, 0.0, i_b);
        let geometry = Geometry::default();
        let (a, b0) = (
            base_points(&geometry, &BasePose::default()),
            geometry.plate_points_local(),
        );
        let q = Vector6::new(0.1, 0.2, -0.9, 0.3, -0.4, 1.1);
        let qd = Vector6::new(0.0, 0.0, 0.0, 1.5, -2.0, 0.7);
        let angles = |k: usize| Dual64::new(q[k], qd[k]);
        let rotation = q_b(angles(3), angles(4), angles(5));
        let (r, rd) = (rotation.map(|x| x.re), rotation.map(|x| x.eps));
        let skew = r.transpose() * rd;
        let w = Vector3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]);
        let expected = 0.5 * w.dot(&i_b.component_mul(&w));
        let t = kinetic(&m, &a, &b0, &q, &qd);
        assert!((t - expected).abs() < 1e-14 * expected, "{t} {expected}");
    }

    #[test]
    fn a_pure_spin_has_the_rigid_body_energy() {
        // Legs massless: spinning about the body Z axis at 2 rad/s gives I_z w^2 / 2 = 2 J.
        let geometry = Geometry::default();
        let pose = BasePose::default();
        let m = Masses {
            m_b: 4.0,
            i_b: Vector3::new(1.0, 1.0, 1.0),
            m_1: 0.0,
            m_2: 0.0,
            c_1: 0.15,
            c_2: 0.15,
            g: 9.81,
        };
        let q = nominal_plate_pose(&geometry, &pose);
        let qd = Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 2.0);
        let t = kinetic(
            &m,
            &base_points(&geometry, &pose),
            &geometry.plate_points_local(),
            &q,
            &qd,
        );
        assert!((t - 2.0).abs() < 1e-14);
    }
}
