//! The sensor-budget campaign `sensors`: which instruments and motors hold the nozzle within
//! 1 mm with a margin of 2x. One factor at a time is swept over a grid, every other at the
//! system's realistic default, on the hardest run of the dual stage: the full story at 0.5 m/s
//! with turbulent wind, a seeded misalignment and support deflection. The default of each
//! factor is read from the printer system ([`Facts::parameter`]); the run at the defaults is
//! every sweep's point there, and sets each factor to it explicitly, so the report's settings
//! show every point's value.

use super::catalog::{base, full_track, set, spec, RunSpec, Setting};
use super::facts::Facts;
use super::setups::misalignments;
use super::variant::DUAL;
use super::CampaignError;

pub mod findings;

pub use findings::findings;

/// An instrument or drive specification the campaign sweeps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Factor {
    /// Its name: the report's group and the start of its runs' names.
    pub name: &'static str,
    /// The unit of the grid's values, and its power of ten in the parameters' SI unit.
    pub unit: (&'static str, i32),
    /// The figure's axis.
    pub axis: &'static str,
    /// The parameters (component, variable) set to the value; the default is the first's.
    pub targets: &'static [(&'static str, &'static str)],
    /// The values swept, ascending, in [`Factor::unit`].
    pub grid: &'static [f64],
    /// Swept over decades, so drawn on a log axis and interpolated in log10 of the value.
    pub log: bool,
    /// The specification is weaker the larger the value (noise, latency, lag), else the
    /// smaller (rate, counts, torque).
    pub weaker_up: bool,
}

/// The factors, in the report's order.
pub const FACTORS: [Factor; 8] = [
    Factor {
        name: "tracker noise",
        unit: ("um", -6),
        axis: "tracker noise, 1 sigma per axis [um]",
        targets: &[("Sensors", "tracker_noise")],
        grid: &[
            5.0, 10.0, 20.0, 50.0, 70.0, 100.0, 200.0, 500.0, 1000.0, 2000.0,
        ],
        log: true,
        weaker_up: true,
    },
    Factor {
        name: "tracker latency",
        unit: ("ms", -3),
        axis: "tracker latency [ms]",
        targets: &[("Sensors", "tracker_latency")],
        grid: &[0.0, 2.0, 5.0, 6.0, 7.0, 8.0, 10.0, 20.0, 50.0],
        log: false,
        weaker_up: true,
    },
    Factor {
        name: "tracker rate",
        unit: ("Hz", 0),
        axis: "tracker rate [Hz]",
        targets: &[("Sensors", "tracker_rate")],
        grid: &[20.0, 50.0, 100.0, 150.0, 200.0, 500.0, 1000.0],
        log: true,
        weaker_up: false,
    },
    Factor {
        name: "encoder counts",
        unit: ("counts/rev", 0),
        axis: "encoder counts per revolution",
        targets: &[("Sensors", "encoder_counts")],
        grid: &[256.0, 512.0, 1024.0, 4096.0, 8192.0, 65536.0, 1048576.0],
        log: true,
        weaker_up: false,
    },
    Factor {
        name: "load-cell noise",
        unit: ("N", 0),
        axis: "load-cell noise, 1 sigma [N]",
        targets: &[("Sensors", "loadcell_noise")],
        grid: &[1.0, 10.0, 20.0, 100.0, 1000.0, 3000.0],
        log: true,
        weaker_up: true,
    },
    Factor {
        name: "load-cell bias",
        unit: ("N", 0),
        axis: "load-cell bias [N]",
        targets: &[("Sensors", "loadcell_bias")],
        grid: &[0.0, 100.0, 1000.0, 3000.0],
        log: false,
        weaker_up: true,
    },
    // The Controller limits its commands to what the motors deliver, as a drive configured
    // for its motors does: otherwise a stronger motor would change nothing above the
    // Controller's own limit.
    Factor {
        name: "motor torque limit",
        unit: ("kN m", 3),
        axis: "drum motor torque limit [kN m]",
        targets: &[("Coarse", "motor_tau_max"), ("Controller", "tau_max")],
        grid: &[5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 15.0],
        log: false,
        weaker_up: false,
    },
    Factor {
        name: "motor time constant",
        unit: ("ms", -3),
        axis: "drum motor time constant [ms]",
        targets: &[("Coarse", "motor_time_constant")],
        grid: &[0.0, 1.0, 2.0, 5.0, 7.0, 10.0, 15.0, 20.0, 50.0],
        log: false,
        weaker_up: true,
    },
];

/// The run at every default, every sweep's point there.
pub const DEFAULTS: &str = "defaults";
/// Its group.
const DEFAULTS_GROUP: &str =
    "the realistic defaults (full story, 0.5 m/s, turbulent wind, set-up 9, deflection)";

