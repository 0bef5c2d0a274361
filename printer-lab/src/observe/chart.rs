//! Drawing PNG charts with plotters: panels of lines, scatter points and horizontal levels,
//! stacked under one title. Shared by the plots of a single run ([`super::Plots`]) and the
//! figures of a campaign, so both look alike and the axis logic lives in one place.
//!
//! Text uses DejaVu Sans Mono, embedded (`orchestrator/assets/`, Bitstream Vera licence, which
//! allows redistribution, and read from there by the robust design's plots too), so charts do
//! not depend on the fonts installed on the machine.

use std::io;
use std::path::Path;
use std::sync::OnceLock;

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::axes::{equalize, legend_corner, range, tick};
use super::scale::{self, place, Placed};

pub(super) use super::axes::decimals;

static FONT: &[u8] = include_bytes!("../../../orchestrator/assets/DejaVuSansMono.ttf");

/// Canvas width (px); a chart whose panels all have equal axes is narrower, so that one such
/// panel is about square.
const WIDTH: u32 = 1000;
const EQUAL_WIDTH: u32 = 850;
/// Height of the band holding the chart's title (px).
const TITLE_HEIGHT: u32 = 40;
/// Panel heights (px): equal axes; a time series alone; one of several stacked time series
/// (lower, so three stacked panels still fit a screen).
const EQUAL_HEIGHT: u32 = 760;
const SINGLE_HEIGHT: u32 = 660;
const STACKED_HEIGHT: u32 = 300;
/// Space around a panel's plotting area (px): margin on every side, tick labels below and left.
const MARGIN: u32 = 15;
const X_LABELS: u32 = 45;
const Y_LABELS: u32 = 90;

/// Line and dot colours, in the order of a panel's marks: ten strong colours that stay apart on
/// white (plotters' own palette has a pale yellow third), for up to ten set-ups in one panel.
const COLOURS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];
/// Colours of the horizontal levels, apart from the lines': the first is the tighter band.
const LEVEL_COLOURS: [RGBColor; 2] = [RGBColor(0, 110, 0), RGBColor(200, 0, 0)];

/// One thing drawn in a panel; colours follow the order of the panel's marks (levels have
/// colours of their own). The legend lists them when there is more than one.
#[derive(Debug, Clone, Copy)]
pub enum Mark<'a> {
    /// A polyline through the points (x, y).
    Line {
        /// Legend entry.
        label: &'a str,
        /// Abscissae.
        x: &'a [f64],
        /// Ordinates, as many as `x`.
        y: &'a [f64],
    },
    /// A polyline through the points (x, y) with a dot at each (a sweep's runs).
    Dotted {
        /// Legend entry.
        label: &'a str,
        /// Abscissae.
        x: &'a [f64],
        /// Ordinates, as many as `x`.
        y: &'a [f64],
    },
    /// Dots at the points (x, y).
    Points {
        /// Legend entry.
        label: &'a str,
        /// Abscissae.
        x: &'a [f64],
        /// Ordinates, as many as `x`.
        y: &'a [f64],
    },
    /// A dashed horizontal line across the panel (a tolerance band, a limit).
    Level {
        /// Legend entry.
        label: &'a str,
        /// Its ordinate.
        y: f64,
    },
}

/// One set of axes.
#[derive(Debug, Clone)]
pub struct Panel<'a> {
    /// Drawn above the axes; empty for none.
    pub title: &'a str,
    /// Axis descriptions (x, y), with units.
    pub axes: (&'a str, &'a str),
    /// What is drawn.
    pub marks: Vec<Mark<'a>>,
    /// Both axes at the same scale, so a circular track looks circular.
    pub equal_axes: bool,
    /// Logarithmic (x, y) axes, for sweeps over decades; a value that is not positive is not
    /// drawn on a log axis.
    pub log_axes: (bool, bool),
}

impl Panel<'_> {
    fn height(&self, alone: bool) -> u32 {
        match (self.equal_axes, alone) {
            (true, _) => EQUAL_HEIGHT,
            (false, true) => SINGLE_HEIGHT,
            (false, false) => STACKED_HEIGHT,
        }
    }
}

