//! The values the master moves: names as written in the system description, typed parameter
//! values, and the per-slave port arrays the stepping loop copies between.

use super::description::VarType;

/// `component.variable`, as written in an SSP connection or a `--param`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct VarRef {
    /// The component (SSP element) name.
    pub component: String,
    /// The variable (connector) name.
    pub variable: String,
}

impl VarRef {
    /// `component.variable`.
    pub fn new(component: &str, variable: &str) -> Self {
        VarRef {
            component: component.to_string(),
            variable: variable.to_string(),
        }
    }
}

/// A connection from an output to an input.
#[derive(Debug, Clone)]
pub struct Connection {
    /// The output end.
    pub from: VarRef,
    /// The input end.
    pub to: VarRef,
}

/// A parameter or start value to set before initialization.
#[derive(Debug, Clone)]
pub struct ParamSetting {
    /// The variable to set.
    pub target: VarRef,
    /// The value as text; parsed as the variable's type.
    pub value: String,
    /// The type declared where the value was written (SSV), checked against the variable's.
    pub declared: Option<VarType>,
    /// Where the value came from, for error messages (file and element, or the flag).
    pub origin: String,
}

impl ParamSetting {
    /// A value written without a type (a command-line flag): it is read as the variable's.
    pub fn untyped(target: VarRef, value: &str, origin: &str) -> Self {
        ParamSetting {
            target,
            value: value.to_string(),
            declared: None,
            origin: origin.to_string(),
        }
    }
}

/// A typed value to set.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// fmi2Real.
    Real(f64),
    /// fmi2Integer or an enumeration.
    Integer(i32),
    /// fmi2Boolean.
    Boolean(bool),
    /// fmi2String.
    String(String),
}

/// Values exchanged with one slave, grouped by FMI type so each group is one get or set call.
#[derive(Debug, Default, Clone)]
pub struct Ports {
    /// Value references of the Real variables.
    pub real_vrs: Vec<u32>,
    /// Their current values.
    pub real: Vec<f64>,
    /// Their names.
    pub real_names: Vec<String>,
    /// Value references of Integer and Enumeration variables.
    pub int_vrs: Vec<u32>,
    /// Their current values.
    pub int: Vec<i32>,
    /// Their names.
    pub int_names: Vec<String>,
    /// Value references of Boolean variables.
    pub bool_vrs: Vec<u32>,
    /// Their current values (0 or 1).
    pub bool: Vec<i32>,
    /// Their names.
    pub bool_names: Vec<String>,
}
