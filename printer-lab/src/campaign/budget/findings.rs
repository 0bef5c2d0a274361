//! The sensor budget's findings: per factor, the weakest specification of its grid that still
//! holds the nozzle within 1 mm with a margin of 2x (max error <= 0.5 mm), with every
//! stronger grid point holding too; where the next weaker point does not, where the 0.5 mm
//! line is crossed, interpolated between those two measured points (never beyond the grid).
//! Judged twice: on the whole run, and while the Controller prints (past its start delay).

use std::fmt::Write as _;

use super::{Factor, DEFAULTS, FACTORS};
use crate::campaign::figure::Metric;
use crate::campaign::RunResult;

/// The nozzle error that holds 1 mm with a margin of 2x (m).
pub const MARGIN: f64 = 0.5e-3;
/// The accuracy goal (m).
pub const GOAL: f64 = 1e-3;

/// One grid point: the value (in the factor's unit) and its metric (m), `None` if the run
/// failed or is missing.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Point {
    value: f64,
    error: Option<f64>,
}

/// The factor's points, strongest specification first.
fn sweep(results: &[RunResult], f: &Factor, metric: Metric) -> Vec<Point> {
    let mut points: Vec<Point> = f
        .points(results.iter().map(|r| &r.spec))
        .into_iter()
        .map(|(value, run)| Point {
            value,
            error: results
                .iter()
                .find(|r| r.spec.name == run)
                .and_then(|r| metric.of(r.outcome.as_ref().ok()?)),
        })
        .collect();
    // Ascending from `points`: strongest first when a larger value is weaker.
    if !f.weaker_up {
        points.reverse();
    }
    points
}

/// What a sweep says about a limit: the weakest point of the unbroken run of holding points
/// from the strongest, the first point past it, and the limit's crossing between the two.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Verdict {
    weakest: Option<Point>,
    past: Option<Point>,
    crossing: Option<f64>,
    /// Points weaker than `past` that hold again (a sweep need not be monotonic).
    again: Option<Point>,
}

fn verdict(points: &[Point], limit: f64, log: bool) -> Verdict {
    let holds = |p: &Point| p.error.is_some_and(|e| e <= limit);
    let k = points.iter().take_while(|p| holds(p)).count();
    let weakest = k.checked_sub(1).map(|i| points[i]);
    let past = points.get(k).copied();
    let crossing = match (weakest, past) {
        (
            Some(a),
            Some(Point {
                value,
                error: Some(e),
            }),
        ) => {
            let ea = a.error.unwrap_or(limit);
            let s = (limit - ea) / (e - ea);
            let at = |v: f64| if log { v.log10() } else { v };
            let x = at(a.value) + s * (at(value) - at(a.value));
            Some(if log { 10f64.powf(x) } else { x })
        }
        _ => None,
    };
    let again = points.iter().skip(k + 1).find(|p| holds(p)).copied();
    Verdict {
        weakest,
        past,
        crossing,
        again,
    }
}

fn mm(e: Option<f64>) -> String {
    e.map_or_else(|| "FAILED".into(), |e| format!("{:.3} mm", e * 1e3))
}

fn value(v: f64, f: &Factor) -> String {
    format!("{v} {}", f.unit.0)
}

/// Three significant digits.
fn about(v: f64, f: &Factor) -> String {
    let digits = if v == 0.0 {
        0
    } else {
        (2.0 - v.abs().log10().floor()).clamp(0.0, 9.0) as usize
    };
    format!("{v:.digits$} {}", f.unit.0)
}

/// One table row: the factor judged on `metric`.
fn row(results: &[RunResult], f: &Factor, metric: Metric) -> String {
    let points = sweep(results, f, metric);
    let grid: Vec<String> = points.iter().map(|p| p.value.to_string()).collect();
    let default = results
        .iter()
        .find(|r| r.spec.name == DEFAULTS)
        .and_then(|r| f.value_in(&r.spec));
    let at_default = default.map_or_else(
        || "-".into(),
        |d| {
            let e = points.iter().find(|p| p.value == d).and_then(|p| p.error);
            format!("{}: {}", value(d, f), mm(e))
        },
    );
    let margin = verdict(&points, MARGIN, f.log);
    let goal = verdict(&points, GOAL, f.log);
    let weakest = |v: &Verdict| {
        let mut s = match (v.weakest, v.past) {
            (Some(w), None) => format!("{} ({}), the whole grid", value(w.value, f), mm(w.error)),
            (Some(w), Some(_)) => format!("{} ({})", value(w.value, f), mm(w.error)),
            (None, _) => "none on the grid".into(),
        };
        if let Some(a) = v.again {
            let _ = write!(
                s,
                "; holds again at {} ({})",
                value(a.value, f),
                mm(a.error)
            );
        }
        s
    };
    let past = margin.past.map_or_else(
        || "-".into(),
        |p| format!("{}: {}", value(p.value, f), mm(p.error)),
    );
    let crossing = margin.crossing.map_or_else(|| "-".into(), |x| about(x, f));
    format!(
        "| {} ({}) | {} | {at_default} | {} | {past} | {crossing} | {} |\n",
        f.name,
        f.unit.0,
        grid.join(", "),
        weakest(&margin),
        weakest(&goal),
    )
}

