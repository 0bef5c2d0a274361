//! Both stages in the loop: the nozzle error with the fine stage's PI (7-2) plus its
//! derivative term, with and without the fine feed-forward, nominal plants, no wind, the
//! printer system in-process with its realistic instruments and drives.

mod common;

use common::{Hardware, Printer};

#[test]
fn the_nozzle_follows_the_square_at_0_5_m_s_within_1_mm_with_the_fine_feed_forward() {
    // The first 40 s: the run up +Y, the first corners and sides at full speed.
    let square = Printer::new(Hardware::Realistic).track("square", 0.5);
    let on = square.run(40.0);
    let off = square
        .clone()
        .set("Controller.enable_fine_ff", false)
        .run(40.0);
    println!(
        "square 0.5 m/s, 40 s: e_A {:.3e} m; e_B {:.3e} m with the fine feed-forward, {:.3e} m without",
        on.max_coarse(),
        on.max_nozzle(),
        off.max_nozzle()
    );
    assert!(on.max_nozzle() < 1e-3, "{}", on.max_nozzle());
    assert!(
        off.max_nozzle() > 2.0 * on.max_nozzle(),
        "{} vs {}",
        off.max_nozzle(),
        on.max_nozzle()
    );
}
