//! `<ModelVariables>`: the scalar variables and their type elements.

use std::fmt;

use serde::{Deserialize, Serialize};

use super::enums::{BaseType, Causality, Initial, Variability};
use crate::attr::Attr;

/// `<ModelVariables>`; a variable's 1-based position here is its ModelStructure index.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelVariables {
    /// `<ScalarVariable>` elements, in document order.
    #[serde(
        rename = "ScalarVariable",
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub variables: Vec<ScalarVariable>,
}

/// `<ScalarVariable>`: one variable and its one type element.
///
/// The five type elements are five options rather than one enum so that a reader can report
/// a variable with none or several by name ([`ScalarVariable::type_element`]); a writer sets
/// exactly one.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ScalarVariable {
    /// `name`, unique in the FMU.
    #[serde(rename = "@name")]
    pub name: String,
    /// `valueReference`, the handle of every get/set call.
    #[serde(rename = "@valueReference")]
    pub value_reference: Attr<u32>,
    /// `description`.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// `causality` (absent: local).
    #[serde(
        rename = "@causality",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub causality: Option<Attr<Causality>>,
    /// `variability` (absent: continuous for Real, discrete otherwise).
    #[serde(
        rename = "@variability",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub variability: Option<Attr<Variability>>,
    /// `initial` (absent: the default the standard's table gives for the causality).
    #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
    pub initial: Option<Attr<Initial>>,
    /// `canHandleMultipleSetPerTimeInstant` (model exchange).
    #[serde(
        rename = "@canHandleMultipleSetPerTimeInstant",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub can_handle_multiple_set_per_time_instant: Option<Attr<bool>>,
    /// `<Real>`.
    #[serde(rename = "Real", default, skip_serializing_if = "Option::is_none")]
    pub real: Option<Real>,
    /// `<Integer>`.
    #[serde(rename = "Integer", default, skip_serializing_if = "Option::is_none")]
    pub integer: Option<Integer>,
    /// `<Boolean>`.
    #[serde(rename = "Boolean", default, skip_serializing_if = "Option::is_none")]
    pub boolean: Option<Boolean>,
    /// `<String>`.
    #[serde(rename = "String", default, skip_serializing_if = "Option::is_none")]
    pub string: Option<StringType>,
    /// `<Enumeration>`.
    #[serde(
        rename = "Enumeration",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub enumeration: Option<EnumerationType>,
}

/// A variable without exactly one type element.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum TypeElementError {
    /// None of Real, Integer, Boolean, String, Enumeration.
    #[error("no type element (Real, Integer, Boolean, String, Enumeration)")]
    Missing,
    /// More than one.
    #[error("more than one type element")]
    Several,
}

