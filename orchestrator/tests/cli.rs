//! The built `orchestrator` binary: exit codes, one-line errors naming the file and element,
//! and a successful run's files.

#[path = "../../cosim/tests/common/mod.rs"]
mod common;

use std::io::Write;
use std::path::Path;
use std::process::{Command, Output};

use common::{fixture_fmu, oscillator_ssd, read_csv, write_ssd};

fn orchestrator(args: &[&str], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("running orchestrator")
}

/// Exit code and the stderr line starting with "orchestrator:".
fn failure(out: &Output) -> (i32, String) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    let line = stderr
        .lines()
        .find(|l| l.starts_with("orchestrator:"))
        .unwrap_or_default()
        .to_string();
    (out.status.code().unwrap_or(-1), line)
}

#[test]
fn bad_input_exits_2_with_one_line_naming_file_and_element() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let fmu = fixture_fmu();
    let fmu_s = fmu.to_str().unwrap();
    std::fs::write(d.join("corrupt.fmu"), b"PK\x03\x04 truncated").unwrap();
    let good = oscillator_ssd(d, &[], 1.0);
    let ssd_text = std::fs::read_to_string(&good).unwrap();
    std::fs::write(
        d.join("broken.ssd"),
        ssd_text.replace("</ssd:Elements>", "</ssd:Element>"),
    )
    .unwrap();
    std::fs::write(d.join("unknown.ssd"), ssd_text.replace("</ssd:Connections>", "<ssd:Connection startElement=\"osc\" startConnector=\"x\" endElement=\"nozzle\" endConnector=\"F\"/></ssd:Connections>")).unwrap();
    std::fs::write(d.join("causality.ssd"), ssd_text.replace("</ssd:Connections>", "<ssd:Connection startElement=\"osc\" startConnector=\"F\" endElement=\"osc\" endConnector=\"x\"/></ssd:Connections>")).unwrap();
    let nowhere = write_ssd(d, &[("osc", Path::new("nowhere.fmu"))], &[], &[], 1.0);
    std::fs::rename(&nowhere, d.join("nowhere.ssd")).unwrap();
    std::fs::write(&good, &ssd_text).unwrap();
    // An archive with a valid model description but no binary, and one whose binary is junk.
    let xml = fmi_export::description::model_description::<fixture_model::Oscillator>().unwrap();
    for (name, binary) in [
        ("nobinary.fmu", None),
        ("junk.fmu", Some(&b"not an ELF file"[..])),
    ] {
        let mut zip = zip::ZipWriter::new(std::fs::File::create(d.join(name)).unwrap());
        zip.start_file(
            "modelDescription.xml",
            zip::write::SimpleFileOptions::default(),
        )
        .unwrap();
        zip.write_all(xml.as_bytes()).unwrap();
        if let Some(bytes) = binary {
            zip.start_file(
                "binaries/linux64/Oscillator.so",
                zip::write::SimpleFileOptions::default(),
            )
            .unwrap();
            zip.write_all(bytes).unwrap();
        }
        zip.finish().unwrap();
    }
    let broken_line = ssd_text
        .lines()
        .position(|l| l.contains("</ssd:Elements>"))
        .unwrap()
        + 1;
    let cases: Vec<(Vec<&str>, String)> = vec![
        (
            vec!["run", "--fmu", "missing.fmu"],
            "missing.fmu: cannot read FMU".into(),
        ),
        (
            vec!["run", "--fmu", "corrupt.fmu"],
            "corrupt.fmu: not a valid FMU archive".into(),
        ),
        (
            vec!["inspect", "corrupt.fmu"],
            "corrupt.fmu: not a valid FMU archive".into(),
        ),
        (
            vec!["run", "--fmu", "nobinary.fmu"],
            "nobinary.fmu: missing binaries/linux64/Oscillator.so".into(),
        ),
        (
            vec!["run", "--fmu", "junk.fmu"],
            "junk.fmu: cannot load binaries/linux64/Oscillator.so: ".into(),
        ),
        (
            vec!["run", "--ssp", "missing.ssp"],
            "missing.ssp: cannot read".into(),
        ),
        (
            vec!["run", "--ssp", "broken.ssd"],
            format!("broken.ssd:{broken_line}:5: XML syntax error"),
        ),
        (
            vec!["run", "--ssp", "nowhere.ssd"],
            "nowhere.ssd: Component 'osc': ".to_string(),
        ),
        (
            vec!["run", "--ssp", "unknown.ssd"],
            "unknown.ssd: connection osc.x -> nozzle.F: no component named 'nozzle'".into(),
        ),
        (
            vec!["run", "--ssp", "causality.ssd"],
            "causality.ssd: connection osc.F -> osc.x: osc.F has causality input, expected output"
                .into(),
        ),
        (
            vec!["run", "--fmu", fmu_s, "--param", "Oscillator.mass=2"],
            "--param (Oscillator.mass = 2): component 'Oscillator' has no variable 'mass'".into(),
        ),
        (
            vec!["run", "--fmu", fmu_s, "--param", "Oscillator.m=heavy"],
            "'heavy' is not a valid Real for Oscillator.m".into(),
        ),
        (
            vec!["run", "--fmu", fmu_s, "--param", "Nozzle.m=1"],
            "no component named 'Nozzle'".into(),
        ),
        (
            vec!["run", "--fmu", fmu_s, "--param", "m=1"],
            "--param m=1: expected COMP.VAR=VALUE".into(),
        ),
        (
            vec!["campaign", "hurricane", "--out", "result"],
            "campaign hurricane: unknown campaign; known: quick, thesis, sensors, pretension"
                .into(),
        ),
    ];
    for (args, want) in cases {
        let mut full = args.clone();
        if full[0] == "run" {
            full.extend(["--out", "result"]);
        }
        let out = orchestrator(&full, d);
        let (code, line) = failure(&out);
        assert_eq!(
            code,
            2,
            "{args:?}: exit code {code}, stderr {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(line.contains(&want), "{args:?}: '{line}' lacks '{want}'");
        assert_eq!(
            String::from_utf8_lossy(&out.stderr).lines().count(),
            1,
            "{args:?}: one line"
        );
        assert!(
            !d.join("result").exists(),
            "{args:?} left an output directory"
        );
    }
}

