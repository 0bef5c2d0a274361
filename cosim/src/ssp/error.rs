//! Why an SSP system description cannot be used. Every variant names the file and element.

use std::path::PathBuf;

use crate::xml::XmlError;

/// A system description that cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum SspError {
    /// The file could not be read or unpacked.
    #[error("{file}: cannot read: {cause}")]
    Io {
        /// The .ssp, .ssd or .ssv file.
        file: PathBuf,
        /// The I/O error.
        cause: std::io::Error,
    },
    /// The .ssp file is not a valid zip archive.
    #[error("{file}: not a valid SSP archive: {cause}")]
    Zip {
        /// The .ssp file.
        file: PathBuf,
        /// The zip error.
        cause: zip::result::ZipError,
    },
    /// An XML document in the description is malformed.
    #[error(transparent)]
    Xml(#[from] XmlError),
    /// The document uses a part of SSP this master does not implement.
    #[error("{file}: {element}: {what} is not supported")]
    Unsupported {
        /// The document.
        file: PathBuf,
        /// The element, e.g. "Component 'coarse'".
        element: String,
        /// The feature.
        what: String,
    },
    /// An attribute's value is not valid.
    #[error("{file}: {element}: {message}")]
    Invalid {
        /// The document.
        file: PathBuf,
        /// The element.
        element: String,
        /// What is wrong.
        message: String,
    },
}
