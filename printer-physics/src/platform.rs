//! Stewart-Gough platform geometry and kinematics shared by the fine plant and the controller.
//!
//! The fine plant integrates the plate's motion; the controller's task-space PI maps its error
//! onto the six legs. Both must agree on where the legs sit and how a leg force acts on the
//! plate, so attachment points (3-42)-(3-47), inverse kinematics (3-48)-(3-50) and the force maps
//! (3-63) live here once. Coordinates: `q = [x_B y_B z_B alpha beta zeta]` of plate B's centre in
//! the global frame with Q_B = Qz(zeta) Qy(beta) Qx(alpha) (3-41); the base points A_i are given
//! in the global frame (they follow the coarse stage's pose and are constants of one evaluation,
//! remark in 3-4-2). Forward kinematics is in [`crate::platform_fk`].

use nalgebra::{Matrix3, Matrix6, RealField, Vector3, Vector6};
use serde::{Deserialize, Serialize};

use crate::rotation::{q_a, q_b, rot_y, rot_z};

/// Dimensions of the platform (SPEC 3; thesis Tables 4-5, 4-6 and (7-3)), in m and rad.
///
/// Serializable because the fine plant's parameters hold one and travel in its FMU state.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Geometry {
    /// Base-plate radius r_A (the printing unit's radius), 0.4 m.
    pub r_a: f64,
    /// Angle between the two base points of a pair, sigma_A = pi/3.
    pub sigma_a: f64,
    /// Height of the printing unit h_A, 1.5 m: the base plate sits h_A/2 under its centre of mass.
    pub h_a: f64,
    /// Moving-plate radius r_B = 0.3 r_A = 0.12 m.
    pub r_b: f64,
    /// Angle between the two plate points of a pair, sigma_B = 0.1 pi.
    pub sigma_b: f64,
    /// Plate thickness h_B (not given in the thesis; SPEC suggests 0.02 m).
    pub h_b: f64,
    /// Vertical distance between base and plate attachment points at the nominal pose, h_AB =
    /// 0.18 m: (7-3) sizes it as the vertical extent of the 45-degree leg of Fig. 7-1.
    pub h_ab: f64,
}

impl Default for Geometry {
    /// The platform as designed, [`crate::nominal::PLATFORM`].
    fn default() -> Self {
        crate::nominal::PLATFORM
    }
}

/// Six points on a circle in pairs about 0, 120 and 240 degrees: leg i = 2k+1 at
/// k 2pi/3 + sigma/2, leg i = 2k+2 at k 2pi/3 - sigma/2 ((3-44)-(3-47)), all at height `z`.
fn attachment_circle(r: f64, sigma: f64, z: f64) -> [Vector3<f64>; 6] {
    std::array::from_fn(|index| {
        let k = (index / 2) as f64;
        let side = if index % 2 == 0 { 0.5 } else { -0.5 };
        let angle = k * 2.0 * std::f64::consts::FRAC_PI_3 + side * sigma;
        Vector3::new(r * angle.cos(), r * angle.sin(), z)
    })
}

impl Geometry {
    /// Base points A_0i in the printing unit's frame, (3-44) and (3-45).
    pub fn base_points_local(&self) -> [Vector3<f64>; 6] {
        attachment_circle(self.r_a, self.sigma_a, -0.5 * self.h_a)
    }

    /// Plate points B_0i in plate B's frame, on its upper face, (3-46) and (3-47).
    pub fn plate_points_local(&self) -> [Vector3<f64>; 6] {
        attachment_circle(self.r_b, self.sigma_b, 0.5 * self.h_b)
    }

    /// Plate centre at the nominal pose, in the unit's frame: h_AB under the base plate, so the
    /// plate's upper face (where B_0i sit) is h_AB below the base points.
    pub fn nominal_plate_offset(&self) -> Vector3<f64> {
        Vector3::new(0.0, 0.0, -(0.5 * self.h_a + self.h_ab + 0.5 * self.h_b))
    }
}

/// Pose of the printing unit A: centre of mass and Q_A = Qz(psi) Qx(phi) Qy(theta) angles (3-5).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BasePose {
    /// Centre of mass [x_A, y_A, z_A] in m.
    pub position: Vector3<f64>,
    /// Roll phi_A, rad.
    pub phi: f64,
    /// Pitch theta_A, rad.
    pub theta: f64,
    /// Yaw psi_A, rad.
    pub psi: f64,
}

