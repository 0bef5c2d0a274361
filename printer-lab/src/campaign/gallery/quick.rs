//! The quick campaign's figures: its stages, tensions, wind rejection, misalignment and nozzle
//! error, each the kind of a thesis figure.

use super::panels::{figure, spiral, time_panel, track_panel, wind_figure, E_A, E_B, TENSIONS};
use crate::campaign::catalog::RunSpec;
use crate::campaign::facts::Facts;
use crate::campaign::figure::Figure;
use crate::campaign::variant::{DUAL, NOMINAL_FF, NOMINAL_FF_PI, NOMINAL_HINF};
use crate::campaign::CampaignError;

/// The figures of the quick campaign: its stages, wind rejection, misalignment, nozzle error
/// (none needs more of the printer system than its runs' traces).
pub fn quick(runs: &[RunSpec], _facts: &mut dyn Facts) -> Result<Vec<Figure>, CampaignError> {
    let stages = [NOMINAL_HINF, NOMINAL_FF, NOMINAL_FF_PI];
    let paths: Vec<(String, String)> = stages
        .iter()
        .map(|v| (v.label.to_string(), spiral(*v, 0.3)))
        .collect();
    let dual = spiral(DUAL, 0.3);
    let misaligned: Vec<(&str, &str)> = runs
        .iter()
        .filter(|r| r.name.ends_with(" misaligned"))
        .map(|r| (r.name.as_str(), r.name.as_str()))
        .collect();
    Ok(vec![
        Figure {
            panels: vec![track_panel(&paths)],
            ..figure(
                "fig6-01_stages_overview.png",
                "6-1, 6-5, 6-7",
                "tracking overview of the stages",
                "Reference track and coarse position (x_A, y_A) of each nominal-design stage on \
                 the spiral at 0.3 m/s with wind (25 s)."
                    .into(),
            )
        },
        Figure {
            panels: paths
                .iter()
                .map(|(l, r)| time_panel(l.as_str(), &E_A, &[("", r)]))
                .collect(),
            ..figure(
                "fig6-02_stages_error.png",
                "6-2, 6-6, 6-8",
                "tracking error of the stages",
                "Coarse error e_A over time of each nominal-design stage, one panel per stage."
                    .into(),
            )
        },
        Figure {
            panels: vec![time_panel("", &TENSIONS, &[("", &dual)])],
            ..figure(
                "fig6-12_cable_tensions.png",
                "6-12",
                "cable tensions",
                format!("Tensions of the four cables in {dual}."),
            )
        },
        wind_figure(),
        Figure {
            panels: vec![time_panel("", &E_A, &misaligned)],
            ..figure(
                "fig6-15_misaligned_error.png",
                "6-15",
                "tracking error, misaligned anchors",
                "Coarse error e_A over time of each stage with three anchors misaligned by \
                 0.15-0.2 m and the controller on its nominal geometry, as the thesis's."
                    .into(),
            )
        },
        Figure {
            panels: vec![time_panel("", &E_B, &[("", &dual)])],
            ..figure(
                "fig8-02_nozzle_error.png",
                "8-2 to 8-4",
                "nozzle error with the fine stage",
                format!(
                    "Nozzle error e_B of {dual} (spiral, not the thesis's circle, square or full \
                     story) with the 1 mm and 5 mm bands."
                ),
            )
        },
    ])
}
