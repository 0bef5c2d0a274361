//! The fine stage's task-space PI (7-2): f = L (K_P e + K_I int e) with the gains of (8-1).
//!
//! The error is taken on all six plate coordinates q_B = [x_B y_B z_B alpha beta zeta] (7-1)
//! against the nozzle track with a level plate: (x_ref, y_ref) from the reference, the
//! nominal nozzle height, and zero angles.
//!
//! L is the transpose of the platform's force map. The thesis's L^T of (3-63) maps leg forces
//! to a Cartesian force and moment; SPEC 3 corrects it to the generalized forces on q_B by
//! virtual work, G(q) (the moment rows mapped by the Euler-angle rate matrix), and that is the
//! map the fine plant applies, so the controller uses the same shared function,
//! [`printer_physics::platform::generalized_force_map`], at the measured base and plate pose:
//! G G^T is then positive definite and each leg pushes along its own share of the error.
//! At a level plate the two maps agree.
//!
//! One addition to (7-2), a derivative term on the error rate: f = L (K_P e + K_I int e +
//! K_D e'), e' = q_ref' - q_B' from the measured plate rates. The thesis leaves D out "since
//! the actuators have sufficient damping" (7-3), but the leg dampers hardly reach the plate's
//! swing, x_B coupled with beta (and y_B with alpha): with I_B = 1 kg m^2 and the plate
//! points only 0.12 m from the centre, G G^T is small on beta against x and couples the two
//! strongly, so K_P of (8-1) gives a slow tilt swing that the legs barely damp and the
//! integral then destabilizes (the step-response test `fine_step` shows it: without K_D a
//! centimetre step never settles). K_D = 0 is (7-2) exactly.
//!
//! A second addition, switchable (`enable_fine_ff`): a feed-forward of the plate's weight and
//! of the reference's acceleration, the generalized force m (a_ref,x, a_ref,y, g, 0, 0, 0)
//! turned into leg forces by G^-1, with m the plate and the legs' moving parts
//! ([`Nominal::plate_mass`]). Without it the PI must build the holding force from the error
//! and the plate lags the track (test `nozzle`, with the coarse plant in the loop).
//!
//! Two further terms, each a parameter and on by default; with both off the fine stage is the
//! one above, and with K_D = 0 and `enable_fine_ff` off too it is (7-2) exactly. Together they
//! bring the nozzle error of a misaligned, deflecting plant in the wind down by a factor of
//! several (test `misalignment`; the thesis campaign in docs/ has the figures):
//! - the feed-forward is the fine plant's inverse dynamics along the reference
//!   ([`leg_inverse_dynamics`], `fine_ff_dynamics`), which adds the legs' weight and inertia at
//!   the tilt the coarse error gives them to m (a_ref, g);
//! - the dampers' pull by the base's motion is cancelled ([`leg_damping_feed_forward`],
//!   `f_p_ff_B`): the feed-forward of the measured coarse motion into the platform, which
//!   cuts a misaligned plant's start transient several times over.
//!
//! The PI runs on the sampled controller's own schedule (the model's `Issued`), so no master
//! order shifts its integral.

use nalgebra::{Vector2, Vector3, Vector6};
use printer_physics::platform::{base_points, generalized_force_map, legs, BasePose};
use printer_physics::platform_dynamics::terms;

use crate::nominal::Nominal;
use crate::pi::Pi;

/// The gains of (8-1): K_P and K_I diagonals for x, y, z [N/m, N/(m s)] and alpha, beta,
/// zeta [N m/rad, N m/(rad s)].
pub const KP_8_1: [f64; 6] = [3500.0, 3500.0, 2500.0, 2500.0, 2500.0, 1500.0];
/// See [`KP_8_1`].
pub const KI_8_1: [f64; 6] = [2500.0, 2500.0, 1500.0, 1500.0, 1500.0, 1500.0];
/// Default K_D diagonal [N s/m, N m s/rad]: about critical damping of each coordinate's K_P
/// of (8-1) through G G^T at the nominal pose with the plate's masses, so that a step settles
/// without overshoot (test `fine_step`).
pub const KD_DEFAULT: [f64; 6] = [100.0, 100.0, 100.0, 300.0, 300.0, 150.0];

/// The fine stage's gains beyond the PI: the derivative diagonal.
pub type Damping = Vector6<f64>;

/// The six-coordinate error q_ref - q_B for the reference point (x_ref, y_ref), level plate
/// at height `z_ref`.
pub fn plate_error(x_ref: f64, y_ref: f64, z_ref: f64, plate: &Vector6<f64>) -> Vector6<f64> {
    Vector6::new(x_ref, y_ref, z_ref, 0.0, 0.0, 0.0) - plate
}

/// The error rate q_ref' - q_B' for the reference velocity `v_ref` (level plate at constant
/// height) and the measured plate rates `rate`.
pub fn plate_error_rate(v_ref: &Vector2<f64>, rate: &Vector6<f64>) -> Vector6<f64> {
    Vector6::new(v_ref.x, v_ref.y, 0.0, 0.0, 0.0, 0.0) - rate
}

