//! The in-process test harness of the printer's FMUs: an [`Instance`] of the export layer
//! driven by variable name, with a log the test can still read.
//!
//! In the plant-controller loop this crate is nowhere: it is a dev-dependency of the FMU
//! crates (and of the export layer's fixture), whose tests run each model through the same
//! code its exported FMU runs, minus the C pointers, and address the variables by their
//! SPEC 7 names as an importer would. A misspelt name panics naming it; a refused call's
//! message is in [`Log`], where the test reads the rule it broke.

use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use fmi_export::{Instance, LogLevel, LogSink, Model, Status};

/// A log sink whose messages the test keeps a handle to after handing it to the instance.
#[derive(Clone, Default)]
pub struct Log(Arc<Mutex<Vec<(LogLevel, String)>>>);

impl LogSink for Log {
    fn log(&mut self, level: LogLevel, _category: &str, message: &str) {
        if let Ok(mut messages) = self.0.lock() {
            messages.push((level, message.to_owned()));
        }
    }
}

impl Log {
    /// Every message so far, in order.
    pub fn messages(&self) -> Vec<(LogLevel, String)> {
        self.0.lock().map(|m| m.clone()).unwrap_or_default()
    }

    /// The last message, or "".
    pub fn last(&self) -> String {
        self.messages().pop().map(|m| m.1).unwrap_or_default()
    }

    /// Every message so far, one per line with its level: for assertion messages.
    pub fn text(&self) -> String {
        self.messages()
            .iter()
            .map(|(level, message)| format!("{level:?}: {message}\n"))
            .collect()
    }

    /// Panics, showing every message, unless the log contains `part`: the rule a refused
    /// call must name.
    #[track_caller]
    pub fn assert_contains(&self, part: &str) {
        let text = self.text();
        assert!(text.contains(part), "no {part:?} in the log:\n{text}");
    }
}

/// Value reference of the variable `name` of `inst`; panics naming it if there is none.
pub fn vr<M: Model>(inst: &Instance<M>, name: &str) -> u32 {
    inst.table()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .0
}

/// An instance of model `M` addressed by variable names, its log and a clock for [`Fmu::steps`].
pub struct Fmu<M: Model> {
    /// The instance, for the calls the harness does not wrap.
    pub inst: Instance<M>,
    /// Its log.
    pub log: Log,
    /// Where [`Fmu::steps`] continues from, s.
    pub time: f64,
}

impl<M: Model> Fmu<M> {
    /// A fresh instance with an optional resources folder and debug logging on, as an
    /// importer that shows the FMU's log would create it.
    pub fn new(resources: Option<PathBuf>) -> Self {
        let log = Log::default();
        let inst = Instance::<M>::new("test", resources, Box::new(log.clone()), true)
            .expect("valid variable table");
        Fmu {
            inst,
            log,
            time: 0.0,
        }
    }

    /// A fresh instance given the Real parameters `params` and initialized; panics with the
    /// log if the model refuses them.
    pub fn initialized(params: &[(&str, f64)]) -> Self {
        let mut f = Self::new(None);
        assert_eq!(f.set_reals(params), Status::Ok);
        assert_eq!(f.initialize(), Status::Ok, "{}", f.log.text());
        f
    }

    /// The error message with which a fresh instance given the Real parameter `name` =
    /// `value` refuses to leave initialization; panics if it accepts the value or its last
    /// message is not an error naming the parameter.
    #[track_caller]
    pub fn assert_refused(name: &str, value: f64) -> String {
        let mut f = Self::new(None);
        assert_eq!(f.set(name, value), Status::Ok);
        assert_eq!(f.initialize(), Status::Error, "{name} = {value} accepted");
        let (level, message) = f.log.messages().pop().expect("a message");
        assert_eq!(level, LogLevel::Error, "{message}");
        assert!(message.contains(name), "{message}");
        message
    }

    /// Value reference of `name`.
    pub fn vr(&self, name: &str) -> u32 {
        vr(&self.inst, name)
    }

    /// Reads one Real by name; the read must succeed.
    pub fn get(&mut self, name: &str) -> f64 {
        let mut out = [f64::NAN];
        let r = self.vr(name);
        let status = self.inst.get_real(&[r], &mut out);
        assert_eq!(status, Status::Ok, "get {name}: {}", self.log.text());
        out[0]
    }

    /// Reads one Boolean by name; the read must succeed.
    pub fn get_bool(&mut self, name: &str) -> bool {
        let mut out = [false];
        let r = self.vr(name);
        let status = self.inst.get_boolean(&[r], &mut out);
        assert_eq!(status, Status::Ok, "get {name}: {}", self.log.text());
        out[0]
    }

    /// Sets one Real by name.
    pub fn set(&mut self, name: &str, value: f64) -> Status {
        self.set_reals(&[(name, value)])
    }

    /// Sets Reals by name, in one call.
    pub fn set_reals(&mut self, pairs: &[(&str, f64)]) -> Status {
        let vrs: Vec<u32> = pairs.iter().map(|(n, _)| self.vr(n)).collect();
        let values: Vec<f64> = pairs.iter().map(|(_, x)| *x).collect();
        self.inst.set_real(&vrs, &values)
    }

    /// Sets the Reals `name_1`, `name_2`, ... (a SPEC array) to `values`, in one call.
    pub fn set_array(&mut self, name: &str, values: &[f64]) -> Status {
        let names: Vec<String> = (1..=values.len()).map(|i| format!("{name}_{i}")).collect();
        let pairs: Vec<(&str, f64)> = names
            .iter()
            .map(String::as_str)
            .zip(values.iter().copied())
            .collect();
        self.set_reals(&pairs)
    }

    /// Reads the Reals `name_1` .. `name_N` (a SPEC array); the reads must succeed.
    pub fn get_array<const N: usize>(&mut self, name: &str) -> [f64; N] {
        std::array::from_fn(|i| self.get(&format!("{name}_{}", i + 1)))
    }

    /// Sets a Boolean by name.
    pub fn set_bool(&mut self, name: &str, value: bool) -> Status {
        let r = self.vr(name);
        self.inst.set_boolean(&[r], &[i64::from(value)])
    }

    /// Sets an Integer (or an Enumeration) by name.
    pub fn set_integer(&mut self, name: &str, value: i32) -> Status {
        let r = self.vr(name);
        self.inst.set_integer(&[r], &[value])
    }

    /// Sets a String by name.
    pub fn set_string(&mut self, name: &str, value: &str) -> Status {
        let r = self.vr(name);
        self.inst.set_string(&[r], &[value])
    }

    /// Sets up the experiment at t = 0, enters and leaves initialization mode; the status of
    /// leaving it (where a model refuses its parameters).
    pub fn initialize(&mut self) -> Status {
        assert_eq!(self.inst.setup_experiment(0.0), Status::Ok);
        assert_eq!(self.inst.enter_initialization_mode(), Status::Ok);
        self.time = 0.0;
        self.inst.exit_initialization_mode()
    }

    /// `n` communication steps of `h` from [`Fmu::time`]; the worst status.
    pub fn steps(&mut self, n: usize, h: f64) -> Status {
        let mut worst = Status::Ok;
        for _ in 0..n {
            worst = worst.max(self.inst.do_step(self.time, h));
            self.time += h;
        }
        worst
    }
}
