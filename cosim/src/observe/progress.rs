//! A progress bar on stderr (indicatif) for runs that take more than a second. It stays hidden
//! when stderr is not a terminal, and it is only touched every 256 points, so it costs the
//! stepping loop a counter increment.

use std::io::IsTerminal;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::Observer;
use crate::master::{Ports, RunError};

/// How long a run must have lasted before the bar appears.
const DELAY: Duration = Duration::from_secs(1);

/// The progress observer.
#[derive(Debug)]
pub struct Progress {
    bar: ProgressBar,
    began: Instant,
    points: u64,
    shown: bool,
    enabled: bool,
}

impl Progress {
    /// A bar for `points` communication points (steps + 1).
    pub fn new(points: u64) -> Self {
        let bar = ProgressBar::with_draw_target(Some(points), ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template(
            "{bar:40} {pos}/{len} points, {elapsed} elapsed, {eta} left",
        ) {
            bar.set_style(style);
        }
        Progress {
            bar,
            began: Instant::now(),
            points: 0,
            shown: false,
            enabled: std::io::stderr().is_terminal(),
        }
    }
}

impl Observer for Progress {
    fn start(&mut self, _names: &[String], _outputs: &[Ports]) -> std::io::Result<()> {
        self.began = Instant::now();
        Ok(())
    }

    fn record(&mut self, _time: f64, _outputs: &[Ports]) -> std::io::Result<()> {
        self.points += 1;
        if self.enabled && self.points % 256 == 0 {
            if !self.shown && self.began.elapsed() >= DELAY {
                self.bar.set_draw_target(ProgressDrawTarget::stderr());
                self.shown = true;
            }
            self.bar.set_position(self.points);
        }
        Ok(())
    }

    fn finish(&mut self, _error: Option<&RunError>) -> std::io::Result<()> {
        self.bar.finish_and_clear();
        Ok(())
    }
}
