//! The figures of the sweeps, drawn from their runs' metrics: the sensor budget's max nozzle
//! error against each factor, and the pre-tension's peaks and errors against its level. They
//! mirror no thesis figure (the thesis assumes ideal instruments and fixes the pre-tension).

use crate::campaign::budget::findings::{GOAL, MARGIN};
use crate::campaign::budget::FACTORS;
use crate::campaign::catalog::{RunSpec, TRACKS};
use crate::campaign::facts::Facts;
use crate::campaign::figure::{Curve, Figure, Metric, PanelSpec};
use crate::campaign::pretension::{self, LEVELS};
use crate::campaign::CampaignError;

/// The 0.5 mm and 1 mm lines of a panel in mm.
fn limits() -> [Curve; 2] {
    [
        Curve::Level {
            label: format!("{} mm (1 mm, 2x margin)", MARGIN * 1e3),
            y: MARGIN * 1e3,
        },
        Curve::Level {
            label: format!("{} mm", GOAL * 1e3),
            y: GOAL * 1e3,
        },
    ]
}

/// One figure per factor: the max nozzle error of its sweep over the whole run and while
/// printing (past the start delay), on a log axis of the error (and of the factor where it spans decades).
pub fn sensors(runs: &[RunSpec], _facts: &mut dyn Facts) -> Result<Vec<Figure>, CampaignError> {
    Ok(FACTORS
        .iter()
        .map(|f| {
            let points = f.points(runs.iter());
            let sweep = |label: String, metric| Curve::Sweep {
                label,
                metric,
                points: points.clone(),
                scale: 1e3,
            };
            let mut curves = vec![
                sweep("whole run".into(), Metric::NozzleMax),
                sweep("while printing".into(), Metric::NozzlePrinting),
            ];
            curves.extend(limits());
            curves.push(Curve::Failed {
                label: "failed (stopped)".into(),
                points,
            });
            let slug = f.name.replace([' ', '-'], "_");
            Figure {
                file: format!("sweep_{slug}.png"),
                thesis: "",
                title: format!("max nozzle error against the {}", f.name),
                caption: format!(
                    "Max nozzle error (true: the plate's x_B, y_B from the reference) against \
                     the {} [{}], every other factor at its default; full story at 0.5 m/s, \
                     wind, misalignment set-up {}, deflection. The runs that failed (stopped \
                     early) are the dots above the lines.",
                    f.name,
                    f.unit.0,
                    crate::campaign::budget::SETUP
                ),
                panels: vec![PanelSpec {
                    title: String::new(),
                    axes: (f.axis, "max nozzle error [mm]"),
                    curves,
                    equal_axes: false,
                    log_axes: (f.log, true),
                }],
            }
        })
        .collect())
}

/// The pre-tension's figure: peak tension, max coarse error and max nozzle error against the
/// least pre-tension torque, one line per track.
pub fn pretension(runs: &[RunSpec], _facts: &mut dyn Facts) -> Result<Vec<Figure>, CampaignError> {
    let points = |track: &str| -> Vec<(f64, String)> {
        LEVELS
            .iter()
            .map(|&l| (l, pretension::name(track, l)))
            .filter(|(_, name)| runs.iter().any(|r| &r.name == name))
            .collect()
    };
    let panel = |axis: &'static str, metric, scale, log: bool, levels: bool| {
        let mut curves: Vec<Curve> = TRACKS
            .iter()
            .map(|track| Curve::Sweep {
                label: (*track).to_string(),
                metric,
                points: points(track),
                scale,
            })
            .collect();
        if levels {
            curves.extend(limits());
        }
        curves.push(Curve::Failed {
            label: "failed (stopped)".into(),
            points: TRACKS.iter().flat_map(|t| points(t)).collect(),
        });
        PanelSpec {
            title: String::new(),
            axes: ("least pre-tension torque tau_pre_min [N m]", axis),
            curves,
            equal_axes: false,
            log_axes: (false, log),
        }
    };
    Ok(vec![Figure {
        file: "pretension.png".into(),
        thesis: "",
        title: "peaks and accuracy against the least pre-tension".into(),
        caption: "Peak cable tension, max coarse error and max nozzle error against the \
                  Controller's tau_pre_min (the plant's start pre-tension alike) on each track \
                  at 0.5 m/s with the realistic instruments and drives, wind, misalignment and \
                  deflection. The runs that failed (stopped early) are the dots above the lines."
            .into(),
        panels: vec![
            panel(
                "peak cable tension [kN]",
                Metric::PeakTension,
                1e-3,
                false,
                false,
            ),
            panel("max coarse error [mm]", Metric::CoarseMax, 1e3, true, false),
            panel("max nozzle error [mm]", Metric::NozzleMax, 1e3, true, true),
        ],
    }])
}
