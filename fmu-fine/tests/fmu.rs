//! The fine stage through the FMI layer's in-process harness: SPEC 7 names, initial pose,
//! refusal of bad inputs and parameters, the stroke flag and snapshots.

use fmi_export::{Start, Status};
use fmi_test::Fmu;
use fmu_fine::FineStage;

#[test]
fn every_spec_name_exists_and_the_plate_starts_under_the_base() {
    let mut fmu = Fmu::<FineStage>::new(None);
    for name in [
        "x_A", "y_A", "z_A", "phi_A", "theta_A", "psi_A", "f_1", "f_6", "x_B", "y_B", "z_B",
        "alpha_B", "beta_B", "zeta_B",
    ] {
        fmu.vr(name);
    }
    for i in 1..=6 {
        fmu.vr(&format!("leg_length_{i}"));
        fmu.vr(&format!("leg_velocity_{i}"));
    }
    fmu.inst.enter_initialization_mode();
    assert_eq!(fmu.set("x_A", 1.5), Status::Ok);
    assert_eq!(fmu.set("z_A", 2.0), Status::Ok);
    assert_eq!(fmu.inst.exit_initialization_mode(), Status::Ok);
    // Nominal: h_A/2 + h_AB + h_B/2 = 0.94 m under the unit's centre of mass.
    assert!((fmu.get("x_B") - 1.5).abs() < 1e-15);
    assert!((fmu.get("z_B") - (2.0 - 0.94)).abs() < 1e-14);
    assert!((fmu.get("leg_length_3") - 0.3423).abs() < 1e-4);
    let flag = fmu.vr("stroke_exceeded");
    let mut out = [true];
    fmu.inst.get_boolean(&[flag], &mut out);
    assert!(!out[0]);
}

#[test]
fn nan_inputs_are_refused_with_the_variable_named() {
    let mut fmu = Fmu::<FineStage>::new(None);
    fmu.inst.enter_initialization_mode();
    fmu.inst.exit_initialization_mode();
    assert_eq!(fmu.set("f_2", f64::NAN), Status::Error);
    assert!(fmu.log.last().contains("f_2"), "{}", fmu.log.last());
    assert_eq!(fmu.set("theta_A", f64::INFINITY), Status::Error);
    assert!(fmu.log.last().contains("theta_A"));
}

#[test]
fn invalid_geometry_and_masses_are_refused_at_initialization() {
    for (name, value, rule) in [
        ("r_B", 0.5, "smaller than r_A"),
        ("m_B", 0.0, "positive"),
        ("m_1", -1.0, "positive"),
    ] {
        let mut fmu = Fmu::<FineStage>::new(None);
        fmu.inst.enter_initialization_mode();
        assert_eq!(fmu.set(name, value), Status::Ok);
        assert_eq!(fmu.inst.exit_initialization_mode(), Status::Error, "{name}");
        let message = fmu.log.last();
        assert!(
            message.contains(name) && message.contains(rule),
            "{message}"
        );
    }
}

#[test]
fn an_unbalanced_push_raises_the_stroke_flag_with_a_warning() {
    let mut fmu = Fmu::<FineStage>::new(None);
    fmu.inst.enter_initialization_mode();
    fmu.inst.exit_initialization_mode();
    // 100 N on each leg pushes the plate down and out of range within a fraction of a second.
    for i in 1..=6 {
        fmu.set(&format!("f_{i}"), 100.0);
    }
    let flag = fmu.vr("stroke_exceeded");
    let (mut t, mut warned, mut out) = (0.0, false, [false]);
    while t < 1.0 && !out[0] {
        warned |= fmu.inst.do_step(t, 0.005) == Status::Warning;
        t += 0.005;
        fmu.inst.get_boolean(&[flag], &mut out);
    }
    assert!(out[0] && warned, "flag {} warned {warned} at {t}", out[0]);
    assert!(fmu.log.last().contains("stroke exceeded"));
    // Below the nominal plate height under the default base (the unit's start height) by the
    // 0.1 m range.
    let nominal = printer_physics::cable::NOMINAL_HEIGHT - 0.75 - 0.18 - 0.01;
    assert!(fmu.get("z_B") < nominal - 0.1 + 1e-3);
}

#[test]
fn base_motion_is_seen_by_the_leg_rates_and_snapshots_restore_the_state() {
    let mut fmu = Fmu::<FineStage>::new(None);
    fmu.inst.enter_initialization_mode();
    fmu.inst.exit_initialization_mode();
    fmu.inst.do_step(0.0, 0.005);
    let saved = fmu.inst.snapshot().unwrap();
    let z = fmu.get("z_B");
    // The base rises 1 mm in one step: legs 1 and 2 see the rate of the backward difference.
    fmu.set("z_A", 0.001);
    fmu.inst.do_step(0.005, 0.005);
    let rate = fmu.get("leg_velocity_1");
    assert!(rate.abs() > 0.01, "leg rate {rate}");
    assert_eq!(fmu.inst.restore(&saved), Status::Ok);
    assert!((fmu.get("z_B") - z).abs() < 1e-15);
    // The serialized form restores the same state.
    fmu.inst.do_step(0.005, 0.005);
    let bytes = fmu.inst.serialize(&saved).unwrap();
    let back = fmu.inst.deserialize(&bytes).unwrap();
    assert_eq!(fmu.inst.restore(&back), Status::Ok);
    assert!((fmu.get("z_B") - z).abs() < 1e-15);
}

#[test]
fn a_simulation_with_every_default_rests() {
    // The leg forces start at the inverse-statics forces of the nominal pose under the default
    // base, so the plate stays where it starts instead of falling through its stroke.
    let mut fmu = Fmu::<FineStage>::new(None);
    let start = match fmu.inst.start_of(fmu.vr("f_1")) {
        Some(Start::Real(Some(f))) => *f,
        other => panic!("f_1 start {other:?}"),
    };
    fmu.inst.enter_initialization_mode();
    assert_eq!(fmu.inst.exit_initialization_mode(), Status::Ok);
    let names = ["x_B", "y_B", "z_B", "alpha_B", "beta_B", "zeta_B"];
    let before = names.map(|n| fmu.get(n));
    // The six legs share the load of the plate and their own weight equally by symmetry.
    for i in 1..=6 {
        let f = fmu.get(&format!("f_{i}"));
        assert!(
            (f - start).abs() < 1e-12 * start.abs(),
            "f_{i} = {f}, f_1 starts at {start}"
        );
    }
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(fmu.inst.do_step(t, 0.005), Status::Ok);
        t += 0.005;
    }
    let drift = names
        .iter()
        .zip(before)
        .map(|(n, x)| (fmu.get(n) - x).abs())
        .fold(0.0, f64::max);
    println!("default leg force {start:.4} N; drift over 5 s {drift:.1e}");
    // The plate hangs under the base: the legs hold it in tension.
    assert!(start < -10.0, "start force {start}");
    assert!(drift < 1e-9, "drift {drift:e}");
}
