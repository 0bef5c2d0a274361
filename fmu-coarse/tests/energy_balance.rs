//! Energy balance: with f_m = 0, no structural damping, no wind and constant torques,
//! the change of the stored energy equals the work of the torques plus the work of the model's
//! other non-potential terms (the moving crane tip and the drum-catenary coupling of (3-6)).

use fmu_coarse::dynamics::{evaluate, Inputs, State, N};
use fmu_coarse::energy::{energy, powers};
use fmu_coarse::params::Params;
use fmu_coarse::setup::setup;
use nalgebra::SVector;
use printer_physics::integrate::rk4;
use std::convert::Infallible;

/// State plus the work integrals of the torques, the crane tip and the coupling.
type Augmented = SVector<f64, { N + 3 }>;

fn split(y: &Augmented) -> State<f64> {
    State::from_fn(|i, _| y[i])
}

#[test]
fn stored_energy_changes_by_the_work_of_the_non_potential_terms() {
    let p = Params {
        f_m: 0.0,
        structural_damping: 0.0,
        phi_start: 0.05,
        theta_start: -0.04,
        psi_start: 0.03,
        ..Params::default()
    };
    let s = setup(&p).unwrap();
    let plant = &s.plant;
    // Constant, unequal torques: the unit wanders off the origin and the drums turn.
    let tau = [2100.0, 1900.0, 2300.0, 1800.0];
    let inp = Inputs {
        tau,
        wind: [0.0; 2],
    };
    let mut f = |_t: f64, y: &Augmented| {
        let x = split(y);
        let rate = evaluate(plant, &x, &inp).rate;
        let pw = powers(plant, &x, &inp);
        // Nothing else may do work in this setting.
        assert!(pw.friction == 0.0 && pw.structural == 0.0 && pw.wind == 0.0);
        Ok::<_, Infallible>(Augmented::from_fn(|i, _| match i {
            i if i < N => rate[i],
            i if i == N => pw.torque,
            i if i == N + 1 => pw.crane_tip,
            _ => pw.coupling,
        }))
    };
    let mut y = Augmented::from_fn(|i, _| if i < N { s.start[i] } else { 0.0 });
    let e0 = energy(plant, &s.start);
    // RK4's own energy error falls as dt^5 here: at 0.1 ms it is far below the tolerance.
    let dt = 1e-4;
    for k in 0..100_000 {
        let Ok(next) = rk4(&mut f, k as f64 * dt, &y, dt);
        y = next;
    }
    let x = split(&y);
    let e1 = energy(plant, &x);
    let (w_tau, w_tip, w_coupling) = (y[N], y[N + 1], y[N + 2]);
    let change = e1.total() - e0.total();
    // The scale: the energy that moved, kinetic plus elastic, over the run.
    let scale = w_tau.abs() + e0.kinetic + e0.cables + e0.crane;
    let imbalance = change - w_tau - w_tip - w_coupling;
    assert!(
        imbalance.abs() < 1e-6 * scale,
        "dE {change} J, torque work {w_tau} J, crane tip {w_tip} J, coupling {w_coupling} J: off by {imbalance:e} J of {scale} J"
    );
    // The coupling term is real work, far above the balance's accuracy: hiding it fails.
    assert!(
        w_coupling.abs() > 1e-4 * scale,
        "coupling work {w_coupling} J"
    );
    assert!(
        x[0].abs() > 0.01,
        "the unit should have moved: x = {}",
        x[0]
    );
}
