//! The check of an FMU's committed model description: refused when stale or missing, written
//! in update mode, and the library's name held to the model's identifier.

use std::path::Path;

use fmi_export::committed::{check, checked_xml, CommittedError, UPDATE};
use fmi_export::{Context, Declare, Model, ModelError, ModelInfo, Values, Variables};

#[derive(Clone, Debug, Default, Variables)]
#[fmi(output)]
struct Outputs {
    #[fmi(unit = "1", description = "output")]
    y: f64,
}

#[derive(Clone, serde::Serialize, serde::Deserialize)]
struct Gain {
    y: OutputsRefs,
}

impl Model for Gain {
    const INFO: ModelInfo = ModelInfo {
        model_name: "Gain",
        model_identifier: "Gain",
        description: "y = 0",
        version: "1",
        default_stop_time: 1.0,
        default_step: 0.01,
    };
    fn declare(d: &mut Declare) -> Self {
        Gain {
            y: d.group::<Outputs>(),
        }
    }
    fn initialize(&mut self, _: f64, _: &mut Values, _: &mut Context) -> Result<(), ModelError> {
        Ok(())
    }
    fn outputs(&mut self, _: f64, _: &mut Values, _: &mut Context) -> Result<(), ModelError> {
        Ok(())
    }
    fn step(&mut self, _: f64, _: f64, _: &mut Values, _: &mut Context) -> Result<(), ModelError> {
        Ok(())
    }
}

/// A workspace with one export crate at `gain/export`.
fn workspace() -> (tempfile::TempDir, std::path::PathBuf) {
    let root = tempfile::tempdir().expect("temp dir");
    std::fs::write(root.path().join("Cargo.lock"), "").expect("Cargo.lock");
    let krate = root.path().join("gain").join("export");
    std::fs::create_dir_all(&krate).expect("crate dir");
    (root, krate)
}

fn committed(root: &Path) -> std::path::PathBuf {
    root.join("modelDescription").join("Gain.xml")
}

// One test: the update mode is an environment variable, shared by the whole process.
#[test]
fn a_stale_or_missing_file_is_refused_and_rewritten_in_update_mode() {
    let (root, krate) = workspace();
    let file = committed(root.path());
    let missing = check::<Gain>("Gain", &krate).expect_err("no file yet");
    assert!(
        matches!(&missing, CommittedError::Stale(p) if *p == file),
        "{missing}"
    );
    assert!(missing.to_string().contains("cargo xtask descriptions"));

    std::env::set_var(UPDATE, "1");
    let written = check::<Gain>("Gain", &krate);
    std::env::remove_var(UPDATE);
    assert_eq!(written.expect("written"), file);
    let xml = checked_xml::<Gain>().expect("valid table");
    assert_eq!(std::fs::read_to_string(&file).expect("written"), xml);
    assert_eq!(check::<Gain>("Gain", &krate).expect("current"), file);

    std::fs::write(&file, xml.replace("y = 0", "y = 1")).expect("edit");
    let stale = check::<Gain>("Gain", &krate).expect_err("edited by hand");
    assert!(matches!(stale, CommittedError::Stale(_)), "{stale}");
}

#[test]
fn the_library_must_carry_the_model_identifier() {
    let (_root, krate) = workspace();
    let e = check::<Gain>("gain", &krate).expect_err("wrong name");
    assert_eq!(
        e.to_string(),
        "the export crate's library is `gain`, the model's modelIdentifier `Gain`"
    );
}
