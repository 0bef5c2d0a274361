//! [`Spec`]: one field's `#[fmi(...)]` attributes as data, and [`VarError`], what reading a
//! field can report.

use std::borrow::Cow;

use crate::variable::{Causality, Initial, VarType, Variability};

/// The role of a variable; with its type it gives causality, variability and initial.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Set by the user before initialization ends (tunable: also between steps).
    Parameter,
    /// Computed by the model during initialization.
    CalculatedParameter,
    /// Set by the master before each step.
    Input,
    /// Computed by the model for the master.
    Output,
    /// Computed by the model, readable for inspection.
    Local,
}

impl Kind {
    /// Causality, variability and initial of a variable of this kind and type.
    pub(crate) fn attributes(
        self,
        ty: VarType,
        tunable: bool,
    ) -> (Causality, Variability, Option<Initial>) {
        let changing = if ty == VarType::Real {
            Variability::Continuous
        } else {
            Variability::Discrete
        };
        match self {
            Kind::Parameter if tunable => (
                Causality::Parameter,
                Variability::Tunable,
                Some(Initial::Exact),
            ),
            Kind::Parameter => (
                Causality::Parameter,
                Variability::Fixed,
                Some(Initial::Exact),
            ),
            Kind::CalculatedParameter => (
                Causality::CalculatedParameter,
                Variability::Fixed,
                Some(Initial::Calculated),
            ),
            Kind::Input => (Causality::Input, changing, None),
            Kind::Output => (Causality::Output, changing, Some(Initial::Calculated)),
            Kind::Local => (Causality::Local, changing, Some(Initial::Calculated)),
        }
    }

    /// Whether variables of this kind carry a start value.
    pub(crate) fn has_start(self) -> bool {
        matches!(self, Kind::Parameter | Kind::Input)
    }

    /// The word messages use ("parameter speed: ...").
    pub fn word(self) -> &'static str {
        match self {
            Kind::Parameter => "parameter",
            Kind::CalculatedParameter => "calculated parameter",
            Kind::Input => "input",
            Kind::Output => "output",
            Kind::Local => "local variable",
        }
    }
}

/// (name, unit, description) of one element of a table-named array field.
pub type Named = (&'static str, &'static str, &'static str);

/// One field's attributes, as `#[derive(Variables)]` writes them (a `const` per field).
///
/// For an array field the element lists (`suffixes`, `names`, `table`, `units`,
/// `descriptions`) are empty or hold one entry per element; `{i}` in `description` stands for
/// the element's label (its 1-based index or its suffix).
#[derive(Clone, Copy, Debug)]
pub struct Spec {
    /// The variable's name; an array's elements are `name_<label>`.
    pub name: &'static str,
    /// The role of the field's variables.
    pub kind: Kind,
    /// Unit of a Real (a symbol of [`crate::units`]).
    pub unit: Option<&'static str>,
    /// One line for users.
    pub description: &'static str,
    /// Element labels instead of 1..N (`kp_B_x` .. `kp_B_zeta`).
    pub suffixes: &'static [&'static str],
    /// Element names instead of `name_<label>`.
    pub names: &'static [&'static str],
    /// Element names, units and descriptions from a shared table (the interface's poses).
    pub table: &'static [Named],
    /// Element units instead of `unit`.
    pub units: &'static [&'static str],
    /// Element descriptions instead of `description`.
    pub descriptions: &'static [&'static str],
    /// Inclusive range of a Real parameter or input; the layer refuses values outside it.
    pub range: Option<(f64, f64)>,
    /// A parameter the master may change between steps.
    pub tunable: bool,
    /// For outputs: the inputs they depend on within one instant, by variable name or by the
    /// name of an input field (all of its variables).
    pub depends: &'static [&'static str],
}

impl Spec {
    /// A field with no attributes but its name and kind (the base of the derive's constants).
    pub const fn new(name: &'static str, kind: Kind) -> Self {
        Spec {
            name,
            kind,
            unit: None,
            description: "",
            suffixes: &[],
            names: &[],
            table: &[],
            units: &[],
            descriptions: &[],
            range: None,
            tunable: false,
            depends: &[],
        }
    }

