//! [`Declare`]: how a model builds its variable table, with the checks that keep it valid.
//!
//! Models declare their variables through `#[derive(Variables)]` structs ([`crate::fields`]);
//! every mistake a declaration can make (a duplicate name, an unknown unit, a start value
//! outside its range, a dependency on no input) is collected here and reported by
//! [`Declare::finish`], which every instantiation and every test of a table calls.

use std::ops::Range;

use crate::fields::{Kind, Spec, Variables};
use crate::units;
use crate::variable::{Causality, Start, Table, VarType, Variable};

/// A declaration mistake, found when the table is built (tests build every table).
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum DeclareError {
    /// Two variables share a name.
    #[error("variable `{0}` is declared twice")]
    Duplicate(String),
    /// The unit is not in the unit table.
    #[error("variable `{name}`: unit `{unit}` is not in the unit table")]
    UnknownUnit {
        /// Variable name.
        name: String,
        /// Offending unit.
        unit: String,
    },
    /// A dependency declared on a variable that is not an output.
    #[error("variable `{0}`: dependencies must go from an output to inputs")]
    BadDependency(String),
    /// A dependency that names no input.
    #[error(
        "variable `{name}`: depends on `{dependency}`, which names no input declared before it"
    )]
    UnknownDependency {
        /// The output.
        name: String,
        /// The name it gave.
        dependency: String,
    },
    /// Range with min > max or a start value outside it.
    #[error("variable `{0}`: empty range or start value outside its range")]
    BadRange(String),
    /// The model description could not be written (a text XML cannot hold).
    #[error("the model description cannot be written: {0}")]
    Xml(String),
    /// An attribute the variable's kind or type does not allow.
    #[error("variable `{name}`: {why}")]
    Misdeclared {
        /// Variable (or array field) name.
        name: String,
        /// The rule it breaks.
        why: &'static str,
    },
}

/// The spec of a whole struct declared with [`Declare::group`]: its fields carry their own.
static GROUP: Spec = Spec::new("", Kind::Local);

/// Collects the variables of one model. Built anew for every instance and for the XML.
#[derive(Default)]
pub struct Declare {
    vars: Vec<Variable>,
    counts: [usize; 4],
    errors: Vec<DeclareError>,
    /// Labels of the array elements being declared (of structs inside arrays).
    context: Vec<String>,
    /// The variables of every field declared so far, by the field's name.
    fields: Vec<(&'static str, Range<usize>)>,
}

impl Declare {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    /// Declares every field of `G` (a `#[derive(Variables)]` struct) with the start values of
    /// `G::default()`, and returns the handles.
    pub fn group<G: Variables>(&mut self) -> G::Refs {
        G::declare(self, &GROUP, None)
    }

    /// Declares one field: what the derive's code calls for each field, in order.
    pub fn field<T: Variables>(&mut self, spec: &'static Spec, start: Option<&T>) -> T::Refs {
        let first = self.vars.len();
        let refs = T::declare(self, spec, start);
        self.fields.push((spec.name, first..self.vars.len()));
        refs
    }

    pub(crate) fn enter(&mut self, label: impl Into<String>) {
        self.context.push(label.into());
    }

    pub(crate) fn leave(&mut self) {
        self.context.pop();
    }

    /// Records a mistake unless every element list of `spec` fits an array of `n`.
    pub(crate) fn check_elements(&mut self, spec: &Spec, n: usize) {
        let lists = [
            spec.suffixes.len(),
            spec.names.len(),
            spec.table.len(),
            spec.units.len(),
            spec.descriptions.len(),
        ];
        if lists.iter().any(|&len| len != 0 && len != n) {
            self.misdeclared(
                spec.name,
                "an element list's length differs from the array's",
            );
        }
    }

    fn misdeclared(&mut self, name: &str, why: &'static str) {
        self.errors.push(DeclareError::Misdeclared {
            name: name.to_string(),
            why,
        });
    }

