//! SSP 1.0: the system structure (`SystemStructure.ssd`) and parameter values (`.ssv`).
//!
//! Elements are written with the prefixes the standard's examples use (`ssd:`, `ssc:`,
//! `ssv:`, and `osp:` for libcosim's step-size annotation) and the matching `xmlns`
//! declarations; they are read by local name, whatever prefix a document binds.

mod connectors;
mod experiment;
mod ssd;
mod ssv;

pub use connectors::{
    Connection, Connections, Connector, ConnectorEnumeration, ConnectorReal, ConnectorType,
    Connectors, LinearTransformation,
};
pub use experiment::{
    Annotation, Annotations, DefaultExperiment, FixedStepAlgorithm, OspAlgorithm,
};
pub use ssd::{
    Component, Elements, ParameterBinding, ParameterBindings, ParameterMapping, ParameterValues,
    System, SystemStructureDescription,
};
pub use ssv::{BooleanValue, EnumerationValue, IntegerValue, RealValue, StringValue};
pub use ssv::{Parameter, ParameterSet, ParameterValue, Parameters, ValueElementError};

/// Namespace of `ssd:` (SystemStructureDescription).
pub const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
/// Namespace of `ssc:` (SystemStructureCommon).
pub const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
/// Namespace of `ssv:` (SystemStructureParameterValues).
pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// Namespace of `osp:`, the Open Simulation Platform's annotations (libcosim).
pub const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
/// The annotation type libcosim reads the algorithm from.
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";
/// The `type` of a component that is an FMU.
pub const FMU_TYPE: &str = "application/x-fmu-sharedlibrary";
