//! The printer system's benchmark: `cargo bench -p printer-lab --bench printer` after
//! `cargo xtask package` (or with `ORCHESTRATOR_PRINTER_SSP=path.ssp`).
//!
//! The `benchmark` scenario (spiral at 0.1 m/s with turbulent wind, 390 s, 78 000 steps of
//! 5 ms), with `Controller.enable_hinf=false`, run three ways in the same process so that the
//! differences are the layers and not the machine:
//! - (a) the packaged FMUs of `printer.ssp` (unzipped and dlopened once, before timing)
//!   through the engine's `Execution`: C ABI and master, what `orchestrator run` does without
//!   its CSV, plots and summary;
//! - (b) the same four models as in-process fmi-export instances given to the same
//!   `Execution` in place of the FMUs, through the same master;
//! - (c) the same instances stepped by a hand-wired Gauss-Seidel loop: same connections
//!   (resolved by name from the same file), same parameters in the same order, same steps, no
//!   master.
//!
//! The engine's overhead is (a - c) / c. The models cannot be stepped without an
//! `Instance` (their `Context` is private to fmi-export), so (c) keeps the export layer's
//! per-call checks: they are inside every FMU as well, so they are not the orchestrator's.
//!
//! A benchmark that compared different computations would be meaningless, so before timing
//! one run of each records a checksum of every output at every communication point, and the
//! three must agree bit for bit; every timed run's final outputs are compared too. Packaged
//! FMUs whose GUID (a hash of the variable table) is not the linked model's are refused up
//! front as stale (rerun `cargo xtask package`); a change inside a step function that keeps
//! the table shows up in the checksums.

#[path = "../../cosim/benches/in_process.rs"]
mod in_process;

use std::hash::{DefaultHasher, Hash, Hasher};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

use cosim::execution::{Execution, Source, System};
use cosim::fmu::ModelDescription;
use cosim::master::{
    Connection, Experiment, ParamSetting, Ports, RunError, Simulation, Slave, SlaveDescription,
    SlaveError, SlaveResult, StateIndex, VarRef,
};
use cosim::observe::Observer;
use fmi_export::{Causality, Instance, MemorySink, Model, Status, VarType};
use fmu_coarse::CoarseStage;
use fmu_controller::Controller;
use fmu_fine::FineStage;
use fmu_sensors::Sensors;
use in_process::InProcess;

/// Timed runs of each variant; the figures are their medians.
const REPETITIONS: usize = 7;

/// The hand-wired loop's fixed order; checked against the master's evaluation order.
const ORDER: [&str; 4] = ["Coarse", "Fine", "Sensors", "Controller"];

/// The system loaded once (its FMUs unzipped and dlopened), and what the CLI would add to it.
struct Bench {
    system: System,
    extra: Vec<ParamSetting>,
    stop: f64,
}

/// The system as `orchestrator run --scenario benchmark --param Controller.enable_hinf=false`
/// sets it up: the file's values, then the scenario's, then the flag's (the last wins).
fn system() -> Bench {
    let file = std::env::var_os("ORCHESTRATOR_PRINTER_SSP").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/fmu/printer.ssp"),
        PathBuf::from,
    );
    let system = System::load(&Source::Ssp(file))
        .unwrap_or_else(|e| panic!("{e} (build it with `cargo xtask package`)"));
    let scenario = printer_lab::scenario::find("benchmark").expect("the benchmark scenario");
    let mut extra = scenario.settings().expect("the benchmark's parameter set");
    extra.push(ParamSetting {
        target: VarRef::new("Controller", "enable_hinf"),
        value: "false".into(),
        declared: None,
        origin: "bench".into(),
    });
    Bench {
        system,
        extra,
        stop: scenario.stop_time.expect("the benchmark's stop time"),
    }
}

