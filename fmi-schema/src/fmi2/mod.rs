//! FMI 2.0: the enumerations, the C types and modelDescription.xml.

pub mod c;
mod description;
mod enums;
mod structure;
mod variables;

pub use description::{
    BaseUnit, Category, CoSimulation, DefaultExperiment, LogCategories, ModelDescription,
    SimpleType, TypeDefinitions, Unit, UnitDefinitions,
};
pub use enums::{
    BaseType, Causality, FmuType, Initial, Status, StatusKind, Variability, VariableType,
};
pub use structure::{ModelStructure, Unknown, Unknowns};
pub use variables::{
    Boolean, EnumerationItem, EnumerationType, Integer, ModelVariables, Real, ScalarVariable,
    StringType, TypeElement, TypeElementError,
};
