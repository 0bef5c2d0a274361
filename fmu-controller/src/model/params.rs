//! The controller's parameters (SPEC 7): track, speed, the switch of every term, the gains of
//! (6-1) and (8-1), and the limits, each declared beside its field; the start values are
//! [`Params::default`]'s.

use fmi_export::Variables;
use serde::{Deserialize, Serialize};

use printer_physics::actuator::DRUM_MOTOR;
use printer_physics::nominal::FINE;

use crate::anchors::PRIOR_SD;
use crate::feedforward::{FF_LOOKAHEAD, FF_STIFFNESS_GAIN, FF_YAW_FILTER};
use crate::fine::{KD_DEFAULT, KI_8_1, KP_8_1};
use crate::nominal::Nominal;
use crate::trajectory::limits::{MAX_SPEED, MIN_SPEED};

/// The plate coordinates, as the fine gains name them (kp_B_x .. kp_B_zeta).
pub(super) const AXES_B: [&str; 6] = ["x", "y", "z", "alpha", "beta", "zeta"];

/// Defaults of tau_min and tau_max, N m: no negative torque (a drum only pulls), and the drum
/// motors' limit.
pub(super) const TORQUE_LIMITS: [f64; 2] = [0.0, DRUM_MOTOR.max];

/// Default of tau_pre_min \[N m\]: below the coarse plant's start pre-tension (the thesis's
/// 2000 N m), since the peak tensions and torques scale with this floor and the drum motors'
/// limit binds at the thesis's on the misaligned site; a lower floor narrows the accuracy
/// margin (docs/pretension).
pub(super) const TAU_PRE_MIN: f64 = 1250.0;

/// Default of start_delay \[s\]: the start-up transient of a misaligned set-up lasts about a
/// tenth of that (docs/sensors).
pub(super) const START_DELAY: f64 = 1.0;

/// Defaults of the estimator's bandwidths (rad/s): unit, plate, drums.
pub(super) const ESTIMATOR_BANDWIDTH: [f64; 3] = [60.0, 200.0, 120.0];