impl Bench {
    /// The run of the system, with `slaves` (component, slave) in place of its FMUs.
    fn execution(&self, slaves: Vec<(String, Box<dyn Slave>)>) -> Execution<'_> {
        let execution = Execution::new(&self.system)
            .parameters(self.extra.iter().cloned())
            .stop(self.stop);
        slaves
            .into_iter()
            .fold(execution, |e, (name, slave)| e.slave(&name, slave))
    }

    /// What the hand-wired loop follows, as the execution resolves it.
    fn plan(&self) -> Plan {
        let e = self.execution(Vec::new());
        Plan {
            experiment: e.experiment().expect("the benchmark's experiment"),
            params: e.settings().cloned().collect(),
            connections: self.system.connections().to_vec(),
        }
    }
}

/// (c)'s instructions: the experiment, every parameter in the order the master sets them (the
/// last value wins) and the connections.
struct Plan {
    experiment: Experiment,
    params: Vec<ParamSetting>,
    connections: Vec<Connection>,
}

/// Every output at every communication point, hashed: equal digests mean equal bits (up to a
/// 64-bit collision).
#[derive(Default)]
struct Checksum {
    points: Vec<u64>,
}

impl Observer for Checksum {
    fn start(&mut self, _names: &[String], _outputs: &[Ports]) -> std::io::Result<()> {
        Ok(())
    }
    fn record(&mut self, time: f64, outputs: &[Ports]) -> std::io::Result<()> {
        let mut h = DefaultHasher::new();
        time.to_bits().hash(&mut h);
        for p in outputs {
            p.real.iter().for_each(|x| x.to_bits().hash(&mut h));
            p.int.hash(&mut h);
            p.bool.hash(&mut h);
        }
        self.points.push(h.finish());
        Ok(())
    }
    fn finish(&mut self, _error: Option<&RunError>) -> std::io::Result<()> {
        Ok(())
    }
}

/// Linux reports the times of `/proc/*/stat` in USER_HZ ticks, 100 per second (a fixed ABI).
const USER_HZ: f64 = 100.0;

/// CPU time of the calling thread so far (user + system), 10 ms resolution. On 2 shared cores
/// the wall time also counts the time other processes had the core; this does not.
fn cpu_time() -> Duration {
    let stat = std::fs::read_to_string("/proc/thread-self/stat").expect("Linux /proc");
    // The fields after the command name (which may contain spaces) in parentheses.
    let fields: Vec<&str> = stat[stat.rfind(')').expect("stat format") + 2..]
        .split(' ')
        .collect();
    let ticks: f64 = fields[11..13]
        .iter()
        .map(|f| f.parse::<f64>().expect("utime, stime"))
        .sum();
    Duration::from_secs_f64(ticks / USER_HZ)
}

/// Wall and CPU time of one timed section.
struct Clock {
    wall: Instant,
    cpu: Duration,
}

impl Clock {
    fn start() -> Self {
        Clock {
            wall: Instant::now(),
            cpu: cpu_time(),
        }
    }

    /// [wall, CPU] since the start.
    fn read(&self) -> [Duration; 2] {
        [self.wall.elapsed(), cpu_time() - self.cpu]
    }
}

/// A run's wall and CPU time (initialization, stepping, termination) and its final outputs.
struct Outcome {
    times: [Duration; 2],
    outputs: Vec<Ports>,
}

/// Runs the system through the master (which must choose [`ORDER`]), with `slaves` in place
/// of those FMUs.
fn through_master(
    sys: &Bench,
    slaves: Vec<(String, Box<dyn Slave>)>,
    observers: &mut [&mut dyn Observer],
) -> Outcome {
    let mut sim: Simulation = sys
        .execution(slaves)
        .build()
        .expect("the printer system wires");
    let order: Vec<&str> = sim
        .order()
        .iter()
        .map(|&i| sim.names()[i].as_str())
        .collect();
    assert_eq!(order, ORDER, "the master's Gauss-Seidel order");
    let clock = Clock::start();
    sim.run(observers, &AtomicBool::new(false))
        .expect("the benchmark run completes");
    Outcome {
        times: clock.read(),
        outputs: sim.outputs().to_vec(),
    }
}

