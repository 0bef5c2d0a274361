//! A campaign figure: a PNG drawn from the traces of named runs, mirroring a figure of the
//! thesis, or from the metrics of a sweep's runs. The description says which runs and outputs
//! it needs, so the campaign traces only those ([`Figure::channels`]), and a figure whose
//! traced runs failed is skipped, not the report; a sweep leaves out the points of its failed
//! runs (their rows in the report say why).

use std::path::{Path, PathBuf};

use cosim::observe::TIME;

use super::{Metrics, RunResult};
use crate::observe::chart::{self, Mark, Panel};

/// One curve of a panel.
#[derive(Debug, Clone, PartialEq)]
pub enum Curve {
    /// Output `y` of `run` against its output `x` (or [`TIME`]), `y` multiplied by `scale`
    /// (e.g. 1e3 for metres drawn in mm).
    Trace {
        /// Legend entry.
        label: String,
        /// The run.
        run: String,
        /// Abscissa.
        x: &'static str,
        /// Ordinate.
        y: &'static str,
        /// Factor on `y`.
        scale: f64,
    },
    /// The distance between the coarse positions (x_A, y_A) of `run` and of `twin` over time,
    /// times `scale`: the wind deflection of a run from its calm twin.
    Apart {
        /// Legend entry.
        label: String,
        /// The run with the disturbance.
        run: String,
        /// The same run without it.
        twin: String,
        /// Factor on the distance.
        scale: f64,
    },
    /// The distance of a run's point (`point`, e.g. the plate's x_B, y_B) from the reference
    /// (x_ref, y_ref) over time, times `scale`: the true tracking error (the Controller's e_A
    /// and e_B are what it estimates from its instruments).
    Error {
        /// Legend entry.
        label: String,
        /// The run.
        run: String,
        /// The point's outputs (x, y).
        point: [&'static str; 2],
        /// Factor on the distance.
        scale: f64,
    },
    /// A metric of each run against a value of the swept factor, times `scale`, as a line with
    /// a dot at each run; the line breaks at a failed run (see [`Curve::Failed`]).
    Sweep {
        /// Legend entry.
        label: String,
        /// What is drawn of each run.
        metric: Metric,
        /// (abscissa, run) pairs, in the order drawn.
        points: Vec<(f64, String)>,
        /// Factor on the metric.
        scale: f64,
    },
    /// The runs of `points` that failed, as dots above everything else in the panel at their
    /// abscissae: a sweep's failed runs (the unstable ones) stay in sight.
    Failed {
        /// Legend entry.
        label: String,
        /// (abscissa, run) pairs.
        points: Vec<(f64, String)>,
    },
    /// Fixed points (x, y), drawn as dots.
    Points {
        /// Legend entry.
        label: String,
        /// The points.
        xy: Vec<[f64; 2]>,
    },
    /// A horizontal line at `y` (a tolerance band).
    Level {
        /// Legend entry.
        label: String,
        /// Its ordinate, in the panel's unit.
        y: f64,
    },
}

/// A number of a run's [`Metrics`] a sweep draws.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Metric {
    /// Max nozzle error (m).
    NozzleMax,
    /// Max nozzle error while printing (m), [`Metrics::nozzle_printing`].
    NozzlePrinting,
    /// Max coarse error (m).
    CoarseMax,
    /// Peak cable tension (N).
    PeakTension,
    /// Peak commanded drum torque (N m).
    PeakTorque,
}

impl Metric {
    /// The metric of a run, if it has it.
    pub fn of(self, m: &Metrics) -> Option<f64> {
        match self {
            Metric::NozzleMax => m.summary.nozzle_error.map(|e| e.max),
            Metric::NozzlePrinting => m.nozzle_printing(),
            Metric::CoarseMax => m.summary.coarse_error.map(|e| e.max),
            Metric::PeakTension => m.summary.peak_tension,
            Metric::PeakTorque => Some(m.peak_torque),
        }
    }
}

/// One set of axes of a figure.
#[derive(Debug, Clone, PartialEq)]
pub struct PanelSpec {
    /// Drawn above the axes; empty for none.
    pub title: String,
    /// Axis descriptions (x, y), with units.
    pub axes: (&'static str, &'static str),
    /// The curves.
    pub curves: Vec<Curve>,
    /// Same scale on both axes (tracks, anchor positions).
    pub equal_axes: bool,
    /// Logarithmic (x, y) axes (sweeps over decades).
    pub log_axes: (bool, bool),
}

