//! `<ssd:DefaultExperiment>`, with the annotation libcosim reads its step size from.

use serde::{Deserialize, Serialize};

use crate::attr::Attr;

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
