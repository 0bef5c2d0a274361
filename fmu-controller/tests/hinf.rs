//! The H-infinity controller file: a small controller written in the documented format runs
//! exactly as its equations say, and malformed files are refused with the rule they break.

mod common;

use std::path::Path;

use common::{Fmu, STEP};
use fmi_export::Status;
use fmu_controller::Controller;
use hinf_file::HinfFile;
use serde_json::{json, Value};

/// A one-state controller: x[k+1] = 0.5 x[k] + e_x[k], u = C x + D e.
fn one_state() -> Value {
    json!({
        "format": "printer-hinf-controller",
        "version": 1,
        "description": "test controller",
        "inputs": [{"name": "e_x", "unit": "m"}, {"name": "e_y", "unit": "m"}],
        "outputs": [
            {"name": "tau_1", "unit": "N.m"}, {"name": "tau_2", "unit": "N.m"},
            {"name": "tau_3", "unit": "N.m"}, {"name": "tau_4", "unit": "N.m"}
        ],
        "continuous": {"a": [[-138.6]], "b": [[200.0, 0.0]], "c": [[1.0], [0.0], [0.0], [-1.0]],
                       "d": [[10.0, 0.0], [0.0, 10.0], [0.0, 0.0], [0.0, 0.0]]},
        "discrete": {"sample_time": 0.005, "method": "zoh", "a": [[0.5]], "b": [[1.0, 0.0]],
                     "c": [[1.0], [0.0], [0.0], [-1.0]],
                     "d": [[10.0, 0.0], [0.0, 10.0], [0.0, 0.0], [0.0, 0.0]]},
        "design": {"gamma": 0.5, "order": 1, "figures": {"note": "hand-made"}}
    })
}

/// A controller instance with only the H-infinity term on, reading `file` from its resources.
fn with_file(dir: &Path, file: &str) -> Fmu<Controller> {
    with_named_file(dir, "hinf.json", file)
}

/// The same, with the file under `name` in the resources folder `dir`.
fn with_named_file(dir: &Path, name: &str, file: &str) -> Fmu<Controller> {
    std::fs::write(dir.join(name), file).expect("writable temp folder");
    let mut c = Fmu::<Controller>::new(Some(dir.to_path_buf()));
    for (name, on) in [
        ("enable_hinf", true),
        ("enable_ff", false),
        ("enable_pi", false),
        ("enable_fine", false),
    ] {
        assert_eq!(c.set_bool(name, on), Status::Ok);
    }
    c
}

#[test]
fn a_one_state_controller_runs_as_its_equations_say() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let mut c = with_file(dir.path(), &one_state().to_string());
    assert_eq!(c.initialize(), Status::Ok, "{}", c.log.text());
    assert!(
        c.log.text().contains("order 1 (gamma 0.5) loaded"),
        "{}",
        c.log.text()
    );
    // The unit's tracker shows it 1 cm left of the start and 2 cm below it, and holds that
    // sample (no newer one arrives): the controller keeps estimating the unit that far off
    // the reference, a constant error e = (0.01, 0.02) m.
    assert_eq!(
        c.set_reals(&[("x_A_meas", -0.01), ("y_A_meas", -0.02)]),
        Status::Ok
    );
    let e = [0.01_f64, 0.02];
    assert!((c.get("e_A") - e[0].hypot(e[1])).abs() < 1e-15);
    // Before the first step the state is zero: u = D e.
    assert!((c.get("tau_hinf_1") - 10.0 * e[0]).abs() < 1e-15);
    assert!((c.get("tau_hinf_2") - 10.0 * e[1]).abs() < 1e-15);
    assert_eq!(c.get("tau_hinf_4"), 0.0);
    // Total = pre-tension + H-infinity (the other terms are off).
    assert!((c.get("tau_1") - (c.get("tau_pre_1") + 0.1)).abs() < 1e-12);
    // Each step advances the state with the error the acting commands came from and issues
    // the commands of the next instant: x[k+1] = 0.5 x[k] + e_x, u[k+1] = C x[k+1] + D e.
    let mut x = 0.0;
    for k in 0..20 {
        assert_eq!(c.inst.do_step(k as f64 * STEP, STEP), Status::Ok);
        x = 0.5 * x + e[0];
        let (u1, u4) = (c.get("tau_hinf_1"), c.get("tau_hinf_4"));
        assert!((u1 - (x + 10.0 * e[0])).abs() < 1e-14, "step {k}: {u1}");
        assert!((u4 + x).abs() < 1e-14, "step {k}: {u4}");
    }
    // The state settles at e_x / (1 - 0.5).
    assert!((x - 2.0 * e[0]).abs() < 1e-7);
}