/// A PNG of the report.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// File name in the report's `figures/` directory.
    pub file: String,
    /// The thesis figure(s) it mirrors, e.g. "6-1".
    pub thesis: &'static str,
    /// Title drawn in the PNG.
    pub title: String,
    /// One line for the report: what is drawn.
    pub caption: String,
    /// Stacked top to bottom.
    pub panels: Vec<PanelSpec>,
}

/// Why a figure was not drawn.
#[derive(Debug, thiserror::Error)]
pub enum Skipped {
    /// Some of its runs failed (or are not in the campaign).
    #[error("run(s) {0} failed")]
    Failed(String),
    /// A run has no such output (the FMU does not declare it).
    #[error("run {run} has no output {channel}")]
    Missing {
        /// The run.
        run: String,
        /// The output.
        channel: &'static str,
    },
    /// Drawing or writing the file failed.
    #[error("drawing: {0}")]
    Draw(#[from] std::io::Error),
}

impl Curve {
    /// (run, output) pairs this curve reads of the runs' traces.
    fn reads(&self) -> Vec<(&str, &'static str)> {
        match self {
            Curve::Trace { run, x, y, .. } => vec![(run, *x), (run, *y)],
            Curve::Error { run, point, .. } => [point[0], point[1], "x_ref", "y_ref"]
                .into_iter()
                .map(|c| (run.as_str(), c))
                .chain([(run.as_str(), TIME)])
                .collect(),
            Curve::Apart { run, twin, .. } => [run, twin]
                .into_iter()
                .flat_map(|r| [(r.as_str(), "x_A"), (r.as_str(), "y_A")])
                .collect(),
            Curve::Sweep { .. }
            | Curve::Failed { .. }
            | Curve::Points { .. }
            | Curve::Level { .. } => Vec::new(),
        }
    }
}

/// A drawn curve before it is borrowed into a chart mark.
enum Drawn<'a> {
    Line(&'a str, Vec<f64>, Vec<f64>),
    Dotted(&'a str, Vec<f64>, Vec<f64>),
    Points(&'a str, Vec<f64>, Vec<f64>),
    Level(&'a str, f64),
}

/// Where a panel's failed runs are drawn: a fifth of its span above its highest value (a
/// fifth of a decade on a log axis); none without a value.
fn above(curves: &[Drawn], log: bool) -> Option<f64> {
    let values = curves.iter().flat_map(|c| match c {
        Drawn::Line(_, _, y) | Drawn::Dotted(_, _, y) | Drawn::Points(_, _, y) => y.clone(),
        Drawn::Level(_, y) => vec![*y],
    });
    let finite: Vec<f64> = values
        .filter(|v| v.is_finite() && (!log || *v > 0.0))
        .collect();
    let hi = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let lo = finite.iter().copied().fold(f64::INFINITY, f64::min);
    if finite.is_empty() {
        None
    } else if log {
        Some(hi * (hi / lo).powf(0.2).max(10f64.powf(0.2)))
    } else {
        Some(hi + 0.2 * (hi - lo).max(hi.abs().max(1e-12)))
    }
}

impl Figure {
    fn reads(&self) -> impl Iterator<Item = (&str, &'static str)> {
        self.panels
            .iter()
            .flat_map(|p| &p.curves)
            .flat_map(Curve::reads)
    }

    /// The outputs it draws of `run` (without the time, which every trace has).
    pub fn channels(&self, run: &str) -> Vec<&'static str> {
        let mut channels: Vec<&'static str> = Vec::new();
        for (_, c) in self.reads().filter(|(r, c)| *r == run && *c != TIME) {
            if !channels.contains(&c) {
                channels.push(c);
            }
        }
        channels
    }

    /// The runs whose traces it draws.
    pub fn runs(&self) -> Vec<&str> {
        let mut runs: Vec<&str> = Vec::new();
        for (r, _) in self.reads() {
            if !runs.contains(&r) {
                runs.push(r);
            }
        }
        runs
    }

    /// Draws it into `dir` from the traces in `results`; returns the file written.
    pub fn draw(&self, dir: &Path, results: &[RunResult]) -> Result<PathBuf, Skipped> {
        let failed: Vec<&str> = self
            .runs()
            .into_iter()
            .filter(|r| {
                !results
                    .iter()
                    .any(|res| res.spec.name == *r && res.outcome.is_ok())
            })
            .collect();
        if !failed.is_empty() {
            return Err(Skipped::Failed(failed.join(", ")));
        }
        let series = |run: &str, channel: &'static str| -> Result<&[f64], Skipped> {
            results
                .iter()
                .find(|r| r.spec.name == run)
                .and_then(|r| r.trace.as_ref()?.channel(channel))
                .ok_or_else(|| Skipped::Missing {
                    run: run.into(),
                    channel,
                })
        };
        let mut drawn: Vec<Vec<Drawn>> = Vec::new();
        for panel in &self.panels {
            let mut curves = Vec::new();
            for curve in &panel.curves {
                curves.push(match curve {
                    Curve::Trace {
                        label,
                        run,
                        x,
                        y,
                        scale,
                    } => Drawn::Line(
                        label,
                        series(run, x)?.to_vec(),
                        series(run, y)?.iter().map(|v| v * scale).collect(),
                    ),
                    Curve::Apart {
                        label,
                        run,
                        twin,
                        scale,
                    } => {
                        let (xa, ya) = (series(run, "x_A")?, series(run, "y_A")?);
                        let (xb, yb) = (series(twin, "x_A")?, series(twin, "y_A")?);
                        let d = (0..xa.len().min(xb.len()))
                            .map(|k| scale * (xa[k] - xb[k]).hypot(ya[k] - yb[k]))
                            .collect::<Vec<f64>>();
                        let t = series(run, TIME)?[..d.len()].to_vec();
                        Drawn::Line(label, t, d)
                    }
                    Curve::Error {
                        label,
                        run,
                        point,
                        scale,
                    } => {
                        let (x, y) = (series(run, point[0])?, series(run, point[1])?);
                        let (xr, yr) = (series(run, "x_ref")?, series(run, "y_ref")?);
                        let e = (0..x.len().min(xr.len()))
                            .map(|k| scale * (x[k] - xr[k]).hypot(y[k] - yr[k]))
                            .collect::<Vec<f64>>();
                        Drawn::Line(label, series(run, TIME)?[..e.len()].to_vec(), e)
                    }
                    Curve::Sweep {
                        label,
                        metric,
                        points,
                        scale,
                    } => {
                        let value = |run: &str| {
                            let r = results.iter().find(|r| r.spec.name == run)?;
                            match &r.outcome {
                                Ok(m) => Some(metric.of(m).map_or(f64::NAN, |v| scale * v)),
                                Err(_) => Some(f64::NAN),
                            }
                        };
                        let (x, y) = points
                            .iter()
                            .filter_map(|(x, run)| Some((*x, value(run)?)))
                            .unzip();
                        Drawn::Dotted(label, x, y)
                    }
                    // Drawn last, above what the others draw.
                    Curve::Failed { .. } => continue,
                    Curve::Points { label, xy } => Drawn::Points(
                        label,
                        xy.iter().map(|p| p[0]).collect(),
                        xy.iter().map(|p| p[1]).collect(),
                    ),
                    Curve::Level { label, y } => Drawn::Level(label, *y),
                });
            }
            let top = above(&curves, panel.log_axes.1);
            for curve in &panel.curves {
                let (Curve::Failed { label, points }, Some(y)) = (curve, top) else {
                    continue;
                };
                let failed = |run: &String| {
                    results
                        .iter()
                        .any(|r| &r.spec.name == run && r.outcome.is_err())
                };
                let x: Vec<f64> = points
                    .iter()
                    .filter(|(_, run)| failed(run))
                    .map(|(x, _)| *x)
                    .collect();
                if !x.is_empty() {
                    curves.push(Drawn::Points(label, x.clone(), vec![y; x.len()]));
                }
            }
            drawn.push(curves);
        }
        let panels: Vec<Panel> = self
            .panels
            .iter()
            .zip(&drawn)
            .map(|(p, curves)| Panel {
                title: &p.title,
                axes: p.axes,
                equal_axes: p.equal_axes,
                log_axes: p.log_axes,
                marks: curves
                    .iter()
                    .map(|c| match c {
                        Drawn::Line(label, x, y) => Mark::Line { label, x, y },
                        Drawn::Dotted(label, x, y) => Mark::Dotted { label, x, y },
                        Drawn::Points(label, x, y) => Mark::Points { label, x, y },
                        Drawn::Level(label, y) => Mark::Level { label, y: *y },
                    })
                    .collect(),
            })
            .collect();
        std::fs::create_dir_all(dir)?;
        let path = dir.join(&self.file);
        chart::draw(&path, &self.title, &panels)?;
        Ok(path)
    }
}
