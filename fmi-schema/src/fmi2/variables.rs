//! `<ModelVariables>`: the scalar variables and their type elements.

use std::fmt;

use super::enums::{BaseType, Causality, Initial, Variability};
use crate::attr::Attr;
use crate::element::{exactly_one, OfType};

element! {
    /// `<ModelVariables>`; a variable's 1-based position here is its ModelStructure index.
    pub struct ModelVariables {
        /// `<ScalarVariable>` elements, in document order.
        "ScalarVariable" variables: Vec<ScalarVariable>,
    }

    /// `<ScalarVariable>`: one variable and its one type element.
    ///
    /// The five type elements are five options rather than one enum so that a reader can
    /// report a variable with none or several by name ([`ScalarVariable::type_element`]); a
    /// writer sets exactly one.
    pub struct ScalarVariable {
        /// `name`, unique in the FMU.
        "@name" name: String,
        /// `valueReference`, the handle of every get/set call.
        "@valueReference" value_reference: Attr<u32>,
        /// `description`.
        "@description" description: Option<String>,
        /// `causality` (absent: local).
        "@causality" causality: Option<Attr<Causality>>,
        /// `variability` (absent: continuous for Real, discrete otherwise).
        "@variability" variability: Option<Attr<Variability>>,
        /// `initial` (absent: the default the standard's table gives for the causality).
        "@initial" initial: Option<Attr<Initial>>,
        /// `canHandleMultipleSetPerTimeInstant` (model exchange).
        "@canHandleMultipleSetPerTimeInstant"
            can_handle_multiple_set_per_time_instant: Option<Attr<bool>>,
        /// `<Real>`.
        "Real" real: Option<Real>,
        /// `<Integer>`.
        "Integer" integer: Option<Integer>,
        /// `<Boolean>`.
        "Boolean" boolean: Option<Boolean>,
        /// `<String>`.
        "String" string: Option<StringType>,
        /// `<Enumeration>`.
        "Enumeration" enumeration: Option<EnumerationType>,
    }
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
pub type TypeElement<'a> =
    OfType<&'a Real, &'a Integer, &'a Boolean, &'a StringType, &'a EnumerationType>;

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
        exactly_one(all, TypeElementError::Missing, TypeElementError::Several)
    }
}

impl TypeElement<'_> {
    /// The element's name.
    pub fn name(&self) -> &'static str {
        self.kind().as_str()
    }

    /// The C API type the value travels as (an enumeration as an Integer).
    pub fn base_type(&self) -> BaseType {
        self.kind().base_type()
    }

    /// The `start` attribute as written.
    pub fn start(&self) -> Option<&str> {
        self.declared_type_and_start().1
    }

    /// The `declaredType` attribute.
    pub fn declared_type(&self) -> Option<&str> {
        self.declared_type_and_start().0
    }

    /// The two attributes every type element has, `start` as written.
    fn declared_type_and_start(&self) -> (Option<&str>, Option<&str>) {
        fn text<T>(a: &Option<Attr<T>>) -> Option<&str> {
            a.as_ref().map(Attr::text)
        }
        match self {
            TypeElement::Real(t) => (t.declared_type.as_deref(), text(&t.start)),
            TypeElement::Integer(t) => (t.declared_type.as_deref(), text(&t.start)),
            TypeElement::Boolean(t) => (t.declared_type.as_deref(), text(&t.start)),
            TypeElement::String(t) => (t.declared_type.as_deref(), t.start.as_deref()),
            TypeElement::Enumeration(t) => (t.declared_type.as_deref(), text(&t.start)),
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

element! {
    /// `<Real>`.
    pub struct Real {
        /// `declaredType`: a SimpleType's name.
        "@declaredType" declared_type: Option<String>,
        /// `quantity`.
        "@quantity" quantity: Option<String>,
        /// `unit`: a UnitDefinitions unit's name.
        "@unit" unit: Option<String>,
        /// `displayUnit`.
        "@displayUnit" display_unit: Option<String>,
        /// `relativeQuantity`.
        "@relativeQuantity" relative_quantity: Option<Attr<bool>>,
        /// `min`.
        "@min" min: Option<Attr<f64>>,
        /// `max`.
        "@max" max: Option<Attr<f64>>,
        /// `nominal`.
        "@nominal" nominal: Option<Attr<f64>>,
        /// `unbounded`.
        "@unbounded" unbounded: Option<Attr<bool>>,
        /// `start`.
        "@start" start: Option<Attr<f64>>,
        /// `derivative`: index of the state this is the derivative of (model exchange).
        "@derivative" derivative: Option<Attr<u32>>,
        /// `reinit` (model exchange).
        "@reinit" reinit: Option<Attr<bool>>,
    }

    /// `<Integer>`.
    pub struct Integer {
        /// `declaredType`.
        "@declaredType" declared_type: Option<String>,
        /// `quantity`.
        "@quantity" quantity: Option<String>,
        /// `min`.
        "@min" min: Option<Attr<i32>>,
        /// `max`.
        "@max" max: Option<Attr<i32>>,
        /// `start`.
        "@start" start: Option<Attr<i32>>,
    }

    /// `<Boolean>`.
    pub struct Boolean {
        /// `declaredType`.
        "@declaredType" declared_type: Option<String>,
        /// `start`.
        "@start" start: Option<Attr<bool>>,
    }

    /// `<String>`.
    pub struct StringType {
        /// `declaredType`.
        "@declaredType" declared_type: Option<String>,
        /// `start`.
        "@start" start: Option<String>,
    }

    /// `<Enumeration>` of a variable, or of a SimpleType with its items.
    pub struct EnumerationType {
        /// `declaredType` (required on a variable).
        "@declaredType" declared_type: Option<String>,
        /// `quantity`.
        "@quantity" quantity: Option<String>,
        /// `min`.
        "@min" min: Option<Attr<i32>>,
        /// `max`.
        "@max" max: Option<Attr<i32>>,
        /// `start`.
        "@start" start: Option<Attr<i32>>,
        /// `<Item>` elements (type definitions only).
        "Item" items: Vec<EnumerationItem>,
    }

    /// `<Item>` of an enumeration type.
    pub struct EnumerationItem {
        /// `name` (read as empty when missing: an importer exchanges the value).
        #[serde(default)]
        "@name" name: String,
        /// `value`.
        #[serde(default)]
        "@value" value: Attr<i32>,
        /// `description`.
        "@description" description: Option<String>,
    }
}
