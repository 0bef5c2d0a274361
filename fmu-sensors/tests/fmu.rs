//! The Sensors FMU through the export layer's harness: ideal pass-through, the noise each
//! parameter sets (mean, sigma, whiteness at the sample rate, the seed), latency, the hold
//! between samples, the encoders' quantization step, independence from the master's order,
//! and bad parameters and inputs.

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
fn a_latency_of_any_length_shows_the_plant_at_the_sample_s_instant() {
    // Not a whole number of steps: each reading is the ramp at its sample's instant, which is
    // at least the latency and less than the latency plus one sample period (1 ms) old.
    for latency in [0.0, 0.0013, 0.0073, 0.0371] {
        let mut f = sensors(
            &[("tracker_latency", latency), ("tracker_noise", 0.0)],
            false,
        );
        for k in 0..80 {
            let t = k as f64 * H;
            // As a Gauss-Seidel master hands it over: the plant at the step's end.
            let end = t + H;
            assert_eq!(
                f.set_reals(&[("x_A", 0.3 * end), ("time_A", end)]),
                Status::Ok
            );
            assert_eq!(f.steps(1, H), Status::Ok);
            let (reading, stamp) = (f.get("x_A_meas"), f.get("tracker_A_stamp"));
            if end < latency + 0.001 {
                continue;
            }
            assert!((reading - 0.3 * stamp).abs() < 1e-12, "{latency}: at {end}");
            let age = end - stamp;
            assert!(
                age >= latency - 1e-9 && age < latency + 0.001,
                "{latency}: age {age}"
            );
        }
    }
}

