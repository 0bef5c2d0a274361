//! From parameters to a ready controller: checks that name the parameter at fault, the
//! reference track (kept in snapshots as its name and speed), and a look along the track for
//! the pre-tension it will need.

use fmi_export::{Context, ModelError, Values};
use nalgebra::{SVector, Vector2};
use serde::{Deserialize, Serialize};

use super::laws::Settings;
use super::params::{Params, AXES_B};
use crate::anchors::AnchorEstimate;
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
pub fn check_parameters(p: &Params, v: &Values) -> Result<Checked, ModelError> {
    let [kp_a, ki_a, max_a] = p.coarse_pi.map(|h| v[h]);
    let [tau_pre_min, tau_min, tau_max] = p.torque.map(|h| v[h]);
    let gains = [("kp_A", kp_a), ("ki_A", ki_a)];
    for (name, g) in gains {
        require(
            g >= 0.0 && g.is_finite(),
            name,
            "must be zero or positive and finite",
        )?;
    }
    for (k, axis) in AXES_B.iter().enumerate() {
        for (prefix, h) in [
            ("kp_B", p.kp_b[k]),
            ("ki_B", p.ki_b[k]),
            ("kd_B", p.kd_b[k]),
        ] {
            let ok = v[h] >= 0.0 && v[h].is_finite();
            require(
                ok,
                &format!("{prefix}_{axis}"),
                "must be zero or positive and finite",
            )?;
        }
    }
    let max_b = v[p.integral_max_b];
    for (name, m) in [("integral_max_A", max_a), ("integral_max_B", max_b)] {
        require(m > 0.0, name, "must be positive (the anti-windup bound)")?;
    }
    require(
        tau_pre_min > 0.0 && tau_pre_min.is_finite(),
        "tau_pre_min",
        "must be positive: every cable stays taut",
    )?;
    require(
        tau_min <= tau_pre_min,
        "tau_min",
        "must not exceed tau_pre_min",
    )?;
    require(tau_max > tau_pre_min, "tau_max", "must exceed tau_pre_min")?;
    require(v[p.z_b_ref].is_finite(), "z_B_ref", "must be finite")?;
    let lookahead = v[p.ff_lookahead];
    require(
        (0.0..=0.1).contains(&lookahead),
        "ff_lookahead",
        "must be within 0..0.1 s",
    )?;
    let [hinf, ff, pi, fine, fine_ff] = p.enable.map(|h| v[h]);
    let fine_mass = v[p.fine_mass];
    require(
        fine_mass >= 0.0 && fine_mass.is_finite(),
        "m_ff_B",
        "must be zero or positive and finite",
    )?;
    let ff_yaw_filter = v[p.ff_yaw_filter];
    require(
        ff_yaw_filter >= 0.0 && ff_yaw_filter.is_finite(),
        "ff_yaw_filter",
        "must be zero or positive and finite",
    )?;
    let prior_sd = v[p.anchor_prior_sd];
    require(
        prior_sd > 0.0 && prior_sd.is_finite(),
        "anchor_prior_sd",
        "must be positive and finite",
    )?;
    let fine_damping = v[p.fine_damping];
    require(
        fine_damping >= 0.0 && fine_damping.is_finite(),
        "f_p_ff_B",
        "must be zero or positive and finite",
    )?;
    Ok(Checked {
        settings: Settings {
            hinf,
            ff,
            pi,
            fine,
            fine_ff,
            fine_mass,
            ff_lookahead: lookahead,
            ff_gain: v[p.ff_gain],
            tau_pre_min,
            tau_limits: [tau_min, tau_max],
            z_ref: v[p.z_b_ref],
            kd_b: p.kd_b.map(|h| v[h]),
            fine_sampled: v[p.fine_sampled],
            fine_damping,
            fine_dynamics: v[p.fine_dynamics],
            identify_anchors: v[p.identify_anchors],
            ff_yaw_filter,
        },
        anchors: AnchorEstimate::new(prior_sd),
        coarse_pi: Pi::new(
            SVector::from_element(kp_a),
            SVector::from_element(ki_a),
            max_a,
        ),
        fine_pi: Pi::new(
            SVector::from_fn(|k, _| v[p.kp_b[k]]),
            SVector::from_fn(|k, _| v[p.ki_b[k]]),
            max_b,
        ),
    })
}
