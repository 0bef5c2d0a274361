//! The controller as an FMI model ([`Controller`]) on the `fmi-export` layer.
//!
//! - `initialize` checks the parameters (naming the one at fault), builds the reference track,
//!   loads the H-infinity controller when asked, and resets the integrators;
//! - `outputs` computes every command from the inputs of the same instant (direct feedthrough,
//!   declared in the model structure) and the state, and keeps the plate error it used;
//! - `step` advances the PI integrals and the H-infinity state with the inputs held over the
//!   step; with `fine_pi_sampled` (the default) the fine PI integrates instead the plate error
//!   its last leg forces were computed from (`Issued`). Neither allocates (the reference and
//!   the laws are fixed-size; the H-infinity buffers are allocated at initialization); only
//!   the first report of a limited command formats a log message.

mod laws;
mod params;
mod setup;
mod vars;

use fmi_export::{Context, Declare, Model, ModelError, ModelInfo, Values};
use nalgebra::{Vector2, Vector3, Vector6};
use printer_physics::rotation::q_a;
use serde::{Deserialize, Serialize};

use crate::anchors::{AnchorEstimate, CableReading};
use crate::fine::base_pose;
use crate::hinf::{self, Hinf};
use crate::nominal::Nominal;
use crate::pi::Pi;
pub use laws::LawError;
use laws::{Commands, Laws, Measured, Settings};
use params::Params;
use printer_physics::platform::base_points;
use setup::{Checked, Reference};
use vars::{AnchorOffset, Calculated, Inputs, Outputs, Vars};

/// The plate error of the last `outputs` evaluation, the one the leg forces held over the next
/// step were computed from, with its time.
///
/// Why the fine PI (7-2) integrates this rather than the error of `step`'s own inputs: a
/// Gauss-Seidel master (the orchestrator's default) steps the plants first and sets their
/// outputs at t + h as the controller's inputs before calling `do_step(t)`, so the error of
/// those inputs is ref(t) - q_B(t + h) = e(t + h) - v h on a straight run at speed v. The
/// integral drives the mean of its input to zero, so the plate settles one step behind the
/// track, a lag of v h along it that neither K_I = 0 nor the Jacobi master has. Integrating
/// the issued error is the sampled-data PI I_(k+1) = I_k + K_I h e_k with e_k the error u_k
/// was computed from, which removes that lag (`fine_pi_sampled = false` restores the
/// previous behaviour; test `nozzle_order` compares them). Under a Jacobi master (libcosim's)
/// the outputs read at t come from the inputs of t - h, so the issued error is
/// ref(t) - q_B(t - h) and this variant leads by v h instead; the controller cannot tell the
/// two orders apart (the same calls in the same sequence), so the switch is the master's
/// user's to set.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Issued {
    /// Time of the evaluation \[s\].
    time: f64,
    /// q_ref - q_B of that evaluation.
    plate_error: Vector6<f64>,
}

/// The platform's base points A_i at the last two communication points the outputs were
/// evaluated at, for their velocities: the backward difference the fine plant also uses for
/// its leg damping (SPEC 3).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct BaseHistory {
    /// Time \[s\] and points of the newest.
    last: Option<(f64, [Vector3<f64>; 6])>,
    /// Time \[s\] and points of the one before.
    before: Option<(f64, [Vector3<f64>; 6])>,
}

impl BaseHistory {
    /// Records the points at `time`, replacing those of the same instant (outputs evaluated
    /// again after new inputs).
    fn record(&mut self, time: f64, points: [Vector3<f64>; 6]) {
        if let Some((t, _)) = self.last {
            if !same_instant(t, time) {
                self.before = self.last;
            }
        }
        self.last = Some((time, points));
    }

    /// dA_i/dt over the last two instants, zero before there are two.
    fn rates(&self) -> [Vector3<f64>; 6] {
        match (self.last, self.before) {
            (Some((t1, a1)), Some((t0, a0))) => {
                std::array::from_fn(|i| (a1[i] - a0[i]) / (t1 - t0))
            }
            _ => [Vector3::zeros(); 6],
        }
    }
}

