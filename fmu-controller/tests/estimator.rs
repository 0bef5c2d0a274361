//! The Controller's estimator converges from a wrong initial state: the first frame it
//! samples shows the unit and the plate 5 mm off (a wrong pose), every later frame the truth,
//! a unit and a plate that follow the reference exactly, as a 1 kHz tracker with 5 ms latency
//! reports them. The Controller's `e_A` and `e_B` are then exactly its estimate's error.

mod common;

use common::{Fmu, STEP};
use fmi_export::Status;
use fmu_controller::nominal::Nominal;
use fmu_controller::trajectory::{TrackKind, Trajectory};
use fmu_controller::Controller;

/// The first frame's error (x, y) [m]: 5 mm.
const WRONG: [f64; 2] = [3e-3, -4e-3];

/// The trackers' latency [s].
const LATENCY: f64 = 0.005;

/// The frame shown at `t`: the poses on the reference at the sample's instant, plus `off`.
fn frame(track: &Trajectory, t: f64, off: [f64; 2]) -> Vec<(&'static str, f64)> {
    let n = Nominal::default();
    let stamp = (t - LATENCY).max(0.0);
    let p = track.sample(stamp).pos;
    vec![
        ("x_A_meas", p.x + off[0]),
        ("y_A_meas", p.y + off[1]),
        ("z_A_meas", n.z_a),
        ("x_B_meas", p.x + off[0]),
        ("y_B_meas", p.y + off[1]),
        ("z_B_meas", n.plate_height()),
        ("tracker_A_stamp", stamp),
        ("tracker_B_stamp", stamp),
        ("encoder_stamp", stamp),
        ("loadcell_stamp", stamp),
        ("frame_time", t),
    ]
}

/// The estimate's errors, unit's and plate's, at every output (before the first step and
/// after each) over `seconds`.
fn errors(seconds: f64) -> Vec<(f64, f64, f64)> {
    let track = Trajectory::new(TrackKind::Square, 0.5).expect("in range");
    let mut c = Fmu::<Controller>::new(None);
    assert_eq!(c.set_string("trajectory", "square"), Status::Ok);
    // The frames follow the track from t = 0: the reference must too.
    assert_eq!(
        c.set_reals(&[("speed", 0.5), ("start_delay", 0.0)]),
        Status::Ok
    );
    assert_eq!(c.initialize(), Status::Ok, "{}", c.log.text());
    assert_eq!(c.set_reals(&frame(&track, 0.0, WRONG)), Status::Ok);
    let mut out = vec![(0.0, c.get("e_A"), c.get("e_B"))];
    for k in 0..(seconds / STEP).round() as usize {
        let t = k as f64 * STEP;
        if k > 0 {
            assert_eq!(c.set_reals(&frame(&track, t, [0.0; 2])), Status::Ok);
        }
        assert!(
            c.inst.do_step(t, STEP) <= Status::Warning,
            "{}",
            c.log.text()
        );
        out.push((t + STEP, c.get("e_A"), c.get("e_B")));
    }
    out
}

/// When the error last exceeded `bound` [s].
fn settled(errors: &[(f64, f64, f64)], pick: impl Fn(&(f64, f64, f64)) -> f64, bound: f64) -> f64 {
    errors
        .iter()
        .rev()
        .find(|e| pick(e) > bound)
        .map_or(0.0, |e| e.0)
}

#[test]
fn the_estimate_converges_from_a_wrong_first_frame() {
    let e = errors(2.0);
    let wrong = WRONG[0].hypot(WRONG[1]);
    // It starts wrong: the commands for the start come from the wrong frame.
    assert!(
        (e[0].1 - wrong).abs() < 1e-9 && (e[0].2 - wrong).abs() < 1e-9,
        "{:?}",
        e[0]
    );
    let unit = settled(&e, |e| e.1, 0.01 * wrong);
    let plate = settled(&e, |e| e.2, 0.01 * wrong);
    let peak_unit = e.iter().map(|e| e.1).fold(0.0, f64::max);
    let peak_plate = e.iter().map(|e| e.2).fold(0.0, f64::max);
    let last = e.last().expect("a point");
    println!(
        "from {wrong:.1e} m off: within 1 % after {unit:.3} s (unit, peak {peak_unit:.2e} m), \
         {plate:.3} s (plate, peak {peak_plate:.2e} m); after 2 s {:.2e} m, {:.2e} m",
        last.1, last.2
    );
    // Within 1 % of the wrong start in 30 controller steps, never further off than it
    // started, and then to the last digit: the filters' bandwidths (60 rad/s for the unit,
    // 200 rad/s for the plate) set the pace.
    assert!(unit < 0.15, "{unit}");
    assert!(plate < 0.15, "{plate}");
    assert!(peak_unit <= wrong * (1.0 + 1e-9), "{peak_unit}");
    assert!(peak_plate <= wrong * (1.0 + 1e-9), "{peak_plate}");
    assert!(last.1 < 1e-12 && last.2 < 1e-12, "{last:?}");
}
