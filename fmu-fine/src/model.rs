//! The fine stage as an FMI model: SPEC 7's variable names over the platform physics.
//!
//! Each step reads the base pose (the coarse stage's outputs), places the base points h_A/2
//! under the unit's centre of mass (3-42), takes the base velocity as the backward difference
//! of those points over the last communication step (zero on the first step; constant within
//! the step: the FMU sees poses only), and integrates the plate with the leg forces held.

use fmi_export::{BoolRef, Context, Declare, Model, ModelError, ModelInfo, RealRef, Values};
use nalgebra::{Vector3, Vector6};
use printer_physics::cable::NOMINAL_HEIGHT;
use printer_physics::interface::{PLATE_POSE, PLATE_RATE, UNIT_POSE};
use printer_physics::platform::{base_points, nominal_plate_pose, relative_pose, BasePose};
use printer_physics::platform_dynamics::{holding_forces, leg_rates, legs, Base};
use serde::{Deserialize, Serialize};

use crate::integrate::{advance, State};
use crate::params::Params;
use crate::stroke::stroke_exceeded;
use crate::vars::{declare_params, ParamRefs};

/// The fine-stage plant model: variable handles and the plate's state.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FineStage {
    base_pose: [RealRef; 6],
    force: [RealRef; 6],
    pose: [RealRef; 6],
    rate: [RealRef; 6],
    leg_length: [RealRef; 6],
    leg_velocity: [RealRef; 6],
    stroke: BoolRef,
    params_ref: ParamRefs,
    params: Params,
    q: [f64; 6],
    qd: [f64; 6],
    /// Base points at the start of the previous step and its length, for the backward difference.
    previous_base: Option<([[f64; 3]; 6], f64)>,
    base_velocity: [[f64; 3]; 6],
    exceeded: bool,
}

fn to_arrays(p: &[Vector3<f64>; 6]) -> [[f64; 3]; 6] {
    p.map(|v| [v.x, v.y, v.z])
}

impl FineStage {
    fn base(&self, v: &Values) -> BasePose {
        let b = self.base_pose.map(|h| v[h]);
        BasePose {
            position: Vector3::new(b[0], b[1], b[2]),
            phi: b[3],
            theta: b[4],
            psi: b[5],
        }
    }
}

/// Start values of the leg forces: the inverse-statics forces that hold the plate at its
/// nominal pose under the default base pose with the default parameters, so that a simulation
/// with every input at its default rests instead of falling through its stroke. Computed, not
/// typed in, so that they follow the defaults; the default geometry is far from singular
/// (tests/fmu.rs checks the rest), and zero forces are the fallback if it ever were.
fn default_leg_forces() -> [f64; 6] {
    let params = Params::default();
    let geometry = &params.geometry;
    let pose = BasePose::default();
    let nominal = nominal_plate_pose(geometry, &pose);
    holding_forces(&params.plant(), &base_points(geometry, &pose), &nominal)
        .map_or([0.0; 6], Into::into)
}

impl Model for FineStage {
    const INFO: ModelInfo = ModelInfo {
        model_name: "FineStage",
        model_identifier: "FineStage",
        description: "Fine stage of the dual-stage 3D concrete printer: a six-legged Stewart-Gough \
                      platform under the printing unit, force-controlled legs, plate B carries the nozzle",
        version: env!("CARGO_PKG_VERSION"),
        default_stop_time: 10.0,
        default_step: 0.005,
    };

    fn declare(d: &mut Declare) -> Self {
        let start = |n: &str| if n == "z_A" { NOMINAL_HEIGHT } else { 0.0 };
        let base_pose = UNIT_POSE.map(|(n, u, desc)| d.input_real(n, u, start(n), desc));
        let hold = default_leg_forces();
        let force = [1, 2, 3, 4, 5, 6].map(|i| {
            d.input_real(
                &format!("f_{i}"),
                "N",
                hold[i - 1],
                &format!(
                    "force of leg {i}, positive extends it; starts at the force that holds the \
                     plate at its nominal pose under the default base"
                ),
            )
        });
        let pose = PLATE_POSE.map(|(n, u, desc)| d.output_real(n, u, desc));
        let rate = PLATE_RATE.map(|(n, u, desc)| d.output_real(n, u, desc));
        let leg_length = [1, 2, 3, 4, 5, 6].map(|i| {
            d.output_real(
                &format!("leg_length_{i}"),
                "m",
                &format!("length of leg {i}, |A_i - B_i| (3-48)"),
            )
        });
        let leg_velocity = [1, 2, 3, 4, 5, 6].map(|i| {
            d.output_real(
                &format!("leg_velocity_{i}"),
                "m/s",
                &format!("extension rate of leg {i}, u . (dA/dt - dB/dt)"),
            )
        });
        let stroke = d.output_bool(
            "stroke_exceeded",
            "a leg is outside [leg_length_min, leg_length_max] or the plate outside +-0.1 m / +-10 deg of its nominal pose",
        );
        let params_ref = declare_params(d);
        FineStage {
            base_pose,
            force,
            pose,
            rate,
            leg_length,
            leg_velocity,
            stroke,
            params_ref,
            params: Params::default(),
            q: [0.0; 6],
            qd: [0.0; 6],
            previous_base: None,
            base_velocity: [[0.0; 3]; 6],
            exceeded: false,
        }
    }

    fn initialize(
        &mut self,
        _start: f64,
        v: &mut Values,
        _cx: &mut Context,
    ) -> Result<(), ModelError> {
        let params = self.params_ref.read(v);
        params
            .validate()
            .map_err(|e| ModelError::invalid_parameter(e.name, e.why))?;
        self.params = params;
        self.q = nominal_plate_pose(&params.geometry, &self.base(v)).into();
        self.qd = [0.0; 6];
        self.previous_base = None;
        self.base_velocity = [[0.0; 3]; 6];
        self.exceeded = false;
        Ok(())
    }

    fn outputs(&mut self, _time: f64, v: &mut Values, _cx: &mut Context) -> Result<(), ModelError> {
        let geometry = &self.params.geometry;
        let pose = self.base(v);
        let a = base_points(geometry, &pose);
        let (q, qd) = (Vector6::from(self.q), Vector6::from(self.qd));
        let legs = legs(&self.params.plant(), &a, &q);
        let lengths = legs.lengths;
        let base = Base {
            points: a,
            velocities: self.base_velocity.map(Vector3::from),
        };
        let rates = leg_rates(&legs, &base, &qd);
        for i in 0..6 {
            v[self.pose[i]] = q[i];
            v[self.rate[i]] = qd[i];
            v[self.leg_length[i]] = lengths[i];
            v[self.leg_velocity[i]] = rates[i];
        }
        let relative = relative_pose(geometry, &pose, &q);
        v[self.stroke] = stroke_exceeded(&self.params, &lengths, &relative);
        Ok(())
    }

    fn step(
        &mut self,
        time: f64,
        h: f64,
        v: &mut Values,
        cx: &mut Context,
    ) -> Result<(), ModelError> {
        let geometry = &self.params.geometry;
        let pose = self.base(v);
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
        let f = Vector6::from_fn(|i, _| v[self.force[i]]);
        let state = State {
            q: Vector6::from(self.q),
            qd: Vector6::from(self.qd),
        };
        let next = advance(
            &self.params.plant(),
            &base,
            &f,
            &state,
            h,
            self.params.max_substep,
        )
        .map_err(ModelError::new)?;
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
