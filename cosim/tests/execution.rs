//! Assembling runs of the fixture FMU with [`Execution`]: parameter sets in order, values read
//! after initialization, a slave of one's own in place of an FMU, the experiment's defaults, and
//! an FMU instance's saved states.

mod common;

use std::path::Path;
use std::sync::atomic::AtomicBool;

use common::{fixture_fmu, oscillator_ssd, write_ssd, C, K, M};
use cosim::execution::{Execution, Source, System, DEFAULT_STEP};
use cosim::fmu::Fmu;
use cosim::master::mock::MockSlave;
use cosim::master::{Algorithm, ParamSetting, Slave, Status, Value, VarRef};
use cosim::observe::{Observer, TimeSeries};

fn ssp(path: &Path) -> System {
    System::load(&Source::Ssp(path.to_path_buf())).unwrap()
}

/// Reads a Real of the initialized system.
fn read_real(sim: &mut cosim::master::Simulation, component: &str, variable: &str) -> f64 {
    let handle = sim.resolve(&VarRef::new(component, variable)).unwrap();
    match sim.read(&handle).unwrap() {
        Value::Real(v) => v,
        other => panic!("{component}.{variable} is {other:?}"),
    }
}

#[test]
fn parameter_sets_apply_in_order_and_the_last_value_wins() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = oscillator_ssd(dir.path(), &[("x0", 0.1)], 1.0);
    let ssv = dir.path().join("scenario.ssv");
    std::fs::write(
        &ssv,
        r#"<ssv:ParameterSet version="1.0" name="s" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssv:Parameters><ssv:Parameter name="osc.x0"><ssv:Real value="0.2"/></ssv:Parameter></ssv:Parameters>
</ssv:ParameterSet>"#,
    )
    .unwrap();
    let system = ssp(&ssd);
    for (overrides, x0) in [
        (vec![], 0.2),
        (
            vec![ParamSetting::untyped(
                VarRef::new("osc", "x0"),
                "0.3",
                "--param",
            )],
            0.3,
        ),
    ] {
        let execution = Execution::new(&system)
            .parameter_file(&ssv)
            .unwrap()
            .parameters(overrides);
        let origins: Vec<String> = execution.settings().map(|p| p.origin.clone()).collect();
        assert!(origins[0].contains("SystemStructure.ssd"), "{origins:?}");
        assert!(
            origins[1].contains("scenario.ssv: ParameterSet 's'"),
            "{origins:?}"
        );
        let mut sim = execution.build().unwrap();
        sim.initialize().unwrap();
        assert_eq!(read_real(&mut sim, "osc", "x"), x0);
    }
}

#[test]
fn a_calculated_parameter_is_read_after_initialization() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = oscillator_ssd(dir.path(), &[("k", 4.0 * K)], 1.0);
    let system = ssp(&ssd);
    let mut sim = Execution::new(&system).build().unwrap();
    sim.initialize().unwrap();
    // The damped eigenfrequency of the parameters set, sqrt(k / m - (c / 2 m)^2).
    let expected = (4.0 * K / M - (C / (2.0 * M)).powi(2)).sqrt();
    let omega_d = read_real(&mut sim, "osc", "omega_d");
    assert!(
        (omega_d - expected).abs() < 1e-12,
        "{omega_d} vs {expected}"
    );
    // The run goes on from the same initialization.
    assert_eq!(
        sim.run(&mut [], &AtomicBool::new(false)).unwrap().steps,
        200
    );
}

