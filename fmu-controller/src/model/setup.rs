//! From parameters to a ready controller: checks that name the parameter at fault, the
//! reference track (kept in snapshots as its name and speed), and a look along the track for
//! the pre-tension it will need.

use fmi_export::{Context, ModelError};
use nalgebra::{SVector, Vector2};
use serde::{Deserialize, Serialize};

use super::laws::Settings;
use super::params::{Params, AXES_B};
use crate::anchors::AnchorEstimate;
use crate::estimate::Bandwidths;
use crate::nominal::Nominal;
use crate::pi::Pi;
use crate::pretension::{pretension, PretensionError};
use crate::trajectory::{TrackKind, Trajectory, TrajectoryError};

/// The reference track. A snapshot stores the track's name and speed and rebuilds it, so the
/// FMU state stays small and the geometry is always the code's own.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "TrackSpec", into = "TrackSpec")]
pub struct Reference(Trajectory);

/// What a snapshot keeps of the reference.
#[derive(Serialize, Deserialize)]
struct TrackSpec {
    track: String,
    speed: f64,
}

impl TryFrom<TrackSpec> for Reference {
    type Error = TrajectoryError;
    fn try_from(spec: TrackSpec) -> Result<Self, Self::Error> {
        Reference::build(&spec.track, spec.speed)
    }
}

impl From<Reference> for TrackSpec {
    fn from(r: Reference) -> Self {
        TrackSpec {
            track: r.0.kind().name().to_owned(),
            speed: r.0.speed(),
        }
    }
}

impl Default for Reference {
    /// The parameters' start values: the spiral at 0.1 m/s.
    fn default() -> Self {
        Reference(Trajectory::new(TrackKind::Spiral, 0.1).expect("0.1 m/s is in range"))
    }
}

/// Track samples looked at for the pre-tension check (a few centimetres apart on every track).
const CHECK_SAMPLES: usize = 2000;

impl Reference {
    fn build(track: &str, speed: f64) -> Result<Self, TrajectoryError> {
        Ok(Reference(Trajectory::new(track.trim().parse()?, speed)?))
    }

    /// The track named by the `trajectory` parameter at `speed`; the message names the
    /// parameter at fault.
    pub fn new(track: &str, speed: f64) -> Result<Self, ModelError> {
        Reference::build(track, speed).map_err(ModelError::new)
    }

    /// The track.
    pub fn trajectory(&self) -> &Trajectory {
        &self.0
    }

    /// Refuses a track on which no pre-tension exists, and warns where the pre-tension alone
    /// exceeds the torque limit (SPEC 5: up to ~10 kN m near y = +-3 m).
    pub fn check_pretension(
        &self,
        nominal: &Nominal,
        settings: &Settings,
        cx: &mut Context,
    ) -> Result<(), PretensionError> {
        let path = self.0.path();
        let mut peak = (0.0, Vector2::zeros());
        for k in 0..=CHECK_SAMPLES {
            let q = path
                .point(path.length() * k as f64 / CHECK_SAMPLES as f64)
                .pos;
            let tau = pretension(nominal, q.x, q.y, settings.tau_pre_min)?
                .torque
                .max();
            if tau > peak.0 {
                peak = (tau, q);
            }
        }
        if peak.0 > settings.tau_limits[1] {
            cx.warning(format_args!(
                "controller: the pre-tension alone needs {:.0} N m at ({:.2} m, {:.2} m) of the \
                 {} track, above tau_max = {} N m",
                peak.0,
                peak.1.x,
                peak.1.y,
                self.0.kind(),
                settings.tau_limits[1]
            ));
        }
        Ok(())
    }
}

/// The checked parameters.
pub struct Checked {
    /// Switches and limits.
    pub settings: Settings,
    /// Coarse PI at rest.
    pub coarse_pi: Pi<2>,
    /// Fine PI at rest.
    pub fine_pi: Pi<6>,
    /// The anchors' identification at its prior.
    pub anchors: AnchorEstimate,
}

fn require(ok: bool, name: &str, why: &str) -> Result<(), ModelError> {
    if ok {
        Ok(())
    } else {
        Err(ModelError::invalid_parameter(name, why))
    }
}