/// (b): the linked model behind each component name, as an in-process slave.
fn in_process_slaves(sys: &Bench) -> Vec<(String, Box<dyn Slave>)> {
    sys.system
        .components()
        .map(|(name, _)| {
            let slave: Box<dyn Slave> = match name {
                "Coarse" => Box::new(InProcess::<CoarseStage>::new(name)),
                "Fine" => Box::new(InProcess::<FineStage>::new(name)),
                "Sensors" => Box::new(InProcess::<Sensors>::new(name)),
                "Controller" => Box::new(InProcess::<Controller>::new(name)),
                other => panic!("component {other} is not part of the printer system"),
            };
            (name.to_string(), slave)
        })
        .collect()
}

/// The GUID of the model description `M`'s variable table generates.
fn linked_guid<M: Model>() -> String {
    let xml = fmi_export::description::model_description::<M>().expect("valid variable table");
    ModelDescription::parse(&xml, Path::new("linked"))
        .expect("valid model description")
        .guid
}

/// (d): a slave with a printer model's interface that computes nothing, so that a run
/// through the master measures the master's own cost for this system's wiring (copies,
/// calls, non-finite checks) without the plants' cost and its noise.
struct Hollow(SlaveDescription);

impl Slave for Hollow {
    fn description(&self) -> &SlaveDescription {
        &self.0
    }
    fn setup_experiment(&mut self, _start: f64, _stop: Option<f64>) -> SlaveResult {
        Ok(())
    }
    fn enter_initialization_mode(&mut self) -> SlaveResult {
        Ok(())
    }
    fn exit_initialization_mode(&mut self) -> SlaveResult {
        Ok(())
    }
    fn set_real(&mut self, _vrs: &[u32], _values: &[f64]) -> SlaveResult {
        Ok(())
    }
    fn get_real(&mut self, _vrs: &[u32], _values: &mut [f64]) -> SlaveResult {
        Ok(())
    }
    fn set_integer(&mut self, _vrs: &[u32], _values: &[i32]) -> SlaveResult {
        Ok(())
    }
    fn get_integer(&mut self, _vrs: &[u32], _values: &mut [i32]) -> SlaveResult {
        Ok(())
    }
    fn set_boolean(&mut self, _vrs: &[u32], _values: &[i32]) -> SlaveResult {
        Ok(())
    }
    fn get_boolean(&mut self, _vrs: &[u32], _values: &mut [i32]) -> SlaveResult {
        Ok(())
    }
    fn set_string(&mut self, _vrs: &[u32], _values: &[&str]) -> SlaveResult {
        Ok(())
    }
    fn do_step(&mut self, _time: f64, _step: f64) -> SlaveResult {
        Ok(())
    }
    fn terminate(&mut self) -> SlaveResult {
        Ok(())
    }
    fn save_state(&mut self) -> Result<StateIndex, SlaveError> {
        Ok(StateIndex(0))
    }
    fn restore_state(&mut self, _state: StateIndex) -> SlaveResult {
        Ok(())
    }
    fn release_state(&mut self, _state: StateIndex) -> SlaveResult {
        Ok(())
    }
}

/// (d): hollow slaves with the packaged FMUs' descriptions.
fn hollow_slaves(sys: &Bench) -> Vec<(String, Box<dyn Slave>)> {
    sys.system
        .components()
        .map(|(name, fmu)| {
            let slave: Box<dyn Slave> = Box::new(Hollow(fmu.description().clone()));
            (name.to_string(), slave)
        })
        .collect()
}

/// A failed call in the hand-wired loop would time a different run: stop instead.
fn ok(call: &str, name: &str, s: Status) {
    assert!(s <= Status::Warning, "{name}: {call} returned {s:?}");
}

/// One model's connected ports, resolved to value references once.
#[derive(Default)]
struct Wiring {
    /// Connected inputs: value references, values and where each comes from (node in
    /// [`ORDER`], index into that node's `output_vrs`).
    input_vrs: Vec<u32>,
    inputs: Vec<f64>,
    sources: Vec<(usize, usize)>,
    /// The outputs some connection reads.
    output_vrs: Vec<u32>,
}

