//! The text of the documents: written indented with an XML declaration, read by element and
//! attribute local names (so any namespace prefix is accepted on reading).

use serde::de::DeserializeOwned;
use serde::Serialize;

/// A document that could not be written (a value serde cannot put into XML).
#[derive(Debug, thiserror::Error)]
#[error("cannot write <{root}>: {message}")]
pub struct WriteError {
    /// The root element.
    pub root: String,
    /// What quick-xml reported.
    pub message: String,
}

/// A document that could not be read: malformed XML, or elements and attributes that do not
/// match the structure (the message names the missing or unexpected one).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct ReadError(pub String);

/// `value` as a document with root element `root`, indented by two spaces.
pub fn write<T: Serialize>(root: &str, value: &T) -> Result<String, WriteError> {
    let mut body = String::new();
    let fail = |e: quick_xml::SeError| WriteError {
        root: root.to_string(),
        message: e.to_string(),
    };
    let mut ser = quick_xml::se::Serializer::with_root(&mut body, Some(root)).map_err(fail)?;
    ser.indent(' ', 2);
    value.serialize(ser).map_err(fail)?;
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
    ))
}

/// The document `text`, whatever its root element is called.
pub fn read<T: DeserializeOwned>(text: &str) -> Result<T, ReadError> {
    quick_xml::de::from_str(text).map_err(|e| ReadError(e.to_string()))
}

/// Gives the root structure of a document its `to_xml` and `from_xml`.
macro_rules! document {
    ($ty:ident, $root:literal, $file:literal) => {
        impl $ty {
            /// The document's text, with the XML declaration.
            pub fn to_xml(&self) -> Result<String, $crate::xml::WriteError> {
                $crate::xml::write($root, self)
            }

            #[doc = concat!("Reads ", $file, ".")]
            pub fn from_xml(text: &str) -> Result<Self, $crate::xml::ReadError> {
                $crate::xml::read(text)
            }
        }
    };
}