/// The pixel size (width, height) of the chart [`draw`] writes for these panels.
pub fn size(panels: &[Panel]) -> (u32, u32) {
    let width = if panels.iter().all(|p| p.equal_axes) {
        EQUAL_WIDTH
    } else {
        WIDTH
    };
    let alone = panels.len() == 1;
    let heights: u32 = panels.iter().map(|p| p.height(alone)).sum();
    (width, TITLE_HEIGHT + heights)
}

fn io_err(e: impl std::fmt::Display) -> io::Error {
    io::Error::other(format!("drawing a chart: {e}"))
}

/// Registers the embedded font under "sans-serif" once per process.
fn register_font() -> io::Result<()> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_ok()
    });
    if ok {
        Ok(())
    } else {
        Err(io_err("the embedded font is invalid"))
    }
}

/// Draws `panels` stacked under `title` into the PNG file `path`, of [`size`] pixels.
pub fn draw(path: &Path, title: &str, panels: &[Panel]) -> io::Result<()> {
    register_font()?;
    let root = BitMapBackend::new(path, size(panels)).into_drawing_area();
    root.fill(&WHITE).map_err(io_err)?;
    let mut rest = root.titled(title, ("sans-serif", 24)).map_err(io_err)?;
    let alone = panels.len() == 1;
    for panel in panels {
        let (area, below) = rest.split_vertically(panel.height(alone));
        draw_panel(&area, panel)?;
        rest = below;
    }
    root.present().map_err(io_err)
}

fn draw_panel(area: &DrawingArea<BitMapBackend, Shift>, panel: &Panel) -> io::Result<()> {
    let area = if panel.title.is_empty() {
        area.clone()
    } else {
        area.titled(panel.title, ("sans-serif", 18))
            .map_err(io_err)?
    };
    let placed = place(&panel.marks, panel.log_axes);
    let marks: Vec<Mark> = placed
        .iter()
        .map(|p| match p {
            Placed::Line(label, x, y) => Mark::Line { label, x, y },
            Placed::Dotted(label, x, y) => Mark::Dotted { label, x, y },
            Placed::Points(label, x, y) => Mark::Points { label, x, y },
            Placed::Level(label, y) => Mark::Level { label, y: *y },
        })
        .collect();
    let xs = marks.iter().flat_map(|m| match m {
        Mark::Line { x, .. } | Mark::Dotted { x, .. } | Mark::Points { x, .. } => x.iter().copied(),
        Mark::Level { .. } => [].iter().copied(),
    });
    let ys = marks.iter().flat_map(|m| match m {
        Mark::Line { y, .. } | Mark::Dotted { y, .. } | Mark::Points { y, .. } => y.iter().copied(),
        Mark::Level { y, .. } => std::slice::from_ref(y).iter().copied(),
    });
    let (mut x, mut y) = (range(xs), range(ys));
    let (w, h) = area.dim_in_pixel();
    let plot = (
        w.saturating_sub(2 * MARGIN + Y_LABELS),
        h.saturating_sub(2 * MARGIN + X_LABELS),
    );
    if panel.equal_axes {
        (x, y) = equalize(x, y, plot);
    }
    let axes = Axes {
        panel,
        marks: &marks,
        x,
        y,
        corner: legend_corner(&marks, x, y, plot),
        width: plot.0,
    };
    let log = scale::LogAxis::new;
    match panel.log_axes {
        (false, false) => axes.draw(&area, x.0..x.1, y.0..y.1),
        (true, false) => axes.draw(&area, log(x), y.0..y.1),
        (false, true) => axes.draw(&area, x.0..x.1, log(y)),
        (true, true) => axes.draw(&area, log(x), log(y)),
    }
}

/// A panel's marks at their positions and the ranges of its axes, to be drawn on axes of
/// either kind.
struct Axes<'a, 'm> {
    panel: &'a Panel<'a>,
    marks: &'a [Mark<'m>],
    x: (f64, f64),
    y: (f64, f64),
    corner: SeriesLabelPosition,
    /// Width of the plotting area (px).
    width: u32,
}

impl Axes<'_, '_> {
    /// The tick label of position `v` on an axis of `span` (linear) or a log axis.
    fn label(v: f64, log: bool, span: f64) -> String {
        if log {
            scale::log_label(v)
        } else {
            tick(v, decimals(span))
        }
    }

