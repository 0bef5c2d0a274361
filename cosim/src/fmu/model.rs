//! The typed model description: what the importer knows about an FMU before loading its code,
//! in FMI 2.0's own terms (the master sees it through [`super::adapt`]).
//!
//! Converted from fmi-schema's document (attributes as text) once, at load time, so the
//! stepping loop never parses, and every malformed attribute is reported with the variable it
//! belongs to.

use std::collections::HashMap;
use std::path::Path;

use fmi_schema::fmi2::{self, Causality, Variability, VariableType};

use super::convert::convert;
use crate::master::Dependencies;
use crate::xml::{self, XmlError};

/// One `<ScalarVariable>`.
#[derive(Debug, Clone)]
pub struct Variable {
    /// The variable's name, unique in the FMU.
    pub name: String,
    /// The handle used in every get/set call.
    pub value_reference: u32,
    /// Its type element.
    pub ty: VariableType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Start value as written in the XML, if any.
    pub start: Option<String>,
    /// Unit of a Real, from the variable or its declared type.
    pub unit: Option<String>,
    /// Free-text description.
    pub description: Option<String>,
}

/// The co-simulation capabilities the master uses or shows.
#[derive(Debug, Clone)]
pub struct CoSimulation {
    /// Base name of the shared library in `binaries/linux64/`.
    pub model_identifier: String,
    /// Whether the step size may change between steps.
    pub can_handle_variable_step: bool,
    /// Whether only one instance per process is allowed.
    pub only_once_per_process: bool,
    /// Whether FMU state get/set is supported.
    pub can_get_and_set_state: bool,
    /// Whether an external tool must run.
    pub needs_execution_tool: bool,
}

/// The FMU's suggested experiment.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct DefaultExperiment {
    /// Start time (s).
    pub start_time: Option<f64>,
    /// Stop time (s).
    pub stop_time: Option<f64>,
    /// Suggested communication step (s).
    pub step_size: Option<f64>,
}

/// A validated FMI 2.0 co-simulation model description.
#[derive(Debug, Clone)]
pub struct ModelDescription {
    /// Always "2.0" (checked at load).
    pub fmi_version: String,
    /// The model's name.
    pub model_name: String,
    /// The GUID passed to fmi2Instantiate, which the FMU checks against its own.
    pub guid: String,
    /// Free-text description.
    pub description: Option<String>,
    /// The exporting tool.
    pub generation_tool: Option<String>,
    /// Co-simulation capabilities.
    pub co_simulation: CoSimulation,
    /// The suggested experiment, if any.
    pub default_experiment: DefaultExperiment,
    /// All variables, in XML order (the order ModelStructure indices refer to).
    pub variables: Vec<Variable>,
    /// Direct feedthrough of each variable with causality output, keyed by variable index
    /// (ModelStructure/Outputs/Unknown@dependencies; none given: all inputs).
    pub output_dependencies: HashMap<usize, Dependencies>,
}

impl ModelDescription {
    /// Parses modelDescription.xml text; `file` names it in errors.
    pub fn parse(text: &str, file: &Path) -> Result<Self, XmlError> {
        let raw: fmi2::ModelDescription = xml::parse(text, file)?;
        convert(raw).map_err(|message| XmlError::Schema {
            file: file.to_path_buf(),
            message,
        })
    }
}
