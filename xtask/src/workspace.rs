//! The FMUs of the workspace, found in its manifests (`cargo metadata`).
//!
//! An FMU is a workspace package with a `cdylib` library that depends on `fmi-export`: the
//! export crate of one model. Nothing here names a model, so a new FMU is found by being
//! added to the workspace.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};
use serde::Deserialize;

/// The export layer every FMU's library depends on.
const EXPORT_LAYER: &str = "fmi-export";

/// One FMU of the workspace.
#[derive(Debug, Clone, PartialEq)]
pub struct Fmu {
    /// `modelIdentifier`: the library's name, and so the binary's and the archive's.
    pub id: String,
    /// The Cargo package of the library.
    pub package: String,
    /// The folder whose `resources/` subfolder (if any) goes into the archive: the model crate
    /// the export crate wraps (its one path dependency besides the export layer), or the
    /// export crate itself.
    pub dir: PathBuf,
}

/// The workspace: its root, its target folder and its FMUs, sorted by identifier.
#[derive(Debug)]
pub struct Workspace {
    /// The folder of the workspace's Cargo.toml.
    pub root: PathBuf,
    /// Cargo's target folder.
    pub target: PathBuf,
    /// The FMUs.
    pub fmus: Vec<Fmu>,
}

#[derive(Deserialize)]
struct Metadata {
    workspace_root: PathBuf,
    target_directory: PathBuf,
    packages: Vec<Package>,
}

#[derive(Deserialize)]
struct Package {
    name: String,
    manifest_path: PathBuf,
    targets: Vec<Target>,
    dependencies: Vec<Dependency>,
}

#[derive(Deserialize)]
struct Target {
    name: String,
    kind: Vec<String>,
}

#[derive(Deserialize)]
struct Dependency {
    name: String,
    kind: Option<String>,
    path: Option<PathBuf>,
}

/// `cargo`, as Cargo names itself to the programs it runs.
pub fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

/// Runs `cmd` and returns its standard output; on failure, says what failed with everything
/// it printed that was not passed through.
pub fn output(cmd: &mut Command, what: &str) -> Result<Vec<u8>> {
    let out = cmd
        .output()
        .with_context(|| format!("{what}: cannot start"))?;
    if !out.status.success() {
        let text = |b: &[u8]| String::from_utf8_lossy(b).trim().to_string();
        bail!("{what} failed:\n{}{}", text(&out.stdout), text(&out.stderr));
    }
    Ok(out.stdout)
}

impl Workspace {
    /// Reads the workspace that holds this crate.
    pub fn load() -> Result<Workspace> {
        let manifest = Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml");
        let mut cmd = cargo();
        cmd.args(["metadata", "--format-version", "1", "--no-deps"])
            .arg("--manifest-path")
            .arg(&manifest);
        let out = output(&mut cmd, "cargo metadata")?;
        let meta: Metadata =
            serde_json::from_slice(&out).context("reading cargo metadata's output")?;
        let mut fmus: Vec<Fmu> = meta.packages.iter().filter_map(fmu).collect();
        fmus.sort_by(|a, b| a.id.cmp(&b.id));
        if let Some(w) = fmus.windows(2).find(|w| w[0].id == w[1].id) {
            bail!(
                "packages {} and {} both export an FMU named {}",
                w[0].package,
                w[1].package,
                w[0].id
            );
        }
        Ok(Workspace {
            root: meta.workspace_root,
            target: meta.target_directory,
            fmus,
        })
    }

    /// The FMU whose identifier is `id`.
    pub fn fmu(&self, id: &str) -> Option<&Fmu> {
        self.fmus.iter().find(|f| f.id == id)
    }
}

/// The FMU a package exports, if it is an export crate.
fn fmu(p: &Package) -> Option<Fmu> {
    let library = p
        .targets
        .iter()
        .find(|t| t.kind.iter().any(|k| k == "cdylib"))?;
    let normal = p.dependencies.iter().filter(|d| d.kind.is_none());
    let (layer, models): (Vec<&Dependency>, Vec<&Dependency>) =
        normal.partition(|d| d.name == EXPORT_LAYER);
    if layer.is_empty() {
        return None;
    }
    let own = p.manifest_path.parent().unwrap_or(Path::new("."));
    let paths: Vec<&PathBuf> = models.iter().filter_map(|d| d.path.as_ref()).collect();
    let dir = match paths.as_slice() {
        [model] => model.to_path_buf(),
        _ => own.to_path_buf(),
    };
    Some(Fmu {
        id: library.name.clone(),
        package: p.name.clone(),
        dir,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_export_crate_is_found_with_the_crate_it_wraps() {
        let ws = Workspace::load().expect("cargo metadata");
        let fixture = ws.fmu("Oscillator").expect("the fixture FMU");
        assert_eq!(fixture.package, "fixture-export");
        assert_eq!(fixture.dir, ws.root.join("tests").join("fixture"));
        // The model crate depends on the export layer too, but exports nothing.
        assert!(ws.fmus.iter().all(|f| f.package != "fixture-model"));
        for f in &ws.fmus {
            assert!(
                f.dir.join("Cargo.toml").is_file(),
                "{}: {}",
                f.id,
                f.dir.display()
            );
        }
    }

    #[test]
    fn every_fmu_has_a_committed_model_description_and_no_other_file_is_there() {
        let ws = Workspace::load().expect("cargo metadata");
        let dir = ws.root.join("modelDescription");
        let mut files: Vec<String> = std::fs::read_dir(&dir)
            .expect("modelDescription/")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        files.sort();
        let expected: Vec<String> = ws.fmus.iter().map(|f| format!("{}.xml", f.id)).collect();
        assert_eq!(files, expected, "run `cargo xtask descriptions`");
    }
}
