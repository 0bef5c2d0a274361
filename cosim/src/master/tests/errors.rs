//! Errors: a slave's failed call, a non-finite output, the CSV flushed on failure and on
//! Ctrl-C, wiring errors that name the element, an invalid experiment.

use std::sync::atomic::AtomicBool;

use super::{clock, comp, conn, exp, integrator, run};
use crate::master::mock::MockSlave;
use crate::master::*;
use crate::observe::CsvWriter;

#[test]
fn slave_error_names_component_call_and_time_and_keeps_earlier_points() {
    let failing = integrator().fail_step_at(0.3, Status::Error);
    let (r, rec) = run(
        vec![comp("clock", clock()), comp("int", failing)],
        &[conn("clock.y", "int.u")],
        exp(1.0, 0.1, Algorithm::GaussSeidel),
    );
    let err = r.unwrap_err();
    match &err {
        RunError::Slave {
            component,
            time,
            cause,
        } => {
            assert_eq!(component, "int");
            assert!((time - 0.3).abs() < 1e-12);
            assert_eq!(cause.call, "fmi2DoStep");
            assert_eq!(cause.status, Status::Error);
        }
        other => panic!("expected a slave error, got {other}"),
    }
    assert!(err.to_string().contains("fmi2Error"), "{err}");
    let times: Vec<f64> = rec.rows.iter().map(|r| r.0).collect();
    assert_eq!(times.len(), 4, "points 0, 0.1, 0.2, 0.3: {times:?}");
    assert_eq!(rec.finished_with, Some(Some(err.to_string())));
}

#[test]
fn non_finite_output_stops_the_run_naming_the_variable() {
    let blow_up = MockSlave::new("b")
        .output("w", Some(&[]))
        .on_step(|t, _, v| v[0] = if t >= 0.45 { f64::INFINITY } else { 1.0 });
    let (r, _) = run(
        vec![comp("b", blow_up)],
        &[],
        exp(1.0, 0.1, Algorithm::Jacobi),
    );
    match r.unwrap_err() {
        RunError::NonFinite {
            component,
            variable,
            time,
            value,
        } => {
            assert_eq!((component.as_str(), variable.as_str()), ("b", "w"));
            assert!((time - 0.6).abs() < 1e-12, "t = {time}");
            assert!(value.is_infinite());
        }
        other => panic!("expected non-finite, got {other}"),
    }
}

#[test]
fn csv_is_flushed_when_a_run_fails_and_when_it_is_interrupted() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("r.csv");
    let mut csv = CsvWriter::create(&path, None).unwrap();
    let comps = vec![comp("clock", clock().fail_step_at(0.2, Status::Fatal))];
    let mut sim = Simulation::new(comps, &[], &[], exp(1.0, 0.1, Algorithm::GaussSeidel)).unwrap();
    assert!(sim.run(&mut [&mut csv], &AtomicBool::new(false)).is_err());
    let text = std::fs::read_to_string(&path).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines, ["time,clock.y", "0.0,0.0", "0.1,0.1", "0.2,0.2"]);

    let mut csv = CsvWriter::create(&path, None).unwrap();
    let mut sim = Simulation::new(
        vec![comp("clock", clock())],
        &[],
        &[],
        exp(1.0, 0.1, Algorithm::GaussSeidel),
    )
    .unwrap();
    let err = sim
        .run(&mut [&mut csv], &AtomicBool::new(true))
        .unwrap_err();
    assert!(
        matches!(err, RunError::Interrupted { time } if time == 0.0),
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        "time,clock.y\n0.0,0.0\n"
    );
}

#[test]
fn wiring_errors_name_the_element() {
    let sys = || {
        vec![
            comp("clock", clock()),
            comp(
                "int",
                integrator().variable("n", VarType::Integer, Causality::Input),
            ),
        ]
    };
    let e = exp(1.0, 0.1, Algorithm::GaussSeidel);
    let check = |c: &[Connection], p: &[ParamSetting], want: &[&str]| {
        let text = Simulation::new(sys(), c, p, e).err().unwrap().to_string();
        for w in want {
            assert!(text.contains(w), "'{text}' lacks '{w}'");
        }
    };
    check(
        &[conn("clokc.y", "int.u")],
        &[],
        &["clokc", "connection clokc.y -> int.u"],
    );
    check(&[conn("clock.q", "int.u")], &[], &["no variable 'q'"]);
    check(
        &[conn("int.u", "clock.y")],
        &[],
        &["int.u has causality input, expected output"],
    );
    check(
        &[conn("clock.y", "int.n")],
        &[],
        &["type mismatch", "Real", "Integer"],
    );
    check(
        &[conn("clock.y", "int.u"), conn("int.x", "int.u")],
        &[],
        &["already connected"],
    );
    let param =
        |var: &str, value: &str| ParamSetting::untyped(VarRef::new("int", var), value, "--param");
    check(
        &[],
        &[param("gain", "1")],
        &["--param", "no variable 'gain'"],
    );
    check(
        &[],
        &[param("x", "1")],
        &["causality output, expected parameter or input"],
    );
    check(
        &[],
        &[param("u", "fast")],
        &["'fast' is not a valid Real for int.u"],
    );
    check(&[], &[param("n", "1.5")], &["not a valid Integer"]);
}

#[test]
fn invalid_experiment_is_rejected() {
    for (stop, step) in [(1.0, 0.0), (1.0, -0.1), (f64::NAN, 0.1), (-1.0, 0.1)] {
        assert!(matches!(
            Simulation::new(
                vec![comp("clock", clock())],
                &[],
                &[],
                exp(stop, step, Algorithm::Jacobi)
            ),
            Err(ConfigError::Experiment(_))
        ));
    }
}
