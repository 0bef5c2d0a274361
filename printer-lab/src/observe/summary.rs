//! The run summary: the printer's accuracy figures (SPEC section 7 names), plus wall time and
//! real-time factor for any system. Accumulated on the fly, so a 78 000-step run keeps no
//! history for it.
//!
//! The errors are the true ones: the plants' positions (`x_A`, `y_A`, `x_B`, `y_B`) against
//! the controller's reference (`x_ref`, `y_ref`) at the same communication point. The
//! controller's own `e_A` and `e_B` are what it estimates from its instruments, so they are
//! used only in a system without the plants' positions.
//!
//! The nozzle error that counts for a print is the one while the Controller's `printing` (the
//! extruder's command) is on; the whole run's includes the wait at the track's start.

use std::fmt::Write as _;
use std::time::{Duration, Instant};

use cosim::master::{Ports, RunError};
use cosim::observe::Observer;

/// Running max / sum of squares / counts within tolerances of one error signal [m].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ErrorStats {
    /// Largest value seen [m].
    pub max: f64,
    /// Root mean square over the communication points [m].
    pub rms: f64,
    /// Share of communication points with the error at most 1 mm.
    pub within_1mm: f64,
    /// Share of communication points with the error at most 5 mm.
    pub within_5mm: f64,
}

#[derive(Debug, Default, Clone, Copy)]
struct Accumulator {
    max: f64,
    sum_sq: f64,
    within_1mm: u64,
    within_5mm: u64,
    n: u64,
}

impl Accumulator {
    fn add(&mut self, e: f64) {
        let e = e.abs();
        self.max = self.max.max(e);
        self.sum_sq += e * e;
        self.within_1mm += u64::from(e <= 1e-3);
        self.within_5mm += u64::from(e <= 5e-3);
        self.n += 1;
    }

    fn stats(&self) -> ErrorStats {
        let n = self.n.max(1) as f64;
        ErrorStats {
            max: self.max,
            rms: (self.sum_sq / n).sqrt(),
            within_1mm: self.within_1mm as f64 / n,
            within_5mm: self.within_5mm as f64 / n,
        }
    }
}

/// What the summary reports.
#[derive(Debug, Clone, PartialEq)]
pub struct SummaryReport {
    /// Coarse (cable robot) error `e_A`, if some component outputs it.
    pub coarse_error: Option<ErrorStats>,
    /// Nozzle error `e_B`, if some component outputs it.
    pub nozzle_error: Option<ErrorStats>,
    /// Nozzle error while `printing` is on, if some component outputs both.
    pub nozzle_printing: Option<ErrorStats>,
    /// Largest `tension_1`..`tension_4` seen (N), if present.
    pub peak_tension: Option<f64>,
    /// Rising edges of the Boolean `slack`, if present.
    pub slack_events: Option<u64>,
    /// Simulated time (s).
    pub simulated: f64,
    /// Communication points recorded.
    pub points: u64,
    /// Wall-clock time from start to finish.
    pub wall: Duration,
    /// Why the run stopped early, if it did.
    pub failure: Option<String>,
}

impl SummaryReport {
    /// Simulated seconds per wall-clock second.
    pub fn real_time_factor(&self) -> f64 {
        self.simulated / self.wall.as_secs_f64().max(1e-12)
    }

    /// The summary as a Markdown document.
    pub fn to_markdown(&self) -> String {
        let mut s = String::from("# Run summary\n\n");
        match &self.failure {
            Some(f) => {
                let _ = writeln!(
                    s,
                    "**Run FAILED**: {f}. The results cover the run up to that point.\n"
                );
            }
            None => s.push_str("Run completed.\n\n"),
        }
        s.push_str("| quantity | value |\n|---|---|\n");
        for (label, stats) in [
            ("coarse error e_A", &self.coarse_error),
            ("nozzle error e_B", &self.nozzle_error),
            ("nozzle error e_B while printing", &self.nozzle_printing),
        ] {
            if let Some(e) = stats {
                let _ = writeln!(s, "| {label}: max | {:.3} mm |", e.max * 1e3);
                let _ = writeln!(s, "| {label}: RMS | {:.3} mm |", e.rms * 1e3);
                let _ = writeln!(
                    s,
                    "| {label}: time within 1 mm | {:.1} % |",
                    e.within_1mm * 100.0
                );
                let _ = writeln!(
                    s,
                    "| {label}: time within 5 mm | {:.1} % |",
                    e.within_5mm * 100.0
                );
            }
        }
        if let Some(t) = self.peak_tension {
            let _ = writeln!(s, "| peak cable tension | {t:.1} N |");
        }
        if let Some(n) = self.slack_events {
            let _ = writeln!(s, "| slack events | {n} |");
        }
        let _ = writeln!(s, "| simulated time | {:.3} s |", self.simulated);
        let _ = writeln!(s, "| communication points | {} |", self.points);
        let _ = writeln!(s, "| wall time | {:.3} s |", self.wall.as_secs_f64());
        let _ = writeln!(s, "| real-time factor | {:.1} |", self.real_time_factor());
        s
    }
}

