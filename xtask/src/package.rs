//! Building and zipping the FMUs and the printer system.

use std::fs::{self, File};
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

use crate::workspace::{cargo, Fmu, Workspace};
use crate::{descriptions, documentation, system};

/// `<out>/printer.ssp`: the system description with the FMUs it names as resources, and the
/// scenarios (`systems/scenarios/*.ssv`) under `resources/scenarios/`.
fn package_system(ws: &Workspace, out: &Path) -> Result<PathBuf> {
    let ssd = system::path(ws);
    let components = system::fmus(ws, &system::read(ws)?)?;
    let path = out.join("printer.ssp");
    let file = File::create(&path).with_context(|| format!("creating {}", path.display()))?;
    let mut zip = ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(CompressionMethod::Stored);
    zip.start_file("SystemStructure.ssd", opts)?;
    zip.write_all(&fs::read(&ssd).with_context(|| format!("reading {}", ssd.display()))?)?;
    zip.add_directory("resources/", opts)?;
    for f in components {
        zip.start_file(format!("resources/{}.fmu", f.id), opts)?;
        zip.write_all(&fs::read(out.join(format!("{}.fmu", f.id)))?)?;
    }
    let scenarios = ws.root.join("systems").join("scenarios");
    zip.add_directory("resources/scenarios/", opts)?;
    add_dir(&mut zip, &scenarios, "resources/scenarios/", opts)
        .with_context(|| format!("packaging {}", scenarios.display()))?;
    zip.finish()?;
    Ok(path)
}

fn build_release(ws: &Workspace) -> Result<()> {
    let mut cmd = cargo();
    cmd.current_dir(&ws.root).args(["build", "--release"]);
    for f in &ws.fmus {
        cmd.args(["-p", &f.package]);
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

fn package_one(ws: &Workspace, f: &Fmu, out: &Path) -> Result<PathBuf> {
    let (xml, md) = descriptions::read(ws, &f.id)?;
    let doc = documentation::html(&md)
        .with_context(|| format!("{}", descriptions::path(ws, &f.id).display()))?;
    let lib = ws.target.join("release").join(format!("lib{}.so", f.id));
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
    let resources = f.dir.join("resources");
    if resources.is_dir() {
        add_dir(&mut zip, &resources, "resources/", opts)?;
    }
    zip.finish()?;
    Ok(path)
}

/// Brings the descriptions up to date, builds every FMU in release mode and writes
/// `<out>/<id>.fmu` and `<out>/printer.ssp`.
pub fn package_all(ws: &Workspace, out: &Path) -> Result<()> {
    write_descriptions(ws)?;
    build_release(ws)?;
    fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    for f in &ws.fmus {
        let path = package_one(ws, f, out)?;
        println!("packaged {}", path.display());
    }
    println!("packaged {}", package_system(ws, out)?.display());
    Ok(())
}

/// Rewrites the model descriptions and completes the system file.
pub fn write_descriptions(ws: &Workspace) -> Result<()> {
    descriptions::update(ws)?;
    system::write(ws)
}
