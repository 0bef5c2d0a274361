//! Geometry of the four horizontal cables: split points (3-25), unit vectors (4-1), the
//! Jacobian (4-2) and the pre-tension distribution (4-3)-(4-9).
//!
//! Conventions used by the plant and the controller alike:
//! - cable i (1..4, index 0..3 here) runs from its anchor a_i (the drum) to its split point
//!   c_i = p_A + Q_A c_0i on the printing unit; c_0i is body-fixed, horizontal, at the height of
//!   the centre of mass, at distance `c` towards the cable's nominal anchor;
//! - u_i = (c_i - a_i) / |c_i - a_i| (4-1) points from the anchor to the unit, so a cable of
//!   tension t pulls the unit with -t u_i;
//! - [`wrench_matrix`] W (6x4) maps the four tensions to the force and moment (about the centre
//!   of mass, global frame) on the unit: column i = [-u_i; (Q_A c_0i) x (-u_i)]. It is the
//!   thesis's L^T of (4-2) written column-wise (the thesis prints it row-wise), and its rows are
//!   minus the rates of the cable spans: d|c_i - a_i|/dt = -W^T [v; omega].

use nalgebra::{Matrix2x4, Matrix3, Matrix3x4, Matrix6x4, RealField, Vector2, Vector3, Vector4};

/// Height of the anchors and of the printing unit's centre of mass at the start (m): the
/// cables run horizontally (SPEC 2.1). The coarse plant starts there and the fine plant's base
/// input starts there, so that a master without an initialization exchange sees one pose.
pub const NOMINAL_HEIGHT: f64 = 1.5;

/// Anchor positions (x, y) of SPEC 2.1 (m), numbered clockwise from bottom-left: every cable is
/// 7.00 m long at the origin with c = 1.2 m.
pub const NOMINAL_ANCHORS: [[f64; 2]; 4] = [
    [-6.823, -4.549],
    [-6.823, 4.549],
    [6.823, 4.549],
    [6.823, -4.549],
];

/// Body-fixed split-point offsets c_0i: horizontal, length `c`, pointing from the origin to each
/// nominal anchor (at the origin the cables then run radially).
pub fn split_offsets(anchors: &[[f64; 2]; 4], c: f64) -> [Vector3<f64>; 4] {
    anchors.map(|[x, y]| {
        let n = (x * x + y * y).sqrt();
        Vector3::new(c * x / n, c * y / n, 0.0)
    })
}

/// Split point c_i = p_A + Q_A c_0i (3-25).
pub fn split_point<T: RealField + Copy>(
    p: &Vector3<T>,
    q: &Matrix3<T>,
    c0: &Vector3<f64>,
) -> Vector3<T> {
    p + q * c0.map(nalgebra::convert::<f64, T>)
}

/// Unit vector u_i = (c_i - a_i) / |c_i - a_i| (4-1) and the span |c_i - a_i|.
pub fn unit_vector<T: RealField + Copy>(c: &Vector3<T>, a: &Vector3<T>) -> (Vector3<T>, T) {
    let d = c - a;
    let n = d.norm();
    (d / n, n)
}

/// The 6x4 wrench matrix W = L^T of (4-2) at pose (p, Q) for anchors `a` (see the module doc).
pub fn wrench_matrix<T: RealField + Copy>(
    p: &Vector3<T>,
    q: &Matrix3<T>,
    c0: &[Vector3<f64>; 4],
    a: &[Vector3<T>; 4],
) -> Matrix6x4<T> {
    let mut w = Matrix6x4::zeros();
    for i in 0..4 {
        let arm = q * c0[i].map(nalgebra::convert::<f64, T>);
        let (u, _) = unit_vector(&(p + arm), &a[i]);
        let f = -u;
        let m = arm.cross(&f);
        for r in 0..3 {
            w[(r, i)] = f[r];
            w[(r + 3, i)] = m[r];
        }
    }
    w
}

/// The planar rows (F_x, F_y, M_z) of [`wrench_matrix`]: what the four tensions of horizontal
/// cables can balance.
pub fn planar_wrench_matrix<T: RealField + Copy>(w: &Matrix6x4<T>) -> Matrix3x4<T> {
    let mut p = Matrix3x4::zeros();
    for i in 0..4 {
        p[(0, i)] = w[(0, i)];
        p[(1, i)] = w[(1, i)];
        p[(2, i)] = w[(5, i)];
    }
    p
}

