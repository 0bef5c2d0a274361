//! [`Attr`]: an XML attribute kept as its text and read as a typed value on demand.
//!
//! An importer must name the element a bad value belongs to ("ScalarVariable 'x':
//! valueReference 'a' is not an unsigned integer"). Serde's error for a field that fails to
//! parse names neither the element nor the variable, so the documents keep validated
//! attributes as text, typed by what they must hold, and [`Attr::parse`] reads them where the
//! caller knows the context. A writer builds them from typed values with [`Attr::new`].

use std::fmt;
use std::marker::PhantomData;

use serde::{Deserialize, Serialize};

/// A value that an XML attribute can hold, with its text form.
pub trait AttrValue: Sized {
    /// What the text must be, for error messages ("a number", "one of ...").
    const EXPECTED: &'static str;
    /// The attribute text of the value.
    fn to_text(&self) -> String;
    /// The value of an attribute text, `None` if the text is not one.
    fn from_text(text: &str) -> Option<Self>;
}

/// An attribute text that is not a value of its type.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("'{text}' is not {expected}")]
pub struct AttrError {
    /// The text as written.
    pub text: String,
    /// What it should have been.
    pub expected: &'static str,
}

/// An attribute of type `T`, as the document writes it.
#[derive(Serialize, Deserialize)]
#[serde(transparent)]
pub struct Attr<T> {
    text: String,
    #[serde(skip)]
    kind: PhantomData<fn() -> T>,
}

impl<T: AttrValue> Attr<T> {
    /// The attribute of a typed value.
    pub fn new(value: T) -> Self {
        Self::from_raw(value.to_text())
    }

    /// The value, or why the text is not one.
    pub fn parse(&self) -> Result<T, AttrError> {
        T::from_text(&self.text).ok_or_else(|| AttrError {
            text: self.text.clone(),
            expected: T::EXPECTED,
        })
    }
}

impl<T> Attr<T> {
    /// An attribute holding `text` as written, valid or not (a reader's view of a document).
    pub fn from_raw(text: impl Into<String>) -> Self {
        Attr {
            text: text.into(),
            kind: PhantomData,
        }
    }

    /// The text as written.
    pub fn text(&self) -> &str {
        &self.text
    }
}

impl<T: AttrValue> From<T> for Attr<T> {
    fn from(value: T) -> Self {
        Attr::new(value)
    }
}

impl<T> Default for Attr<T> {
    /// An empty text (a placeholder of required attributes while a document is built).
    fn default() -> Self {
        Attr::from_raw(String::new())
    }
}

impl<T> Clone for Attr<T> {
    fn clone(&self) -> Self {
        Attr::from_raw(self.text.clone())
    }
}

impl<T> PartialEq for Attr<T> {
    fn eq(&self, other: &Self) -> bool {
        self.text == other.text
    }
}

impl<T> Eq for Attr<T> {}

impl<T> fmt::Debug for Attr<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:?}", self.text)
    }
}

impl AttrValue for f64 {
    const EXPECTED: &'static str = "a number";
    /// Rust's shortest text that reads back to the same bits (`2000.0`, `0.0005`, `1e-10`).
    fn to_text(&self) -> String {
        format!("{self:?}")
    }
    fn from_text(text: &str) -> Option<Self> {
        text.trim().parse().ok()
    }
}

/// Integers are written and read as Rust writes and reads them.
macro_rules! integer {
    ($($ty:ty => $expected:literal),*) => {$(
        impl AttrValue for $ty {
            const EXPECTED: &'static str = $expected;
            fn to_text(&self) -> String {
                self.to_string()
            }
            fn from_text(text: &str) -> Option<Self> {
                text.trim().parse().ok()
            }
        }
    )*};
}

integer!(i32 => "an integer", u32 => "an unsigned integer");

impl AttrValue for bool {
    const EXPECTED: &'static str = "a boolean";
    fn to_text(&self) -> String {
        self.to_string()
    }
    /// XML Schema's `xs:boolean`: `true`, `false`, `1` or `0`.
    fn from_text(text: &str) -> Option<Self> {
        match text.trim() {
            "true" | "1" => Some(true),
            "false" | "0" => Some(false),
            _ => None,
        }
    }
}

/// A space-separated list of 1-based indices (`ModelStructure/Unknown@dependencies`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Indices(pub Vec<u32>);

impl AttrValue for Indices {
    const EXPECTED: &'static str = "a space-separated list of unsigned integers";
    fn to_text(&self) -> String {
        let all: Vec<String> = self.0.iter().map(u32::to_string).collect();
        all.join(" ")
    }
    fn from_text(text: &str) -> Option<Self> {
        let all: Result<Vec<u32>, _> = text.split_whitespace().map(str::parse).collect();
        all.ok().map(Indices)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_every_bit_through_their_text() {
        for x in [2000.0, 5e-4, 1e-10, 0.1 + 0.2, std::f64::consts::PI, -0.0] {
            let a = Attr::new(x);
            assert_eq!(a.parse().unwrap().to_bits(), x.to_bits(), "{}", a.text());
        }
    }

    #[test]
    fn a_bad_text_is_kept_and_reported_with_what_was_expected() {
        let a: Attr<u32> = Attr::from_raw("-3");
        assert_eq!(a.text(), "-3");
        assert_eq!(
            a.parse().unwrap_err().to_string(),
            "'-3' is not an unsigned integer"
        );
    }

    #[test]
    fn booleans_read_as_xml_schema_writes_them() {
        for (text, value) in [
            ("true", true),
            ("1", true),
            (" false ", false),
            ("0", false),
        ] {
            assert_eq!(Attr::<bool>::from_raw(text).parse(), Ok(value));
        }
        assert!(Attr::<bool>::from_raw("yes").parse().is_err());
    }

    #[test]
    fn index_lists_may_be_empty() {
        assert_eq!(Indices::from_text(""), Some(Indices(vec![])));
        assert_eq!(Indices::from_text(" 1  7 "), Some(Indices(vec![1, 7])));
        assert_eq!(Indices(vec![2, 3]).to_text(), "2 3");
        assert_eq!(Indices::from_text("1 x"), None);
    }
}
