//! Feed-forward of the coarse stage, (5-72)-(5-76).
//!
//! The unit (5-72): M_p q1'' + K(q1, q2) - f = L-hat^T t, the drums (5-73):
//! M_m q2'' + C q2' + R t = tau, with q1 = (x_A, y_A), q2 the drum angles, R = r_m I. Solving
//! for tau along the reference gives (5-76):
//!
//! ```text
//! tau_ff = (L-hat^T R^-1)^+ (M_p q1ref'' + K(q1ref, q2) - f) + M_m q2ref'' + C q2ref'
//! ```
//!
//! with f = 0: no instrument measures the wind (the README's finding: its term is worth a
//! hundredth of the nozzle error budget), and the feedback rejects it.
//!
//! - (L-hat^T R^-1)^+ = r_m L-hat (L-hat^T L-hat)^-1 is the pseudo-inverse of the 2x4 map
//!   (the system is under-actuated, 5-5); its null space is the pre-tension's
//!   ([`crate::pretension`]), so the two terms do not interfere.
//! - q2ref' and q2ref'' are the drum motions that keep every cable's length equal to its span
//!   while the unit follows the reference level: r_m phi_i' = -d span_i / dt.
//! - The stiffness term. The thesis leaves K undefined beyond "the non-linear stiffness term,
//!   determined from the current actuator angles" (5-5). Here the cables are the only
//!   horizontal force on the unit besides f (the crane's tip stays above it), so with the
//!   reference drum angles q2ref (those whose cables hold the reference pose with the
//!   pre-tension plus the net force M_p q1ref'' - f) K(q1ref, q2ref) contributes nothing. The
//!   semi feed-forward's measured angles add the difference
//!   K(q1ref, q2) - K(q1ref, q2ref) = (M_p q1ref'' - f) - L-hat^T H(q1ref, q2): by how much
//!   the four catenaries (3-13), spanned to the reference with the measured drum angles
//!   (l_i = l_0 - r_m phi_i), miss the net force the reference needs. It is zero when the
//!   unit follows the reference with the right tensions, so it never biases a steady state,
//!   and otherwise it turns the drums until the cables hold the reference (the thesis found
//!   it "more effective" than the reference angles, 5-5).
//!
//! # Sampling: the stiffness term looks ahead, and is scaled
//!
//! Through the stiffness term the drum angles feed back with the cables' own stiffness,
//! r_m^2 EA / l per drum: 2.7e4 N m/rad for a 7 m cable, 1.2e5 N m/rad for the 1.6 m cable
//! near a corner of the site. Sampled every 5 ms and held, that loop is unstable when the term
//! is evaluated at the angles of the sampling instant with unit gain, as (5-76) reads (one
//! drum's discrete pole leaves the unit circle; the closed-loop test `closed_loop` shows the
//! error growing on the circle). Two measures:
//! - the torque is held over the whole step, so the term is evaluated where the drums will be
//!   during it: at the angles predicted a lookahead T ahead with the measured drum rates,
//!   phi + T omega_m, and at the reference of t + T (parameter `ff_lookahead`, default one
//!   step, [`FF_LOOKAHEAD`]);
//! - it is scaled by a gain g (parameter `ff_stiffness_gain`, default [`FF_STIFFNESS_GAIN`]).
//!   Any g > 0 keeps the steady state exact (the term vanishes there) and only sets how hard
//!   the drums are pulled back. With g = 1 the shortest cables near the site's corners make
//!   the drum loop unstable again (the full story at 0.5 m/s drives the commands to their
//!   0 N m limit); with the default the discrete pole of one drum with T = 5 ms stays well
//!   inside the unit circle over the site's stiffness range, and the coarse errors of all
//!   four tracks are smaller than with g = 0 (the reference angles, a pure feed-forward).
//!
//! # The pose it spans at: the unit's slow yaw
//!
//! The reference is level, but a unit on misaligned anchors is not: no taut set of cables
//! holds it level there ([`crate::anchors`]), and under 100 kN near the site's edge it turns
//! by some hundredths of a radian, which moves the split points, 1.2 m from its centre, by
//! centimetres. Spanned at a level unit the stiffness term then holds the drums where a level
//! unit would be held, centimetres off (the thesis campaign's square at 0.5 m/s on misaligned
//! anchors shows it, even with the anchors known exactly). So the term spans the cables at
//! the measured yaw, low-pass filtered with time constant `ff_yaw_filter` (default
//! [`FF_YAW_FILTER`]): the unit's yaw follows the tensions, the tensions follow the term, and
//! through the unfiltered attitude that loop is fast enough to go unstable at the 5 ms step;
//! a filter of a tenth of a second still fails, and a slower one trades that for lag
//! (spanning at a level unit, as (5-76), is the limit of an infinitely slow filter). The
//! default stays a factor of ten away from the filter that fails.

use nalgebra::{Matrix3, Vector2, Vector4};
use printer_physics::catenary::{self, Catenary};

use crate::nominal::Nominal;
use crate::trajectory::Sample;