/// Every parameter, as the model description declares it.
#[rustfmt::skip::attributes(fmi)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Variables)]
#[fmi(parameter)]
pub struct Params {
    /// The reference track's name or G-code file.
    #[fmi(description = "reference track (4-6): spiral, circle, square or full_story")]
    pub trajectory: String,
    /// Printing speed \[m/s\].
    #[fmi(unit = "m/s", min = MIN_SPEED, max = MAX_SPEED, description = "printing speed along the track")]
    pub speed: f64,
    /// How long the reference rests at the track's start before it moves \[s\]: a printer
    /// waits at rest until the start-up has settled (the drums' first tensions, the anchors'
    /// identification) before it extrudes.
    #[fmi(unit = "s", min = 0.0, max = 3600.0, description = "time the reference rests at the track's start before it moves; the output printing (the extruder) is off meanwhile")]
    pub start_delay: f64,
    /// The H-infinity controller's name or file.
    #[fmi(description = "H-infinity controller (with enable_hinf): nominal (resources/hinf.json, thesis 5-4-9), robust (resources/hinf_robust.json, 5-4-10), or a .json controller file of your own (absolute, or relative to the resources folder; format in fmu-controller/src/hinf)")]
    pub hinf_design: String,
    /// H-infinity term on.
    #[fmi(description = "H-infinity term (the controller hinf_design names)")]
    pub enable_hinf: bool,
    /// Feed-forward term on.
    #[fmi(description = "feed-forward term (5-76)")]
    pub enable_ff: bool,
    /// Coarse PI term on.
    #[fmi(description = "coarse PI term (5-1)")]
    pub enable_pi: bool,
    /// Fine-stage PI on.
    #[fmi(description = "fine-stage PI (7-2); off: zero leg forces")]
    pub enable_fine: bool,
    /// Fine-stage feed-forward on.
    #[fmi(description = "fine-stage feed-forward of the plate's weight and acceleration (with enable_fine)")]
    pub enable_fine_ff: bool,
    /// Coarse K_P \[N m per m\].
    #[fmi(name = "kp_A", unit = "N", description = "coarse K_P (6-1) [N m per m of error]")]
    pub kp_a: f64,
    /// Coarse K_I \[N m per m s\].
    #[fmi(name = "ki_A", unit = "1", description = "coarse K_I (6-1) [N m per m s of error]")]
    pub ki_a: f64,
    /// Coarse anti-windup bound \[N m\].
    #[fmi(name = "integral_max_A", unit = "N.m", description = "anti-windup bound of |K_I int e| per axis")]
    pub integral_max_a: f64,
    /// Least pre-tension torque \[N m\].
    #[fmi(unit = "N.m", description = "least drum torque of the pre-tension (4-3)-(4-9), the floor every cable's torque stays above")]
    pub tau_pre_min: f64,
    /// Lower torque limit \[N m\].
    #[fmi(unit = "N.m", description = "lower limit of every torque command (no pushing cables)")]
    pub tau_min: f64,
    /// Upper torque limit \[N m\].
    #[fmi(unit = "N.m", description = "upper limit of every torque command")]
    pub tau_max: f64,
    /// Look-ahead of the feed-forward's stiffness term \[s\].
    #[fmi(unit = "s", description = "feed-forward stiffness term at the drum angles predicted this far ahead (0: literal 5-76)")]
    pub ff_lookahead: f64,
    /// Gain of the feed-forward's stiffness term.
    #[fmi(name = "ff_stiffness_gain", unit = "1", min = 0.0, max = 1.0, description = "gain of the feed-forward's stiffness term (5-76), 0..1 (0: reference drum angles)")]
    pub ff_gain: f64,
    /// Fine K_P per plate coordinate.
    #[fmi(name = "kp_B", suffixes = AXES_B, units = ["N/m", "N/m", "N/m", "N.m/rad", "N.m/rad", "N.m/rad"], description = "fine K_P for {i} (8-1)")]
    pub kp_b: [f64; 6],
    /// Fine K_I per plate coordinate.
    #[fmi(name = "ki_B", suffixes = AXES_B, unit = "1", descriptions = ["fine K_I for x (8-1) [N per m s]", "fine K_I for y (8-1) [N per m s]", "fine K_I for z (8-1) [N per m s]", "fine K_I for alpha (8-1) [N m per rad s]", "fine K_I for beta (8-1) [N m per rad s]", "fine K_I for zeta (8-1) [N m per rad s]"])]
    pub ki_b: [f64; 6],
    /// Fine K_D per plate coordinate.
    #[fmi(name = "kd_B", suffixes = AXES_B, units = ["N.s/m", "N.s/m", "N.s/m", "N.m.s/rad", "N.m.s/rad", "N.m.s/rad"], description = "fine K_D for {i} (0: the thesis's PI 7-2)")]
    pub kd_b: [f64; 6],
    /// Mass of the fine feed-forward \[kg\].
    #[fmi(name = "m_ff_B", unit = "kg", description = "mass of the fine feed-forward: the plate and the legs' moving parts")]
    pub fine_mass: f64,
    /// Fine anti-windup bound \[N or N m\].
    #[fmi(name = "integral_max_B", unit = "1", description = "anti-windup bound of |K_I int e| per plate coordinate [N or N m]")]
    pub integral_max_b: f64,
    /// Nozzle height \[m\].
    #[fmi(name = "z_B_ref", unit = "m", description = "nozzle height the fine stage holds (plate B centre)")]
    pub z_b_ref: f64,
    /// Leg damping the fine feed-forward cancels \[N s/m\].
    #[fmi(name = "f_p_ff_B", unit = "N.s/m", description = "leg damping whose pull by the base's motion the fine feed-forward cancels (0: none; 50, the plant's f_p: all of it)")]
    pub fine_damping: f64,
    /// The fine feed-forward from the fine plant's inverse dynamics.
    #[fmi(name = "fine_ff_dynamics", description = "fine feed-forward (with enable_fine_ff) from the fine plant's inverse dynamics (3-65) along the reference (false: m_ff_B (a_ref, g) of the plate's weight and acceleration)")]
    pub fine_dynamics: bool,
    /// Identify the anchors online.
    #[fmi(description = "identify the anchor positions online from the drums (their torques and angles) and the measured pose, and run pre-tension, feed-forward and PI on the identified geometry (false: the nominal anchors, as the thesis's controller)")]
    pub identify_anchors: bool,
    /// Prior standard deviation of the anchors' misalignment \[m\].
    #[fmi(unit = "m", description = "standard deviation per axis of the anchors' misalignment the identification starts from (the set-up's tolerance)")]
    pub anchor_prior_sd: f64,
    /// Time constant of the yaw the feed-forward spans the cables at \[s\].
    #[fmi(unit = "s", description = "feed-forward stiffness term spans the cables at the unit's measured yaw low-pass filtered with this time constant (0: at a level unit, as 5-76)")]
    pub ff_yaw_filter: f64,
    /// Bandwidths of the estimator's filters \[rad/s\]: unit, plate, drums.
    #[fmi(names = ["estimator_bandwidth_A", "estimator_bandwidth_B", "estimator_bandwidth_drum"], unit = "rad/s", descriptions = ["bandwidth of the filters that estimate the unit's pose and rates from its tracker", "bandwidth of the filters that estimate the plate's pose and rates from its tracker", "bandwidth of the filters that estimate the drum angles and rates from the encoders"])]
    pub estimator_bandwidth: [f64; 3],
}

impl Default for Params {
    fn default() -> Self {
        let nominal = Nominal::default();
        Params {
            trajectory: "spiral".to_string(),
            speed: 0.1,
            start_delay: START_DELAY,
            hinf_design: "nominal".to_string(),
            enable_hinf: false,
            enable_ff: true,
            enable_pi: true,
            enable_fine: true,
            enable_fine_ff: true,
            kp_a: 500.0,
            ki_a: 2000.0,
            integral_max_a: 1000.0,
            tau_pre_min: TAU_PRE_MIN,
            tau_min: TORQUE_LIMITS[0],
            tau_max: TORQUE_LIMITS[1],
            ff_lookahead: FF_LOOKAHEAD,
            ff_gain: FF_STIFFNESS_GAIN,
            kp_b: KP_8_1,
            ki_b: KI_8_1,
            kd_b: KD_DEFAULT,
            fine_mass: nominal.plate_mass,
            integral_max_b: 500.0,
            z_b_ref: nominal.plate_height(),
            fine_damping: FINE.leg.f_p,
            fine_dynamics: true,
            identify_anchors: true,
            anchor_prior_sd: PRIOR_SD,
            ff_yaw_filter: FF_YAW_FILTER,
            estimator_bandwidth: ESTIMATOR_BANDWIDTH,
        }
    }
}
