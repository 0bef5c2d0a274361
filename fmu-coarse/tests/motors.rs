//! The drum motors in the FMU: the delivered torque against the lag's and the limits'
//! analytic responses, and the thesis's plant when the drives are ideal.

use fmi_export::Status;
use fmi_test::Fmu;
use fmu_coarse::dynamics::State;
use fmu_coarse::integrate::advance;
use fmu_coarse::params::Params;
use fmu_coarse::setup::setup;
use fmu_coarse::CoarseStage;

const H: f64 = 0.005;
const NONE: f64 = 1e30;

fn coarse(params: &[(&str, f64)]) -> Fmu<CoarseStage> {
    Fmu::initialized(params)
}

fn torques(f: &mut Fmu<CoarseStage>, tau: [f64; 4]) {
    assert_eq!(f.set_array("tau", &tau), Status::Ok);
}

#[test]
fn ideal_drives_give_the_thesis_plant_bit_for_bit() {
    let mut f = coarse(&[
        ("motor_tau_max", NONE),
        ("motor_tau_rate_max", NONE),
        ("motor_time_constant", 0.0),
        ("motor_omega_max", NONE),
    ]);
    let s = setup(&Params::default()).expect("default setup");
    let mut x: State<f64> = s.start;
    for k in 0..400 {
        let t = k as f64 * H;
        let tau = [
            2000.0 + 800.0 * (3.0 * t).sin(),
            2100.0,
            1900.0,
            2000.0 - 500.0 * t,
        ];
        torques(&mut f, tau);
        assert_eq!(f.steps(1, H), Status::Ok);
        x = advance(&s.plant, &x, tau, &mut |_| [0.0; 2], t, H, 5e-4).state;
        assert_eq!(f.get("x_A").to_bits(), x[0].to_bits(), "step {k}");
        assert_eq!(f.get("phi_m_3").to_bits(), x[8].to_bits(), "step {k}");
        assert!(!f.get_bool("motor_limited"));
    }
}

#[test]
fn the_delivered_torque_follows_a_command_step_as_the_lag_s_exponential() {
    let t_m = 2e-3;
    let mut f = coarse(&[("motor_time_constant", t_m)]);
    let start = f.get("motor_torque_1");
    let command = start + 1000.0;
    for k in 1..=10 {
        torques(&mut f, [command, start, start, start]);
        assert_eq!(f.steps(1, H), Status::Ok);
        let t = k as f64 * H;
        let exact = command - 1000.0 * (-t / t_m).exp();
        let got = f.get("motor_torque_1");
        assert!((got - exact).abs() < 1e-9, "t = {t}: {got} against {exact}");
    }
}

#[test]
fn the_torque_limit_caps_the_delivered_torque_and_is_reported() {
    let mut f = coarse(&[("motor_tau_max", 2500.0), ("motor_time_constant", 0.0)]);
    torques(&mut f, [4000.0, 2000.0, 2000.0, 2000.0]);
    let status = f.steps(1, H);
    assert_eq!(status, Status::Warning);
    assert!(
        f.log.last().contains("motor_tau_max = 2500"),
        "{}",
        f.log.last()
    );
    assert_eq!(f.get("motor_torque_1"), 2500.0);
    assert!(f.get_bool("motor_limited"));
    // Back within the limit: the flag clears.
    torques(&mut f, [2000.0; 4]);
    assert_eq!(f.steps(1, H), Status::Ok);
    assert!(!f.get_bool("motor_limited"));
}

#[test]
fn the_slew_rate_limit_makes_a_ramp() {
    let rate = 1e5;
    let mut f = coarse(&[("motor_tau_rate_max", rate), ("motor_time_constant", 0.0)]);
    let start = f.get("motor_torque_2");
    for k in 1..=4 {
        torques(&mut f, [start, start + 3000.0, start, start]);
        f.steps(1, H);
        let expected = (start + rate * k as f64 * H).min(start + 3000.0);
        assert!(
            (f.get("motor_torque_2") - expected).abs() < 1e-6,
            "step {k}"
        );
    }
}

#[test]
fn non_positive_limits_and_a_negative_lag_are_refused_by_name() {
    for (name, value) in [
        ("motor_tau_max", 0.0),
        ("motor_tau_max", -12_000.0),
        ("motor_tau_rate_max", 0.0),
        ("motor_tau_rate_max", -1.0),
        ("motor_omega_max", 0.0),
        ("motor_omega_max", -15.0),
        ("motor_time_constant", -1e-3),
    ] {
        Fmu::<CoarseStage>::assert_refused(name, value);
    }
}

#[test]
fn the_speed_limit_holds_an_overspeeding_drum_within_its_analytic_bound() {
    // Drum 1 is pulled 1500 N m above its holding torque. Beyond motor_omega_max the limiter
    // takes K = I_m / max(T_m, 4 dt) per rad/s of overspeed away (dt the 0.5 ms sub-step),
    // so the drum cannot pass omega_max + 1500 N m / K, the overspeed at which the limiter
    // cancels the whole excess before the cable's tension, which only grows as the drum
    // winds, takes any of it.
    let run = |omega_max: f64| {
        let mut f = coarse(&[("motor_omega_max", omega_max), ("motor_time_constant", 0.0)]);
        let start = f.get("motor_torque_1");
        let mut peak: f64 = 0.0;
        let mut warned = false;
        for _ in 0..20 {
            torques(&mut f, [start + 1500.0, start, start, start]);
            warned |= f.steps(1, H) == Status::Warning;
            peak = peak.max(f.get("omega_m_1"));
        }
        (peak, warned, f.log.text())
    };
    let k = 1.0 / (4.0 * 5e-4);
    let (free, _, _) = run(NONE);
    let (held, warned, log) = run(1.0);
    println!(
        "drum 1 peak rate: {free:.3} rad/s free, {held:.3} rad/s at a 1 rad/s limit (bound {:.3})",
        1.0 + 1500.0 / k
    );
    assert!(held > 1.0 && held <= 1.0 + 1500.0 / k, "{held}");
    assert!(free > 2.0 * held, "{free}");
    assert!(warned && log.contains("motor_omega_max = 1 rad/s"), "{log}");
}
