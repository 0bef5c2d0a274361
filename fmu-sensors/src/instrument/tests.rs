//! An instrument's timing (latency, hold, interpolation), quantization, noise and dropouts,
//! each checked against what it must give exactly or statistically.

use super::*;

const H: f64 = 0.005;

fn timing(rate: f64, latency: f64) -> Timing {
    Timing::every(rate, latency)
}

fn exact() -> ComponentError {
    ComponentError::noise(0.0)
}

/// Feeds `signal` at the communication points of `steps` steps and reads after each.
fn run(
    inst: &mut Instrument,
    steps: usize,
    signal: impl Fn(f64) -> f64,
) -> Vec<(f64, f64, f64, bool)> {
    (0..=steps)
        .map(|k| {
            let t = k as f64 * H;
            inst.record(t, &[signal(t)]);
            let (stamp, v, newest) = inst.read(t);
            (t, stamp, v[0], newest)
        })
        .collect()
}

#[test]
fn a_step_at_a_communication_point_appears_exactly_one_latency_later() {
    for latency in [0.0, 0.005, 0.01, 0.05] {
        let mut inst = Instrument::new(timing(1000.0, latency), vec![exact()], 1, 0, 0.0, 64);
        let out = run(&mut inst, 60, |t| if t >= 0.1 - 1e-12 { 1.0 } else { 0.0 });
        let first = out.iter().find(|o| o.2 == 1.0).expect("the step arrives");
        assert!(
            (first.0 - (0.1 + latency)).abs() < 1e-12,
            "latency {latency}: at {}",
            first.0
        );
        assert!((first.1 - 0.1).abs() < 1e-12, "stamped {}", first.1);
    }
}

#[test]
fn any_latency_delays_a_ramp_by_exactly_that_latency_plus_the_hold() {
    for latency in [0.0, 0.0013, 0.0049, 0.0123, 0.0371] {
        let rate = 1000.0;
        let mut inst = Instrument::new(timing(rate, latency), vec![exact()], 1, 0, 0.0, 64);
        for (t, stamp, v, _) in run(&mut inst, 40, |t| t).into_iter().skip(10) {
            // The sample shown is the ramp at its own instant, taken no later than
            // `latency` and no earlier than `latency + 1 / rate` before now.
            assert!((v - stamp).abs() < 1e-12);
            let age = t - stamp;
            assert!(
                age >= latency - 1e-12 && age < latency + 1.0 / rate,
                "{latency}: {age}"
            );
        }
    }
}

#[test]
fn a_slow_instrument_holds_each_sample_until_the_next() {
    // 40 Hz: a new sample every 25 ms, five communication steps.
    let mut inst = Instrument::new(timing(40.0, 0.0), vec![exact()], 1, 0, 0.0, 64);
    let out = run(&mut inst, 40, |t| t);
    for (t, stamp, v, newest) in out {
        let expected = (t * 40.0 + 1e-9).floor() / 40.0;
        assert!((stamp - expected).abs() < 1e-12, "at {t}: stamp {stamp}");
        assert!((v - expected).abs() < 1e-12, "at {t}: {v}");
        assert!(newest);
    }
}

#[test]
fn samples_between_communication_points_interpolate_the_plant() {
    // A ramp is exact under linear interpolation: a 1 kHz sample at 3 ms reads 3 ms.
    let mut inst = Instrument::new(timing(1000.0, 0.0022), vec![exact()], 1, 0, 0.0, 64);
    let out = run(&mut inst, 10, |t| 2.0 * t);
    let (t, stamp, v, _) = out[4];
    assert!((t - 0.02).abs() < 1e-12);
    assert!((stamp - 0.017).abs() < 1e-12, "stamp {stamp}");
    assert!((v - 0.034).abs() < 1e-12, "value {v}");
}

#[test]
fn readings_are_whole_multiples_of_the_quantum() {
    let q = std::f64::consts::TAU / 8192.0;
    let e = ComponentError {
        noise: 0.0,
        bias: 0.0,
        quantum: q,
    };
    let mut inst = Instrument::new(timing(1000.0, 0.0), vec![e], 1, 0, 0.0, 64);
    // 0.1 rad/s moves 0.65 quanta per 5 ms step: every count shows up, in order.
    let out = run(&mut inst, 400, |t| 0.1 * t);
    let mut levels = Vec::new();
    for (_, stamp, v, _) in &out {
        let counts = v / q;
        assert!((counts - counts.round()).abs() < 1e-9);
        assert!((v - 0.1 * stamp).abs() <= q / 2.0 + 1e-12);
        levels.push(counts.round() as i64);
    }
    assert!(levels.windows(2).all(|w| w[1] - w[0] <= 1 && w[1] >= w[0]));
    levels.dedup();
    let span = 0.1 * 2.0 / q;
    assert_eq!(
        levels.len(),
        span.round() as usize + 1,
        "counts 0 to round(span)"
    );
}

