//! Building, describing and zipping the FMUs.

use std::fs::{self, File};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

use crate::fmus::{Fmu, FMUS};

/// The workspace root (the parent of this crate).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"))
}

/// Writes `modelDescription/<id>.xml` for every FMU, from its variable table.
pub fn write_descriptions(root: &Path) -> Result<()> {
    let dir = root.join("modelDescription");
    fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    for f in FMUS {
        let xml = f
            .xml()
            .with_context(|| format!("{}: variable table", f.id))?;
        let path = dir.join(format!("{}.xml", f.id));
        fs::write(&path, xml).with_context(|| format!("writing {}", path.display()))?;
        println!("wrote {}", path.display());
    }
    let systems = root.join("systems");
    fs::create_dir_all(&systems).with_context(|| format!("creating {}", systems.display()))?;
    let ssd = systems.join("printer.ssd");
    fs::write(&ssd, crate::system::printer_ssd()?)
        .with_context(|| format!("writing {}", ssd.display()))?;
    println!("wrote {}", ssd.display());
    Ok(())
}

/// `<out>/printer.ssp`: the system description with the FMUs it names as resources, and the
/// scenarios (`systems/scenarios/*.ssv`) under `resources/scenarios/`.
fn package_system(root: &Path, out: &Path) -> Result<PathBuf> {
    let path = out.join("printer.ssp");
    let file = File::create(&path).with_context(|| format!("creating {}", path.display()))?;
    let mut zip = ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(CompressionMethod::Stored);
    zip.start_file("SystemStructure.ssd", opts)?;
    zip.write_all(&fs::read(root.join("systems").join("printer.ssd"))?)?;
    zip.add_directory("resources/", opts)?;
    for f in FMUS.iter().filter(|f| f.component.is_some()) {
        zip.start_file(format!("resources/{}.fmu", f.id), opts)?;
        zip.write_all(&fs::read(out.join(format!("{}.fmu", f.id)))?)?;
    }
    let scenarios = root.join("systems").join("scenarios");
    zip.add_directory("resources/scenarios/", opts)?;
    add_dir(&mut zip, &scenarios, "resources/scenarios/", opts)
        .with_context(|| format!("packaging {}", scenarios.display()))?;
    zip.finish()?;
    Ok(path)
}

fn build_release(root: &Path) -> Result<()> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.current_dir(root).args(["build", "--release"]);
    for f in FMUS {
        cmd.args(["-p", f.package]);
    }
    let status = cmd.status().context("running cargo build")?;
    if !status.success() {
        bail!("cargo build --release of the FMU crates failed");
    }
    Ok(())
}

fn add_dir(
    zip: &mut ZipWriter<File>,
    src: &Path,
    prefix: &str,
    opts: SimpleFileOptions,
) -> Result<()> {
    let mut entries: Vec<_> = fs::read_dir(src)?.collect::<Result<_, _>>()?;
    entries.sort_by_key(|e| e.file_name());
    for e in entries {
        let name = format!("{prefix}{}", e.file_name().to_string_lossy());
        if e.file_type()?.is_dir() {
            zip.add_directory(format!("{name}/"), opts)?;
            add_dir(zip, &e.path(), &format!("{name}/"), opts)?;
        } else {
            zip.start_file(name, opts)?;
            zip.write_all(&fs::read(e.path())?)?;
        }
    }
    Ok(())
}

fn package_one(root: &Path, f: &Fmu, out: &Path) -> Result<PathBuf> {
    let xml = f
        .xml()
        .with_context(|| format!("{}: variable table", f.id))?;
    let doc = (f.doc)().with_context(|| format!("{}: variable table", f.id))?;
    let lib = target_dir(root)
        .join("release")
        .join(format!("lib{}.so", f.id));
    let binary = fs::read(&lib).with_context(|| format!("reading {}", lib.display()))?;
    let path = out.join(format!("{}.fmu", f.id));
    let file = File::create(&path).with_context(|| format!("creating {}", path.display()))?;
    let mut zip = ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(CompressionMethod::Deflated);
    zip.start_file("modelDescription.xml", opts)?;
    zip.write_all(xml.as_bytes())?;
    zip.add_directory("binaries/", opts)?;
    zip.add_directory("binaries/linux64/", opts)?;
    zip.start_file(
        format!("binaries/linux64/{}.so", f.id),
        opts.unix_permissions(0o755),
    )?;
    zip.write_all(&binary)?;
    zip.add_directory("documentation/", opts)?;
    zip.start_file("documentation/index.html", opts)?;
    zip.write_all(doc.as_bytes())?;
    zip.add_directory("resources/", opts)?;
    let resources = root.join(f.dir).join("resources");
    if resources.is_dir() {
        add_dir(&mut zip, &resources, "resources/", opts)?;
    }
    zip.finish()?;
    Ok(path)
}

/// Builds every FMU in release mode and writes `<out>/<id>.fmu`.
pub fn package_all(root: &Path, out: &Path) -> Result<()> {
    write_descriptions(root)?;
    build_release(root)?;
    fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    for f in FMUS {
        let path = package_one(root, f, out)?;
        println!("packaged {}", path.display());
    }
    println!("packaged {}", package_system(root, out)?.display());
    Ok(())
}
