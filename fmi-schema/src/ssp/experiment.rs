//! `<ssd:DefaultExperiment>`, with the annotation libcosim reads its step size from.

use crate::attr::Attr;

element! {
    /// `<ssd:DefaultExperiment>`.
    pub struct DefaultExperiment {
        /// `startTime` (s).
        "@startTime" start_time: Option<Attr<f64>>,
        /// `stopTime` (s).
        "@stopTime" stop_time: Option<Attr<f64>>,
        /// `<ssd:Annotations>`.
        "ssd:Annotations" | "Annotations" annotations: Option<Annotations>,
    }

    /// `<ssd:Annotations>`.
    pub struct Annotations {
        /// `<ssc:Annotation>` elements.
        "ssc:Annotation" | "Annotation" annotations: Vec<Annotation>,
    }

    /// `<ssc:Annotation>`; of its contents only libcosim's algorithm is read.
    pub struct Annotation {
        /// `type`: [`super::OSP_ANNOTATION`] for libcosim's.
        "@type" kind: String,
        /// `<osp:Algorithm>`.
        "osp:Algorithm" | "Algorithm" algorithm: Option<OspAlgorithm>,
    }

    /// `<osp:Algorithm>`.
    pub struct OspAlgorithm {
        /// `<osp:FixedStepAlgorithm>`.
        "osp:FixedStepAlgorithm" | "FixedStepAlgorithm" fixed_step: Option<FixedStepAlgorithm>,
    }

    /// `<osp:FixedStepAlgorithm>`: the communication step libcosim runs the system at.
    pub struct FixedStepAlgorithm {
        /// `baseStepSize` (s).
        "@baseStepSize" base_step_size: Attr<f64>,
    }
}
