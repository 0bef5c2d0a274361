//! Serde mirrors of the SSP 1.0 elements the master reads (SystemStructureDescription, and the
//! ParameterSet of .ssv files and inline ParameterValues). Matching is by local name, so the
//! usual `ssd:`, `ssc:`, `ssv:` prefixes are accepted whatever they are bound to.

use serde::de::IgnoredAny;
use serde::Deserialize;

#[derive(Debug, Clone, Deserialize)]
pub struct RawSsd {
    #[serde(rename = "@name")]
    pub name: Option<String>,
    #[serde(rename = "@version")]
    pub version: String,
    #[serde(rename = "System")]
    pub system: RawSystem,
    #[serde(rename = "DefaultExperiment")]
    pub default_experiment: Option<RawDefaultExperiment>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawSystem {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "Elements")]
    pub elements: Option<RawElements>,
    #[serde(rename = "Connections")]
    pub connections: Option<RawConnections>,
    #[serde(rename = "ParameterBindings")]
    pub parameter_bindings: Option<IgnoredAny>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawElements {
    #[serde(rename = "Component", default)]
    pub components: Vec<RawComponent>,
    #[serde(rename = "System", default)]
    pub systems: Vec<IgnoredAny>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawComponent {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@source")]
    pub source: String,
    #[serde(rename = "@type")]
    pub kind: Option<String>,
    #[serde(rename = "ParameterBindings")]
    pub parameter_bindings: Option<RawParameterBindings>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawParameterBindings {
    #[serde(rename = "ParameterBinding", default)]
    pub bindings: Vec<RawParameterBinding>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawParameterBinding {
    #[serde(rename = "@source")]
    pub source: Option<String>,
    #[serde(rename = "@prefix")]
    pub prefix: Option<String>,
    #[serde(rename = "ParameterValues")]
    pub values: Option<RawParameterValues>,
    #[serde(rename = "ParameterMapping")]
    pub mapping: Option<IgnoredAny>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawParameterValues {
    #[serde(rename = "ParameterSet")]
    pub set: RawParameterSet,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawParameterSet {
    #[serde(rename = "@name")]
    pub name: Option<String>,
    #[serde(rename = "Parameters")]
    pub parameters: Option<RawParameters>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawParameters {
    #[serde(rename = "Parameter", default)]
    pub parameters: Vec<RawParameter>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawParameter {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "Real")]
    pub real: Option<RawValue>,
    #[serde(rename = "Integer")]
    pub integer: Option<RawValue>,
    #[serde(rename = "Boolean")]
    pub boolean: Option<RawValue>,
    #[serde(rename = "String")]
    pub string: Option<RawValue>,
    #[serde(rename = "Enumeration")]
    pub enumeration: Option<RawValue>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawValue {
    #[serde(rename = "@value")]
    pub value: String,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawConnections {
    #[serde(rename = "Connection", default)]
    pub connections: Vec<RawConnection>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawConnection {
    #[serde(rename = "@startElement")]
    pub start_element: Option<String>,
    #[serde(rename = "@startConnector")]
    pub start_connector: String,
    #[serde(rename = "@endElement")]
    pub end_element: Option<String>,
    #[serde(rename = "@endConnector")]
    pub end_connector: String,
    #[serde(rename = "LinearTransformation")]
    pub linear_transformation: Option<IgnoredAny>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawDefaultExperiment {
    #[serde(rename = "@startTime")]
    pub start_time: Option<String>,
    #[serde(rename = "@stopTime")]
    pub stop_time: Option<String>,
    #[serde(rename = "Annotations")]
    pub annotations: Option<RawAnnotations>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawAnnotations {
    #[serde(rename = "Annotation", default)]
    pub annotations: Vec<RawAnnotation>,
}

/// `<ssc:Annotation type="com.opensimulationplatform">`, libcosim's way of giving the step.
#[derive(Debug, Clone, Deserialize)]
pub struct RawAnnotation {
    #[serde(rename = "@type")]
    pub kind: String,
    #[serde(rename = "Algorithm")]
    pub algorithm: Option<RawAlgorithm>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawAlgorithm {
    #[serde(rename = "FixedStepAlgorithm")]
    pub fixed_step: Option<RawFixedStep>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct RawFixedStep {
    #[serde(rename = "@baseStepSize")]
    pub base_step_size: String,
}
