//! The plant as the controller believes it to be: the nominal coarse and fine geometry.
//!
//! SPEC 2.5: the controller is never told the misalignment. It starts from the nominal
//! geometry and, with `identify_anchors`, replaces the anchors by their online estimate
//! ([`crate::anchors`]); everything else stays nominal. Its constants are the design values
//! both plants take their defaults from ([`printer_physics::nominal`]), turned into anchors,
//! split points, cable properties and the platform's equations by the same shared functions
//! the plants use; nothing is retyped here, so a change of a design value is a change of the
//! plants' defaults and of the controller's model together.

use nalgebra::{Matrix2x4, Matrix3, Vector3};
use printer_physics::cable::{wrench_matrix, xy_rows};
use printer_physics::catenary::CableProperties;
use printer_physics::nominal::{COARSE, FINE};
use printer_physics::platform::Geometry;
use printer_physics::platform_dynamics::Plant;

/// The nominal constants that the control laws use.
#[derive(Clone, Debug, PartialEq)]
pub struct Nominal {
    /// Anchors a_i at the unit's height \[m\] (SPEC 2.1), without misalignment.
    pub anchors: [Vector3<f64>; 4],
    /// Body-fixed split-point offsets c_0i (3-25) \[m\].
    pub c0: [Vector3<f64>; 4],
    /// Axial stiffness and weight of the horizontal cables.
    pub cable: CableProperties,
    /// Reference length l_0 of l = l_0 - r_m phi \[m\].
    pub l_0: f64,
    /// Drum radius r_m \[m\]: the R of (5-73).
    pub r_m: f64,
    /// Drum inertia I_m [kg m^2]: M_m of (5-73).
    pub i_m: f64,
    /// Drum friction f_m [N m s/rad]: C of (5-73).
    pub f_m: f64,
    /// Mass of the printing unit m_A \[kg\]: M_p of (5-72).
    pub m_a: f64,
    /// Horizontal tension below which the plant counts a cable as slack \[N\].
    pub slack_tension: f64,
    /// The plant's start pre-tension, the least drum torque of its equilibrium, N m.
    pub tau_pre: f64,
    /// Height of the unit's centre of mass at the start \[m\] (the crane holds it there).
    pub z_a: f64,
    /// The Stewart-Gough platform's geometry (shared with the fine plant).
    pub platform: Geometry,
    /// The plate and the legs' moving parts, m_B + 6 m_2 \[kg\] (Tables 4-4, 4-6): the mass the
    /// fine stage's feed-forward accelerates and holds up.
    pub plate_mass: f64,
    /// Gravity, m/s^2.
    pub g: f64,
    /// The fine plant as its equations of motion see it (inertial data, plate points, the
    /// legs' damping f_p), for the fine stage's inverse dynamics.
    pub fine_plant: Plant,
}

impl Default for Nominal {
    fn default() -> Self {
        Nominal {
            anchors: COARSE.anchor_points(),
            c0: COARSE.split_offsets(),
            cable: COARSE.cable_properties(),
            l_0: COARSE.l_0,
            r_m: COARSE.drum.r_m,
            i_m: COARSE.drum.i_m,
            f_m: COARSE.drum.f_m,
            m_a: COARSE.m_a,
            slack_tension: COARSE.slack_tension,
            tau_pre: COARSE.tau_pre,
            z_a: COARSE.height,
            platform: FINE.geometry,
            plate_mass: FINE.carried_mass(),
            g: COARSE.g,
            fine_plant: FINE.plant(),
        }
    }
}

impl Nominal {
    /// The thesis's L-hat^T (5-1): the x and y rows of the Jacobian (4-2) at pose (p, Q_A),
    /// column i the horizontal pull -u_i of a unit tension in cable i.
    pub fn l_hat_t(&self, p: &Vector3<f64>, q: &Matrix3<f64>) -> Matrix2x4<f64> {
        xy_rows(&wrench_matrix(p, q, &self.c0, &self.anchors))
    }

    /// The unit's centre of mass at reference position (x, y), level, at the anchors' height:
    /// the pose the reference asks for (the thesis's q_1ref with zero rotations, 5-5).
    pub fn reference_pose(&self, x: f64, y: f64) -> Vector3<f64> {
        Vector3::new(x, y, self.anchors[0].z)
    }

    /// Height of plate B's centre when the unit is at its start height and the plate at its
    /// nominal pose under it: the nozzle height the fine stage holds.
    pub fn plate_height(&self) -> f64 {
        self.z_a + self.platform.nominal_plate_offset().z
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nominal_cables_are_seven_metres_long_at_the_origin() {
        let n = Nominal::default();
        for i in 0..4 {
            let c = n.reference_pose(0.0, 0.0) + n.c0[i];
            assert!(((c - n.anchors[i]).norm() - 7.0).abs() < 1e-3);
        }
        // SPEC 2.1 constants arrive unchanged.
        assert_eq!((n.r_m, n.i_m, n.f_m, n.m_a), (0.1, 1.0, 50.0, 250.0));
        assert!((n.cable.ea - 1.885e7).abs() < 1e4);
        // The nozzle hangs h_A/2 + h_AB + h_B/2 = 0.94 m under the unit's centre.
        assert!((n.plate_height() - 0.56).abs() < 1e-12);
    }

    #[test]
    fn l_hat_pulls_towards_the_anchors() {
        let n = Nominal::default();
        let l = n.l_hat_t(&n.reference_pose(0.0, 0.0), &Matrix3::identity());
        // Cable 3 is anchored at (+6.8, +4.5): it pulls the unit up and to the right.
        assert!(l[(0, 2)] > 0.8 && l[(1, 2)] > 0.5);
        assert!(l[(0, 0)] < -0.8 && l[(1, 0)] < -0.5);
        for i in 0..4 {
            assert!((l.column(i).norm() - 1.0).abs() < 1e-12);
        }
    }
}
