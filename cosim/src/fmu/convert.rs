//! Validation of the model description as read (attributes as text) into typed values: every
//! malformed attribute is reported with the variable or element it belongs to.

use std::collections::HashMap;
use std::fmt::Display;

use fmi_schema::fmi2::{
    self, Causality, ModelStructure, ScalarVariable, Variability, VariableType,
};
use fmi_schema::Attr;

use super::model::{CoSimulation, DefaultExperiment, ModelDescription, Variable};
use crate::master::Dependencies;

pub(super) fn convert(raw: fmi2::ModelDescription) -> Result<ModelDescription, String> {
    if raw.fmi_version != "2.0" {
        return Err(format!(
            "fmiVersion is '{}', only FMI 2.0 is supported",
            raw.fmi_version
        ));
    }
    let cs = raw
        .co_simulation
        .ok_or("no <CoSimulation> element: this FMU does not support co-simulation")?;
    let flag = |v: &Option<Attr<bool>>, what: &str| -> Result<bool, String> {
        v.as_ref().map_or(Ok(false), |a| {
            a.parse().map_err(|e| format!("CoSimulation@{what}: {e}"))
        })
    };
    let co_simulation = CoSimulation {
        can_handle_variable_step: flag(
            &cs.can_handle_variable_communication_step_size,
            "canHandleVariableCommunicationStepSize",
        )?,
        only_once_per_process: flag(
            &cs.can_be_instantiated_only_once_per_process,
            "canBeInstantiatedOnlyOncePerProcess",
        )?,
        can_get_and_set_state: flag(&cs.can_get_and_set_fmu_state, "canGetAndSetFMUstate")?,
        needs_execution_tool: flag(&cs.needs_execution_tool, "needsExecutionTool")?,
        model_identifier: cs.model_identifier,
    };
    let units: HashMap<String, String> = raw
        .type_definitions
        .map(|t| t.simple_types)
        .unwrap_or_default()
        .into_iter()
        .filter_map(|t| Some((t.name, t.real?.unit?)))
        .collect();
    let variables = raw
        .model_variables
        .variables
        .into_iter()
        .map(|v| convert_variable(v, &units))
        .collect::<Result<Vec<_>, _>>()?;
    let output_dependencies = convert_outputs(raw.model_structure, &variables)?;
    let number = |v: &Option<Attr<f64>>, what: &str| -> Result<Option<f64>, String> {
        v.as_ref()
            .map(|a| {
                a.parse()
                    .map_err(|e| format!("DefaultExperiment@{what}: {e}"))
            })
            .transpose()
    };
    let default_experiment = match &raw.default_experiment {
        None => DefaultExperiment::default(),
        Some(d) => DefaultExperiment {
            start_time: number(&d.start_time, "startTime")?,
            stop_time: number(&d.stop_time, "stopTime")?,
            step_size: number(&d.step_size, "stepSize")?,
        },
    };
    Ok(ModelDescription {
        fmi_version: raw.fmi_version,
        model_name: raw.model_name,
        guid: raw.guid,
        description: raw.description,
        generation_tool: raw.generation_tool,
        co_simulation,
        default_experiment,
        variables,
        output_dependencies,
    })
}

fn convert_variable(
    v: ScalarVariable,
    units: &HashMap<String, String>,
) -> Result<Variable, String> {
    let at = |what: &dyn Display| format!("ScalarVariable '{}': {what}", v.name);
    let value_reference = v
        .value_reference
        .parse()
        .map_err(|e| at(&format_args!("valueReference {e}")))?;
    let element = v.type_element().map_err(|e| at(&e))?;
    let ty = element.kind();
    // Read as written, untrimmed: the names are the standard's enumeration values.
    let causality = match &v.causality {
        None => Causality::Local,
        Some(a) => Causality::parse(a.text())
            .ok_or_else(|| at(&format_args!("unknown causality '{}'", a.text())))?,
    };
    let variability = match &v.variability {
        None if ty == VariableType::Real => Variability::Continuous,
        None => Variability::Discrete,
        Some(a) => Variability::parse(a.text())
            .ok_or_else(|| at(&format_args!("unknown variability '{}'", a.text())))?,
    };
    let unit = element.unit().or_else(|| {
        element
            .declared_type()
            .and_then(|t| units.get(t).map(String::as_str))
    });
    let (unit, start) = (
        unit.map(str::to_string),
        element.start().map(str::to_string),
    );
    Ok(Variable {
        name: v.name,
        value_reference,
        ty,
        causality,
        variability,
        start,
        unit,
        description: v.description,
    })
}

fn convert_outputs(
    structure: Option<ModelStructure>,
    variables: &[Variable],
) -> Result<HashMap<usize, Dependencies>, String> {
    let index = |text: &str, what: &str| -> Result<usize, String> {
        text.parse::<usize>()
            .ok()
            .filter(|&i| (1..=variables.len()).contains(&i))
            .map(|i| i - 1)
            .ok_or_else(|| {
                format!("ModelStructure/Outputs/Unknown: {what} '{text}' is not a variable index")
            })
    };
    let mut map = HashMap::new();
    for unknown in structure
        .and_then(|s| s.outputs)
        .map(|o| o.unknowns)
        .unwrap_or_default()
    {
        let output = index(unknown.index.text().trim(), "index")?;
        // Each index is checked on its own, so the message can quote the one at fault.
        let deps = match unknown.dependencies {
            None => Dependencies::All,
            Some(list) => Dependencies::On(
                list.text()
                    .split_whitespace()
                    .map(|d| index(d, "dependency"))
                    .collect::<Result<_, _>>()?,
            ),
        };
        map.insert(output, deps);
    }
    for (i, v) in variables.iter().enumerate() {
        if v.causality == Causality::Output {
            map.entry(i).or_insert(Dependencies::All);
        }
    }
    Ok(map)
}