impl BasePose {
    /// Q_A (3-5).
    pub fn rotation(&self) -> Matrix3<f64> {
        q_a(self.phi, self.theta, self.psi)
    }
}

/// Base points in the global frame, A_i = p_A + Q_A A_0i (3-42).
pub fn base_points(geometry: &Geometry, pose: &BasePose) -> [Vector3<f64>; 6] {
    let q = pose.rotation();
    geometry
        .base_points_local()
        .map(|a0| pose.position + q * a0)
}

/// Plate points in the global frame, B_i = p_B + Q_B B_0i (3-43).
pub fn plate_points<T: RealField + Copy>(
    b0: &[Vector3<f64>; 6],
    q: &Vector6<T>,
) -> [Vector3<T>; 6] {
    let rotation = q_b(q[3], q[4], q[5]);
    let p = Vector3::new(q[0], q[1], q[2]);
    b0.map(|b| p + rotation * b.map(nalgebra::convert::<f64, T>))
}

/// Inverse kinematics of the legs: lengths (3-48) and unit vectors (3-50).
#[derive(Clone, Copy, Debug)]
pub struct Legs<T: RealField + Copy> {
    /// L_i = |A_i - B_i| (3-48).
    pub lengths: [T; 6],
    /// u_i = (A_i - B_i) / L_i (3-50), pointing from the plate to the base. A positive leg force
    /// pushes the plate along -u_i.
    pub units: [Vector3<T>; 6],
}

/// Leg lengths and unit vectors for plate pose `q` and global base points `a` ((3-48), (3-50)).
pub fn legs<T: RealField + Copy>(
    a: &[Vector3<f64>; 6],
    b0: &[Vector3<f64>; 6],
    q: &Vector6<T>,
) -> Legs<T> {
    let b = plate_points(b0, q);
    let vectors: [Vector3<T>; 6] =
        std::array::from_fn(|i| a[i].map(nalgebra::convert::<f64, T>) - b[i]);
    let lengths = vectors.map(|v| v.norm());
    let units = std::array::from_fn(|i| vectors[i] / lengths[i]);
    Legs { lengths, units }
}

/// Global angular velocity per Euler-angle rate, omega = E(q) [alpha' beta' zeta']^T, for the
/// rotation order of (3-41): alpha turns about Qz Qy e_x, beta about Qz e_y, zeta about e_z.
pub fn angular_rate_map(q: &Vector6<f64>) -> Matrix3<f64> {
    let rz = rot_z(q[5]);
    let column_alpha = rz * rot_y(q[4]) * Vector3::x();
    let column_beta = rz * Vector3::y();
    Matrix3::from_columns(&[column_alpha, column_beta, Vector3::z()])
}

/// The Cartesian wrench map L^T of (3-63): column i is the force -u_i and the moment
/// (Q_B B_0i) x (-u_i) about the plate centre of a unit push of leg i.
pub fn wrench_map(a: &[Vector3<f64>; 6], b0: &[Vector3<f64>; 6], q: &Vector6<f64>) -> Matrix6<f64> {
    let legs = legs(a, b0, q);
    let rotation = q_b(q[3], q[4], q[5]);
    let mut w = Matrix6::zeros();
    for (i, (unit, b0i)) in legs.units.iter().zip(b0).enumerate() {
        let push = -unit;
        let moment = (rotation * b0i).cross(&push);
        w.fixed_view_mut::<3, 1>(0, i).copy_from(&push);
        w.fixed_view_mut::<3, 1>(3, i).copy_from(&moment);
    }
    w
}

/// Generalized forces on q per unit leg force, by virtual work: column i is (dB_i/dq)^T e_i
/// with e_i = -u_i (SPEC 3), i.e. the gradient of L_i(q). It is (3-63) with the moment rows
/// mapped by E^T, since a moment does virtual work E^T M on the Euler-angle coordinates.
pub fn generalized_force_map(
    a: &[Vector3<f64>; 6],
    b0: &[Vector3<f64>; 6],
    q: &Vector6<f64>,
) -> Matrix6<f64> {
    let mut g = wrench_map(a, b0, q);
    let rate_map_t = angular_rate_map(q).transpose();
    for i in 0..6 {
        let moment: Vector3<f64> = g.fixed_view::<3, 1>(3, i).into_owned();
        g.fixed_view_mut::<3, 1>(3, i)
            .copy_from(&(rate_map_t * moment));
    }
    g
}

