//! What the controller's integration tests share: the controller driven through the FMI
//! layer by variable name (crate `fmi-test`), and the coarse plant (crate `fmu-coarse`,
//! through its Rust API) wired to it as the orchestrator wires the FMUs.
#![allow(dead_code)] // each test binary uses its own part of this module

use fmi_export::Status;
pub use fmi_test::Fmu;
use fmu_coarse::dynamics::{State, DRUM, VEL};
use fmu_coarse::integrate::advance;
use fmu_coarse::params::Params;
use fmu_coarse::plant::Plant;
use fmu_controller::Controller;
use printer_physics::rotation::q_a;

/// Communication step [s] (SPEC 4).
pub const STEP: f64 = 0.005;

/// The controller, configured: `trajectory`, `speed` and the switches `(name, on)`.
pub fn controller(track: &str, speed: f64, switches: &[(&str, bool)]) -> Fmu<Controller> {
    let mut c = Fmu::<Controller>::new(None);
    assert_eq!(c.set_string("trajectory", track), Status::Ok);
    assert_eq!(c.set_reals(&[("speed", speed)]), Status::Ok);
    for (name, on) in switches {
        assert_eq!(c.set_bool(name, *on), Status::Ok);
    }
    assert!(c.initialize() <= Status::Warning, "{}", c.log.text());
    c
}

/// The nominal coarse plant (no misalignment, no wind) at its start equilibrium.
pub struct Coarse {
    /// Plant constants.
    pub plant: Plant,
    /// State.
    pub x: State<f64>,
    /// Constant wind force on the unit (F_x, F_y) [N].
    pub wind: [f64; 2],
    /// Whether the wind force is measured (the outputs F_wind_x, F_wind_y are wired).
    pub wind_measured: bool,
    internal_step: f64,
}

impl Coarse {
    /// Default parameters, started at rest at the origin.
    pub fn nominal() -> Self {
        Coarse::with(Params::default())
    }

    /// The plant with `params` (misalignment, deflection), started as its setup says.
    pub fn with(params: Params) -> Self {
        let setup = fmu_coarse::setup::setup(&params).expect("default plant sets up");
        Coarse {
            plant: setup.plant,
            x: setup.start,
            wind: [0.0; 2],
            wind_measured: false,
            internal_step: params.internal_step,
        }
    }

    /// The plant's outputs under the names of SPEC 7 that the controller takes.
    pub fn outputs(&self) -> Vec<(String, f64)> {
        let x = &self.x;
        let mut out = Vec::new();
        for (k, n) in ["x_A", "y_A", "z_A", "phi_A", "theta_A", "psi_A"]
            .iter()
            .enumerate()
        {
            out.push((n.to_string(), x[k]));
        }
        let q = q_a(x[3], x[4], x[5]);
        let cables = fmu_coarse::dynamics::cables(&self.plant, x, &q);
        for i in 0..4 {
            out.push((format!("phi_m_{}", i + 1), x[DRUM + i]));
            out.push((format!("omega_m_{}", i + 1), x[VEL + DRUM + i]));
            out.push((format!("tension_{}", i + 1), cables[i].t));
        }
        if self.wind_measured {
            out.push(("F_wind_x".into(), self.wind[0]));
            out.push(("F_wind_y".into(), self.wind[1]));
        }
        out
    }

    /// Advances over `h` with torques `tau` held, in the constant wind.
    pub fn advance(&mut self, tau: [f64; 4], t: f64, h: f64) {
        let wind = self.wind;
        self.x = advance(
            &self.plant,
            &self.x,
            tau,
            &mut |_| wind,
            t,
            h,
            self.internal_step,
        )
        .state;
    }
}

/// Result of a closed-loop run.
pub struct Run {
    /// Largest coarse error e_A [m].
    pub max_error: f64,
    /// Its time [s].
    pub at: f64,
    /// Largest drum torque command [N m].
    pub max_tau: f64,
    /// Smallest drum torque command [N m].
    pub min_tau: f64,
}

/// Controller and nominal coarse plant in a loop for `duration` [s]: at every communication
/// point the controller reads the plant's outputs and answers with torques of the same
/// instant, which the plant holds over the step.
pub fn closed_loop(c: &mut Fmu<Controller>, duration: f64) -> Run {
    closed_loop_with(c, Coarse::nominal(), duration)
}

/// [`closed_loop`] with a given plant.
pub fn closed_loop_with(c: &mut Fmu<Controller>, mut plant: Coarse, duration: f64) -> Run {
    let steps = (duration / STEP).round() as usize;
    let taus = ["tau_1", "tau_2", "tau_3", "tau_4"].map(|n| c.vr(n));
    let e_a = c.vr("e_A");
    let names: Vec<String> = plant.outputs().into_iter().map(|(n, _)| n).collect();
    let vrs: Vec<u32> = names.iter().map(|n| c.vr(n)).collect();
    let mut run = Run {
        max_error: 0.0,
        at: 0.0,
        max_tau: f64::MIN,
        min_tau: f64::MAX,
    };
    for k in 0..steps {
        let t = k as f64 * STEP;
        let values: Vec<f64> = plant.outputs().into_iter().map(|(_, v)| v).collect();
        assert_eq!(
            c.inst.set_real(&vrs, &values),
            Status::Ok,
            "{}",
            c.log.text()
        );
        let mut tau = [0.0; 4];
        assert!(
            c.inst.get_real(&taus, &mut tau) <= Status::Warning,
            "{}",
            c.log.text()
        );
        let mut e = [0.0];
        c.inst.get_real(&[e_a], &mut e);
        if e[0] > run.max_error {
            run.max_error = e[0];
            run.at = t;
        }
        run.max_tau = run
            .max_tau
            .max(tau.iter().copied().fold(f64::MIN, f64::max));
        run.min_tau = run
            .min_tau
            .min(tau.iter().copied().fold(f64::MAX, f64::min));
        assert!(
            c.inst.do_step(t, STEP) <= Status::Warning,
            "{}",
            c.log.text()
        );
        plant.advance(tau, t, STEP);
    }
    run
}

