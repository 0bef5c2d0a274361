//! The coarse stage's H-infinity controller (5-4), read from the FMU's resources.
//!
//! The controller is synthesized by the project's robust-design tools (SPEC 5), not here; the
//! FMU only runs it. It is read at initialization from the file the `hinf_design` parameter
//! names ([`Choice`]): the shipped nominal design `resources/hinf.json` (thesis 5-4-9),
//! the shipped robust design `resources/hinf_robust.json` (5-4-10), or a file of the user's
//! own. Without that file `enable_hinf = true` is refused, so a run never pretends to have a
//! controller it does not have.
//!
//! The file's format is crate `hinf-file`'s [`HinfFile`], the type the robust-design tools
//! write; the `check` module holds the rules the controller needs its content to follow, so
//! that running it can never fail on its content.

use std::path::{Path, PathBuf};

use hinf_file::HinfFile;

/// The shipped nominal design (thesis 5-4-9, W_e of 5-59), in the FMU's resources folder.
pub const HINF_FILE: &str = "hinf.json";
/// The shipped robust design (thesis 5-4-10, W_e of 5-67 and the uncertainty channel of 5-52).
pub const HINF_ROBUST_FILE: &str = "hinf_robust.json";

/// Why the H-infinity controller cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum HinfError {
    /// The importer gave no resources folder.
    #[error("the shipped H-infinity designs need the FMU's resources folder, and the importer gave none")]
    NoResources,
    /// `hinf_design` names neither a shipped design nor a file.
    #[error("'{0}' is neither nominal, robust nor a path to a .json controller file")]
    UnknownDesign(String),
    /// The file is not there (the robust-design tools have not written it yet).
    #[error(
        "enable_hinf = true, but there is no H-infinity controller: {0} does not exist (the \
         robust-design tools write it; run them, choose another hinf_design, or set \
         enable_hinf = false)"
    )]
    Missing(String),
    /// The file cannot be read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is not valid JSON of the format.
    #[error("{path} is not a valid H-infinity controller file: {source}")]
    Parse {
        /// The file.
        path: String,
        /// The JSON error.
        source: serde_json::Error,
    },
    /// The content breaks a rule of the format.
    #[error("{0}")]
    Invalid(String),
    /// The master's step differs from the sample time the controller was discretized for.
    #[error(
        "the H-infinity controller is discretized for a {expected} s step, but the master steps \
         {found} s: re-discretize it or use {expected} s"
    )]
    StepMismatch {
        /// Sample time of the file \[s\].
        expected: f64,
        /// Step of the master \[s\].
        found: f64,
    },
}

mod check;
mod run;

pub use run::Hinf;

/// Which controller file `hinf_design` selects.
#[derive(Clone, Debug, PartialEq)]
pub enum Choice {
    /// `nominal`: [`HINF_FILE`].
    Nominal,
    /// `robust`: [`HINF_ROBUST_FILE`].
    Robust,
    /// A `.json` file: absolute, or relative to the resources folder.
    File(PathBuf),
}

impl std::str::FromStr for Choice {
    type Err = HinfError;
    fn from_str(s: &str) -> Result<Self, HinfError> {
        match s.trim() {
            "nominal" => Ok(Choice::Nominal),
            "robust" => Ok(Choice::Robust),
            f if f.ends_with(".json") => Ok(Choice::File(PathBuf::from(f))),
            other => Err(HinfError::UnknownDesign(other.to_owned())),
        }
    }
}

impl Choice {
    /// The file to read; `resources` is the FMU's resources folder. A user's absolute path
    /// needs none, so an importer that gives no resources can still run a user's design.
    pub fn path(&self, resources: Option<&Path>) -> Result<PathBuf, HinfError> {
        let shipped = |name: &str| Ok(resources.ok_or(HinfError::NoResources)?.join(name));
        match self {
            Choice::Nominal => shipped(HINF_FILE),
            Choice::Robust => shipped(HINF_ROBUST_FILE),
            Choice::File(f) if f.is_absolute() => Ok(f.clone()),
            Choice::File(f) => Ok(resources.ok_or(HinfError::NoResources)?.join(f)),
        }
    }
}

/// Reads and checks the controller file `choice` selects; `resources` is the FMU's resources
/// folder.
pub fn load(choice: &Choice, resources: Option<&Path>) -> Result<Hinf, HinfError> {
    let path = choice.path(resources)?;
    let shown = path.display().to_string();
    if !path.exists() {
        return Err(HinfError::Missing(shown));
    }
    let text = std::fs::read_to_string(&path).map_err(|source| HinfError::Io {
        path: shown.clone(),
        source,
    })?;
    let file: HinfFile = serde_json::from_str(&text).map_err(|source| HinfError::Parse {
        path: shown.clone(),
        source,
    })?;
    Hinf::new(&file).map_err(|e| match e {
        HinfError::Invalid(why) => HinfError::Invalid(format!("{shown}: {why}")),
        other => other,
    })
}
