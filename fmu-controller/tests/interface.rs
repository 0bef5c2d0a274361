//! SPEC 7's interface: the names, causalities and units of the controller's variables, the
//! fine plant's outputs wired by name, and the direct feedthrough declared in the model
//! structure (outputs depend on inputs of the same instant).

mod common;

use common::Fmu;
use fmi_export::{Causality, Status, Variable};
use fmu_coarse::CoarseStage;
use fmu_controller::trajectory::{TrackKind, Trajectory};
use fmu_controller::Controller;
use fmu_fine::FineStage;

fn find<'a>(vars: &'a [Variable], name: &str) -> &'a Variable {
    vars.iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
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
    for (name, unit) in &outputs {
        let v = find(vars, name);
        assert_eq!(
            (v.causality, v.unit),
            (Causality::Output, Some(*unit)),
            "{name}"
        );
    }
    let mut inputs: Vec<(String, &str)> = ["x_A", "y_A", "z_A", "x_B", "y_B", "z_B"]
        .map(|n| (n.to_owned(), "m"))
        .to_vec();
    for n in ["phi_A", "theta_A", "psi_A", "alpha_B", "beta_B", "zeta_B"] {
        inputs.push((n.to_owned(), "rad"));
    }
    inputs.extend(indexed("phi_m", 4).into_iter().map(|n| (n, "rad")));
    inputs.extend(indexed("omega_m", 4).into_iter().map(|n| (n, "rad/s")));
    inputs.extend(["F_wind_x", "F_wind_y"].map(|n| (n.to_owned(), "N")));
    inputs.extend(indexed("tension", 4).into_iter().map(|n| (n, "N")));
    for (name, unit) in &inputs {
        let v = find(vars, name);
        assert_eq!(
            (v.causality, v.unit),
            (Causality::Input, Some(*unit)),
            "{name}"
        );
    }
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
    ] {
        assert_eq!(find(vars, name).causality, Causality::Parameter, "{name}");
    }
    assert_eq!(find(vars, "speed").range, Some((0.05, 0.5)));
    let counted = vars
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .count();
    assert_eq!(counted, outputs.len());
}

#[test]
fn every_plate_input_is_a_fine_plant_output_of_the_same_unit() {
    let c = Fmu::<Controller>::new(None);
    let fine = Fmu::<FineStage>::new(None);
    let plate_inputs = c
        .inst
        .table()
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Input && v.name.ends_with("_B"));
    let mut n = 0;
    for v in plate_inputs {
        let out = find(fine.inst.table().variables(), &v.name);
        assert_eq!(
            (out.causality, out.unit),
            (Causality::Output, v.unit),
            "{}",
            v.name
        );
        n += 1;
    }
    assert_eq!(n, 12, "pose and rates of plate B");
}

#[test]
fn outputs_declare_the_inputs_they_depend_on_at_the_same_instant() {
    let c = Fmu::<Controller>::new(None);
    let vars = c.inst.table().variables();
    let deps = |name: &str| -> Vec<&str> {
        find(vars, name)
            .depends_on
            .iter()
            .map(|&vr| vars[vr as usize].name.as_str())
            .collect()
    };
    let tau = deps("tau_1");
    for input in ["x_A", "y_A", "psi_A", "phi_m_4", "omega_m_1", "F_wind_y"] {
        assert!(tau.contains(&input), "tau_1 on {input}: {tau:?}");
    }
    assert!(!tau.contains(&"x_B"));
    assert!(
        deps("tau_pre_1").is_empty(),
        "the pre-tension follows the reference alone"
    );
    assert_eq!(deps("tau_hinf_2"), ["x_A", "y_A"]);
    assert_eq!(deps("e_B"), ["x_B", "y_B"]);
    let f = deps("f_6");
    assert!(
        f.contains(&"x_B") && f.contains(&"dzeta_B") && f.contains(&"z_A"),
        "{f:?}"
    );
    assert!(deps("x_ref").is_empty());
}

#[test]
fn every_coarse_input_is_a_coarse_plant_output_and_the_fmus_close_the_loop_by_name() {
    let mut c = common::controller("circle", 0.1, &[("enable_fine", false)]);
    let mut plant = Fmu::<CoarseStage>::new(None);
    assert!(
        plant.initialize() <= Status::Warning,
        "{}",
        plant.log.text()
    );
    let wires: Vec<(u32, u32)> = c
        .inst
        .table()
        .variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Input && !v.name.ends_with("_B"))
        .map(|(vr, v)| {
            let out = find(plant.inst.table().variables(), &v.name);
            assert_eq!(
                (out.causality, out.unit),
                (Causality::Output, v.unit),
                "{}",
                v.name
            );
            (plant.vr(&v.name), vr as u32)
        })
        .collect();
    assert_eq!(
        wires.len(),
        20,
        "pose, drum angles and rates, wind force, tensions"
    );
    let (from, to): (Vec<u32>, Vec<u32>) = wires.into_iter().unzip();
    let taus = ["tau_1", "tau_2", "tau_3", "tau_4"].map(|n| c.vr(n));
    let plant_taus = ["tau_1", "tau_2", "tau_3", "tau_4"].map(|n| plant.vr(n));
    let mut worst: f64 = 0.0;
    for k in 0..400 {
        let t = k as f64 * common::STEP;
        let mut y = vec![0.0; from.len()];
        assert!(plant.inst.get_real(&from, &mut y) <= Status::Warning);
        assert_eq!(c.inst.set_real(&to, &y), Status::Ok);
        let mut tau = [0.0; 4];
        assert!(c.inst.get_real(&taus, &mut tau) <= Status::Warning);
        worst = worst.max(c.get("e_A"));
        assert_eq!(plant.inst.set_real(&plant_taus, &tau), Status::Ok);
        assert!(c.inst.do_step(t, common::STEP) <= Status::Warning);
        assert!(
            plant.inst.do_step(t, common::STEP) <= Status::Warning,
            "{}",
            plant.log.text()
        );
    }
    println!("coarse FMU by name, 2 s of the circle: max e_A {worst:.3e} m");
    assert!(worst < 1e-3, "{worst}");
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
