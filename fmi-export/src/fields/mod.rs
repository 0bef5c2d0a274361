//! What `#[derive(Variables)]` builds on: a struct's fields become FMU variables.
//!
//! An FMU's parameters, inputs and outputs are plain Rust structs; the derive (from
//! `fmi-derive`, re-exported as [`crate::Variables`]) reads the `#[fmi(...)]` attributes
//! beside each field and implements [`Variables`] for the struct, with a `Refs` struct of
//! handles beside it. One declaration then gives the variable table (value references, the
//! model description), the start values (the struct's `Default`), reading the struct from the
//! value store and writing it back ([`Handles`]), and the range checks.
//!
//! Field types: `f64`, `i32`, `bool`, `String`; arrays `[T; N]` of them (variables
//! `name_1`..`name_N`, or named by suffixes, a list or a table); nested structs that derive
//! [`Variables`] themselves (their variables flattened into the parent's); a struct of
//! another crate through a local mirror (`#[fmi(remote = Type)]` on the mirror, `#[fmi(with =
//! Mirror)]` on the field, see [`Via`]); an enum chosen by name (`#[fmi(choice)]`, see
//! [`Choice`]).

mod choice;
mod scalar;
mod spec;

use std::fmt::Debug;

use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::declare::Declare;
use crate::values::Values;

pub use choice::{ByName, Choice, ChoiceRef};
pub use spec::{Kind, Spec, VarError};

/// A type whose values live in FMU variables: a scalar, an array, or a struct of them.
pub trait Variables: Sized {
    /// The handles of the variables, in the shape of the type.
    type Refs: Handles<Value = Self>;

    /// Declares the variables of one field described by `spec`, with the start values of
    /// `start` (a struct without one takes its `Default`).
    fn declare(d: &mut Declare, spec: &'static Spec, start: Option<&Self>) -> Self::Refs;

    /// Declares element `index` of an array field: a scalar takes the element's own name
    /// (`name_1`, a suffix, a listed name); by default every variable of the element gets the
    /// element's label appended (`anchor_dx_hat` in element 1 becomes `anchor_dx_hat_1`).
    fn declare_element(
        d: &mut Declare,
        spec: &'static Spec,
        index: usize,
        start: Option<&Self>,
    ) -> Self::Refs {
        d.enter(spec.label(index));
        let refs = Self::declare(d, spec, start);
        d.leave();
        refs
    }
}

/// Handles of variables that read a value of type [`Handles::Value`] from the value store and
/// write one into it.
pub trait Handles: Copy + Debug + Serialize + DeserializeOwned {
    /// What the variables hold together.
    type Value;

    /// Reads the value; fails only for a name that is no choice or a value outside its range.
    fn read(&self, v: &Values) -> Result<Self::Value, VarError>;

    /// Writes the value.
    fn write(&self, value: &Self::Value, v: &mut Values);
}

/// How a field of a type without [`Variables`] (a struct of another crate) is declared: a
/// local mirror that converts from and to it. `#[derive(Variables)]` with `#[fmi(remote =
/// Type)]` on the mirror implements it field by field, so the two cannot drift apart.
pub trait Via<T>: Variables {
    /// The mirror of a value.
    fn from_value(value: &T) -> Self;
    /// The value of a mirror.
    fn into_value(self) -> T;
}

impl<T: Variables, const N: usize> Variables for [T; N]
where
    [T::Refs; N]: Serialize + DeserializeOwned,
    T: Default,
{
    type Refs = [T::Refs; N];

    fn declare(d: &mut Declare, spec: &'static Spec, start: Option<&Self>) -> Self::Refs {
        d.check_elements(spec, N);
        std::array::from_fn(|i| T::declare_element(d, spec, i, start.map(|s| &s[i])))
    }
}

impl<H: Handles, const N: usize> Handles for [H; N]
where
    [H; N]: Serialize + DeserializeOwned,
    H::Value: Default,
{
    type Value = [H::Value; N];

    fn read(&self, v: &Values) -> Result<Self::Value, VarError> {
        let mut out: [H::Value; N] = std::array::from_fn(|_| H::Value::default());
        for (o, h) in out.iter_mut().zip(self) {
            *o = h.read(v)?;
        }
        Ok(out)
    }

    fn write(&self, value: &Self::Value, v: &mut Values) {
        for (h, x) in self.iter().zip(value) {
            h.write(x, v);
        }
    }
}

/// A value whose elements may carry a declared range: a Real or an array of them.
pub trait InRange {
    /// The first element outside `[min, max]` (or not a number): its index (`None` for a
    /// scalar) and value.
    fn outside(&self, min: f64, max: f64) -> Option<(Option<usize>, f64)>;
}

impl InRange for f64 {
    fn outside(&self, min: f64, max: f64) -> Option<(Option<usize>, f64)> {
        (!(min..=max).contains(self)).then_some((None, *self))
    }
}

impl<const N: usize> InRange for [f64; N] {
    fn outside(&self, min: f64, max: f64) -> Option<(Option<usize>, f64)> {
        let i = self.iter().position(|x| !(min..=max).contains(x))?;
        Some((Some(i), self[i]))
    }
}

/// Refuses a value outside the range `spec` declares, naming the variable.
pub fn check_range<T: InRange>(spec: &'static Spec, value: &T) -> Result<(), VarError> {
    let Some((min, max)) = spec.range else {
        return Ok(());
    };
    match value.outside(min, max) {
        None => Ok(()),
        Some((element, x)) => Err(VarError::out_of_range(x, min, max).at(spec, element)),
    }
}
