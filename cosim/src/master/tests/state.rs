//! Saving and restoring a slave's state, and reading variables by name after initialization.

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::atomic::AtomicBool;

use super::{comp, exp, integrator};
use crate::master::mock::{CallLog, MockSlave};
use crate::master::*;

/// Steps `slave` from `t` by `h` `n` times and returns its Real value of reference `vr`.
fn advance(slave: &mut dyn Slave, t: f64, h: f64, n: usize, vr: u32) -> f64 {
    for k in 0..n {
        slave.do_step(t + k as f64 * h, h).unwrap();
    }
    let mut x = [0.0];
    slave.get_real(&[vr], &mut x).unwrap();
    x[0]
}

#[test]
fn a_restored_state_steps_to_the_same_values_again_until_it_is_released() {
    // x' = u with u = 2: x grows by 2 h per step.
    let mut s = integrator();
    s.set_real(&[0], &[2.0]).unwrap();
    let x1 = advance(&mut s, 0.0, 0.1, 3, 1);
    assert!((x1 - 0.6).abs() < 1e-12, "x = {x1}");
    let saved = s.save_state().unwrap();
    let x2 = advance(&mut s, 0.3, 0.1, 4, 1);
    assert!((x2 - 1.4).abs() < 1e-12, "x = {x2}");
    for _ in 0..2 {
        s.restore_state(saved).unwrap();
        let mut x = [0.0];
        s.get_real(&[1], &mut x).unwrap();
        assert_eq!(x[0], x1, "back at the saved point");
        assert_eq!(advance(&mut s, 0.3, 0.1, 4, 1), x2, "the same steps again");
    }
    s.release_state(saved).unwrap();
    let err = s.restore_state(saved).unwrap_err();
    assert_eq!((err.call, err.status), ("fmi2SetFMUstate", Status::Error));
    assert!(s.release_state(saved).is_err(), "released once only");
}

#[test]
fn states_are_independent_of_each_other() {
    let mut s = MockSlave::new("p").parameter("k", 1.0);
    let one = s.save_state().unwrap();
    s.set_real(&[0], &[5.0]).unwrap();
    let five = s.save_state().unwrap();
    assert_ne!(one, five);
    let read = |s: &mut MockSlave| {
        let mut k = [0.0];
        s.get_real(&[0], &mut k).unwrap();
        k[0]
    };
    s.restore_state(one).unwrap();
    assert_eq!(read(&mut s), 1.0);
    s.release_state(one).unwrap();
    s.restore_state(five).unwrap();
    assert_eq!(read(&mut s), 5.0);
}

#[test]
fn any_variable_reads_after_initialization_and_strings_are_refused() {
    // `twice` is what the slave computes from its parameter at initialization.
    let log: CallLog = Rc::new(RefCell::new(Vec::new()));
    let slave = MockSlave::new("g")
        .log_to(&log)
        .parameter("k", 1.5)
        .variable("twice", VarType::Real, Causality::CalculatedParameter)
        .variable("n", VarType::Integer, Causality::Parameter)
        .variable("on", VarType::Boolean, Causality::Parameter)
        .start(1.0)
        .variable("label", VarType::String, Causality::Parameter)
        .on_output(|v| v[1] = 2.0 * v[0]);
    let setting = ParamSetting::untyped(VarRef::new("g", "k"), "4", "--param");
    let mut sim = Simulation::new(
        vec![comp("g", slave)],
        &[],
        &[setting],
        exp(1.0, 0.1, Algorithm::GaussSeidel),
    )
    .unwrap();
    sim.initialize().unwrap();
    let read = |sim: &mut Simulation, var: &str| {
        let h = sim.resolve(&VarRef::new("g", var)).unwrap();
        sim.read(&h).unwrap()
    };
    assert_eq!(read(&mut sim, "twice"), Value::Real(8.0));
    assert_eq!(read(&mut sim, "n"), Value::Integer(0));
    assert_eq!(read(&mut sim, "on"), Value::Boolean(true));
    let refused = |var: &str| sim.resolve(&VarRef::new("g", var)).unwrap_err().to_string();
    assert!(
        refused("label").contains("g.label is String"),
        "{}",
        refused("label")
    );
    assert!(refused("gain").contains("reading g.gain: component 'g' has no variable 'gain'"));
    let other = sim.resolve(&VarRef::new("h", "k")).unwrap_err().to_string();
    assert!(other.contains("no component named 'h'"), "{other}");
    // The run starts from the initialized state and does not initialize again.
    let stats = sim.run(&mut [], &AtomicBool::new(false)).unwrap();
    assert_eq!(stats.steps, 10);
    let calls = log.borrow();
    let count = |call: &str| calls.iter().filter(|c| *c == call).count();
    assert_eq!(
        (count("g.setup"), count("g.enter_init")),
        (1, 1),
        "{calls:?}"
    );
    assert_eq!(
        calls.iter().filter(|c| c.starts_with("g.step@")).count(),
        10
    );
}
