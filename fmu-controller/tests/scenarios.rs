//! The shipped scenarios as `orchestrator run --scenario NAME --stop 60` runs them, in-process:
//! the `ideal` one (the default run with the thesis's ideal instruments and drives) holds its
//! reference figures, a regression test of the whole chain.

mod common;

use common::{Hardware, Printer};

/// The default run's length [s].
const SECONDS: f64 = 60.0;

/// The `ideal` scenario's reference figures, 60 s: coarse and nozzle error max [m]. (Before
/// the instruments and the sampled controller, the same run gave 0.503 mm and 0.152 mm.)
const IDEAL: [f64; 2] = [0.307e-3, 0.189e-3];

/// How far a figure may stray from its reference: a few per cent.
const TOLERANCE: f64 = 0.03;

#[test]
fn the_ideal_scenario_reproduces_its_reference_figures() {
    // The scenario sets the instruments and drives itself: start from the realistic ones.
    let run = Printer::new(Hardware::Realistic)
        .scenario("ideal")
        .run(SECONDS);
    // The tests' ideal hardware is this scenario's: on the default scenario it runs the same.
    let twin = Printer::new(Hardware::Ideal)
        .scenario("spiral-wind")
        .run(SECONDS);
    for name in run.series.names() {
        assert_eq!(run.channel(name), twin.channel(name), "{name}");
    }
    let (coarse, nozzle) = (run.max_coarse(), run.max_nozzle());
    println!(
        "ideal, {SECONDS} s: coarse max {:.4} mm, nozzle max {:.4} mm",
        coarse * 1e3,
        nozzle * 1e3
    );
    for (what, got, reference) in [("coarse", coarse, IDEAL[0]), ("nozzle", nozzle, IDEAL[1])] {
        assert!(
            (got / reference - 1.0).abs() < TOLERANCE,
            "{what}: {got} m against {reference} m"
        );
    }
}
