//! A panel's axes: the range its marks need, the tick labels' decimals, the legend's corner,
//! the equal scale of a track's two axes.

use plotters::prelude::SeriesLabelPosition;

use super::chart::Mark;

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
pub(super) fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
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
pub(super) fn tick(v: f64, digits: usize) -> String {
    let s = format!("{v:.digits$}");
    match s.strip_prefix('-') {
        Some(unsigned) if unsigned.chars().all(|c| c == '0' || c == '.') => unsigned.into(),
        _ => s,
    }
}

/// The corner whose legend box would hide the fewest points, upper right when it is free:
/// the box is taken as 30 % of the width and 16 px per entry high, in a plotting area of
/// `pixels`. Levels do not count: a level under the legend is still named in it.
pub(super) fn legend_corner(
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
                Mark::Line { x, y, .. } | Mark::Dotted { x, y, .. } | Mark::Points { x, y, .. } => {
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
pub(super) fn equalize(
    x: (f64, f64),
    y: (f64, f64),
    pixels: (u32, u32),
) -> ((f64, f64), (f64, f64)) {
    let (w, h) = (f64::from(pixels.0.max(1)), f64::from(pixels.1.max(1)));
    let per_pixel = ((x.1 - x.0) / w).max((y.1 - y.0) / h);
    let around = |(lo, hi): (f64, f64), px: f64| {
        let (c, half) = (0.5 * (lo + hi), 0.5 * per_pixel * px);
        (c - half, c + half)
    };
    (around(x, w), around(y, h))
}