/// (c): one model's instance, its wiring, and every output in the master's layout (read only
/// in the checksum run).
struct Node<M: Model> {
    name: &'static str,
    instance: Instance<M>,
    wiring: Wiring,
    all: Ports,
}

impl<M: Model> Node<M> {
    fn new(name: &'static str) -> Self {
        let instance = Instance::new(name, None, Box::new(MemorySink::default()), false)
            .expect("the model instantiates");
        let mut all = Ports::default();
        for (vr, v) in instance.table().variables().iter().enumerate() {
            if v.causality != Causality::Output {
                continue;
            }
            let (vrs, names) = match v.var_type() {
                VarType::Real => (&mut all.real_vrs, &mut all.real_names),
                VarType::Integer => (&mut all.int_vrs, &mut all.int_names),
                VarType::Boolean => (&mut all.bool_vrs, &mut all.bool_names),
                VarType::String => continue,
            };
            vrs.push(vr as u32);
            names.push(v.name.clone());
        }
        all.real.resize(all.real_vrs.len(), 0.0);
        all.int.resize(all.int_vrs.len(), 0);
        all.bool.resize(all.bool_vrs.len(), 0);
        Node {
            name,
            instance,
            wiring: Wiring::default(),
            all,
        }
    }

    fn call(&mut self, call: &str, f: impl FnOnce(&mut Instance<M>) -> Status) {
        let s = f(&mut self.instance);
        ok(call, self.name, s);
    }

    /// What the master does before initialization: the start time, then the parameters in
    /// the order given (the last value wins).
    fn setup(&mut self, sys: &Plan) {
        self.call("setup_experiment", |i| {
            i.setup_experiment(sys.experiment.start)
        });
        let name = self.name;
        for p in sys.params.iter().filter(|p| p.target.component == name) {
            let (vr, v) = self
                .instance
                .table()
                .by_name(&p.target.variable)
                .expect("a parameter of the model");
            let (vr, ty) = (vr, v.var_type());
            self.call("set", |i| match ty {
                VarType::Real => i.set_real(&[vr], &[p.value.parse().expect("a Real")]),
                VarType::Integer => i.set_integer(&[vr], &[p.value.parse().expect("an Integer")]),
                VarType::Boolean => i.set_boolean(
                    &[vr],
                    &[cosim::xml::parse_bool(&p.value, "").expect("a Boolean")],
                ),
                VarType::String => i.set_string(&[vr], &[p.value.as_str()]),
            });
        }
    }

    /// Copies the connected outputs in (newest values: Gauss-Seidel) and sets them.
    fn set_inputs(&mut self, outputs: &[Vec<f64>]) {
        let w = &mut self.wiring;
        for (x, &(node, i)) in w.inputs.iter_mut().zip(&w.sources) {
            *x = outputs[node][i];
        }
        ok(
            "set_real",
            self.name,
            self.instance.set_real(&w.input_vrs, &w.inputs),
        );
    }

    fn get_outputs(&mut self, out: &mut [f64]) {
        ok(
            "get_real",
            self.name,
            self.instance.get_real(&self.wiring.output_vrs, out),
        );
    }

    /// One Gauss-Seidel stage: inputs in, step, connected outputs out.
    fn step(&mut self, time: f64, h: f64, outputs: &mut [Vec<f64>], me: usize) {
        self.set_inputs(outputs);
        self.call("do_step", |i| i.do_step(time, h));
        self.get_outputs(&mut outputs[me]);
    }

    /// Reads every output into the master's layout.
    fn read_all(&mut self) -> Ports {
        let a = &mut self.all;
        ok(
            "get_real",
            self.name,
            self.instance.get_real(&a.real_vrs, &mut a.real),
        );
        ok(
            "get_integer",
            self.name,
            self.instance.get_integer(&a.int_vrs, &mut a.int),
        );
        ok(
            "get_boolean",
            self.name,
            self.instance.get_boolean(&a.bool_vrs, &mut a.bool),
        );
        a.clone()
    }
}

