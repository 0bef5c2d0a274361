//! The importer's half of libcosim's slave / fmi split: an FMI 2.0 model description in the
//! master's terms, built once per FMU, so the master depends on no model format.

use fmi_schema::fmi2::{Causality, VariableType};

use super::model::ModelDescription;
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
                ty: v.ty.into(),
                causality: v.causality.into(),
            })
            .collect(),
        output_dependencies: md.output_dependencies.clone(),
    }
}

/// A type element as the master moves its value (also the type an SSP parameter declares).
impl From<VariableType> for master::VarType {
    fn from(ty: VariableType) -> Self {
        match ty {
            VariableType::Real => master::VarType::Real,
            VariableType::Integer => master::VarType::Integer,
            VariableType::Boolean => master::VarType::Boolean,
            VariableType::String => master::VarType::String,
            VariableType::Enumeration => master::VarType::Enumeration,
        }
    }
}

/// An FMI causality as the master treats it.
impl From<Causality> for master::Causality {
    fn from(c: Causality) -> Self {
        match c {
            Causality::Parameter => master::Causality::Parameter,
            Causality::CalculatedParameter => master::Causality::CalculatedParameter,
            Causality::Input => master::Causality::Input,
            Causality::Output => master::Causality::Output,
            Causality::Local => master::Causality::Local,
            Causality::Independent => master::Causality::Independent,
        }
    }
}
