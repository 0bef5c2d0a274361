//! A system loaded once: its description (an SSP file, or one FMU on its own) and its FMUs,
//! unpacked and dlopened, so any number of executions can instantiate it without reading a
//! file again.

use std::path::{Path, PathBuf};
use std::rc::Rc;

use super::ExecutionError;
use crate::fmu::{DefaultExperiment, Fmu, FmuError, FmuInstance};
use crate::master::{ConfigError, Connection, ParamSetting};
use crate::ssp::SystemDescription;

/// Where a system comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// An SSP archive or a bare SSD file.
    Ssp(PathBuf),
    /// One FMU, run alone (its inputs keep their start values).
    Fmu(PathBuf),
}

/// A loaded system. It holds the FMUs' libraries (shared by their instances, not `Send`), so
/// each thread loads its own.
#[derive(Debug)]
pub struct System {
    file: PathBuf,
    description: Option<SystemDescription>,
    components: Vec<(String, Rc<Fmu>)>,
}

impl System {
    /// Reads the description and loads every FMU it names (each file once, however many
    /// components instantiate it).
    pub fn load(source: &Source) -> Result<Self, ExecutionError> {
        match source {
            Source::Ssp(path) => Self::ssp(path),
            Source::Fmu(path) => {
                let fmu = Fmu::load(path)?;
                let name = fmu.model().co_simulation.model_identifier.clone();
                Ok(System {
                    file: path.clone(),
                    description: None,
                    components: vec![(name, fmu)],
                })
            }
        }
    }

    fn ssp(file: &Path) -> Result<Self, ExecutionError> {
        let description = SystemDescription::load(file)?;
        let mut components: Vec<(String, Rc<Fmu>)> = Vec::new();
        for d in &description.components {
            let fmu = match components.iter().find(|(_, f)| f.file() == d.source) {
                Some((_, f)) if f.model().co_simulation.only_once_per_process => {
                    return Err(ExecutionError::Config {
                        file: file.to_path_buf(),
                        cause: Box::new(ConfigError::SingleInstance {
                            component: d.name.clone(),
                            fmu: d.source.clone(),
                        }),
                    });
                }
                Some((_, f)) => Rc::clone(f),
                None => Fmu::load(&d.source).map_err(|cause| ExecutionError::Component {
                    file: file.to_path_buf(),
                    component: d.name.clone(),
                    cause: Box::new(cause),
                })?,
            };
            components.push((d.name.clone(), fmu));
        }
        Ok(System {
            file: file.to_path_buf(),
            description: Some(description),
            components,
        })
    }

    /// The SSP or FMU file, named in errors.
    pub fn file(&self) -> &Path {
        &self.file
    }

    /// The components and their FMUs, in the description's order.
    pub fn components(&self) -> impl Iterator<Item = (&str, &Rc<Fmu>)> {
        self.components.iter().map(|(n, f)| (n.as_str(), f))
    }

    /// The connections (none for a single FMU).
    pub fn connections(&self) -> &[Connection] {
        self.description
            .as_ref()
            .map(|d| d.connections.as_slice())
            .unwrap_or_default()
    }

    /// The description's own parameter values (none for a single FMU).
    pub fn parameters(&self) -> &[ParamSetting] {
        self.description
            .as_ref()
            .map(|d| d.parameters.as_slice())
            .unwrap_or_default()
    }

    /// The start time: the SSP's DefaultExperiment, else the (first) FMU's, else none.
    pub fn start_time(&self) -> Option<f64> {
        self.description
            .as_ref()
            .and_then(|d| d.start_time)
            .or_else(|| self.first_fmu_default(|e| e.start_time))
    }

    /// The stop time: the SSP's DefaultExperiment; for a single FMU, its own.
    pub fn stop_time(&self) -> Option<f64> {
        match &self.description {
            Some(d) => d.stop_time,
            None => self.first_fmu_default(|e| e.stop_time),
        }
    }

    /// The communication step the SSP gives (in libcosim's annotation), if any.
    pub fn step_size(&self) -> Option<f64> {
        self.description.as_ref().and_then(|d| d.step_size)
    }

    fn first_fmu_default(&self, pick: impl Fn(&DefaultExperiment) -> Option<f64>) -> Option<f64> {
        self.components
            .first()
            .and_then(|(_, f)| pick(&f.model().default_experiment))
    }

    /// A new instance of component `index`'s FMU; `logging` turns on its debug log.
    pub(super) fn instantiate(
        &self,
        index: usize,
        logging: bool,
    ) -> Result<FmuInstance, ExecutionError> {
        let (name, fmu) = &self.components[index];
        fmu.instantiate(name, logging)
            .map_err(|cause| self.fmu_error(name, cause))
    }

    /// An FMU error as the system reports it: for an SSP, naming the component.
    fn fmu_error(&self, component: &str, cause: FmuError) -> ExecutionError {
        match self.description {
            Some(_) => ExecutionError::Component {
                file: self.file.clone(),
                component: component.to_string(),
                cause: Box::new(cause),
            },
            None => cause.into(),
        }
    }
}
