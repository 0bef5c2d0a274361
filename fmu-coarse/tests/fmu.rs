//! The coarse stage through the export layer's safe harness (`fmi_export::Instance`, driven by
//! name with `fmi-test`): the same code the exported CoarseStage.fmu runs, minus the C
//! pointers.

use fmi_export::{Causality, LogLevel, Status};
use fmi_test::Fmu;
use fmu_coarse::CoarseStage;

#[test]
fn spec_7_names_exist_with_their_causality() {
    let f = Fmu::<CoarseStage>::new(None);
    let t = f.inst.table();
    let check = |names: &[&str], c: Causality| {
        for n in names {
            let (_, v) = t.by_name(n).unwrap_or_else(|| panic!("{n} missing"));
            assert_eq!(v.causality, c, "{n}");
        }
    };
    check(
        &[
            "tau_1",
            "tau_2",
            "tau_3",
            "tau_4",
            "wind_speed",
            "wind_direction",
        ],
        Causality::Input,
    );
    check(
        &[
            "x_A",
            "y_A",
            "z_A",
            "phi_A",
            "theta_A",
            "psi_A",
            "vx_A",
            "vy_A",
            "phi_m_1",
            "phi_m_4",
            "omega_m_1",
            "omega_m_4",
            "tension_1",
            "tension_4",
            "sag_1",
            "sag_4",
            "F_wind_x",
            "F_wind_y",
            "slack",
        ],
        Causality::Output,
    );
    check(
        &[
            "m_A",
            "r_A",
            "h_A",
            "rho_c",
            "r_c",
            "E_c",
            "r_m",
            "I_m",
            "f_m",
            "anchor_x_1",
            "anchor_y_4",
            "anchor_dx_1",
            "anchor_dy_4",
            "deflection_enabled",
            "m_b",
            "d_b",
            "k_b",
            "wind_mode",
            "wind_seed",
            "wind_mean",
            "x_A_start",
            "y_A_start",
            "tau_pre",
            "structural_damping",
            "crane_stiffness",
        ],
        Causality::Parameter,
    );
}

#[test]
fn defaults_rest_at_the_origin_for_ten_seconds() {
    let mut f = Fmu::<CoarseStage>::new(None);
    assert_eq!(f.initialize(), Status::Ok);
    assert!((f.get("tau_eq_1") - 2000.0).abs() < 1e-6);
    assert!((f.get("tension_1") - 20000.0).abs() < 1e-3);
    assert!((f.get("r_m") - 0.1).abs() < 1e-15);
    let mut worst: f64 = 0.0;
    for _ in 0..2000 {
        assert_eq!(f.steps(1, 0.005), Status::Ok);
        worst = worst.max(f.get("x_A").abs()).max(f.get("y_A").abs());
    }
    assert!(worst < 1e-6, "drift {worst:e}");
    assert!((f.get("z_A") - 1.5).abs() < 1e-9);
    let sag = f.get("sag_3");
    assert!(sag > 5e-4 && sag < 2e-3, "sag {sag}");
    assert!(!f.get_bool("slack"));
    assert_eq!(f.get("F_wind_x"), 0.0);
}

#[test]
fn off_centre_start_rests_under_its_equilibrium_torques() {
    let mut f = Fmu::<CoarseStage>::new(None);
    f.set("x_A_start", 2.0);
    f.set("y_A_start", -1.0);
    assert_eq!(f.initialize(), Status::Ok);
    let tau: Vec<f64> = (1..=4).map(|i| f.get(&format!("tau_eq_{i}"))).collect();
    assert!(
        tau.iter().all(|&t| t >= 2000.0 - 1e-6) && tau.iter().any(|&t| t > 2100.0),
        "{tau:?}"
    );
    for (i, t) in tau.iter().enumerate() {
        f.set(&format!("tau_{}", i + 1), *t);
    }
    f.steps(400, 0.005);
    let (x, y) = (f.get("x_A"), f.get("y_A"));
    assert!(
        (x - 2.0).abs() < 1e-6 && (y + 1.0).abs() < 1e-6,
        "({x}, {y})"
    );
}

