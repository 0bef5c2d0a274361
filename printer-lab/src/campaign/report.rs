//! The campaign report: one table per group of runs with the metrics the thesis judges by
//! (max and RMS coarse and nozzle error, share within 1 mm and 5 mm, peak tension and torque,
//! the drive limits reached), then the campaign's findings (for the thesis's experiments
//! "thesis says / we measure", [`super::said`]), then the figures (PNGs in `figures/`, each
//! with what it draws and the thesis figure it mirrors), then each run's settings (so the
//! seeded misalignments can be read off).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Duration;

use super::figure::Skipped;
use super::{CampaignError, Figure, Gallery, Limited, RunResult};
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
                "| {} | FAILED: {} |||||||||||||\n",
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
    let printing = f.nozzle_printing().filter(|_| !fine_off);
    format!(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
        r.spec.name,
        mm(a, |e| e.max),
        mm(a, |e| e.rms),
        mm(b, |e| e.max),
        printing.map_or_else(|| "-".into(), |e| format!("{:.3}", e * 1e3)),
        mm(b, |e| e.rms),
        pct(b, |e| e.within_1mm),
        pct(b, |e| e.within_5mm),
        s.peak_tension
            .map_or_else(|| "-".into(), |t| format!("{t:.0}")),
        format_args!("{:.1}", f.peak_torque),
        limits(&f.limited),
        f.wind_deflection
            .map_or_else(|| "-".into(), |d| format!("{:.4}", d * 1e3)),
        format_args!("{:.1}", s.simulated),
        format_args!("{:.2}", s.wall.as_secs_f64()),
    )
}

/// The drive limits a run reached: "motor", "leg", both, "-" for none, "n/a" for a system
/// without the outputs.
pub(super) fn limits(l: &Limited) -> String {
    let hit: Vec<&str> = [(l.motor, "motor"), (l.leg, "leg")]
        .iter()
        .filter(|(f, _)| *f == Some(true))
        .map(|(_, n)| *n)
        .collect();
    if l.motor.is_none() && l.leg.is_none() {
        "n/a".into()
    } else if hit.is_empty() {
        "-".into()
    } else {
        hit.join(", ")
    }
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
            Ok(_) if f.thesis.is_empty() => {
                writeln!(s, "![{}]({FIGURES}/{})\n\n{}\n", f.title, f.file, f.caption)
            }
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
fn to_markdown(
    campaign: &str,
    results: &[RunResult],
    figures: &[Drawn],
    gallery: &Gallery,
    wall: Duration,
) -> String {
    let failed = results.iter().filter(|r| r.outcome.is_err()).count();
    let mut s = format!(
        "# Campaign `{campaign}`\n\n{} runs, {failed} failed, {:.1} s wall time. Errors in mm; \
         shares are of the nozzle error (shown only where the fine stage is on); \"while \
         printing\" is the nozzle error's max while the Controller's `printing` is on, past its \
         start delay; tension in N, torque \
         (commanded) in N m; limits: the drives that reached a limit (`motor_limited`, \
         `leg_limited`); wind deflection is the largest distance of the coarse position from \
         the same run without wind (mm).\n",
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
            "\n## {g}\n\n| run | coarse max | coarse RMS | nozzle max | nozzle max while printing | nozzle RMS | within 1 mm % | within 5 mm % | peak tension | peak torque | limits | wind deflection | simulated s | wall s |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
        );
        for r in results.iter().filter(|r| r.spec.group == g) {
            s.push_str(&row(r));
        }
    }
    s.push_str(&(gallery.findings)(results));
    s.push_str(&figures_section(figures, gallery.not_drawn));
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
    let text = to_markdown(campaign, results, &drawn, gallery, wall);
    std::fs::write(&path, text).map_err(output(&path))?;
    Ok(path)
}