/// (c): the four instances and their connected outputs, indexed as [`ORDER`].
struct Direct {
    coarse: Node<CoarseStage>,
    fine: Node<FineStage>,
    sensors: Node<Sensors>,
    controller: Node<Controller>,
    outputs: Vec<Vec<f64>>,
}

impl Direct {
    /// Instantiates the models and resolves every connection of the file by name.
    fn new(sys: &Plan) -> Self {
        let mut d = Direct {
            coarse: Node::new(ORDER[0]),
            fine: Node::new(ORDER[1]),
            sensors: Node::new(ORDER[2]),
            controller: Node::new(ORDER[3]),
            outputs: Vec::new(),
        };
        let index = |name: &str| {
            ORDER
                .iter()
                .position(|n| *n == name)
                .unwrap_or_else(|| panic!("component {name} is not part of the printer system"))
        };
        let vr = |table: &fmi_export::Table, r: &VarRef| {
            table
                .by_name(&r.variable)
                .unwrap_or_else(|| panic!("{}.{} is not a variable", r.component, r.variable))
                .0
        };
        for c in &sys.connections {
            let (from, to) = (index(&c.from.component), index(&c.to.component));
            let (w, table) = d.node(from);
            let out = vr(table, &c.from);
            let slot = w.output_vrs.iter().position(|&v| v == out);
            let slot = slot.unwrap_or_else(|| {
                w.output_vrs.push(out);
                w.output_vrs.len() - 1
            });
            let (w, table) = d.node(to);
            w.input_vrs.push(vr(table, &c.to));
            w.inputs.push(0.0);
            w.sources.push((from, slot));
        }
        d.outputs = (0..ORDER.len())
            .map(|i| vec![0.0; d.node(i).0.output_vrs.len()])
            .collect();
        d
    }

    fn node(&mut self, i: usize) -> (&mut Wiring, &fmi_export::Table) {
        match i {
            0 => (&mut self.coarse.wiring, self.coarse.instance.table()),
            1 => (&mut self.fine.wiring, self.fine.instance.table()),
            2 => (&mut self.sensors.wiring, self.sensors.instance.table()),
            _ => (
                &mut self.controller.wiring,
                self.controller.instance.table(),
            ),
        }
    }

    /// The master's initialization, by hand: setup and parameters, enter, one exchange pass
    /// per model (the fine stage starts from the coarse stage's initial pose), exit.
    fn initialize(&mut self, sys: &Plan) {
        self.coarse.setup(sys);
        self.fine.setup(sys);
        self.sensors.setup(sys);
        self.controller.setup(sys);
        let enter = "enter_initialization_mode";
        self.coarse.call(enter, |i| i.enter_initialization_mode());
        self.fine.call(enter, |i| i.enter_initialization_mode());
        self.sensors.call(enter, |i| i.enter_initialization_mode());
        self.controller
            .call(enter, |i| i.enter_initialization_mode());
        let o = &mut self.outputs;
        for _ in 0..ORDER.len() {
            self.coarse.set_inputs(o);
            self.coarse.get_outputs(&mut o[0]);
            self.fine.set_inputs(o);
            self.fine.get_outputs(&mut o[1]);
            self.sensors.set_inputs(o);
            self.sensors.get_outputs(&mut o[2]);
            self.controller.set_inputs(o);
            self.controller.get_outputs(&mut o[3]);
        }
        let exit = "exit_initialization_mode";
        self.coarse.call(exit, |i| i.exit_initialization_mode());
        self.fine.call(exit, |i| i.exit_initialization_mode());
        self.sensors.call(exit, |i| i.exit_initialization_mode());
        self.controller.call(exit, |i| i.exit_initialization_mode());
        self.coarse.get_outputs(&mut o[0]);
        self.fine.get_outputs(&mut o[1]);
        self.sensors.get_outputs(&mut o[2]);
        self.controller.get_outputs(&mut o[3]);
    }

    /// Every output of every model, in the master's layout.
    fn read_all(&mut self) -> Vec<Ports> {
        vec![
            self.coarse.read_all(),
            self.fine.read_all(),
            self.sensors.read_all(),
            self.controller.read_all(),
        ]
    }

