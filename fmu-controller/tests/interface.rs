//! SPEC 7's interface: the names, causalities and units of the controller's variables; its
//! inputs are the Sensors FMU's outputs (the instruments' readings and their time stamps) and
//! nothing of the plants reaches it unmeasured in the printer system; and no output depends
//! on an input of the same instant (a sampled controller: its commands act from the next
//! communication point).

mod common;

use common::{Fmu, STEP};
use cosim::ssp::SystemDescription;
use fmi_export::{Causality, Status, Variable};
use fmu_controller::trajectory::{TrackKind, Trajectory};
use fmu_controller::Controller;
use fmu_sensors::Sensors;

fn find<'a>(vars: &'a [Variable], name: &str) -> &'a Variable {
    vars.iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

/// Each `(name, unit)` of `expected` is declared with `causality` and that unit.
fn assert_declared(vars: &[Variable], expected: &[(String, &str)], causality: Causality) {
    for (name, unit) in expected {
        let v = find(vars, name);
        assert_eq!((v.causality, v.unit), (causality, Some(*unit)), "{name}");
    }
}

fn indexed(prefix: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{prefix}_{i}")).collect()
}

#[test]
fn spec_7_names_have_their_causality_and_unit() {
    let c = Fmu::<Controller>::new(None);
    let vars = c.inst.table().variables();
    let mut outputs: Vec<(String, &str)> =
        indexed("tau", 4).into_iter().map(|n| (n, "N.m")).collect();
    outputs.extend(indexed("f", 6).into_iter().map(|n| (n, "N")));
    for prefix in ["tau_pre", "tau_ff", "tau_pi", "tau_hinf"] {
        outputs.extend(indexed(prefix, 4).into_iter().map(|n| (n, "N.m")));
    }
    for n in ["x_ref", "y_ref", "e_A", "e_B"] {
        outputs.push((n.to_owned(), "m"));
    }
    for axis in ["dx", "dy"] {
        let identified = indexed(&format!("anchor_{axis}_hat"), 4);
        outputs.extend(identified.into_iter().map(|n| (n, "m")));
    }
    assert_declared(vars, &outputs, Causality::Output);
    let mut inputs: Vec<(String, &str)> = Vec::new();
    for n in ["x_A", "y_A", "z_A", "x_B", "y_B", "z_B"] {
        inputs.push((format!("{n}_meas"), "m"));
    }
    for n in ["phi_A", "theta_A", "psi_A", "alpha_B", "beta_B", "zeta_B"] {
        inputs.push((format!("{n}_meas"), "rad"));
    }
    inputs.extend(
        indexed("phi_m", 4)
            .into_iter()
            .map(|n| (n + "_meas", "rad")),
    );
    inputs.extend(
        indexed("tension", 4)
            .into_iter()
            .map(|n| (n + "_meas", "N")),
    );
    for n in [
        "tracker_A_stamp",
        "tracker_B_stamp",
        "encoder_stamp",
        "loadcell_stamp",
        "frame_time",
    ] {
        inputs.push((n.to_owned(), "s"));
    }
    assert_declared(vars, &inputs, Causality::Input);
    for name in [
        "trajectory",
        "speed",
        "enable_hinf",
        "enable_ff",
        "enable_pi",
        "enable_fine",
        "kp_A",
        "ki_A",
        "kp_B_x",
        "ki_B_zeta",
        "estimator_bandwidth_A",
        "estimator_bandwidth_B",
        "estimator_bandwidth_drum",
    ] {
        assert_eq!(find(vars, name).causality, Causality::Parameter, "{name}");
    }
    assert_eq!(find(vars, "speed").range, Some((0.05, 0.5)));
    // And the extruder's command, a Boolean.
    assert_eq!(find(vars, "printing").causality, Causality::Output);
    let count = |causality| vars.iter().filter(|v| v.causality == causality).count();
    assert_eq!(count(Causality::Output), outputs.len() + 1);
    // Nothing else comes in: no plant state, no velocity, no wind force.
    assert_eq!(count(Causality::Input), inputs.len());
    let names = c.inst.table();
    for gone in ["x_A", "omega_m_1", "vx_B", "F_wind_x", "fine_pi_sampled"] {
        assert!(names.by_name(gone).is_none(), "{gone} is still declared");
    }
}

