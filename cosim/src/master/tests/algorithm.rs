//! Evaluation order, the two algorithms, feedback through a state, algebraic loops, the
//! communication points and parameters.

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::atomic::AtomicBool;

use super::{clock, comp, conn, exp, integrator, run, Recorder};
use crate::master::mock::{CallLog, MockSlave};
use crate::master::*;

#[test]
fn gauss_seidel_uses_outputs_of_this_step_jacobi_of_the_last() {
    // x_N = h^2 * sum of k over 1..=N (Gauss-Seidel) or over 0..N (Jacobi): 0.55 and 0.45.
    let c = [conn("clock.y", "int.u")];
    for (algorithm, expected) in [(Algorithm::GaussSeidel, 0.55), (Algorithm::Jacobi, 0.45)] {
        let (r, rec) = run(
            vec![comp("int", integrator()), comp("clock", clock())],
            &c,
            exp(1.0, 0.1, algorithm),
        );
        let stats = r.unwrap();
        assert_eq!(stats.steps, 10);
        let (t, last) = rec.rows.last().unwrap();
        assert!((t - 1.0).abs() < 1e-12);
        assert!(
            (last[0] - expected).abs() < 1e-12,
            "{algorithm:?}: x = {}",
            last[0]
        );
    }
}

#[test]
fn order_puts_the_source_before_its_consumer_whatever_the_declaration_order() {
    let log: CallLog = Rc::new(RefCell::new(Vec::new()));
    let comps = vec![
        comp("int", integrator().log_to(&log)),
        comp("clock", clock().log_to(&log)),
    ];
    let mut sim = Simulation::new(
        comps,
        &[conn("clock.y", "int.u")],
        &[],
        exp(0.2, 0.1, Algorithm::GaussSeidel),
    )
    .unwrap();
    assert_eq!(sim.order(), &[1, 0]);
    sim.run(&mut [], &AtomicBool::new(false)).unwrap();
    let steps: Vec<String> = log
        .borrow()
        .iter()
        .filter(|c| c.contains(".step"))
        .cloned()
        .collect();
    assert_eq!(
        steps,
        [
            "clock.step@0",
            "int.step@0",
            "clock.step@0.1",
            "int.step@0.1"
        ]
    );
}

#[test]
fn feedback_through_a_state_is_not_a_loop_and_breaks_at_the_non_feedthrough_slave() {
    // plant: x' = u (no feedthrough), x(0) = 1; controller: u = -2 x (feedthrough).
    let plant = MockSlave::new("plant")
        .input("u")
        .output("x", Some(&[]))
        .start(1.0)
        .on_step(|_, h, v| v[1] += v[0] * h);
    let ctrl = MockSlave::new("ctrl")
        .input("x")
        .output("u", None)
        .on_output(|v| v[1] = -2.0 * v[0]);
    let comps = vec![comp("ctrl", ctrl), comp("plant", plant)];
    let c = [conn("plant.x", "ctrl.x"), conn("ctrl.u", "plant.u")];
    let mut sim = Simulation::new(comps, &c, &[], exp(1.0, 0.01, Algorithm::GaussSeidel)).unwrap();
    assert_eq!(
        sim.order(),
        &[1, 0],
        "plant (no feedthrough) must step first"
    );
    let mut rec = Recorder::default();
    sim.run(&mut [&mut rec], &AtomicBool::new(false)).unwrap();
    // Explicit Euler of x' = -2x from 1: x_N = (1 - 2h)^N.
    let x_end = rec.rows.last().unwrap().1[1];
    assert!((x_end - 0.98f64.powi(100)).abs() < 1e-12, "x(1) = {x_end}");
}

#[test]
fn algebraic_loop_is_an_error_naming_the_variables() {
    let a = MockSlave::new("a").input("u").output("y", Some(&["u"]));
    let b = MockSlave::new("b").input("v").output("z", None);
    let c = [conn("a.y", "b.v"), conn("b.z", "a.u")];
    let err = Simulation::new(
        vec![comp("a", a), comp("b", b)],
        &c,
        &[],
        exp(1.0, 0.1, Algorithm::GaussSeidel),
    )
    .err()
    .unwrap();
    let text = err.to_string();
    assert!(matches!(err, ConfigError::AlgebraicLoop { .. }), "{text}");
    for name in ["a.y", "b.v", "b.z", "a.u"] {
        assert!(text.contains(name), "{text} lacks {name}");
    }
}

#[test]
fn declared_absence_of_feedthrough_breaks_the_loop() {
    let a = MockSlave::new("a").input("u").output("y", Some(&[]));
    let b = MockSlave::new("b").input("v").output("z", None);
    let c = [conn("a.y", "b.v"), conn("b.z", "a.u")];
    assert!(Simulation::new(
        vec![comp("a", a), comp("b", b)],
        &c,
        &[],
        exp(1.0, 0.1, Algorithm::GaussSeidel)
    )
    .is_ok());
}

#[test]
fn parameters_are_set_before_initialization() {
    let gain = MockSlave::new("g")
        .parameter("k", 1.0)
        .output("y", Some(&[]))
        .on_step(|t, h, v| v[1] = v[0] * (t + h));
    let p = ParamSetting::untyped(VarRef::new("g", "k"), "2.5", "--param");
    let mut sim = Simulation::new(
        vec![comp("g", gain)],
        &[],
        &[p],
        exp(1.0, 0.005, Algorithm::GaussSeidel),
    )
    .unwrap();
    assert_eq!(sim.steps(), 200);
    let mut rec = Recorder::default();
    let stats = sim.run(&mut [&mut rec], &AtomicBool::new(false)).unwrap();
    assert!((stats.end_time - 1.0).abs() < 1e-12);
    assert!((rec.rows.last().unwrap().1[0] - 2.5).abs() < 1e-12);
}

#[test]
fn communication_points_are_the_doubles_nearest_to_k_steps() {
    let (r, rec) = run(
        vec![comp("clock", clock())],
        &[],
        exp(10.0, 0.005, Algorithm::GaussSeidel),
    );
    assert_eq!(r.unwrap().steps, 2000);
    for (k, (t, _)) in rec.rows.iter().enumerate() {
        assert_eq!(*t, k as f64 / 200.0, "point {k}");
    }
    assert_eq!(rec.rows[1999].0.to_string(), "9.995");
}