#[test]
fn noise_has_its_mean_its_sigma_and_is_white_at_the_sample_rate() {
    let e = ComponentError {
        noise: 5e-5,
        bias: 2e-5,
        quantum: 0.0,
    };
    // One sample per communication step (200 Hz) so that every sample is seen.
    let mut inst = Instrument::new(timing(200.0, 0.0), vec![e], 42, 0, 0.0, 64);
    let out = run(&mut inst, 100_000, |_| 1.0);
    let errors: Vec<f64> = out.iter().map(|o| o.2 - 1.0).collect();
    let n = errors.len() as f64;
    let mean = errors.iter().sum::<f64>() / n;
    let var = errors.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
    assert!((mean - 2e-5).abs() < 4.0 * 5e-5 / n.sqrt(), "mean {mean}");
    assert!(
        (var.sqrt() / 5e-5 - 1.0).abs() < 4.0 / (2.0 * n).sqrt(),
        "sigma {}",
        var.sqrt()
    );
    // Whiteness: the autocorrelation at lags 1..10 is within the 4-sigma band of
    // 1/sqrt(n) of a white sequence.
    for lag in 1..=10 {
        let r = errors
            .windows(lag + 1)
            .map(|w| (w[0] - mean) * (w[lag] - mean))
            .sum::<f64>()
            / (n * var);
        assert!(r.abs() < 4.0 / n.sqrt(), "lag {lag}: {r}");
    }
}

#[test]
fn lost_samples_hold_the_last_good_one_at_the_configured_rate() {
    let t = Timing {
        rate: 200.0,
        latency: 0.0,
        dropout: 0.1,
        dropout_length: 5,
    };
    let mut inst = Instrument::new(t, vec![exact()], 3, 0, 0.0, 64);
    let out = run(&mut inst, 20_000, |t| t);
    let lost = out.iter().filter(|o| !o.3).count() as f64 / out.len() as f64;
    // Bursts of 5 samples lost with probability 0.1: 10 % of the samples.
    assert!((lost - 0.1).abs() < 0.02, "lost share {lost}");
    for w in out.windows(2) {
        let (_, s1, v1, newest1) = w[1];
        if !newest1 {
            assert_eq!(s1, w[0].1, "a lost sample holds its predecessor's stamp");
            assert_eq!(v1, w[0].2);
        } else {
            assert!((v1 - s1).abs() < 1e-12);
        }
    }
}

#[test]
fn readings_do_not_depend_on_how_often_they_are_read() {
    let e = ComponentError::noise(1e-3);
    let mk = || Instrument::new(timing(1000.0, 0.0037), vec![e], 9, 2, 0.0, 64);
    let (mut every, mut twice) = (mk(), mk());
    for k in 0..400 {
        let t = k as f64 * H;
        let x = (3.0 * t).sin();
        every.record(t, &[x]);
        twice.record(t, &[x + 1.0]);
        twice.read(t);
        // The master sets the inputs again at the same instant: the newer ones count.
        twice.record(t, &[x]);
        let (sa, va, _) = every.read(t);
        let (sa, va) = (sa, va[0]);
        let (sb, vb, _) = twice.read(t);
        assert_eq!(
            (sa.to_bits(), va.to_bits()),
            (sb.to_bits(), vb[0].to_bits())
        );
    }
}

#[test]
fn an_instrument_cannot_sample_beyond_the_plant_reports_it_has() {
    // Latency 0 and the plant's report for this instant not yet there (a master that
    // steps the instruments first): it shows the newest sample the history reaches.
    let mut inst = Instrument::new(timing(1000.0, 0.0), vec![exact()], 1, 0, 0.0, 64);
    inst.record(0.0, &[0.0]);
    inst.record(0.005, &[5.0]);
    let (stamp, v, _) = inst.read(0.010);
    assert!((stamp - 0.005).abs() < 1e-12);
    assert!((v[0] - 5.0).abs() < 1e-12);
}
