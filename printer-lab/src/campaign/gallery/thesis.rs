//! The thesis campaign's figures, in the thesis's order.

use super::panels::{
    figure, per_speed, spiral, time_panel, track_panel, wind_figure, DEFLECTIONS, E_A, E_B,
    PLATFORM_ROTATIONS, SAGS, TENSIONS, TORQUES, UNIT_ROTATIONS,
};
use crate::campaign::catalog::{RunSpec, MISALIGNED_IDENTIFIED, MISALIGNED_NOMINAL, SPEEDS};
use crate::campaign::facts::Facts;
use crate::campaign::figure::{Curve, Figure, PanelSpec};
use crate::campaign::variant::{
    Variant, NOMINAL_FF_PI, NOMINAL_HINF, ROBUST_FF, ROBUST_FF_PI, ROBUST_HINF,
};
use crate::campaign::CampaignError;

/// The thesis figures the thesis campaign does not draw.
pub const THESIS_NOT_DRAWN: &[(&str, &str)] = &[(
    "6-16",
    "a schematic of the support-structure model (guided mass, spring, damper), not a result",
)];

/// Fig. 6-1/6-3/6-5/6-7 and 6-2/6-4/6-6/6-8: the overview and the error of one stage, thesis
/// figures `numbers` (whose chapter-6 number n, n + 1 the file names carry).
fn stage_figures(v: Variant, (n, numbers): (usize, [&'static str; 2]), stage: &str) -> [Figure; 2] {
    let runs: Vec<(String, String)> = SPEEDS
        .iter()
        .map(|&s| (format!("x_A, y_A at {s} m/s"), spiral(v, s)))
        .collect();
    let slug = v.label.replace([' ', '+'], "_");
    let overview = Figure {
        panels: vec![track_panel(&runs)],
        ..figure(
            &format!("fig6-{n:02}_{slug}_overview.png"),
            numbers[0],
            &format!("tracking overview, {stage}"),
            format!(
                "Reference track and coarse position (x_A, y_A) of {stage} on the spiral at \
                 0.1, 0.3 and 0.5 m/s with wind."
            ),
        )
    };
    let error = Figure {
        panels: per_speed(&E_A, |s| spiral(v, s)),
        ..figure(
            &format!("fig6-{:02}_{slug}_error.png", n + 1),
            numbers[1],
            &format!("tracking error, {stage}"),
            format!("Coarse error e_A over time of {stage} on the spiral, one panel per speed."),
        )
    };
    [overview, error]
}

/// The anchors (x, y) of a run: `nominal` plus its `anchor_dx_i`, `anchor_dy_i` settings.
fn anchors(run: &RunSpec, nominal: [[f64; 2]; 4]) -> Vec<[f64; 2]> {
    let offset = |name: String| {
        run.settings
            .iter()
            .find(|(c, v, _)| c == "Coarse" && *v == name)
            .and_then(|(_, _, x)| x.parse::<f64>().ok())
            .unwrap_or(0.0)
    };
    (1..=4)
        .zip(nominal)
        .map(|(i, [x, y])| {
            [
                x + offset(format!("anchor_dx_{i}")),
                y + offset(format!("anchor_dy_{i}")),
            ]
        })
        .collect()
}

/// Each run as its own curve, labelled with its name.
fn names<'a>(runs: &[&'a RunSpec]) -> Vec<(&'a str, &'a str)> {
    runs.iter()
        .map(|r| (r.name.as_str(), r.name.as_str()))
        .collect()
}

/// Fig. 6-14 and 6-15: the misaligned anchors (around the `nominal` ones) and the coarse error
/// of those set-ups, on the nominal anchors (the thesis's controller) and on the identified
/// ones.
fn misalignment_figures(
    setups: &[&RunSpec],
    identified: &[&RunSpec],
    nominal: [[f64; 2]; 4],
) -> [Figure; 2] {
    let locations = PanelSpec {
        title: String::new(),
        axes: ("x [m]", "y [m]"),
        curves: vec![
            Curve::Points {
                label: "nominal".into(),
                xy: nominal.to_vec(),
            },
            Curve::Points {
                label: format!("{} misaligned set-ups", setups.len()),
                xy: setups.iter().flat_map(|r| anchors(r, nominal)).collect(),
            },
        ],
        equal_axes: true,
        log_axes: (false, false),
    };
    let (on_nominal, online) = (names(setups), names(identified));
    [
        Figure {
            panels: vec![locations],
            ..figure(
                "fig6-14_actuator_locations.png",
                "6-14",
                "random actuator locations",
                "Nominal anchor positions and those of the seeded misaligned set-ups (offsets \
                 uniform in +-0.5 m)."
                    .into(),
            )
        },
        Figure {
            panels: vec![
                time_panel("nominal anchors", &E_A, &on_nominal),
                time_panel("identified anchors", &E_A, &online),
            ],
            ..figure(
                "fig6-15_misaligned_error.png",
                "6-15",
                "tracking error of misaligned set-ups",
                "Coarse error e_A over time of each misaligned set-up (nominal hinf+ff+pi with \
                 the fine stage, first 20 s of the spiral at 0.5 m/s): above on the nominal \
                 anchors, as the thesis's controller, below on the anchors identified online."
                    .into(),
            )
        },
    ]
}

