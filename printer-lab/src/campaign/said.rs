//! The report's findings for the thesis's experiments: "thesis says / we measure" for the
//! rows of SPEC section 6, each from the runs of the campaign that has them.

use std::fmt::Write as _;

use super::catalog::{
    DUAL_STAGE, DUAL_STAGE_BEFORE, DUAL_STAGE_REALISTIC, MISALIGNED_IDENTIFIED, MISALIGNED_NOMINAL,
};
use super::{Metrics, RunResult, RunSpec};

/// The max coarse error of the named run (m), if it succeeded.
pub fn max_coarse(results: &[RunResult], name: &str) -> Option<f64> {
    metric(results, name, |f| f.summary.coarse_error.map(|e| e.max))
}

/// The metrics of the runs that `keep` selects and that succeeded.
fn succeeded<'a>(
    results: &'a [RunResult],
    keep: impl Fn(&RunSpec) -> bool + 'a,
) -> impl Iterator<Item = &'a Metrics> + 'a {
    results
        .iter()
        .filter(move |r| keep(&r.spec))
        .filter_map(|r| r.outcome.as_ref().ok())
}

fn metric(
    results: &[RunResult],
    name: &str,
    pick: impl Fn(&Metrics) -> Option<f64>,
) -> Option<f64> {
    succeeded(results, |s| s.name == name).next().and_then(pick)
}

/// Max coarse error of each stage against the one before it, at each speed of the spiral.
fn stage_ratio(results: &[RunResult], from: &str, to: &str) -> String {
    let mut parts = Vec::new();
    for speed in ["0.1", "0.3", "0.5"] {
        let name = |stage: &str| format!("{stage} spiral {speed}");
        let (Some(a), Some(b)) = (
            max_coarse(results, &name(from)),
            max_coarse(results, &name(to)),
        ) else {
            continue;
        };
        parts.push(format!(
            "{speed} m/s: {:.2} -> {:.2} mm ({:+.0} %)",
            a * 1e3,
            b * 1e3,
            (b / a - 1.0) * 100.0
        ));
    }
    if parts.is_empty() {
        "not run in this campaign".into()
    } else {
        parts.join("; ")
    }
}

fn group_max(
    results: &[RunResult],
    group: &str,
    pick: impl Fn(&Metrics) -> Option<f64>,
) -> Option<f64> {
    succeeded(results, |s| s.group.starts_with(group))
        .filter_map(pick)
        .reduce(f64::max)
}

/// The report's section "thesis says / we measure" for the rows of SPEC section 6.
pub fn thesis_says(results: &[RunResult]) -> String {
    let opt = |x: Option<f64>, f: &dyn Fn(f64) -> String| {
        x.map_or_else(|| "not run in this campaign".into(), f)
    };
    let wind = |label: &str| metric(results, &format!("{label} wind"), |f| f.wind_deflection);
    let per_speed = |stage: &str| {
        let maxima: Vec<String> = ["0.1", "0.3", "0.5"]
            .iter()
            .filter_map(|v| {
                max_coarse(results, &format!("{stage} spiral {v}"))
                    .map(|e| format!("{v} m/s: max {:.2} mm", e * 1e3))
            })
            .collect();
        if maxima.is_empty() {
            "not run (or failed) in this campaign".into()
        } else {
            maxima.join("; ")
        }
    };
    let both = |from: &str, to: &str| {
        format!(
            "robust design: {}. Nominal design: {}",
            stage_ratio(results, &format!("robust {from}"), &format!("robust {to}")),
            stage_ratio(
                results,
                &format!("nominal {from}"),
                &format!("nominal {to}")
            )
        )
    };
    let dual = |group: &str, prefix: &str| -> Vec<String> {
        results
            .iter()
            .filter(|r| r.spec.group == group)
            .filter_map(|r| {
                Some(format!(
                    "{}: {:.2} mm",
                    r.spec.name.trim_start_matches(prefix),
                    r.outcome.as_ref().ok()?.summary.nozzle_error?.max * 1e3
                ))
            })
            .collect()
    };
    let (improved, before, realistic) = (
        dual(DUAL_STAGE, "dual-stage "),
        dual(DUAL_STAGE_BEFORE, "before dual-stage "),
        dual(DUAL_STAGE_REALISTIC, "realistic dual-stage "),
    );
    let misaligned = |group: &str| {
        let worst = |pick: fn(&Metrics) -> Option<f64>| group_max(results, group, pick);
        match (
            worst(|f| f.summary.coarse_error.map(|e| e.max)),
            worst(|f| f.summary.nozzle_error.map(|e| e.max)),
        ) {
            (Some(a), Some(b)) => format!("{:.2} / {:.3} mm", a * 1e3, b * 1e3),
            _ => "not run in this campaign".into(),
        }
    };
    let rows = [
        (
            "nominal H-inf only",
            "errors grow after tight curves and with speed",
            per_speed("nominal hinf"),
        ),
        (
            "robust H-inf only",
            "smoother, error about equal at all speeds",
            per_speed("robust hinf"),
        ),
        (
            "+ feed-forward",
            "max error about halved",
            both("hinf", "hinf+ff"),
        ),
        (
            "+ PI",
            "further -80 % at 0.1 m/s, -50 % at 0.3 and 0.5 m/s",
            both("hinf+ff", "hinf+ff+pi"),
        ),
        (
            "wind rejection",
            "deflection from ~2 cm to order 1e-4 m",
            match (wind("open-loop"), wind("closed-loop")) {
                (Some(o), Some(c)) => format!(
                    "open loop {:.2} mm, closed loop {:.4} mm ({:.0}x smaller)",
                    o * 1e3,
                    c * 1e3,
                    o / c
                ),
                _ => "not run".into(),
            },
        ),
        (
            "misalignment",
            "transient, then no serious degradation",
            format!(
                "worst of 10 set-ups, max coarse / nozzle error: nominal anchors (the thesis's \
                 controller) {}; identified anchors {}",
                misaligned(MISALIGNED_NOMINAL),
                misaligned(MISALIGNED_IDENTIFIED)
            ),
        ),
        (
            "support deflection",
            "start-up resonance, no major complication",
            opt(
                group_max(results, "support deflection", |f| {
                    f.summary.nozzle_error.map(|e| e.max)
                }),
                &|e| format!("max nozzle error {:.3} mm", e * 1e3),
            ),
        ),
        (
            "fine stage",
            "<= 1 mm only at 0.1 m/s; <= 5 mm at 0.3; 0.5 not acceptable except the circle",
            if improved.is_empty() {
                "not run in this campaign".into()
            } else {
                format!(
                    "max nozzle error, improved controller: {}. Before the improvements: {}. \
                     Improved controller with the realistic instruments and drives: {}",
                    improved.join("; "),
                    before.join("; "),
                    realistic.join("; ")
                )
            },
        ),
    ];
    let mut s = String::from(
        "\n## Thesis says / we measure (SPEC section 6)\n\nThe thesis's experiments assume ideal \
         measurement (5-1-1): they run with ideal instruments and drives (the settings of the \
         scenario `ideal`), all but the dual stage with the realistic instruments and drives.\n\n\
         | experiment | thesis says | we measure |\n|---|---|---|\n",
    );
    for (what, says, measure) in rows {
        let _ = writeln!(s, "| {what} | {says} | {measure} |");
    }
    s
}