/// The report's section: how the sweep was made, then one table on the whole run and one
/// while the Controller prints (past its start delay, where a misaligned set-up's start-up
/// transient settles).
pub fn findings(results: &[RunResult]) -> String {
    let mut s = format!(
        "\n## The weakest specification per factor\n\nOne factor at a time over its grid, every \
         other at the system's realistic default (the run `{DEFAULTS}`, every sweep's point at \
         its default), on the full story at 0.5 m/s with turbulent wind, the seeded \
         misalignment set-up {} (+-0.5 m) and support deflection. The Controller is the same \
         in every run (its estimator's bandwidths are not retuned to the instruments); the \
         torque-limit runs set the Controller's `tau_max` to the motors' limit. A \
         specification holds when the max nozzle error is at most {:.1} mm (1 mm with a \
         margin of 2x) there and at every stronger grid point. \"0.5 mm crossed at\" \
         interpolates the max nozzle error between the weakest point that holds and the next \
         weaker one (linearly in log10 of the value on a log sweep), both measured; nothing is \
         extrapolated beyond the grid. A failed run counts as not holding.\n",
        super::SETUP,
        MARGIN * 1e3
    );
    for (metric, what) in [
        (Metric::NozzleMax, "over the whole run".to_string()),
        (
            Metric::NozzlePrinting,
            "while printing (past the start delay)".to_string(),
        ),
    ] {
        let _ = write!(
            s,
            "\n### Max nozzle error {what}\n\n| factor | grid, strongest first | at the \
             default | weakest within 0.5 mm | next weaker | 0.5 mm crossed at | weakest \
             within 1 mm |\n|---|---|---|---|---|---|---|\n"
        );
        for f in &FACTORS {
            s.push_str(&row(results, f, metric));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(value: f64, error: Option<f64>) -> Point {
        Point { value, error }
    }

    #[test]
    fn the_limit_is_crossed_between_the_last_point_inside_and_the_first_outside() {
        // Noise in um, strongest first: 0.3, 0.4 mm hold, 0.7 mm does not.
        let points = [
            p(10.0, Some(0.3e-3)),
            p(100.0, Some(0.4e-3)),
            p(1000.0, Some(0.7e-3)),
        ];
        let v = verdict(&points, MARGIN, true);
        assert_eq!(v.weakest, Some(points[1]));
        assert_eq!(v.past, Some(points[2]));
        // A third of the way from 0.4 to 0.7 mm, in log10: 10^(2 + 1/3).
        assert!((v.crossing.unwrap() - 10f64.powf(2.0 + 1.0 / 3.0)).abs() < 1e-9);
        let linear = verdict(&points, MARGIN, false).crossing.unwrap();
        assert!((linear - 400.0).abs() < 1e-9, "{linear}");
    }

    #[test]
    fn a_failed_point_ends_the_run_and_nothing_is_extrapolated() {
        let points = [p(1.0, Some(0.2e-3)), p(2.0, None), p(3.0, Some(0.1e-3))];
        let v = verdict(&points, MARGIN, false);
        assert_eq!(v.weakest, Some(points[0]));
        assert_eq!(v.crossing, None, "no number past it to interpolate to");
        assert_eq!(v.again, Some(points[2]), "holds again past the failure");
        let all = verdict(&points[..1], MARGIN, false);
        assert_eq!((all.past, all.crossing, all.again), (None, None, None));
        let none = verdict(&[p(1.0, Some(0.6e-3))], MARGIN, false);
        assert_eq!(none.weakest, None);
    }
}