/// The figures of the thesis campaign, in the thesis's order; Fig. 6-14 draws the anchors
/// around the system's own nominal ones.
pub fn thesis(runs: &[RunSpec], facts: &mut dyn Facts) -> Result<Vec<Figure>, CampaignError> {
    let mut figures = Vec::new();
    for (v, n, stage) in [
        (NOMINAL_HINF, (1, ["6-1", "6-2"]), "nominal H-inf"),
        (ROBUST_HINF, (3, ["6-3", "6-4"]), "robust H-inf"),
        (
            ROBUST_FF,
            (5, ["6-5", "6-6"]),
            "robust H-inf + feed-forward",
        ),
        (
            ROBUST_FF_PI,
            (7, ["6-7", "6-8"]),
            "robust H-inf + feed-forward + PI",
        ),
    ] {
        figures.extend(stage_figures(v, n, stage));
    }
    let last = |s| spiral(ROBUST_FF_PI, s);
    figures.push(Figure {
        panels: per_speed(&TORQUES, last),
        ..figure(
            "fig6-09_control_input.png",
            "6-9",
            "control input, robust H-inf + FF + PI",
            "Drum torques tau_1..tau_4 of robust H-inf + feed-forward + PI on the spiral, one \
             panel per speed."
                .into(),
        )
    });
    figures.push(Figure {
        panels: UNIT_ROTATIONS
            .iter()
            .map(|q| time_panel("", q, &[("", &last(0.5))]))
            .collect(),
        ..figure(
            "fig6-10_local_rotations.png",
            "6-10",
            "local rotations of the printing unit",
            "Rotations phi_A, theta_A, psi_A of the printing unit, robust H-inf + FF + PI on \
             the spiral at 0.5 m/s."
                .into(),
        )
    });
    figures.push(Figure {
        panels: vec![time_panel("", &SAGS, &[("", &last(0.3))])],
        ..figure(
            "fig6-11_cable_sagging.png",
            "6-11",
            "cable sagging",
            "Mid-span sag of the four cables, robust H-inf + FF + PI on the spiral at 0.3 m/s."
                .into(),
        )
    });
    figures.push(Figure {
        panels: vec![time_panel("", &TENSIONS, &[("", &last(0.5))])],
        ..figure(
            "fig6-12_cable_tensions.png",
            "6-12",
            "cable tensions",
            "Tensions of the four cables, robust H-inf + FF + PI on the spiral at 0.5 m/s.".into(),
        )
    });
    figures.push(wind_figure());
    let group = |g: &str| -> Vec<&RunSpec> { runs.iter().filter(|r| r.group == g).collect() };
    figures.extend(misalignment_figures(
        &group(MISALIGNED_NOMINAL),
        &group(MISALIGNED_IDENTIFIED),
        facts.nominal_anchors()?,
    ));
    let without = spiral(NOMINAL_FF_PI, 0.3);
    figures.push(Figure {
        panels: vec![
            time_panel("", &DEFLECTIONS, &[("", "deflection")]),
            time_panel(
                "",
                &E_A,
                &[
                    ("with deflection", "deflection"),
                    ("without (fine stage off)", &without),
                ],
            ),
        ],
        ..figure(
            "fig6-17_support_deflection.png",
            "6-17",
            "support structure deflection and tracking error",
            format!(
                "Anchor deflections along the cables and coarse error e_A of the deflection run \
                 (nominal hinf+ff+pi+fine, spiral at 0.3 m/s) against {without}."
            ),
        )
    });
    for (prefix, suffix, controller) in [
        ("dual-stage", "", "the improved controller"),
        (
            "before dual-stage",
            "_before",
            "the controller before the improvements",
        ),
        (
            "realistic dual-stage",
            "_realistic",
            "realistic instruments and drives",
        ),
    ] {
        for (thesis, track, name) in [
            ("8-2", "circle", "circular"),
            ("8-3", "square", "square"),
            ("8-4", "full_story", "full story"),
        ] {
            let number = thesis.replace("8-", "8-0");
            figures.push(Figure {
                panels: per_speed(&E_B, |s| format!("{prefix} {track} {s}")),
                ..figure(
                    &format!("fig{number}_{track}_nozzle_error{suffix}.png"),
                    thesis,
                    &format!("nozzle error, {name} track, {controller}"),
                    format!(
                        "Nozzle error e_B of the dual stage with {controller} (wind, a seeded \
                         +-0.5 m misalignment, support deflection) on the {name} track with the \
                         1 mm and 5 mm bands, one panel per speed."
                    ),
                )
            });
        }
    }
    figures.push(Figure {
        panels: per_speed(&PLATFORM_ROTATIONS, |s| format!("dual-stage square {s}")),
        ..figure(
            "fig8-05_sg_rotations.png",
            "8-5",
            "local rotations of the SG platform, square",
            "Rotations alpha_B, beta_B, zeta_B of the moving plate on the square track, one \
             panel per speed."
                .into(),
        )
    });
    Ok(figures)
}
