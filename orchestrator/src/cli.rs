//! The command line, parsed raw by clap and then validated into a typed [`RunConfig`], so
//! malformed flags are reported (exit code 2) before anything is loaded.

use std::path::PathBuf;

use clap::{Parser, Subcommand, ValueEnum};
use cosim::execution::Source;
use cosim::master::{Algorithm, ParamSetting, VarRef};
use printer_lab::run::RunConfig;
use printer_lab::scenario::{self, ScenarioChoice};
use printer_lab::DEFAULT_SSP;

/// FMI 2.0 co-simulation master of the dual-stage 3D concrete printer.
#[derive(Debug, Parser)]
#[command(name = "orchestrator", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a system (by default the printer) and write results.csv and summary.md.
    Run(RunArgs),
    /// Run a named campaign of printer runs in parallel and write DIR/report.md and its PNG
    /// figures in DIR/figures/.
    Campaign(CampaignArgs),
    /// Show an FMU's variables, units and capabilities.
    Inspect {
        /// The .fmu file.
        fmu: PathBuf,
    },
}

/// The algorithm flag's values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AlgorithmArg {
    /// Each slave steps with the newest outputs of the slaves before it.
    GaussSeidel,
    /// All slaves step from the same inputs (libcosim's fixed-step algorithm).
    Jacobi,
}

/// `run`'s flags as typed.
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// System description: a .ssp archive or a SystemStructure.ssd file.
    #[arg(long, value_name = "FILE", conflicts_with = "fmu")]
    pub ssp: Option<PathBuf>,
    /// Run a single FMU on its own instead of a system (its inputs stay at their start values).
    #[arg(long, value_name = "FILE")]
    pub fmu: Option<PathBuf>,
    /// Output directory for results.csv and summary.md.
    #[arg(long, value_name = "DIR", default_value = "out/run")]
    pub out: PathBuf,
    /// Stop time (s) (default: the description's DefaultExperiment stopTime).
    #[arg(long, value_name = "SECONDS")]
    pub stop: Option<f64>,
    /// Communication step (s) (default: the description's, else 0.005).
    #[arg(long, value_name = "SECONDS")]
    pub step: Option<f64>,
    /// Master algorithm.
    #[arg(long, value_enum, default_value = "gauss-seidel")]
    pub algorithm: AlgorithmArg,
    /// Named parameter set for the printer system (spiral-wind, spiral-calm, benchmark, none),
    /// or an .ssv file of `COMP.VAR` parameters; default: spiral-wind for the default system,
    /// none for --ssp or --fmu.
    #[arg(long, value_name = "NAME|FILE")]
    pub scenario: Option<String>,
    /// Override a parameter or input start value, e.g. `--param Controller.speed=0.5`.
    #[arg(long = "param", value_name = "COMP.VAR=VALUE")]
    pub params: Vec<String>,
    /// Record only these outputs (comma-separated `comp.var`), in this order.
    #[arg(long, value_name = "COMP.VAR,...", value_delimiter = ',')]
    pub columns: Option<Vec<String>>,
    /// Turn on the FMUs' debug logging and echo every message.
    #[arg(long)]
    pub fmu_logging: bool,
}

/// `campaign`'s flags.
#[derive(Debug, clap::Args)]
pub struct CampaignArgs {
    /// The campaign: quick, thesis, sensors or pretension.
    pub name: String,
    /// Output directory for report.md and figures/.
    #[arg(long, value_name = "DIR", default_value = "report")]
    pub out: PathBuf,
    /// Runs at a time (default: one per core).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    pub jobs: Option<u32>,
    /// The printer system.
    #[arg(long, value_name = "FILE", default_value = DEFAULT_SSP)]
    pub ssp: PathBuf,
}

/// A flag whose value is malformed.
#[derive(Debug, thiserror::Error)]
#[error("{flag} {value}: {message}")]
pub struct UsageError {
    /// The flag.
    pub flag: &'static str,
    /// Its value as given.
    pub value: String,
    /// What is wrong.
    pub message: String,
}

/// Parses `Comp.var=value` into a setting.
pub fn parse_override(text: &str) -> Result<ParamSetting, UsageError> {
    let bad = |message: &str| UsageError {
        flag: "--param",
        value: text.to_string(),
        message: message.to_string(),
    };
    let (target, value) = text
        .split_once('=')
        .ok_or_else(|| bad("expected COMP.VAR=VALUE"))?;
    let (component, variable) = target
        .trim()
        .split_once('.')
        .ok_or_else(|| bad("expected COMP.VAR=VALUE (no '.' in the name)"))?;
    if component.is_empty() || variable.is_empty() {
        return Err(bad("empty component or variable name"));
    }
    Ok(ParamSetting {
        target: VarRef {
            component: component.to_string(),
            variable: variable.to_string(),
        },
        value: value.to_string(),
        declared: None,
        origin: "--param".into(),
    })
}

