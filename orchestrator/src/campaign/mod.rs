//! Campaigns: named lists of printer runs (SPEC section 6, issue 9) executed in parallel, each
//! reduced to its summary metrics, and written up as one Markdown report with PNG figures like
//! the thesis's. No CSV is kept (a full CSV of a long run is 136 MB, and a campaign has dozens):
//! only the runs a figure draws keep a decimated trace of the outputs it draws.
//!
//! [`catalog`] defines the campaigns' runs and [`gallery`] their figures ([`figure`]);
//! [`execute`] runs them, recording [`trace`]s; [`report`] writes `report.md` and the figures.

pub mod catalog;
pub mod execute;
pub mod figure;
pub mod gallery;
pub mod report;
pub mod trace;

#[cfg(test)]
mod tests;

pub use catalog::{find, Campaign, RunSpec, CAMPAIGNS};
pub use execute::{run_campaign, Metrics, RunFailure, RunResult};
pub use figure::Figure;
pub use gallery::Gallery;
pub use report::{write_report, FIGURES, REPORT};
pub use trace::Trace;

use std::path::PathBuf;

/// Why a campaign could not be set up or written (a run that fails is not one of these: it is
/// recorded in its [`RunResult`] and the others go on).
#[derive(Debug, thiserror::Error)]
pub enum CampaignError {
    /// A track cannot be driven at a speed, so its stop time is unknown.
    #[error("campaign run {run}: {cause}")]
    Track {
        /// The run.
        run: String,
        /// The controller's reason.
        cause: fmu_controller::trajectory::TrajectoryError,
    },
    /// The worker pool cannot be started.
    #[error("starting {jobs} worker threads: {cause}")]
    Pool {
        /// Threads asked for.
        jobs: usize,
        /// Rayon's reason.
        cause: rayon::ThreadPoolBuildError,
    },
    /// The report or its figures directory cannot be written.
    #[error("{path}: {cause}")]
    Output {
        /// The path.
        path: PathBuf,
        /// The I/O error.
        cause: std::io::Error,
    },
}
