//! `<ssv:ParameterSet>`: named parameter values, in a `.ssv` file or inline in a binding.

use crate::attr::Attr;
use crate::element::{exactly_one, OfType};

element! {
    /// The root of a `.ssv` file.
    pub struct ParameterSet {
        /// `version`: "1.0".
        "@version" version: Option<String>,
        /// `name`.
        "@name" name: Option<String>,
        /// The `ssv:` namespace declaration.
        "@xmlns:ssv" xmlns_ssv: Option<String>,
        /// The `ssc:` namespace declaration.
        "@xmlns:ssc" xmlns_ssc: Option<String>,
        /// `<ssv:Parameters>`.
        "ssv:Parameters" | "Parameters" parameters: Option<Parameters>,
    }
}

document!(ParameterSet, "ssv:ParameterSet", "a `.ssv` file");

element! {
    /// `<ssv:Parameters>`.
    pub struct Parameters {
        /// `<ssv:Parameter>` elements.
        "ssv:Parameter" | "Parameter" parameters: Vec<Parameter>,
    }

    /// `<ssv:Parameter>`: a name and one value element.
    ///
    /// As for FMI variables, the value elements are options so that a reader can name a
    /// parameter with none or several ([`Parameter::value`]).
    pub struct Parameter {
        /// `name`: the variable's name (after the binding's prefix).
        "@name" name: String,
        /// `description`.
        "@description" description: Option<String>,
        /// `<ssv:Real>`.
        "ssv:Real" | "Real" real: Option<RealValue>,
        /// `<ssv:Integer>`.
        "ssv:Integer" | "Integer" integer: Option<IntegerValue>,
        /// `<ssv:Boolean>`.
        "ssv:Boolean" | "Boolean" boolean: Option<BooleanValue>,
        /// `<ssv:String>`.
        "ssv:String" | "String" string: Option<StringValue>,
        /// `<ssv:Enumeration>`.
        "ssv:Enumeration" | "Enumeration" enumeration: Option<EnumerationValue>,
    }
}

/// A parameter without exactly one value element.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ValueElementError {
    /// None of Real, Integer, Boolean, String, Enumeration.
    #[error("no value element (Real, Integer, Boolean, String, Enumeration)")]
    Missing,
    /// More than one.
    #[error("more than one value element")]
    Several,
}

/// The value element of a parameter, borrowed (SSP's value types are FMI 2.0's).
pub type ParameterValue<'a> = OfType<
    &'a RealValue,
    &'a IntegerValue,
    &'a BooleanValue,
    &'a StringValue,
    &'a EnumerationValue,
>;

impl ParameterValue<'_> {
    /// The `value` attribute as written.
    pub fn text(&self) -> &str {
        match self {
            ParameterValue::Real(v) => v.value.text(),
            ParameterValue::Integer(v) => v.value.text(),
            ParameterValue::Boolean(v) => v.value.text(),
            ParameterValue::String(v) => &v.value,
            ParameterValue::Enumeration(v) => &v.value,
        }
    }
}

impl Parameter {
    /// A Real parameter.
    pub fn real(name: &str, value: f64) -> Self {
        Parameter {
            name: name.to_string(),
            real: Some(RealValue {
                value: Attr::new(value),
                unit: None,
            }),
            ..Parameter::default()
        }
    }

    /// An Integer parameter.
    pub fn integer(name: &str, value: i32) -> Self {
        Parameter {
            name: name.to_string(),
            integer: Some(IntegerValue {
                value: Attr::new(value),
            }),
            ..Parameter::default()
        }
    }

    /// A Boolean parameter.
    pub fn boolean(name: &str, value: bool) -> Self {
        Parameter {
            name: name.to_string(),
            boolean: Some(BooleanValue {
                value: Attr::new(value),
            }),
            ..Parameter::default()
        }
    }

    /// A String parameter.
    pub fn string(name: &str, value: &str) -> Self {
        Parameter {
            name: name.to_string(),
            string: Some(StringValue {
                value: value.to_string(),
            }),
            ..Parameter::default()
        }
    }

    /// The parameter's one value element.
    pub fn value(&self) -> Result<ParameterValue<'_>, ValueElementError> {
        let all = [
            self.real.as_ref().map(ParameterValue::Real),
            self.integer.as_ref().map(ParameterValue::Integer),
            self.boolean.as_ref().map(ParameterValue::Boolean),
            self.string.as_ref().map(ParameterValue::String),
            self.enumeration.as_ref().map(ParameterValue::Enumeration),
        ];
        exactly_one(all, ValueElementError::Missing, ValueElementError::Several)
    }
}

element! {
    /// `<ssv:Real>`.
    pub struct RealValue {
        /// `value`.
        "@value" value: Attr<f64>,
        /// `unit`.
        "@unit" unit: Option<String>,
    }

    /// `<ssv:Integer>`.
    pub struct IntegerValue {
        /// `value`.
        "@value" value: Attr<i32>,
    }

    /// `<ssv:Boolean>`.
    pub struct BooleanValue {
        /// `value`.
        "@value" value: Attr<bool>,
    }

    /// `<ssv:String>`.
    pub struct StringValue {
        /// `value`.
        "@value" value: String,
    }

    /// `<ssv:Enumeration>`: SSP 1.0 gives the item's name; some tools write its integer.
    pub struct EnumerationValue {
        /// `value`.
        "@value" value: String,
        /// `name`: the enumeration type's name.
        "@name" name: Option<String>,
    }
}