/// Default of `ff_lookahead` \[s\]: one communication step (see the module doc).
pub const FF_LOOKAHEAD: f64 = 0.005;
/// Default of `ff_stiffness_gain` (see the module doc).
pub const FF_STIFFNESS_GAIN: f64 = 0.1;
/// Default of `ff_yaw_filter` \[s\] (see the module doc).
pub const FF_YAW_FILTER: f64 = 1.0;

/// Why the feed-forward cannot be computed.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum FeedForwardError {
    /// L-hat^T L-hat is singular at the reference: the cables are all parallel there.
    #[error("feed-forward: the cable Jacobian (4-2) is singular at the reference ({x} m, {y} m)")]
    Singular {
        /// Reference x \[m\].
        x: f64,
        /// Reference y \[m\].
        y: f64,
    },
}

/// Drum rates and accelerations (q2ref', q2ref'') that keep the cables at their span while the
/// unit moves level with velocity `v` and acceleration `a` at the reference position. With u_i
/// the horizontal unit vector from anchor to split point and s_i the span,
/// s_i' = u_i . v and s_i'' = u_i . a + (|v|^2 - (u_i . v)^2) / s_i.
pub fn drum_reference(nominal: &Nominal, sample: &Sample) -> (Vector4<f64>, Vector4<f64>) {
    let p = nominal.reference_pose(sample.pos.x, sample.pos.y);
    let mut rate = Vector4::zeros();
    let mut accel = Vector4::zeros();
    for i in 0..4 {
        let d = p + nominal.c0[i] - nominal.anchors[i];
        let span = d.norm();
        let u = Vector2::new(d.x, d.y) / span;
        let uv = u.dot(&sample.vel);
        rate[i] = -uv / nominal.r_m;
        accel[i] =
            -(u.dot(&sample.acc) + (sample.vel.norm_squared() - uv * uv) / span) / nominal.r_m;
    }
    (rate, accel)
}

/// The net horizontal pull L-hat^T H of the four catenaries spanned to the reference position
/// of `sample`, the unit turned by `rotation`, with drum angles `phi` \[N\]. A slack cable
/// pulls 0.
pub fn cable_force(
    nominal: &Nominal,
    sample: &Sample,
    phi: &[f64; 4],
    rotation: &Matrix3<f64>,
) -> Vector2<f64> {
    let p = nominal.reference_pose(sample.pos.x, sample.pos.y);
    let l = nominal.l_hat_t(&p, rotation);
    let h = Vector4::from_fn(|i, _| {
        let span = (p + rotation * nominal.c0[i] - nominal.anchors[i]).norm();
        let length = nominal.l_0 - nominal.r_m * phi[i];
        match catenary::solve(span, length, &nominal.cable, nominal.slack_tension) {
            Catenary::Taut(s) => s.h,
            Catenary::Slack => 0.0,
        }
    });
    l * h
}

/// The stiffness term's gain at the reference `sample` for the gain `gain` at the origin: the
/// term feeds the drum angles back with the cables' axial stiffness EA / l, which the
/// shortest cable sets, so the gain shrinks with that cable's span to keep the loop's gain
/// what it is at the origin (all cables l_0 long).
pub fn stiffness_gain(nominal: &Nominal, sample: &Sample, gain: f64) -> f64 {
    let p = nominal.reference_pose(sample.pos.x, sample.pos.y);
    let shortest = (0..4)
        .map(|i| (p + nominal.c0[i] - nominal.anchors[i]).norm())
        .fold(f64::INFINITY, f64::min);
    gain * (shortest / nominal.l_0).min(1.0)
}