    /// Declares one scalar variable of field `spec` (element `element` of an array field).
    pub(crate) fn scalar(
        &mut self,
        spec: &'static Spec,
        element: Option<usize>,
        start: Start,
    ) -> (u32, u32) {
        let (mut name, unit, description) =
            spec.resolve(element, self.context.last().map(String::as_str));
        for label in &self.context {
            name.push('_');
            name.push_str(label);
        }
        let ty = start.var_type();
        let (causality, variability, initial) = spec.kind.attributes(ty, spec.tunable);
        let start = if spec.kind.has_start() {
            if start.is_none() {
                self.misdeclared(&name, "a parameter or input needs a start value");
            }
            start
        } else {
            start.cleared()
        };
        if unit.is_some() && ty != VarType::Real {
            self.misdeclared(&name, "only a Real has a unit");
        }
        if spec.tunable && spec.kind != Kind::Parameter {
            self.misdeclared(&name, "only a parameter can be tunable");
        }
        if self.vars.iter().any(|v| v.name == name) {
            self.errors.push(DeclareError::Duplicate(name.clone()));
        }
        if let Some(u) = unit.filter(|u| units::lookup(u).is_none()) {
            self.errors.push(DeclareError::UnknownUnit {
                name: name.clone(),
                unit: u.to_string(),
            });
        }
        let range = spec
            .range
            .filter(|_| self.range_fits(&name, ty, &start, spec));
        let depends_on = self.dependencies(&name, causality, spec.depends);
        let kind = start.store_index();
        let slot = self.counts[kind];
        self.counts[kind] += 1;
        let vr = self.vars.len() as u32;
        self.vars.push(Variable {
            name,
            description,
            causality,
            variability,
            initial,
            start,
            unit,
            range,
            depends_on,
            slot,
        });
        (vr, slot as u32)
    }

    /// Whether the declared range of `spec` is valid for this variable, recording why not.
    fn range_fits(&mut self, name: &str, ty: VarType, start: &Start, spec: &Spec) -> bool {
        let Some((min, max)) = spec.range else {
            return false;
        };
        if ty != VarType::Real {
            self.misdeclared(name, "only a Real has a range");
            return false;
        }
        let start_ok = match start {
            Start::Real(Some(s)) => (min..=max).contains(s),
            _ => true,
        };
        if min.partial_cmp(&max).is_none_or(|o| o.is_gt()) || !start_ok {
            self.errors.push(DeclareError::BadRange(name.to_string()));
        }
        true
    }

    /// The value references `names` denote: inputs by name, or every variable of an input
    /// field by the field's name.
    fn dependencies(&mut self, name: &str, causality: Causality, names: &[&str]) -> Vec<u32> {
        if names.is_empty() {
            return Vec::new();
        }
        if causality != Causality::Output {
            self.errors
                .push(DeclareError::BadDependency(name.to_string()));
            return Vec::new();
        }
        let is_input = |vr: usize| self.vars[vr].causality == Causality::Input;
        let mut out = Vec::new();
        let mut unknown = None;
        for dep in names {
            let before = out.len();
            for (field, range) in &self.fields {
                if field == dep && range.clone().all(is_input) {
                    out.extend(range.clone().map(|vr| vr as u32));
                }
            }
            let by_name = (0..self.vars.len()).filter(|&vr| self.vars[vr].name == *dep);
            out.extend(by_name.filter(|&vr| is_input(vr)).map(|vr| vr as u32));
            if out.len() == before {
                unknown.get_or_insert(*dep);
            }
        }
        if let Some(dep) = unknown {
            self.errors.push(DeclareError::UnknownDependency {
                name: name.to_string(),
                dependency: dep.to_string(),
            });
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    /// The finished table, or the first declaration mistake.
    pub fn finish(self) -> Result<Table, DeclareError> {
        match self.errors.into_iter().next() {
            Some(e) => Err(e),
            None => Ok(Table {
                vars: self.vars,
                counts: self.counts,
            }),
        }
    }
}
