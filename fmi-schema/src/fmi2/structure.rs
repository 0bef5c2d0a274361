//! `<ModelStructure>`: which variables are outputs and initial unknowns, and what they
//! depend on within one instant.

use serde::{Deserialize, Serialize};

use crate::attr::{Attr, Indices};

/// `<ModelStructure>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelStructure {
    /// `<Outputs>`: every variable with causality output.
    #[serde(rename = "Outputs", default, skip_serializing_if = "Option::is_none")]
    pub outputs: Option<Unknowns>,
    /// `<Derivatives>` (model exchange).
    #[serde(
        rename = "Derivatives",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub derivatives: Option<Unknowns>,
    /// `<InitialUnknowns>`: what initialization computes.
    #[serde(
        rename = "InitialUnknowns",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub initial_unknowns: Option<Unknowns>,
}

/// A list of `<Unknown>` elements.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unknowns {
    /// The elements.
    #[serde(rename = "Unknown", default, skip_serializing_if = "Vec::is_empty")]
    pub unknowns: Vec<Unknown>,
}

/// `<Unknown>`: one variable, by its 1-based index into ModelVariables.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Unknown {
    /// `index`.
    #[serde(rename = "@index")]
    pub index: Attr<u32>,
    /// `dependencies`: the indices it depends on directly; absent means "on everything", an
    /// empty list "on nothing".
    #[serde(
        rename = "@dependencies",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub dependencies: Option<Attr<Indices>>,
    /// `dependenciesKind`, one word per dependency.
    #[serde(
        rename = "@dependenciesKind",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub dependencies_kind: Option<String>,
}
