//! modelDescription.xml and the GUID, written from the variable table.
//!
//! The description is built as [`fmi_schema::fmi2::ModelDescription`], the structure the
//! importer reads, and serialized by it. The GUID is a hash of the description itself
//! (written with an empty GUID), so any change of a variable, a start value or the version
//! gives a new GUID: libcosim caches unpacked FMUs by GUID and would otherwise run a stale
//! binary.

use fmi_schema::fmi2::{
    BaseUnit, Boolean, Category, CoSimulation, DefaultExperiment, Integer, LogCategories,
    ModelDescription, ModelStructure, ModelVariables, Real, ScalarVariable, StringType, Unit,
    UnitDefinitions, Unknown, Unknowns,
};
use fmi_schema::{Attr, Indices};

use crate::declare::{Declare, DeclareError};
use crate::model::{Model, ModelInfo};
use crate::units;
use crate::variable::{Causality, Initial, Start, Table, Variable};

/// The log categories every FMU of this layer declares.
pub const LOG_CATEGORIES: &[&str] = &[
    "logEvents",
    "logStatusWarning",
    "logStatusError",
    "logStatusFatal",
];

const CATEGORY_TEXT: &[&str] = &[
    "Debug information, when debug logging is on",
    "Warnings: the call returned fmi2Warning",
    "Errors: the call returned fmi2Error",
    "Fatal errors: the instance is unusable",
];

/// The table of model `M`, as every instance builds it.
pub fn table_of<M: Model>() -> Result<Table, DeclareError> {
    let mut d = Declare::new();
    let _model = M::declare(&mut d);
    d.finish()
}

