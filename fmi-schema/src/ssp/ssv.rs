//! `<ssv:ParameterSet>`: named parameter values, in a `.ssv` file or inline in a binding.

use serde::{Deserialize, Serialize};

use crate::attr::Attr;
use crate::xml::{self, ReadError, WriteError};

/// The root of a `.ssv` file.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ParameterSet {
    /// `version`: "1.0".
    #[serde(rename = "@version", default, skip_serializing_if = "Option::is_none")]
    pub version: Option<String>,
    /// `name`.
    #[serde(rename = "@name", default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The `ssv:` namespace declaration.
    #[serde(
        rename = "@xmlns:ssv",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub xmlns_ssv: Option<String>,
    /// The `ssc:` namespace declaration.
    #[serde(
        rename = "@xmlns:ssc",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub xmlns_ssc: Option<String>,
    /// `<ssv:Parameters>`.
    #[serde(
        rename(serialize = "ssv:Parameters", deserialize = "Parameters"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub parameters: Option<Parameters>,
}

impl ParameterSet {
    /// The document's text, with the XML declaration.
    pub fn to_xml(&self) -> Result<String, WriteError> {
        xml::write("ssv:ParameterSet", self)
    }

    /// Reads a `.ssv` file.
    pub fn from_xml(text: &str) -> Result<Self, ReadError> {
        xml::read(text)
    }
}

/// `<ssv:Parameters>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    /// `<ssv:Parameter>` elements.
    #[serde(
        rename(serialize = "ssv:Parameter", deserialize = "Parameter"),
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub parameters: Vec<Parameter>,
}

/// `<ssv:Parameter>`: a name and one value element.
///
/// As for FMI variables, the value elements are options so that a reader can name a
/// parameter with none or several ([`Parameter::value`]).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Parameter {
    /// `name`: the variable's name (after the binding's prefix).
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// `<ssv:Real>`.
    #[serde(
        rename(serialize = "ssv:Real", deserialize = "Real"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub real: Option<RealValue>,
    /// `<ssv:Integer>`.
    #[serde(
        rename(serialize = "ssv:Integer", deserialize = "Integer"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub integer: Option<IntegerValue>,
    /// `<ssv:Boolean>`.
    #[serde(
        rename(serialize = "ssv:Boolean", deserialize = "Boolean"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub boolean: Option<BooleanValue>,
    /// `<ssv:String>`.
    #[serde(
        rename(serialize = "ssv:String", deserialize = "String"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub string: Option<StringValue>,
    /// `<ssv:Enumeration>`.
    #[serde(
        rename(serialize = "ssv:Enumeration", deserialize = "Enumeration"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub enumeration: Option<EnumerationValue>,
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

/// The value element of a parameter, borrowed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParameterValue<'a> {
    /// `<ssv:Real>`.
    Real(&'a RealValue),
    /// `<ssv:Integer>`.
    Integer(&'a IntegerValue),
    /// `<ssv:Boolean>`.
    Boolean(&'a BooleanValue),
    /// `<ssv:String>`.
    String(&'a StringValue),
    /// `<ssv:Enumeration>`.
    Enumeration(&'a EnumerationValue),
}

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
        let mut present = all.into_iter().flatten();
        match (present.next(), present.next()) {
            (Some(v), None) => Ok(v),
            (None, _) => Err(ValueElementError::Missing),
            (Some(_), Some(_)) => Err(ValueElementError::Several),
        }
    }
}

/// `<ssv:Real>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RealValue {
    /// `value`.
    #[serde(rename = "@value")]
    pub value: Attr<f64>,
    /// `unit`.
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
}

/// `<ssv:Integer>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct IntegerValue {
    /// `value`.
    #[serde(rename = "@value")]
    pub value: Attr<i32>,
}

/// `<ssv:Boolean>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BooleanValue {
    /// `value`.
    #[serde(rename = "@value")]
    pub value: Attr<bool>,
}

/// `<ssv:String>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StringValue {
    /// `value`.
    #[serde(rename = "@value")]
    pub value: String,
}

/// `<ssv:Enumeration>`: SSP 1.0 gives the item's name; some tools write its integer.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EnumerationValue {
    /// `value`.
    #[serde(rename = "@value")]
    pub value: String,
    /// `name`: the enumeration type's name.
    #[serde(rename = "@name", default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
}
