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

use plotters::coord::Shift;
use plotters::prelude::*;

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

/// Decimals that tell ten ticks across `span` apart: a tension of 20 000 N varying by 1 mN
/// needs labels like 20000.0005, not ten times "20000.0".
pub(super) fn decimals(span: f64) -> usize {
    let step = span.abs() / 10.0;
    if step > 0.0 && step.is_finite() {
        (-step.log10().floor()).clamp(0.0, 12.0) as usize
    } else {
        1
    }
}

/// The axis range of `values`, padded by 2 %. A signal flat to within a millionth of its size
/// is drawn flat, in a band of +-0.1 % (or +-0.5 around zero), rather than magnifying its
/// rounding noise.
fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(v), h.max(v))
        });
    let magnitude = lo.abs().max(hi.abs());
    if lo > hi {
        (0.0, 1.0)
    } else if hi - lo <= 1e-6 * magnitude || hi - lo < 1e-12 {
        let pad = if magnitude > 1e-9 {
            1e-3 * magnitude
        } else {
            0.5
        };
        (lo - pad, hi + pad)
    } else {
        (lo - 0.02 * (hi - lo), hi + 0.02 * (hi - lo))
    }
}

/// A tick label with `digits` decimals; "-0.0" is printed "0.0".
fn tick(v: f64, digits: usize) -> String {
    let s = format!("{v:.digits$}");
    match s.strip_prefix('-') {
        Some(unsigned) if unsigned.chars().all(|c| c == '0' || c == '.') => unsigned.into(),
        _ => s,
    }
}

/// The corner whose legend box would hide the fewest points, upper right when it is free:
/// the box is taken as 30 % of the width and 16 px per entry high, in a plotting area of
/// `pixels`. Levels do not count: a level under the legend is still named in it.
fn legend_corner(
    marks: &[Mark],
    x: (f64, f64),
    y: (f64, f64),
    pixels: (u32, u32),
) -> SeriesLabelPosition {
    let entries = marks.len() as f64;
    let tall = ((16.0 * entries + 20.0) / f64::from(pixels.1.max(1))).min(1.0);
    let (bw, bh) = (0.3 * (x.1 - x.0), tall * (y.1 - y.0));
    let corners = [
        (SeriesLabelPosition::UpperRight, x.1 - bw, y.1 - bh),
        (SeriesLabelPosition::UpperLeft, x.0, y.1 - bh),
        (SeriesLabelPosition::LowerRight, x.1 - bw, y.0),
        (SeriesLabelPosition::LowerLeft, x.0, y.0),
    ];
    let hidden = |&(_, bx, by): &(SeriesLabelPosition, f64, f64)| -> usize {
        let inside = |px: f64, py: f64| px >= bx && px <= bx + bw && py >= by && py <= by + bh;
        marks
            .iter()
            .map(|m| match *m {
                Mark::Line { x, y, .. } | Mark::Points { x, y, .. } => {
                    x.iter().zip(y).filter(|(&px, &py)| inside(px, py)).count()
                }
                Mark::Level { .. } => 0,
            })
            .sum()
    };
    // min_by_key keeps the first of equals: the upper right when nothing is hidden anywhere.
    corners
        .iter()
        .min_by_key(|c| hidden(c))
        .map_or(SeriesLabelPosition::UpperRight, |c| c.0.clone())
}

/// Widens the shorter of the two ranges about its centre so that a metre spans as many
/// pixels on both axes of a plotting area of `pixels` (width, height).
fn equalize(x: (f64, f64), y: (f64, f64), pixels: (u32, u32)) -> ((f64, f64), (f64, f64)) {
    let (w, h) = (f64::from(pixels.0.max(1)), f64::from(pixels.1.max(1)));
    let per_pixel = ((x.1 - x.0) / w).max((y.1 - y.0) / h);
    let around = |(lo, hi): (f64, f64), px: f64| {
        let (c, half) = (0.5 * (lo + hi), 0.5 * per_pixel * px);
        (c - half, c + half)
    };
    (around(x, w), around(y, h))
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
    let xs = panel.marks.iter().flat_map(|m| match m {
        Mark::Line { x, .. } | Mark::Points { x, .. } => x.iter().copied(),
        Mark::Level { .. } => [].iter().copied(),
    });
    let ys = panel.marks.iter().flat_map(|m| match m {
        Mark::Line { y, .. } | Mark::Points { y, .. } => y.iter().copied(),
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
    let mut chart = ChartBuilder::on(&area)
        .margin(MARGIN)
        .x_label_area_size(X_LABELS)
        .y_label_area_size(Y_LABELS)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(io_err)?;
    let (x_digits, y_digits) = (decimals(x.1 - x.0), decimals(y.1 - y.0));
    let fx = move |v: &f64| tick(*v, x_digits);
    let fy = move |v: &f64| tick(*v, y_digits);
    chart
        .configure_mesh()
        .x_desc(panel.axes.0)
        .y_desc(panel.axes.1)
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .draw()
        .map_err(io_err)?;
    let (mut curves, mut levels) = (0, 0);
    for mark in &panel.marks {
        let colour = if let Mark::Level { .. } = mark {
            levels += 1;
            LEVEL_COLOURS[(levels - 1) % LEVEL_COLOURS.len()]
        } else {
            curves += 1;
            COLOURS[(curves - 1) % COLOURS.len()]
        };
        let line = colour.stroke_width(2);
        let (label, drawn) = match *mark {
            Mark::Line { label, x, y } => (
                label,
                chart.draw_series(LineSeries::new(
                    x.iter().copied().zip(y.iter().copied()),
                    line,
                )),
            ),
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
        } else {
            entry.legend(move |(px, py)| PathElement::new(vec![(px, py), (px + 20, py)], line));
        }
    }
    if panel.marks.len() < 2 {
        // One curve is named by the axis; a legend would only hide data.
        return Ok(());
    }
    chart
        .configure_series_labels()
        .position(legend_corner(&panel.marks, x, y, plot))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(io_err)
}
