//! The printer's observers on the engine's [`cosim::observe::Observer`] trait: the run summary
//! with its accuracy figures ([`Summary`]), the PNG plots of a run ([`Plots`]), and the chart
//! drawing both the plots and the campaigns' figures use ([`chart`]).

mod axes;
pub mod chart;
mod plots;
mod scale;
mod summary;

pub use plots::{Plots, PLOT_FILES};
pub(crate) use summary::find;
pub use summary::{ErrorStats, Summary, SummaryReport};

#[cfg(test)]
mod tests;