/// tau_ff of (5-76) [N m] for the reference `sample`, and the stiffness term K evaluated at
/// the reference `ahead` with drum angles `phi` \[rad\] (the caller predicts both to the
/// same instant inside the hold interval, see the module doc), with the unit turned by
/// `rotation` (its slow yaw, see the module doc); `gain` is the term's gain at the origin
/// ([`stiffness_gain`]).
pub fn feed_forward(
    nominal: &Nominal,
    (sample, ahead): (&Sample, &Sample),
    (phi, gain): (&[f64; 4], f64),
    rotation: &Matrix3<f64>,
) -> Result<Vector4<f64>, FeedForwardError> {
    let p = nominal.reference_pose(sample.pos.x, sample.pos.y);
    let l = nominal.l_hat_t(&p, &Matrix3::identity());
    let singular = FeedForwardError::Singular {
        x: sample.pos.x,
        y: sample.pos.y,
    };
    let gram_inv = (l * l.transpose()).try_inverse().ok_or(singular)?;
    let needed = sample.acc * nominal.m_a;
    let stiffness = needed - cable_force(nominal, ahead, phi, rotation);
    let gain = stiffness_gain(nominal, sample, gain);
    let tension = l.transpose() * (gram_inv * (needed + stiffness * gain));
    let (rate, accel) = drum_reference(nominal, sample);
    Ok(tension * nominal.r_m + accel * nominal.i_m + rate * nominal.f_m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pretension::pretension;
    use printer_physics::catenary::unstrained_length;

    fn at(x: f64, y: f64, vel: Vector2<f64>, acc: Vector2<f64>) -> Sample {
        Sample {
            pos: Vector2::new(x, y),
            vel,
            acc,
        }
    }

    /// Drum angles whose cables, at (x, y), carry the pre-tension plus the least-norm
    /// tensions of net horizontal force `net`.
    fn holding_angles(n: &Nominal, x: f64, y: f64, net: Vector2<f64>) -> [f64; 4] {
        let p = n.reference_pose(x, y);
        let l = n.l_hat_t(&p, &Matrix3::identity());
        let extra = l.transpose() * ((l * l.transpose()).try_inverse().unwrap() * net);
        let h = pretension(n, x, y, 2000.0).unwrap().horizontal + extra;
        std::array::from_fn(|i| {
            let span = (p + n.c0[i] - n.anchors[i]).norm();
            (n.l_0 - unstrained_length(span, h[i], &n.cable).unwrap()) / n.r_m
        })
    }

    #[test]
    fn at_rest_on_the_reference_with_pre_tension_it_asks_nothing() {
        let n = Nominal::default();
        let s = at(1.5, -2.0, Vector2::zeros(), Vector2::zeros());
        let phi = holding_angles(&n, 1.5, -2.0, Vector2::zeros());
        assert!(cable_force(&n, &s, &phi, &Matrix3::identity()).norm() < 1e-6);
        let tau = feed_forward(&n, (&s, &s), (&phi, 1.0), &Matrix3::identity()).unwrap();
        assert!(tau.amax() < 1e-6, "{tau}");
    }

    #[test]
    fn acceleration_becomes_net_cable_force() {
        let n = Nominal::default();
        let s = at(0.5, 1.0, Vector2::zeros(), Vector2::new(0.4, -0.2));
        let needed = s.acc * n.m_a;
        let (_, accel) = drum_reference(&n, &s);
        let l = n.l_hat_t(&n.reference_pose(0.5, 1.0), &Matrix3::identity());
        let net = |phi: &[f64; 4]| {
            let tau = feed_forward(&n, (&s, &s), (phi, 1.0), &Matrix3::identity()).unwrap();
            l * (tau - accel * n.i_m) / n.r_m
        };
        // Cables already holding it: the command is the force M_p a itself.
        let holding = net(&holding_angles(&n, 0.5, 1.0, needed));
        assert!((holding - s.acc * n.m_a).norm() < 1e-6, "{holding}");
        // Drums still at the bare pre-tension: the missing force is added once more, times the
        // stiffness term's gain there, which turns the drums until the cables hold it.
        let missing = net(&holding_angles(&n, 0.5, 1.0, Vector2::zeros()));
        let g = stiffness_gain(&n, &s, 1.0);
        assert!((missing - needed * (1.0 + g)).norm() < 1e-6, "{missing}");
    }

    #[test]
    fn the_stiffness_gain_falls_with_the_shortest_cable() {
        let n = Nominal::default();
        let origin = at(0.0, 0.0, Vector2::zeros(), Vector2::zeros());
        assert!((stiffness_gain(&n, &origin, 0.1) - 0.1).abs() < 1e-12);
        // Near the corner (4.2, -3.0) the cable to anchor 4 at (6.823, -4.549) spans about
        // 1.85 m from its split point: a quarter of the gain.
        let corner = at(4.2, -3.0, Vector2::zeros(), Vector2::zeros());
        let g = stiffness_gain(&n, &corner, 0.1);
        let p = n.reference_pose(4.2, -3.0);
        let shortest = (p + n.c0[3] - n.anchors[3]).norm();
        assert!((g - 0.1 * shortest / n.l_0).abs() < 1e-12);
        assert!(g < 0.03 && g > 0.02, "{g}");
    }

    #[test]
    fn drum_rates_keep_the_cable_length_equal_to_the_span() {
        let n = Nominal::default();
        let (pos, vel, acc) = (
            Vector2::new(1.0, 2.0),
            Vector2::new(0.3, -0.4),
            Vector2::new(0.1, 0.2),
        );
        let s = at(pos.x, pos.y, vel, acc);
        let (rate, accel) = drum_reference(&n, &s);
        let span = |t: f64, i: usize| {
            let q = pos + vel * t + acc * (0.5 * t * t);
            (n.reference_pose(q.x, q.y) + n.c0[i] - n.anchors[i]).norm()
        };
        let h = 1e-4;
        for i in 0..4 {
            let d1 = (span(h, i) - span(-h, i)) / (2.0 * h);
            let d2 = (span(h, i) - 2.0 * span(0.0, i) + span(-h, i)) / (h * h);
            assert!((rate[i] * n.r_m + d1).abs() < 1e-8, "cable {i}");
            assert!((accel[i] * n.r_m + d2).abs() < 1e-5, "cable {i}");
        }
    }
}