    /// The label of element `i`: its suffix, or its 1-based index.
    pub fn label(&self, i: usize) -> Cow<'static, str> {
        match self.suffixes.get(i) {
            Some(s) => Cow::Borrowed(s),
            None => Cow::Owned((i + 1).to_string()),
        }
    }

    /// Name, unit and description of the variable of element `element` (`None`: the field
    /// itself is one variable), `label` standing for `{i}` when it is not an element.
    pub(crate) fn resolve(
        &self,
        element: Option<usize>,
        label: Option<&str>,
    ) -> (String, Option<&'static str>, String) {
        let Some(i) = element else {
            let description = match label {
                Some(l) => self.description.replace("{i}", l),
                None => self.description.to_string(),
            };
            return (self.name.to_string(), self.unit, description);
        };
        if let Some(&(name, unit, description)) = self.table.get(i) {
            return (name.to_string(), Some(unit), description.to_string());
        }
        let label = self.label(i);
        let name = match self.names.get(i) {
            Some(n) => n.to_string(),
            None => format!("{}_{label}", self.name),
        };
        let unit = self.units.get(i).copied().or(self.unit);
        let description = match self.descriptions.get(i) {
            Some(d) => d.to_string(),
            None => self.description.replace("{i}", &label),
        };
        (name, unit, description)
    }

    /// The name of element `element`, for messages.
    pub(crate) fn element_name(&self, element: Option<usize>) -> String {
        self.resolve(element, None).0
    }
}

/// What reading a field from the value store can find wrong, naming the variable.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{kind} {name}: {problem}")]
pub struct VarError {
    /// "parameter", "input", ...
    pub kind: &'static str,
    /// The variable's name.
    pub name: String,
    /// What is wrong with its value.
    pub problem: Problem,
}

/// The value's fault.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Problem {
    /// A text that names none of the choices.
    #[error("`{text}` is not one of {choices}")]
    NotAChoice {
        /// The text.
        text: String,
        /// The accepted names.
        choices: &'static str,
    },
    /// A Real outside its declared range.
    #[error("{value} is outside its range [{min}, {max}]")]
    OutOfRange {
        /// The value.
        value: f64,
        /// Lower bound.
        min: f64,
        /// Upper bound.
        max: f64,
    },
}

impl VarError {
    /// A text that is none of `choices`, before it is attributed to a variable.
    pub(crate) fn not_a_choice(text: &str, choices: &'static str) -> Self {
        Self::anonymous(Problem::NotAChoice {
            text: text.to_string(),
            choices,
        })
    }

    /// A value outside `[min, max]`, before it is attributed to a variable.
    pub(crate) fn out_of_range(value: f64, min: f64, max: f64) -> Self {
        Self::anonymous(Problem::OutOfRange { value, min, max })
    }

    fn anonymous(problem: Problem) -> Self {
        VarError {
            kind: "variable",
            name: String::new(),
            problem,
        }
    }

    /// Attributes the error to element `element` of the field `spec`, unless a nested field
    /// already did.
    pub fn at(mut self, spec: &'static Spec, element: Option<usize>) -> Self {
        if self.name.is_empty() {
            self.kind = spec.kind.word();
            self.name = spec.element_name(element);
        }
        self
    }
}

impl From<VarError> for crate::model::ModelError {
    fn from(e: VarError) -> Self {
        crate::model::ModelError::new(e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GAIN: Spec = Spec {
        unit: Some("N/m"),
        description: "gain for {i}",
        suffixes: &["x", "y"],
        units: &["N/m", "N.m/rad"],
        ..Spec::new("kp", Kind::Parameter)
    };

    #[test]
    fn elements_take_their_suffix_unit_and_label() {
        assert_eq!(
            GAIN.resolve(Some(1), None),
            (
                "kp_y".to_string(),
                Some("N.m/rad"),
                "gain for y".to_string()
            )
        );
        let plain = Spec {
            description: "drum {i} angle",
            ..Spec::new("phi_m", Kind::Input)
        };
        assert_eq!(plain.resolve(Some(3), None).0, "phi_m_4");
        assert_eq!(plain.resolve(Some(3), None).2, "drum 4 angle");
        assert_eq!(plain.resolve(None, Some("2")).2, "drum 2 angle");
    }

    #[test]
    fn errors_name_the_first_variable_they_are_attributed_to() {
        let e = VarError::out_of_range(2.0, 0.0, 1.0).at(&GAIN, Some(0));
        assert_eq!(
            e.to_string(),
            "parameter kp_x: 2 is outside its range [0, 1]"
        );
        static OUTER: Spec = Spec::new("outer", Kind::Input);
        assert_eq!(e.clone().at(&OUTER, None), e);
    }
}
