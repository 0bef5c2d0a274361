//! The fine stage as an FMI model: SPEC 7's variable names over the platform physics.
//!
//! Each step reads the base pose (the coarse stage's outputs), places the base points h_A/2
//! under the unit's centre of mass (3-42), takes the base velocity as the backward difference
//! of those points over the last communication step (zero on the first step; constant within
//! the step: the FMU sees poses only), and integrates the plate with the leg forces held.

use fmi_export::{Context, Declare, Model, ModelError, ModelInfo, Outcome, Values};
use nalgebra::{Vector3, Vector6};
use printer_physics::platform::{base_points, nominal_plate_pose, relative_pose, BasePose};
use printer_physics::platform_dynamics::{leg_rates, legs, Base};
use serde::{Deserialize, Serialize};

use crate::integrate::{advance_driven, State};
use crate::params::{Params, ParamsRefs};
use crate::stroke::stroke_exceeded;
use crate::vars::{Inputs, InputsRefs, Outputs, OutputsRefs};

/// The fine-stage plant model: variable handles and the plate's state.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FineStage {
    inputs: InputsRefs,
    outputs: OutputsRefs,
    params_ref: ParamsRefs,
    params: Params,
    q: [f64; 6],
    qd: [f64; 6],
    /// Base points at the start of the previous step and its length, for the backward difference.
    previous_base: Option<([[f64; 3]; 6], f64)>,
    base_velocity: [[f64; 3]; 6],
    exceeded: bool,
    /// Forces the legs' motors deliver now (N).
    delivered: [f64; 6],
    /// A leg's force limit cut in during the last step.
    limited: bool,
}

fn to_arrays(p: &[Vector3<f64>; 6]) -> [[f64; 3]; 6] {
    p.map(|v| [v.x, v.y, v.z])
}

/// The base pose the inputs give.
fn base(u: &Inputs) -> BasePose {
    let b = u.base_pose;
    BasePose {
        position: Vector3::new(b[0], b[1], b[2]),
        phi: b[3],
        theta: b[4],
        psi: b[5],
    }
}

impl Model for FineStage {
    const INFO: ModelInfo = ModelInfo::new(
        "FineStage",
        env!("CARGO_PKG_VERSION"),
        "Fine stage of the dual-stage 3D concrete printer: a six-legged Stewart-Gough \
                      platform under the printing unit, force-controlled legs, plate B carries the nozzle",
    );

    fn declare(d: &mut Declare) -> Self {
        FineStage {
            inputs: d.group::<Inputs>(),
            outputs: d.group::<Outputs>(),
            params_ref: d.group::<Params>(),
            params: Params::default(),
            q: [0.0; 6],
            qd: [0.0; 6],
            previous_base: None,
            base_velocity: [[0.0; 3]; 6],
            exceeded: false,
            delivered: [0.0; 6],
            limited: false,
        }
    }

    fn initialize(&mut self, _start: f64, v: &mut Values, _cx: &mut Context) -> Outcome {
        let params = v.read(&self.params_ref)?;
        params
            .validate()
            .map_err(|e| ModelError::invalid_parameter(e.name, e.why))?;
        self.params = params;
        self.q = nominal_plate_pose(&params.geometry, &base(&v.read(&self.inputs)?)).into();
        self.qd = [0.0; 6];
        self.previous_base = None;
        self.base_velocity = [[0.0; 3]; 6];
        self.exceeded = false;
        // The legs start delivering what the master set: the forces that hold the plate.
        self.delivered = v.read(&self.inputs)?.force;
        self.limited = false;
        Ok(())
    }

    fn outputs(&mut self, time: f64, v: &mut Values, _cx: &mut Context) -> Outcome {
        let geometry = &self.params.geometry;
        let pose = base(&v.read(&self.inputs)?);
        let a = base_points(geometry, &pose);
        let (q, qd) = (Vector6::from(self.q), Vector6::from(self.qd));
        let legs = legs(&self.params.plant(), &a, &q);
        let lengths = legs.lengths;
        let base = Base {
            points: a,
            velocities: self.base_velocity.map(Vector3::from),
        };
        let rates = leg_rates(&legs, &base, &qd);
        let relative = relative_pose(geometry, &pose, &q);
        let out = Outputs {
            pose: q.into(),
            rate: qd.into(),
            leg_length: lengths,
            leg_velocity: rates.into(),
            stroke_exceeded: stroke_exceeded(&self.params, &lengths, &relative),
            clock: time,
            leg_force: self.delivered,
            leg_limited: self.limited,
        };
        v.write(&self.outputs, &out);
        Ok(())
    }

    fn step(&mut self, time: f64, h: f64, v: &mut Values, cx: &mut Context) -> Outcome {
        let u = v.read(&self.inputs)?;
        let geometry = &self.params.geometry;
        let pose = base(&u);
        let a = base_points(geometry, &pose);
        let now = to_arrays(&a);
        if let Some((before, dt)) = self.previous_base {
            self.base_velocity =
                std::array::from_fn(|i| std::array::from_fn(|k| (now[i][k] - before[i][k]) / dt));
        }
        self.previous_base = Some((now, h));
        let base = Base {
            points: a,
            velocities: self.base_velocity.map(Vector3::from),
        };
        let f = Vector6::from(u.force);
        let state = State {
            q: Vector6::from(self.q),
            qd: Vector6::from(self.qd),
        };
        let mut delivered = Vector6::from(self.delivered);
        let (next, limited) = advance_driven(
            &self.params.plant(),
            &base,
            (&self.params.leg_drive(), &mut delivered),
            &f,
            &state,
            h,
            self.params.max_substep,
        )
        .map_err(ModelError::new)?;
        if limited && !self.limited {
            cx.warning(format_args!(
                "fine stage: a leg force reached leg_f_max = {} N between t = {time} s and {} s; output leg_limited is set while it lasts",
                self.params.leg_f_max,
                time + h
            ));
        }
        self.limited = limited;
        self.delivered = delivered.into();
        if !(next.q.iter().chain(next.qd.iter()).all(|x| x.is_finite())) {
            return Err(ModelError::new(
                "fine stage: the plate state is no longer finite",
            ));
        }
        self.q = next.q.into();
        self.qd = next.qd.into();
        let lengths =
            printer_physics::platform::legs(&a, &geometry.plate_points_local(), &next.q).lengths;
        let exceeded = stroke_exceeded(
            &self.params,
            &lengths,
            &relative_pose(geometry, &pose, &next.q),
        );
        if exceeded && !self.exceeded {
            cx.warning(format_args!(
                "fine stage: stroke exceeded at t = {:.4} s (legs {:.4?} m, limits {}..{} m, plate range +-0.1 m / +-10 deg)",
                time + h,
                lengths,
                self.params.leg_length_min,
                self.params.leg_length_max
            ));
        }
        self.exceeded = exceeded;
        Ok(())
    }
}