/// The controller FMU's model: handles, settings, reference and controller states.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Controller {
    vars: Vars,
    settings: Settings,
    reference: Reference,
    coarse_pi: Pi<2>,
    fine_pi: Pi<6>,
    hinf: Option<Hinf>,
    start_time: f64,
    /// The last issued plate error, `None` before the first evaluation.
    issued: Option<Issued>,
    /// The measured base points of the last two instants.
    base: BaseHistory,
    /// A limited torque command has been reported in the log.
    reported: bool,
    /// The anchors as identified so far (nominal unless `identify_anchors`).
    anchors: AnchorEstimate,
    /// The unit's yaw psi_A low-pass filtered over `ff_yaw_filter` \[rad\]: the pose the
    /// feed-forward spans the cables at ([`crate::feedforward`]).
    yaw: f64,
    /// Constant (the nominal plant): rebuilt rather than stored in snapshots.
    #[serde(skip)]
    nominal: Nominal,
}

impl Controller {
    fn measured(&self, u: &Inputs) -> Measured {
        let p = u.pose;
        Measured {
            position: Vector3::new(p[0], p[1], p[2]),
            angles: [p[3], p[4], p[5]],
            drum_angle: u.drum_angle,
            drum_rate: u.drum_rate,
            tension: u.tension,
            wind: Vector2::from(u.wind),
            plate: Vector6::from(u.plate),
            plate_rate: Vector6::from(u.plate_rate),
            base_rate: self.base.rates(),
        }
    }

    fn commands(&self, time: f64, m: &Measured) -> Result<Commands, ModelError> {
        let identified;
        let nominal = if self.settings.identify_anchors {
            identified = self.anchors.apply(&self.nominal);
            &identified
        } else {
            &self.nominal
        };
        let laws = Laws {
            nominal,
            settings: &self.settings,
            trajectory: self.reference.trajectory(),
            coarse_pi: &self.coarse_pi,
            fine_pi: &self.fine_pi,
            hinf: self.hinf.as_ref(),
            yaw: self.yaw,
        };
        laws.evaluate(time - self.start_time, m)
            .map_err(ModelError::new)
    }

    /// Logs, once per run, a torque command at its limit.
    fn report(&mut self, time: f64, c: &Commands, cx: &mut Context) {
        if c.saturated && !self.reported {
            self.reported = true;
            let [lo, hi] = self.settings.tau_limits;
            let sum: nalgebra::Vector4<f64> = c.terms.iter().sum();
            cx.warning(format_args!(
                "controller: torque command limited to [{lo}, {hi}] N m at t = {time} s \
                 (unlimited {:?} N m); the PI integral is held while it lasts",
                sum.as_slice()
            ));
        }
    }
}

/// What the anchors' identification measures: the cables at the measured pose.
fn cable_reading(m: &Measured) -> CableReading {
    let [phi, theta, psi] = m.angles;
    CableReading {
        position: m.position,
        rotation: q_a(phi, theta, psi),
        drum_angle: m.drum_angle,
        tension: m.tension,
    }
}

/// Whether `a` and `b` \[s\] are the same communication point, to the tolerance `do_step`
/// checks its time with.
fn same_instant(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(1.0)
}

impl Model for Controller {
    const INFO: ModelInfo = ModelInfo {
        model_name: "Controller",
        model_identifier: "Controller",
        description: "Controller of the dual-stage 3D concrete printer: reference tracks, \
                      pre-tension, H-infinity, feed-forward and PI for the cable-driven coarse \
                      stage, task-space PI for the Stewart-Gough fine stage",
        version: env!("CARGO_PKG_VERSION"),
        default_stop_time: 10.0,
        default_step: 0.005,
    };

    fn declare(d: &mut Declare) -> Self {
        let defaults = Checked::new(&Params::default());
        Controller {
            vars: Vars::declare(d),
            settings: defaults.settings,
            reference: Reference::default(),
            coarse_pi: defaults.coarse_pi,
            fine_pi: defaults.fine_pi,
            hinf: None,
            start_time: 0.0,
            issued: None,
            base: BaseHistory::default(),
            reported: false,
            anchors: defaults.anchors,
            yaw: 0.0,
            nominal: Nominal::default(),
        }
    }

