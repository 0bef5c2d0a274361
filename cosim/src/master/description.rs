//! What the master knows about a slave, in the master's own terms (libcosim's
//! `model_description`): its variables with their types and causalities, and which inputs each
//! output depends on at the same instant. An importer adapts its model format to this (the
//! FMI 2.0 importer in `fmu/` does), so the algorithm never depends on one.

use std::collections::HashMap;
use std::fmt;

/// The type a value travels as. Enumerations travel as integers, but keep their name so a
/// mismatch says what was declared.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// A double.
    Real,
    /// A 32-bit integer.
    Integer,
    /// A boolean, exchanged as an integer 0 or 1.
    Boolean,
    /// A string; only set as a parameter, never exchanged while stepping.
    String,
    /// An enumeration, exchanged as an integer.
    Enumeration,
}

/// What the master may do with a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set before initialization.
    Parameter,
    /// Computed by the slave from its parameters; readable after initialization.
    CalculatedParameter,
    /// Set by the master from a connection.
    Input,
    /// Read by the master at every communication point.
    Output,
    /// Internal, readable for inspection.
    Local,
    /// The independent variable (time).
    Independent,
}

/// One variable of a slave.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Unique within the slave.
    pub name: String,
    /// The handle of every get and set call.
    pub value_reference: u32,
    /// How its value travels.
    pub ty: VarType,
    /// Its causality.
    pub causality: Causality,
}

/// Which inputs an output depends on directly.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Dependencies {
    /// Nothing declared: it may depend on every input.
    All,
    /// The listed variables (indices into [`SlaveDescription::variables`]).
    On(Vec<usize>),
}

/// A slave as the master sees it.
#[derive(Debug, Clone, PartialEq)]
pub struct SlaveDescription {
    /// The model's name.
    pub name: String,
    /// Every variable, in the slave's order (dependencies index into it).
    pub variables: Vec<Variable>,
    /// The direct feedthrough of each output, keyed by its index in `variables`.
    pub output_dependencies: HashMap<usize, Dependencies>,
}

impl SlaveDescription {
    /// The index of the variable called `name`.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.variables.iter().position(|v| v.name == name)
    }

    /// Whether output `output` depends directly on input `input` (both variable indices).
    pub fn feeds_through(&self, input: usize, output: usize) -> bool {
        match self.output_dependencies.get(&output) {
            None | Some(Dependencies::All) => true,
            Some(Dependencies::On(list)) => list.contains(&input),
        }
    }
}

impl fmt::Display for VarType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Enumeration => "Enumeration",
        })
    }
}

impl fmt::Display for Causality {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        })
    }
}