/// Largest errors of a run with both stages.
pub struct NozzleRun {
    /// Largest coarse error e_A [m].
    pub e_a: f64,
    /// Largest nozzle error e_B [m].
    pub e_b: f64,
    /// Largest nozzle error after the first second [m] (past the start transient of a
    /// misaligned plant, which starts away from its equilibrium).
    pub e_b_late: f64,
    /// Largest coarse error after the first ten seconds [m] (past that transient and the
    /// anchors' identification).
    pub e_a_late: f64,
}

/// The order in which [`nozzle_loop_in`] steps the three models.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Order {
    /// The controller reads the plants' outputs at t, answers, and steps from t with them;
    /// then the plants step: every model steps from the inputs of the same instant.
    SameInstant,
    /// The orchestrator's default Gauss-Seidel order (Coarse, Fine, Controller): the plants
    /// step first, then the controller gets their outputs at t + h as its inputs for
    /// `do_step(t)`, and its outputs are read at t + h for the plants' next step.
    GaussSeidel,
}

/// The three models in a loop, as the orchestrator wires the FMUs: the nominal coarse plant,
/// the fine plant (`fmu-fine` through its FMI instance, its base the coarse pose of the same
/// instant) and the controller; every model holds its inputs over the step.
pub fn nozzle_loop(c: &mut Fmu<Controller>, duration: f64) -> NozzleRun {
    nozzle_loop_in(c, Coarse::nominal(), duration, Order::SameInstant)
}

/// [`nozzle_loop`] with a given coarse plant, in a given order.
pub fn nozzle_loop_in(
    c: &mut Fmu<Controller>,
    mut coarse: Coarse,
    duration: f64,
    order: Order,
) -> NozzleRun {
    use fmu_fine::FineStage;
    const BASE: [&str; 6] = ["x_A", "y_A", "z_A", "phi_A", "theta_A", "psi_A"];
    const PLATE: [&str; 12] = [
        "x_B", "y_B", "z_B", "alpha_B", "beta_B", "zeta_B", "vx_B", "vy_B", "vz_B", "dalpha_B",
        "dbeta_B", "dzeta_B",
    ];
    const LEGS: [&str; 6] = ["f_1", "f_2", "f_3", "f_4", "f_5", "f_6"];
    let mut fine = Fmu::<FineStage>::new(None);
    let base = |coarse: &Coarse| -> Vec<(&'static str, f64)> {
        BASE.iter().copied().zip(coarse.x.iter().copied()).collect()
    };
    assert_eq!(fine.set_reals(&base(&coarse)), Status::Ok);
    assert!(fine.initialize() <= Status::Warning, "{}", fine.log.text());
    let mut run = NozzleRun {
        e_a: 0.0,
        e_b: 0.0,
        e_b_late: 0.0,
        e_a_late: 0.0,
    };
    // The plants' outputs as the controller's inputs.
    let feed = |c: &mut Fmu<Controller>, coarse: &Coarse, fine: &mut Fmu<FineStage>| {
        let measured = coarse.outputs();
        let pairs: Vec<(&str, f64)> = measured.iter().map(|(n, v)| (n.as_str(), *v)).collect();
        assert_eq!(c.set_reals(&pairs), Status::Ok);
        let plate: Vec<(&str, f64)> = PLATE.iter().map(|n| (*n, fine.get(n))).collect();
        assert_eq!(c.set_reals(&plate), Status::Ok);
    };
    // The controller's commands, and the errors of the same evaluation.
    let mut read = |c: &mut Fmu<Controller>, t: f64| {
        let tau = ["tau_1", "tau_2", "tau_3", "tau_4"].map(|n| c.get(n));
        let legs: Vec<(&'static str, f64)> = LEGS.iter().map(|n| (*n, c.get(n))).collect();
        let e_b = c.get("e_B");
        run.e_a = run.e_a.max(c.get("e_A"));
        run.e_b = run.e_b.max(e_b);
        if t >= 1.0 {
            run.e_b_late = run.e_b_late.max(e_b);
        }
        if t >= 10.0 {
            run.e_a_late = run.e_a_late.max(c.get("e_A"));
        }
        (tau, legs)
    };
    let step_controller = |c: &mut Fmu<Controller>, t: f64| {
        let status = c.inst.do_step(t, STEP);
        assert!(status <= Status::Warning, "{}", c.log.text());
    };
    feed(c, &coarse, &mut fine);
    let mut commands = read(c, 0.0);
    for k in 0..(duration / STEP).round() as usize {
        let t = k as f64 * STEP;
        if order == Order::SameInstant {
            feed(c, &coarse, &mut fine);
            commands = read(c, t);
            step_controller(c, t);
        } else {
            coarse.advance(commands.0, t, STEP);
        }
        assert_eq!(fine.set_reals(&base(&coarse)), Status::Ok);
        assert_eq!(fine.set_reals(&commands.1), Status::Ok);
        assert!(
            fine.inst.do_step(t, STEP) <= Status::Warning,
            "{}",
            fine.log.text()
        );
        if order == Order::SameInstant {
            coarse.advance(commands.0, t, STEP);
        } else {
            feed(c, &coarse, &mut fine);
            step_controller(c, t);
            commands = read(c, t + STEP);
        }
    }
    run
}