#[test]
fn every_input_is_a_sensors_output_of_the_same_unit() {
    let c = Fmu::<Controller>::new(None);
    let sensors = Fmu::<Sensors>::new(None);
    let mut n = 0;
    for v in c.inst.table().variables() {
        if v.causality != Causality::Input {
            continue;
        }
        let out = find(sensors.inst.table().variables(), &v.name);
        assert_eq!(
            (out.causality, out.unit),
            (Causality::Output, v.unit),
            "{}",
            v.name
        );
        n += 1;
    }
    assert_eq!(
        n, 25,
        "two poses, drums, tensions, four stamps and the frame time"
    );
}

#[test]
fn in_the_printer_system_every_input_comes_from_the_sensors_and_is_connected() {
    let file = common::root().join("systems/printer.ssd");
    let system = SystemDescription::load(&file).expect("the printer system");
    let c = Fmu::<Controller>::new(None);
    let inputs: Vec<&str> = c
        .inst
        .table()
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.name.as_str())
        .collect();
    let into_controller: Vec<_> = system
        .connections
        .iter()
        .filter(|w| w.to.component == "Controller")
        .collect();
    for w in &into_controller {
        assert_eq!(
            (w.from.component.as_str(), &w.from.variable),
            ("Sensors", &w.to.variable),
            "{} -> Controller.{}",
            w.from.component,
            w.to.variable
        );
    }
    for input in inputs {
        let wired = into_controller.iter().filter(|w| w.to.variable == input);
        assert_eq!(wired.count(), 1, "Controller.{input}");
    }
}

#[test]
fn no_output_depends_on_an_input_of_the_same_instant() {
    let mut c = common::controller("square", 0.3, &[]);
    let vars = c.inst.table().variables().to_vec();
    for v in vars.iter().filter(|v| v.causality == Causality::Output) {
        assert!(
            v.depends_on.is_empty(),
            "{} depends on {:?}",
            v.name,
            v.depends_on
        );
    }
    // And it does not: after a step, the outputs are the commands that step issued, whatever
    // the inputs are set to before the next.
    let watched: Vec<String> = ["tau_1", "tau_4", "f_2", "f_6", "e_A", "e_B", "x_ref"]
        .map(String::from)
        .to_vec();
    let frame = |t: f64, offset: f64| {
        [
            ("x_A_meas", 0.002 + offset),
            ("y_B_meas", -0.001 + offset),
            ("phi_m_2_meas", 0.01 + offset),
            ("tension_3_meas", 2.0e4 + 1e3 * offset),
            ("tracker_A_stamp", t),
            ("tracker_B_stamp", t),
            ("encoder_stamp", t),
            ("loadcell_stamp", t),
            ("frame_time", t),
        ]
    };
    for k in 0..10 {
        let t = k as f64 * STEP;
        assert_eq!(c.set_reals(&frame(t, 0.0)), Status::Ok);
        assert!(
            c.inst.do_step(t, STEP) <= Status::Warning,
            "{}",
            c.log.text()
        );
        let issued: Vec<f64> = watched.iter().map(|n| c.get(n)).collect();
        assert_eq!(c.set_reals(&frame(t + STEP, 0.01)), Status::Ok);
        let later: Vec<f64> = watched.iter().map(|n| c.get(n)).collect();
        assert_eq!(issued, later, "step {k}");
    }
}

#[test]
fn track_duration_is_the_reference_tracks_at_the_set_speed() {
    let vars = Fmu::<Controller>::new(None);
    let v = find(vars.inst.table().variables(), "track_duration");
    assert_eq!(
        (v.causality, v.unit),
        (Causality::CalculatedParameter, Some("s"))
    );
    for (track, kind, speed) in [
        ("circle", TrackKind::Circle, 0.3),
        ("square", TrackKind::Square, 0.5),
    ] {
        let mut c = common::controller(track, speed, &[]);
        let expected = Trajectory::new(kind, speed).unwrap().duration();
        assert_eq!(c.get("track_duration"), expected, "{track} at {speed} m/s");
    }
}
