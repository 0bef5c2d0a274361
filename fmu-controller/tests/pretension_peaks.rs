//! Thesis recommendation 1: could another tension distribution lower the peak pre-tension?
//! Along each reference track, the least-norm distribution (4-3)-(4-9) against the one that
//! minimises the largest tension with every cable at least at the same floor: at the peak the
//! two agree, so with a given floor no distribution lowers the peak; only the floor does.
//!
//! The minimax distribution is a linear programme over the balance's null space: tensions
//! H = n1 a + n2 b (L H = 0), minimise T subject to H_i >= floor_i and H_i <= T. Its optimum is
//! at a vertex, where three of the eight constraints are active, so every triple is tried.
//! It bounds the horizontal tensions; the drum torques r_m sqrt(H^2 + V^2) differ from r_m H
//! by the cables' weight V, ten newtons against tens of kilonewtons.

use fmu_controller::nominal::Nominal;
use fmu_controller::pretension::pretension;
use fmu_controller::trajectory::{TrackKind, Trajectory};
use nalgebra::{Matrix3, RowVector3, Vector3, Vector4};

/// The least largest horizontal tension (N) of any balanced distribution at (x, y) with every
/// end tension at least `tau_min / r_m`, as the pre-tension bounds it.
fn minimax(n: &Nominal, x: f64, y: f64, tau_min: f64) -> f64 {
    let p = n.reference_pose(x, y);
    let l = n.l_hat_t(&p, &Matrix3::identity());
    let t_min = tau_min / n.r_m;
    let floor = Vector4::from_fn(|i, _| {
        let v = 0.5 * n.cable.w * (p + n.c0[i] - n.anchors[i]).norm();
        (t_min * t_min - v * v).max(0.0).sqrt()
    });
    // The null space of the 2x4 balance: the eigenvectors of L^T L of its two zero eigenvalues.
    let eig = (l.transpose() * l).symmetric_eigen();
    let mut order = [0, 1, 2, 3];
    order.sort_by(|a, b| eig.eigenvalues[*a].total_cmp(&eig.eigenvalues[*b]));
    let (n1, n2) = (
        eig.eigenvectors.column(order[0]),
        eig.eigenvectors.column(order[1]),
    );
    // Rows r . (a, b, T) >= rhs.
    let rows: Vec<(RowVector3<f64>, f64)> = (0..4)
        .flat_map(|i| {
            [
                (RowVector3::new(n1[i], n2[i], 0.0), floor[i]),
                (RowVector3::new(-n1[i], -n2[i], 1.0), 0.0),
            ]
        })
        .collect();
    let mut best = f64::INFINITY;
    for a in 0..8 {
        for b in a + 1..8 {
            for c in b + 1..8 {
                let m = Matrix3::from_rows(&[rows[a].0, rows[b].0, rows[c].0]);
                let Some(inverse) = m.try_inverse() else {
                    continue;
                };
                let z = inverse * Vector3::new(rows[a].1, rows[b].1, rows[c].1);
                let feasible = rows.iter().all(|(r, rhs)| (r * z)[0] >= rhs - 1e-6 * t_min);
                if feasible {
                    best = best.min(z[2]);
                }
            }
        }
    }
    best
}

#[test]
fn no_distribution_with_the_same_floor_lowers_the_peak_pre_tension() {
    let n = Nominal::default();
    for kind in [
        TrackKind::Spiral,
        TrackKind::Circle,
        TrackKind::Square,
        TrackKind::FullStory,
    ] {
        let track = Trajectory::new(kind, 0.5).unwrap();
        let (mut least_norm, mut least_largest) = (0.0f64, 0.0f64);
        let steps = (track.duration() / 0.02) as usize;
        for k in 0..=steps {
            let s = track.sample(k as f64 * 0.02);
            let h = pretension(&n, s.pos.x, s.pos.y, 2000.0).unwrap().horizontal;
            let m = minimax(&n, s.pos.x, s.pos.y, 2000.0);
            // The minimax is optimal for the largest tension at every point.
            assert!(
                m <= h.max() * (1.0 + 1e-9),
                "{kind:?} at {}: {m} > {h}",
                s.pos
            );
            least_norm = least_norm.max(h.max());
            least_largest = least_largest.max(m);
        }
        println!(
            "{kind:?}: peak horizontal tension {least_norm:.0} N least-norm, {least_largest:.0} N \
             minimax"
        );
        assert!(
            (least_norm - least_largest).abs() <= 1e-6 * least_norm,
            "{kind:?}: least-norm {least_norm} against minimax {least_largest}"
        );
    }
}
