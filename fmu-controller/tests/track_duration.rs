//! The calculated parameter `track_duration`: the duration of the reference track at the set
//! speed, as the trajectory module computes it, readable after initialization.

mod common;

use common::Fmu;
use fmi_export::Status;
use fmu_controller::trajectory::{TrackKind, Trajectory};
use fmu_controller::Controller;

#[test]
fn track_duration_is_the_trajectory_s_after_initialization() {
    for kind in TrackKind::ALL {
        for speed in [0.1, 0.3, 0.5] {
            let mut c = Fmu::<Controller>::new(None);
            assert_eq!(c.inst.setup_experiment(0.0), Status::Ok);
            let track = c.vr("trajectory");
            assert_eq!(c.inst.set_string(&[track], &[kind.name()]), Status::Ok);
            assert_eq!(c.set(&[("speed", speed)]), Status::Ok);
            assert_eq!(c.inst.enter_initialization_mode(), Status::Ok);
            let expected = Trajectory::new(kind, speed).unwrap().duration();
            assert_eq!(c.get("track_duration"), expected, "{kind} at {speed} m/s");
            assert_eq!(c.inst.exit_initialization_mode(), Status::Ok);
            assert_eq!(c.get("track_duration"), expected);
        }
    }
}
