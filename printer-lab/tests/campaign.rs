//! The `quick` campaign through the packaged printer FMUs, asserting the qualitative findings
//! of the thesis experiments with the metrics of this project's runs (runs are deterministic:
//! the wind is seeded; like the thesis's experiments they run on ideal instruments and
//! drives), and the PNG figures of its report; and what a plan reads of the printer system
//! through the engine. Where the sampled controller's results differ from the thesis's
//! findings, the assertion says so (a finding that changed is a result).
//!
//! It needs `target/fmu/printer.ssp` (or `ORCHESTRATOR_PRINTER_SSP=path.ssp`); when it is
//! missing the test builds it with `cargo xtask package`, as `run.sh` does.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::AtomicBool;
use std::sync::OnceLock;

use printer_lab::campaign::{
    find, run_campaign, write_report, Facts, Metrics, Probe, RunResult, FIGURES, REPORT,
};

fn printer_ssp() -> PathBuf {
    static SSP: OnceLock<PathBuf> = OnceLock::new();
    SSP.get_or_init(|| {
        if let Some(path) = std::env::var_os("ORCHESTRATOR_PRINTER_SSP") {
            return PathBuf::from(path);
        }
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let ssp = root.join("target/fmu/printer.ssp");
        if !ssp.exists() {
            let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
            let status = Command::new(cargo)
                .current_dir(&root)
                .args(["xtask", "package"])
                .status()
                .expect("running cargo xtask package");
            assert!(status.success(), "cargo xtask package failed");
        }
        ssp
    })
    .clone()
}

#[test]
fn the_plan_reads_track_durations_and_anchors_from_the_printer_system() {
    let mut probe = Probe::new(&printer_ssp());
    // The thesis's tracks (Table 4-7: 39 m spiral, 22 m circle, 27 m square, 33 m full story,
    // within 3 %) over the speed, plus the ramps at both ends.
    for (track, length) in [
        ("spiral", 39.0),
        ("circle", 22.0),
        ("square", 27.0),
        ("full_story", 33.0),
    ] {
        for speed in [0.1, 0.3, 0.5] {
            let d = probe.track_end(track, speed).unwrap();
            let cruise = length / speed;
            assert!(
                d > 0.97 * cruise && d < 1.03 * cruise + 5.0,
                "{track} at {speed} m/s: {d} s against {cruise} s"
            );
        }
    }
    // SPEC 2: the drums at (+-6.823, +-4.549) m, numbered clockwise from bottom-left.
    assert_eq!(
        probe.nominal_anchors().unwrap(),
        [
            [-6.823, -4.549],
            [-6.823, 4.549],
            [6.823, 4.549],
            [6.823, -4.549]
        ]
    );
    let err = probe.track_end("spiral", 2.0).unwrap_err();
    assert_eq!(err.exit_code(), 1, "{err}");
    assert!(err.to_string().contains("speed"), "{err}");
    let mut nowhere = Probe::new(Path::new("nowhere.ssp"));
    let err = nowhere.track_end("spiral", 0.3).unwrap_err();
    assert_eq!(err.exit_code(), 2, "{err}");
    assert!(
        err.to_string().starts_with("nowhere.ssp: cannot read"),
        "{err}"
    );
}

fn metrics<'a>(results: &'a [RunResult], name: &str) -> &'a Metrics {
    let run = results
        .iter()
        .find(|r| r.spec.name == name)
        .unwrap_or_else(|| panic!("no run {name}"));
    run.outcome
        .as_ref()
        .unwrap_or_else(|e| panic!("run {name} failed: {e}"))
}

fn coarse_max(results: &[RunResult], name: &str) -> f64 {
    metrics(results, name).summary.coarse_error.unwrap().max
}

