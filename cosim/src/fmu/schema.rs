//! The subset of the FMI 2.0 modelDescription.xml schema the master reads, as serde mirrors of
//! the XML. Attributes stay strings here; [`super::model`] validates them into typed values so
//! an error can name the variable it concerns.

use serde::Deserialize;

/// `<fmiModelDescription>`.
#[derive(Debug, Deserialize)]
pub struct RawModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@guid")]
    pub guid: String,
    #[serde(rename = "@description")]
    pub description: Option<String>,
    #[serde(rename = "@generationTool")]
    pub generation_tool: Option<String>,
    #[serde(rename = "CoSimulation")]
    pub co_simulation: Option<RawCoSimulation>,
    #[serde(rename = "TypeDefinitions")]
    pub type_definitions: Option<RawTypeDefinitions>,
    #[serde(rename = "DefaultExperiment")]
    pub default_experiment: Option<RawDefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    pub model_variables: RawModelVariables,
    #[serde(rename = "ModelStructure")]
    pub model_structure: Option<RawModelStructure>,
}

/// `<CoSimulation>`: the capability flags the master checks or shows.
#[derive(Debug, Deserialize)]
pub struct RawCoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    pub can_handle_variable_step: Option<String>,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    pub only_once_per_process: Option<String>,
    #[serde(rename = "@canGetAndSetFMUstate")]
    pub can_get_and_set_state: Option<String>,
    #[serde(rename = "@needsExecutionTool")]
    pub needs_execution_tool: Option<String>,
}

/// `<TypeDefinitions>`: only the units of Real simple types are used.
#[derive(Debug, Deserialize)]
pub struct RawTypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    pub simple_types: Vec<RawSimpleType>,
}

/// `<SimpleType>`.
#[derive(Debug, Deserialize)]
pub struct RawSimpleType {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "Real")]
    pub real: Option<RawTypeAttributes>,
}

/// `<DefaultExperiment>`.
#[derive(Debug, Deserialize)]
pub struct RawDefaultExperiment {
    #[serde(rename = "@startTime")]
    pub start_time: Option<String>,
    #[serde(rename = "@stopTime")]
    pub stop_time: Option<String>,
    #[serde(rename = "@stepSize")]
    pub step_size: Option<String>,
}

/// `<ModelVariables>`.
#[derive(Debug, Deserialize)]
pub struct RawModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<RawScalarVariable>,
}

/// `<ScalarVariable>` with exactly one type element child.
#[derive(Debug, Deserialize)]
pub struct RawScalarVariable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: String,
    #[serde(rename = "@description")]
    pub description: Option<String>,
    #[serde(rename = "@causality")]
    pub causality: Option<String>,
    #[serde(rename = "@variability")]
    pub variability: Option<String>,
    #[serde(rename = "Real")]
    pub real: Option<RawTypeAttributes>,
    #[serde(rename = "Integer")]
    pub integer: Option<RawTypeAttributes>,
    #[serde(rename = "Boolean")]
    pub boolean: Option<RawTypeAttributes>,
    #[serde(rename = "String")]
    pub string: Option<RawTypeAttributes>,
    #[serde(rename = "Enumeration")]
    pub enumeration: Option<RawTypeAttributes>,
}

/// Attributes shared by the type elements (`<Real>`, `<Integer>`, ...).
#[derive(Debug, Deserialize)]
pub struct RawTypeAttributes {
    #[serde(rename = "@start")]
    pub start: Option<String>,
    #[serde(rename = "@unit")]
    pub unit: Option<String>,
    #[serde(rename = "@declaredType")]
    pub declared_type: Option<String>,
}

/// `<ModelStructure>`.
#[derive(Debug, Deserialize)]
pub struct RawModelStructure {
    #[serde(rename = "Outputs")]
    pub outputs: Option<RawUnknowns>,
}

/// A list of `<Unknown>` elements.
#[derive(Debug, Deserialize)]
pub struct RawUnknowns {
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<RawUnknown>,
}

/// `<Unknown index=".." dependencies="..">`: indices are 1-based into ModelVariables.
#[derive(Debug, Deserialize)]
pub struct RawUnknown {
    #[serde(rename = "@index")]
    pub index: String,
    #[serde(rename = "@dependencies")]
    pub dependencies: Option<String>,
}
