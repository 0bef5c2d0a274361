//! The master's error taxonomy, in one place as libcosim keeps it: configuration errors are the
//! user's input (exit code 2), run errors happen while simulating (results so far are kept).

use super::slave::SlaveError;

/// A system that cannot be assembled: a connection or parameter does not match the models.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// A connection or parameter names a component that is not in the system.
    #[error("{context}: no component named '{component}'")]
    UnknownComponent {
        /// The component name as written.
        component: String,
        /// Where it was written (the connection or parameter).
        context: String,
    },
    /// A connection or parameter names a variable the component's FMU does not have.
    #[error("{context}: component '{component}' has no variable '{variable}'")]
    UnknownVariable {
        /// The component.
        component: String,
        /// The variable name as written.
        variable: String,
        /// Where it was written.
        context: String,
    },
    /// A connection does not go from an output to an input, or a parameter is not settable.
    #[error("{context}: {component}.{variable} has causality {found}, expected {expected}")]
    Causality {
        /// The component.
        component: String,
        /// The variable.
        variable: String,
        /// Its causality.
        found: String,
        /// What the context needs.
        expected: &'static str,
        /// Where it was written.
        context: String,
    },
    /// The two ends of a connection, or a parameter value, have different types.
    #[error("{context}: type mismatch, {left} vs {right}")]
    TypeMismatch {
        /// One side's type.
        left: String,
        /// The other side's type.
        right: String,
        /// Where it was written.
        context: String,
    },
    /// An input is the end of more than one connection.
    #[error("{context}: input {component}.{variable} is already connected")]
    InputConnectedTwice {
        /// The component.
        component: String,
        /// The input.
        variable: String,
        /// The second connection.
        context: String,
    },
    /// A parameter value does not parse as the variable's type.
    #[error("{context}: '{value}' is not a valid {ty} for {component}.{variable}")]
    BadValue {
        /// The component.
        component: String,
        /// The variable.
        variable: String,
        /// Its type.
        ty: String,
        /// The text that did not parse.
        value: String,
        /// Where it was written.
        context: String,
    },
    /// Direct feedthrough forms a cycle: no evaluation order exists.
    #[error("algebraic loop: {cycle}")]
    AlgebraicLoop {
        /// The variables on the cycle, e.g. "a.y -> b.u -> b.y -> a.u -> a.y".
        cycle: String,
    },
    /// A second instance of an FMU that allows only one per process.
    #[error("component '{component}': {fmu} can be instantiated only once per process")]
    SingleInstance {
        /// The component that would be the second instance.
        component: String,
        /// The FMU.
        fmu: std::path::PathBuf,
    },
    /// Step, start or stop time are not a valid fixed-step experiment.
    #[error("invalid experiment: {0}")]
    Experiment(String),
}

/// Why a run stopped before its stop time. The observers have flushed everything recorded.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// A slave call returned fmi2Discard, fmi2Error, fmi2Fatal or fmi2Pending.
    #[error("component '{component}' at t = {time} s: {cause}")]
    Slave {
        /// The component whose call failed.
        component: String,
        /// The communication point at which it failed.
        time: f64,
        /// The call and status.
        cause: SlaveError,
    },
    /// An output became NaN or infinite.
    #[error("component '{component}' at t = {time} s: output {variable} is {value}")]
    NonFinite {
        /// The component.
        component: String,
        /// The output.
        variable: String,
        /// The communication point.
        time: f64,
        /// The value (NaN or +-inf).
        value: f64,
    },
    /// The user pressed Ctrl-C.
    #[error("interrupted at t = {time} s")]
    Interrupted {
        /// The last communication point reached.
        time: f64,
    },
    /// An observer could not write its output.
    #[error("writing results: {0}")]
    Observer(#[from] std::io::Error),
}
