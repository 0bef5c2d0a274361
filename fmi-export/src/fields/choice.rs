//! Enum parameters chosen by name: a String variable whose text the model parses once.

use std::fmt;
use std::marker::PhantomData;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::{Handles, Spec, VarError, Variables, Via};
use crate::declare::Declare;
use crate::values::Values;
use crate::variable::{Start, StrRef};

/// An enum that a String variable selects by name (`wind_mode = "model"`).
pub trait Choice: Sized {
    /// The accepted names, for messages ("off, model, external").
    const CHOICES: &'static str;
    /// The name written as start value and output.
    fn name(&self) -> &'static str;
    /// The value a name selects, `None` for a name of none.
    fn parse(text: &str) -> Option<Self>;
}

/// A [`Choice`] as a field: what `#[fmi(choice)]` declares the field through.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ByName<T>(pub T);

/// The handle of a [`Choice`] field: its String variable, read by parsing.
pub struct ChoiceRef<T> {
    text: StrRef,
    choice: PhantomData<fn() -> T>,
}

impl<T: Choice + Clone + 'static> Variables for ByName<T> {
    type Refs = ChoiceRef<T>;

    fn declare(d: &mut Declare, spec: &'static Spec, start: Option<&Self>) -> ChoiceRef<T> {
        let start = Start::String(start.map(|s| s.0.name().to_string()));
        let (vr, slot) = d.scalar(spec, None, start);
        ChoiceRef {
            text: StrRef { vr, slot },
            choice: PhantomData,
        }
    }
}

impl<T: Choice + Clone> Via<T> for ByName<T>
where
    ByName<T>: Variables,
{
    fn from_value(value: &T) -> Self {
        ByName(value.clone())
    }

    fn into_value(self) -> T {
        self.0
    }
}

impl<T: Choice + 'static> Handles for ChoiceRef<T> {
    type Value = ByName<T>;

    fn read(&self, v: &Values) -> Result<ByName<T>, VarError> {
        let text = v.string(self.text);
        T::parse(text)
            .map(ByName)
            .ok_or_else(|| VarError::not_a_choice(text, T::CHOICES))
    }

    fn write(&self, value: &ByName<T>, v: &mut Values) {
        v.set_string(self.text, value.0.name());
    }
}

impl<T> ChoiceRef<T> {
    /// The String variable that holds the name.
    pub fn text(&self) -> StrRef {
        self.text
    }
}

impl<T> Clone for ChoiceRef<T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T> Copy for ChoiceRef<T> {}

impl<T> fmt::Debug for ChoiceRef<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_tuple("ChoiceRef").field(&self.text).finish()
    }
}

impl<T> Serialize for ChoiceRef<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.text.serialize(s)
    }
}

impl<'de, T> Deserialize<'de> for ChoiceRef<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Ok(ChoiceRef {
            text: StrRef::deserialize(d)?,
            choice: PhantomData,
        })
    }
}
