//! The Sensors FMU through the export layer's harness: ideal pass-through, latency, the
//! encoders' quantization, independence from the master's order, and bad parameters.

use fmi_export::Status;
use fmi_test::Fmu;
use fmu_sensors::Sensors;

const H: f64 = 0.005;

fn sensors(params: &[(&str, f64)], ideal: bool) -> Fmu<Sensors> {
    let mut f = Fmu::<Sensors>::new(None);
    assert_eq!(f.set_reals(params), Status::Ok);
    assert_eq!(f.set_bool("ideal", ideal), Status::Ok);
    assert_eq!(f.initialize(), Status::Ok, "{}", f.log.text());
    f
}

/// The plant at `t`: (name, value) of a few true signals and the clocks.
fn plant(t: f64) -> Vec<(&'static str, f64)> {
    vec![
        ("x_A", 0.3 * t),
        ("psi_A", 0.01 * (2.0 * t).sin()),
        ("phi_m_2", 1.7 * t),
        ("tension_3", 20_000.0 + 500.0 * t),
        ("y_B", if t >= 0.1 - 1e-12 { 1e-3 } else { 0.0 }),
        ("time_A", t),
        ("time_B", t),
    ]
}

#[test]
fn ideal_instruments_pass_every_signal_through_bit_for_bit() {
    let mut f = sensors(&[], true);
    for k in 0..50 {
        let t = k as f64 * H;
        let values: Vec<(&str, f64)> = plant(t)
            .into_iter()
            .map(|(n, v)| (n, v * 1.000_000_1 + 1e-17))
            .collect();
        assert_eq!(f.set_reals(&values), Status::Ok);
        for (name, v) in values.iter().filter(|(n, _)| !n.starts_with("time")) {
            let got = f.get(&format!("{name}_meas"));
            assert_eq!(got.to_bits(), v.to_bits(), "{name} at {t}");
        }
        assert_eq!(f.steps(1, H), Status::Ok);
    }
}

#[test]
fn a_step_on_the_nozzle_appears_exactly_one_tracker_latency_later() {
    for latency in [0.005, 0.01, 0.02] {
        let mut f = sensors(
            &[("tracker_latency", latency), ("tracker_noise", 0.0)],
            false,
        );
        let mut seen = None;
        for k in 0..60 {
            let t = k as f64 * H;
            assert_eq!(f.set_reals(&plant(t)), Status::Ok);
            if seen.is_none() && f.get("y_B_meas") == 1e-3 {
                seen = Some(t);
                assert!((f.get("tracker_B_stamp") - 0.1).abs() < 1e-12);
            }
            assert_eq!(f.steps(1, H), Status::Ok);
        }
        let seen = seen.expect("the step arrives");
        assert!(
            (seen - (0.1 + latency)).abs() < 1e-9,
            "latency {latency}: at {seen}"
        );
    }
}

#[test]
fn encoder_readings_are_whole_counts() {
    let counts = 4096.0;
    let mut f = Fmu::<Sensors>::new(None);
    let vr = f.vr("encoder_counts");
    assert_eq!(f.inst.set_integer(&[vr], &[counts as i32]), Status::Ok);
    assert_eq!(f.initialize(), Status::Ok);
    let q = std::f64::consts::TAU / counts;
    for k in 0..40 {
        let t = k as f64 * H;
        assert_eq!(f.set_reals(&plant(t)), Status::Ok);
        let reading = f.get("phi_m_2_meas");
        let n = reading / q;
        assert!(
            (n - n.round()).abs() < 1e-9,
            "{reading} is not a whole count"
        );
        assert!((reading - 1.7 * f.get("encoder_stamp")).abs() <= q / 2.0 + 1e-12);
        assert_eq!(f.steps(1, H), Status::Ok);
    }
}

/// What a controller reads after each step when the master hands the plant's outputs over
/// before this FMU steps (Gauss-Seidel, plants first: the plant at t + h) or after (Jacobi:
/// the plant at t).
fn readings(gauss_seidel: bool) -> Vec<u64> {
    let mut f = sensors(&[], false);
    (0..200)
        .map(|k| {
            let given = if gauss_seidel { k + 1 } else { k } as f64 * H;
            assert_eq!(f.set_reals(&plant(given)), Status::Ok);
            assert_eq!(f.steps(1, H), Status::Ok);
            f.get("x_A_meas").to_bits()
        })
        .collect()
}

#[test]
fn with_the_plants_clocks_the_readings_do_not_depend_on_the_master_s_order() {
    assert_eq!(readings(true), readings(false));
}

/// [`readings`] of curved signals with the plant's clock as a plant's FMU keeps it, the sum
/// t + h of the communication point and the step, which can be an ulp off the instant k h
/// the instruments sample at; every instrument a step late, so that either master can hand
/// it the sample it shows (with less, only a Gauss-Seidel master that steps the plants first
/// gives the instrument the plant's newest instant in time).
fn readings_on_the_plants_clock(gauss_seidel: bool) -> Vec<[u64; 3]> {
    let late = [("encoder_latency", H), ("loadcell_latency", H)];
    let mut f = sensors(&late, false);
    let plant = |k: usize| {
        let clock = if k == 0 { 0.0 } else { (k - 1) as f64 * H + H };
        let t = k as f64 * H;
        [
            ("x_A", (3.0 * t).sin()),
            ("phi_m_1", 40.0 * t * t),
            ("tension_4", 2e4 * (1.0 + 0.1 * (5.0 * t).cos())),
            ("time_A", clock),
            ("time_B", clock),
        ]
    };
    // The start, as the master's initialization hands it over and reads the outputs.
    assert_eq!(f.set_reals(&plant(0)), Status::Ok);
    f.get("x_A_meas");
    (0..400)
        .map(|k| {
            let given = if gauss_seidel { k + 1 } else { k };
            assert_eq!(f.set_reals(&plant(given)), Status::Ok);
            assert_eq!(f.steps(1, H), Status::Ok);
            ["x_A_meas", "phi_m_1_meas", "tension_4_meas"].map(|n| f.get(n).to_bits())
        })
        .collect()
}

#[test]
fn a_plant_clock_an_ulp_off_the_sampling_instant_changes_no_reading() {
    assert_eq!(
        readings_on_the_plants_clock(true),
        readings_on_the_plants_clock(false)
    );
}

#[test]
fn bad_parameters_are_refused_by_name() {
    for (name, value) in [
        ("tracker_noise", -1e-6),
        ("tracker_rate", 0.0),
        ("tracker_latency", -0.001),
        ("encoder_counts", 0.0),
        ("loadcell_noise", -1.0),
        ("encoder_rate", -5.0),
    ] {
        let mut f = Fmu::<Sensors>::new(None);
        let status = if name == "encoder_counts" {
            let vr = f.vr(name);
            f.inst.set_integer(&[vr], &[value as i32])
        } else {
            f.set(name, value)
        };
        let refused = status == Status::Error || f.initialize() == Status::Error;
        assert!(refused, "{name} = {value} was accepted");
        assert!(f.log.last().contains(name), "{}", f.log.last());
    }
}

#[test]
fn a_nan_input_is_refused_by_name() {
    let mut f = sensors(&[], false);
    assert_eq!(f.set("tension_2", f64::NAN), Status::Error);
    assert!(f.log.last().contains("tension_2"), "{}", f.log.last());
}
