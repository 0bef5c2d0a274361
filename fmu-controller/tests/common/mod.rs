//! What the controller's integration tests share: the printer as its users run it, in-process.
//!
//! The four models (CoarseStage, FineStage, Sensors, Controller) run as fmi-export instances
//! called in-process (no dlopen: a change to a model is tested without packaging it), wired by
//! the printer system's own description, `systems/printer.ssd` (the file `orchestrator run`
//! runs, so a test's loop is the users' loop), and stepped by the engine's master (crate
//! `cosim`), Gauss-Seidel or Jacobi. The chain is the real one: Coarse -> Fine -> Sensors ->
//! Controller -> the plants; the Controller sees nothing but what the instruments report.
//!
//! Instruments and drives are either the realistic defaults of the FMUs or ideal (the thesis's
//! assumptions, as the `ideal` scenario sets them). The errors judged are the true ones, the
//! plants' positions against the Controller's reference at the same communication point, as
//! the run summary reports them; the Controller's own `e_A` and `e_B` are its estimates.
#![allow(dead_code)] // each test binary uses its own part of this module

#[path = "../../../cosim/benches/in_process.rs"]
mod in_process;

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use cosim::master::{
    Algorithm, Component, Experiment, ParamSetting, Simulation, Slave, SlaveDescription,
    SlaveResult, StateIndex, VarRef,
};
use cosim::observe::{Series, TimeSeries};
use cosim::ssp::SystemDescription;
use fmi_export::Status;
pub use fmi_test::Fmu;
use fmu_coarse::CoarseStage;
use fmu_controller::Controller;
use fmu_fine::FineStage;
use fmu_sensors::Sensors;
pub use in_process::InProcess;

/// Communication step [s] (SPEC 4).
pub const STEP: f64 = 0.005;

/// The controller alone, configured: `trajectory`, `speed` and the switches `(name, on)`.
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

/// The workspace's root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The Controller's resources folder (the shipped H-infinity designs).
pub fn resources() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("resources")
}

/// The instruments and drives of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Hardware {
    /// The FMUs' defaults: trackers, encoders and load cells of the classes
    /// `fmu-sensors/README.md` names, drum motors and legs with their limits and lags.
    Realistic,
    /// The thesis's assumptions, as the `ideal` scenario sets them: every reading the true
    /// signal at once, every command delivered at once and in full.
    Ideal,
}

/// What [`Hardware::Ideal`] sets: `systems/scenarios/ideal.ssv` less what it shares with the
/// default scenario (the track, the wind, the controller terms), so the tests and the
/// scenario cannot disagree on what "ideal" means.
fn ideal_settings() -> Vec<ParamSetting> {
    let load = |name: &str| {
        let file = root().join(format!("systems/scenarios/{name}.ssv"));
        cosim::ssp::load_system_parameters(&file).unwrap_or_else(|e| panic!("scenario {name}: {e}"))
    };
    let default = load("spiral-wind");
    load("ideal")
        .into_iter()
        .filter(|s| !default.iter().any(|d| d.target == s.target))
        .collect()
}

/// A run of the printer system being set up: parameters (applied in order, the last value
/// wins) and the master.
#[derive(Clone)]
pub struct Printer {
    settings: Vec<ParamSetting>,
    algorithm: Algorithm,
    controller_first: bool,
    channels: Vec<String>,
}

/// A parameter value as the master sets it.
fn setting(target: &str, value: String) -> ParamSetting {
    let (component, variable) = target
        .split_once('.')
        .unwrap_or_else(|| panic!("{target} is not Component.variable"));
    ParamSetting {
        target: VarRef::new(component, variable),
        value,
        declared: None,
        origin: "test".into(),
    }
}

/// What a run records besides the extra channels asked for.
const CHANNELS: [&str; 13] = [
    "Controller.printing",
    "Coarse.x_A",
    "Coarse.y_A",
    "Fine.x_B",
    "Fine.y_B",
    "Controller.x_ref",
    "Controller.y_ref",
    "Controller.e_A",
    "Controller.e_B",
    "Controller.tau_1",
    "Controller.tau_2",
    "Controller.tau_3",
    "Controller.tau_4",
];

impl Printer {
    /// The printer system with its own values (no wind, the spiral at 0.1 m/s, every
    /// controller term on but the H-infinity one) and `hardware`, under Gauss-Seidel.
    pub fn new(hardware: Hardware) -> Self {
        let mut p = Printer {
            settings: Vec::new(),
            algorithm: Algorithm::GaussSeidel,
            controller_first: false,
            channels: CHANNELS.iter().map(|c| c.to_string()).collect(),
        };
        if hardware == Hardware::Ideal {
            p.settings.extend(ideal_settings());
        }
        p
    }

    /// Sets `target` (`Component.variable`) to `value`.
    pub fn set(mut self, target: &str, value: impl ToString) -> Self {
        self.settings.push(setting(target, value.to_string()));
        self
    }

