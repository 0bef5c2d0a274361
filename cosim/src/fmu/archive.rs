//! An FMU archive unpacked into a temporary directory that is removed when the archive drops.

use std::fs::File;
use std::path::{Path, PathBuf};

use tempfile::TempDir;

use super::error::FmuError;
use super::model::ModelDescription;

/// An unpacked `.fmu` and its parsed model description.
#[derive(Debug)]
pub struct FmuArchive {
    file: PathBuf,
    dir: TempDir,
    model: ModelDescription,
}

/// The platform directory under `binaries/` for this build of the master.
pub const PLATFORM: &str = "linux64";

impl FmuArchive {
    /// Unpacks `file` and parses its modelDescription.xml.
    pub fn open(file: &Path) -> Result<Self, FmuError> {
        let io = |source| FmuError::Io {
            file: file.to_path_buf(),
            cause: source,
        };
        let zip_err = |source| FmuError::Zip {
            file: file.to_path_buf(),
            cause: source,
        };
        let reader = File::open(file).map_err(io)?;
        let mut zip = zip::ZipArchive::new(reader).map_err(zip_err)?;
        let dir = tempfile::Builder::new()
            .prefix("cosim-fmu-")
            .tempdir()
            .map_err(io)?;
        zip.extract(dir.path()).map_err(zip_err)?;
        // FMUs without resources still get a resource URI of an existing folder, which strict
        // exporters check (FMI 2.0 passes the location unconditionally).
        std::fs::create_dir_all(dir.path().join("resources")).map_err(io)?;
        let md_path = dir.path().join("modelDescription.xml");
        let text = std::fs::read_to_string(&md_path).map_err(|_| FmuError::MissingEntry {
            file: file.to_path_buf(),
            entry: "modelDescription.xml".into(),
        })?;
        let model = ModelDescription::parse(&text, &file.join("modelDescription.xml"))?;
        Ok(FmuArchive {
            file: file.to_path_buf(),
            dir,
            model,
        })
    }

    /// The `.fmu` file this was unpacked from.
    pub fn file(&self) -> &Path {
        &self.file
    }

    /// The parsed model description.
    pub fn model(&self) -> &ModelDescription {
        &self.model
    }

    /// Path of the shared library inside the archive, relative to its root.
    pub fn library_entry(&self) -> String {
        format!(
            "binaries/{PLATFORM}/{}.so",
            self.model.co_simulation.model_identifier
        )
    }

    /// Absolute path of the unpacked shared library.
    pub fn library_path(&self) -> PathBuf {
        self.dir.path().join(self.library_entry())
    }

    /// The `file:///.../resources` URI passed to fmi2Instantiate.
    pub fn resource_uri(&self) -> String {
        file_uri(&self.dir.path().join("resources"))
    }
}

/// A `file://` URI for an absolute path, percent-encoding the bytes URIs do not allow.
fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for &b in path.as_os_str().as_encoded_bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            uri.push(char::from(b));
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uri_encodes_spaces_and_keeps_slashes() {
        assert_eq!(file_uri(Path::new("/tmp/a b/res")), "file:///tmp/a%20b/res");
    }

    #[test]
    fn missing_file_names_it() {
        let err = FmuArchive::open(Path::new("/nonexistent/x.fmu")).unwrap_err();
        assert!(err.to_string().starts_with("/nonexistent/x.fmu: "), "{err}");
    }

    #[test]
    fn corrupt_archive_is_a_zip_error() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("bad.fmu");
        std::fs::write(&path, b"not a zip").unwrap();
        let err = FmuArchive::open(&path).unwrap_err();
        assert!(matches!(err, FmuError::Zip { .. }), "{err}");
    }
}
