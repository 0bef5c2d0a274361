//! The enumerations of FMI 2.0: the attribute values of a variable, its base type, and the
//! status and type codes of the C API.

use std::fmt;

use crate::attr::AttrValue;

/// Declares an enumeration whose values have the names the documents write, with `as_str`,
/// `parse`, `Display` and [`AttrValue`] from one table of names.
macro_rules! named {
    (
        $(#[$meta:meta])*
        pub enum $ty:ident {
            $(#[$first_meta:meta])* $first:ident = $first_name:literal,
            $($(#[$variant_meta:meta])* $variant:ident = $name:literal,)*
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $ty {
            $(#[$first_meta])* $first,
            $($(#[$variant_meta])* $variant,)*
        }

        impl $ty {
            /// Every value, in the standard's order.
            pub const ALL: &'static [$ty] = &[$ty::$first, $($ty::$variant),*];

            /// The name the model description writes.
            pub fn as_str(self) -> &'static str {
                match self {
                    $ty::$first => $first_name,
                    $($ty::$variant => $name,)*
                }
            }

            /// The value of a model description's name.
            pub fn parse(name: &str) -> Option<Self> {
                match name {
                    $first_name => Some($ty::$first),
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
            const EXPECTED: &'static str = concat!("one of ", $first_name, $(", ", $name),*);
            fn to_text(&self) -> String {
                self.as_str().to_string()
            }
            fn from_text(text: &str) -> Option<Self> {
                $ty::parse(text.trim())
            }
        }
    };
}

named! {
    /// `causality` (FMI 2.0, 2.2.7): who computes the variable and who may set it.
    pub enum Causality {
        /// Set by the user before or during initialization; constant afterwards unless tunable.
        Parameter = "parameter",
        /// Computed by the FMU from parameters during initialization.
        CalculatedParameter = "calculatedParameter",
        /// Set by the master before each step.
        Input = "input",
        /// Read by the master after each step.
        Output = "output",
        /// Internal value, readable for inspection (the default when the attribute is absent).
        Local = "local",
        /// The independent variable, time.
        Independent = "independent",
    }
}

named! {
    /// `variability`: when the value may change.
    pub enum Variability {
        /// Never changes.
        Constant = "constant",
        /// Fixed after initialization.
        Fixed = "fixed",
        /// May be changed between steps (parameters only).
        Tunable = "tunable",
        /// Changes only at communication points (the default of non-Real variables).
        Discrete = "discrete",
        /// A Real that changes continuously (the default of Real variables).
        Continuous = "continuous",
    }
}

named! {
    /// `initial`: whether the start value is the initial value, a guess, or absent.
    pub enum Initial {
        /// The start value is the initial value.
        Exact = "exact",
        /// The start value is a guess the FMU may change during initialization.
        Approx = "approx",
        /// Computed during initialization; no start value.
        Calculated = "calculated",
    }
}

named! {
    /// The five type elements of a variable; the C API knows four types ([`BaseType`]), so an
    /// importer that must tell an enumeration from an integer keeps this one.
    pub enum VariableType {
        /// `<Real>`.
        Real = "Real",
        /// `<Integer>`.
        Integer = "Integer",
        /// `<Boolean>`.
        Boolean = "Boolean",
        /// `<String>`.
        String = "String",
        /// `<Enumeration>`, exchanged as an Integer.
        Enumeration = "Enumeration",
    }
}

impl VariableType {
    /// The C API type a value of this type travels as.
    pub fn base_type(self) -> BaseType {
        match self {
            VariableType::Real => BaseType::Real,
            VariableType::Integer | VariableType::Enumeration => BaseType::Integer,
            VariableType::Boolean => BaseType::Boolean,
            VariableType::String => BaseType::String,
        }
    }
}

named! {
    /// The four types of the C API; an `Enumeration` variable travels as an Integer.
    pub enum BaseType {
        /// `fmi2Real` (double).
        Real = "Real",
        /// `fmi2Integer` (int).
        Integer = "Integer",
        /// `fmi2Boolean` (int, 0 or 1).
        Boolean = "Boolean",
        /// `fmi2String` (NUL-terminated text).
        String = "String",
    }
}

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
    #[inline]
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
        for t in VariableType::ALL {
            assert_eq!(VariableType::parse(t.as_str()), Some(*t));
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