    /// The Controller's track and speed [m/s].
    pub fn track(self, track: &str, speed: f64) -> Self {
        self.set("Controller.trajectory", track)
            .set("Controller.speed", speed)
    }

    /// Applies the shipped scenario `name` (`systems/scenarios/NAME.ssv`).
    pub fn scenario(mut self, name: &str) -> Self {
        let file = root().join(format!("systems/scenarios/{name}.ssv"));
        let set = cosim::ssp::load_system_parameters(&file)
            .unwrap_or_else(|e| panic!("scenario {name}: {e}"));
        self.settings.extend(set);
        self
    }

    /// The master's algorithm.
    pub fn algorithm(mut self, algorithm: Algorithm) -> Self {
        self.algorithm = algorithm;
        self
    }

    /// Gauss-Seidel with the Controller stepped first (then the plants, then the Sensors):
    /// the master's other order.
    pub fn controller_first(mut self) -> Self {
        self.controller_first = true;
        self
    }

    /// Also records `channels` (`Component.variable`).
    pub fn record(mut self, channels: &[&str]) -> Self {
        self.channels.extend(channels.iter().map(|c| c.to_string()));
        self
    }

    /// The simulation of `duration` [s], with `wrap` given each slave (component name,
    /// in-process slave) to put something of its own around it.
    pub fn simulation_with(
        &self,
        duration: f64,
        mut wrap: impl FnMut(&str, Box<dyn Slave>) -> Box<dyn Slave>,
    ) -> Simulation {
        let file = root().join("systems/printer.ssd");
        let system = SystemDescription::load(&file).unwrap_or_else(|e| panic!("{e}"));
        let mut components: Vec<Component> = system
            .components
            .iter()
            .map(|c| {
                let slave: Box<dyn Slave> = match c.name.as_str() {
                    "Coarse" => Box::new(InProcess::<CoarseStage>::new(&c.name)),
                    "Fine" => Box::new(InProcess::<FineStage>::new(&c.name)),
                    "Sensors" => Box::new(InProcess::<Sensors>::new(&c.name)),
                    "Controller" => Box::new(InProcess::<Controller>::with_resources(
                        &c.name,
                        Some(resources()),
                    )),
                    other => panic!("the printer system has an unknown component {other}"),
                };
                Component {
                    name: c.name.clone(),
                    slave: wrap(&c.name, slave),
                }
            })
            .collect();
        if self.controller_first {
            // The order rule takes the first slave in declaration order whose inputs do not
            // feed through: the Controller, once it is declared first.
            let at = components.iter().position(|c| c.name == "Controller");
            let c = components.remove(at.expect("a Controller"));
            components.insert(0, c);
        }
        let params: Vec<ParamSetting> = system
            .parameters
            .iter()
            .chain(&self.settings)
            .cloned()
            .collect();
        let experiment = Experiment {
            start: 0.0,
            stop: duration,
            step: STEP,
            algorithm: self.algorithm,
        };
        let sim = Simulation::new(components, &system.connections, &params, experiment)
            .unwrap_or_else(|e| panic!("{e}"));
        if self.controller_first {
            let first = &sim.names()[sim.order()[0]];
            assert_eq!(first, "Controller", "the master's order");
        }
        sim
    }

    /// Runs `duration` [s] and returns what was recorded at every communication point.
    pub fn run(&self, duration: f64) -> Run {
        self.run_with(duration, |_, slave| slave)
    }

    /// [`Printer::run`] with slaves wrapped as in [`Printer::simulation_with`].
    pub fn run_with(
        &self,
        duration: f64,
        wrap: impl FnMut(&str, Box<dyn Slave>) -> Box<dyn Slave>,
    ) -> Run {
        match self.attempt(duration, wrap) {
            (run, None) => run,
            (_, Some(e)) => panic!("the printer run failed: {e}"),
        }
    }

    /// Runs `duration` [s]; returns what was recorded up to the end or to a failure, and why
    /// it failed.
    pub fn attempt(
        &self,
        duration: f64,
        wrap: impl FnMut(&str, Box<dyn Slave>) -> Box<dyn Slave>,
    ) -> (Run, Option<String>) {
        let mut sim = self.simulation_with(duration, wrap);
        let points = sim.steps() + 1;
        let mut series =
            TimeSeries::new(self.channels.clone(), 1, points as usize + 1).expecting(points);
        let result = sim.run(&mut [&mut series], &AtomicBool::new(false));
        let run = Run {
            series: series.into_series(),
        };
        (run, result.err().map(|e| e.to_string()))
    }
}

/// What a run recorded: the plants' positions, the reference, the commands, and the extra
/// channels, at every communication point.
pub struct Run {
    /// The recorded channels.
    pub series: Series,
}

impl Run {
    /// The values of `name` (`Component.variable`, recorded).
    pub fn channel(&self, name: &str) -> &[f64] {
        self.series
            .channel(name)
            .unwrap_or_else(|| panic!("{name} was not recorded"))
    }