#[test]
fn hinf_design_selects_the_robust_file_a_users_file_or_is_refused() {
    // `robust` reads hinf_robust.json and nothing else: hinf.json is absent.
    let dir = tempfile::tempdir().expect("temporary folder");
    let mut c = with_named_file(dir.path(), "hinf_robust.json", &one_state().to_string());
    assert_eq!(c.initialize(), Status::Error, "nominal is the default");
    assert!(c.log.text().contains("hinf.json does not exist"));
    let mut c = with_named_file(dir.path(), "hinf_robust.json", &one_state().to_string());
    assert_eq!(c.set_string("hinf_design", "robust"), Status::Ok);
    assert_eq!(c.initialize(), Status::Ok, "{}", c.log.text());
    assert!(c.log.text().contains("'robust' of order 1"));
    // A user's file by absolute path needs no resources folder.
    let mine = dir.path().join("mine.json");
    std::fs::write(&mine, one_state().to_string()).expect("writable");
    let mut c = Fmu::<Controller>::new(None);
    for (name, on) in [("enable_hinf", true), ("enable_fine", false)] {
        assert_eq!(c.set_bool(name, on), Status::Ok);
    }
    let shown = mine.display().to_string();
    assert_eq!(c.set_string("hinf_design", &shown), Status::Ok);
    assert_eq!(c.initialize(), Status::Ok, "{}", c.log.text());
    // Anything else is refused, naming the parameter.
    let mut c = with_file(dir.path(), &one_state().to_string());
    assert_eq!(c.set_string("hinf_design", "robustest"), Status::Ok);
    assert_eq!(c.initialize(), Status::Error);
    c.log
        .assert_contains("parameter hinf_design: 'robustest' is neither nominal, robust");
}

#[test]
fn a_step_other_than_the_sample_time_is_refused() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let mut c = with_file(dir.path(), &one_state().to_string());
    assert_eq!(c.initialize(), Status::Ok);
    assert_eq!(c.inst.do_step(0.0, 0.01), Status::Error);
    c.log
        .assert_contains("discretized for a 0.005 s step, but the master steps 0.01 s");
}

#[test]
fn malformed_files_are_refused_with_the_rule_they_break() {
    let cases: [(&str, Value, &str); 5] = [
        (
            "/discrete/b",
            json!([[1.0]]),
            "discrete.b must be 1 x 2, found 1 rows of lengths [1]",
        ),
        (
            "/version",
            json!(2),
            "version 2 is not \"printer-hinf-controller\" version 1",
        ),
        (
            "/design/order",
            json!(3),
            "the orders disagree: continuous 1, discrete 1, design.order 3",
        ),
        (
            "/discrete/method",
            json!("euler"),
            "discrete.method = \"euler\" must be \"tustin\" or \"zoh\"",
        ),
        (
            "/inputs/0/unit",
            json!("mm"),
            "inputs must be [(\"e_x\", \"m\"), (\"e_y\", \"m\")]",
        ),
    ];
    for (pointer, value, message) in cases {
        let mut file = one_state();
        *file.pointer_mut(pointer).expect("field exists") = value;
        let dir = tempfile::tempdir().expect("temporary folder");
        let mut c = with_file(dir.path(), &file.to_string());
        assert_eq!(c.initialize(), Status::Error, "{pointer}");
        let log = c.log.text();
        assert!(
            log.contains("parameter hinf_design: ")
                && log.contains("hinf.json: ")
                && log.contains(message),
            "{pointer}: {log}"
        );
    }
    let dir = tempfile::tempdir().expect("temporary folder");
    let mut c = with_file(dir.path(), "{ not json");
    assert_eq!(c.initialize(), Status::Error);
    c.log
        .assert_contains("is not a valid H-infinity controller file");
}