/// Leg forces \[N\] (positive extends a leg) of (7-2) with the derivative term: the PI's
/// output on `error` plus `kd` times `error_rate`, mapped by G^T at the base pose `base` (the
/// coarse stage's measured pose) and the measured plate pose `plate`.
pub fn leg_forces(
    nominal: &Nominal,
    (pi, kd): (&Pi<6>, &Damping),
    base: &BasePose,
    plate: &Vector6<f64>,
    (error, error_rate): (&Vector6<f64>, &Vector6<f64>),
) -> Vector6<f64> {
    let a = base_points(&nominal.platform, base);
    let g = generalized_force_map(&a, &nominal.platform.plate_points_local(), plate);
    g.transpose() * (pi.output(error) + kd.component_mul(error_rate))
}

/// Leg forces \[N\] that hold the plate's weight and give it the reference's horizontal
/// acceleration `acc` (m/s^2) with mass `mass` (kg): G^-1 m (a_x, a_y, g, 0, 0, 0). `None` if
/// G is singular (a singular pose of the platform).
pub fn leg_feed_forward(
    nominal: &Nominal,
    mass: f64,
    base: &BasePose,
    plate: &Vector6<f64>,
    acc: &Vector2<f64>,
) -> Option<Vector6<f64>> {
    let a = base_points(&nominal.platform, base);
    let g = generalized_force_map(&a, &nominal.platform.plate_points_local(), plate);
    let load = Vector6::new(acc.x, acc.y, nominal.g, 0.0, 0.0, 0.0) * mass;
    g.lu().solve(&load)
}

/// Leg forces \[N\] that cancel what the legs' dampers pass from the base's motion to the
/// plate: f_p u_i . (dA_i/dt - v_ref) per leg, for the damping `f_p` (N s/m), the base points'
/// velocities `base_rate` and the reference velocity `v_ref` (the plate's points move with it
/// on the track, level). The plant's leg force is f_i - f_p dL_i/dt with dL_i/dt =
/// u_i . (dA_i/dt - dB_i/dt) (SPEC 3, replacing (3-49)); with this term the dampers act on the
/// plate's motion relative to the track only, so the coarse stage's error (its swing, the
/// misalignment transient, the support deflection) no longer drags the nozzle through them.
/// Against the base alone (v_ref left out) they would brake the plate at the printing speed.
pub fn leg_damping_feed_forward(
    nominal: &Nominal,
    f_p: f64,
    (base, base_rate): (&BasePose, &[Vector3<f64>; 6]),
    plate: &Vector6<f64>,
    v_ref: &Vector2<f64>,
) -> Vector6<f64> {
    let a = base_points(&nominal.platform, base);
    let legs = legs(&a, &nominal.platform.plate_points_local(), plate);
    let v = Vector3::new(v_ref.x, v_ref.y, 0.0);
    Vector6::from_fn(|i, _| f_p * legs.units[i].dot(&(base_rate[i] - v)))
}

/// Leg forces \[N\] of the fine plant's inverse dynamics (3-65) along the reference: G^-1
/// (M(q) qdd_ref + b(q, qd_ref)) at the measured pose q, with qd_ref = (v_ref, 0, 0, 0, 0) and
/// qdd_ref = (a_ref, 0, 0, 0, 0), the level plate moving with the track. M and b are the fine
/// plant's own ([`terms`]: the plate and both point masses of every leg, the legs' gravity
/// at their true heights), so this extends [`leg_feed_forward`]'s m (a_ref, g) by what that
/// leaves out: the legs' weight and inertia at the tilt the coarse error gives them. `None` if
/// G is singular.
pub fn leg_inverse_dynamics(
    nominal: &Nominal,
    base: &BasePose,
    plate: &Vector6<f64>,
    (vel, acc): (&Vector2<f64>, &Vector2<f64>),
) -> Option<Vector6<f64>> {
    let a = base_points(&nominal.platform, base);
    let qd = Vector6::new(vel.x, vel.y, 0.0, 0.0, 0.0, 0.0);
    let qdd = Vector6::new(acc.x, acc.y, 0.0, 0.0, 0.0, 0.0);
    let eom = terms(&nominal.fine_plant, &a, plate, &qd);
    let g = generalized_force_map(&a, &nominal.platform.plate_points_local(), plate);
    g.lu().solve(&(eom.mass * qdd + eom.bias))
}

/// The base pose of the platform from the coarse stage's measured pose.
pub fn base_pose(position: Vector3<f64>, phi: f64, theta: f64, psi: f64) -> BasePose {
    BasePose {
        position,
        phi,
        theta,
        psi,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use printer_physics::platform::nominal_plate_pose;

    #[test]
    fn an_error_in_x_pushes_the_plate_towards_it() {
        let n = Nominal::default();
        let base = base_pose(Vector3::new(0.0, 0.0, 1.5), 0.0, 0.0, 0.0);
        let plate = nominal_plate_pose(&n.platform, &base);
        let pi = Pi::new(Vector6::from(KP_8_1), Vector6::from(KI_8_1), 1e3);
        let error = Vector6::new(0.01, 0.0, 0.0, 0.0, 0.0, 0.0);
        let still = Vector6::zeros();
        let f = leg_forces(
            &n,
            (&pi, &Vector6::from(KD_DEFAULT)),
            &base,
            &plate,
            (&error, &still),
        );
        let a = base_points(&n.platform, &base);
        let g = generalized_force_map(&a, &n.platform.plate_points_local(), &plate);
        let generalized = g * f;
        // The x component is positive and dominates; K_P e = 35 N scaled by G G^T.
        assert!(generalized[0] > 10.0, "{generalized}");
        for k in 1..6 {
            assert!(generalized[k].abs() < 0.2 * generalized[0], "{generalized}");
        }
    }
}
