//! Running a campaign: each run loads its own system through the engine (each FMU unzips into
//! its own temporary directory) on a worker thread, so runs share nothing; a run that fails is
//! recorded and the others go on. A run that a figure draws also records its [`Trace`].

use std::collections::HashMap;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;

use cosim::execution::{Execution, Source, System};
use cosim::master::{ParamSetting, Ports, RunError, VarRef};
use cosim::observe::Observer;

use super::trace::{tracer, Trace};
use super::{CampaignError, RunSpec};
use crate::observe::{find, Summary, SummaryReport};

/// A run's metrics: the numbers of the report's tables.
#[derive(Debug, Clone, PartialEq)]
pub struct Metrics {
    /// The summary (errors, peak tension, wall time).
    pub summary: SummaryReport,
    /// Largest drum torque |tau_k| commanded by the Controller (N m).
    pub peak_torque: f64,
    /// Largest distance of the coarse position from its calm twin's (m), for wind runs.
    pub wind_deflection: Option<f64>,
    /// Whether a drive limit was reached at some point: the Coarse stage's `motor_limited`
    /// (drum torque, slew rate or speed) and the Fine stage's `leg_limited` (leg force);
    /// `None` for a system without that output.
    pub limited: Limited,
}

impl Metrics {
    /// Largest nozzle error (m) while the Controller prints; `None` for a system without
    /// the outputs.
    pub fn nozzle_printing(&self) -> Option<f64> {
        self.summary.nozzle_printing.map(|e| e.max)
    }
}

/// Which drives reached a limit during a run (`None`: the system has no such output).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Limited {
    /// A drum motor (`motor_limited`).
    pub motor: Option<bool>,
    /// A leg (`leg_limited`).
    pub leg: Option<bool>,
}

/// The coarse position (x_A, y_A) at every communication point (m).
type CoarsePath = Vec<[f64; 2]>;

/// Why a run has no metrics. Kept as text: the underlying errors hold FMU handles and paths of
/// the run's temporary directories, and the report only needs their message.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RunFailure {
    /// The system could not be loaded or configured with the run's settings.
    #[error("setting up: {0}")]
    Setup(String),
    /// The run started and stopped early (FMU error, non-finite output, Ctrl-C).
    #[error("stopped: {0}")]
    Stopped(String),
}

/// What a run leaves before the twin comparisons.
#[derive(Debug)]
struct Done {
    metrics: Metrics,
    path: CoarsePath,
    trace: Option<Trace>,
}

/// What became of one run.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// The run.
    pub spec: RunSpec,
    /// Its metrics, or why it could not be set up or stopped early.
    pub outcome: Result<Metrics, RunFailure>,
    /// The outputs its figures draw, if it has figures and succeeded.
    pub trace: Option<Trace>,
}

/// Peak torque and, when asked, the coarse position at every communication point.
#[derive(Debug, Default)]
struct Extra {
    torques: Vec<(usize, usize)>,
    position: Option<[(usize, usize); 2]>,
    keep_path: bool,
    peak_torque: f64,
    path: Vec<[f64; 2]>,
    /// The Boolean outputs `motor_limited`, `leg_limited` (component, index), where present.
    flags: [Option<(usize, usize)>; 2],
    limited: Limited,
}

fn index(
    names: &[String],
    outputs: &[Ports],
    component: &str,
    var: &str,
) -> Option<(usize, usize)> {
    let s = names.iter().position(|n| n == component)?;
    outputs[s]
        .real_names
        .iter()
        .position(|n| n == var)
        .map(|i| (s, i))
}

impl Observer for Extra {
    fn start(&mut self, names: &[String], outputs: &[Ports]) -> std::io::Result<()> {
        self.torques = (1..=4)
            .filter_map(|k| index(names, outputs, "Controller", &format!("tau_{k}")))
            .collect();
        self.position = index(names, outputs, "Coarse", "x_A")
            .zip(index(names, outputs, "Coarse", "y_A"))
            .map(|(x, y)| [x, y]);
        let flag = |var| find(outputs, |p| &p.bool_names, var);
        self.flags = [flag("motor_limited"), flag("leg_limited")];
        self.limited = Limited {
            motor: self.flags[0].map(|_| false),
            leg: self.flags[1].map(|_| false),
        };
        Ok(())
    }

    fn record(&mut self, _time: f64, outputs: &[Ports]) -> std::io::Result<()> {
        for &(s, i) in &self.torques {
            self.peak_torque = self.peak_torque.max(outputs[s].real[i].abs());
        }
        let hit = |f: Option<(usize, usize)>| f.map(|(s, i)| outputs[s].bool[i] != 0);
        let [motor, leg] = self.flags.map(hit);
        self.limited.motor = self.limited.motor.zip(motor).map(|(a, b)| a || b);
        self.limited.leg = self.limited.leg.zip(leg).map(|(a, b)| a || b);
        if let (true, Some([(sx, ix), (sy, iy)])) = (self.keep_path, self.position) {
            self.path.push([outputs[sx].real[ix], outputs[sy].real[iy]]);
        }
        Ok(())
    }