/// The track and speed of every run.
const TRACK: (&str, f64) = ("full_story", 0.5);
/// The seeded misalignment (1-based, of [`misalignments`]): the dual-stage group's run on the
/// full story at 0.5 m/s has the same.
pub const SETUP: usize = 9;

/// A value of `factor` as a parameter's text in SI units ("50e-6"); exact, since the grid's
/// decimal value is written as it is.
fn written(value: f64, (_, exponent): (&str, i32)) -> String {
    if exponent == 0 {
        value.to_string()
    } else {
        format!("{value}e{exponent}")
    }
}

/// The value in the factor's unit of a parameter's text that [`written`] wrote.
fn read(text: &str, (_, exponent): (&str, i32)) -> Option<f64> {
    if exponent == 0 {
        return text.parse().ok();
    }
    let (mantissa, e) = text.split_once('e')?;
    (e.parse::<i32>().ok()? == exponent)
        .then(|| mantissa.parse().ok())
        .flatten()
}

/// A value in SI units in the factor's unit, to 12 significant digits (so 5e-5 m is 50 um).
fn in_unit(si: f64, (_, exponent): (&str, i32)) -> f64 {
    let v = si / 10f64.powi(exponent);
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let scale = 10f64.powi(11 - v.abs().log10().floor() as i32);
    (v * scale).round() / scale
}

impl Factor {
    /// The settings that give it `value` (in its unit).
    fn settings(&self, value: f64) -> Vec<Setting> {
        self.targets
            .iter()
            .map(|(c, v)| set(c, v, written(value, self.unit)))
            .collect()
    }

    /// The name of its run at `value`.
    fn run_name(&self, value: f64) -> String {
        format!("{} {value} {}", self.name, self.unit.0)
    }

    /// Its value in a run, if the run sets it.
    fn value_in(&self, run: &RunSpec) -> Option<f64> {
        let (c, v) = self.targets[0];
        let (_, _, x) = run.settings.iter().find(|(sc, sv, _)| sc == c && sv == v)?;
        read(x, self.unit)
    }

    /// Its sweep: (value in its unit, run) of its own runs and of the run at the defaults,
    /// ascending.
    pub fn points<'a>(&self, runs: impl Iterator<Item = &'a RunSpec>) -> Vec<(f64, String)> {
        let mut points: Vec<(f64, String)> = runs
            .filter(|r| r.group == self.name || r.name == DEFAULTS)
            .filter_map(|r| Some((self.value_in(r)?, r.name.clone())))
            .collect();
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        points
    }
}

/// The settings every run shares: the track, the dual stage, wind, deflection, the set-up.
fn common(facts: &mut dyn Facts) -> Result<(Vec<Setting>, f64), CampaignError> {
    let (track, speed) = TRACK;
    let mut s = base(track, speed, DUAL, true);
    s.push(set("Coarse", "deflection_enabled", true));
    s.extend(misalignments()[SETUP - 1].iter().cloned());
    Ok((s, full_track(facts, track, speed)?))
}

/// The campaign's runs: the defaults, then each factor's grid without its default.
pub fn runs(facts: &mut dyn Facts) -> Result<Vec<RunSpec>, CampaignError> {
    let (common, stop) = common(facts)?;
    let mut defaults = common.clone();
    let mut sweeps = Vec::new();
    for f in &FACTORS {
        let (c, v) = f.targets[0];
        let default = in_unit(facts.parameter(c, v)?, f.unit);
        defaults.extend(f.settings(default));
        for &value in f.grid.iter().filter(|&&x| x != default) {
            let mut s = common.clone();
            s.extend(f.settings(value));
            sweeps.push(spec(f.name, f.run_name(value), s, stop));
        }
    }
    let mut runs = vec![spec(DEFAULTS_GROUP, DEFAULTS.into(), defaults, stop)];
    runs.extend(sweeps);
    Ok(runs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_are_written_exactly_and_read_back() {
        let um = ("um", -6);
        assert_eq!(written(5.0, um), "5e-6");
        assert_eq!("5e-6".parse::<f64>().unwrap(), 5e-6);
        assert_eq!(read(&written(2000.0, um), um), Some(2000.0));
        assert_eq!(written(1048576.0, ("counts/rev", 0)), "1048576");
        assert_eq!(read("1048576", ("counts/rev", 0)), Some(1048576.0));
        assert_eq!(read("5e-3", um), None, "another unit's text");
        assert_eq!(in_unit(5e-5, um), 50.0);
        assert_eq!(in_unit(12000.0, ("kN m", 3)), 12.0);
        assert_eq!(in_unit(0.001, ("ms", -3)), 1.0);
    }
}