/// Where one error signal comes from: a point against the reference, or an output itself.
#[derive(Debug, Clone, Copy)]
enum Source {
    Distance {
        point: [(usize, usize); 2],
        reference: [(usize, usize); 2],
    },
    Output((usize, usize)),
}

impl Source {
    fn find(outputs: &[Ports], point: [&str; 2], fallback: &str) -> Option<Self> {
        let real = |name: &str| find(outputs, |p| &p.real_names, name);
        let pair = |[x, y]: [&str; 2]| Some([real(x)?, real(y)?]);
        match (pair(point), pair(["x_ref", "y_ref"])) {
            (Some(point), Some(reference)) => Some(Source::Distance { point, reference }),
            _ => real(fallback).map(Source::Output),
        }
    }

    fn value(&self, outputs: &[Ports]) -> f64 {
        let get = |(s, i): (usize, usize)| outputs[s].real[i];
        match *self {
            Source::Distance { point, reference } => {
                (get(point[0]) - get(reference[0])).hypot(get(point[1]) - get(reference[1]))
            }
            Source::Output(at) => get(at),
        }
    }
}

/// The observer that builds a [`SummaryReport`].
#[derive(Debug, Default)]
pub struct Summary {
    e_a: Option<Source>,
    e_b: Option<Source>,
    tensions: Vec<(usize, usize)>,
    slack: Option<(usize, usize)>,
    printing: Option<(usize, usize)>,
    acc_a: Accumulator,
    acc_b: Accumulator,
    acc_printing: Accumulator,
    peak_tension: f64,
    slack_events: u64,
    was_slack: bool,
    first_time: Option<f64>,
    last_time: f64,
    points: u64,
    began: Option<Instant>,
    wall: Duration,
    failure: Option<String>,
}

impl Summary {
    /// A summary observer; the signals are found by name at start.
    pub fn new() -> Self {
        Self::default()
    }

    /// The report, complete once the run has finished.
    pub fn report(&self) -> SummaryReport {
        SummaryReport {
            coarse_error: self.e_a.map(|_| self.acc_a.stats()),
            nozzle_error: self.e_b.map(|_| self.acc_b.stats()),
            nozzle_printing: self
                .e_b
                .and(self.printing)
                .map(|_| self.acc_printing.stats()),
            peak_tension: (!self.tensions.is_empty()).then_some(self.peak_tension),
            slack_events: self.slack.map(|_| self.slack_events),
            simulated: self.last_time - self.first_time.unwrap_or(self.last_time),
            points: self.points,
            wall: self.wall,
            failure: self.failure.clone(),
        }
    }
}

/// The output `name` among the names `pick` gives of each component: (component, index).
pub(crate) fn find(
    outputs: &[Ports],
    pick: impl Fn(&Ports) -> &Vec<String>,
    name: &str,
) -> Option<(usize, usize)> {
    outputs
        .iter()
        .enumerate()
        .find_map(|(s, p)| pick(p).iter().position(|n| n == name).map(|i| (s, i)))
}

impl Observer for Summary {
    fn start(&mut self, _names: &[String], outputs: &[Ports]) -> std::io::Result<()> {
        self.began = Some(Instant::now());
        self.e_a = Source::find(outputs, ["x_A", "y_A"], "e_A");
        self.e_b = Source::find(outputs, ["x_B", "y_B"], "e_B");
        self.tensions = (1..=4)
            .filter_map(|k| find(outputs, |p| &p.real_names, &format!("tension_{k}")))
            .collect();
        self.slack = find(outputs, |p| &p.bool_names, "slack");
        self.printing = find(outputs, |p| &p.bool_names, "printing");
        Ok(())
    }

    fn record(&mut self, time: f64, outputs: &[Ports]) -> std::io::Result<()> {
        self.first_time.get_or_insert(time);
        self.last_time = time;
        self.points += 1;
        if let Some(e) = &self.e_a {
            self.acc_a.add(e.value(outputs));
        }
        if let Some(e) = &self.e_b {
            let value = e.value(outputs);
            self.acc_b.add(value);
            if self.printing.is_some_and(|(s, i)| outputs[s].bool[i] != 0) {
                self.acc_printing.add(value);
            }
        }
        for &(s, i) in &self.tensions {
            self.peak_tension = self.peak_tension.max(outputs[s].real[i]);
        }
        if let Some((s, i)) = self.slack {
            let slack = outputs[s].bool[i] != 0;
            self.slack_events += u64::from(slack && !self.was_slack);
            self.was_slack = slack;
        }
        Ok(())
    }

    fn finish(&mut self, error: Option<&RunError>) -> std::io::Result<()> {
        self.wall = self.began.map(|b| b.elapsed()).unwrap_or_default();
        self.failure = error.map(|e| e.to_string());
        Ok(())
    }
}
