//! Campaigns: named lists of printer runs (SPEC section 6) executed in parallel, each reduced
//! to its summary metrics, and written up as one Markdown report with PNG figures like the
//! thesis's. No CSV is kept (a campaign has dozens of runs of minutes each): only the runs a
//! figure draws keep a decimated trace of the outputs it draws.
//!
//! [`catalog`] defines the campaigns' runs (with [`variant`] and [`setups`]; the sweeps'
//! in [`budget`] and [`pretension`]) and [`gallery`] their figures ([`figure`]), from what
//! [`facts`] reads of the printer system; [`execute`] runs them, recording [`trace`]s;
//! [`report`] writes `report.md` with each campaign's findings ([`said`] for the thesis's
//! experiments) and the figures.

pub mod budget;
pub mod catalog;
pub mod execute;
pub mod facts;
pub mod figure;
pub mod gallery;
pub mod pretension;
pub mod report;
pub mod said;
pub mod setups;
pub mod trace;
pub mod variant;

#[cfg(test)]
mod tests;

pub use catalog::{find, Campaign, RunSpec, CAMPAIGNS};
pub use execute::{run_campaign, Limited, Metrics, RunFailure, RunResult};
pub use facts::{Facts, Probe};
pub use figure::Figure;
pub use gallery::Gallery;
pub use report::{write_report, FIGURES, REPORT};
pub use trace::Trace;

use std::path::PathBuf;

use cosim::execution::ExecutionError;
use cosim::master::{ConfigError, RunError};

/// Why a campaign could not be set up or written (a run that fails is not one of these: it is
/// recorded in its [`RunResult`] and the others go on).
#[derive(Debug, thiserror::Error)]
pub enum CampaignError {
    /// The printer system cannot be loaded to read what the plan needs.
    #[error(transparent)]
    System(#[from] ExecutionError),
    /// The printer system lacks a variable the plan reads (an FMU of an older version).
    #[error("{file}: {cause}")]
    Unreadable {
        /// The system description.
        file: PathBuf,
        /// The variable and what is wrong with it.
        cause: Box<ConfigError>,
    },
    /// The printer system does not initialize with the settings the plan reads it with.
    #[error("{file}: reading the plan's figures: {cause}")]
    Probe {
        /// The system description.
        file: PathBuf,
        /// The failed call.
        cause: Box<RunError>,
    },
    /// The worker pool cannot be started.
    #[error("starting {jobs} worker threads: {cause}")]
    Pool {
        /// Threads asked for.
        jobs: usize,
        /// Rayon's reason.
        cause: rayon::ThreadPoolBuildError,
    },
    /// A scenario the plan builds on is not shipped.
    #[error("no scenario {0}")]
    NoScenario(String),
    /// A shipped scenario the plan builds on does not parse.
    #[error(transparent)]
    Scenario(#[from] cosim::ssp::SspError),
    /// The report or its figures directory cannot be written.
    #[error("{path}: {cause}")]
    Output {
        /// The path.
        path: PathBuf,
        /// The I/O error.
        cause: std::io::Error,
    },
}

impl CampaignError {
    /// The process exit code: 2 for a system that cannot be used, 1 otherwise.
    pub fn exit_code(&self) -> u8 {
        match self {
            CampaignError::System(_) | CampaignError::Unreadable { .. } => 2,
            _ => 1,
        }
    }
}