    /// The communication points [s].
    pub fn time(&self) -> &[f64] {
        self.series.time()
    }

    /// The last value of `name`.
    pub fn last(&self, name: &str) -> f64 {
        *self.channel(name).last().expect("a point")
    }

    /// The true error of the position `(x, y)` of a plant against the reference, per point.
    fn error(&self, x: &str, y: &str) -> Vec<f64> {
        let (x, y) = (self.channel(x), self.channel(y));
        let (xr, yr) = (
            self.channel("Controller.x_ref"),
            self.channel("Controller.y_ref"),
        );
        (0..x.len())
            .map(|k| (x[k] - xr[k]).hypot(y[k] - yr[k]))
            .collect()
    }

    /// The coarse error |(x_A - x_ref, y_A - y_ref)| per point [m].
    pub fn coarse_error(&self) -> Vec<f64> {
        self.error("Coarse.x_A", "Coarse.y_A")
    }

    /// The nozzle error |(x_B - x_ref, y_B - y_ref)| per point [m].
    pub fn nozzle_error(&self) -> Vec<f64> {
        self.error("Fine.x_B", "Fine.y_B")
    }

    /// The largest of `values` while the Controller's `printing` is on (recorded as 1).
    pub fn max_printing(&self, values: &[f64]) -> f64 {
        self.channel("Controller.printing")
            .iter()
            .zip(values)
            .filter(|(p, _)| **p != 0.0)
            .map(|(_, v)| *v)
            .fold(0.0, f64::max)
    }

    /// The largest of `values` from `from` [s] on.
    pub fn max_from(&self, values: &[f64], from: f64) -> f64 {
        self.time()
            .iter()
            .zip(values)
            .filter(|(t, _)| **t >= from - 1e-9)
            .map(|(_, v)| *v)
            .fold(0.0, f64::max)
    }

    /// Largest coarse error [m].
    pub fn max_coarse(&self) -> f64 {
        self.max_from(&self.coarse_error(), 0.0)
    }

    /// Largest nozzle error [m].
    pub fn max_nozzle(&self) -> f64 {
        self.max_from(&self.nozzle_error(), 0.0)
    }

    /// Smallest and largest drum torque command [N m].
    pub fn torque_range(&self) -> (f64, f64) {
        let mut range = (f64::MAX, f64::MIN);
        for i in 1..=4 {
            for &tau in self.channel(&format!("Controller.tau_{i}")) {
                range = (range.0.min(tau), range.1.max(tau));
            }
        }
        range
    }
}

/// What [`Around`] puts around a call: it gets the call's name and must run the call once.
pub type Hook = Box<dyn FnMut(&'static str, &mut dyn FnMut())>;

/// A slave that forwards every call to the one it wraps, and runs the stepping loop's calls
/// (get, set, step of Reals) inside a hook: for a test to watch them.
pub struct Around {
    /// The slave wrapped.
    pub inner: Box<dyn Slave>,
    /// The hook.
    pub hook: Hook,
}

impl Around {
    fn around(
        &mut self,
        call: &'static str,
        f: impl FnOnce(&mut dyn Slave) -> SlaveResult,
    ) -> SlaveResult {
        let (inner, mut f) = (&mut self.inner, Some(f));
        let mut result = Ok(());
        (self.hook)(call, &mut || {
            if let Some(f) = f.take() {
                result = f(inner.as_mut());
            }
        });
        result
    }
}

impl Slave for Around {
    fn description(&self) -> &SlaveDescription {
        self.inner.description()
    }
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> SlaveResult {
        self.inner.setup_experiment(start, stop)
    }
    fn enter_initialization_mode(&mut self) -> SlaveResult {
        self.inner.enter_initialization_mode()
    }
    fn exit_initialization_mode(&mut self) -> SlaveResult {
        self.inner.exit_initialization_mode()
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> SlaveResult {
        self.around("set_real", |s| s.set_real(vrs, values))
    }
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> SlaveResult {
        self.around("get_real", |s| s.get_real(vrs, values))
    }
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> SlaveResult {
        self.inner.set_integer(vrs, values)
    }
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> SlaveResult {
        self.inner.get_integer(vrs, values)
    }
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> SlaveResult {
        self.inner.set_boolean(vrs, values)
    }
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> SlaveResult {
        self.inner.get_boolean(vrs, values)
    }
    fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> SlaveResult {
        self.inner.set_string(vrs, values)
    }
    fn do_step(&mut self, time: f64, step: f64) -> SlaveResult {
        self.around("do_step", |s| s.do_step(time, step))
    }
    fn terminate(&mut self) -> SlaveResult {
        self.inner.terminate()
    }
    fn save_state(&mut self) -> Result<StateIndex, cosim::master::SlaveError> {
        self.inner.save_state()
    }
    fn restore_state(&mut self, state: StateIndex) -> SlaveResult {
        self.inner.restore_state(state)
    }
    fn release_state(&mut self, state: StateIndex) -> SlaveResult {
        self.inner.release_state(state)
    }
}
