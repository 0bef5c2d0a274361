//! XML documents (modelDescription.xml, SystemStructure.ssd, .ssv) read into fmi-schema's
//! structures, with errors that name the file.
//!
//! quick-xml's serde layer reports what is wrong but not where; users fixing a hand-written SSP
//! need the line and column, so a streaming pass checks well-formedness first and turns the
//! byte offset of the first syntax error into a line and column.

use std::path::{Path, PathBuf};

use fmi_schema::AttrValue;
use quick_xml::events::Event;
use quick_xml::Reader;
use serde::de::DeserializeOwned;

/// An XML document that could not be read, with the file it came from.
#[derive(Debug, thiserror::Error)]
pub enum XmlError {
    /// The text is not well-formed XML.
    #[error("{file}:{line}:{column}: XML syntax error: {message}")]
    Syntax {
        /// The document's file (inside an archive: the archive path, then the entry).
        file: PathBuf,
        /// 1-based line of the error.
        line: usize,
        /// 1-based column (in bytes) of the error.
        column: usize,
        /// What quick-xml reported.
        message: String,
    },
    /// Well-formed, but the elements or attributes do not match the schema.
    #[error("{file}: {message}")]
    Schema {
        /// The document's file.
        file: PathBuf,
        /// The serde message, which names the missing or malformed element or attribute.
        message: String,
    },
}

/// Parses `text` (the contents of `file`) into `T`.
pub fn parse<T: DeserializeOwned>(text: &str, file: &Path) -> Result<T, XmlError> {
    check_well_formed(text, file)?;
    fmi_schema::xml::read(text).map_err(|e| XmlError::Schema {
        file: file.to_path_buf(),
        message: e.0,
    })
}

fn check_well_formed(text: &str, file: &Path) -> Result<(), XmlError> {
    let mut reader = Reader::from_str(text);
    loop {
        match reader.read_event() {
            Ok(Event::Eof) => return Ok(()),
            Ok(_) => {}
            Err(e) => {
                let offset = usize::try_from(reader.error_position()).unwrap_or(usize::MAX);
                let (line, column) = line_column(text, offset);
                return Err(XmlError::Syntax {
                    file: file.to_path_buf(),
                    line,
                    column,
                    message: e.to_string(),
                });
            }
        }
    }
}

/// 1-based line and column of byte `offset` in `text` (clamped to the end).
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text.as_bytes()[..offset.min(text.len())];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let line_start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |p| p + 1);
    (line, before.len() - line_start + 1)
}

/// Reads an XML boolean (`true`/`false`/`1`/`0`), naming the attribute when it is neither.
pub fn parse_bool(value: &str, what: &str) -> Result<bool, String> {
    bool::from_text(value).ok_or_else(|| format!("{what}: '{}' is not a boolean", value.trim()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Deserialize, Debug)]
    struct Doc {
        #[serde(rename = "@name")]
        name: String,
    }

    #[test]
    fn syntax_error_reports_line_and_column() {
        let text = "<a name=\"x\">\n  <b>\n</a>\n";
        let err = parse::<Doc>(text, Path::new("sys.ssd")).unwrap_err();
        match err {
            XmlError::Syntax { line, file, .. } => {
                assert_eq!(line, 3);
                assert_eq!(file, Path::new("sys.ssd"));
            }
            other => panic!("expected a syntax error, got {other}"),
        }
    }

    #[test]
    fn missing_attribute_is_a_schema_error_naming_it() {
        let err = parse::<Doc>("<a/>", Path::new("m.xml")).unwrap_err();
        let text = err.to_string();
        assert!(text.starts_with("m.xml: "), "{text}");
        assert!(text.contains("name"), "{text}");
    }

    #[test]
    fn parses_namespaced_documents_by_local_name() {
        let doc: Doc = parse("<ssd:a xmlns:ssd=\"u\" name=\"k\"/>", Path::new("x")).unwrap();
        assert_eq!(doc.name, "k");
    }

    #[test]
    fn line_column_counts_from_one() {
        assert_eq!(line_column("ab\ncd", 0), (1, 1));
        assert_eq!(line_column("ab\ncd", 4), (2, 2));
    }
}
