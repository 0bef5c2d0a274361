//! One way to assemble a run (libcosim's `execution`): a loaded [`System`], the parameter sets
//! applied in order (the system's own values, then each set given, the last value wins), the
//! experiment, and optionally slaves of one's own in place of some FMUs. [`Execution::build`]
//! instantiates, wires and checks everything and returns a [`Simulation`] that no observer has
//! seen yet, so bad input is reported before any output file exists.

mod system;

use std::path::{Path, PathBuf};

pub use system::{Source, System};

use crate::fmu::FmuError;
use crate::master::{
    Algorithm, Component, ConfigError, Experiment, ParamSetting, Simulation, Slave,
};
use crate::ssp::{self, SspError};

/// The communication step when neither the description nor the caller gives one (s).
pub const DEFAULT_STEP: f64 = 0.005;

/// Why a system cannot be loaded or assembled into a run: all of it is bad input.
#[derive(Debug, thiserror::Error)]
pub enum ExecutionError {
    /// The FMU of a single-FMU system cannot be used.
    #[error(transparent)]
    Fmu(Box<FmuError>),
    /// A component's FMU cannot be used.
    #[error("{file}: Component '{component}': {cause}")]
    Component {
        /// The system description.
        file: PathBuf,
        /// The component.
        component: String,
        /// Why its FMU cannot be used.
        cause: Box<FmuError>,
    },
    /// The system description or a parameter file cannot be used.
    #[error(transparent)]
    Ssp(#[from] SspError),
    /// The description, the parameters or the experiment do not match the models.
    #[error("{file}: {cause}")]
    Config {
        /// The system description (or FMU) the connections and parameters came from.
        file: PathBuf,
        /// What does not match.
        cause: Box<ConfigError>,
    },
}

impl From<FmuError> for ExecutionError {
    fn from(e: FmuError) -> Self {
        ExecutionError::Fmu(Box::new(e))
    }
}

/// A run being assembled.
pub struct Execution<'s> {
    system: &'s System,
    parameters: Vec<ParamSetting>,
    slaves: Vec<Component>,
    stop: Option<f64>,
    step: Option<f64>,
    algorithm: Algorithm,
    logging: bool,
}

impl<'s> Execution<'s> {
    /// The system with its own parameter values and experiment, Gauss-Seidel, no FMU logging.
    pub fn new(system: &'s System) -> Self {
        Execution {
            system,
            parameters: Vec::new(),
            slaves: Vec::new(),
            stop: None,
            step: None,
            algorithm: Algorithm::GaussSeidel,
            logging: false,
        }
    }

    /// Adds a parameter set, applied after those before it.
    pub fn parameters(mut self, set: impl IntoIterator<Item = ParamSetting>) -> Self {
        self.parameters.extend(set);
        self
    }

    /// Adds the parameter set of an `.ssv` file for the whole system (parameters named
    /// `component.variable`).
    pub fn parameter_file(self, path: &Path) -> Result<Self, ExecutionError> {
        Ok(self.parameters(ssp::load_system_parameters(path)?))
    }

    /// The stop time (s), if given; otherwise the description's.
    pub fn stop(mut self, stop: impl Into<Option<f64>>) -> Self {
        self.stop = stop.into().or(self.stop);
        self
    }

    /// The communication step (s), if given; otherwise the description's, else
    /// [`DEFAULT_STEP`].
    pub fn step(mut self, step: impl Into<Option<f64>>) -> Self {
        self.step = step.into().or(self.step);
        self
    }

    /// The master algorithm.
    pub fn algorithm(mut self, algorithm: Algorithm) -> Self {
        self.algorithm = algorithm;
        self
    }

    /// Turns the FMUs' debug logging on (every message echoed to stderr).
    pub fn logging(mut self, on: bool) -> Self {
        self.logging = on;
        self
    }

    /// Runs `slave` in place of `component`'s FMU (an in-process model, a test double).
    pub fn slave(mut self, component: &str, slave: Box<dyn Slave>) -> Self {
        self.slaves.push(Component {
            name: component.to_string(),
            slave,
        });
        self
    }

    /// Every parameter value in the order it is applied: the system's, then the sets given.
    pub fn settings(&self) -> impl Iterator<Item = &ParamSetting> {
        self.system.parameters().iter().chain(&self.parameters)
    }

    fn config_error(&self, cause: ConfigError) -> ExecutionError {
        ExecutionError::Config {
            file: self.system.file().to_path_buf(),
            cause: Box::new(cause),
        }
    }

    /// Start, stop and step as given, else as the description says.
    pub fn experiment(&self) -> Result<Experiment, ExecutionError> {
        let stop = self
            .stop
            .or_else(|| self.system.stop_time())
            .ok_or_else(|| {
                self.config_error(ConfigError::Experiment(
                    "no stop time: give --stop or DefaultExperiment@stopTime".into(),
                ))
            })?;
        Ok(Experiment {
            start: self.system.start_time().unwrap_or(0.0),
            stop,
            step: self
                .step
                .or_else(|| self.system.step_size())
                .unwrap_or(DEFAULT_STEP),
            algorithm: self.algorithm,
        })
    }

    /// Instantiates the components (or takes the slaves given for them), resolves the
    /// connections and parameters and checks the experiment.
    pub fn build(mut self) -> Result<Simulation, ExecutionError> {
        let names: Vec<&str> = self.system.components().map(|(n, _)| n).collect();
        if let Some(c) = self
            .slaves
            .iter()
            .find(|c| !names.contains(&c.name.as_str()))
        {
            let cause = ConfigError::UnknownComponent {
                component: c.name.clone(),
                context: "a slave given in place of an FMU".into(),
            };
            return Err(self.config_error(cause));
        }
        let mut components = Vec::with_capacity(names.len());
        for (index, name) in names.iter().enumerate() {
            let given = self.slaves.iter().position(|c| c.name == *name);
            components.push(match given {
                Some(k) => self.slaves.swap_remove(k),
                None => Component {
                    name: name.to_string(),
                    slave: Box::new(self.system.instantiate(index, self.logging)?),
                },
            });
        }
        let experiment = self.experiment()?;
        let params: Vec<ParamSetting> = self.settings().cloned().collect();
        Simulation::new(components, self.system.connections(), &params, experiment)
            .map_err(|cause| self.config_error(cause))
    }
}