fn fnv1a(bytes: &[u8], seed: u64) -> u64 {
    bytes.iter().fold(seed, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The GUID of a model: a 128-bit hash of its description.
pub fn guid(info: &ModelInfo, table: &Table) -> Result<String, DeclareError> {
    let text = xml_text(&document(info, table, String::new()))?;
    let a = fnv1a(text.as_bytes(), 0xcbf2_9ce4_8422_2325);
    let b = fnv1a(text.as_bytes(), 0x6c62_272e_07bb_0142);
    let hex = format!("{a:016x}{b:016x}");
    Ok(format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    ))
}

/// The model description of model `M`, as a structure.
pub fn description_of<M: Model>() -> Result<ModelDescription, DeclareError> {
    let table = table_of::<M>()?;
    let guid = guid(&M::INFO, &table)?;
    Ok(document(&M::INFO, &table, guid))
}

/// modelDescription.xml of model `M`.
pub fn model_description<M: Model>() -> Result<String, DeclareError> {
    xml_text(&description_of::<M>()?)
}

fn xml_text(md: &ModelDescription) -> Result<String, DeclareError> {
    md.to_xml().map_err(|e| DeclareError::Xml(e.to_string()))
}

fn flag(on: bool) -> Option<Attr<bool>> {
    Some(Attr::new(on))
}

fn co_simulation(info: &ModelInfo) -> CoSimulation {
    CoSimulation {
        model_identifier: info.model_identifier.to_string(),
        needs_execution_tool: flag(false),
        can_handle_variable_communication_step_size: flag(true),
        can_interpolate_inputs: flag(false),
        max_output_derivative_order: Some(Attr::new(0)),
        can_run_asynchronuously: flag(false),
        can_be_instantiated_only_once_per_process: flag(false),
        can_not_use_memory_management_functions: flag(true),
        can_get_and_set_fmu_state: flag(true),
        can_serialize_fmu_state: flag(true),
        provides_directional_derivative: flag(false),
    }
}

fn unit_definitions(table: &Table) -> Option<UnitDefinitions> {
    let mut used: Vec<&str> = table.variables().iter().filter_map(|v| v.unit).collect();
    used.sort_unstable();
    used.dedup();
    let exponent = |e: i32| (e != 0).then(|| Attr::new(e));
    let units: Vec<Unit> = used
        .iter()
        .filter_map(|u| units::lookup(u))
        .map(|u| Unit {
            name: u.name.to_string(),
            base_unit: Some(BaseUnit {
                kg: exponent(u.kg),
                m: exponent(u.m),
                s: exponent(u.s),
                rad: exponent(u.rad),
                ..BaseUnit::default()
            }),
        })
        .collect();
    (!units.is_empty()).then_some(UnitDefinitions { units })
}

fn scalar_variable(vr: usize, v: &Variable) -> ScalarVariable {
    // Parameters and outputs leave `initial` to the default the standard gives their causality
    // (exact, calculated); locals state it.
    let initial = match v.initial {
        Some(Initial::Exact) if v.causality != Causality::Parameter => Some(Initial::Exact),
        Some(Initial::Calculated) if v.causality == Causality::Local => Some(Initial::Calculated),
        _ => None,
    };
    let mut sv = ScalarVariable {
        name: v.name.clone(),
        value_reference: Attr::new(vr as u32),
        description: Some(v.description.clone()),
        causality: Some(Attr::new(v.causality)),
        variability: Some(Attr::new(v.variability)),
        initial: initial.map(Attr::new),
        ..ScalarVariable::default()
    };
    match &v.start {
        Start::Real(start) => {
            sv.real = Some(Real {
                unit: v.unit.map(str::to_string),
                min: v.range.map(|r| Attr::new(r.0)),
                max: v.range.map(|r| Attr::new(r.1)),
                start: start.map(Attr::new),
                ..Real::default()
            })
        }
        Start::Integer(start) => {
            sv.integer = Some(Integer {
                start: start.map(Attr::new),
                ..Integer::default()
            })
        }
        Start::Boolean(start) => {
            sv.boolean = Some(Boolean {
                start: start.map(Attr::new),
                ..Boolean::default()
            })
        }
        Start::String(start) => {
            sv.string = Some(StringType {
                start: start.clone(),
                ..StringType::default()
            })
        }
    }
    sv
}

/// The outputs with their direct dependencies, and what initialization computes.
fn model_structure(table: &Table) -> ModelStructure {
    let vars = table.variables().iter().enumerate();
    let index = |vr: usize| Attr::new(vr as u32 + 1);
    let outputs: Vec<Unknown> = vars
        .clone()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(vr, v)| Unknown {
            index: index(vr),
            dependencies: Some(Attr::new(Indices(
                v.depends_on.iter().map(|d| d + 1).collect(),
            ))),
            dependencies_kind: None,
        })
        .collect();
    let initial: Vec<Unknown> = vars
        .filter(|(_, v)| {
            matches!(
                v.causality,
                Causality::Output | Causality::CalculatedParameter
            )
        })
        .map(|(vr, _)| Unknown {
            index: index(vr),
            ..Unknown::default()
        })
        .collect();
    let list = |unknowns: Vec<Unknown>| (!unknowns.is_empty()).then_some(Unknowns { unknowns });
    ModelStructure {
        outputs: list(outputs),
        derivatives: None,
        initial_unknowns: list(initial),
    }
}

fn document(info: &ModelInfo, table: &Table, guid: String) -> ModelDescription {
    let categories = LOG_CATEGORIES.iter().zip(CATEGORY_TEXT);
    ModelDescription {
        fmi_version: "2.0".to_string(),
        model_name: info.model_name.to_string(),
        guid,
        description: Some(info.description.to_string()),
        version: Some(info.version.to_string()),
        generation_tool: Some(format!("fmi-export {}", env!("CARGO_PKG_VERSION"))),
        variable_naming_convention: Some("flat".to_string()),
        number_of_event_indicators: Some(Attr::new(0)),
        co_simulation: Some(co_simulation(info)),
        unit_definitions: unit_definitions(table),
        log_categories: Some(LogCategories {
            categories: categories
                .map(|(c, d)| Category {
                    name: c.to_string(),
                    description: Some(d.to_string()),
                })
                .collect(),
        }),
        default_experiment: Some(DefaultExperiment {
            start_time: Some(Attr::new(0.0)),
            stop_time: Some(Attr::new(info.default_stop_time)),
            step_size: Some(Attr::new(info.default_step)),
            tolerance: None,
        }),
        model_variables: ModelVariables {
            variables: (table.variables().iter().enumerate())
                .map(|(vr, v)| scalar_variable(vr, v))
                .collect(),
        },
        model_structure: Some(model_structure(table)),
        ..ModelDescription::default()
    }
}
