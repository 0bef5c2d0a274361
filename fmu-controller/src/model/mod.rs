//! The controller as an FMI model ([`Controller`]) on the `fmi-export` layer: a digital
//! controller that samples, computes and applies.
//!
//! At the start of each step, t, it samples the instruments' frame shown at t (keeping the
//! last two frames makes that the same frame under any master order, [`crate::estimate`]),
//! advances its integrators and the H-infinity state with the errors of the commands that act
//! from t, updates its estimator, and computes the commands for t + h from the plant it
//! predicts for t + h: those are its outputs after the step, and they act from t + h. No
//! output depends on an input of the same instant, so a Jacobi master and a Gauss-Seidel
//! master in either order give it the same inputs at the same instants. Before the first
//! step the outputs are the commands for the start, computed from the frame shown then.
//!
//! Nothing here allocates per step (the reference and the laws are fixed-size; the
//! H-infinity buffers are allocated at initialization); only the first report of a limited
//! command formats a log message.

mod laws;
mod params;
mod setup;
mod vars;

use fmi_export::{Context, Declare, Model, ModelError, ModelInfo, Outcome, Values};
use nalgebra::{Vector3, Vector6};
use printer_physics::rotation::q_a;
use serde::{Deserialize, Serialize};

use crate::anchors::{AnchorEstimate, CableReading};
use crate::estimate::{Estimator, Frame, Frames, Motion};
use crate::fine::base_pose;
use crate::hinf::{self, Hinf};
use crate::nominal::Nominal;
use crate::pi::Pi;
pub use laws::LawError;
use laws::{Commands, Laws, Measured, Settings};
use params::Params;
use printer_physics::platform::base_points;
use setup::{Checked, Reference};
use vars::{AnchorOffset, Calculated, Outputs, Vars};

/// The commands that act from `time`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Issued {
    /// When they start to act \[s\].
    time: f64,
    /// Coarse error (x_ref - x_A, y_ref - y_A) they were computed from \[m\].
    coarse_error: nalgebra::Vector2<f64>,
    /// Plate error q_ref - q_B they were computed from.
    plate_error: Vector6<f64>,
    /// The torque sum was limited.
    saturated: bool,
    /// What the outputs show.
    outputs: Outputs,
}

/// The controller FMU's model: handles, settings, reference, estimator and controller states.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Controller {
    vars: Vars,
    settings: Settings,
    reference: Reference,
    coarse_pi: Pi<2>,
    fine_pi: Pi<6>,
    hinf: Option<Hinf>,
    /// When the reference leaves the track's start (the start time plus `start_delay`) \[s\].
    track_start: f64,
    /// The last two frames of readings.
    frames: Frames,
    /// The plant as estimated from the frames sampled so far.
    estimator: Option<Estimator>,
    /// Time stamp of the newest load-cell sample the anchors' identification used \[s\].
    anchors_stamp: f64,
    /// The commands that act now.
    issued: Option<Issued>,
    /// A step was taken: the outputs are the commands it computed.
    stepped: bool,
    /// A limited torque command has been reported in the log.
    reported: bool,
    /// The anchors as identified so far (nominal unless `identify_anchors`).
    anchors: AnchorEstimate,
    /// What the identification starts from.
    anchors_prior: AnchorEstimate,
    /// The unit's estimated yaw psi_A low-pass filtered over `ff_yaw_filter` \[rad\]: the pose
    /// the feed-forward spans the cables at ([`crate::feedforward`]).
    yaw: f64,
    /// Constant (the nominal plant): rebuilt rather than stored in snapshots.
    #[serde(skip)]
    nominal: Nominal,
}

/// Where the controller sends the unit and the plate: the reference track, level, the unit at
/// its start height and the plate at the nozzle's.
#[derive(Clone, Copy)]
struct Targets<'a> {
    reference: &'a Reference,
    start: f64,
    z_unit: f64,
    z_plate: f64,
}

impl<'a> Targets<'a> {
    fn new(reference: &'a Reference, start: f64, nominal: &Nominal, settings: &Settings) -> Self {
        Targets {
            reference,
            start,
            z_unit: nominal.z_a,
            z_plate: settings.z_ref,
        }
    }