#[test]
fn bad_parameters_are_refused_at_initialization_by_name() {
    for (name, value) in [
        ("r_m", 0.0),
        ("m_A", -250.0),
        ("E_c", 0.0),
        ("l_0", -7.0),
        ("r_c", 0.0),
        ("I_m", 0.0),
        ("h_A", 0.0),
        ("crane_stiffness", -1.0),
        ("k_b", 0.0),
        ("rho_c", -1000.0),
    ] {
        let msg = Fmu::<CoarseStage>::assert_refused(name, value);
        assert!(msg.contains(&format!("parameter {name} ")), "{msg}");
    }
}

#[test]
fn a_start_outside_the_workspace_is_refused_by_name() {
    let mut f = Fmu::<CoarseStage>::new(None);
    f.set("y_A_start", 5.0);
    assert_eq!(f.initialize(), Status::Error);
    assert!(f.log.messages().last().unwrap().1.contains("y_A_start"));
}

#[test]
fn an_unknown_wind_mode_is_refused_by_name() {
    let mut f = Fmu::<CoarseStage>::new(None);
    f.set_string("wind_mode", "gusty");
    assert_eq!(f.initialize(), Status::Error);
    assert!(f.log.messages().last().unwrap().1.contains("wind_mode"));
}

#[test]
fn a_nan_torque_is_refused() {
    let mut f = Fmu::<CoarseStage>::new(None);
    f.initialize();
    assert_eq!(f.set("tau_2", f64::NAN), Status::Error);
    assert!(f.log.messages().last().unwrap().1.contains("tau_2"));
    // The previous value is kept and the instance goes on.
    assert_eq!(f.steps(1, 0.005), Status::Ok);
    assert!(f.get("x_A").is_finite());
}

#[test]
fn external_wind_pushes_the_unit_downwind() {
    let mut f = Fmu::<CoarseStage>::new(None);
    assert_eq!(f.set_string("wind_mode", "external"), Status::Ok);
    f.initialize();
    f.set("wind_speed", 10.0);
    f.set("wind_direction", std::f64::consts::FRAC_PI_2);
    // Direct feedthrough: the force follows the input at once.
    let drag = 0.5 * 1.225 * 1.2 * 2.0 * 0.4 * 1.5;
    assert!((f.get("F_wind_x") - drag * 100.0).abs() < 1e-9);
    assert!(f.get("F_wind_y").abs() < 1e-9);
    f.steps(400, 0.005);
    assert!(f.get("x_A") > 5e-3, "x_A {}", f.get("x_A"));
}

#[test]
fn same_wind_seed_same_run_other_seed_other_run() {
    let run = |seed: i32| {
        let mut f = Fmu::<CoarseStage>::new(None);
        assert_eq!(f.set_string("wind_mode", "model"), Status::Ok);
        assert_eq!(f.set_integer("wind_seed", seed), Status::Ok);
        f.initialize();
        f.steps(400, 0.005);
        (f.get("x_A"), f.get("wind_speed_actual"))
    };
    let (a, b, c) = (run(5), run(5), run(6));
    assert_eq!(a.0.to_bits(), b.0.to_bits());
    assert_ne!(a.0.to_bits(), c.0.to_bits());
    assert!(a.1 > 3.0 && a.1 < 16.0, "wind {}", a.1);
}