/// The translational rows (F_x, F_y) of [`wrench_matrix`], the thesis's L-hat^T of (5-1).
pub fn xy_rows<T: RealField + Copy>(w: &Matrix6x4<T>) -> nalgebra::Matrix2x4<T> {
    w.fixed_view::<2, 4>(0, 0).into_owned()
}

/// Pre-tension distribution (4-3)-(4-9): the tensions of least norm, each at least its bound
/// `t_min(i)`, for which the cables balance the load `load` on the unit: `map t + load = 0`.
///
/// `map` holds the two force rows of the wrench matrix ([`xy_rows`], the thesis's L-hat^T;
/// M_z is left to the unit's rotation psi, which is what a plant does). With no load and the nominal anchors (all 8.2 m
/// from the origin, so the four cable lines meet in one point and the planar map has rank 2)
/// the result is t_min at the origin for all four, and t_min for the two least-pulled cables
/// elsewhere.
///
/// Solved exactly as a 4-variable quadratic programme: every choice of cables held at their
/// bound is tried, the others take the least-norm solution of the remaining equations (the
/// pseudo-inverse of the map with the held columns zeroed, so held cables keep their bound),
/// and the feasible candidate of least norm wins. Fixed-size throughout, so the controller can
/// run it every 5 ms without allocating. `None` when no tensions within the bounds balance the
/// load (outside the wrench-closure workspace).
pub fn tension_distribution(
    map: &Matrix2x4<f64>,
    load: &Vector2<f64>,
    t_min: &Vector4<f64>,
) -> Option<Vector4<f64>> {
    let scale = map.norm().max(f64::MIN_POSITIVE);
    let tol = 1e-9 * (scale * t_min.amax() + load.norm());
    let mut best: Option<Vector4<f64>> = None;
    for held in 0u32..16 {
        let mut free = *map;
        let mut t = Vector4::zeros();
        for i in 0..4 {
            if held & (1 << i) != 0 {
                free.column_mut(i).fill(0.0);
                t[i] = t_min[i];
            }
        }
        t += least_norm(&free, &(-load - map * t));
        let balanced = (map * t + load).norm() <= tol;
        let feasible = (0..4).all(|i| t[i] >= t_min[i] - 1e-12 * t_min[i].abs());
        if balanced && feasible && best.is_none_or(|b| t.norm() < b.norm()) {
            best = Some(t);
        }
    }
    best
}

/// The least-norm x with `a x = b` for a 2x4 `a` (zero columns allowed), in closed form:
/// a^T (a a^T)^-1 b at full row rank, a^T b / |a|^2 at rank one. nalgebra's iterative SVD
/// leaves a relative residual far above rounding on such padded matrices, too coarse for the
/// balance test of [`tension_distribution`].
fn least_norm(a: &Matrix2x4<f64>, b: &Vector2<f64>) -> Vector4<f64> {
    let g = a * a.transpose();
    let trace = g.trace();
    if trace <= 0.0 {
        return Vector4::zeros();
    }
    if g.determinant() > 1e-12 * trace * trace {
        if let Some(gi) = g.try_inverse() {
            return a.transpose() * (gi * b);
        }
    }
    a.transpose() * b / trace
}

