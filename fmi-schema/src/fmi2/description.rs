//! `<fmiModelDescription>` and its elements other than the variables and the model structure.
//!
//! Field order is the order the standard's schema gives the attributes and elements, which is
//! the order they are written in. Elements an importer of co-simulation FMUs does not use
//! (`ModelExchange`, `VendorAnnotations`, `SourceFiles`, `DisplayUnit`) are skipped on reading,
//! and the required names of units and log categories, which it does not look up, read as
//! empty when missing: a reader is as strict as its importer needs, no stricter.

use serde::{Deserialize, Serialize};

use super::structure::ModelStructure;
use super::variables::{Boolean, EnumerationType, Integer, ModelVariables, Real, StringType};
use crate::attr::Attr;
use crate::xml::{self, ReadError, WriteError};

/// `<fmiModelDescription>`, the root of modelDescription.xml.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelDescription {
    /// `fmiVersion`: "2.0" for the FMUs this module describes.
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    /// `modelName`.
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// `guid`: the fingerprint `fmi2Instantiate` is given and checks.
    #[serde(rename = "@guid")]
    pub guid: String,
    /// `description`.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// `author`.
    #[serde(rename = "@author", default, skip_serializing_if = "Option::is_none")]
    pub author: Option<String>,
    /// `version` of the model.
    #[serde(rename = "@version", default, skip_serializing_if = "Option::is_none")]
    pub version: Option<String>,
    /// `copyright`.
    #[serde(
        rename = "@copyright",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub copyright: Option<String>,
    /// `license`.
    #[serde(rename = "@license", default, skip_serializing_if = "Option::is_none")]
    pub license: Option<String>,
    /// `generationTool`.
    #[serde(
        rename = "@generationTool",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub generation_tool: Option<String>,
    /// `generationDateAndTime`.
    #[serde(
        rename = "@generationDateAndTime",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub generation_date_and_time: Option<String>,
    /// `variableNamingConvention`: "flat" or "structured".
    #[serde(
        rename = "@variableNamingConvention",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub variable_naming_convention: Option<String>,
    /// `numberOfEventIndicators` (model exchange).
    #[serde(
        rename = "@numberOfEventIndicators",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub number_of_event_indicators: Option<Attr<u32>>,
    /// `<CoSimulation>`: absent if the FMU does not support co-simulation.
    #[serde(
        rename = "CoSimulation",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub co_simulation: Option<CoSimulation>,
    /// `<UnitDefinitions>`.
    #[serde(
        rename = "UnitDefinitions",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub unit_definitions: Option<UnitDefinitions>,
    /// `<TypeDefinitions>`.
    #[serde(
        rename = "TypeDefinitions",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub type_definitions: Option<TypeDefinitions>,
    /// `<LogCategories>`.
    #[serde(
        rename = "LogCategories",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub log_categories: Option<LogCategories>,
    /// `<DefaultExperiment>`.
    #[serde(
        rename = "DefaultExperiment",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub default_experiment: Option<DefaultExperiment>,
    /// `<ModelVariables>`.
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    /// `<ModelStructure>`: required by the standard, optional here so that an importer can
    /// report its absence itself.
    #[serde(
        rename = "ModelStructure",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub model_structure: Option<ModelStructure>,
}

impl ModelDescription {
    /// The document's text, with the XML declaration.
    pub fn to_xml(&self) -> Result<String, WriteError> {
        xml::write("fmiModelDescription", self)
    }

    /// Reads a modelDescription.xml.
    pub fn from_xml(text: &str) -> Result<Self, ReadError> {
        xml::read(text)
    }
}

/// `<CoSimulation>`: the identifier of the binary and the capability flags.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CoSimulation {
    /// `modelIdentifier`: the shared library's name in `binaries/<platform>/`.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// `needsExecutionTool`.
    #[serde(
        rename = "@needsExecutionTool",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub needs_execution_tool: Option<Attr<bool>>,
    /// `canHandleVariableCommunicationStepSize`.
    #[serde(
        rename = "@canHandleVariableCommunicationStepSize",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_handle_variable_communication_step_size: Option<Attr<bool>>,
    /// `canInterpolateInputs`.
    #[serde(
        rename = "@canInterpolateInputs",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_interpolate_inputs: Option<Attr<bool>>,
    /// `maxOutputDerivativeOrder`.
    #[serde(
        rename = "@maxOutputDerivativeOrder",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub max_output_derivative_order: Option<Attr<u32>>,
    /// `canRunAsynchronuously` (sic: the standard's spelling).
    #[serde(
        rename = "@canRunAsynchronuously",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_run_asynchronuously: Option<Attr<bool>>,
    /// `canBeInstantiatedOnlyOncePerProcess`.
    #[serde(
        rename = "@canBeInstantiatedOnlyOncePerProcess",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_be_instantiated_only_once_per_process: Option<Attr<bool>>,
    /// `canNotUseMemoryManagementFunctions`.
    #[serde(
        rename = "@canNotUseMemoryManagementFunctions",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_not_use_memory_management_functions: Option<Attr<bool>>,
    /// `canGetAndSetFMUstate`.
    #[serde(
        rename = "@canGetAndSetFMUstate",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_get_and_set_fmu_state: Option<Attr<bool>>,
    /// `canSerializeFMUstate`.
    #[serde(
        rename = "@canSerializeFMUstate",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_serialize_fmu_state: Option<Attr<bool>>,
    /// `providesDirectionalDerivative`.
    #[serde(
        rename = "@providesDirectionalDerivative",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub provides_directional_derivative: Option<Attr<bool>>,
}

