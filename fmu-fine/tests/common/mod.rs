//! What the fine plant's property tests share: reproducible random states.

use nalgebra::{Vector3, Vector6};
use printer_physics::platform::{base_points, nominal_plate_pose, BasePose, Geometry};

/// xorshift64*: a reproducible stream in [-1, 1) without a dependency.
pub struct Stream(pub u64);

impl Stream {
    /// The next number of the stream.
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let bits = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
        bits as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// A random base pose (a few degrees of tilt, anywhere on the site), its base points, and a
/// random plate pose within +-0.1 m / +-10 degrees of nominal under it.
pub fn random_poses(
    r: &mut Stream,
    geometry: &Geometry,
) -> (BasePose, [Vector3<f64>; 6], Vector6<f64>) {
    let deg = 10f64.to_radians();
    let base = BasePose {
        position: Vector3::new(4.5 * r.next(), 3.0 * r.next(), 0.1 * r.next()),
        phi: 0.05 * r.next(),
        theta: 0.05 * r.next(),
        psi: 0.3 * r.next(),
    };
    let a = base_points(geometry, &base);
    let q = nominal_plate_pose(geometry, &base)
        + Vector6::new(
            0.1 * r.next(),
            0.1 * r.next(),
            0.1 * r.next(),
            deg * r.next(),
            deg * r.next(),
            deg * r.next(),
        );
    (base, a, q)
}
