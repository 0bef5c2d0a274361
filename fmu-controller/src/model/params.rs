//! The controller's parameters (SPEC 7): track, speed, the switch of every term, the gains of
//! (6-1) and (8-1), and the limits.

use fmi_export::{BoolRef, Declare, RealRef, StrRef};
use serde::{Deserialize, Serialize};

use crate::anchors::PRIOR_SD;
use crate::feedforward::{FF_LOOKAHEAD, FF_STIFFNESS_GAIN, FF_YAW_FILTER};
use crate::fine::{KD_DEFAULT, KI_8_1, KP_8_1};
use crate::nominal::Nominal;
use crate::trajectory::limits::{MAX_SPEED, MIN_SPEED};

/// The plate coordinates, as the fine gains name them (kp_B_x .. kp_B_zeta).
pub(super) const AXES_B: [&str; 6] = ["x", "y", "z", "alpha", "beta", "zeta"];

/// Defaults of tau_min and tau_max, N m (tau_pre_min starts at the coarse plant's own).
pub(super) const TORQUE_LIMITS: [f64; 2] = [0.0, 20000.0];

/// Handles of the parameters.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct Params {
    /// `trajectory`.
    pub trajectory: StrRef,
    /// `speed`.
    pub speed: RealRef,
    /// `hinf_design`.
    pub hinf_design: StrRef,
    /// enable_hinf, enable_ff, enable_pi, enable_fine, enable_fine_ff.
    pub enable: [BoolRef; 5],
    /// kp_A, ki_A, integral_max_A.
    pub coarse_pi: [RealRef; 3],
    /// tau_pre_min, tau_min, tau_max.
    pub torque: [RealRef; 3],
    /// kp_B_x .. kp_B_zeta.
    pub kp_b: [RealRef; 6],
    /// ki_B_x .. ki_B_zeta.
    pub ki_b: [RealRef; 6],
    /// ff_lookahead.
    pub ff_lookahead: RealRef,
    /// ff_stiffness_gain.
    pub ff_gain: RealRef,
    /// kd_B_x .. kd_B_zeta.
    pub kd_b: [RealRef; 6],
    /// m_ff_B.
    pub fine_mass: RealRef,
    /// integral_max_B.
    pub integral_max_b: RealRef,
    /// z_B_ref.
    pub z_b_ref: RealRef,
    /// fine_pi_sampled.
    pub fine_sampled: BoolRef,
    /// f_p_ff_B.
    pub fine_damping: RealRef,
    /// fine_ff_dynamics.
    pub fine_dynamics: BoolRef,
    /// identify_anchors.
    pub identify_anchors: BoolRef,
    /// anchor_prior_sd.
    pub anchor_prior_sd: RealRef,
    /// ff_yaw_filter.
    pub ff_yaw_filter: RealRef,
}

