//! Validation of the raw model description into typed values: every malformed attribute is
//! reported with the variable or element it belongs to.

use std::collections::HashMap;

use super::model::{
    Causality, CoSimulation, DefaultExperiment, ModelDescription, VarType, Variability, Variable,
};
use super::schema::{RawModelDescription, RawModelStructure, RawScalarVariable, RawTypeAttributes};
use crate::master::Dependencies;
use crate::xml;

pub(super) fn convert(raw: RawModelDescription) -> Result<ModelDescription, String> {
    if raw.fmi_version != "2.0" {
        return Err(format!(
            "fmiVersion is '{}', only FMI 2.0 is supported",
            raw.fmi_version
        ));
    }
    let cs = raw
        .co_simulation
        .ok_or("no <CoSimulation> element: this FMU does not support co-simulation")?;
    let flag = |v: &Option<String>, what: &str| -> Result<bool, String> {
        v.as_deref().map_or(Ok(false), |s| {
            xml::parse_bool(s, &format!("CoSimulation@{what}"))
        })
    };
    let co_simulation = CoSimulation {
        can_handle_variable_step: flag(
            &cs.can_handle_variable_step,
            "canHandleVariableCommunicationStepSize",
        )?,
        only_once_per_process: flag(
            &cs.only_once_per_process,
            "canBeInstantiatedOnlyOncePerProcess",
        )?,
        can_get_and_set_state: flag(&cs.can_get_and_set_state, "canGetAndSetFMUstate")?,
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
    let number = |v: &Option<String>, what: &str| -> Result<Option<f64>, String> {
        v.as_deref()
            .map(|s| {
                s.trim()
                    .parse::<f64>()
                    .map_err(|_| format!("DefaultExperiment@{what}: '{s}' is not a number"))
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
    v: RawScalarVariable,
    units: &HashMap<String, String>,
) -> Result<Variable, String> {
    let at = |what: &str| format!("ScalarVariable '{}': {what}", v.name);
    let value_reference = v.value_reference.trim().parse::<u32>().map_err(|_| {
        at(&format!(
            "valueReference '{}' is not an unsigned integer",
            v.value_reference
        ))
    })?;
    let typed: [(VarType, &Option<RawTypeAttributes>); 5] = [
        (VarType::Real, &v.real),
        (VarType::Integer, &v.integer),
        (VarType::Boolean, &v.boolean),
        (VarType::String, &v.string),
        (VarType::Enumeration, &v.enumeration),
    ];
    let mut present = typed
        .iter()
        .filter_map(|(t, a)| a.as_ref().map(|a| (*t, a)));
    let (ty, attrs) = present
        .next()
        .ok_or_else(|| at("no type element (Real, Integer, ...)"))?;
    if present.next().is_some() {
        return Err(at("more than one type element"));
    }
    let causality = match v.causality.as_deref().unwrap_or("local") {
        "parameter" => Causality::Parameter,
        "calculatedParameter" => Causality::CalculatedParameter,
        "input" => Causality::Input,
        "output" => Causality::Output,
        "local" => Causality::Local,
        "independent" => Causality::Independent,
        other => return Err(at(&format!("unknown causality '{other}'"))),
    };
    let default_variability = if ty == VarType::Real {
        "continuous"
    } else {
        "discrete"
    };
    let variability = match v.variability.as_deref().unwrap_or(default_variability) {
        "constant" => Variability::Constant,
        "fixed" => Variability::Fixed,
        "tunable" => Variability::Tunable,
        "discrete" => Variability::Discrete,
        "continuous" => Variability::Continuous,
        other => return Err(at(&format!("unknown variability '{other}'"))),
    };
    let unit = attrs.unit.clone().or_else(|| {
        attrs
            .declared_type
            .as_ref()
            .and_then(|t| units.get(t).cloned())
    });
    Ok(Variable {
        start: attrs.start.clone(),
        unit,
        name: v.name,
        value_reference,
        ty,
        causality,
        variability,
        description: v.description,
    })
}

fn convert_outputs(
    structure: Option<RawModelStructure>,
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
        let output = index(unknown.index.trim(), "index")?;
        let deps = match unknown.dependencies {
            None => Dependencies::All,
            Some(list) => Dependencies::On(
                list.split_whitespace()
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
