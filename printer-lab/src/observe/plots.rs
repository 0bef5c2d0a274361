//! PNG plots of a printer run: the track and the achieved path (thesis Fig. 6-1), the true
//! coarse and nozzle errors over time (Fig. 6-2, 8-2) and the cable tensions (Fig. 6-12), drawn with
//! [`super::chart`] from the engine's time series of their signals. Each plot is drawn when the
//! system has its signals (SPEC section 7 names), also after a failed run, from the points
//! recorded up to the failure.

use std::io;
use std::path::{Path, PathBuf};

use cosim::master::{Ports, RunError};
use cosim::observe::{Observer, TimeSeries};

use super::chart::{self, Mark, Panel};

/// The files a run may draw, so a new run can remove those of an earlier one.
pub const PLOT_FILES: [&str; 3] = [TRACK, ERRORS, TENSIONS];
const TRACK: &str = "track.png";
const ERRORS: &str = "errors.png";
const TENSIONS: &str = "tensions.png";

/// The signals the plots use, by output name.
const SIGNALS: [&str; 12] = [
    "x_ref",
    "y_ref",
    "x_B",
    "y_B",
    "x_A",
    "y_A",
    "e_A",
    "e_B",
    "tension_1",
    "tension_2",
    "tension_3",
    "tension_4",
];

/// The most points a plot keeps of each signal: every point of a run up to 163 s at the 5 ms
/// step; a longer run is plotted from evenly spaced points (a 1000-pixel-wide plot shows far
/// fewer), so memory does not grow with the run.
const MAX_POINTS: usize = 1 << 15;

/// Records the plotted signals and draws the PNG files on finish.
#[derive(Debug)]
pub struct Plots {
    dir: PathBuf,
    signals: TimeSeries,
    written: Vec<PathBuf>,
}

impl Plots {
    /// Plots into `dir`, with room for `points` communication points.
    pub fn new(dir: &Path, points: u64) -> Self {
        Plots {
            dir: dir.to_path_buf(),
            signals: TimeSeries::new(SIGNALS, 1, MAX_POINTS).expecting(points),
            written: Vec::new(),
        }
    }

    /// The PNG files written by `finish`.
    pub fn written(&self) -> &[PathBuf] {
        &self.written
    }

    fn series(&self, name: &str) -> Option<&[f64]> {
        self.signals.series().channel(name)
    }

    /// The true error of a point against the reference in mm (the plant's position, not the
    /// controller's estimate), or the output `fallback` where the positions are not there.
    fn error_mm(&self, [x, y]: [&str; 2], fallback: &str) -> Option<Vec<f64>> {
        let pair = |a, b| Some((self.series(a)?, self.series(b)?));
        match (pair(x, y), pair("x_ref", "y_ref")) {
            (Some((x, y)), Some((xr, yr))) => Some(
                (0..x.len())
                    .map(|k| (x[k] - xr[k]).hypot(y[k] - yr[k]) * 1e3)
                    .collect(),
            ),
            _ => self
                .series(fallback)
                .map(|v| v.iter().map(|e| e * 1e3).collect()),
        }
    }
}

/// A line through (x, y), if both signals are there.
fn line<'a>(label: &'a str, x: Option<&'a [f64]>, y: Option<&'a [f64]>) -> Option<Mark<'a>> {
    Some(Mark::Line {
        label,
        x: x?,
        y: y?,
    })
}

/// Draws `marks` as one panel into `dir/file`; `equal_axes` gives both axes the same scale, so
/// a circular track looks circular.
fn plot(
    dir: &Path,
    file: &str,
    caption: &str,
    axes: (&str, &str),
    marks: Vec<Mark>,
    equal_axes: bool,
) -> io::Result<PathBuf> {
    let path = dir.join(file);
    let panel = Panel {
        title: "",
        axes,
        marks,
        equal_axes,
        log_axes: (false, false),
    };
    chart::draw(&path, caption, &[panel])?;
    Ok(path)
}

impl Observer for Plots {
    fn start(&mut self, names: &[String], outputs: &[Ports]) -> io::Result<()> {
        self.signals.start(names, outputs)
    }

    fn record(&mut self, time: f64, outputs: &[Ports]) -> io::Result<()> {
        self.signals.record(time, outputs)
    }

    fn finish(&mut self, error: Option<&RunError>) -> io::Result<()> {
        self.signals.finish(error)?;
        let recorded = self.signals.series();
        if recorded.names().is_empty() || recorded.time().is_empty() {
            return Ok(());
        }
        let track: Vec<Mark> = [
            ("reference", "x_ref", "y_ref"),
            ("nozzle (B)", "x_B", "y_B"),
            ("coarse (A)", "x_A", "y_A"),
        ]
        .into_iter()
        .filter_map(|(label, x, y)| line(label, self.series(x), self.series(y)))
        .collect();
        if track.len() >= 2 {
            let axes = ("x [m]", "y [m]");
            let caption = "Track and achieved path";
            self.written
                .push(plot(&self.dir, TRACK, caption, axes, track, true)?);
        }
        let time = Some(self.signals.series().time());
        let errors: Vec<(&str, Vec<f64>)> = [
            ("coarse error e_A", self.error_mm(["x_A", "y_A"], "e_A")),
            ("nozzle error e_B", self.error_mm(["x_B", "y_B"], "e_B")),
        ]
        .into_iter()
        .filter_map(|(l, v)| Some((l, v?)))
        .collect();
        if !errors.is_empty() {
            let marks = errors
                .iter()
                .filter_map(|(l, v)| line(l, time, Some(v)))
                .collect();
            let axes = ("t [s]", "error [mm]");
            self.written.push(plot(
                &self.dir,
                ERRORS,
                "Tracking errors",
                axes,
                marks,
                false,
            )?);
        }
        let tensions: Vec<Mark> = ["tension_1", "tension_2", "tension_3", "tension_4"]
            .into_iter()
            .filter_map(|l| line(l, time, self.series(l)))
            .collect();
        if !tensions.is_empty() {
            let axes = ("t [s]", "tension [N]");
            let caption = "Cable tensions";
            self.written
                .push(plot(&self.dir, TENSIONS, caption, axes, tensions, false)?);
        }
        Ok(())
    }
}