/// Declares every parameter.
pub fn declare_params(d: &mut Declare, nominal: &Nominal) -> Params {
    let trajectory = d.parameter_string(
        "trajectory",
        "spiral",
        "reference track (4-6): spiral, circle, square or full_story",
    );
    let speed = d.parameter_real("speed", "m/s", 0.1, "printing speed along the track");
    d.set_range(speed, MIN_SPEED, MAX_SPEED);
    let hinf_design = d.parameter_string(
        "hinf_design",
        "nominal",
        "H-infinity controller (with enable_hinf): nominal (resources/hinf.json, thesis 5-4-9), \
         robust (resources/hinf_robust.json, 5-4-10), or a .json controller file of your own \
         (absolute, or relative to the resources folder; format in fmu-controller/src/hinf)",
    );
    let enable = [
        (
            "enable_hinf",
            false,
            "H-infinity term (the controller hinf_design names)",
        ),
        ("enable_ff", true, "feed-forward term (5-76)"),
        ("enable_pi", true, "coarse PI term (5-1)"),
        (
            "enable_fine",
            true,
            "fine-stage PI (7-2); off: zero leg forces",
        ),
        (
            "enable_fine_ff",
            true,
            "fine-stage feed-forward of the plate's weight and acceleration (with enable_fine)",
        ),
    ]
    .map(|(n, start, desc)| d.parameter_bool(n, start, desc));
    let coarse_pi = [
        ("kp_A", "N", 500.0, "coarse K_P (6-1) [N m per m of error]"),
        (
            "ki_A",
            "1",
            2000.0,
            "coarse K_I (6-1) [N m per m s of error]",
        ),
        (
            "integral_max_A",
            "N.m",
            1000.0,
            "anti-windup bound of |K_I int e| per axis",
        ),
    ]
    .map(|(n, u, start, desc)| d.parameter_real(n, u, start, desc));
    let torque = [
        (
            "tau_pre_min",
            nominal.tau_pre,
            "least drum torque of the pre-tension (20 kN of tension)",
        ),
        (
            "tau_min",
            TORQUE_LIMITS[0],
            "lower limit of every torque command (no pushing cables)",
        ),
        (
            "tau_max",
            TORQUE_LIMITS[1],
            "upper limit of every torque command",
        ),
    ]
    .map(|(n, start, desc)| d.parameter_real(n, "N.m", start, desc));
    let ff_lookahead = d.parameter_real(
        "ff_lookahead",
        "s",
        FF_LOOKAHEAD,
        "feed-forward stiffness term at the drum angles predicted this far ahead (0: literal 5-76)",
    );
    let ff_gain = d.parameter_real(
        "ff_stiffness_gain",
        "1",
        FF_STIFFNESS_GAIN,
        "gain of the feed-forward's stiffness term (5-76), 0..1 (0: reference drum angles)",
    );
    d.set_range(ff_gain, 0.0, 1.0);
    let kp_b = std::array::from_fn(|k| {
        let (axis, unit) = (AXES_B[k], if k < 3 { "N/m" } else { "N.m/rad" });
        let desc = format!("fine K_P for {axis} (8-1)");
        d.parameter_real(&format!("kp_B_{axis}"), unit, KP_8_1[k], &desc)
    });
    let ki_b = std::array::from_fn(|k| {
        let per = if k < 3 { "N per m s" } else { "N m per rad s" };
        let desc = format!("fine K_I for {} (8-1) [{per}]", AXES_B[k]);
        d.parameter_real(&format!("ki_B_{}", AXES_B[k]), "1", KI_8_1[k], &desc)
    });
    let kd_b = std::array::from_fn(|k| {
        let (axis, unit) = (AXES_B[k], if k < 3 { "N.s/m" } else { "N.m.s/rad" });
        let desc = format!("fine K_D for {axis} (0: the thesis's PI 7-2)");
        d.parameter_real(&format!("kd_B_{axis}"), unit, KD_DEFAULT[k], &desc)
    });
    let fine_mass = d.parameter_real(
        "m_ff_B",
        "kg",
        nominal.plate_mass,
        "mass of the fine feed-forward: the plate and the legs' moving parts",
    );
    let integral_max_b = d.parameter_real(
        "integral_max_B",
        "1",
        500.0,
        "anti-windup bound of |K_I int e| per plate coordinate [N or N m]",
    );
    let z_b_ref = d.parameter_real(
        "z_B_ref",
        "m",
        nominal.plate_height(),
        "nozzle height the fine stage holds (plate B centre)",
    );
    let fine_sampled = d.parameter_bool(
        "fine_pi_sampled",
        true,
        "fine PI (7-2) integrates the error its last leg forces were computed from: no one-step \
         lag under a Gauss-Seidel master (the orchestrator's default), which sets the plants' \
         outputs at t + h before the controller's do_step(t); false: the error of do_step's \
         inputs, as before (right under a Jacobi master such as libcosim's)",
    );
    let fine_damping = d.parameter_real(
        "f_p_ff_B",
        "N.s/m",
        0.0,
        "leg damping whose pull by the base's motion the fine feed-forward cancels (0: none; \
         50, the plant's f_p: all of it)",
    );
    let fine_dynamics = d.parameter_bool(
        "fine_ff_dynamics",
        true,
        "fine feed-forward (with enable_fine_ff) from the fine plant's inverse dynamics (3-65) \
         along the reference (false: m_ff_B (a_ref, g) of the plate's weight and acceleration)",
    );
    let identify_anchors = d.parameter_bool(
        "identify_anchors",
        true,
        "identify the anchor positions online from the drums (their torques and angles) and \
         the measured pose, and run pre-tension, feed-forward and PI on the identified \
         geometry (false: the nominal anchors, as the thesis's controller)",
    );
    let anchor_prior_sd = d.parameter_real(
        "anchor_prior_sd",
        "m",
        PRIOR_SD,
        "standard deviation per axis of the anchors' misalignment the identification starts \
         from (the set-up's tolerance)",
    );
    let ff_yaw_filter = d.parameter_real(
        "ff_yaw_filter",
        "s",
        FF_YAW_FILTER,
        "feed-forward stiffness term spans the cables at the unit's measured yaw low-pass \
         filtered with this time constant (0: at a level unit, as 5-76)",
    );
    Params {
        trajectory,
        speed,
        hinf_design,
        enable,
        coarse_pi,
        torque,
        ff_lookahead,
        ff_gain,
        kp_b,
        ki_b,
        kd_b,
        fine_mass,
        integral_max_b,
        z_b_ref,
        fine_sampled,
        fine_damping,
        fine_dynamics,
        identify_anchors,
        anchor_prior_sd,
        ff_yaw_filter,
    }
}
