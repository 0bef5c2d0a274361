//! Wall time of one 5 ms communication step of the fine stage (target under 10 us), with the
//! plate held near its nominal pose by the inverse-statics leg forces.
//!
//! Run: `cargo bench -p fmu-fine --bench step`.

use criterion::{criterion_group, criterion_main, Criterion};
use fmi_export::{Instance, MemorySink};
use fmu_fine::params::Params;
use fmu_fine::FineStage;
use printer_physics::platform::{base_points, nominal_plate_pose, BasePose};
use printer_physics::platform_dynamics::holding_forces;

fn instance(max_substep: f64) -> Instance<FineStage> {
    let sink = Box::new(MemorySink::default());
    let mut fmu = Instance::<FineStage>::new("bench", None, sink, false).unwrap();
    let vr = |fmu: &Instance<FineStage>, name: &str| fmu.table().by_name(name).unwrap().0;
    fmu.enter_initialization_mode();
    let substep = vr(&fmu, "max_substep");
    fmu.set_real(&[substep], &[max_substep]);
    fmu.exit_initialization_mode();
    let params = Params::default();
    let geometry = params.geometry;
    let plant = params.plant();
    let pose = BasePose::default();
    let a = base_points(&geometry, &pose);
    let f = holding_forces(&plant, &a, &nominal_plate_pose(&geometry, &pose)).unwrap();
    for i in 0..6 {
        let r = vr(&fmu, &format!("f_{}", i + 1));
        fmu.set_real(&[r], &[f[i]]);
    }
    fmu
}

fn step(c: &mut Criterion) {
    for (label, max_substep) in [
        ("default max_substep 2.5 ms", Params::default().max_substep),
        ("max_substep 5 ms", 0.005),
    ] {
        let mut fmu = instance(max_substep);
        let mut t = 0.0;
        c.bench_function(&format!("fine stage doStep 5 ms, {label}"), |b| {
            b.iter(|| {
                fmu.do_step(t, 0.005);
                t += 0.005;
            })
        });
    }
}

criterion_group!(benches, step);
criterion_main!(benches);
