//! Online identification of the anchor positions: the controller's answer to misalignment
//! (SPEC 2.5, thesis 6-5-2).
//!
//! The thesis's controller keeps the nominal anchors. Its feed-forward's stiffness term (5-76)
//! then spans each catenary from the wrong anchor: a 0.5 m offset along a 7 m cable of
//! stiffness EA / l = 2.7e6 N/m reads as 1.3 MN of missing tension, and the drums are turned
//! until the cables "hold" a reference they do not hold (on the worst of the thesis campaign's
//! ten set-ups the coarse error reaches decimetres, far more than with the stiffness term off).
//!
//! Every cable measures its own anchor, though. The drums' load cells (the coarse plant's
//! `tension_i` outputs, t_m of (3-6)) and the drum angles give, through the catenary (3-13),
//! the horizontal tension H = sqrt(t_m^2 - (w l / 2)^2) and the span s = |c_i - a_i| of the
//! cable's measured unstrained length l = l_0 - r_m phi_m, to the split point c_i (3-25) at the
//! measured pose. Each instant is one range measurement of anchor a_i, so the anchors follow by
//! trilateration as the unit moves: per anchor a recursive least-squares estimate of its
//! horizontal offset d from the nominal position (an extended Kalman filter of a constant),
//!
//! ```text
//! r = s - |c - a_nom - d|,   j = -(c - a)_xy / |c - a|,
//! k = P j / (j' P j + sigma^2),   d += k r,   P -= k j' P,
//! ```
//!
//! with the prior covariance P_0 = sigma_0^2 I of the set-up's tolerance. The first instant
//! already fixes the component along the cable, the one the stiffness term feels; the
//! component across the cable becomes observable as the cable turns.
//!
//! Why load cells and not the drum torques: (5-73) gives t_m from the held torque as well, but
//! which torque was held over the interval that ends with a reading depends on the master's
//! evaluation order (the controller sees the same calls in the same sequence either way), and
//! one step's change of torque read as a change of tension moves the estimate by millimetres
//! along a cable, which the stiffness term, reading a tenth of a millimetre of span as
//! hundreds of newtons, turns into several times the coarse error. Without connected load
//! cells (tension 0) nothing is identified and the controller runs on the nominal anchors.
//!
//! What it does not model:
//! - a deflecting support (SPEC 2.5): the anchors then move with the tension, some 35 mm per
//!   20 kN along the cable at k_b = 5.8e5 N/m, and the estimate of a fixed anchor strays
//!   across the cables by decimetres (the thesis campaign's set-up 6); the nozzle stays as
//!   close to its track either way, the coarse error grows;
//! - the yaw the misalignment brings: the pre-tension balances the forces only (thesis
//!   4-3 - 4-9, the moment row is implied only while the cable lines meet in one point, as they
//!   do for the nominal anchors), so under 100 kN near the site's edge the misaligned unit turns
//!   by some hundredths of a radian. No pre-tension can avoid that turn: for that set-up the
//!   tensions free of net force and yaw moment at a level unit (the null space of the planar
//!   rows (4-5)) have mixed signs at (0, 0), (0, 3), (-3, 3), (3, -3) and (2, 1), so no taut set of cables
//!   holds it level. The feed-forward spans its cables at the unit's slow yaw instead
//!   ([`crate::feedforward`]).

use nalgebra::{Matrix2, Vector2, Vector3};
use printer_physics::cable::split_point;
use printer_physics::catenary::span;
use serde::{Deserialize, Serialize};

use crate::nominal::Nominal;

/// Default of `anchor_prior_sd` \[m\]: the misalignment tolerance of the thesis's set-ups
/// (6-5-2: +-0.5 m).
pub const PRIOR_SD: f64 = 0.5;
/// The span measurement's standard deviation \[m\]: what the model leaves out (the cable's
/// own dynamics; the plants are noise-free).
const MEASUREMENT_SD: f64 = 2e-3;
/// Random-walk standard deviation of an offset per update \[m\]. The anchors do not move, but
/// each update linearizes the range at the estimate of its instant: without it the covariance
/// collapses along each cable before the first, worst linearizations are corrected (a
/// millimetre of a decimetre offset is then never found), with it the filter keeps a gain of
/// about 1e-5 / 2e-3 per update, a time constant near 1 s at 200 Hz.
const WALK_SD: f64 = 1e-5;