/// The type element of a variable, borrowed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TypeElement<'a> {
    /// `<Real>`.
    Real(&'a Real),
    /// `<Integer>`.
    Integer(&'a Integer),
    /// `<Boolean>`.
    Boolean(&'a Boolean),
    /// `<String>`.
    String(&'a StringType),
    /// `<Enumeration>`.
    Enumeration(&'a EnumerationType),
}

impl ScalarVariable {
    /// The variable's one type element.
    pub fn type_element(&self) -> Result<TypeElement<'_>, TypeElementError> {
        let all = [
            self.real.as_ref().map(TypeElement::Real),
            self.integer.as_ref().map(TypeElement::Integer),
            self.boolean.as_ref().map(TypeElement::Boolean),
            self.string.as_ref().map(TypeElement::String),
            self.enumeration.as_ref().map(TypeElement::Enumeration),
        ];
        let mut present = all.into_iter().flatten();
        match (present.next(), present.next()) {
            (Some(t), None) => Ok(t),
            (None, _) => Err(TypeElementError::Missing),
            (Some(_), Some(_)) => Err(TypeElementError::Several),
        }
    }
}

impl TypeElement<'_> {
    /// The element's name.
    pub fn name(&self) -> &'static str {
        match self {
            TypeElement::Real(_) => "Real",
            TypeElement::Integer(_) => "Integer",
            TypeElement::Boolean(_) => "Boolean",
            TypeElement::String(_) => "String",
            TypeElement::Enumeration(_) => "Enumeration",
        }
    }

    /// The C API type the value travels as (an enumeration as an Integer).
    pub fn base_type(&self) -> BaseType {
        match self {
            TypeElement::Real(_) => BaseType::Real,
            TypeElement::Integer(_) | TypeElement::Enumeration(_) => BaseType::Integer,
            TypeElement::Boolean(_) => BaseType::Boolean,
            TypeElement::String(_) => BaseType::String,
        }
    }

    /// The `start` attribute as written.
    pub fn start(&self) -> Option<&str> {
        match self {
            TypeElement::Real(t) => t.start.as_ref().map(Attr::text),
            TypeElement::Integer(t) => t.start.as_ref().map(Attr::text),
            TypeElement::Boolean(t) => t.start.as_ref().map(Attr::text),
            TypeElement::String(t) => t.start.as_deref(),
            TypeElement::Enumeration(t) => t.start.as_ref().map(Attr::text),
        }
    }

    /// The `declaredType` attribute.
    pub fn declared_type(&self) -> Option<&str> {
        match self {
            TypeElement::Real(t) => t.declared_type.as_deref(),
            TypeElement::Integer(t) => t.declared_type.as_deref(),
            TypeElement::Boolean(t) => t.declared_type.as_deref(),
            TypeElement::String(t) => t.declared_type.as_deref(),
            TypeElement::Enumeration(t) => t.declared_type.as_deref(),
        }
    }

    /// The `unit` of a Real.
    pub fn unit(&self) -> Option<&str> {
        match self {
            TypeElement::Real(t) => t.unit.as_deref(),
            _ => None,
        }
    }
}

impl fmt::Display for TypeElement<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// `<Real>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Real {
    /// `declaredType`: a SimpleType's name.
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    /// `quantity`.
    #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
    pub quantity: Option<String>,
    /// `unit`: a UnitDefinitions unit's name.
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    /// `displayUnit`.
    #[serde(
        rename = "@displayUnit",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub display_unit: Option<String>,
    /// `relativeQuantity`.
    #[serde(
        rename = "@relativeQuantity",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub relative_quantity: Option<Attr<bool>>,
    /// `min`.
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<Attr<f64>>,
    /// `max`.
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<Attr<f64>>,
    /// `nominal`.
    #[serde(rename = "@nominal", default, skip_serializing_if = "Option::is_none")]
    pub nominal: Option<Attr<f64>>,
    /// `unbounded`.
    #[serde(
        rename = "@unbounded",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub unbounded: Option<Attr<bool>>,
    /// `start`.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<Attr<f64>>,
    /// `derivative`: index of the state this is the derivative of (model exchange).
    #[serde(
        rename = "@derivative",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub derivative: Option<Attr<u32>>,
    /// `reinit` (model exchange).
    #[serde(rename = "@reinit", default, skip_serializing_if = "Option::is_none")]
    pub reinit: Option<Attr<bool>>,
}

/// `<Integer>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Integer {
    /// `declaredType`.
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    /// `quantity`.
    #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
    pub quantity: Option<String>,
    /// `min`.
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<Attr<i32>>,
    /// `max`.
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<Attr<i32>>,
    /// `start`.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<Attr<i32>>,
}

/// `<Boolean>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Boolean {
    /// `declaredType`.
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    /// `start`.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<Attr<bool>>,
}

/// `<String>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StringType {
    /// `declaredType`.
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    /// `start`.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<String>,
}

/// `<Enumeration>` of a variable, or of a SimpleType with its items.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EnumerationType {
    /// `declaredType` (required on a variable).
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    /// `quantity`.
    #[serde(rename = "@quantity", default, skip_serializing_if = "Option::is_none")]
    pub quantity: Option<String>,
    /// `min`.
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<Attr<i32>>,
    /// `max`.
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<Attr<i32>>,
    /// `start`.
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<Attr<i32>>,
    /// `<Item>` elements (type definitions only).
    #[serde(rename = "Item", default, skip_serializing_if = "Vec::is_empty")]
    pub items: Vec<EnumerationItem>,
}

/// `<Item>` of an enumeration type.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EnumerationItem {
    /// `name` (read as empty when missing: an importer exchanges the value).
    #[serde(rename = "@name", default)]
    pub name: String,
    /// `value`.
    #[serde(rename = "@value", default)]
    pub value: Attr<i32>,
    /// `description`.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
}
