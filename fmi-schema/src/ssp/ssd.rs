//! `<ssd:SystemStructureDescription>`: components, their connectors and connections, parameter
//! bindings and the default experiment. Geometry, graphics and signal dictionaries are skipped
//! on reading.

use serde::{Deserialize, Serialize};

use super::ssv::ParameterSet;
use crate::attr::Attr;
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

/// `<ssd:Connectors>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Connectors {
    /// `<ssd:Connector>` elements.
    #[serde(
        rename(serialize = "ssd:Connector", deserialize = "Connector"),
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub connectors: Vec<Connector>,
}

/// `<ssd:Connector>`: one variable of a component, with its type element.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Connector {
    /// `name`: the FMU variable's name.
    #[serde(rename = "@name")]
    pub name: String,
    /// `kind`: input, output, parameter, calculatedParameter, inout.
    #[serde(rename = "@kind")]
    pub kind: String,
    /// `description`.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// `<ssc:Real>`.
    #[serde(
        rename(serialize = "ssc:Real", deserialize = "Real"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub real: Option<ConnectorReal>,
    /// `<ssc:Integer>`.
    #[serde(
        rename(serialize = "ssc:Integer", deserialize = "Integer"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub integer: Option<ConnectorType>,
    /// `<ssc:Boolean>`.
    #[serde(
        rename(serialize = "ssc:Boolean", deserialize = "Boolean"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub boolean: Option<ConnectorType>,
    /// `<ssc:String>`.
    #[serde(
        rename(serialize = "ssc:String", deserialize = "String"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub string: Option<ConnectorType>,
    /// `<ssc:Enumeration>`.
    #[serde(
        rename(serialize = "ssc:Enumeration", deserialize = "Enumeration"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub enumeration: Option<ConnectorEnumeration>,
}

/// `<ssc:Real>` of a connector.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ConnectorReal {
    /// `unit`.
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
}

/// `<ssc:Integer>`, `<ssc:Boolean>` or `<ssc:String>` of a connector: the type alone.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ConnectorType {}

/// `<ssc:Enumeration>` of a connector.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ConnectorEnumeration {
    /// `name`: the enumeration type's name.
    #[serde(rename = "@name", default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
}

/// `<ssd:Connections>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Connections {
    /// `<ssd:Connection>` elements.
    #[serde(
        rename(serialize = "ssd:Connection", deserialize = "Connection"),
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub connections: Vec<Connection>,
}

/// `<ssd:Connection>`: from one connector to another; an absent element is the system.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Connection {
    /// `startElement`.
    #[serde(
        rename = "@startElement",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub start_element: Option<String>,
    /// `startConnector`.
    #[serde(rename = "@startConnector")]
    pub start_connector: String,
    /// `endElement`.
    #[serde(
        rename = "@endElement",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub end_element: Option<String>,
    /// `endConnector`.
    #[serde(rename = "@endConnector")]
    pub end_connector: String,
    /// `suppressUnitConversion`.
    #[serde(
        rename = "@suppressUnitConversion",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub suppress_unit_conversion: Option<Attr<bool>>,
    /// `<ssc:LinearTransformation>`.
    #[serde(
        rename(
            serialize = "ssc:LinearTransformation",
            deserialize = "LinearTransformation"
        ),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub linear_transformation: Option<LinearTransformation>,
}

/// `<ssc:LinearTransformation>`: end = factor * start + offset.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LinearTransformation {
    /// `factor` (default 1).
    #[serde(rename = "@factor", default, skip_serializing_if = "Option::is_none")]
    pub factor: Option<Attr<f64>>,
    /// `offset` (default 0).
    #[serde(rename = "@offset", default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<Attr<f64>>,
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

/// `<ssd:DefaultExperiment>`.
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
    /// `<ssd:Annotations>`.
    #[serde(
        rename(serialize = "ssd:Annotations", deserialize = "Annotations"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub annotations: Option<Annotations>,
}

/// `<ssd:Annotations>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Annotations {
    /// `<ssc:Annotation>` elements.
    #[serde(
        rename(serialize = "ssc:Annotation", deserialize = "Annotation"),
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub annotations: Vec<Annotation>,
}

/// `<ssc:Annotation>`; of its contents only libcosim's algorithm is read.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Annotation {
    /// `type`: [`super::OSP_ANNOTATION`] for libcosim's.
    #[serde(rename = "@type")]
    pub kind: String,
    /// `<osp:Algorithm>`.
    #[serde(
        rename(serialize = "osp:Algorithm", deserialize = "Algorithm"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub algorithm: Option<OspAlgorithm>,
}

/// `<osp:Algorithm>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct OspAlgorithm {
    /// `<osp:FixedStepAlgorithm>`.
    #[serde(
        rename(
            serialize = "osp:FixedStepAlgorithm",
            deserialize = "FixedStepAlgorithm"
        ),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub fixed_step: Option<FixedStepAlgorithm>,
}

/// `<osp:FixedStepAlgorithm>`: the communication step libcosim runs the system at.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FixedStepAlgorithm {
    /// `baseStepSize` (s).
    #[serde(rename = "@baseStepSize")]
    pub base_step_size: Attr<f64>,
}