/// The estimated horizontal anchor offsets and their covariances.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AnchorEstimate {
    /// Offset of each anchor from its nominal position (x, y) \[m\].
    offset: [Vector2<f64>; 4],
    /// Covariance of each offset [m^2].
    covariance: [Matrix2<f64>; 4],
}

/// One instant's measurements of the cables.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CableReading {
    /// The unit's centre of mass \[m\].
    pub position: Vector3<f64>,
    /// Its rotation Q_A (3-25).
    pub rotation: nalgebra::Matrix3<f64>,
    /// Drum angles \[rad\].
    pub drum_angle: [f64; 4],
    /// Cable tensions at the drums, t_m \[N\].
    pub tension: [f64; 4],
}

impl AnchorEstimate {
    /// No offset yet, with prior standard deviation `prior_sd` \[m\] per axis.
    pub fn new(prior_sd: f64) -> Self {
        AnchorEstimate {
            offset: [Vector2::zeros(); 4],
            covariance: [Matrix2::identity() * prior_sd * prior_sd; 4],
        }
    }

    /// The estimated offsets (x, y) \[m\].
    pub fn offsets(&self) -> [Vector2<f64>; 4] {
        self.offset
    }

    /// `nominal` with the estimated anchors in place of its own.
    pub fn apply(&self, nominal: &Nominal) -> Nominal {
        let mut n = nominal.clone();
        for (a, d) in n.anchors.iter_mut().zip(&self.offset) {
            a.x += d.x;
            a.y += d.y;
        }
        n
    }

