//! The legs' motors in the FMU: the delivered force against the lag's and the limit's
//! analytic responses, and the thesis's platform when the drives are ideal.

use fmi_export::Status;
use fmi_test::Fmu;
use fmu_fine::FineStage;

const H: f64 = 0.005;

fn fine(params: &[(&str, f64)]) -> Fmu<FineStage> {
    Fmu::initialized(params)
}

fn forces(f: &mut Fmu<FineStage>, values: [f64; 6]) {
    assert_eq!(f.set_array("f", &values), Status::Ok);
}

fn holding(f: &mut Fmu<FineStage>) -> [f64; 6] {
    f.get_array("leg_force")
}

#[test]
fn ideal_legs_deliver_the_commands_and_move_the_plate_as_the_thesis_s() {
    let mut ideal = fine(&[("leg_f_max", 1e30), ("leg_time_constant", 0.0)]);
    let mut lagging = fine(&[]);
    let hold = holding(&mut ideal);
    for k in 0..200 {
        let t = k as f64 * H;
        let mut cmd = hold;
        cmd[0] += 5.0 * (7.0 * t).sin();
        cmd[3] -= 3.0;
        forces(&mut ideal, cmd);
        forces(&mut lagging, cmd);
        assert_eq!(ideal.steps(1, H), Status::Ok);
        assert_eq!(lagging.steps(1, H), Status::Ok);
        assert_eq!(holding(&mut ideal), cmd, "step {k}");
    }
    // A 1 ms lag is a small change of the response, but a change.
    let (a, b) = (ideal.get("x_B"), lagging.get("x_B"));
    assert!(a != b && (a - b).abs() < 0.01 * a.abs(), "{a} {b}");
}

#[test]
fn the_delivered_force_follows_a_command_step_as_the_lag_s_exponential() {
    let t_f = 2e-3;
    let mut f = fine(&[("leg_time_constant", t_f)]);
    let hold = holding(&mut f);
    let mut cmd = hold;
    cmd[4] += 20.0;
    for k in 1..=8 {
        forces(&mut f, cmd);
        assert_eq!(f.steps(1, H), Status::Ok);
        let t = k as f64 * H;
        let exact = cmd[4] - 20.0 * (-t / t_f).exp();
        let got = f.get("leg_force_5");
        assert!((got - exact).abs() < 1e-9, "t = {t}: {got} against {exact}");
    }
}

#[test]
fn the_force_limit_caps_the_delivered_force_and_is_reported() {
    let mut f = fine(&[("leg_f_max", 30.0), ("leg_time_constant", 0.0)]);
    let mut cmd = holding(&mut f);
    cmd[1] = 45.0;
    forces(&mut f, cmd);
    assert_eq!(f.steps(1, H), Status::Warning);
    assert!(f.log.last().contains("leg_f_max = 30"), "{}", f.log.last());
    assert_eq!(f.get("leg_force_2"), 30.0);
    assert!(f.get_bool("leg_limited"));
}

#[test]
fn a_non_positive_limit_and_a_negative_lag_are_refused_by_name() {
    for (name, value) in [
        ("leg_f_max", 0.0),
        ("leg_f_max", -200.0),
        ("leg_time_constant", -1e-3),
    ] {
        Fmu::<FineStage>::assert_refused(name, value);
    }
}