    fn unit(&self, time: f64) -> Motion<6> {
        let s = self.reference.trajectory().sample(time - self.start);
        let pose = [s.pos.x, s.pos.y, self.z_unit, 0.0, 0.0, 0.0];
        (pose, [s.vel.x, s.vel.y, 0.0, 0.0, 0.0, 0.0])
    }

    fn plate(&self, time: f64) -> Motion<6> {
        let (mut pose, rate) = self.unit(time);
        pose[2] = self.z_plate;
        (pose, rate)
    }
}

impl Controller {
    fn targets(&self) -> Targets<'_> {
        Targets::new(
            &self.reference,
            self.track_start,
            &self.nominal,
            &self.settings,
        )
    }

    fn unit_reference(&self, time: f64) -> Motion<6> {
        self.targets().unit(time)
    }

    fn estimator(&self) -> Result<&Estimator, ModelError> {
        self.estimator
            .as_ref()
            .ok_or_else(|| ModelError::new("the controller has sampled no readings yet"))
    }

    /// The plant at `time` as the estimator predicts it.
    fn predicted(&self, time: f64, h: f64) -> Result<Measured, ModelError> {
        let e = self.estimator()?;
        let (unit, _) = e.unit(time, self.unit_reference(time));
        let (plate, plate_rate) = e.plate(time, self.targets().plate(time));
        let (drum_angle, drum_rate) = e.drums(time);
        let points = |u: &[f64; 6]| {
            let pose = base_pose(Vector3::new(u[0], u[1], u[2]), u[3], u[4], u[5]);
            base_points(&self.nominal.platform, &pose)
        };
        let before = time - h;
        let (earlier, _) = e.unit(before, self.unit_reference(before));
        let (now, then) = (points(&unit), points(&earlier));
        Ok(Measured {
            position: Vector3::new(unit[0], unit[1], unit[2]),
            angles: [unit[3], unit[4], unit[5]],
            drum_angle,
            drum_rate,
            tension: e.tensions().values,
            plate: Vector6::from(plate),
            plate_rate: Vector6::from(plate_rate),
            base_rate: std::array::from_fn(|i| (now[i] - then[i]) / h),
        })
    }

    /// Feeds the frame to the estimator (starting it on the first) and the anchors'
    /// identification (with the cables as the estimator sees them when the load cells read).
    fn sample(&mut self, frame: &Frame) {
        let targets = Targets::new(
            &self.reference,
            self.track_start,
            &self.nominal,
            &self.settings,
        );
        let unit = |t| targets.unit(t);
        let plate = |t| targets.plate(t);
        match &mut self.estimator {
            Some(e) => e.observe(frame, unit, plate),
            None => {
                let e = Estimator::new(self.settings.bandwidths, frame, unit, plate);
                self.estimator = Some(e);
            }
        }
        let Some(e) = &self.estimator else { return };
        let cells = *e.tensions();
        if self.settings.identify_anchors && cells.stamp > self.anchors_stamp {
            let (u, _) = e.unit(cells.stamp, self.unit_reference(cells.stamp));
            let reading = CableReading {
                position: Vector3::new(u[0], u[1], u[2]),
                rotation: q_a(u[3], u[4], u[5]),
                drum_angle: e.drums(cells.stamp).0,
                tension: cells.values,
            };
            self.anchors.update(&self.nominal, &reading);
            self.anchors_stamp = cells.stamp;
        }
    }

    /// The commands that act from `time` (the last sample is `h` earlier, or now at the start).
    fn compute(&mut self, time: f64, h: f64, cx: &mut Context) -> Result<Issued, ModelError> {
        let m = self.predicted(time, h)?;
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
        let c = laws
            .evaluate(time - self.track_start, &m)
            .map_err(ModelError::new)?;
        self.report(time, &c, cx);
        Ok(self.issue(time, &c))
    }

    fn issue(&self, time: f64, c: &Commands) -> Issued {
        let [tau_pre, tau_ff, tau_pi, tau_hinf] = c.terms.map(Into::into);
        Issued {
            time,
            coarse_error: c.coarse_error,
            plate_error: c.plate_error,
            saturated: c.saturated,
            outputs: Outputs {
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
                printing: (0.0..=self.reference.trajectory().duration())
                    .contains(&(time - self.track_start)),
            },
        }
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

impl Model for Controller {
    const INFO: ModelInfo = ModelInfo::new(
        "Controller",
        env!("CARGO_PKG_VERSION"),
        "Controller of the dual-stage 3D concrete printer: reference tracks, \
                      pre-tension, H-infinity, feed-forward and PI for the cable-driven coarse \
                      stage, task-space PI for the Stewart-Gough fine stage, an estimator of \
                      the plant from its instruments",
    );

    fn declare(d: &mut Declare) -> Self {
        let defaults = Checked::new(&Params::default());
        Controller {
            vars: Vars::declare(d),
            settings: defaults.settings,
            reference: Reference::default(),
            coarse_pi: defaults.coarse_pi,
            fine_pi: defaults.fine_pi,
            hinf: None,
            track_start: 0.0,
            frames: Frames::default(),
            estimator: None,
            anchors_stamp: f64::NEG_INFINITY,
            issued: None,
            stepped: false,
            reported: false,
            anchors: defaults.anchors,
            anchors_prior: defaults.anchors,
            yaw: 0.0,
            nominal: Nominal::default(),
        }
    }

    fn initialize(&mut self, start: f64, v: &mut Values, cx: &mut Context) -> Outcome {
        let p: Params = v.read(&self.vars.params)?;
        let checked = setup::check_parameters(&p)?;
        self.reference = Reference::new(&p.trajectory, p.speed)?;
        let track_duration = self.reference.trajectory().duration();
        v.write(&self.vars.calculated, &Calculated { track_duration });
        self.settings = checked.settings;
        self.coarse_pi = checked.coarse_pi;
        self.fine_pi = checked.fine_pi;
        self.anchors = checked.anchors;
        self.anchors_prior = checked.anchors;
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
        self.track_start = start + p.start_delay;
        self.frames = Frames::default();
        self.estimator = None;
        self.anchors_stamp = f64::NEG_INFINITY;
        self.issued = None;
        self.stepped = false;
        self.reported = false;
        Ok(())
    }

    fn outputs(&mut self, time: f64, v: &mut Values, cx: &mut Context) -> Outcome {
        if !self.stepped {
            // The commands for the start, from the frame shown now: sampled afresh whenever
            // the master sets the readings again before the first step.
            let frame = v.read(&self.vars.inputs)?.frame();
            self.estimator = None;
            self.anchors = self.anchors_prior;
            self.anchors_stamp = f64::NEG_INFINITY;
            self.sample(&frame);
            if let Some(e) = &self.estimator {
                // The yaw filter starts where the unit is: its start equilibrium turns it a
                // little when the anchors are misaligned.
                self.yaw = e.unit(time, self.unit_reference(time)).0[5];
            }
            self.issued = Some(self.compute(time, Self::INFO.default_step, cx)?);
        }
        if let Some(i) = &self.issued {
            v.write(&self.vars.outputs, &i.outputs);
        }
        Ok(())
    }

    fn step(&mut self, time: f64, h: f64, v: &mut Values, cx: &mut Context) -> Outcome {
        self.frames.push(v.read(&self.vars.inputs)?.frame());
        let issued = self
            .issued
            .ok_or_else(|| ModelError::new("the controller has issued no commands yet"))?;
        if self.settings.pi {
            self.coarse_pi
                .advance(&issued.coarse_error, h, issued.saturated);
        }
        if let Some(k) = self.hinf.as_mut() {
            k.advance(&issued.coarse_error, h)
                .map_err(ModelError::new)?;
        }
        if self.settings.fine {
            self.fine_pi.advance(&issued.plate_error, h, false);
        }
        if let Some(frame) = self.frames.as_of(time).copied() {
            self.sample(&frame);
        }
        let filter = self.settings.ff_yaw_filter;
        if filter > 0.0 {
            let yaw = self.estimator()?.unit(time, self.unit_reference(time)).0[5];
            self.yaw += (h / filter).min(1.0) * (yaw - self.yaw);
        }
        self.issued = Some(self.compute(time + h, h, cx)?);
        self.stepped = true;
        Ok(())
    }
}
