//! Scenarios: named parameter sets of the printer system, each an SSP parameter-value file
//! `systems/scenarios/<name>.ssv` that any SSP tool reads (packaged into `printer.ssp` under
//! `resources/scenarios/`). They are embedded here so `orchestrator run` with no flags runs the
//! thesis's headline case whatever the working directory. A scenario applies after the SSP
//! file's own values and before `--param` overrides, so either can refine it; a scenario file
//! of one's own works the same way.
//!
//! The stop times live in this table, not in the files: a parameter set holds values of
//! variables only, and the benchmark's 390 s is a step count (78 000 steps of 5 ms) rather than
//! the end of its track, so it cannot be derived from the Controller's `track_duration`.
//!
//! Component names are those of the shipped printer system (`Coarse`, `Fine`, `Sensors`, `Controller`);
//! selecting a scenario for a system without them is reported as an unknown component.

use std::path::{Path, PathBuf};

use cosim::master::ParamSetting;
use cosim::ssp::{self, SspError};

/// A named parameter set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scenario {
    /// The name given to `--scenario`, and the file's stem.
    pub name: &'static str,
    /// The `.ssv` file's text.
    text: &'static str,
    /// Stop time (s) when the scenario needs a different one from the system description's
    /// (the same spiral takes three times as long at a third of the speed).
    pub stop_time: Option<f64>,
}

macro_rules! scenario {
    ($name:literal, $stop:expr) => {
        Scenario {
            name: $name,
            text: include_str!(concat!("../../systems/scenarios/", $name, ".ssv")),
            stop_time: $stop,
        }
    };
}

/// The scenarios `--scenario` accepts by name.
pub const SCENARIOS: &[Scenario] = &[
    scenario!("spiral-wind", None),
    scenario!("spiral-calm", None),
    scenario!("ideal", None),
    scenario!("benchmark", Some(390.0)),
    scenario!("none", None),
];

/// The scenario of a plain `orchestrator run`.
pub const DEFAULT_SCENARIO: &str = "spiral-wind";

/// Looks a scenario up by name.
pub fn find(name: &str) -> Option<&'static Scenario> {
    SCENARIOS.iter().find(|s| s.name == name)
}

impl Scenario {
    /// The scenario's values, attributed to `--scenario NAME` in errors.
    pub fn settings(&self) -> Result<Vec<ParamSetting>, SspError> {
        let file = format!("systems/scenarios/{}.ssv", self.name);
        let mut settings = ssp::parse_system_parameters(self.text, Path::new(&file))?;
        for s in &mut settings {
            s.origin = format!("--scenario {}", self.name);
        }
        Ok(settings)
    }
}

/// What `--scenario` names: a scenario of [`SCENARIOS`], or a parameter-value file.
#[derive(Debug, Clone, PartialEq)]
pub enum ScenarioChoice {
    /// A shipped scenario.
    Named(&'static Scenario),
    /// An `.ssv` file of parameters named `Component.variable`.
    File(PathBuf),
}

impl ScenarioChoice {
    /// A known name, else a path (ending in `.ssv` or with a directory); `None` for an unknown
    /// name.
    pub fn parse(arg: &str) -> Option<Self> {
        if let Some(s) = find(arg) {
            return Some(ScenarioChoice::Named(s));
        }
        let path = Path::new(arg);
        let is_file = path.extension().is_some_and(|e| e == "ssv") || arg.contains('/');
        is_file.then(|| ScenarioChoice::File(path.to_path_buf()))
    }

    /// The values it sets, in order.
    pub fn settings(&self) -> Result<Vec<ParamSetting>, SspError> {
        match self {
            ScenarioChoice::Named(s) => s.settings(),
            ScenarioChoice::File(path) => ssp::load_system_parameters(path),
        }
    }

    /// The stop time it asks for, if any (a file asks for none).
    pub fn stop_time(&self) -> Option<f64> {
        match self {
            ScenarioChoice::Named(s) => s.stop_time,
            ScenarioChoice::File(_) => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cosim::master::VarType;

    #[test]
    fn the_default_scenario_is_the_spiral_at_0_3_m_s_with_wind_and_every_controller() {
        let s = find(DEFAULT_SCENARIO).unwrap().settings().unwrap();
        let get = |v: &str| {
            s.iter()
                .find(|p| p.target.variable == v)
                .map(|p| (p.target.component.as_str(), p.value.as_str()))
        };
        assert_eq!(get("trajectory"), Some(("Controller", "spiral")));
        assert_eq!(get("speed"), Some(("Controller", "0.3")));
        assert_eq!(get("wind_mode"), Some(("Coarse", "model")));
        for flag in ["enable_hinf", "enable_ff", "enable_pi", "enable_fine"] {
            assert_eq!(get(flag), Some(("Controller", "true")), "{flag}");
        }
        assert_eq!(s.len(), 7);
        assert!(s.iter().all(|p| p.origin == "--scenario spiral-wind"));
        let types: Vec<Option<VarType>> = s.iter().map(|p| p.declared).collect();
        assert_eq!(
            types[..3],
            [
                Some(VarType::String),
                Some(VarType::Real),
                Some(VarType::String)
            ]
        );
        assert_eq!(
            find(DEFAULT_SCENARIO).unwrap().stop_time,
            None,
            "the SSP's stop time"
        );
        // The benchmark: 390 s of spiral at 0.1 m/s, 78 000 steps of 5 ms.
        let bench = find("benchmark").unwrap();
        assert_eq!(bench.stop_time, Some(390.0));
        let speed = bench.settings().unwrap();
        assert!(speed
            .iter()
            .any(|p| p.target.variable == "speed" && p.value == "0.1"));
        let calm = find("spiral-calm").unwrap().settings().unwrap();
        assert!(calm
            .iter()
            .any(|p| p.target.variable == "wind_mode" && p.value == "off"));
    }

    #[test]
    fn names_are_unique_every_file_parses_and_none_is_empty() {
        for (i, a) in SCENARIOS.iter().enumerate() {
            assert!(
                SCENARIOS[i + 1..].iter().all(|b| b.name != a.name),
                "{} twice",
                a.name
            );
            assert!(
                a.text.contains(&format!("name=\"{}\"", a.name)),
                "{}",
                a.name
            );
            a.settings().unwrap();
        }
        assert!(find("none").unwrap().settings().unwrap().is_empty());
        assert!(find("hurricane").is_none());
    }

    #[test]
    fn a_name_is_a_scenario_and_a_path_a_file() {
        assert_eq!(
            ScenarioChoice::parse("benchmark"),
            Some(ScenarioChoice::Named(find("benchmark").unwrap()))
        );
        assert_eq!(ScenarioChoice::parse("hurricane"), None);
        for path in ["mine.ssv", "runs/mine", "./x.ssv"] {
            assert_eq!(
                ScenarioChoice::parse(path),
                Some(ScenarioChoice::File(PathBuf::from(path)))
            );
        }
        let missing = ScenarioChoice::parse("missing.ssv").unwrap();
        assert_eq!(missing.stop_time(), None);
        let err = missing.settings().unwrap_err().to_string();
        assert!(err.starts_with("missing.ssv: cannot read"), "{err}");
    }
}
