//! The committed model description of an FMU, `modelDescription/<modelIdentifier>.xml` at the
//! workspace root, and the check that [`export_fmu!`](crate::export_fmu) adds to the tests of
//! every export crate.
//!
//! Packaging reads each FMU's description from that file instead of linking every model into
//! one tool: so `cargo xtask` finds the FMUs in the workspace's manifests alone, and a new FMU
//! needs no line outside its own crates. The generated test keeps the file from drifting from
//! the code; with [`UPDATE`] set (what `cargo xtask descriptions` does) it rewrites the file
//! instead, as snapshot-testing tools do.

use std::path::{Path, PathBuf};

use fmi_schema::fmi2::ModelDescription;

use crate::declare::DeclareError;
use crate::description::{description_of, table_of};
use crate::model::Model;

/// The environment variable that makes the check rewrite a stale or missing file.
pub const UPDATE: &str = "FMI_EXPORT_UPDATE";

/// The folder of the committed model descriptions, at the workspace root.
pub const FOLDER: &str = "modelDescription";

/// Why an FMU's committed model description is not the one its code gives.
#[derive(Debug, thiserror::Error)]
pub enum CommittedError {
    /// The export crate's library is not named after the model: the binary an importer looks
    /// for in the archive is `binaries/<platform>/<modelIdentifier>.so`.
    #[error("the export crate's library is `{library}`, the model's modelIdentifier `{id}`")]
    Name {
        /// The library's crate name.
        library: String,
        /// `ModelInfo::model_identifier`.
        id: &'static str,
    },
    /// The variable table is invalid.
    #[error("{id}: {cause}")]
    Table {
        /// The model.
        id: &'static str,
        /// The declaration mistake.
        cause: DeclareError,
    },
    /// The written XML does not read back as the description it was written from.
    #[error("{id}: the model description does not read back as written: {why}")]
    RoundTrip {
        /// The model.
        id: &'static str,
        /// The first difference.
        why: String,
    },
    /// No folder above the crate holds a `Cargo.lock`.
    #[error("{0}: no folder above it holds the workspace's Cargo.lock")]
    NoWorkspace(PathBuf),
    /// The file cannot be read or written.
    #[error("{path}: {cause}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        cause: std::io::Error,
    },
    /// The file differs from what the code gives.
    #[error("{0} is stale: run `cargo xtask descriptions`")]
    Stale(PathBuf),
}

/// The workspace root above `dir`: the nearest folder holding `Cargo.lock`.
pub fn workspace_root(dir: &Path) -> Result<&Path, CommittedError> {
    dir.ancestors()
        .find(|d| d.join("Cargo.lock").is_file())
        .ok_or_else(|| CommittedError::NoWorkspace(dir.to_path_buf()))
}

/// modelDescription.xml of model `M`, checked to read back as written: to the same structure,
/// and to the table's names, value references and causalities in order.
pub fn checked_xml<M: Model>() -> Result<String, CommittedError> {
    let id = M::INFO.model_identifier;
    let table = |cause| CommittedError::Table { id, cause };
    let round_trip = |why: String| CommittedError::RoundTrip { id, why };
    let written = description_of::<M>().map_err(table)?;
    let xml = written
        .to_xml()
        .map_err(|e| table(DeclareError::Xml(e.to_string())))?;
    let read = ModelDescription::from_xml(&xml).map_err(|e| round_trip(e.to_string()))?;
    if read != written {
        return Err(round_trip("the structures differ".into()));
    }
    let variables = table_of::<M>().map_err(table)?;
    let variables = variables.variables();
    let parsed = &read.model_variables.variables;
    if parsed.len() != variables.len() {
        return Err(round_trip(format!(
            "{} variables in the table, {} in the XML",
            variables.len(),
            parsed.len()
        )));
    }
    for (vr, (v, p)) in variables.iter().zip(parsed).enumerate() {
        let causality = p.causality.as_ref().and_then(|c| c.parse().ok());
        let same = p.name == v.name
            && p.value_reference.parse().ok() == Some(vr as u32)
            && causality == Some(v.causality);
        if !same {
            return Err(round_trip(format!("variable {vr} `{}`", v.name)));
        }
    }
    Ok(xml)
}

/// Checks `modelDescription/<id>.xml` of model `M`, exported by the library `library` of the
/// crate in `manifest_dir`; with [`UPDATE`] set, writes it when it differs. Returns the path.
pub fn check<M: Model>(library: &str, manifest_dir: &Path) -> Result<PathBuf, CommittedError> {
    let id = M::INFO.model_identifier;
    if library != id {
        return Err(CommittedError::Name {
            library: library.to_string(),
            id,
        });
    }
    let xml = checked_xml::<M>()?;
    let path = workspace_root(manifest_dir)?
        .join(FOLDER)
        .join(format!("{id}.xml"));
    let io = |cause| CommittedError::Io {
        path: path.clone(),
        cause,
    };
    let committed = match std::fs::read_to_string(&path) {
        Ok(text) => Some(text),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
        Err(e) => return Err(io(e)),
    };
    if committed.as_deref() == Some(xml.as_str()) {
        return Ok(path);
    }
    if std::env::var_os(UPDATE).is_none() {
        return Err(CommittedError::Stale(path));
    }
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(io)?;
    }
    std::fs::write(&path, xml).map_err(io)?;
    Ok(path)
}
