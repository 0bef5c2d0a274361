//! `<ssd:SystemStructureDescription>`: the system, its components and their parameter
//! bindings. Geometry, graphics and signal dictionaries are skipped on reading.

use super::connectors::{Connections, Connectors};
use super::experiment::DefaultExperiment;
use super::ssv::ParameterSet;

element! {
    /// The root of SystemStructure.ssd.
    pub struct SystemStructureDescription {
        /// `version`: "1.0".
        "@version" version: String,
        /// `name`.
        "@name" name: Option<String>,
        /// The `ssd:` namespace declaration.
        "@xmlns:ssd" xmlns_ssd: Option<String>,
        /// The `ssc:` namespace declaration.
        "@xmlns:ssc" xmlns_ssc: Option<String>,
        /// The `ssv:` namespace declaration (for inline parameter values).
        "@xmlns:ssv" xmlns_ssv: Option<String>,
        /// The `osp:` namespace declaration (libcosim's annotations).
        "@xmlns:osp" xmlns_osp: Option<String>,
        /// `<ssd:System>`.
        "ssd:System" | "System" system: System,
        /// `<ssd:DefaultExperiment>`.
        "ssd:DefaultExperiment" | "DefaultExperiment" default_experiment: Option<DefaultExperiment>,
    }
}

document!(
    SystemStructureDescription,
    "ssd:SystemStructureDescription",
    "a SystemStructure.ssd"
);

element! {
    /// `<ssd:System>`.
    pub struct System {
        /// `name`.
        "@name" name: String,
        /// `description`.
        "@description" description: Option<String>,
        /// The system's own connectors.
        "ssd:Connectors" | "Connectors" connectors: Option<Connectors>,
        /// Parameter values bound to the system.
        "ssd:ParameterBindings" | "ParameterBindings" parameter_bindings: Option<ParameterBindings>,
        /// The components and subsystems.
        "ssd:Elements" | "Elements" elements: Option<Elements>,
        /// The connections.
        "ssd:Connections" | "Connections" connections: Option<Connections>,
    }

    /// `<ssd:Elements>`.
    pub struct Elements {
        /// `<ssd:Component>` elements.
        "ssd:Component" | "Component" components: Vec<Component>,
        /// Nested `<ssd:System>` elements.
        "ssd:System" | "System" systems: Vec<System>,
    }

    /// `<ssd:Component>`: an FMU (or another model) in the system.
    pub struct Component {
        /// `name`, unique in the system.
        "@name" name: String,
        /// `description`.
        "@description" description: Option<String>,
        /// `source`: the FMU's URI, relative to the .ssd.
        "@source" source: String,
        /// `type`: a MIME type, [`super::FMU_TYPE`] for an FMU.
        "@type" kind: Option<String>,
        /// `implementation`: "CoSimulation", "ModelExchange" or "any".
        "@implementation" implementation: Option<String>,
        /// The component's connectors.
        "ssd:Connectors" | "Connectors" connectors: Option<Connectors>,
        /// Parameter values bound to the component.
        "ssd:ParameterBindings" | "ParameterBindings" parameter_bindings: Option<ParameterBindings>,
    }

    /// `<ssd:ParameterBindings>`.
    pub struct ParameterBindings {
        /// `<ssd:ParameterBinding>` elements, applied in order.
        "ssd:ParameterBinding" | "ParameterBinding" bindings: Vec<ParameterBinding>,
    }

    /// `<ssd:ParameterBinding>`: parameter values from a `.ssv` file (`source`) or inline.
    pub struct ParameterBinding {
        /// `type`: the MIME type of the source.
        "@type" kind: Option<String>,
        /// `source`: the `.ssv` file's URI.
        "@source" source: Option<String>,
        /// `sourceBase`: "SSD" or "component".
        "@sourceBase" source_base: Option<String>,
        /// `prefix`: prepended to every parameter name.
        "@prefix" prefix: Option<String>,
        /// `<ssd:ParameterValues>`: the values inline.
        "ssd:ParameterValues" | "ParameterValues" values: Option<ParameterValues>,
        /// `<ssd:ParameterMapping>`: renaming of the parameters (its content is not read).
        "ssd:ParameterMapping" | "ParameterMapping" mapping: Option<ParameterMapping>,
    }

    /// `<ssd:ParameterValues>`.
    pub struct ParameterValues {
        /// `<ssv:ParameterSet>`.
        "ssv:ParameterSet" | "ParameterSet" set: ParameterSet,
    }

    /// `<ssd:ParameterMapping>`, kept by its attributes only.
    pub struct ParameterMapping {
        /// `type`.
        "@type" kind: Option<String>,
        /// `source`.
        "@source" source: Option<String>,
        /// `sourceBase`.
        "@sourceBase" source_base: Option<String>,
    }
}
