//! One evaluation of the control laws from the estimated plant at one instant.
//!
//! Coarse: u = tau_pre + u_Hinf + u_ff + u_PI (SPEC 4), each term optional, the sum limited to
//! [tau_min, tau_max] per drum. Fine: the task-space PI (7-2) with the derivative term, plus
//! the plate's feed-forward (each in [`crate::fine`]). The model evaluates the laws once per
//! sample, for the instant the commands will act at.

use nalgebra::{Rotation3, Vector2, Vector3, Vector4, Vector6};
use printer_physics::rotation::q_a;

use crate::estimate::Bandwidths;
use crate::feedforward::{feed_forward, FeedForwardError};
use crate::fine::{
    base_pose, leg_damping_feed_forward, leg_feed_forward, leg_forces, leg_inverse_dynamics,
    plate_error, plate_error_rate,
};
use crate::hinf::Hinf;
use crate::nominal::Nominal;
use crate::pi::Pi;
use crate::pretension::{pretension, PretensionError};
use crate::trajectory::{Sample, Trajectory};

/// Why the commands cannot be computed at this instant.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LawError {
    /// No pre-tension at the reference.
    #[error(transparent)]
    Pretension(#[from] PretensionError),
    /// No feed-forward at the reference.
    #[error(transparent)]
    FeedForward(#[from] FeedForwardError),
    /// The platform's force map is singular at the measured poses.
    #[error(
        "the platform's leg force map is singular at the measured unit position {base:?} and \
         plate pose {plate:?}"
    )]
    SingularPlatform {
        /// x_A, y_A, z_A, m.
        base: [f64; 3],
        /// x_B .. zeta_B.
        plate: [f64; 6],
    },
    /// A command came out as NaN or infinite (measurements far outside the site).
    #[error(
        "the {what} commands are not finite (measured x_A = {x_a} m, y_A = {y_a} m, \
         x_B = {x_b} m, y_B = {y_b} m)"
    )]
    NotFinite {
        /// Which commands.
        what: &'static str,
        /// Measured x_A \[m\].
        x_a: f64,
        /// Measured y_A \[m\].
        y_a: f64,
        /// Measured x_B \[m\].
        x_b: f64,
        /// Measured y_B \[m\].
        y_b: f64,
    },
}

/// The plant at one instant as the controller estimates it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured {
    /// Unit centre of mass \[m\].
    pub position: Vector3<f64>,
    /// phi_A, theta_A, psi_A \[rad\].
    pub angles: [f64; 3],
    /// Drum angles \[rad\].
    pub drum_angle: [f64; 4],
    /// Drum rates \[rad/s\].
    pub drum_rate: [f64; 4],
    /// Cable tensions at the drums \[N\].
    pub tension: [f64; 4],
    /// Plate pose q_B.
    pub plate: Vector6<f64>,
    /// Plate rates q_B'.
    pub plate_rate: Vector6<f64>,
    /// Base points' velocities dA_i/dt \[m/s\].
    pub base_rate: [Vector3<f64>; 6],
}

/// Which terms run, and the limits (from the parameters).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Settings {
    /// H-infinity term on (it is loaded).
    pub hinf: bool,
    /// Feed-forward on.
    pub ff: bool,
    /// Coarse PI on.
    pub pi: bool,
    /// Fine PI on.
    pub fine: bool,
    /// Fine feed-forward on (with the fine PI).
    pub fine_ff: bool,
    /// Mass of the fine feed-forward \[kg\].
    pub fine_mass: f64,
    /// How far ahead the feed-forward's stiffness term looks \[s\].
    pub ff_lookahead: f64,
    /// Gain of the feed-forward's stiffness term.
    pub ff_gain: f64,
    /// Least pre-tension torque [N m].
    pub tau_pre_min: f64,
    /// Torque command limits [N m].
    pub tau_limits: [f64; 2],
    /// Nozzle height \[m\].
    pub z_ref: f64,
    /// Fine derivative gains K_D.
    pub kd_b: [f64; 6],
    /// Leg damping the fine feed-forward cancels from the base's motion \[N s/m\] (0: none).
    pub fine_damping: f64,
    /// The fine feed-forward from the fine plant's inverse dynamics (else m (a_ref, g)).
    pub fine_dynamics: bool,
    /// The coarse terms run on the identified anchors ([`crate::anchors`]).
    pub identify_anchors: bool,
    /// Time constant of the yaw the feed-forward spans at \[s\] (0: level).
    pub ff_yaw_filter: f64,
    /// The estimator's bandwidths.
    pub bandwidths: Bandwidths,
}