    /// Runs the experiment. With a checksum, every output is read and hashed at every
    /// communication point, and each model's stage is timed into `split`.
    fn run(
        mut self,
        sys: &Plan,
        mut checksum: Option<&mut Checksum>,
        split: &mut [Duration; 4],
    ) -> Outcome {
        let Experiment {
            start, stop, step, ..
        } = sys.experiment;
        // The master's communication points, bit for bit: the wind model is a function of time.
        let rate = (1.0 / step).round();
        assert!(
            (rate * step - 1.0).abs() < 1e-12,
            "a whole number of steps per second"
        );
        let steps = ((stop - start) / step - 1e-9).ceil() as u64;
        let clock = Clock::start();
        self.initialize(sys);
        if let Some(c) = checksum.as_deref_mut() {
            c.record(start, &self.read_all()).expect("in memory");
        }
        for k in 0..steps {
            let t = start + k as f64 / rate;
            let o = &mut self.outputs;
            match checksum.as_deref_mut() {
                None => {
                    self.coarse.step(t, step, o, 0);
                    self.fine.step(t, step, o, 1);
                    self.sensors.step(t, step, o, 2);
                    self.controller.step(t, step, o, 3);
                }
                Some(c) => {
                    let t0 = Instant::now();
                    self.coarse.step(t, step, o, 0);
                    let t1 = Instant::now();
                    self.fine.step(t, step, o, 1);
                    let t2 = Instant::now();
                    self.sensors.step(t, step, o, 2);
                    let t3 = Instant::now();
                    self.controller.step(t, step, o, 3);
                    split[0] += t1 - t0;
                    split[1] += t2 - t1;
                    split[2] += t3 - t2;
                    split[3] += t3.elapsed();
                    let all = self.read_all();
                    c.record(start + (k + 1) as f64 / rate, &all)
                        .expect("in memory");
                }
            }
        }
        self.coarse.call("terminate", |i| i.terminate());
        self.fine.call("terminate", |i| i.terminate());
        self.sensors.call("terminate", |i| i.terminate());
        self.controller.call("terminate", |i| i.terminate());
        let times = clock.read();
        Outcome {
            times,
            outputs: self.read_all(),
        }
    }
}

/// Panics unless two runs' outputs are the same variables with the same bits.
fn same_outputs(what: &str, a: &[Ports], b: &[Ports]) {
    for (p, q) in a.iter().zip(b) {
        assert_eq!(p.real_names, q.real_names, "{what}: output layout");
        assert_eq!(p.int_names, q.int_names, "{what}: output layout");
        assert_eq!(p.bool_names, q.bool_names, "{what}: output layout");
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert!(
            bits(&p.real) == bits(&q.real) && p.int == q.int && p.bool == q.bool,
            "{what}: final outputs differ"
        );
    }
}

fn same_trajectory(what: &str, a: &Checksum, b: &Checksum, step: f64) {
    if let Some(k) =
        (0..a.points.len().max(b.points.len())).find(|&k| a.points.get(k) != b.points.get(k))
    {
        panic!(
            "{what}: outputs differ first at communication point {k} (t = {} s)",
            k as f64 * step
        );
    }
}

/// Median, fastest and slowest of the repetitions (the spread shows the machine's noise).
fn stats(mut d: Vec<Duration>) -> [Duration; 3] {
    d.sort();
    [d[d.len() / 2], d[0], d[d.len() - 1]]
}

fn load() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

