//! The master's cost per communication step: `cargo bench -p cosim --bench master`.
//!
//! 1. Three trivial mock slaves in a chain: what the master itself costs per 5 ms step.
//! 2. Three fixture oscillator FMUs in a chain through the FMI API; the same three models as
//!    in-process fmi-export instances through the same master (no dlopen, no C ABI); and their
//!    Rust step function called directly: master, FFI and export-layer shares of the cost.
//! 3. The same FMU run recording every output to CSV.
//!
//! 78 000 steps of 5 ms each (390 s), best of five.

#[path = "../tests/common/mod.rs"]
mod common;
mod in_process;

use std::hint::black_box;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

use cosim::fmu::Fmu;
use cosim::master::mock::MockSlave;
use cosim::master::{
    Algorithm, Component, Connection, Experiment, ParamSetting, Simulation, VarRef,
};
use cosim::observe::{CsvWriter, Observer};

const STEPS: u64 = 78_000;
const H: f64 = 0.005;

fn chain() -> Vec<Connection> {
    vec![
        Connection {
            from: VarRef::new("a", "x"),
            to: VarRef::new("b", "F"),
        },
        Connection {
            from: VarRef::new("b", "x"),
            to: VarRef::new("c", "F"),
        },
    ]
}

fn experiment() -> Experiment {
    Experiment {
        start: 0.0,
        stop: STEPS as f64 * H,
        step: H,
        algorithm: Algorithm::GaussSeidel,
    }
}

fn best_of_five(mut run: impl FnMut() -> Duration) -> Duration {
    (0..5).map(|_| run()).min().unwrap_or_default()
}

fn per_step(d: Duration) -> f64 {
    d.as_secs_f64() / STEPS as f64 * 1e6
}

fn run_sim(
    components: Vec<Component>,
    params: &[ParamSetting],
    observers: &mut [&mut dyn Observer],
) -> Duration {
    let mut sim =
        Simulation::new(components, &chain(), params, experiment()).expect("valid system");
    let began = Instant::now();
    sim.run(observers, &AtomicBool::new(false))
        .expect("run completes");
    began.elapsed()
}

fn mocks() -> Vec<Component> {
    ["a", "b", "c"]
        .iter()
        .map(|&n| {
            let s = MockSlave::new(n)
                .input("F")
                .output("x", Some(&[]))
                .on_step(|_, h, v| v[1] += h * (v[0] - v[1]));
            Component {
                name: n.into(),
                slave: Box::new(s),
            }
        })
        .collect()
}

fn fmus(fmu: &std::rc::Rc<Fmu>) -> Vec<Component> {
    ["a", "b", "c"]
        .iter()
        .map(|&n| Component {
            name: n.into(),
            slave: Box::new(fmu.instantiate(n, false).expect("instantiates")),
        })
        .collect()
}

fn in_process() -> Vec<Component> {
    ["a", "b", "c"]
        .iter()
        .map(|&n| Component {
            name: n.into(),
            slave: Box::new(in_process::InProcess::<fixture_model::Oscillator>::new(n)),
        })
        .collect()
}

fn direct() -> Duration {
    let (m, c, k) = (common::M, common::C, common::K);
    let began = Instant::now();
    let mut states = [[0.1, 0.0], [0.0, 0.0], [0.0, 0.0]];
    for _ in 0..STEPS {
        // Gauss-Seidel along the chain, as the master does: each model sees its source's new x.
        // black_box keeps the compiler from hoisting the step's exp and sin_cos out of the
        // loop, which no FMU call could do either.
        let step = |f: f64, s: [f64; 2]| {
            fixture_model::exact_step(black_box(m), black_box(c), black_box(k), f, s, black_box(H))
        };
        states[0] = step(0.0, states[0]);
        states[1] = step(states[0][0], states[1]);
        states[2] = step(states[1][0], states[2]);
        black_box(&states);
    }
    began.elapsed()
}

fn main() {
    let mock = best_of_five(|| run_sim(mocks(), &[], &mut []));
    println!(
        "master alone, 3 mock slaves:      {:.3} us/step",
        per_step(mock)
    );

    let fmu = Fmu::load(&common::fixture_fmu()).expect("fixture FMU loads");
    let x0 = [ParamSetting::untyped(
        VarRef::new("a", "x0"),
        "0.1",
        "bench",
    )];
    let through_fmi = best_of_five(|| run_sim(fmus(&fmu), &x0, &mut []));
    let in_proc = best_of_five(|| run_sim(in_process(), &x0, &mut []));
    let native = best_of_five(direct);
    println!(
        "3 fixture FMUs through FMI:       {:.3} us/step (real-time factor {:.0}x)",
        per_step(through_fmi),
        STEPS as f64 * H / through_fmi.as_secs_f64()
    );
    println!(
        "same models in-process, master:   {:.3} us/step",
        per_step(in_proc)
    );
    println!(
        "same models' step called directly: {:.3} us/step",
        per_step(native)
    );
    println!(
        "  dlopen + C ABI:                 {:+.3} us/step",
        per_step(through_fmi) - per_step(in_proc)
    );
    println!(
        "  export layer + master:          {:+.3} us/step",
        per_step(in_proc) - per_step(native)
    );
    let dir = tempfile::tempdir().expect("temp dir");
    let csv_run = best_of_five(|| {
        let mut csv = CsvWriter::create(&dir.path().join("r.csv"), None).expect("creates CSV");
        run_sim(fmus(&fmu), &x0, &mut [&mut csv])
    });
    println!(
        "3 FMUs + CSV of all 9 outputs:    {:.3} us/step",
        per_step(csv_run)
    );
}