impl RunArgs {
    /// Validates the flags.
    pub fn validate(self) -> Result<RunConfig, UsageError> {
        let positive = |flag: &'static str, v: Option<f64>, allow_zero: bool| match v {
            Some(x) if !(x.is_finite() && (x > 0.0 || (allow_zero && x == 0.0))) => {
                Err(UsageError {
                    flag,
                    value: x.to_string(),
                    message: "must be a positive number of seconds".into(),
                })
            }
            _ => Ok(v),
        };
        let default_system = self.ssp.is_none() && self.fmu.is_none();
        let source = match (self.ssp, self.fmu) {
            (_, Some(fmu)) => Source::Fmu(fmu),
            (Some(ssp), None) => Source::Ssp(ssp),
            (None, None) => Source::Ssp(PathBuf::from(DEFAULT_SSP)),
        };
        let scenario = match self.scenario.as_deref() {
            Some(name) => Some(ScenarioChoice::parse(name).ok_or_else(|| UsageError {
                flag: "--scenario",
                value: name.to_string(),
                message: format!(
                    "unknown scenario; known: {}",
                    scenario::SCENARIOS.iter().map(|s| s.name).collect::<Vec<_>>().join(", ")
                ),
            })?),
            None if default_system => ScenarioChoice::parse(scenario::DEFAULT_SCENARIO),
            None => None,
        };
        let overrides = self
            .params
            .iter()
            .map(|p| parse_override(p))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(RunConfig {
            source,
            out: self.out,
            stop: positive("--stop", self.stop, true)?
                .or(scenario.as_ref().and_then(ScenarioChoice::stop_time)),
            step: positive("--step", self.step, false)?,
            algorithm: match self.algorithm {
                AlgorithmArg::GaussSeidel => Algorithm::GaussSeidel,
                AlgorithmArg::Jacobi => Algorithm::Jacobi,
            },
            scenario,
            overrides,
            columns: self.columns,
            fmu_logging: self.fmu_logging,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(extra: &[&str]) -> Result<RunConfig, String> {
        let cli = Cli::try_parse_from(["orchestrator", "run"].iter().chain(extra))
            .map_err(|e| e.to_string())?;
        let Command::Run(a) = cli.command else {
            unreachable!("parsed run")
        };
        a.validate().map_err(|e| e.to_string())
    }

    #[test]
    fn run_defaults_to_the_printer_system_and_gauss_seidel() {
        let c = args(&[]).unwrap();
        assert_eq!(c.source, Source::Ssp(PathBuf::from(DEFAULT_SSP)));
        assert_eq!(c.algorithm, Algorithm::GaussSeidel);
        assert_eq!(
            c.scenario,
            ScenarioChoice::parse(scenario::DEFAULT_SCENARIO)
        );
        assert!(c.overrides.is_empty());
        assert_eq!((c.stop, c.step), (None, None));
    }

    #[test]
    fn the_default_system_gets_the_default_scenario_and_the_overrides() {
        let c = args(&["--param", "Controller.speed=0.5"]).unwrap();
        let named = |s: &Option<ScenarioChoice>| match s {
            Some(ScenarioChoice::Named(s)) => Some(s.name),
            _ => None,
        };
        assert_eq!(named(&c.scenario), Some("spiral-wind"));
        let speeds: Vec<(&str, &str)> = c
            .overrides
            .iter()
            .map(|p| (p.value.as_str(), p.origin.as_str()))
            .collect();
        assert_eq!(speeds, [("0.5", "--param")]);
        assert_eq!(
            named(&args(&["--scenario", "none"]).unwrap().scenario),
            Some("none")
        );
        assert_eq!(args(&["--ssp", "s.ssd"]).unwrap().scenario, None);
        let mine = args(&["--ssp", "s.ssd", "--scenario", "runs/mine.ssv"]).unwrap();
        assert_eq!(
            (mine.scenario, mine.stop),
            (Some(ScenarioChoice::File("runs/mine.ssv".into())), None)
        );
        assert_eq!(
            args(&["--scenario", "benchmark"]).unwrap().stop,
            Some(390.0)
        );
        assert_eq!(
            args(&["--scenario", "benchmark", "--stop", "1"])
                .unwrap()
                .stop,
            Some(1.0)
        );
        let err = args(&["--scenario", "hurricane"]).unwrap_err();
        assert!(
            err.contains("--scenario hurricane: unknown scenario; known: spiral-wind"),
            "{err}"
        );
    }

    #[test]
    fn overrides_split_at_the_first_dot_and_equals() {
        let c = args(&[
            "--ssp",
            "s.ssd",
            "--param",
            "Controller.speed=0.5",
            "--param",
            "a.der(x).y=1=2",
        ])
        .unwrap();
        let t: Vec<(&str, &str, &str)> = c
            .overrides
            .iter()
            .map(|p| {
                (
                    p.target.component.as_str(),
                    p.target.variable.as_str(),
                    p.value.as_str(),
                )
            })
            .collect();
        assert_eq!(
            t,
            [("Controller", "speed", "0.5"), ("a", "der(x).y", "1=2")]
        );
    }

    #[test]
    fn malformed_flags_name_the_flag() {
        for (flags, want) in [
            (
                vec!["--param", "speed=0.5"],
                "--param speed=0.5: expected COMP.VAR=VALUE",
            ),
            (
                vec!["--param", "Controller.speed"],
                "--param Controller.speed: expected",
            ),
            (vec!["--step", "0"], "--step 0: must be a positive"),
            (vec!["--stop=-1"], "--stop -1: must be a positive"),
        ] {
            let err = args(&flags).unwrap_err();
            assert!(err.contains(want), "'{err}' lacks '{want}'");
        }
        assert!(args(&["--algorithm", "newton"]).is_err());
        assert!(args(&["--ssp", "a.ssp", "--fmu", "b.fmu"]).is_err());
    }
}
