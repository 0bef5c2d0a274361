//! Shared by the integration tests: the packaged fixture FMU and SSP files written on the fly.

#![allow(dead_code)] // each test binary uses a different part

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The fixture oscillator's `.fmu`, built and zipped once per test binary.
///
/// `ORCHESTRATOR_FIXTURE_FMU` names an existing archive instead. Otherwise the fixture's cdylib
/// is built in release mode in its own target directory (`target/orchestrator-fixture`), so the
/// build never waits on the lock of the `cargo test` that runs it and always reflects the
/// current fixture source, and zipped with the model description the export layer writes from
/// the variable table. (`cargo xtask package` does the same but also rewrites the committed
/// `modelDescription/` files, which a test must not touch.)
pub fn fixture_fmu() -> PathBuf {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        if let Some(path) = std::env::var_os("ORCHESTRATOR_FIXTURE_FMU") {
            return PathBuf::from(path);
        }
        let root = Path::new(env!("CARGO_MANIFEST_DIR"))
            .parent()
            .expect("workspace root")
            .to_path_buf();
        let target = root.join("target").join("orchestrator-fixture");
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let status = Command::new(cargo)
            .current_dir(&root)
            .env("CARGO_TARGET_DIR", &target)
            .args([
                "build",
                "--quiet",
                "--release",
                "--package",
                "fixture-export",
            ])
            .status()
            .expect("running cargo build");
        assert!(
            status.success(),
            "cargo build --release -p fixture-export failed"
        );
        let binary = std::fs::read(target.join("release").join("libOscillator.so"))
            .expect("the fixture's shared library");
        let xml = fmi_export::description::model_description::<fixture_model::Oscillator>()
            .expect("the fixture's variable table");
        let fmu = target.join("Oscillator.fmu");
        let mut zip = zip::ZipWriter::new(std::fs::File::create(&fmu).expect("creating the FMU"));
        let opts = zip::write::SimpleFileOptions::default();
        for (name, bytes) in [
            ("modelDescription.xml", xml.as_bytes()),
            ("binaries/linux64/Oscillator.so", &binary),
        ] {
            zip.start_file(name, opts).expect("zip entry");
            zip.write_all(bytes).expect("zip write");
        }
        zip.add_directory("resources/", opts)
            .expect("zip directory");
        zip.finish().expect("zip finish");
        fmu
    })
    .clone()
}

/// Oscillator parameters as the fixture declares them (m, c, k).
pub const M: f64 = 1.0;
/// Damping [N s/m].
pub const C: f64 = 0.4;
/// Stiffness [N/m].
pub const K: f64 = 39.478_417_604_357_43;

/// Writes `SystemStructure.ssd` in `dir` with `components` (name, fmu), `connections`
/// (from comp.var, to comp.var), Real parameters (comp, name, value) and a stop time.
pub fn write_ssd(
    dir: &Path,
    components: &[(&str, &Path)],
    connections: &[(&str, &str)],
    params: &[(&str, &str, f64)],
    stop: f64,
) -> PathBuf {
    let mut s = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssd:SystemStructureDescription version=\"1.0\" name=\"test\" \
         xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
         xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         xmlns:osp=\"http://opensimulationplatform.com/SSP/OSPAnnotations\">\n  <ssd:System name=\"test\">\n    <ssd:Elements>\n",
    );
    for (name, fmu) in components {
        s += &format!(
            "      <ssd:Component name=\"{name}\" source=\"{}\">\n",
            fmu.display()
        );
        let mine: Vec<_> = params.iter().filter(|p| p.0 == *name).collect();
        if !mine.is_empty() {
            s += "        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>\n          <ssv:ParameterSet version=\"1.0\" name=\"p\"><ssv:Parameters>\n";
            for (_, var, value) in mine {
                s += &format!("            <ssv:Parameter name=\"{var}\"><ssv:Real value=\"{value}\"/></ssv:Parameter>\n");
            }
            s += "          </ssv:Parameters></ssv:ParameterSet>\n        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>\n";
        }
        s += "      </ssd:Component>\n";
    }
    s += "    </ssd:Elements>\n    <ssd:Connections>\n";
    for (from, to) in connections {
        let (fc, fv) = from.split_once('.').expect("comp.var");
        let (tc, tv) = to.split_once('.').expect("comp.var");
        s += &format!("      <ssd:Connection startElement=\"{fc}\" startConnector=\"{fv}\" endElement=\"{tc}\" endConnector=\"{tv}\"/>\n");
    }
    s += &format!(
        "    </ssd:Connections>\n  </ssd:System>\n  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{stop}\">\n    <ssd:Annotations>\n      \
         <ssc:Annotation type=\"com.opensimulationplatform\"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"0.005\"/></osp:Algorithm></ssc:Annotation>\n    \
         </ssd:Annotations>\n  </ssd:DefaultExperiment>\n</ssd:SystemStructureDescription>\n"
    );
    let path = dir.join("SystemStructure.ssd");
    std::fs::write(&path, s).expect("writing the SSD");
    path
}

/// Writes `SystemStructure.ssd` in `dir` with the fixture alone, as component `osc`, its Real
/// parameters `params` (name, value) and a stop time.
pub fn oscillator_ssd(dir: &Path, params: &[(&str, f64)], stop: f64) -> PathBuf {
    let fmu = fixture_fmu();
    let params: Vec<(&str, &str, f64)> = params.iter().map(|&(n, v)| ("osc", n, v)).collect();
    write_ssd(dir, &[("osc", &fmu)], &[], &params, stop)
}

/// Reads a results CSV: the header and the rows as numbers.
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).expect("reading the CSV");
    let mut lines = text.lines();
    let header = lines
        .next()
        .expect("a header")
        .split(',')
        .map(String::from)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().expect("a number")).collect())
        .collect();
    (header, rows)
}

/// The column of `name` in a header.
pub fn column(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"))
}