#[test]
fn the_quick_campaign_shows_the_thesis_findings() {
    let (runs, gallery) = find("quick")
        .unwrap()
        .plan(&mut Probe::new(&printer_ssp()))
        .unwrap();
    let (results, wall) =
        run_campaign(&printer_ssp(), runs, None, &AtomicBool::new(false)).unwrap();
    assert_eq!(results.len(), 11);
    assert!(results.iter().all(|r| r.outcome.is_ok()));

    // Feed-forward: the max coarse error falls by more than a hundredfold.
    let hinf = coarse_max(&results, "nominal hinf spiral 0.3");
    let ff = coarse_max(&results, "nominal hinf+ff spiral 0.3");
    let pi = coarse_max(&results, "nominal hinf+ff+pi spiral 0.3");
    assert!((50e-3..70e-3).contains(&hinf), "H-inf only: {hinf}");
    assert!(ff < hinf / 100.0, "FF {ff} against H-inf {hinf}");
    // With the plant matching the controller's model the sampled PI lowers it by a few per
    // cent only (the thesis's -50 % at 0.3 m/s is not reproduced; see the report).
    assert!(pi < ff && pi > 0.9 * ff, "PI {pi} against FF {ff}");
    // The thesis's setting for the PI: misaligned anchors and the controller on its nominal
    // geometry, so the FF works from a wrong cable geometry (worse than H-inf alone; with the
    // anchors identified online, the default, the FF stays below 1 mm here). The PI lowers
    // what the FF leaves, in max and more in RMS.
    let ff_mis = metrics(&results, "nominal hinf+ff misaligned")
        .summary
        .coarse_error
        .unwrap();
    let pi_mis = metrics(&results, "nominal hinf+ff+pi misaligned")
        .summary
        .coarse_error
        .unwrap();
    assert!(
        pi_mis.max < ff_mis.max,
        "PI {} against FF {}",
        pi_mis.max,
        ff_mis.max
    );
    assert!(ff_mis.max > 0.1, "FF misaligned {}", ff_mis.max);
    assert!(
        pi_mis.rms < 0.97 * ff_mis.rms,
        "PI {} against FF {}",
        pi_mis.rms,
        ff_mis.rms
    );

    // Fine stage: the nozzle error below the coarse one, all of the time within 1 mm. (Under
    // the order-dependent controller before the sampled one it was under half of it: the
    // sampled controller's coarse error is lower, its nozzle error a little higher.)
    let dual = metrics(&results, "nominal hinf+ff+pi+fine spiral 0.3");
    let (coarse, nozzle) = (
        dual.summary.coarse_error.unwrap(),
        dual.summary.nozzle_error.unwrap(),
    );
    assert!(
        nozzle.max < 0.7 * coarse.max && nozzle.max < 0.25e-3,
        "nozzle {} coarse {}",
        nozzle.max,
        coarse.max
    );
    assert_eq!(nozzle.within_1mm, 1.0);

    // Wind: centimetres of deflection open loop, tenths of a millimetre closed loop (the
    // thesis's order of 1e-4 m; the controller before the sampled one, with a wind
    // feed-forward, left hundredths).
    let open = metrics(&results, "open-loop wind").wind_deflection.unwrap();
    let closed = metrics(&results, "closed-loop wind")
        .wind_deflection
        .unwrap();
    assert!(open > 10e-3, "open-loop deflection {open}");
    assert!(open > 30.0 * closed, "open {open} closed {closed}");
    assert!(closed < 0.5e-3, "closed-loop deflection {closed}");

    // Peak torque and tension are reported, in the range of this track's loads.
    assert!(
        (2000.0..5000.0).contains(&dual.peak_torque),
        "{}",
        dual.peak_torque
    );
    assert!((20e3..40e3).contains(&dual.summary.peak_tension.unwrap()));

    let dir = tempfile::tempdir().unwrap();
    let report = write_report(dir.path(), "quick", &results, &gallery, wall).unwrap();
    assert_eq!(report, dir.path().join(REPORT));
    let text = std::fs::read_to_string(report).unwrap();
    assert!(
        text.contains("| nominal hinf+ff spiral 0.3 | 0.316 |"),
        "{text}"
    );
    assert!(
        text.contains("open loop 15.59 mm, closed loop 0.3018 mm"),
        "{text}"
    );
    assert!(
        text.contains("Nominal design: 0.3 m/s: 60.03 -> 0.32 mm"),
        "{text}"
    );
    assert!(!text.contains("not drawn"), "{text}");

    // The figures: each a PNG of the size its panels give (one equal-axes panel 850 x 800, one
    // time panel 1000 x 700, n stacked time panels 1000 x (40 + 300 n)), each linked.
    let expected = [
        ("fig6-01_stages_overview.png", (850, 800)),
        ("fig6-02_stages_error.png", (1000, 940)),
        ("fig6-12_cable_tensions.png", (1000, 700)),
        ("fig6-13_wind_rejection.png", (1000, 640)),
        ("fig6-15_misaligned_error.png", (1000, 700)),
        ("fig8-02_nozzle_error.png", (1000, 700)),
    ];
    let files: Vec<&str> = gallery.figures.iter().map(|f| f.file.as_str()).collect();
    assert_eq!(files, expected.map(|e| e.0));
    for (file, size) in expected {
        let path = dir.path().join(FIGURES).join(file);
        let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert_eq!(png_size(&bytes), Some(size), "{file}");
        assert!(
            text.contains(&format!("]({FIGURES}/{file})")),
            "{file} not linked"
        );
    }
}

/// Width and height from a PNG's IHDR chunk, which the format puts first: the 8-byte
/// signature, the chunk length and type, then width and height as big-endian u32.
fn png_size(bytes: &[u8]) -> Option<(u32, u32)> {
    let be = |at: usize| Some(u32::from_be_bytes(bytes.get(at..at + 4)?.try_into().ok()?));
    (bytes.starts_with(b"\x89PNG\r\n\x1a\n") && bytes.get(12..16) == Some(b"IHDR")).then_some(())?;
    Some((be(16)?, be(20)?))
}
