//! Which figures each campaign draws: the thesis campaign mirrors Fig. 6-1 to 6-17 and 8-2 to
//! 8-5 run for run ([`thesis`]); the quick campaign draws the same kinds of figure from its few
//! runs ([`quick`]), so the test command exercises the drawing; the sweeps draw their runs'
//! metrics ([`sensors`], [`pretension`]). [`panels`] builds the panels the first two use.

mod panels;
mod quick;
mod sweeps;
mod thesis;

pub use quick::quick;
pub use sweeps::{pretension, sensors};
pub use thesis::{thesis, THESIS_NOT_DRAWN};

use super::catalog::Findings;
use super::Figure;

/// A campaign's figures, and the thesis figures it deliberately does not draw (with why).
#[derive(Debug, Clone)]
pub struct Gallery {
    /// Drawn into `figures/` and embedded in the report.
    pub figures: Vec<Figure>,
    /// (thesis figure, why not), listed in the report.
    pub not_drawn: &'static [(&'static str, &'static str)],
    /// The report's section of the campaign's findings.
    pub findings: Findings,
}