    fn initialize(
        &mut self,
        start: f64,
        v: &mut Values,
        cx: &mut Context,
    ) -> Result<(), ModelError> {
        let p: Params = v.read(&self.vars.params)?;
        let checked = setup::check_parameters(&p)?;
        self.reference = Reference::new(&p.trajectory, p.speed)?;
        let track_duration = self.reference.trajectory().duration();
        v.write(&self.vars.calculated, &Calculated { track_duration });
        self.settings = checked.settings;
        self.coarse_pi = checked.coarse_pi;
        self.fine_pi = checked.fine_pi;
        self.anchors = checked.anchors;
        self.yaw = 0.0;
        self.hinf = if self.settings.hinf {
            let bad = |e| ModelError::invalid_parameter("hinf_design", e);
            let choice: hinf::Choice = p.hinf_design.parse().map_err(bad)?;
            let k = hinf::load(&choice, cx.resources()).map_err(bad)?;
            cx.info(format_args!(
                "controller: H-infinity controller '{}' of order {} (gamma {}) loaded",
                p.hinf_design,
                k.order(),
                k.gamma()
            ));
            Some(k)
        } else {
            None
        };
        self.reference
            .check_pretension(&self.nominal, &self.settings, cx)
            .map_err(ModelError::new)?;
        self.start_time = start;
        self.issued = None;
        self.base = BaseHistory::default();
        self.reported = false;
        Ok(())
    }

    fn outputs(&mut self, time: f64, v: &mut Values, _cx: &mut Context) -> Result<(), ModelError> {
        let u = v.read(&self.vars.inputs)?;
        let m = self.measured(&u);
        if self.issued.is_none() && self.settings.ff_yaw_filter > 0.0 {
            // The filter starts where the unit is: its start equilibrium turns it a little
            // when the anchors are misaligned.
            self.yaw = m.angles[2];
        }
        if self.settings.identify_anchors && self.issued.is_none() {
            // The first command already spans the cables from measured anchors (without it,
            // a misaligned set-up starts with a kick of both stages).
            self.anchors.update(&self.nominal, &cable_reading(&m));
        }
        let [phi, theta, psi] = m.angles;
        let pose = base_pose(m.position, phi, theta, psi);
        self.base
            .record(time, base_points(&self.nominal.platform, &pose));
        // Measured again: the base points' rates include the instant just recorded.
        let c = self.commands(time, &self.measured(&u))?;
        self.issued = Some(Issued {
            time,
            plate_error: c.plate_error,
        });
        let [tau_pre, tau_ff, tau_pi, tau_hinf] = c.terms.map(Into::into);
        let out = Outputs {
            tau: c.tau.into(),
            force: c.force.into(),
            reference: [c.reference.pos.x, c.reference.pos.y],
            e_a: c.coarse_error.norm(),
            e_b: c.plate_error.fixed_rows::<2>(0).norm(),
            tau_pre,
            tau_ff,
            tau_pi,
            tau_hinf,
            anchor_offsets: self
                .anchors
                .offsets()
                .map(|d| AnchorOffset { dx: d.x, dy: d.y }),
        };
        v.write(&self.vars.outputs, &out);
        Ok(())
    }

    fn step(
        &mut self,
        time: f64,
        h: f64,
        v: &mut Values,
        cx: &mut Context,
    ) -> Result<(), ModelError> {
        let m = self.measured(&v.read(&self.vars.inputs)?);
        let c = self.commands(time, &m)?;
        self.report(time, &c, cx);
        if self.settings.pi {
            self.coarse_pi.advance(&c.coarse_error, h, c.saturated);
        }
        if let Some(k) = self.hinf.as_mut() {
            k.advance(&c.coarse_error, h).map_err(ModelError::new)?;
        }
        if self.settings.identify_anchors {
            self.anchors.update(&self.nominal, &cable_reading(&m));
        }
        let filter = self.settings.ff_yaw_filter;
        if filter > 0.0 {
            self.yaw += (h / filter).min(1.0) * (m.angles[2] - self.yaw);
        }
        if self.settings.fine {
            let error = match self.issued {
                Some(i) if self.settings.fine_sampled && same_instant(i.time, time) => {
                    i.plate_error
                }
                _ => c.plate_error,
            };
            self.fine_pi.advance(&error, h, false);
        }
        Ok(())
    }
}
