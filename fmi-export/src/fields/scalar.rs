//! The four FMI types as fields: each value is one variable.

use super::{Handles, Spec, VarError, Variables};
use crate::declare::Declare;
use crate::values::Values;
use crate::variable::{BoolRef, IntRef, RealRef, Start, StrRef};

macro_rules! copy_scalar {
    ($ty:ty, $handle:ident, $start:ident) => {
        impl Variables for $ty {
            type Refs = $handle;

            fn declare(d: &mut Declare, spec: &'static Spec, start: Option<&Self>) -> $handle {
                let (vr, slot) = d.scalar(spec, None, Start::$start(start.copied()));
                $handle { vr, slot }
            }

            fn declare_element(
                d: &mut Declare,
                spec: &'static Spec,
                index: usize,
                start: Option<&Self>,
            ) -> $handle {
                let (vr, slot) = d.scalar(spec, Some(index), Start::$start(start.copied()));
                $handle { vr, slot }
            }
        }

        impl Handles for $handle {
            type Value = $ty;

            fn read(&self, v: &Values) -> Result<$ty, VarError> {
                Ok(v[*self])
            }

            fn write(&self, value: &$ty, v: &mut Values) {
                v[*self] = *value;
            }
        }
    };
}

copy_scalar!(f64, RealRef, Real);
copy_scalar!(i32, IntRef, Integer);
copy_scalar!(bool, BoolRef, Boolean);

impl Variables for String {
    type Refs = StrRef;

    fn declare(d: &mut Declare, spec: &'static Spec, start: Option<&Self>) -> StrRef {
        let (vr, slot) = d.scalar(spec, None, Start::String(start.cloned()));
        StrRef { vr, slot }
    }

    fn declare_element(
        d: &mut Declare,
        spec: &'static Spec,
        index: usize,
        start: Option<&Self>,
    ) -> StrRef {
        let (vr, slot) = d.scalar(spec, Some(index), Start::String(start.cloned()));
        StrRef { vr, slot }
    }
}

impl Handles for StrRef {
    type Value = String;

    /// A copy of the text: strings are read at initialization, never in a step.
    fn read(&self, v: &Values) -> Result<String, VarError> {
        Ok(v.string(*self).to_string())
    }

    fn write(&self, value: &String, v: &mut Values) {
        v.set_string(*self, value);
    }
}
