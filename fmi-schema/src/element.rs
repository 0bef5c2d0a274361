//! `element!`: the documents' elements declared one line a field, and what reading them
//! shares.
//!
//! Spelled out, every optional attribute of the standards takes the same three serde options
//! (its XML name, absent reads as `None`, `None` is left out), which buried each structure's
//! content under its annotations. The macro derives the options from the field's type, so a
//! structure reads as the standard's table of attributes and children.

use crate::fmi2::VariableType;

/// Declares XML elements as serde structures with public fields, deriving `Clone`, `Debug`,
/// `Default`, `PartialEq`, `Serialize` and `Deserialize`.
///
/// A field is `"name" field: Type,`, where `"@name"` is an attribute and `"Name"` a child
/// element. An `Option` may be absent and is left out when `None`; a `Vec` holds zero or more
/// elements; any other type is required (unless the field adds `#[serde(default)]`). An SSP
/// element is `"ssd:Name" | "Name"`: written with its prefix, read by its local name. Doc
/// comments and other attributes on a field are kept.
macro_rules! element {
    ($($(#[$meta:meta])* pub struct $name:ident { $($fields:tt)* })*) => {
        $(element!(@fields [$(#[$meta])* pub struct $name] [] $($fields)*);)*
    };
    (@fields [$($head:tt)*] [$($done:tt)*]) => {
        #[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
        $($head)* { $($done)* }
    };
    (@fields $head:tt $done:tt $(#[$m:meta])* $xml:literal $field:ident : $($rest:tt)*) => {
        element!(@type $head $done [$(#[$m])* #[serde(rename = $xml)]] $field : $($rest)*);
    };
    (@fields $head:tt $done:tt
        $(#[$m:meta])* $write:literal | $read:literal $field:ident : $($rest:tt)*) => {
        element!(@type $head $done
            [$(#[$m])* #[serde(rename(serialize = $write, deserialize = $read))]]
            $field : $($rest)*);
    };
    (@type $head:tt [$($done:tt)*] [$($attrs:tt)*] $field:ident : Option<$t:ty>, $($rest:tt)*) => {
        element!(@fields $head [$($done)*
            $($attrs)* #[serde(default, skip_serializing_if = "Option::is_none")]
            pub $field: Option<$t>,
        ] $($rest)*);
    };
    (@type $head:tt [$($done:tt)*] [$($attrs:tt)*] $field:ident : Vec<$t:ty>, $($rest:tt)*) => {
        element!(@fields $head [$($done)*
            $($attrs)* #[serde(default, skip_serializing_if = "Vec::is_empty")]
            pub $field: Vec<$t>,
        ] $($rest)*);
    };
    (@type $head:tt [$($done:tt)*] [$($attrs:tt)*] $field:ident : $t:ty, $($rest:tt)*) => {
        element!(@fields $head [$($done)* $($attrs)* pub $field: $t,] $($rest)*);
    };
}

/// One of the five alternatives FMI 2.0 and SSP allow where a value has a type: a variable's
/// type element ([`crate::fmi2::TypeElement`]) or a parameter's value element
/// ([`crate::ssp::ParameterValue`]). Generic over what each alternative holds, so that the
/// five and their [`VariableType`] are spelled once for both standards.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OfType<R, I, B, S, E> {
    /// `<Real>`.
    Real(R),
    /// `<Integer>`.
    Integer(I),
    /// `<Boolean>`.
    Boolean(B),
    /// `<String>`.
    String(S),
    /// `<Enumeration>`.
    Enumeration(E),
}

impl<R, I, B, S, E> OfType<R, I, B, S, E> {
    /// Which of the five it is.
    pub fn kind(&self) -> VariableType {
        match self {
            OfType::Real(_) => VariableType::Real,
            OfType::Integer(_) => VariableType::Integer,
            OfType::Boolean(_) => VariableType::Boolean,
            OfType::String(_) => VariableType::String,
            OfType::Enumeration(_) => VariableType::Enumeration,
        }
    }
}

/// The one element present among `all`, the alternatives the standard allows in one place
/// (the type element of a variable, the value of a parameter); `missing` or `several` when a
/// document has none or more than one.
pub(crate) fn exactly_one<T, E>(all: [Option<T>; 5], missing: E, several: E) -> Result<T, E> {
    let mut present = all.into_iter().flatten();
    match (present.next(), present.next()) {
        (Some(t), None) => Ok(t),
        (None, _) => Err(missing),
        (Some(_), Some(_)) => Err(several),
    }
}