#[test]
fn run_writes_csv_and_summary_and_inspect_lists_variables() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = fixture_fmu();
    // A plot left by an earlier printer run must not pass for this run's.
    std::fs::create_dir_all(dir.path().join("res")).unwrap();
    std::fs::write(dir.path().join("res/track.png"), b"old").unwrap();
    let out = orchestrator(
        &[
            "run",
            "--fmu",
            fmu.to_str().unwrap(),
            "--stop",
            "1",
            "--param",
            "Oscillator.x0=0.1",
            "--columns",
            "Oscillator.x,Oscillator.a",
            "--out",
            "res",
        ],
        dir.path(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("Run completed") && stdout.contains("real-time factor"),
        "{stdout}"
    );
    let (header, rows) = read_csv(&dir.path().join("res/results.csv"));
    assert_eq!(header, ["time", "Oscillator.x", "Oscillator.a"]);
    assert_eq!(rows.len(), 201);
    assert_eq!(rows[0][..2], [0.0, 0.1]);
    assert!(
        (rows[0][2] + common::K * 0.1).abs() < 1e-12,
        "a(0) = -k x0 / m"
    );
    assert!(
        !dir.path().join("res/track.png").exists(),
        "stale plot removed"
    );
    assert!(std::fs::read_to_string(dir.path().join("res/summary.md"))
        .unwrap()
        .contains("| communication points | 201 |"));

    let out = orchestrator(&["inspect", fmu.to_str().unwrap()], dir.path());
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    for want in [
        "model 'Oscillator'",
        "binaries/linux64/Oscillator.so",
        "output<-F",
        "N/m",
    ] {
        assert!(
            text.contains(want),
            "inspect output lacks '{want}':\n{text}"
        );
    }
}

#[test]
fn a_failing_run_exits_1_and_keeps_results() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = oscillator_ssd(dir.path(), &[("c", -1.0)], 1.0);
    let out = orchestrator(
        &["run", "--ssp", ssd.to_str().unwrap(), "--out", "res"],
        dir.path(),
    );
    let (code, line) = failure(&out);
    assert_eq!(code, 1);
    assert!(
        line.contains("component 'osc' at t = 0 s: ") && line.contains("parameter c"),
        "{line}"
    );
    assert!(dir.path().join("res/results.csv").is_file());
}

#[test]
fn ctrl_c_stops_the_run_with_exit_130_and_a_complete_csv() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = fixture_fmu();
    // Long enough (10^7 steps) that the signal arrives mid-run.
    let child = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args([
            "run",
            "--fmu",
            fmu.to_str().unwrap(),
            "--stop",
            "50000",
            "--columns",
            "Oscillator.x",
            "--out",
            "res",
        ])
        .current_dir(dir.path())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let csv = dir.path().join("res/results.csv");
    let began = std::time::Instant::now();
    while std::fs::metadata(&csv).map_or(0, |m| m.len()) < 100_000 && began.elapsed().as_secs() < 60
    {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let kill = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let out = child.wait_with_output().unwrap();
    let (code, line) = failure(&out);
    assert_eq!(code, 130, "{line}");
    assert!(line.contains("interrupted at t = "), "{line}");
    let (header, rows) = read_csv(&csv);
    assert_eq!(header, ["time", "Oscillator.x"]);
    assert!(
        rows.len() > 1000 && rows.len() < 10_000_001,
        "{} rows",
        rows.len()
    );
    let last = rows.last().unwrap();
    assert_eq!(last.len(), 2, "the last row is complete");
    assert!(
        (last[0] - (rows.len() - 1) as f64 * 0.005).abs() < 1e-6,
        "rows are consecutive points up to the interrupt"
    );
}