    fn draw<X, Y>(self, area: &DrawingArea<BitMapBackend, Shift>, xs: X, ys: Y) -> io::Result<()>
    where
        X: AsRangedCoord<Value = f64>,
        Y: AsRangedCoord<Value = f64>,
        X::CoordDescType: ValueFormatter<f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        let Axes {
            panel,
            marks,
            x,
            y,
            corner,
            width,
        } = self;
        let mut chart = ChartBuilder::on(area)
            .margin(MARGIN)
            .x_label_area_size(X_LABELS)
            .y_label_area_size(Y_LABELS)
            .build_cartesian_2d(xs, ys)
            .map_err(io_err)?;
        let (log_x, log_y) = panel.log_axes;
        let fx = move |v: &f64| Self::label(*v, log_x, x.1 - x.0);
        let fy = move |v: &f64| Self::label(*v, log_y, y.1 - y.0);
        chart
            .configure_mesh()
            .x_desc(panel.axes.0)
            .y_desc(panel.axes.1)
            .x_label_formatter(&fx)
            .y_label_formatter(&fy)
            .draw()
            .map_err(io_err)?;
        let (mut curves, mut levels) = (0, 0);
        for mark in marks {
            let colour = if let Mark::Level { .. } = mark {
                levels += 1;
                LEVEL_COLOURS[(levels - 1) % LEVEL_COLOURS.len()]
            } else {
                curves += 1;
                COLOURS[(curves - 1) % COLOURS.len()]
            };
            // A line with more points than the panel has pixels across is drawn one pixel wide:
            // a wider stroke's joins at its sharp turns overshoot the data, past the axes.
            let dense = matches!(*mark, Mark::Line { x, .. } if x.len() > width as usize);
            let line = colour.stroke_width(if dense { 1 } else { 2 });
            let (label, drawn) = match *mark {
                Mark::Line { label, x, y } => (
                    label,
                    chart.draw_series(LineSeries::new(
                        x.iter().copied().zip(y.iter().copied()),
                        line,
                    )),
                ),
                Mark::Dotted { label, x, y } => {
                    let xy: Vec<(f64, f64)> = x.iter().copied().zip(y.iter().copied()).collect();
                    let dots = xy.iter().filter(|p| p.1.is_finite());
                    chart
                        .draw_series(dots.map(|&p| Circle::new(p, 4, colour.filled())))
                        .map_err(io_err)?;
                    // The line breaks at a gap (a non-finite ordinate): one series per stretch.
                    let stretches = xy.split(|p| !p.1.is_finite()).filter(|s| !s.is_empty());
                    for stretch in stretches.clone().skip(1) {
                        chart
                            .draw_series(LineSeries::new(stretch.iter().copied(), line))
                            .map_err(io_err)?;
                    }
                    let first = stretches.take(1).flatten().copied();
                    (label, chart.draw_series(LineSeries::new(first, line)))
                }
                Mark::Points { label, x, y } => (
                    label,
                    chart.draw_series(
                        x.iter()
                            .zip(y)
                            .map(|(&a, &b)| Circle::new((a, b), 4, colour.filled())),
                    ),
                ),
                Mark::Level { label, y: level } => (
                    label,
                    chart.draw_series(DashedLineSeries::new(
                        [(x.0, level), (x.1, level)],
                        10,
                        6,
                        line,
                    )),
                ),
            };
            let entry = drawn.map_err(io_err)?.label(label);
            if matches!(mark, Mark::Points { .. }) {
                entry.legend(move |(px, py)| Circle::new((px + 10, py), 4, colour.filled()));
            } else if matches!(mark, Mark::Dotted { .. }) {
                entry.legend(move |(px, py)| {
                    EmptyElement::at((px, py))
                        + PathElement::new(vec![(0, 0), (20, 0)], line)
                        + Circle::new((10, 0), 4, colour.filled())
                });
            } else {
                entry.legend(move |(px, py)| PathElement::new(vec![(px, py), (px + 20, py)], line));
            }
        }
        if marks.len() < 2 {
            // One curve is named by the axis; a legend would only hide data.
            return Ok(());
        }
        chart
            .configure_series_labels()
            .position(corner)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(io_err)
    }
}