/// `<UnitDefinitions>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct UnitDefinitions {
    /// `<Unit>` elements.
    #[serde(rename = "Unit", default, skip_serializing_if = "Vec::is_empty")]
    pub units: Vec<Unit>,
}

/// `<Unit>`: a unit's name and its SI base-unit exponents.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unit {
    /// `name`, as variables' `unit` attributes refer to it.
    #[serde(rename = "@name", default)]
    pub name: String,
    /// `<BaseUnit>`.
    #[serde(rename = "BaseUnit", default, skip_serializing_if = "Option::is_none")]
    pub base_unit: Option<BaseUnit>,
}

/// `<BaseUnit>`: value in SI = factor * value + offset, dimension kg^kg m^m s^s ... rad^rad.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BaseUnit {
    /// Exponent of the kilogram.
    #[serde(rename = "@kg", default, skip_serializing_if = "Option::is_none")]
    pub kg: Option<Attr<i32>>,
    /// Exponent of the metre.
    #[serde(rename = "@m", default, skip_serializing_if = "Option::is_none")]
    pub m: Option<Attr<i32>>,
    /// Exponent of the second.
    #[serde(rename = "@s", default, skip_serializing_if = "Option::is_none")]
    pub s: Option<Attr<i32>>,
    /// Exponent of the ampere.
    #[serde(rename = "@A", default, skip_serializing_if = "Option::is_none")]
    pub a: Option<Attr<i32>>,
    /// Exponent of the kelvin.
    #[serde(rename = "@K", default, skip_serializing_if = "Option::is_none")]
    pub k: Option<Attr<i32>>,
    /// Exponent of the mole.
    #[serde(rename = "@mol", default, skip_serializing_if = "Option::is_none")]
    pub mol: Option<Attr<i32>>,
    /// Exponent of the candela.
    #[serde(rename = "@cd", default, skip_serializing_if = "Option::is_none")]
    pub cd: Option<Attr<i32>>,
    /// Exponent of the radian.
    #[serde(rename = "@rad", default, skip_serializing_if = "Option::is_none")]
    pub rad: Option<Attr<i32>>,
    /// `factor` (default 1).
    #[serde(rename = "@factor", default, skip_serializing_if = "Option::is_none")]
    pub factor: Option<Attr<f64>>,
    /// `offset` (default 0).
    #[serde(rename = "@offset", default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<Attr<f64>>,
}

/// `<TypeDefinitions>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TypeDefinitions {
    /// `<SimpleType>` elements.
    #[serde(rename = "SimpleType", default, skip_serializing_if = "Vec::is_empty")]
    pub simple_types: Vec<SimpleType>,
}

/// `<SimpleType>`: a named type that variables refer to with `declaredType`.
///
/// Its one type element uses the variables' element structures; a type definition leaves
/// their `start` and `declaredType` out.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SimpleType {
    /// `name`.
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// `<Real>`.
    #[serde(rename = "Real", default, skip_serializing_if = "Option::is_none")]
    pub real: Option<Real>,
    /// `<Integer>`.
    #[serde(rename = "Integer", default, skip_serializing_if = "Option::is_none")]
    pub integer: Option<Integer>,
    /// `<Boolean>`.
    #[serde(rename = "Boolean", default, skip_serializing_if = "Option::is_none")]
    pub boolean: Option<Boolean>,
    /// `<String>`.
    #[serde(rename = "String", default, skip_serializing_if = "Option::is_none")]
    pub string: Option<StringType>,
    /// `<Enumeration>`, with its items.
    #[serde(
        rename = "Enumeration",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub enumeration: Option<EnumerationType>,
}

/// `<LogCategories>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LogCategories {
    /// `<Category>` elements.
    #[serde(rename = "Category", default, skip_serializing_if = "Vec::is_empty")]
    pub categories: Vec<Category>,
}

/// `<Category>`: a log category `fmi2SetDebugLogging` accepts.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Category {
    /// `name`.
    #[serde(rename = "@name", default)]
    pub name: String,
    /// `description`.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
}

/// `<DefaultExperiment>`: the experiment the FMU suggests.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DefaultExperiment {
    /// `startTime` (s).
    #[serde(
        rename = "@startTime",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub start_time: Option<Attr<f64>>,
    /// `stopTime` (s).
    #[serde(rename = "@stopTime", default, skip_serializing_if = "Option::is_none")]
    pub stop_time: Option<Attr<f64>>,
    /// `tolerance`.
    #[serde(
        rename = "@tolerance",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub tolerance: Option<Attr<f64>>,
    /// `stepSize` (s): the suggested communication step.
    #[serde(rename = "@stepSize", default, skip_serializing_if = "Option::is_none")]
    pub step_size: Option<Attr<f64>>,
}
