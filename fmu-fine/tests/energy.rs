//! Energy conservation: no damping, no leg forces, a fixed base.
//!
//! The plate starts tilted and moving and falls under gravity with its legs sliding freely; the
//! Lagrangian system conserves T + V exactly, so the drift measures the integrator and the
//! consistency of the differentiated equations with the energies.

use fmu_fine::integrate::{advance, State};
use fmu_fine::params::Params;
use nalgebra::{Vector3, Vector6};
use printer_physics::platform::{base_points, nominal_plate_pose, BasePose};
use printer_physics::platform_dynamics::{energy, Base};
use printer_physics::platform_energy::kinetic;

#[test]
fn total_energy_is_conserved_over_five_seconds() {
    let params = Params {
        f_p: 0.0,
        ..Params::default()
    };
    let geometry = params.geometry;
    let plant = params.plant();
    let a = base_points(&geometry, &BasePose::default());
    let base = Base {
        points: a,
        velocities: [Vector3::zeros(); 6],
    };
    let q0 = nominal_plate_pose(&geometry, &BasePose::default())
        + Vector6::new(0.03, -0.02, 0.01, 0.12, -0.08, 0.05);
    // Moving upwards first, so that the plate stays within a few metres over the 5 s.
    let qd0 = Vector6::new(0.2, -0.1, 12.0, 0.8, -0.5, 1.2);
    let mut s = State { q: q0, qd: qd0 };
    let e0 = energy(&plant, &a, &s.q, &s.qd);
    let mut worst: f64 = 0.0;
    let mut largest_kinetic: f64 = 0.0;
    let f = Vector6::zeros();
    for _ in 0..1000 {
        s = advance(&plant, &base, &f, &s, 0.005, 1e-3).unwrap();
        worst = worst.max((energy(&plant, &a, &s.q, &s.qd) - e0).abs());
        largest_kinetic = largest_kinetic.max(kinetic(&plant.masses, &a, &plant.b0, &s.q, &s.qd));
    }
    let relative = worst / largest_kinetic;
    println!("energy drift {worst:.3e} J over 5 s, relative to the largest kinetic energy {largest_kinetic:.1} J: {relative:.3e}");
    assert!(relative < 1e-8, "relative energy drift {relative:e}");
}
