//! `<ssd:Connectors>` and `<ssd:Connections>`: the variables a component shows the system, and
//! which output feeds which input.

use serde::{Deserialize, Serialize};

use crate::attr::Attr;

/// `<ssd:Connectors>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Connectors {
    /// `<ssd:Connector>` elements.
    #[serde(
        rename(serialize = "ssd:Connector", deserialize = "Connector"),
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub connectors: Vec<Connector>,
}

/// `<ssd:Connector>`: one variable of a component, with its type element.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Connector {
    /// `name`: the FMU variable's name (read as empty when missing: a master connects by the
    /// connections' names, not the connectors').
    #[serde(rename = "@name", default)]
    pub name: String,
    /// `kind`: input, output, parameter, calculatedParameter, inout (read as empty when
    /// missing, as above).
    #[serde(rename = "@kind", default)]
    pub kind: String,
    /// `description`.
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    /// `<ssc:Real>`.
    #[serde(
        rename(serialize = "ssc:Real", deserialize = "Real"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub real: Option<ConnectorReal>,
    /// `<ssc:Integer>`.
    #[serde(
        rename(serialize = "ssc:Integer", deserialize = "Integer"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub integer: Option<ConnectorType>,
    /// `<ssc:Boolean>`.
    #[serde(
        rename(serialize = "ssc:Boolean", deserialize = "Boolean"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub boolean: Option<ConnectorType>,
    /// `<ssc:String>`.
    #[serde(
        rename(serialize = "ssc:String", deserialize = "String"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub string: Option<ConnectorType>,
    /// `<ssc:Enumeration>`.
    #[serde(
        rename(serialize = "ssc:Enumeration", deserialize = "Enumeration"),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub enumeration: Option<ConnectorEnumeration>,
}

/// `<ssc:Real>` of a connector.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ConnectorReal {
    /// `unit`.
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
}

/// `<ssc:Integer>`, `<ssc:Boolean>` or `<ssc:String>` of a connector: the type alone.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ConnectorType {}

/// `<ssc:Enumeration>` of a connector.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ConnectorEnumeration {
    /// `name`: the enumeration type's name.
    #[serde(rename = "@name", default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
}

/// `<ssd:Connections>`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Connections {
    /// `<ssd:Connection>` elements.
    #[serde(
        rename(serialize = "ssd:Connection", deserialize = "Connection"),
        default,
        skip_serializing_if = "Vec::is_empty"
    )]
    pub connections: Vec<Connection>,
}

/// `<ssd:Connection>`: from one connector to another; an absent element is the system.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Connection {
    /// `startElement`.
    #[serde(
        rename = "@startElement",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub start_element: Option<String>,
    /// `startConnector`.
    #[serde(rename = "@startConnector")]
    pub start_connector: String,
    /// `endElement`.
    #[serde(
        rename = "@endElement",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub end_element: Option<String>,
    /// `endConnector`.
    #[serde(rename = "@endConnector")]
    pub end_connector: String,
    /// `suppressUnitConversion`.
    #[serde(
        rename = "@suppressUnitConversion",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub suppress_unit_conversion: Option<Attr<bool>>,
    /// `<ssc:LinearTransformation>`.
    #[serde(
        rename(
            serialize = "ssc:LinearTransformation",
            deserialize = "LinearTransformation"
        ),
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub linear_transformation: Option<LinearTransformation>,
}

/// `<ssc:LinearTransformation>`: end = factor * start + offset.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LinearTransformation {
    /// `factor` (default 1).
    #[serde(rename = "@factor", default, skip_serializing_if = "Option::is_none")]
    pub factor: Option<Attr<f64>>,
    /// `offset` (default 0).
    #[serde(rename = "@offset", default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<Attr<f64>>,
}
