//! `<ModelStructure>`: which variables are outputs and initial unknowns, and what they
//! depend on within one instant.

use crate::attr::{Attr, Indices};

element! {
    /// `<ModelStructure>`.
    pub struct ModelStructure {
        /// `<Outputs>`: every variable with causality output.
        "Outputs" outputs: Option<Unknowns>,
        /// `<Derivatives>` (model exchange).
        "Derivatives" derivatives: Option<Unknowns>,
        /// `<InitialUnknowns>`: what initialization computes.
        "InitialUnknowns" initial_unknowns: Option<Unknowns>,
    }

    /// A list of `<Unknown>` elements.
    pub struct Unknowns {
        /// The elements.
        "Unknown" unknowns: Vec<Unknown>,
    }

    /// `<Unknown>`: one variable, by its 1-based index into ModelVariables.
    pub struct Unknown {
        /// `index`.
        "@index" index: Attr<u32>,
        /// `dependencies`: the indices it depends on directly; absent means "on everything",
        /// an empty list "on nothing".
        "@dependencies" dependencies: Option<Attr<Indices>>,
        /// `dependenciesKind`, one word per dependency.
        "@dependenciesKind" dependencies_kind: Option<String>,
    }
}