#[test]
fn a_serialized_snapshot_restores_every_state_bit_for_bit() {
    // H-infinity, both PIs, the reference, the estimator and the frames kept: all in the FMU
    // state.
    let dir = tempfile::tempdir().expect("temporary folder");
    let mut c = with_file(dir.path(), &one_state().to_string());
    for name in ["enable_pi", "enable_fine"] {
        assert_eq!(c.set_bool(name, true), Status::Ok);
    }
    assert_eq!(c.set_string("trajectory", "full_story"), Status::Ok);
    assert_eq!(
        c.set_reals(&[("tau_min", -1e6), ("tau_max", 1e6)]),
        Status::Ok
    );
    assert_eq!(c.initialize(), Status::Ok, "{}", c.log.text());
    let names = ["tau_1", "tau_hinf_4", "tau_pi_2", "f_3", "x_ref"];
    // A unit drifting off the start and a plate off it, sampled at every step.
    let run = |c: &mut Fmu<Controller>, from: usize| -> Vec<f64> {
        for k in from..from + 50 {
            let t = k as f64 * STEP;
            let frame = [
                ("x_A_meas", -0.01 + 0.02 * t),
                ("y_A_meas", 0.003),
                ("x_B_meas", 0.002 - 0.01 * t),
                ("tracker_A_stamp", t),
                ("tracker_B_stamp", t),
                ("frame_time", t),
            ];
            assert_eq!(c.set_reals(&frame), Status::Ok);
            assert_eq!(c.inst.do_step(t, STEP), Status::Ok);
        }
        names.iter().map(|n| c.get(n)).collect()
    };
    run(&mut c, 0);
    let snapshot = c.inst.snapshot().expect("allowed");
    let bytes = c.inst.serialize(&snapshot).expect("serializable");
    let first = run(&mut c, 50);
    let restored = c.inst.deserialize(&bytes).expect("deserializable");
    assert_eq!(c.inst.restore(&restored), Status::Ok);
    let again = run(&mut c, 50);
    assert_eq!(first, again);
    assert!(first[2].abs() > 0.0 && first[1].abs() > 0.0, "{first:?}");
}

#[test]
fn both_shipped_designs_load_and_hold_the_figures_they_were_designed_with() {
    let resources = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    for (design, order, gamma) in [("nominal", 50, "0.358"), ("robust", 12, "0.966")] {
        let mut c = Fmu::<Controller>::new(Some(resources.clone()));
        assert_eq!(c.set_bool("enable_hinf", true), Status::Ok);
        assert_eq!(c.set_string("hinf_design", design), Status::Ok);
        assert_eq!(c.initialize(), Status::Ok, "{}", c.log.text());
        let log = c.log.text();
        assert!(
            log.contains(&format!("'{design}' of order {order} (gamma {gamma}")),
            "{log}"
        );
    }
}

#[test]
fn the_shipped_files_are_the_shared_type_and_nothing_of_them_is_lost() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for name in [
        "resources/hinf.json",
        "resources/hinf_robust.json",
        "tests/data/hinf_two_state.json",
    ] {
        let text = std::fs::read_to_string(root.join(name)).expect("shipped file");
        let file: HinfFile = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        let content: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(serde_json::to_value(&file).unwrap(), content, "{name}");
        // Written as the design tool writes it: the text of the content, keys sorted.
        assert_eq!(
            serde_json::to_string(&file).unwrap(),
            serde_json::to_string(&content).unwrap(),
            "{name}"
        );
    }
}
