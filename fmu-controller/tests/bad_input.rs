//! Bad input is refused with a message that names what is wrong: unknown track, speed outside
//! 0.05..0.5 m/s, non-finite or absurd readings of the instruments, bad gains and estimator
//! bandwidths, and the H-infinity switch without a controller file.

mod common;

use common::Fmu;
use fmi_export::Status;
use fmu_controller::Controller;

fn fresh() -> Fmu<Controller> {
    Fmu::<Controller>::new(None)
}

#[test]
fn an_unknown_track_is_refused_at_initialization() {
    let mut c = fresh();
    assert_eq!(c.set_string("trajectory", "zigzag"), Status::Ok);
    assert_eq!(c.initialize(), Status::Error);
    let log = c.log.text();
    assert!(
        log.contains("parameter `trajectory` = \"zigzag\" is not a known track: expected spiral, circle, square or full_story"),
        "{log}"
    );
    // Names are read case-insensitively and trimmed; after the fix it initializes.
    assert_eq!(c.set_string("trajectory", " Full_Story"), Status::Ok);
    assert_eq!(
        c.inst.exit_initialization_mode(),
        Status::Ok,
        "{}",
        c.log.text()
    );
}

#[test]
fn a_speed_outside_the_printing_range_is_refused_naming_it() {
    for speed in [0.6, 0.049, -0.1] {
        let mut c = fresh();
        assert_eq!(c.set_reals(&[("speed", speed)]), Status::Error);
        let log = c.log.text();
        assert!(
            log.contains(&format!("speed = {speed} is outside its range [0.05, 0.5]")),
            "{log}"
        );
    }
    let mut c = fresh();
    assert_eq!(c.set_reals(&[("speed", 0.5)]), Status::Ok);
    assert_eq!(c.initialize(), Status::Ok, "{}", c.log.text());
}

#[test]
fn non_finite_measurements_are_refused() {
    let mut c = fresh();
    assert_eq!(c.initialize(), Status::Ok);
    for (name, value) in [
        ("x_A_meas", f64::NAN),
        ("phi_m_3_meas", f64::INFINITY),
        ("beta_B_meas", f64::NEG_INFINITY),
        ("tension_2_meas", f64::NAN),
        ("tracker_B_stamp", f64::NAN),
        ("frame_time", f64::INFINITY),
    ] {
        assert_eq!(c.set_reals(&[(name, value)]), Status::Error);
        c.log
            .assert_contains(&format!("{name} = {value} is not a finite number"));
    }
}

#[test]
fn measurements_that_overflow_the_commands_are_refused_not_passed_on() {
    let mut c = fresh();
    assert_eq!(c.initialize(), Status::Ok);
    // The first frame, before any step: the commands for the start are computed from it.
    assert_eq!(c.set_reals(&[("x_A_meas", 1e308)]), Status::Ok);
    let vr = c.vr("tau_1");
    let mut out = [0.0];
    assert_eq!(c.inst.get_real(&[vr], &mut out), Status::Error);
    let log = c.log.text();
    assert!(
        log.contains("the drum torque commands are not finite (measured x_A = 100000000"),
        "{log}"
    );
}

#[test]
fn bad_gains_and_limits_are_named() {
    for (name, value, why) in [
        (
            "kp_A",
            -1.0,
            "parameter kp_A: must be zero or positive and finite",
        ),
        (
            "ki_B_beta",
            -5.0,
            "parameter ki_B_beta: must be zero or positive and finite",
        ),
        (
            "tau_max",
            1000.0,
            "parameter tau_max: must exceed tau_pre_min",
        ),
        (
            "integral_max_A",
            0.0,
            "parameter integral_max_A: must be positive",
        ),
        (
            "ff_lookahead",
            0.5,
            "parameter ff_lookahead: must be within 0..0.1 s",
        ),
        (
            "estimator_bandwidth_A",
            0.0,
            "parameter estimator_bandwidth_A: must be in (0, 1000] rad/s",
        ),
        (
            "estimator_bandwidth_drum",
            5000.0,
            "parameter estimator_bandwidth_drum: must be in (0, 1000] rad/s",
        ),
    ] {
        let mut c = fresh();
        assert_eq!(c.set_reals(&[(name, value)]), Status::Ok);
        assert_eq!(c.initialize(), Status::Error, "{name}");
        assert!(c.log.text().contains(why), "{name}: {}", c.log.text());
    }
}

#[test]
fn enable_hinf_without_a_controller_file_is_refused() {
    let empty = tempfile::tempdir().expect("temporary folder");
    let mut c = Fmu::<Controller>::new(Some(empty.path().to_path_buf()));
    assert_eq!(c.set_bool("enable_hinf", true), Status::Ok);
    assert_eq!(c.initialize(), Status::Error);
    let log = c.log.text();
    assert!(
        log.contains(
            "parameter hinf_design: enable_hinf = true, but there is no H-infinity controller"
        ),
        "{log}"
    );
    assert!(log.contains("hinf.json does not exist"), "{log}");
    let mut c = fresh();
    assert_eq!(c.set_bool("enable_hinf", true), Status::Ok);
    assert_eq!(c.initialize(), Status::Error);
    assert!(
        c.log.text().contains("the importer gave none"),
        "{}",
        c.log.text()
    );
}