    /// Updates every anchor with one instant's range measurement; `nominal` holds the nominal
    /// anchors and the cable and drum constants. A cable whose tension does not exceed its own
    /// half weight (slack, or a load cell not connected) measures nothing.
    pub fn update(&mut self, nominal: &Nominal, m: &CableReading) {
        let r2 = MEASUREMENT_SD * MEASUREMENT_SD;
        for i in 0..4 {
            let t_m = m.tension[i];
            let length = nominal.l_0 - nominal.r_m * m.drum_angle[i];
            let half_weight = 0.5 * nominal.cable.w * length;
            if !(t_m > half_weight && length > 0.0) {
                continue;
            }
            let h = (t_m * t_m - half_weight * half_weight).sqrt();
            let measured = span(h, length, &nominal.cable);
            let c = split_point(&m.position, &m.rotation, &nominal.c0[i]);
            let a = nominal.anchors[i] + Vector3::new(self.offset[i].x, self.offset[i].y, 0.0);
            let chord = c - a;
            let predicted = chord.norm();
            let j = -Vector2::new(chord.x, chord.y) / predicted;
            let p = self.covariance[i];
            let pj = p * j;
            let gain = pj / (j.dot(&pj) + r2);
            self.offset[i] += gain * (measured - predicted);
            let updated = p - gain * pj.transpose() + Matrix2::identity() * (WALK_SD * WALK_SD);
            // Symmetrized, so rounding never makes it indefinite over a long run.
            self.covariance[i] = (updated + updated.transpose()) * 0.5;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pretension::pretension;
    use nalgebra::Matrix3;
    use printer_physics::catenary::unstrained_length;

    /// Drum angles and tensions of cables that hold the unit at (x, y) with `anchors` under
    /// the pre-tension's horizontal tensions, at rest.
    fn reading(n: &Nominal, anchors: &[Vector3<f64>; 4], x: f64, y: f64) -> CableReading {
        let p = n.reference_pose(x, y);
        let h = pretension(n, x, y, 2000.0).unwrap().horizontal;
        let mut drum_angle = [0.0; 4];
        let mut tension = [0.0; 4];
        for i in 0..4 {
            let s = (p + n.c0[i] - anchors[i]).norm();
            let l = unstrained_length(s, h[i], &n.cable).unwrap();
            drum_angle[i] = (n.l_0 - l) / n.r_m;
            tension[i] = h[i].hypot(0.5 * n.cable.w * l);
        }
        CableReading {
            position: p,
            rotation: Matrix3::identity(),
            drum_angle,
            tension,
        }
    }

    fn misaligned(n: &Nominal, d: &[[f64; 2]; 4]) -> [Vector3<f64>; 4] {
        std::array::from_fn(|i| n.anchors[i] + Vector3::new(d[i][0], d[i][1], 0.0))
    }

    const OFFSETS: [[f64; 2]; 4] = [[0.3, -0.2], [-0.45, 0.1], [0.05, 0.4], [-0.2, -0.35]];

    /// Updates `e` along an ellipse of the inner site (2.5 m x 1.5 m) at 0.5 m/s, 200 Hz,
    /// from `first` to `last` step, quasi-statically: the cables hold the pre-tension.
    fn round(e: &mut AnchorEstimate, n: &Nominal, truth: &[Vector3<f64>; 4], steps: [usize; 2]) {
        // 0.5 m/s on a perimeter of 12.8 m: 5100 steps a lap.
        let dphase = std::f64::consts::TAU / 5100.0;
        for k in steps[0]..steps[1] {
            let phase = k as f64 * dphase;
            let (x, y) = (2.5 * phase.cos(), 1.5 * phase.sin());
            e.update(n, &reading(n, truth, x, y));
        }
    }

    fn miss(e: &AnchorEstimate) -> f64 {
        (0..4)
            .map(|i| (e.offsets()[i] - Vector2::from(OFFSETS[i])).norm())
            .fold(0.0, f64::max)
    }

    #[test]
    fn nominal_anchors_are_kept() {
        let n = Nominal::default();
        let mut e = AnchorEstimate::new(PRIOR_SD);
        round(&mut e, &n, &n.anchors, [0, 2000]);
        for d in e.offsets() {
            assert!(d.norm() < 1e-6, "{d}");
        }
    }

    #[test]
    fn one_pose_fixes_the_offset_along_each_cable() {
        let n = Nominal::default();
        let truth = misaligned(&n, &OFFSETS);
        let mut e = AnchorEstimate::new(PRIOR_SD);
        let m = reading(&n, &truth, 0.0, 0.0);
        e.update(&n, &m);
        let believed = e.apply(&n);
        for (i, (a, b)) in truth.iter().zip(&believed.anchors).enumerate() {
            let c = m.position + n.c0[i];
            let along = (c - a).norm() - (c - b).norm();
            // The prior (0.5 m) against the measurement (2 mm) leaves 2e-5 of the offset.
            assert!(along.abs() < 2e-5 * 0.5, "cable {i}: {along}");
        }
    }

    #[test]
    fn poses_around_the_site_find_every_anchor() {
        let n = Nominal::default();
        let truth = misaligned(&n, &OFFSETS);
        let mut e = AnchorEstimate::new(PRIOR_SD);
        round(&mut e, &n, &truth, [0, 2000]);
        let early = miss(&e);
        round(&mut e, &n, &truth, [2000, 10200]);
        eprintln!("{early} {}", miss(&e));
        // The component across each cable is seen only through the cable's +-20 degree turn on
        // this ellipse, so it takes the laps.
        assert!(early < 5e-3, "after 10 s: {early}");
        assert!(miss(&e) < 5e-4, "after two laps: {}", miss(&e));
    }

    #[test]
    fn a_slack_cable_measures_nothing() {
        let n = Nominal::default();
        let mut e = AnchorEstimate::new(PRIOR_SD);
        let mut m = reading(&n, &misaligned(&n, &OFFSETS), 0.0, 0.0);
        m.tension[2] = 0.0;
        e.update(&n, &m);
        assert_eq!(e.offsets()[2], Vector2::zeros());
        assert!(e.offsets()[1].norm() > 0.05);
    }
}