/// Horizontal unit vectors (x, y) of the four cables at a pose with zero tilt, for quick
/// planar work (the controller's feed-forward).
pub fn planar_unit_vectors(
    p: &Vector2<f64>,
    psi: f64,
    c0: &[Vector3<f64>; 4],
    anchors: &[[f64; 2]; 4],
) -> [Vector2<f64>; 4] {
    let q = crate::rotation::rot_z(psi);
    std::array::from_fn(|i| {
        let c = Vector3::new(p.x, p.y, 0.0) + q * c0[i];
        let d = Vector2::new(c.x - anchors[i][0], c.y - anchors[i][1]);
        d / d.norm()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn anchors3() -> [Vector3<f64>; 4] {
        NOMINAL_ANCHORS.map(|[x, y]| Vector3::new(x, y, 0.0))
    }

    /// The wrench matrix of the level unit at (x, y) on the nominal anchors.
    fn level_at(x: f64, y: f64) -> Matrix6x4<f64> {
        let c0 = split_offsets(&NOMINAL_ANCHORS, 1.2);
        wrench_matrix(
            &Vector3::new(x, y, 0.0),
            &Matrix3::identity(),
            &c0,
            &anchors3(),
        )
    }

    /// The planar distribution of `w` with no load and every cable at 20 kN or more.
    fn distribution(w: &Matrix6x4<f64>) -> Option<Vector4<f64>> {
        let bound = Vector4::from_element(20_000.0);
        tension_distribution(&xy_rows(w), &Vector2::zeros(), &bound)
    }

    #[test]
    fn cables_are_seven_metres_at_the_origin() {
        let c0 = split_offsets(&NOMINAL_ANCHORS, 1.2);
        for (c, a) in c0.iter().zip(anchors3()) {
            let (_, n) = unit_vector(c, &a);
            assert!((n - 7.0).abs() < 1e-3, "{n}");
        }
    }

    #[test]
    fn wrench_rows_are_minus_the_span_rates() {
        let c0 = split_offsets(&NOMINAL_ANCHORS, 1.2);
        let a = anchors3();
        let p = Vector3::new(0.4, -0.3, 0.01);
        let (phi, theta, psi) = (0.02, -0.03, 0.1);
        let q = crate::rotation::q_a(phi, theta, psi);
        let w = wrench_matrix(&p, &q, &c0, &a);
        // Translate by dx: span changes by -W[0..3]^T dx.
        let e = 1e-7;
        for i in 0..4 {
            let span = |p: Vector3<f64>| unit_vector(&split_point(&p, &q, &c0[i]), &a[i]).1;
            let d = (span(p + Vector3::x() * e) - span(p - Vector3::x() * e)) / (2.0 * e);
            assert!((d + w[(0, i)]).abs() < 1e-7);
        }
    }

    #[test]
    fn equal_tensions_at_the_origin() {
        let w = level_at(0.0, 0.0);
        let t = distribution(&w).unwrap();
        for i in 0..4 {
            assert!((t[i] - 20_000.0).abs() < 1e-6, "{t}");
        }
        // The moment row is balanced too: the nominal cable lines meet in one point.
        assert!((planar_wrench_matrix(&w) * t).norm() < 1e-6);
    }

    #[test]
    fn distribution_balances_to_rounding_off_a_symmetric_pose() {
        // Regression: at x = -4.5 m with a 1e-9 rad tilt (the equilibrium solver's finite
        // differences), an SVD-based pseudo-inverse left a residual above the tolerance and
        // no candidate passed the balance test.
        let m = Matrix2x4::new(
            -0.3228269928764982,
            -0.3228269884828247,
            0.9359825359495266,
            0.9359825352034358,
            -0.946457993082798,
            0.9464579945814343,
            0.3520464350018234,
            -0.3520464369854482,
        );
        let t = tension_distribution(&m, &Vector2::zeros(), &Vector4::from_element(2e4)).unwrap();
        assert!((m * t).norm() < 1e-9 * t.norm(), "{t}");
        assert!(
            (t[0] - 57_986.6).abs() < 0.1 && (t[2] - 2e4).abs() < 1e-9,
            "{t}"
        );
    }

    #[test]
    fn near_cables_pull_hard_at_the_site_edge() {
        // SPEC 5: about 100 kN near y = 3 m, the far cables at the minimum.
        let w = level_at(0.0, 3.0);
        let t = distribution(&w).unwrap();
        assert!(
            (t[0] - 20_000.0).abs() < 1e-6 && (t[3] - 20_000.0).abs() < 1e-6,
            "{t}"
        );
        assert!(t[1] > 80_000.0 && t[1] < 120_000.0, "{t}");
        // Balanced, the moment too: the nominal cable lines meet in one point.
        assert!((planar_wrench_matrix(&w) * t).norm() < 1e-6);
    }

    #[test]
    fn nominal_cable_lines_are_concurrent() {
        let w = level_at(2.0, 1.0);
        let sv = planar_wrench_matrix(&w).svd(false, false).singular_values;
        assert!(sv[2] < 1e-12 * sv[0], "{sv}");
        let t = distribution(&w).unwrap();
        // Two cables at the bound, the others above.
        assert_eq!(
            t.iter().filter(|&&x| (x - 20_000.0).abs() < 1e-6).count(),
            2,
            "{t}"
        );
    }

    #[test]
    fn outside_the_workspace_there_is_no_distribution() {
        // Beyond the line between anchors 2 and 3 (y = 4.549): no cable pulls towards -y enough.
        assert!(distribution(&level_at(0.0, 5.0)).is_none());
    }
}