#[test]
fn a_slave_given_in_place_of_an_fmu_runs_in_the_system() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = fixture_fmu();
    let ssd = write_ssd(
        dir.path(),
        &[("a", &fmu), ("b", &fmu)],
        &[("a.x", "b.F")],
        &[("a", "x0", 0.1)],
        0.5,
    );
    let system = ssp(&ssd);
    // b copies its input to its output, so b.x is a.x of the same step (Gauss-Seidel).
    let copy = MockSlave::new("copy")
        .input("F")
        .output("x", None)
        .on_output(|v| v[1] = v[0]);
    let mut sim = Execution::new(&system)
        .slave("b", Box::new(copy))
        .build()
        .unwrap();
    let mut series = TimeSeries::new(["a.x", "b.x"], 1, 1000);
    sim.run(
        &mut [&mut series as &mut dyn Observer],
        &AtomicBool::new(false),
    )
    .unwrap();
    let s = series.into_series();
    assert_eq!(s.channel("a.x").unwrap(), s.channel("b.x").unwrap());
    assert_eq!(s.channel("a.x").unwrap()[0], 0.1);

    let stranger = MockSlave::new("s");
    let err = Execution::new(&system)
        .slave("nozzle", Box::new(stranger))
        .build()
        .err()
        .unwrap()
        .to_string();
    assert!(
        err.contains("a slave given in place of an FMU: no component named 'nozzle'"),
        "{err}"
    );
}

#[test]
fn the_experiment_defaults_to_the_description_and_a_single_fmu_to_its_own() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = fixture_fmu();
    let ssd = oscillator_ssd(dir.path(), &[], 2.5);
    let system = ssp(&ssd);
    let e = Execution::new(&system).experiment().unwrap();
    assert_eq!((e.start, e.stop, e.step), (0.0, 2.5, 0.005));
    let e = Execution::new(&system)
        .stop(1.0)
        .step(0.01)
        .algorithm(Algorithm::Jacobi)
        .experiment()
        .unwrap();
    assert_eq!(
        (e.stop, e.step, e.algorithm),
        (1.0, 0.01, Algorithm::Jacobi)
    );

    let alone = System::load(&Source::Fmu(fmu.clone())).unwrap();
    let names: Vec<&str> = alone.components().map(|(n, _)| n).collect();
    assert_eq!(names, ["Oscillator"]);
    let own = alone
        .components()
        .next()
        .unwrap()
        .1
        .model()
        .default_experiment;
    let e = Execution::new(&alone).experiment().unwrap();
    assert_eq!(Some(e.stop), own.stop_time, "the FMU's DefaultExperiment");
    assert_eq!(
        e.step, DEFAULT_STEP,
        "the step is the master's, not the FMU's suggestion"
    );
}

/// Steps `slave` `n` times by the fixture's step from `t` and returns (x, v).
fn advance(slave: &mut dyn Slave, t: f64, n: usize) -> [f64; 2] {
    for k in 0..n {
        slave.do_step(t + k as f64 * 0.005, 0.005).unwrap();
    }
    let mut xv = [0.0; 2];
    slave.get_real(&[1, 2], &mut xv).unwrap();
    xv
}

#[test]
fn an_fmu_instance_restores_a_saved_state_bit_for_bit() {
    let fmu = Fmu::load(&fixture_fmu()).unwrap();
    let mut osc = fmu.instantiate("osc", false).unwrap();
    osc.setup_experiment(0.0, None).unwrap();
    osc.set_real(&[7], &[0.1]).unwrap();
    osc.enter_initialization_mode().unwrap();
    osc.exit_initialization_mode().unwrap();
    advance(&mut osc, 0.0, 100);
    let saved = osc.save_state().unwrap();
    let later = advance(&mut osc, 0.5, 100);
    for _ in 0..2 {
        osc.restore_state(saved).unwrap();
        assert_eq!(
            advance(&mut osc, 0.5, 100),
            later,
            "the same steps from the same state"
        );
    }
    // A second state is independent of the first.
    let other = osc.save_state().unwrap();
    assert_ne!(other, saved);
    osc.release_state(saved).unwrap();
    let err = osc.restore_state(saved).unwrap_err();
    assert_eq!((err.call, err.status), ("fmi2SetFMUstate", Status::Error));
    assert!(err.to_string().contains("no saved state"), "{err}");
    osc.restore_state(other).unwrap();
    let [x, _] = advance(&mut osc, 1.0, 0);
    assert_eq!(x, later[0]);
    // `other` is still saved: dropping the instance frees it.
}
