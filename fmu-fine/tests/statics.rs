//! Statics: inverse-statics leg forces hold the plate, and a tilted base moves the equilibrium
//! the way the geometry predicts.

use fmu_fine::integrate::{advance, State};
use fmu_fine::params::Params;
use nalgebra::{Vector3, Vector6};
use printer_physics::platform::{base_points, nominal_plate_pose, relative_pose, BasePose};
use printer_physics::platform_dynamics::{holding_forces, Base, Plant};

fn settle(
    plant: &Plant,
    a: [Vector3<f64>; 6],
    f: &Vector6<f64>,
    mut s: State,
    seconds: f64,
) -> State {
    let base = Base {
        points: a,
        velocities: [Vector3::zeros(); 6],
    };
    for _ in 0..(seconds / 0.005).round() as usize {
        s = advance(plant, &base, f, &s, 0.005, Params::default().max_substep).unwrap();
    }
    s
}

#[test]
fn holding_forces_keep_the_plate_still() {
    let params = Params::default();
    let plant = params.plant();
    let geometry = params.geometry;
    let pose = BasePose {
        position: Vector3::new(1.0, -0.5, 0.0),
        psi: 0.2,
        ..BasePose::default()
    };
    let a = base_points(&geometry, &pose);
    let q0 =
        nominal_plate_pose(&geometry, &pose) + Vector6::new(0.02, -0.03, 0.01, 0.05, -0.04, 0.1);
    let f = holding_forces(&plant, &a, &q0).unwrap();
    // The legs carry the plate and their own weight: the vertical forces add up to it.
    let total_weight = (params.m_b + 6.0 * (params.m_1 + params.m_2)) * params.g;
    println!(
        "holding forces {:.3?} N (total weight {total_weight:.2} N)",
        f.as_slice()
    );
    let end = settle(
        &plant,
        a,
        &f,
        State {
            q: q0,
            qd: Vector6::zeros(),
        },
        5.0,
    );
    let drift = (end.q - q0).fixed_rows::<3>(0).amax();
    println!(
        "drift over 5 s: {drift:.2e} m, {:.2e} rad",
        (end.q - q0).fixed_rows::<3>(3).amax()
    );
    assert!(drift < 1e-9, "drift {drift:e} m");
    assert!((end.q - q0).fixed_rows::<3>(3).amax() < 1e-9);
}

#[test]
fn a_tilted_base_moves_the_equilibrium_with_it() {
    // The base tilts by 5 degrees about X; the legs switch to the forces that hold the plate at
    // its nominal pose under the tilted base. The plate must travel there: its centre swings
    // about the unit's centre of mass by 5 degrees on the radius h_A/2 + h_AB + h_B/2 = 0.94 m,
    // so Qx(5 deg) (0, 0, -0.94) puts it 0.94 sin 5 deg = 0.0819 m along +Y and
    // 0.94 (1 - cos 5 deg) = 3.6 mm higher, tilted by the same 5 degrees.
    let params = Params::default();
    let plant = params.plant();
    let geometry = params.geometry;
    let level = BasePose::default();
    let tilted = BasePose {
        phi: 5f64.to_radians(),
        ..level
    };
    let start = nominal_plate_pose(&geometry, &level);
    let target = nominal_plate_pose(&geometry, &tilted);
    let radius = 0.5 * geometry.h_a + geometry.h_ab + 0.5 * geometry.h_b;
    let phi = 5f64.to_radians();
    let predicted = Vector3::new(0.0, radius * phi.sin(), radius * (1.0 - phi.cos()));
    let a = base_points(&geometry, &tilted);
    let f = holding_forces(&plant, &a, &target).unwrap();
    // At the predicted pose the plate rests: the prediction is an equilibrium of the plant.
    let rest = settle(
        &plant,
        a,
        &f,
        State {
            q: target,
            qd: Vector6::zeros(),
        },
        5.0,
    );
    let rest_drift = (rest.q - target).amax();
    assert!(
        rest_drift < 1e-9,
        "drift at the tilted equilibrium {rest_drift:e}"
    );
    // From the old pose the plate travels there; the swing modes are lightly damped (the legs
    // damp the plate's 1 kg m^2 tilt through 0.12 m lever arms), so after 20 s a little of the
    // travel is left, most of it in the tilt, the slowest.
    let end = settle(
        &plant,
        a,
        &f,
        State {
            q: start,
            qd: Vector6::zeros(),
        },
        20.0,
    );
    let moved = (end.q - start).fixed_rows::<3>(0).into_owned();
    println!(
        "equilibrium moved by {:.6?} m, predicted {:.6?} m; tilt {:.6} rad; rest drift {rest_drift:.1e}",
        moved.as_slice(),
        predicted.as_slice(),
        end.q[3]
    );
    assert!((moved - predicted).amax() < 1e-4, "moved {moved:?}");
    assert!((end.q[3] - phi).abs() < 2e-3);
    assert!(
        relative_pose(&geometry, &tilted, &end.q)
            .fixed_rows::<3>(0)
            .amax()
            < 1e-4
    );
}

#[test]
fn holding_forces_balance_the_plate_weight_by_newton_euler() {
    // With massless legs the leg forces alone carry the plate: the wrench map (3-63) of the
    // forces from the Lagrangian must be (0, 0, m_B g) and zero moment about the plate centre.
    let params = Params::default();
    let geometry = params.geometry;
    let plant = Plant {
        masses: printer_physics::platform_energy::Masses {
            m_1: 0.0,
            m_2: 0.0,
            ..params.masses()
        },
        ..params.plant()
    };
    let pose = BasePose {
        phi: 0.03,
        theta: -0.02,
        ..BasePose::default()
    };
    let a = base_points(&geometry, &pose);
    let q = nominal_plate_pose(&geometry, &pose) + Vector6::new(0.05, -0.04, 0.02, 0.1, 0.08, -0.1);
    let f = holding_forces(&plant, &a, &q).unwrap();
    let wrench = printer_physics::platform::wrench_map(&a, &plant.b0, &q) * f;
    let expected = Vector6::new(0.0, 0.0, params.m_b * params.g, 0.0, 0.0, 0.0);
    println!("wrench of the holding forces {:.6?}", wrench.as_slice());
    assert!((wrench - expected).amax() < 1e-12, "{wrench:?}");
}
