//! `<ssd:SystemStructureDescription>`: the system, its components and their parameter
//! bindings. Geometry, graphics and signal dictionaries are skipped on reading.

use serde::{Deserialize, Serialize};

use super::connectors::{Connections, Connectors};
use super::experiment::DefaultExperiment;
use super::ssv::ParameterSet;
use crate::xml::{self, ReadError, WriteError};

/// The root of SystemStructure.ssd.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SystemStructureDescription {
    /// `version`: "1.0".
    #[serde(rename = "@version")]
    pub version: String,
    /// `name`.
    #[serde(rename = "@name", default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The `ssd:` namespace declaration.
    #[serde(
        rename = "@xmlns:ssd",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub xmlns_ssd: Option<String>,
    /// The `ssc:` namespace declaration.
    #[serde(
        rename = "@xmlns:ssc",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub xmlns_ssc: Option<String>,
    /// The `ssv:` namespace declaration (for inline parameter values).
    #[serde(
        rename = "@xmlns:ssv",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub xmlns_ssv: Option<String>,
    /// The `osp:` namespace declaration (libcosim's annotations).
    #[serde(
        rename = "@xmlns:osp",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub xmlns_osp: Option<String>,
    /// `<ssd:System>`.
    #[serde(rename(serialize = "ssd:System", deserialize = "System"))]
    pub system: System,
    /// `<ssd:DefaultExperiment>`.
    #[serde(
        rename(serialize = "ssd:DefaultExperiment", deserialize = "DefaultExperiment"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub default_experiment: Option<DefaultExperiment>,
}

impl SystemStructureDescription {
    /// The document's text, with the XML declaration.
    pub fn to_xml(&self) -> Result<String, WriteError> {
        xml::write("ssd:SystemStructureDescription", self)
    }

    /// Reads a SystemStructure.ssd.
    pub fn from_xml(text: &str) -> Result<Self, ReadError> {
        xml::read(text)
    }
}

/// `<ssd:System>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct System {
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
    /// The system's own connectors.
    #[serde(
        rename(serialize = "ssd:Connectors", deserialize = "Connectors"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub connectors: Option<Connectors>,
    /// Parameter values bound to the system.
    #[serde(
        rename(serialize = "ssd:ParameterBindings", deserialize = "ParameterBindings"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub parameter_bindings: Option<ParameterBindings>,
    /// The components and subsystems.
    #[serde(
        rename(serialize = "ssd:Elements", deserialize = "Elements"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub elements: Option<Elements>,
    /// The connections.
    #[serde(
        rename(serialize = "ssd:Connections", deserialize = "Connections"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub connections: Option<Connections>,
}

/// `<ssd:Elements>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Elements {
    /// `<ssd:Component>` elements.
    #[serde(
        rename(serialize = "ssd:Component", deserialize = "Component"),
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub components: Vec<Component>,
    /// Nested `<ssd:System>` elements.
    #[serde(
        rename(serialize = "ssd:System", deserialize = "System"),
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub systems: Vec<System>,
}

/// `<ssd:Component>`: an FMU (or another model) in the system.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Component {
    /// `name`, unique in the system.
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// `source`: the FMU's URI, relative to the .ssd.
    #[serde(rename = "@source")]
    pub source: String,
    /// `type`: a MIME type, [`super::FMU_TYPE`] for an FMU.
    #[serde(rename = "@type", default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<String>,
    /// `implementation`: "CoSimulation", "ModelExchange" or "any".
    #[serde(
        rename = "@implementation",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub implementation: Option<String>,
    /// The component's connectors.
    #[serde(
        rename(serialize = "ssd:Connectors", deserialize = "Connectors"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub connectors: Option<Connectors>,
    /// Parameter values bound to the component.
    #[serde(
        rename(serialize = "ssd:ParameterBindings", deserialize = "ParameterBindings"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub parameter_bindings: Option<ParameterBindings>,
}

/// `<ssd:ParameterBindings>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ParameterBindings {
    /// `<ssd:ParameterBinding>` elements, applied in order.
    #[serde(
        rename(serialize = "ssd:ParameterBinding", deserialize = "ParameterBinding"),
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub bindings: Vec<ParameterBinding>,
}

/// `<ssd:ParameterBinding>`: parameter values from a `.ssv` file (`source`) or inline.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ParameterBinding {
    /// `type`: the MIME type of the source.
    #[serde(rename = "@type", default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<String>,
    /// `source`: the `.ssv` file's URI.
    #[serde(rename = "@source", default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
    /// `sourceBase`: "SSD" or "component".
    #[serde(
        rename = "@sourceBase",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub source_base: Option<String>,
    /// `prefix`: prepended to every parameter name.
    #[serde(rename = "@prefix", default, skip_serializing_if = "Option::is_none")]
    pub prefix: Option<String>,
    /// `<ssd:ParameterValues>`: the values inline.
    #[serde(
        rename(serialize = "ssd:ParameterValues", deserialize = "ParameterValues"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub values: Option<ParameterValues>,
    /// `<ssd:ParameterMapping>`: renaming of the parameters (its content is not read).
    #[serde(
        rename(serialize = "ssd:ParameterMapping", deserialize = "ParameterMapping"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub mapping: Option<ParameterMapping>,
}

/// `<ssd:ParameterValues>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ParameterValues {
    /// `<ssv:ParameterSet>`.
    #[serde(rename(serialize = "ssv:ParameterSet", deserialize = "ParameterSet"))]
    pub set: ParameterSet,
}

/// `<ssd:ParameterMapping>`, kept by its attributes only.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ParameterMapping {
    /// `type`.
    #[serde(rename = "@type", default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<String>,
    /// `source`.
    #[serde(rename = "@source", default, skip_serializing_if = "Option::is_none")]
    pub source: Option<String>,
    /// `sourceBase`.
    #[serde(
        rename = "@sourceBase",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub source_base: Option<String>,
}