/// Checks every numeric parameter and builds the settings and PIs.
pub fn check_parameters(p: &Params) -> Result<Checked, ModelError> {
    let gains = [("kp_A", p.kp_a), ("ki_A", p.ki_a)];
    for (name, g) in gains {
        require(
            g >= 0.0 && g.is_finite(),
            name,
            "must be zero or positive and finite",
        )?;
    }
    for (k, axis) in AXES_B.iter().enumerate() {
        for (prefix, g) in [
            ("kp_B", p.kp_b[k]),
            ("ki_B", p.ki_b[k]),
            ("kd_B", p.kd_b[k]),
        ] {
            let ok = g >= 0.0 && g.is_finite();
            require(
                ok,
                &format!("{prefix}_{axis}"),
                "must be zero or positive and finite",
            )?;
        }
    }
    for (name, m) in [
        ("integral_max_A", p.integral_max_a),
        ("integral_max_B", p.integral_max_b),
    ] {
        require(m > 0.0, name, "must be positive (the anti-windup bound)")?;
    }
    require(
        p.start_delay >= 0.0 && p.start_delay.is_finite(),
        "start_delay",
        "must be zero or positive and finite",
    )?;
    require(
        p.tau_pre_min > 0.0 && p.tau_pre_min.is_finite(),
        "tau_pre_min",
        "must be positive: every cable stays taut",
    )?;
    require(
        p.tau_min <= p.tau_pre_min,
        "tau_min",
        "must not exceed tau_pre_min",
    )?;
    require(
        p.tau_max > p.tau_pre_min,
        "tau_max",
        "must exceed tau_pre_min",
    )?;
    require(p.z_b_ref.is_finite(), "z_B_ref", "must be finite")?;
    require(
        (0.0..=0.1).contains(&p.ff_lookahead),
        "ff_lookahead",
        "must be within 0..0.1 s",
    )?;
    require(
        p.fine_mass >= 0.0 && p.fine_mass.is_finite(),
        "m_ff_B",
        "must be zero or positive and finite",
    )?;
    require(
        p.ff_yaw_filter >= 0.0 && p.ff_yaw_filter.is_finite(),
        "ff_yaw_filter",
        "must be zero or positive and finite",
    )?;
    require(
        p.anchor_prior_sd > 0.0 && p.anchor_prior_sd.is_finite(),
        "anchor_prior_sd",
        "must be positive and finite",
    )?;
    require(
        p.fine_damping >= 0.0 && p.fine_damping.is_finite(),
        "f_p_ff_B",
        "must be zero or positive and finite",
    )?;
    for (name, w) in [
        ("estimator_bandwidth_A", p.estimator_bandwidth[0]),
        ("estimator_bandwidth_B", p.estimator_bandwidth[1]),
        ("estimator_bandwidth_drum", p.estimator_bandwidth[2]),
    ] {
        // Beyond the controller's sampling rate (2 pi 200 Hz) a filter only passes noise on.
        require(w > 0.0 && w <= 1000.0, name, "must be in (0, 1000] rad/s")?;
    }
    Ok(Checked::new(p))
}

impl Checked {
    /// The settings and the controllers at rest of parameters `p` (checked or the defaults).
    pub fn new(p: &Params) -> Self {
        Checked {
            settings: Settings {
                hinf: p.enable_hinf,
                ff: p.enable_ff,
                pi: p.enable_pi,
                fine: p.enable_fine,
                fine_ff: p.enable_fine_ff,
                fine_mass: p.fine_mass,
                ff_lookahead: p.ff_lookahead,
                ff_gain: p.ff_gain,
                tau_pre_min: p.tau_pre_min,
                tau_limits: [p.tau_min, p.tau_max],
                z_ref: p.z_b_ref,
                kd_b: p.kd_b,
                fine_damping: p.fine_damping,
                fine_dynamics: p.fine_dynamics,
                identify_anchors: p.identify_anchors,
                ff_yaw_filter: p.ff_yaw_filter,
                bandwidths: Bandwidths {
                    unit: p.estimator_bandwidth[0],
                    plate: p.estimator_bandwidth[1],
                    drums: p.estimator_bandwidth[2],
                },
            },
            anchors: AnchorEstimate::new(p.anchor_prior_sd),
            coarse_pi: Pi::new(
                SVector::from_element(p.kp_a),
                SVector::from_element(p.ki_a),
                p.integral_max_a,
            ),
            fine_pi: Pi::new(
                SVector::from(p.kp_b),
                SVector::from(p.ki_b),
                p.integral_max_b,
            ),
        }
    }
}