/// Euler angles [alpha, beta, zeta] of a rotation matrix in the order of (3-41), inverting
/// Q_31 = -sin(beta), Q_32 / Q_33 = tan(alpha), Q_21 / Q_11 = tan(zeta) (valid for |beta| < 90 deg).
pub fn plate_angles(rotation: &Matrix3<f64>) -> Vector3<f64> {
    let beta = (-rotation[(2, 0)]).clamp(-1.0, 1.0).asin();
    let alpha = rotation[(2, 1)].atan2(rotation[(2, 2)]);
    let zeta = rotation[(1, 0)].atan2(rotation[(0, 0)]);
    Vector3::new(alpha, beta, zeta)
}

/// The plate's nominal pose under the base: centre at p_A + Q_A (0, 0, -(h_A/2 + h_AB + h_B/2)),
/// orientation Q_B = Q_A (plates parallel).
pub fn nominal_plate_pose(geometry: &Geometry, pose: &BasePose) -> Vector6<f64> {
    let qa = pose.rotation();
    let p = pose.position + qa * geometry.nominal_plate_offset();
    let angles = plate_angles(&qa);
    Vector6::new(p.x, p.y, p.z, angles.x, angles.y, angles.z)
}

/// The plate's pose relative to its nominal pose under the base, in the base frame: position
/// offset Q_A^T (p_B - p_nominal) and the (3-41) angles of Q_A^T Q_B. This is what the
/// mechanical ranges of 7-4 (+-0.1 m, +-10 degrees) bound.
pub fn relative_pose(geometry: &Geometry, pose: &BasePose, q: &Vector6<f64>) -> Vector6<f64> {
    let qa = pose.rotation();
    let nominal = pose.position + qa * geometry.nominal_plate_offset();
    let offset = qa.transpose() * (Vector3::new(q[0], q[1], q[2]) - nominal);
    let angles = plate_angles(&(qa.transpose() * q_b(q[3], q[4], q[5])));
    Vector6::new(offset.x, offset.y, offset.z, angles.x, angles.y, angles.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::DualSVec64;

    fn tilted() -> (BasePose, Vector6<f64>) {
        let pose = BasePose {
            position: Vector3::new(0.3, -0.2, 0.1),
            phi: 0.04,
            theta: -0.03,
            psi: 0.2,
        };
        let q = nominal_plate_pose(&Geometry::default(), &pose)
            + Vector6::new(0.05, -0.03, 0.02, 0.1, -0.12, 0.08);
        (pose, q)
    }

    #[test]
    fn force_map_is_the_gradient_of_the_leg_lengths() {
        let geometry = Geometry::default();
        let (pose, q) = tilted();
        let (a, b0) = (base_points(&geometry, &pose), geometry.plate_points_local());
        let g = generalized_force_map(&a, &b0, &q);
        let seeded: Vector6<DualSVec64<6>> =
            Vector6::from_fn(|k, _| DualSVec64::<6>::from_re(q[k]).derivative(k));
        let lengths = legs(&a, &b0, &seeded).lengths;
        for (i, length) in lengths.iter().enumerate() {
            let gradient = length
                .eps
                .unwrap_generic(nalgebra::Const::<6>, nalgebra::Const::<1>);
            assert!((g.column(i) - gradient).norm() < 1e-14, "leg {i}");
        }
    }

    #[test]
    fn nominal_and_relative_pose_are_consistent() {
        let geometry = Geometry::default();
        let (pose, q) = tilted();
        let nominal = nominal_plate_pose(&geometry, &pose);
        assert!(relative_pose(&geometry, &pose, &nominal).norm() < 1e-14);
        // A plate moved in the global frame is offset by Q_A^T of that move in the base frame.
        let moved = relative_pose(&geometry, &pose, &q);
        let offset = pose.rotation().transpose() * (q - nominal).fixed_rows::<3>(0);
        assert!((moved.fixed_rows::<3>(0) - offset).norm() < 1e-15);
        let angles = plate_angles(&q_b(0.1, -0.2, 0.3));
        assert!((angles - Vector3::new(0.1, -0.2, 0.3)).norm() < 1e-15);
        // At the nominal pose every leg spans h_AB vertically.
        let l = legs(
            &base_points(&geometry, &BasePose::default()),
            &geometry.plate_points_local(),
            &nominal_plate_pose(&geometry, &BasePose::default()),
        );
        for u in l.units.iter().zip(l.lengths) {
            assert!((u.0.z * u.1 - geometry.h_ab).abs() < 1e-15);
        }
    }
}