    fn finish(&mut self, _error: Option<&RunError>) -> std::io::Result<()> {
        Ok(())
    }
}

/// Runs one spec; returns its metrics and, if kept, its coarse path and trace.
fn run_one(ssp: &Path, spec: &RunSpec, cancel: &AtomicBool) -> Result<Done, RunFailure> {
    let setup = |e: cosim::execution::ExecutionError| RunFailure::Setup(e.to_string());
    let system = System::load(&Source::Ssp(ssp.to_path_buf())).map_err(setup)?;
    let settings = spec.settings.iter().map(|(c, v, value)| ParamSetting {
        target: VarRef::new(c, v),
        value: value.clone(),
        declared: None,
        origin: format!("campaign run {}", spec.name),
    });
    let mut sim = Execution::new(&system)
        .parameters(settings)
        .stop(spec.stop)
        .build()
        .map_err(setup)?;
    let mut summary = Summary::new();
    let mut extra = Extra {
        keep_path: spec.keep_path,
        ..Extra::default()
    };
    let traced = !spec.trace.is_empty();
    let mut tracer = tracer(&spec.trace, sim.steps() + 1);
    let observers: &mut [&mut dyn Observer] = if traced {
        &mut [&mut summary, &mut extra, &mut tracer]
    } else {
        &mut [&mut summary, &mut extra]
    };
    sim.run(observers, cancel)
        .map_err(|e| RunFailure::Stopped(e.to_string()))?;
    let metrics = Metrics {
        summary: summary.report(),
        peak_torque: extra.peak_torque,
        wind_deflection: None,
        limited: extra.limited,
    };
    Ok(Done {
        metrics,
        path: extra.path,
        trace: traced.then(|| tracer.into_series()),
    })
}

/// The largest distance between two coarse paths over their common points.
fn deflection(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p[0] - q[0]).hypot(p[1] - q[1]))
        .fold(0.0, f64::max)
}

/// Runs every spec on `jobs` threads (default: one per core) with an overall progress bar on
/// stderr when it is a terminal; results come back in the campaign's order.
pub fn run_campaign(
    ssp: &Path,
    runs: Vec<RunSpec>,
    jobs: Option<usize>,
    cancel: &AtomicBool,
) -> Result<(Vec<RunResult>, Duration), CampaignError> {
    let jobs = jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|cause| CampaignError::Pool { jobs, cause })?;
    let target = if std::io::stderr().is_terminal() {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    };
    let bar = ProgressBar::with_draw_target(Some(runs.len() as u64), target);
    if let Ok(style) = ProgressStyle::with_template(
        "{bar:40} {pos}/{len} runs, {elapsed} elapsed, {eta} left  {msg}",
    ) {
        bar.set_style(style);
    }
    let ssp: PathBuf = ssp.to_path_buf();
    let began = Instant::now();
    let done: Vec<(RunSpec, Result<Done, RunFailure>)> = pool.install(|| {
        runs.into_par_iter()
            .map(|spec| {
                let outcome = run_one(&ssp, &spec, cancel);
                if let Err(e) = &outcome {
                    bar.println(format!("run '{}' failed: {e}", spec.name));
                }
                bar.set_message(spec.name.clone());
                bar.inc(1);
                (spec, outcome)
            })
            .collect()
    });
    bar.finish_and_clear();
    let paths: HashMap<&str, &[[f64; 2]]> = done
        .iter()
        .filter_map(|(s, o)| Some((s.name.as_str(), o.as_ref().ok()?.path.as_slice())))
        .collect();
    let winds: Vec<Option<f64>> = done
        .iter()
        .map(|(spec, outcome)| {
            let calm = paths.get(spec.calm_twin.as_deref()?)?;
            Some(deflection(&outcome.as_ref().ok()?.path, calm))
        })
        .collect();
    let results = done
        .into_iter()
        .zip(winds)
        .map(|((spec, outcome), wind_deflection)| match outcome {
            Ok(d) => RunResult {
                spec,
                outcome: Ok(Metrics {
                    wind_deflection,
                    ..d.metrics
                }),
                trace: d.trace,
            },
            Err(e) => RunResult {
                spec,
                outcome: Err(e),
                trace: None,
            },
        })
        .collect();
    Ok((results, began.elapsed()))
}

#[cfg(test)]
mod tests {
    use super::deflection;

    #[test]
    fn deflection_is_the_largest_distance_between_the_paths() {
        let a = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]];
        let b = [[0.0, 0.0], [1.0, 1.0 + 3e-3], [2.0 + 4e-3, 0.0]];
        assert!((deflection(&a, &b) - 4e-3).abs() < 1e-12);
    }
}
