//! Observer tests on hand-made output ports: summary statistics and plot files.

use super::*;
use cosim::master::Ports;
use cosim::observe::Observer;

/// One component with Real outputs `reals` and Boolean outputs `bools`.
fn ports(reals: &[&str], bools: &[&str]) -> Vec<Ports> {
    vec![Ports {
        real_vrs: (0..reals.len() as u32).collect(),
        real: vec![0.0; reals.len()],
        real_names: reals.iter().map(|s| s.to_string()).collect(),
        bool_vrs: (0..bools.len() as u32).collect(),
        bool: vec![0; bools.len()],
        bool_names: bools.iter().map(|s| s.to_string()).collect(),
        ..Ports::default()
    }]
}

#[test]
fn summary_computes_error_statistics_peak_tension_and_slack_events() {
    let mut out = ports(&["e_A", "e_B", "tension_1", "tension_3"], &["slack"]);
    let names = vec!["printer".to_string()];
    let mut s = Summary::new();
    s.start(&names, &out).unwrap();
    for k in 0..100 {
        let t = k as f64 * 0.01;
        // e_A: 0.5 mm for the first half, 3 mm for the second; e_B: 10 mm throughout.
        out[0].real[0] = if k < 50 { 0.5e-3 } else { 3e-3 };
        out[0].real[1] = -10e-3;
        out[0].real[2] = 100.0 + k as f64;
        out[0].real[3] = if k == 70 { 500.0 } else { 0.0 };
        // Slack in points 10..20 and 40..41: two events.
        out[0].bool[0] = i32::from((10..20).contains(&k) || k == 40);
        s.record(t, &out).unwrap();
    }
    s.finish(None).unwrap();
    let r = s.report();
    let a = r.coarse_error.unwrap();
    assert!((a.max - 3e-3).abs() < 1e-15);
    assert!(
        (a.rms - ((0.25e-6 + 9e-6) / 2.0f64).sqrt()).abs() < 1e-12,
        "rms {}",
        a.rms
    );
    assert_eq!((a.within_1mm, a.within_5mm), (0.5, 1.0));
    let b = r.nozzle_error.unwrap();
    assert!(
        (b.max - 10e-3).abs() < 1e-15 && (b.rms - 10e-3).abs() < 1e-15,
        "|e| is used"
    );
    assert_eq!((b.within_1mm, b.within_5mm), (0.0, 0.0));
    assert_eq!(r.peak_tension, Some(500.0));
    assert_eq!(r.slack_events, Some(2));
    assert_eq!(r.points, 100);
    assert!((r.simulated - 0.99).abs() < 1e-12);
    let md = r.to_markdown();
    assert!(
        md.contains("| coarse error e_A: max | 3.000 mm |") && md.contains("| slack events | 2 |"),
        "{md}"
    );
}

#[test]
fn summary_of_a_system_without_printer_signals_has_only_timing() {
    let out = ports(&["x"], &[]);
    let mut s = Summary::new();
    s.start(&["osc".into()], &out).unwrap();
    s.record(0.0, &out).unwrap();
    s.finish(None).unwrap();
    let r = s.report();
    assert_eq!(
        (
            r.coarse_error,
            r.nozzle_error,
            r.peak_tension,
            r.slack_events
        ),
        (None, None, None, None)
    );
    assert!(!r.to_markdown().contains("e_A"));
}

#[test]
fn plots_are_drawn_for_the_printer_signals_present() {
    let dir = tempfile::tempdir().unwrap();
    let names = [
        "x_ref",
        "y_ref",
        "x_B",
        "y_B",
        "e_A",
        "e_B",
        "tension_1",
        "tension_2",
    ];
    let mut out = ports(&names, &[]);
    let mut p = Plots::new(dir.path(), 2001);
    p.start(&["printer".into()], &out).unwrap();
    for k in 0..=2000 {
        let t = k as f64 * 0.005;
        let (s, c) = (t * 0.6).sin_cos();
        let r = 0.5 + 0.01 * (3.0 * t).sin();
        out[0].real.copy_from_slice(&[
            0.5 * c,
            0.5 * s,
            r * c,
            r * s,
            (r - 0.5).abs(),
            0.002 * (5.0 * t).cos().abs(),
            400.0 + 20.0 * s,
            380.0 - 15.0 * c,
        ]);
        p.record(t, &out).unwrap();
    }
    p.finish(None).unwrap();
    let files: Vec<String> = p
        .written()
        .iter()
        .map(|f| f.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(files, ["track.png", "errors.png", "tensions.png"]);
    for f in p.written() {
        let bytes = std::fs::read(f).unwrap();
        assert!(
            bytes.starts_with(b"\x89PNG") && bytes.len() > 10_000,
            "{} is {} bytes",
            f.display(),
            bytes.len()
        );
    }
}

#[test]
fn no_plots_without_printer_signals() {
    let dir = tempfile::tempdir().unwrap();
    let out = ports(&["x", "v"], &[]);
    let mut p = Plots::new(dir.path(), 10);
    p.start(&["osc".into()], &out).unwrap();
    p.record(0.0, &out).unwrap();
    p.finish(None).unwrap();
    assert!(p.written().is_empty());
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

#[test]
fn tick_labels_get_the_decimals_their_spacing_needs() {
    assert_eq!(super::chart::decimals(10.0), 0);
    assert_eq!(super::chart::decimals(0.01), 3);
    assert_eq!(super::chart::decimals(2e-6), 7);
    assert_eq!(super::chart::decimals(0.0), 1);
}
