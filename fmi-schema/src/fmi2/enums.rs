//! The enumerations of FMI 2.0: the attribute values of a variable, its base type, and the
//! status and type codes of the C API.

use std::fmt;

use crate::attr::AttrValue;

/// Implements `as_str`, `parse`, `Display` and [`AttrValue`] from one table of names.
macro_rules! named {
    ($ty:ident, $expected:literal, { $($variant:ident = $name:literal),* $(,)? }) => {
        impl $ty {
            /// Every value, in the standard's order.
            pub const ALL: &'static [$ty] = &[$($ty::$variant),*];

            /// The name the model description writes.
            pub fn as_str(self) -> &'static str {
                match self {
                    $($ty::$variant => $name),*
                }
            }

            /// The value of a model description's name.
            pub fn parse(name: &str) -> Option<Self> {
                match name {
                    $($name => Some($ty::$variant),)*
                    _ => None,
                }
            }
        }

        impl fmt::Display for $ty {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.as_str())
            }
        }

        impl AttrValue for $ty {
            const EXPECTED: &'static str = $expected;
            fn to_text(&self) -> String {
                self.as_str().to_string()
            }
            fn from_text(text: &str) -> Option<Self> {
                $ty::parse(text.trim())
            }
        }
    };
}

/// `causality` (FMI 2.0, 2.2.7): who computes the variable and who may set it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    /// Set by the user before or during initialization; constant afterwards unless tunable.
    Parameter,
    /// Computed by the FMU from parameters during initialization.
    CalculatedParameter,
    /// Set by the master before each step.
    Input,
    /// Read by the master after each step.
    Output,
    /// Internal value, readable for inspection (the default when the attribute is absent).
    Local,
    /// The independent variable, time.
    Independent,
}

named!(Causality, "one of parameter, calculatedParameter, input, output, local, independent", {
    Parameter = "parameter",
    CalculatedParameter = "calculatedParameter",
    Input = "input",
    Output = "output",
    Local = "local",
    Independent = "independent",
});

/// `variability`: when the value may change.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialization.
    Fixed,
    /// May be changed between steps (parameters only).
    Tunable,
    /// Changes only at communication points (the default of non-Real variables).
    Discrete,
    /// A Real that changes continuously (the default of Real variables).
    Continuous,
}

named!(Variability, "one of constant, fixed, tunable, discrete, continuous", {
    Constant = "constant",
    Fixed = "fixed",
    Tunable = "tunable",
    Discrete = "discrete",
    Continuous = "continuous",
});

/// `initial`: whether the start value is the initial value, a guess, or absent.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    /// The start value is the initial value.
    Exact,
    /// The start value is a guess the FMU may change during initialization.
    Approx,
    /// Computed during initialization; no start value.
    Calculated,
}

named!(Initial, "one of exact, approx, calculated", {
    Exact = "exact",
    Approx = "approx",
    Calculated = "calculated",
});

/// The four types of the C API; an `Enumeration` variable travels as an Integer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BaseType {
    /// `fmi2Real` (double).
    Real,
    /// `fmi2Integer` (int).
    Integer,
    /// `fmi2Boolean` (int, 0 or 1).
    Boolean,
    /// `fmi2String` (NUL-terminated text).
    String,
}

named!(BaseType, "one of Real, Integer, Boolean, String", {
    Real = "Real",
    Integer = "Integer",
    Boolean = "Boolean",
    String = "String",
});

/// `fmi2Status`, the result of every C function; ordered from best to worst.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    /// `fmi2OK`.
    Ok = 0,
    /// `fmi2Warning`: done, with something to report.
    Warning = 1,
    /// `fmi2Discard`: the step was not done, the master may retry with a shorter one.
    Discard = 2,
    /// `fmi2Error`: this call failed.
    Error = 3,
    /// `fmi2Fatal`: the instance is unusable.
    Fatal = 4,
    /// `fmi2Pending`: an asynchronous step is still running.
    Pending = 5,
}

impl Status {
    /// The status of a C return code, `None` for codes FMI 2.0 does not define.
    pub fn from_code(code: i32) -> Option<Self> {
        Some(match code {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            _ => return None,
        })
    }
}

/// `fmi2Type`, the kind of instance `fmi2Instantiate` is asked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FmuType {
    /// `fmi2ModelExchange`.
    ModelExchange = 0,
    /// `fmi2CoSimulation`.
    CoSimulation = 1,
}

/// `fmi2StatusKind`, what `fmi2Get*Status` asks about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StatusKind {
    /// `fmi2DoStepStatus`.
    DoStepStatus = 0,
    /// `fmi2PendingStatus`.
    PendingStatus = 1,
    /// `fmi2LastSuccessfulTime`.
    LastSuccessfulTime = 2,
    /// `fmi2Terminated`.
    Terminated = 3,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_reads_back() {
        for c in Causality::ALL {
            assert_eq!(Causality::parse(c.as_str()), Some(*c));
        }
        for v in Variability::ALL {
            assert_eq!(Variability::from_text(&v.to_text()), Some(*v));
        }
        for i in Initial::ALL {
            assert_eq!(Initial::parse(i.as_str()), Some(*i));
        }
        assert_eq!(Causality::parse("Input"), None);
    }

    #[test]
    fn status_codes_are_the_c_values() {
        for code in 0..6 {
            assert_eq!(Status::from_code(code).map(|s| s as i32), Some(code));
        }
        assert_eq!(Status::from_code(6), None);
        assert!(Status::Warning < Status::Error);
    }
}
