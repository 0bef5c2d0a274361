//! Logarithmic chart axes. A log axis is drawn as a linear axis of log10 of the values, with
//! ticks of our own at round values (plotters' log axis puts no tick on a span under one
//! decade, and a sweep's nozzle errors often span less): a value's position is its log10 and
//! its tick label the value itself.

use std::ops::Range;

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::types::RangedCoordf64;

use super::chart::Mark;

/// A log axis for plotters: log10 positions mapped linearly, bold ticks at [`log_ticks`], no
/// light mesh lines.
pub(super) struct LogAxis {
    linear: RangedCoordf64,
    ticks: Vec<f64>,
}

impl LogAxis {
    /// The axis from log10 position `lo` to `hi`.
    pub(super) fn new((lo, hi): (f64, f64)) -> Self {
        LogAxis {
            linear: (lo..hi).into(),
            ticks: log_ticks(lo, hi),
        }
    }
}

impl Ranged for LogAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.linear.map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }

    fn range(&self) -> Range<f64> {
        self.linear.range()
    }
}

/// A mark's points at their axis positions ([`position`]), owned.
pub(super) enum Placed<'a> {
    Line(&'a str, Vec<f64>, Vec<f64>),
    Dotted(&'a str, Vec<f64>, Vec<f64>),
    Points(&'a str, Vec<f64>, Vec<f64>),
    Level(&'a str, f64),
}

/// The marks at their positions on axes that are logarithmic as `log` says: a point without a
/// position is left out, a level without one is not drawn.
pub(super) fn place<'a>(marks: &[Mark<'a>], log: (bool, bool)) -> Vec<Placed<'a>> {
    let points = |x: &[f64], y: &[f64]| -> (Vec<f64>, Vec<f64>) {
        x.iter()
            .zip(y)
            .filter_map(|(&a, &b)| Some((position(a, log.0)?, position(b, log.1)?)))
            .unzip()
    };
    marks
        .iter()
        .filter_map(|m| match *m {
            Mark::Line { label, x, y } => {
                let (x, y) = points(x, y);
                Some(Placed::Line(label, x, y))
            }
            Mark::Dotted { label, x, y } => {
                // A gap (a non-finite ordinate) stays one, to break the line there.
                let (x, y) = x
                    .iter()
                    .zip(y)
                    .filter_map(|(&a, &b)| {
                        let b = if b.is_finite() {
                            position(b, log.1)?
                        } else {
                            f64::NAN
                        };
                        Some((position(a, log.0)?, b))
                    })
                    .unzip();
                Some(Placed::Dotted(label, x, y))
            }
            Mark::Points { label, x, y } => {
                let (x, y) = points(x, y);
                Some(Placed::Points(label, x, y))
            }
            Mark::Level { label, y } => position(y, log.1).map(|y| Placed::Level(label, y)),
        })
        .collect()
}

/// Where a value sits on an axis: itself, or on a log axis its log10 (a value that is not
/// positive has no place there).
pub(super) fn position(value: f64, log: bool) -> Option<f64> {
    if !log {
        Some(value)
    } else if value > 0.0 {
        Some(value.log10())
    } else {
        None
    }
}

/// The tick positions of a log axis from log10 `lo` to `hi`: 1, 2 and 5 of each decade, every
/// digit (and 1.5) on a span of about a decade or less, only the decades on one of more than
/// four, so a panel has between three and a dozen or so labels.
fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = hi - lo;
    let mantissas: &[f64] = if span < 1.2 {
        &[1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]
    } else if span <= 4.0 {
        &[1.0, 2.0, 5.0]
    } else {
        &[1.0]
    };
    if !span.is_finite() {
        return Vec::new();
    }
    let mut ticks = Vec::new();
    for decade in (lo.floor() as i32)..=(hi.ceil() as i32) {
        for m in mantissas {
            let at = f64::from(decade) + m.log10();
            if at >= lo && at <= hi {
                ticks.push(at);
            }
        }
    }
    ticks
}

/// The label of the tick at log10 position `at`: the value with three significant digits,
/// without trailing zeros (0.005, 1.5, 2000).
pub(super) fn log_label(at: f64) -> String {
    let value = 10f64.powf(at);
    let digits = (2.0 - value.log10().floor()).clamp(0.0, 15.0) as usize;
    let s = format!("{value:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(lo: f64, hi: f64) -> Vec<String> {
        log_ticks(lo.log10(), hi.log10())
            .into_iter()
            .map(log_label)
            .collect()
    }

    #[test]
    fn a_log_axis_has_round_ticks_at_any_span() {
        assert_eq!(labels(0.2, 0.6), ["0.2", "0.3", "0.4", "0.5", "0.6"]);
        assert_eq!(
            labels(0.004, 2.5),
            ["0.005", "0.01", "0.02", "0.05", "0.1", "0.2", "0.5", "1", "2"]
        );
        assert_eq!(
            labels(100.0, 2e6),
            ["100", "1000", "10000", "100000", "1000000"]
        );
        assert_eq!(labels(1.0, 1.6), ["1", "1.5"]);
    }

    #[test]
    fn only_positive_values_have_a_place_on_a_log_axis() {
        assert_eq!(position(100.0, true), Some(2.0));
        assert_eq!(position(0.0, true), None);
        assert_eq!(position(-1.0, true), None);
        assert_eq!(position(-1.0, false), Some(-1.0));
    }
}
