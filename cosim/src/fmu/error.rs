//! Why an FMU could not be opened, loaded or instantiated. Every variant names the `.fmu` file.

use std::path::PathBuf;

use crate::xml::XmlError;

/// An FMU that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum FmuError {
    /// The file could not be read or unpacked.
    #[error("{file}: cannot read FMU: {cause}")]
    Io {
        /// The `.fmu` file.
        file: PathBuf,
        /// The I/O error.
        cause: std::io::Error,
    },
    /// The file is not a valid zip archive.
    #[error("{file}: not a valid FMU archive: {cause}")]
    Zip {
        /// The `.fmu` file.
        file: PathBuf,
        /// The zip error.
        cause: zip::result::ZipError,
    },
    /// modelDescription.xml is malformed or not FMI 2.0 co-simulation.
    #[error(transparent)]
    ModelDescription(#[from] XmlError),
    /// The archive lacks a required entry.
    #[error("{file}: missing {entry}")]
    MissingEntry {
        /// The `.fmu` file.
        file: PathBuf,
        /// The entry, e.g. "binaries/linux64/bounce.so".
        entry: String,
    },
    /// dlopen failed.
    #[error("{file}: cannot load {library}: {message}")]
    Load {
        /// The `.fmu` file.
        file: PathBuf,
        /// The shared library inside it.
        library: String,
        /// dlerror's text.
        message: String,
    },
    /// A required fmi2 function is not exported.
    #[error("{file}: the shared library does not export {symbol}")]
    MissingSymbol {
        /// The `.fmu` file.
        file: PathBuf,
        /// The function name.
        symbol: &'static str,
    },
    /// The binary reports a different FMI version or types platform than the master uses.
    #[error("{file}: {function} returned '{found}', expected '{expected}'")]
    Incompatible {
        /// The `.fmu` file.
        file: PathBuf,
        /// fmi2GetVersion or fmi2GetTypesPlatform.
        function: &'static str,
        /// What the binary returned.
        found: String,
        /// What this master needs.
        expected: &'static str,
    },
    /// fmi2Instantiate returned NULL (often a GUID mismatch; the FMU's log says).
    #[error("{file}: fmi2Instantiate of '{instance}' failed{}", message.as_ref().map(|m| format!(": {m}")).unwrap_or_default())]
    Instantiate {
        /// The `.fmu` file.
        file: PathBuf,
        /// The instance name.
        instance: String,
        /// The FMU's last log message, if any.
        message: Option<String>,
    },
}
