//! The default internal step (2.5 ms, two RK4 steps per communication step) against a ten
//! times finer one on a lively motion: leg forces 20 % off the holding forces, a moving start.

use fmu_fine::integrate::{advance, State};
use fmu_fine::params::{Params, DEFAULT_SUBSTEP};
use nalgebra::{Vector3, Vector6};
use printer_physics::platform::{base_points, nominal_plate_pose, BasePose};
use printer_physics::platform_dynamics::{holding_forces, Base};

#[test]
fn default_substep_agrees_with_a_ten_times_finer_one() {
    let params = Params::default();
    let geometry = params.geometry;
    let plant = params.plant();
    let pose = BasePose::default();
    let a = base_points(&geometry, &pose);
    let base = Base {
        points: a,
        velocities: [Vector3::new(0.01, 0.0, 0.0); 6],
    };
    let q0 = nominal_plate_pose(&geometry, &pose);
    let f = holding_forces(&plant, &a, &q0)
        .unwrap()
        .component_mul(&Vector6::new(1.2, 0.8, 1.1, 0.9, 1.2, 1.0));
    let start = State {
        q: q0,
        qd: Vector6::new(0.1, -0.05, 0.02, 0.3, -0.2, 0.4),
    };
    let (mut coarse, mut fine) = (start, start);
    let mut worst = 0.0f64;
    for _ in 0..100 {
        coarse = advance(&plant, &base, &f, &coarse, 0.005, DEFAULT_SUBSTEP).unwrap();
        fine = advance(&plant, &base, &f, &fine, 0.005, DEFAULT_SUBSTEP / 10.0).unwrap();
        worst = worst.max((coarse.q - fine.q).amax());
    }
    let travel = (fine.q - q0).amax();
    println!("largest difference over 0.5 s: {worst:.2e} (travel {travel:.3})");
    assert!(travel > 0.01, "the motion must be lively: {travel}");
    assert!(worst < 1e-9, "difference {worst:e}");
}
