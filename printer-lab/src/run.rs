//! `orchestrator run`: one run of a system (by default the printer) through the engine, with
//! the CSV of its outputs, the printer summary, the plots and a progress bar. Everything is
//! loaded and checked before the output directory is created.

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use cosim::execution::{Execution, ExecutionError, Source, System};
use cosim::master::{Algorithm, ParamSetting, RunError, RunStats};
use cosim::observe::{column_names, CsvWriter, Progress};

use crate::observe::{Plots, Summary, SummaryReport, PLOT_FILES};
use crate::scenario::ScenarioChoice;

/// A validated `run` invocation.
#[derive(Debug, Clone)]
pub struct RunConfig {
    /// The system.
    pub source: Source,
    /// Output directory.
    pub out: PathBuf,
    /// Stop time override (s): `--stop`, else the scenario's.
    pub stop: Option<f64>,
    /// Step override (s).
    pub step: Option<f64>,
    /// Master algorithm.
    pub algorithm: Algorithm,
    /// The scenario, applied after the description's values.
    pub scenario: Option<ScenarioChoice>,
    /// The `--param` overrides, applied last.
    pub overrides: Vec<ParamSetting>,
    /// `--columns`.
    pub columns: Option<Vec<String>>,
    /// `--fmu-logging`.
    pub fmu_logging: bool,
}

/// Why a run could not start. All of these are bad input (exit code 2) except
/// [`Error::Output`], the output directory not being writable.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The system, its FMUs or the scenario cannot be used, or do not fit together.
    #[error(transparent)]
    Execution(#[from] ExecutionError),
    /// A column asked for is not an output of the system.
    #[error("--columns {column}: no such output")]
    Column {
        /// The column as given.
        column: String,
    },
    /// The output directory or a file in it cannot be created.
    #[error("{path}: {cause}")]
    Output {
        /// The path.
        path: PathBuf,
        /// The I/O error.
        cause: std::io::Error,
    },
}

impl Error {
    /// The process exit code: 2 for bad input, 1 for an unwritable output.
    pub fn exit_code(&self) -> u8 {
        match self {
            Error::Output { .. } => 1,
            _ => 2,
        }
    }
}

/// A run that started: its files, its summary and how it ended.
#[derive(Debug)]
pub struct RunOutcome {
    /// The CSV results (complete up to the failure, if any).
    pub csv: PathBuf,
    /// The Markdown summary.
    pub summary_file: PathBuf,
    /// The PNG plots drawn (none for a system without the printer's signals).
    pub plots: Vec<PathBuf>,
    /// The summary.
    pub report: SummaryReport,
    /// Statistics, or why the run stopped early.
    pub result: Result<RunStats, RunError>,
}

/// The results file in the output directory.
pub const RESULTS: &str = "results.csv";
/// The summary file in the output directory.
pub const SUMMARY: &str = "summary.md";

fn output(path: &Path) -> impl FnOnce(std::io::Error) -> Error + '_ {
    move |cause| Error::Output {
        path: path.to_path_buf(),
        cause,
    }
}

/// Loads the system and its FMUs, checks everything, then runs it and writes the results.
pub fn run(config: &RunConfig, cancel: &AtomicBool) -> Result<RunOutcome, Error> {
    let system = System::load(&config.source)?;
    let scenario = match &config.scenario {
        Some(s) => s.settings().map_err(ExecutionError::from)?,
        None => Vec::new(),
    };
    let mut sim = Execution::new(&system)
        .parameters(scenario)
        .parameters(config.overrides.iter().cloned())
        .stop(config.stop)
        .step(config.step)
        .algorithm(config.algorithm)
        .logging(config.fmu_logging)
        .build()?;
    if let Some(wanted) = &config.columns {
        let available = column_names(sim.names(), sim.outputs());
        if let Some(missing) = wanted.iter().find(|w| !available.contains(w)) {
            return Err(Error::Column {
                column: missing.clone(),
            });
        }
    }
    std::fs::create_dir_all(&config.out).map_err(output(&config.out))?;
    // Files of an earlier run in the same directory must not pass for this run's.
    for stale in PLOT_FILES.iter().chain(&[RESULTS, SUMMARY]) {
        let path = config.out.join(stale);
        if path.exists() {
            std::fs::remove_file(&path).map_err(output(&path))?;
        }
    }
    let csv_path = config.out.join(RESULTS);
    let mut csv =
        CsvWriter::create(&csv_path, config.columns.clone()).map_err(output(&csv_path))?;
    let mut summary = Summary::new();
    let mut progress = Progress::new(sim.steps() + 1);
    let mut plots = Plots::new(&config.out, sim.steps() + 1);
    let result = sim.run(
        &mut [&mut csv, &mut summary, &mut plots, &mut progress],
        cancel,
    );
    let report = summary.report();
    let summary_file = config.out.join(SUMMARY);
    std::fs::write(&summary_file, report.to_markdown()).map_err(output(&summary_file))?;
    Ok(RunOutcome {
        csv: csv_path,
        summary_file,
        plots: plots.written().to_vec(),
        report,
        result,
    })
}