#[test]
fn slack_cables_are_reported_once_and_carry_nothing() {
    let mut f = Fmu::<CoarseStage>::new(None);
    f.initialize();
    // The torques drop to zero: the drums unwind until every cable is slack.
    for i in 1..=4 {
        f.set(&format!("tau_{i}"), 0.0);
    }
    let mut statuses = Vec::new();
    for _ in 0..200 {
        statuses.push(f.steps(1, 0.005));
        for name in [
            "x_A",
            "y_A",
            "z_A",
            "phi_A",
            "tension_1",
            "sag_1",
            "phi_m_1",
            "omega_m_1",
        ] {
            assert!(f.get(name).is_finite(), "{name} not finite");
        }
    }
    assert!(f.get_bool("slack"));
    for i in 1..=4 {
        assert_eq!(f.get(&format!("tension_{i}")), 0.0);
    }
    // Symmetric, so the unit stays where it was, held by the crane.
    assert!(
        f.get("x_A").abs() < 1e-6 && (f.get("z_A") - 1.5).abs() < 1e-3,
        "{} {}",
        f.get("x_A"),
        f.get("z_A")
    );
    let warnings: Vec<String> = f
        .log
        .messages()
        .into_iter()
        .filter(|(l, _)| *l == LogLevel::Warning)
        .map(|m| m.1)
        .collect();
    assert_eq!(warnings.len(), 4, "{warnings:?}");
    for i in 1..=4 {
        assert!(
            warnings
                .iter()
                .any(|w| w.contains(&format!("cable {i} went slack"))),
            "{warnings:?}"
        );
    }
    // The warning comes with the step's status, once; later slack steps are plain Ok.
    let warned = statuses.iter().filter(|s| **s == Status::Warning).count();
    assert!((1..=4).contains(&warned), "{statuses:?}");
    assert_eq!(*statuses.last().unwrap(), Status::Ok);
    // Winding in again makes the cables taut and re-arms the warning.
    for i in 1..=4 {
        f.set(&format!("tau_{i}"), 2000.0);
    }
    f.steps(400, 0.005);
    assert!(!f.get_bool("slack"));
    assert!(
        (f.get("tension_1") - 20000.0).abs() < 100.0,
        "{}",
        f.get("tension_1")
    );
}

#[test]
fn saved_states_continue_bit_for_bit() {
    let mut f = Fmu::<CoarseStage>::new(None);
    assert_eq!(f.set_string("wind_mode", "model"), Status::Ok);
    f.initialize();
    f.set("tau_3", 2300.0);
    f.steps(100, 0.005);
    let saved = f.inst.snapshot().ok().unwrap();
    let bytes = f.inst.serialize(&saved).ok().unwrap();
    let t_saved = f.time;
    f.steps(100, 0.005);
    let first = (f.get("x_A"), f.get("phi_m_3"), f.get("F_wind_y"));
    let restored = f.inst.deserialize(&bytes).ok().unwrap();
    assert_eq!(f.inst.restore(&restored), Status::Ok);
    f.time = t_saved;
    f.steps(100, 0.005);
    let second = (f.get("x_A"), f.get("phi_m_3"), f.get("F_wind_y"));
    assert_eq!(first.0.to_bits(), second.0.to_bits());
    assert_eq!(first.1.to_bits(), second.1.to_bits());
    assert_eq!(first.2.to_bits(), second.2.to_bits());
}

#[test]
fn support_deflection_rests_with_the_anchors_pulled_in() {
    let mut f = Fmu::<CoarseStage>::new(None);
    assert_eq!(f.set_bool("deflection_enabled", true), Status::Ok);
    assert_eq!(f.initialize(), Status::Ok);
    // k_b x = H: 20 kN / 5.8e5 N/m = 3.4 cm towards the unit.
    let d = f.get("deflection_2");
    assert!((d - 20000.0 / 5.8e5).abs() < 1e-4, "{d}");
    f.steps(400, 0.005);
    assert!(f.get("x_A").abs() < 1e-6 && (f.get("deflection_2") - d).abs() < 1e-9);
}

#[test]
fn odd_communication_steps_give_the_same_motion() {
    // The internal step is the plant's own: 5 ms steps and 1.25 ms steps agree closely.
    let run = |h: f64, n: usize| {
        let mut f = Fmu::<CoarseStage>::new(None);
        f.initialize();
        f.set("tau_4", 2200.0);
        f.steps(n, h);
        f.get("x_A")
    };
    let (a, b) = (run(0.005, 200), run(0.00125, 800));
    assert!((a - b).abs() < 1e-9, "{a} {b}");
    assert!(a.abs() > 1e-3);
}
