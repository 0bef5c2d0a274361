//! The campaign report: one table per group of runs with the metrics the thesis judges by
//! (max and RMS coarse and nozzle error, share within 1 mm and 5 mm, peak tension and torque),
//! then "thesis says / we measure" for the rows of SPEC section 6, then the figures (PNGs in
//! `figures/`, each with what it draws and the thesis figure it mirrors), then each run's
//! settings (so the seeded misalignments can be read off).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Duration;

use super::catalog::{DUAL_STAGE, DUAL_STAGE_BEFORE, MISALIGNED_IDENTIFIED, MISALIGNED_NOMINAL};
use super::figure::Skipped;
use super::{CampaignError, Figure, Gallery, Metrics, RunResult, RunSpec};
use crate::observe::ErrorStats;

/// The report's file name in the output directory.
pub const REPORT: &str = "report.md";
/// The directory of the figures, next to the report.
pub const FIGURES: &str = "figures";

fn mm(e: Option<&ErrorStats>, f: impl Fn(&ErrorStats) -> f64) -> String {
    e.map_or_else(|| "-".into(), |e| format!("{:.3}", f(e) * 1e3))
}

fn pct(e: Option<&ErrorStats>, f: impl Fn(&ErrorStats) -> f64) -> String {
    e.map_or_else(|| "-".into(), |e| format!("{:.1}", f(e) * 100.0))
}

fn row(r: &RunResult) -> String {
    let f = match &r.outcome {
        Ok(f) => f,
        Err(e) => {
            return format!(
                "| {} | FAILED: {} |||||||||||\n",
                r.spec.name,
                e.to_string().replace('|', "/")
            )
        }
    };
    let s = &f.summary;
    // With the fine stage off the legs pull nothing and the plate sinks under the unit: its
    // distance from the track is no nozzle error of a controller, so it is not shown.
    let fine_off = r
        .spec
        .settings
        .iter()
        .any(|(c, v, x)| c == "Controller" && v == "enable_fine" && x == "false");
    let b = s.nozzle_error.as_ref().filter(|_| !fine_off);
    let a = s.coarse_error.as_ref();
    format!(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
        r.spec.name,
        mm(a, |e| e.max),
        mm(a, |e| e.rms),
        mm(b, |e| e.max),
        mm(b, |e| e.rms),
        pct(b, |e| e.within_1mm),
        pct(b, |e| e.within_5mm),
        s.peak_tension
            .map_or_else(|| "-".into(), |t| format!("{t:.0}")),
        format_args!("{:.1}", f.peak_torque),
        f.wind_deflection
            .map_or_else(|| "-".into(), |d| format!("{:.4}", d * 1e3)),
        format_args!("{:.1}", s.simulated),
        format_args!("{:.2}", s.wall.as_secs_f64()),
    )
}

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

fn thesis_table(results: &[RunResult]) -> String {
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
    let (improved, before) = (
        dual(DUAL_STAGE, "dual-stage "),
        dual(DUAL_STAGE_BEFORE, "before dual-stage "),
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
                    "max nozzle error, improved controller: {}. Before the improvements: {}",
                    improved.join("; "),
                    before.join("; ")
                )
            },
        ),
    ];
    let mut s = String::from("| experiment | thesis says | we measure |\n|---|---|---|\n");
    for (what, says, measure) in rows {
        let _ = writeln!(s, "| {what} | {says} | {measure} |");
    }
    s
}

/// A figure and what became of it: its file, or why it was not drawn.
pub type Drawn<'a> = (&'a Figure, Result<PathBuf, Skipped>);

/// Each drawn figure embedded with what it draws and the thesis figure it mirrors; a line for
/// each one not drawn.
fn figures_section(drawn: &[Drawn], not_drawn: &[(&str, &str)]) -> String {
    let mut s = String::from("\n## Figures\n\n");
    if drawn.is_empty() {
        s.push_str("This campaign draws no figures.\n");
    }
    for (f, outcome) in drawn {
        let _ = match outcome {
            Ok(_) => writeln!(
                s,
                "![{}]({FIGURES}/{})\n\n{} Mirrors thesis Fig. {}.\n",
                f.title, f.file, f.caption, f.thesis
            ),
            Err(why) => writeln!(s, "- {} (`{}`) is not drawn: {why}.\n", f.title, f.file),
        };
    }
    for (number, why) in not_drawn {
        let _ = writeln!(s, "- Fig. {number} is not drawn: {why}.");
    }
    s
}

/// The report as Markdown.
pub fn to_markdown(
    campaign: &str,
    results: &[RunResult],
    figures: &[Drawn],
    not_drawn: &[(&str, &str)],
    wall: Duration,
) -> String {
    let failed = results.iter().filter(|r| r.outcome.is_err()).count();
    let mut s = format!(
        "# Campaign `{campaign}`\n\n{} runs, {failed} failed, {:.1} s wall time. Errors in mm; \
         shares are of the nozzle error (shown only where the fine stage is on); tension in N, \
         torque in N m; wind deflection is the largest distance of the coarse position from the \
         same run without wind (mm).\n",
        results.len(),
        wall.as_secs_f64()
    );
    let mut groups: Vec<&str> = Vec::new();
    for r in results {
        if !groups.contains(&r.spec.group) {
            groups.push(r.spec.group);
        }
    }
    for g in groups {
        let _ = write!(
            s,
            "\n## {g}\n\n| run | coarse max | coarse RMS | nozzle max | nozzle RMS | within 1 mm % | within 5 mm % | peak tension | peak torque | wind deflection | simulated s | wall s |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n"
        );
        for r in results.iter().filter(|r| r.spec.group == g) {
            s.push_str(&row(r));
        }
    }
    let _ = write!(
        s,
        "\n## Thesis says / we measure (SPEC section 6)\n\n{}",
        thesis_table(results)
    );
    s.push_str(&figures_section(figures, not_drawn));
    s.push_str("\n## Settings per run\n\n");
    for r in results {
        let settings: Vec<String> = r
            .spec
            .settings
            .iter()
            .map(|(c, v, x)| format!("{c}.{v}={x}"))
            .collect();
        let _ = writeln!(
            s,
            "- {} (stop {:.1} s): {}",
            r.spec.name,
            r.spec.stop,
            settings.join(" ")
        );
    }
    s
}

/// Draws the figures into `DIR/figures/` and writes `DIR/report.md`. A figure that cannot be
/// drawn (its runs failed, an output is missing, the file cannot be written) is a line in the
/// report, never an error: only the report itself must be written.
pub fn write_report(
    dir: &Path,
    campaign: &str,
    results: &[RunResult],
    gallery: &Gallery,
    wall: Duration,
) -> Result<PathBuf, CampaignError> {
    let output = |path: &Path| {
        let path = path.to_path_buf();
        move |cause| CampaignError::Output { path, cause }
    };
    std::fs::create_dir_all(dir).map_err(output(dir))?;
    let figures = dir.join(FIGURES);
    let drawn: Vec<Drawn> = gallery
        .figures
        .iter()
        .map(|f| {
            // A file of an earlier campaign in the same directory must not pass for this one's.
            let stale = figures.join(&f.file);
            if stale.exists() {
                if let Err(e) = std::fs::remove_file(&stale) {
                    return (f, Err(Skipped::Draw(e)));
                }
            }
            (f, f.draw(&figures, results))
        })
        .collect();
    let path = dir.join(REPORT);
    let text = to_markdown(campaign, results, &drawn, gallery.not_drawn, wall);
    std::fs::write(&path, text).map_err(output(&path))?;
    Ok(path)
}
