//! Mirrored start poses give mirrored trajectories: the site and the anchors are
//! symmetric about both axes, so mirroring x (anchors 1<->4, 2<->3) maps
//! (x, y, z, phi, theta, psi) to (-x, y, z, phi, -theta, -psi), and mirroring y (anchors 1<->2,
//! 3<->4) maps it to (x, -y, z, -phi, theta, -psi): Qz(-psi) Qx(phi) Qy(-theta) = M Q_A M for
//! M = diag(-1, 1, 1).

mod common;

use common::{plant, run};
use fmu_coarse::dynamics::{State, DRUM, VEL};
use fmu_coarse::params::Params;
use fmu_coarse::wind::force;

struct Mirror {
    /// Sign of x, y, z, phi, theta, psi under the mirror.
    sign: [f64; 6],
    /// Drum i of the mirrored run is drum perm[i] of the original.
    perm: [usize; 4],
}

const MIRROR_X: Mirror = Mirror {
    sign: [-1.0, 1.0, 1.0, 1.0, -1.0, -1.0],
    perm: [3, 2, 1, 0],
};
const MIRROR_Y: Mirror = Mirror {
    sign: [1.0, -1.0, 1.0, -1.0, 1.0, -1.0],
    perm: [1, 0, 3, 2],
};

fn trajectory(
    start: [f64; 5],
    tau: impl Fn(f64) -> [f64; 4],
    wind_dir: f64,
    mirror: Option<&Mirror>,
) -> Vec<State<f64>> {
    let mut p = Params::default();
    [
        p.x_start,
        p.y_start,
        p.phi_start,
        p.theta_start,
        p.psi_start,
    ] = start;
    let s = plant(&p);
    let drag = s.plant.drag;
    let perm = mirror.map(|m| m.perm).unwrap_or([0, 1, 2, 3]);
    let mut out = Vec::new();
    run(
        &s,
        &s.start,
        1000,
        5e-4,
        |t| {
            let u = tau(t);
            perm.map(|j| u[j])
        },
        |t| force(drag, 9.0 + (0.7 * t).sin(), wind_dir),
        |_, x| out.push(*x),
    );
    out
}

fn check(m: &Mirror, wind_dir: [f64; 2]) {
    let start = [1.0, 0.5, 0.02, 0.03, 0.04];
    let mirrored = [
        start[0] * m.sign[0],
        start[1] * m.sign[1],
        start[2] * m.sign[3],
        start[3] * m.sign[4],
        start[4] * m.sign[5],
    ];
    let tau = |t: f64| {
        [
            2100.0 + 200.0 * (3.0 * t).sin(),
            2050.0,
            2200.0 - 150.0 * (2.0 * t).cos(),
            1950.0,
        ]
    };
    let a = trajectory(start, tau, wind_dir[0], None);
    let b = trajectory(mirrored, tau, wind_dir[1], Some(m));
    let mut worst: f64 = 0.0;
    for (xa, xb) in a.iter().zip(&b) {
        for j in 0..6 {
            worst = worst.max((xa[j] * m.sign[j] - xb[j]).abs());
            worst = worst.max((xa[VEL + j] * m.sign[j] - xb[VEL + j]).abs());
        }
        for i in 0..4 {
            worst = worst.max((xa[DRUM + m.perm[i]] - xb[DRUM + i]).abs());
        }
    }
    let (first, last) = (a[0], a.last().unwrap());
    let travel = (last[0] - first[0]).hypot(last[1] - first[1]);
    assert!(worst < 1e-9, "mirror broken by {worst:e}");
    assert!(travel > 0.1, "the run should go somewhere: {travel} m");
}

#[test]
fn mirrored_in_x_gives_the_mirrored_trajectory() {
    // Wind from alpha has F_x = F sin(alpha): mirrored in x it comes from -alpha.
    check(&MIRROR_X, [0.6, -0.6]);
}

#[test]
fn mirrored_in_y_gives_the_mirrored_trajectory() {
    // F_y = F cos(alpha): mirrored in y it comes from pi - alpha.
    check(&MIRROR_Y, [0.6, std::f64::consts::PI - 0.6]);
}
