//! The importer's half of libcosim's slave / fmi split: an FMI 2.0 model description in the
//! master's terms, built once per FMU, so the master depends on no model format.

use super::model::{Causality, ModelDescription, VarType};
use crate::master;

/// The master's view of an FMU: its variables and their direct feedthrough.
pub fn slave_description(md: &ModelDescription) -> master::SlaveDescription {
    master::SlaveDescription {
        name: md.model_name.clone(),
        variables: md
            .variables
            .iter()
            .map(|v| master::Variable {
                name: v.name.clone(),
                value_reference: v.value_reference,
                ty: var_type(v.ty),
                causality: causality(v.causality),
            })
            .collect(),
        output_dependencies: md.output_dependencies.clone(),
    }
}

/// An FMI base type as the master moves it.
fn var_type(ty: VarType) -> master::VarType {
    match ty {
        VarType::Real => master::VarType::Real,
        VarType::Integer => master::VarType::Integer,
        VarType::Boolean => master::VarType::Boolean,
        VarType::String => master::VarType::String,
        VarType::Enumeration => master::VarType::Enumeration,
    }
}

/// An FMI causality as the master treats it.
fn causality(c: Causality) -> master::Causality {
    match c {
        Causality::Parameter => master::Causality::Parameter,
        Causality::CalculatedParameter => master::Causality::CalculatedParameter,
        Causality::Input => master::Causality::Input,
        Causality::Output => master::Causality::Output,
        Causality::Local => master::Causality::Local,
        Causality::Independent => master::Causality::Independent,
    }
}