fn main() {
    let sys = system();
    let plan = sys.plan();
    for (name, fmu) in sys.system.components() {
        let linked = match name {
            "Coarse" => linked_guid::<CoarseStage>(),
            "Fine" => linked_guid::<FineStage>(),
            "Sensors" => linked_guid::<Sensors>(),
            "Controller" => linked_guid::<Controller>(),
            other => panic!("component {other} is not part of the printer system"),
        };
        assert_eq!(
            fmu.model().guid,
            linked,
            "{name}: the packaged FMU's variable table is not the linked model's (stale FMU: rerun `cargo xtask package`)"
        );
    }
    let simulated = plan.experiment.stop - plan.experiment.start;
    let steps = (simulated / plan.experiment.step).round();
    println!(
        "printer system, scenario benchmark, Controller.enable_hinf=false: {simulated} s, {steps} steps; load {}",
        load()
    );

    // The three must compute the same thing: checksums of every output at every point.
    let (mut ca, mut cb, mut cc) = (
        Checksum::default(),
        Checksum::default(),
        Checksum::default(),
    );
    let ra = through_master(&sys, Vec::new(), &mut [&mut ca]);
    let rb = through_master(&sys, in_process_slaves(&sys), &mut [&mut cb]);
    let mut split = [Duration::ZERO; 4];
    let rc = Direct::new(&plan).run(&plan, Some(&mut cc), &mut split);
    same_trajectory("(a) FMUs vs (b) in-process", &ca, &cb, plan.experiment.step);
    same_trajectory("(a) FMUs vs (c) direct", &ca, &cc, plan.experiment.step);
    same_outputs("(a) vs (b)", &ra.outputs, &rb.outputs);
    same_outputs("(a) vs (c)", &ra.outputs, &rc.outputs);
    println!(
        "(a), (b), (c) agree bit for bit: every output at all {} communication points",
        ca.points.len()
    );
    let us = |d: Duration| d.as_secs_f64() / steps * 1e6;
    println!(
        "per model, hand-wired run: Coarse {:.2} us, Fine {:.2} us, Sensors {:.2} us, Controller {:.2} us per step",
        us(split[0]),
        us(split[1]),
        us(split[2]),
        us(split[3])
    );

    // Interleaved, so that a change of load hits all three alike.
    let mut runs: [Vec<[Duration; 2]>; 3] = Default::default();
    for _ in 0..REPETITIONS {
        let outcomes = [
            through_master(&sys, Vec::new(), &mut []),
            through_master(&sys, in_process_slaves(&sys), &mut []),
            Direct::new(&plan).run(&plan, None, &mut split),
        ];
        for (k, run) in outcomes.into_iter().enumerate() {
            same_outputs("a timed run", &ra.outputs, &run.outputs);
            runs[k].push(run.times);
        }
    }
    // Too short for the CPU clock's 10 ms ticks, and rarely preempted: wall time.
    let hollow = stats(
        (0..REPETITIONS)
            .map(|_| through_master(&sys, hollow_slaves(&sys), &mut []).times[0])
            .collect(),
    );
    println!("{REPETITIONS} runs each, interleaved; load {}", load());
    let labels = [
        "(a) FMUs through the engine",
        "(b) in-process instances, same master",
        "(c) same instances, hand-wired loop",
    ];
    for (clock, name) in ["wall", "CPU"].iter().enumerate() {
        let medians = runs
            .each_ref()
            .map(|r| stats(r.iter().map(|t| t[clock]).collect()));
        for (label, [median, fastest, slowest]) in labels.iter().zip(medians) {
            println!(
                "{name:<4} {label:<38} median {:6.3} s  {:6.2} us/step (range {:.2}-{:.2})  real-time factor {:4.0}x",
                median.as_secs_f64(),
                us(median),
                us(fastest),
                us(slowest),
                simulated / median.as_secs_f64()
            );
        }
        let [a, b, c] = medians.map(|m| us(m[0]));
        println!(
            "{name:<4} engine overhead (a - c) / c: {:+.2} % ({:+.2} us/step); master with in-process models (b - c) / c: {:+.2} %",
            (a - c) / c * 100.0,
            a - c,
            (b - c) / c * 100.0
        );
    }
    let [median, fastest, _] = hollow;
    println!(
        "wall (d) the master alone on this wiring (hollow slaves): median {:.3} us/step (fastest {:.3}) = {:.2} % of (c)'s CPU median",
        us(median),
        us(fastest),
        us(median) / us(stats(runs[2].iter().map(|t| t[1]).collect())[0]) * 100.0
    );
}
