//! `<ssd:Connectors>` and `<ssd:Connections>`: the variables a component shows the system, and
//! which output feeds which input.

use crate::attr::Attr;

element! {
    /// `<ssd:Connectors>`.
    pub struct Connectors {
        /// `<ssd:Connector>` elements.
        "ssd:Connector" | "Connector" connectors: Vec<Connector>,
    }

    /// `<ssd:Connector>`: one variable of a component, with its type element.
    pub struct Connector {
        /// `name`: the FMU variable's name (read as empty when missing: a master connects by
        /// the connections' names, not the connectors').
        #[serde(default)]
        "@name" name: String,
        /// `kind`: input, output, parameter, calculatedParameter, inout (read as empty when
        /// missing, as above).
        #[serde(default)]
        "@kind" kind: String,
        /// `description`.
        "@description" description: Option<String>,
        /// `<ssc:Real>`.
        "ssc:Real" | "Real" real: Option<ConnectorReal>,
        /// `<ssc:Integer>`.
        "ssc:Integer" | "Integer" integer: Option<ConnectorType>,
        /// `<ssc:Boolean>`.
        "ssc:Boolean" | "Boolean" boolean: Option<ConnectorType>,
        /// `<ssc:String>`.
        "ssc:String" | "String" string: Option<ConnectorType>,
        /// `<ssc:Enumeration>`.
        "ssc:Enumeration" | "Enumeration" enumeration: Option<ConnectorEnumeration>,
    }

    /// `<ssc:Real>` of a connector.
    pub struct ConnectorReal {
        /// `unit`.
        "@unit" unit: Option<String>,
    }

    /// `<ssc:Integer>`, `<ssc:Boolean>` or `<ssc:String>` of a connector: the type alone.
    pub struct ConnectorType {}

    /// `<ssc:Enumeration>` of a connector.
    pub struct ConnectorEnumeration {
        /// `name`: the enumeration type's name.
        "@name" name: Option<String>,
    }

    /// `<ssd:Connections>`.
    pub struct Connections {
        /// `<ssd:Connection>` elements.
        "ssd:Connection" | "Connection" connections: Vec<Connection>,
    }

    /// `<ssd:Connection>`: from one connector to another; an absent element is the system.
    pub struct Connection {
        /// `startElement`.
        "@startElement" start_element: Option<String>,
        /// `startConnector`.
        "@startConnector" start_connector: String,
        /// `endElement`.
        "@endElement" end_element: Option<String>,
        /// `endConnector`.
        "@endConnector" end_connector: String,
        /// `suppressUnitConversion`.
        "@suppressUnitConversion" suppress_unit_conversion: Option<Attr<bool>>,
        /// `<ssc:LinearTransformation>`.
        "ssc:LinearTransformation" | "LinearTransformation"
            linear_transformation: Option<LinearTransformation>,
    }

    /// `<ssc:LinearTransformation>`: end = factor * start + offset.
    pub struct LinearTransformation {
        /// `factor` (default 1).
        "@factor" factor: Option<Attr<f64>>,
        /// `offset` (default 0).
        "@offset" offset: Option<Attr<f64>>,
    }
}
