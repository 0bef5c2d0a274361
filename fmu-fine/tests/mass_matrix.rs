//! The mass matrix from automatic differentiation: symmetric positive definite over the
//! workspace, and the quadratic form of the kinetic energy it came from.

mod common;

use common::{random_poses, Stream};
use fmu_fine::params::Params;
use nalgebra::{Const, SVector, Vector6};
use num_dual::{Derivative, HyperDualSVec64};

use printer_physics::platform_dynamics::terms;
use printer_physics::platform_energy::kinetic;

type Hessian = HyperDualSVec64<6, 6>;

#[test]
fn mass_matrix_is_symmetric_positive_definite_over_the_workspace() {
    let params = Params::default();
    let geometry = params.geometry;
    let plant = params.plant();
    let mut r = Stream(0x9e37_79b9_7f4a_7c15);
    let deg = 10f64.to_radians();
    let (mut worst_asymmetry, mut worst_hessian) = (0.0f64, 0.0f64);
    let (mut smallest_eigen, mut worst_form) = (f64::INFINITY, 0.0f64);
    for _ in 0..200 {
        // Random base and plate poses, random rates.
        let (_, a, q) = random_poses(&mut r, &geometry);
        let qd = Vector6::from_fn(|_, _| r.next());
        let m = terms(&plant, &a, &q, &qd).mass;
        // Independently: the Hessian of T in q' by hyper-dual numbers.
        let q_h = q.map(Hessian::from_re);
        let qd_h: Vector6<Hessian> = Vector6::from_fn(|k, _| {
            let e = SVector::<f64, 6>::from_fn(|i, _| f64::from(u8::from(i == k)));
            Hessian::new(
                qd[k],
                Derivative::some(e),
                Derivative::some(e.transpose()),
                Derivative::none(),
            )
        });
        let hessian = kinetic(&plant.masses, &a, &plant.b0, &q_h, &qd_h)
            .eps1eps2
            .unwrap_generic(Const::<6>, Const::<6>);
        worst_hessian = worst_hessian.max((m - hessian).amax() / m.amax());
        worst_asymmetry = worst_asymmetry.max((hessian - hessian.transpose()).amax() / m.amax());
        smallest_eigen = smallest_eigen.min(m.symmetric_eigenvalues().min());
        let t = kinetic(&plant.masses, &a, &plant.b0, &q, &qd);
        worst_form = worst_form.max((0.5 * qd.dot(&(m * qd)) - t).abs() / t);
    }
    println!("hyper-dual Hessian: difference {worst_hessian:.2e}, asymmetry {worst_asymmetry:.2e}; smallest eigenvalue {smallest_eigen:.4}, quadratic form {worst_form:.2e}");
    assert!(worst_hessian < 1e-13 && worst_asymmetry < 1e-14);
    // The legs add a positive semi-definite part to the plate's own mass matrix, whose smallest
    // eigenvalue is min(m_B, I_B (1 - |sin beta|)) for I_B = 1 (the Euler-angle rate map loses
    // rank as beta nears 90 degrees); |beta| stays below 10 degrees + 0.05 rad here.
    let bound = 1.0 - (deg + 0.05).sin();
    assert!(
        smallest_eigen > bound,
        "smallest eigenvalue {smallest_eigen} below {bound}"
    );
    assert!(worst_form < 1e-13);
}