/// Everything one evaluation finds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Commands {
    /// The reference of this instant.
    pub reference: Sample,
    /// Coarse error (x_ref - x_A, y_ref - y_A) \[m\].
    pub coarse_error: Vector2<f64>,
    /// Plate error q_ref - q_B.
    pub plate_error: Vector6<f64>,
    /// tau_pre, tau_ff, tau_pi, tau_hinf [N m] (zero when off).
    pub terms: [Vector4<f64>; 4],
    /// Their sum, limited [N m].
    pub tau: Vector4<f64>,
    /// The sum was limited on some drum.
    pub saturated: bool,
    /// Leg forces \[N\] (zero when the fine stage is off).
    pub force: Vector6<f64>,
}

/// The laws with their state, borrowed from the model for one evaluation.
pub struct Laws<'a> {
    /// Nominal plant.
    pub nominal: &'a Nominal,
    /// Switches and limits.
    pub settings: &'a Settings,
    /// The reference.
    pub trajectory: &'a Trajectory,
    /// Coarse PI.
    pub coarse_pi: &'a Pi<2>,
    /// Fine PI.
    pub fine_pi: &'a Pi<6>,
    /// H-infinity controller, when on.
    pub hinf: Option<&'a Hinf>,
    /// The yaw the feed-forward spans the cables at \[rad\].
    pub yaw: f64,
}

impl Laws<'_> {
    /// The leg forces: PI with the derivative term, plus the plate's feed-forward when on.
    fn fine(
        &self,
        reference: &Sample,
        m: &Measured,
        plate_error: &Vector6<f64>,
    ) -> Result<Vector6<f64>, LawError> {
        let (n, s) = (self.nominal, self.settings);
        let [phi, theta, psi] = m.angles;
        let base = base_pose(m.position, phi, theta, psi);
        let rate = plate_error_rate(&reference.vel, &m.plate_rate);
        let kd = Vector6::from(s.kd_b);
        let gains = (self.fine_pi, &kd);
        let mut pi = leg_forces(n, gains, &base, &m.plate, (plate_error, &rate));
        if s.fine_damping > 0.0 {
            let moving = (&base, &m.base_rate);
            pi += leg_damping_feed_forward(n, s.fine_damping, moving, &m.plate, &reference.vel);
        }
        if !s.fine_ff {
            return Ok(pi);
        }
        let singular = LawError::SingularPlatform {
            base: m.position.into(),
            plate: m.plate.into(),
        };
        let ff = if s.fine_dynamics {
            let motion = (&reference.vel, &reference.acc);
            leg_inverse_dynamics(n, &base, &m.plate, motion)
        } else {
            leg_feed_forward(n, s.fine_mass, &base, &m.plate, &reference.acc)
        };
        Ok(pi + ff.ok_or(singular)?)
    }

    /// The commands for the measurements `m` at `t` \[s\] since the start of the track.
    pub fn evaluate(&self, t: f64, m: &Measured) -> Result<Commands, LawError> {
        let (n, s) = (self.nominal, self.settings);
        let reference = self.trajectory.sample(t);
        let coarse_error = reference.pos - m.position.xy();
        let pre = pretension(n, reference.pos.x, reference.pos.y, s.tau_pre_min)?.torque;
        let ff = if s.ff {
            let ahead = self.trajectory.sample(t + s.ff_lookahead);
            let phi: [f64; 4] =
                std::array::from_fn(|i| m.drum_angle[i] + s.ff_lookahead * m.drum_rate[i]);
            let turn = Rotation3::from_axis_angle(&Vector3::z_axis(), self.yaw);
            feed_forward(n, (&reference, &ahead), (&phi, s.ff_gain), turn.matrix())?
        } else {
            Vector4::zeros()
        };
        let pi = if s.pi {
            let [phi, theta, psi] = m.angles;
            let l_hat_t = n.l_hat_t(&m.position, &q_a(phi, theta, psi));
            l_hat_t.transpose() * self.coarse_pi.output(&coarse_error)
        } else {
            Vector4::zeros()
        };
        let hinf = self
            .hinf
            .map_or(Vector4::zeros(), |k| k.output(&coarse_error));
        let sum = pre + ff + pi + hinf;
        let [lo, hi] = s.tau_limits;
        let tau = sum.map(|u| u.clamp(lo, hi));
        let not_finite = |what| LawError::NotFinite {
            what,
            x_a: m.position.x,
            y_a: m.position.y,
            x_b: m.plate[0],
            y_b: m.plate[1],
        };
        if !sum.iter().all(|u| u.is_finite()) {
            return Err(not_finite("drum torque"));
        }
        let plate_error = plate_error(reference.pos.x, reference.pos.y, s.z_ref, &m.plate);
        let force = if s.fine {
            self.fine(&reference, m, &plate_error)?
        } else {
            Vector6::zeros()
        };
        if !force.iter().all(|f| f.is_finite()) {
            return Err(not_finite("leg force"));
        }
        Ok(Commands {
            reference,
            coarse_error,
            plate_error,
            terms: [pre, ff, pi, hinf],
            tau,
            saturated: tau != sum,
            force,
        })
    }
}