#[test]
fn encoder_readings_are_whole_counts() {
    let counts = 4096.0;
    let mut f = Fmu::<Sensors>::new(None);
    assert_eq!(f.set_integer("encoder_counts", counts as i32), Status::Ok);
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
        ("tracker_angle_noise", -1e-4),
        ("loadcell_noise", -1.0),
        ("tracker_rate", 0.0),
        ("tracker_rate", -100.0),
        ("encoder_rate", -5.0),
        ("loadcell_rate", 0.0),
        ("tracker_latency", -0.001),
        ("encoder_latency", -1e-6),
        ("loadcell_latency", -0.5),
        ("encoder_counts", 0.0),
        ("encoder_counts", -8192.0),
        ("tracker_dropout_length", 0.0),
    ] {
        let mut f = Fmu::<Sensors>::new(None);
        let status = if name == "encoder_counts" || name == "tracker_dropout_length" {
            f.set_integer(name, value as i32)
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
    for name in ["tension_2", "x_B", "phi_m_4", "time_A"] {
        let mut f = sensors(&[], false);
        assert_eq!(f.set(name, f64::NAN), Status::Error);
        assert!(
            f.log.last().contains(&format!("{name} = NaN")),
            "{}",
            f.log.last()
        );
    }
}

/// Readings minus the truth of a resting plant over `n` steps, one tracker and load-cell
/// sample per step (200 Hz, so every sample is seen): unit x, plate x, unit psi, plate zeta,
/// load cell 1.
fn errors(params: &[(&str, f64)], seed: i32, n: usize) -> Vec<[f64; 5]> {
    let truth = [
        ("x_A", 0.2),
        ("x_B", -0.1),
        ("psi_A", 0.01),
        ("zeta_B", -0.02),
        ("tension_1", 2e4),
    ];
    let mut f = Fmu::<Sensors>::new(None);
    assert_eq!(f.set_reals(params), Status::Ok);
    assert_eq!(f.set_integer("sensor_seed", seed), Status::Ok);
    assert_eq!(f.initialize(), Status::Ok, "{}", f.log.text());
    (0..n)
        .map(|k| {
            let t = k as f64 * H;
            let mut inputs = truth.to_vec();
            inputs.extend([("time_A", t), ("time_B", t)]);
            assert_eq!(f.set_reals(&inputs), Status::Ok);
            assert_eq!(f.steps(1, H), Status::Ok);
            std::array::from_fn(|i| f.get(&format!("{}_meas", truth[i].0)) - truth[i].1)
        })
        .collect()
}

/// Mean, standard deviation and the largest autocorrelation over lags 1..=10.
fn statistics(x: &[f64]) -> (f64, f64, f64) {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let worst = (1..=10)
        .map(|lag| {
            let r = x
                .windows(lag + 1)
                .map(|w| (w[0] - mean) * (w[lag] - mean))
                .sum::<f64>();
            (r / (n * var)).abs()
        })
        .fold(0.0, f64::max);
    (mean, var.sqrt(), worst)
}

#[test]
fn the_noise_has_the_parameters_sigma_and_bias_and_is_white_at_the_sample_rate() {
    let (sd, angle, cell, bias) = (80e-6, 3e-4, 25.0, 150.0);
    let params = [
        ("tracker_noise", sd),
        ("tracker_angle_noise", angle),
        ("loadcell_noise", cell),
        ("loadcell_bias", bias),
        ("tracker_rate", 200.0),
        ("loadcell_rate", 200.0),
    ];
    let n = 20_000;
    let e = errors(&params, 3, n);
    let column = |i: usize| e.iter().map(|r| r[i]).collect::<Vec<f64>>();
    // 4-sigma bands of the estimates for n white samples: the mean within 4 sigma / sqrt(n),
    // the standard deviation within 4 / sqrt(2 n) of its own, each autocorrelation within
    // 4 / sqrt(n) of zero.
    let sqrt_n = (n as f64).sqrt();
    for (i, sigma, mean) in [
        (0, sd, 0.0),
        (1, sd, 0.0),
        (2, angle, 0.0),
        (3, angle, 0.0),
        (4, cell, bias),
    ] {
        let (m, s, r) = statistics(&column(i));
        println!(
            "channel {i}: mean {m:.3e}, sigma {s:.3e} (set {sigma:.1e}), autocorrelation {r:.3}"
        );
        assert!(
            (m - mean).abs() < 4.0 * sigma / sqrt_n,
            "channel {i}: mean {m}"
        );
        assert!(
            (s / sigma - 1.0).abs() < 4.0 / (2.0 * n as f64).sqrt(),
            "channel {i}: sigma {s}"
        );
        assert!(r < 4.0 / sqrt_n, "channel {i}: autocorrelation {r}");
    }
    // The two trackers' noises are independent of each other.
    let (a, b) = (column(0), column(1));
    let cross = a.iter().zip(&b).map(|(x, y)| x * y).sum::<f64>() / (n as f64 * sd * sd);
    assert!(cross.abs() < 4.0 / sqrt_n, "correlation {cross}");
}

#[test]
fn the_same_seed_gives_the_same_readings_and_another_seed_others() {
    let params = [("tracker_rate", 200.0)];
    let bits = |seed| -> Vec<u64> {
        errors(&params, seed, 200)
            .iter()
            .flat_map(|r| r.map(f64::to_bits))
            .collect()
    };
    let (first, again, other) = (bits(5), bits(5), bits(6));
    assert_eq!(first, again);
    let same = first.iter().zip(&other).filter(|(a, b)| a == b).count();
    assert_eq!(same, 0, "{same} readings alike under another seed");
}

#[test]
fn a_slow_tracker_holds_each_sample_until_the_next() {
    // 40 Hz: a new sample every 25 ms, every fifth communication step, shown one step
    // later; no noise, so the reading is the ramp at the sample's instant.
    let mut f = sensors(
        &[
            ("tracker_rate", 40.0),
            ("tracker_latency", H),
            ("tracker_noise", 0.0),
        ],
        false,
    );
    let mut changes = Vec::new();
    let mut last = f64::NAN;
    for k in 0..100 {
        let t = k as f64 * H;
        assert_eq!(f.set_reals(&[("x_B", 0.3 * t), ("time_B", t)]), Status::Ok);
        assert_eq!(f.steps(1, H), Status::Ok);
        let (reading, stamp) = (f.get("x_B_meas"), f.get("tracker_B_stamp"));
        let expected = (t * 40.0 + 1e-9).floor() / 40.0;
        assert!((stamp - expected).abs() < 1e-12, "at {t}: stamp {stamp}");
        assert!((reading - 0.3 * stamp).abs() < 1e-12, "at {t}: {reading}");
        if reading != last {
            changes.push(t + H);
            last = reading;
        }
    }
    // Held between samples: it changes every 25 ms and at no other point.
    for w in changes.windows(2).skip(1) {
        assert!((w[1] - w[0] - 0.025).abs() < 1e-9, "{changes:?}");
    }
    assert_eq!(changes.len(), 20, "{changes:?}");
}

#[test]
fn the_encoders_step_by_one_count_of_2_pi_over_encoder_counts() {
    let counts = 4096;
    let mut f = Fmu::<Sensors>::new(None);
    assert_eq!(f.set_integer("encoder_counts", counts), Status::Ok);
    assert_eq!(f.initialize(), Status::Ok);
    let q = std::f64::consts::TAU / f64::from(counts);
    let mut levels = Vec::new();
    // 0.2 rad/s: 0.65 counts per 5 ms step, so that every count appears.
    for k in 0..400 {
        let t = k as f64 * H;
        assert_eq!(
            f.set_reals(&[("phi_m_3", 0.2 * t), ("time_A", t)]),
            Status::Ok
        );
        assert_eq!(f.steps(1, H), Status::Ok);
        levels.push(f.get("phi_m_3_meas"));
    }
    levels.dedup();
    for w in levels.windows(2) {
        assert!((w[1] - w[0] - q).abs() < 1e-12, "{} -> {}", w[0], w[1]);
    }
    // From 0 to 0.2 rad/s over 2 s: about 0.4 rad, 260 counts.
    assert!(levels.len() > 250, "{}", levels.len());
}
