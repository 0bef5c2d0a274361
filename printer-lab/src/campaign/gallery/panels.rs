//! Panel builders of the galleries: the quantities drawn over time (outputs, unit, bands), a
//! panel per run or per speed, the track in the plane, and the wind figure both campaigns draw.

use cosim::observe::TIME;

use crate::campaign::catalog::SPEEDS;
use crate::campaign::figure::{Curve, Figure, PanelSpec};
use crate::campaign::variant::Variant;

/// What a time panel draws of a run: outputs (legend label, name), axis, unit factor, and
/// horizontal levels in that unit; or, for a tracking error, the distance of a point's
/// outputs from the reference (the true error, where the Controller's `e_A`, `e_B` are its
/// estimates).
pub(super) struct Quantity {
    outputs: &'static [(&'static str, &'static str)],
    axis: &'static str,
    scale: f64,
    levels: &'static [(&'static str, f64)],
    error_of: Option<[&'static str; 2]>,
}

pub(super) const fn quantity(
    outputs: &'static [(&'static str, &'static str)],
    axis: &'static str,
    scale: f64,
) -> Quantity {
    Quantity {
        outputs,
        axis,
        scale,
        levels: &[],
        error_of: None,
    }
}

/// The coarse error: the unit's (x_A, y_A) from the reference.
pub(super) const E_A: Quantity = Quantity {
    error_of: Some(["x_A", "y_A"]),
    ..quantity(&[("e_A", "e_A")], "coarse error e_A [mm]", 1e3)
};
/// The nozzle error, the plate's (x_B, y_B) from the reference, with the thesis's accuracy
/// bands: 1 mm desired, 5 mm acceptable.
pub(super) const E_B: Quantity = Quantity {
    levels: &[("1 mm", 1.0), ("5 mm", 5.0)],
    error_of: Some(["x_B", "y_B"]),
    ..quantity(&[("e_B", "e_B")], "nozzle error e_B [mm]", 1e3)
};
pub(super) const TORQUES: Quantity = quantity(
    &[
        ("tau_1", "tau_1"),
        ("tau_2", "tau_2"),
        ("tau_3", "tau_3"),
        ("tau_4", "tau_4"),
    ],
    "drum torque [N m]",
    1.0,
);
pub(super) const TENSIONS: Quantity = quantity(
    &[
        ("tension_1", "tension_1"),
        ("tension_2", "tension_2"),
        ("tension_3", "tension_3"),
        ("tension_4", "tension_4"),
    ],
    "cable tension [kN]",
    1e-3,
);
pub(super) const SAGS: Quantity = quantity(
    &[
        ("sag_1", "sag_1"),
        ("sag_2", "sag_2"),
        ("sag_3", "sag_3"),
        ("sag_4", "sag_4"),
    ],
    "mid-span sag [mm]",
    1e3,
);
pub(super) const DEFLECTIONS: Quantity = quantity(
    &[
        ("deflection_1", "deflection_1"),
        ("deflection_2", "deflection_2"),
        ("deflection_3", "deflection_3"),
        ("deflection_4", "deflection_4"),
    ],
    "anchor deflection [mm]",
    1e3,
);
pub(super) const PLATFORM_ROTATIONS: Quantity = quantity(
    &[
        ("alpha_B", "alpha_B"),
        ("beta_B", "beta_B"),
        ("zeta_B", "zeta_B"),
    ],
    "plate B rotation [mrad]",
    1e3,
);
/// The unit's rotations one per panel, as the thesis draws them: psi_A is far larger.
pub(super) const UNIT_ROTATIONS: [Quantity; 3] = [
    quantity(&[("phi_A", "phi_A")], "phi_A [mrad]", 1e3),
    quantity(&[("theta_A", "theta_A")], "theta_A [mrad]", 1e3),
    quantity(&[("psi_A", "psi_A")], "psi_A [mrad]", 1e3),
];

/// A panel over time of `q` for each (legend label, run) of `runs`.
pub(super) fn time_panel(
    title: impl Into<String>,
    q: &Quantity,
    runs: &[(&str, &str)],
) -> PanelSpec {
    let mut curves = Vec::new();
    for (run_label, run) in runs {
        for (label, output) in q.outputs {
            let label = match (runs.len() > 1, q.outputs.len() > 1) {
                (true, true) => format!("{run_label} {label}"),
                (true, false) => (*run_label).to_string(),
                (false, _) => (*label).to_string(),
            };
            curves.push(match q.error_of {
                Some(point) => Curve::Error {
                    label,
                    run: (*run).to_string(),
                    point,
                    scale: q.scale,
                },
                None => Curve::Trace {
                    label,
                    run: (*run).to_string(),
                    x: TIME,
                    y: output,
                    scale: q.scale,
                },
            });
        }
    }
    curves.extend(q.levels.iter().map(|(label, y)| Curve::Level {
        label: (*label).to_string(),
        y: *y,
    }));
    PanelSpec {
        title: title.into(),
        axes: ("t [s]", q.axis),
        curves,
        equal_axes: false,
        log_axes: (false, false),
    }
}

/// One panel of `q` per speed, for the runs `name(speed)`.
pub(super) fn per_speed(q: &Quantity, name: impl Fn(f64) -> String) -> Vec<PanelSpec> {
    SPEEDS
        .iter()
        .map(|&v| time_panel(format!("{v} m/s"), q, &[("", &name(v))]))
        .collect()
}

/// The name of the run of `v` on the spiral at `speed`.
pub(super) fn spiral(v: Variant, speed: f64) -> String {
    format!("{} spiral {speed}", v.label)
}

/// The coarse paths of `runs` (legend label, run) in the plane, and the reference last, on top
/// of them, so the deviations show on either side of it.
pub(super) fn track_panel(runs: &[(String, String)]) -> PanelSpec {
    let path = |label: &str, run: &str, x, y| Curve::Trace {
        label: label.into(),
        run: run.into(),
        x,
        y,
        scale: 1.0,
    };
    let mut curves: Vec<Curve> = runs.iter().map(|(l, r)| path(l, r, "x_A", "y_A")).collect();
    curves.push(path("reference", &runs[0].1, "x_ref", "y_ref"));
    PanelSpec {
        title: String::new(),
        axes: ("x [m]", "y [m]"),
        curves,
        equal_axes: true,
        log_axes: (false, false),
    }
}

/// A figure without panels yet: its file, thesis number, title (numbered) and caption.
pub(super) fn figure(file: &str, thesis: &'static str, title: &str, caption: String) -> Figure {
    Figure {
        file: file.into(),
        thesis,
        title: format!("Fig. {thesis}: {title}"),
        caption,
        panels: Vec::new(),
    }
}

/// Fig. 6-13: the coarse position's distance from the calm twin, open and closed loop.
pub(super) fn wind_figure() -> Figure {
    let apart = |title: &str, label: &str| PanelSpec {
        title: title.into(),
        axes: ("t [s]", "deflection by wind [mm]"),
        curves: vec![Curve::Apart {
            label: format!("{label} wind vs calm"),
            run: format!("{label} wind"),
            twin: format!("{label} calm"),
            scale: 1e3,
        }],
        equal_axes: false,
        log_axes: (false, false),
    };
    Figure {
        panels: vec![
            apart("without control (pre-tension only)", "open-loop"),
            apart("with control (nominal hinf+ff+pi)", "closed-loop"),
        ],
        ..figure(
            "fig6-13_wind_rejection.png",
            "6-13",
            "wind disturbance rejection",
            "Distance of the coarse position (x_A, y_A) from the same run without wind, open \
             and closed loop, spiral at 0.3 m/s."
                .into(),
        )
    }
}
