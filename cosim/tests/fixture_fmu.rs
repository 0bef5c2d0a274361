//! The fixture oscillator (m x'' + c x' + k x = F, exact over a held-force step) run through
//! the whole engine: SSP file, FMU import, execution, master, CSV. Compared with the analytic
//! solution, and, for two coupled instances, with the exchange each algorithm prescribes.

mod common;

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use common::{column, fixture_fmu, oscillator_ssd, read_csv, write_ssd, C, K, M};
use cosim::execution::{Execution, ExecutionError, Source, System};
use cosim::master::{Algorithm, ConfigError, RunError, RunStats};
use cosim::observe::CsvWriter;

const H: f64 = 0.005;

/// Runs the system of `ssd` with every output to `dir/results.csv`.
fn run(ssd: &Path, dir: &Path, algorithm: Algorithm) -> (Result<RunStats, RunError>, PathBuf) {
    let system = System::load(&Source::Ssp(ssd.to_path_buf())).unwrap();
    let mut sim = Execution::new(&system)
        .algorithm(algorithm)
        .build()
        .unwrap();
    std::fs::create_dir_all(dir).unwrap();
    let csv_path = dir.join("results.csv");
    let mut csv = CsvWriter::create(&csv_path, None).unwrap();
    let result = sim.run(&mut [&mut csv], &AtomicBool::new(false));
    (result, csv_path)
}

/// Step response from rest to a force `f` applied at t = 0, written out independently.
fn step_response(t: f64, f: f64) -> f64 {
    let sigma = C / (2.0 * M);
    let wd = (K / M - sigma * sigma).sqrt();
    f / K * (1.0 - (-sigma * t).exp() * ((wd * t).cos() + sigma / wd * (wd * t).sin()))
}

#[test]
fn step_response_through_the_engine_matches_the_analytic_solution() {
    let dir = tempfile::tempdir().unwrap();
    // The force is an input's start value, set from the SSP ParameterBinding.
    let ssd = oscillator_ssd(dir.path(), &[("F", 2.0)], 10.0);
    let (result, csv) = run(&ssd, &dir.path().join("out"), Algorithm::GaussSeidel);
    assert_eq!(result.unwrap().steps, 2000);
    let (header, rows) = read_csv(&csv);
    assert_eq!(header, ["time", "osc.x", "osc.v", "osc.a"]);
    assert_eq!(rows.len(), 2001);
    let x = column(&header, "osc.x");
    let worst = rows
        .iter()
        .map(|r| (r[x] - step_response(r[0], 2.0)).abs())
        .fold(0.0, f64::max);
    // Amplitude 2 F / k ~ 0.1 m; an exact stepper through a lossless importer leaves rounding.
    assert!(worst < 1e-12, "max |x - exact| = {worst:e} m");
    let a = column(&header, "osc.a");
    let last = rows.last().unwrap();
    let expected_a = (2.0 - C * last[column(&header, "osc.v")] - K * last[x]) / M;
    assert!(
        (last[a] - expected_a).abs() < 1e-9,
        "a = {} vs {expected_a}",
        last[a]
    );
}

/// Position of `b` driven by `f_k` held over each step, by the fixture's own exact stepper.
fn driven(forces: &[f64]) -> Vec<f64> {
    let mut state = [0.0, 0.0];
    let mut xs = vec![0.0];
    for &f in forces {
        state = fixture_model::exact_step(M, C, K, f, state, H);
        xs.push(state[0]);
    }
    xs
}

#[test]
fn coupled_instances_exchange_as_gauss_seidel_and_jacobi_prescribe() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = fixture_fmu();
    // a oscillates freely from x0 = 0.1 m; its position is b's force.
    let ssd = write_ssd(
        dir.path(),
        &[("b", &fmu), ("a", &fmu)],
        &[("a.x", "b.F")],
        &[("a", "x0", 0.1)],
        2.0,
    );
    let mut results = Vec::new();
    for algorithm in [Algorithm::GaussSeidel, Algorithm::Jacobi] {
        let (result, csv) = run(&ssd, &dir.path().join(format!("{algorithm:?}")), algorithm);
        result.unwrap();
        let (header, rows) = read_csv(&csv);
        let (ax, bx) = (column(&header, "a.x"), column(&header, "b.x"));
        let a: Vec<f64> = rows.iter().map(|r| r[ax]).collect();
        let b: Vec<f64> = rows.iter().map(|r| r[bx]).collect();
        // Gauss-Seidel: b steps after a, with a's position at the end of the step.
        // Jacobi: b steps with a's position at the start of the step.
        let forces: Vec<f64> = match algorithm {
            Algorithm::GaussSeidel => a[1..].to_vec(),
            Algorithm::Jacobi => a[..a.len() - 1].to_vec(),
        };
        let expected = driven(&forces);
        let worst = b
            .iter()
            .zip(&expected)
            .map(|(x, e)| (x - e).abs())
            .fold(0.0, f64::max);
        assert!(
            worst < 1e-14,
            "{algorithm:?}: max |b.x - reference| = {worst:e}"
        );
        results.push(b);
    }
    // The two algorithms differ by one step of delay: visibly, but by much less than b's motion.
    let diff = results[0]
        .iter()
        .zip(&results[1])
        .map(|(g, j)| (g - j).abs())
        .fold(0.0, f64::max);
    let scale = results[0].iter().fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(
        diff > 1e-6 * scale && diff < 0.2 * scale,
        "GS vs Jacobi differ by {diff:e}, motion {scale:e}"
    );
}

#[test]
fn feedthrough_in_both_directions_is_an_algebraic_loop() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = fixture_fmu();
    // a.a depends directly on a.F (declared in the model description), likewise for b.
    let ssd = write_ssd(
        dir.path(),
        &[("a", &fmu), ("b", &fmu)],
        &[("a.a", "b.F"), ("b.a", "a.F")],
        &[],
        1.0,
    );
    let system = System::load(&Source::Ssp(ssd.clone())).unwrap();
    let err = Execution::new(&system).build().err().unwrap();
    assert!(
        matches!(&err, ExecutionError::Config { cause, .. } if matches!(**cause, ConfigError::AlgebraicLoop { .. })),
        "{err}"
    );
    let text = err.to_string();
    assert!(
        text.starts_with(&format!("{}: algebraic loop: ", ssd.display())),
        "{text}"
    );
    for v in ["a.a", "b.F", "b.a", "a.F"] {
        assert!(text.contains(v), "{text} lacks {v}");
    }
}

#[test]
fn a_parameter_the_model_rejects_stops_the_run_with_its_message() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = oscillator_ssd(dir.path(), &[("c", -1.0)], 1.0);
    let (result, csv) = run(&ssd, &dir.path().join("out"), Algorithm::GaussSeidel);
    let err = result.unwrap_err().to_string();
    assert!(
        err.contains("component 'osc' at t = 0 s")
            && err.contains("fmi2Error")
            && err.contains("parameter c"),
        "{err}"
    );
    let (header, rows) = read_csv(&csv);
    assert_eq!((header.len(), rows.len()), (4, 0), "the header, flushed");
}
