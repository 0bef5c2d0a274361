//! The 5 ms loop must not allocate: sampling the reference, and the controller's outputs and
//! step through its FMI instance with every term on (H-infinity included), in the printer
//! system. Counted with the `allocation-counter` crate, per thread, so the test harness's
//! other threads do not count.

mod common;

use std::cell::Cell;
use std::rc::Rc;

use common::{Around, Hardware, Hook, Printer, STEP};
use fmu_controller::trajectory::{TrackKind, Trajectory};

#[test]
fn sampling_a_whole_run_allocates_nothing() {
    let tracks: Vec<Trajectory> = TrackKind::ALL
        .into_iter()
        .map(|kind| Trajectory::new(kind, 0.5).expect("speed in range"))
        .collect();
    let mut checksum = 0.0;
    let mut samples = 0;
    let info = allocation_counter::measure(|| {
        for traj in &tracks {
            let steps = (traj.duration() / STEP) as usize + 10;
            for i in 0..steps {
                checksum += traj.sample(i as f64 * STEP).pos.x;
                samples += 1;
            }
        }
    });
    assert!(checksum.is_finite() && samples > 40_000);
    assert_eq!(
        info.count_total, 0,
        "{samples} samples allocated {} times",
        info.count_total
    );
    // The counter does see allocations: building a trajectory allocates its segments.
    let building = allocation_counter::measure(|| {
        let _ = Trajectory::new(TrackKind::Spiral, 0.1);
    });
    assert!(building.count_total > 0);
}

#[test]
fn the_controllers_outputs_and_steps_allocate_nothing() {
    // The printer system with every term on (the shipped H-infinity design included) and the
    // realistic instruments: each of the Controller's get, set and step calls is counted,
    // from its first step on (initialization may allocate; the plants' and instruments' calls
    // are not the Controller's).
    let counted = Rc::new(Cell::new((0_u64, 0_u64)));
    let steps = Rc::new(Cell::new(false));
    let (c, s) = (Rc::clone(&counted), Rc::clone(&steps));
    let run = Printer::new(Hardware::Realistic)
        .track("square", 0.5)
        .set("Controller.enable_hinf", true)
        .record(&["Controller.f_1", "Controller.tau_hinf_2"])
        .run_with(10.0, move |name, slave| {
            if name != "Controller" {
                return slave;
            }
            let (c, s) = (Rc::clone(&c), Rc::clone(&s));
            let hook: Hook = Box::new(move |call, f| {
                s.set(s.get() || call == "do_step");
                if !s.get() {
                    return f();
                }
                let info = allocation_counter::measure(f);
                let (calls, allocations) = c.get();
                c.set((calls + 1, allocations + info.count_total));
            });
            Box::new(Around { inner: slave, hook })
        });
    let (calls, allocations) = counted.get();
    assert!(calls >= 3 * 1999, "{calls} calls counted");
    assert_eq!(
        allocations, 0,
        "{calls} calls allocated {allocations} times"
    );
    // The loop ran with every term acting.
    assert!(run.max_nozzle() < 1e-3, "{}", run.max_nozzle());
    for name in ["Controller.f_1", "Controller.tau_hinf_2"] {
        assert!(run.channel(name).iter().any(|x| *x != 0.0), "{name}");
    }
}
