//! The coarse stage as an FMI model: SPEC 7's variable names over the plant physics.
//!
//! Initialization validates the parameters (naming the bad one), builds the plant and puts it
//! in the pre-tension equilibrium of the start pose, so the torques `tau_eq_1..4` (2000 N m at
//! the origin) hold it at rest. Each step integrates with RK4 sub-steps of at most
//! `internal_step`, the torques held over the step and the wind force a function of time.
//! A cable that goes slack at any sub-step sets `slack` for that step and logs one warning per
//! event (on entering; a cable that is taut again re-arms its warning); the slack cable carries
//! no force and the simulation goes on.

use fmi_export::{Context, Declare, Model, ModelError, ModelInfo, Outcome, Values};
use serde::{Deserialize, Serialize};

use printer_physics::catenary;

use crate::dynamics::{evaluate, Inputs, State, DEF, DRUM, N, VEL};
use crate::integrate;
use crate::motor::Motors;
use crate::params::{Params, ParamsRefs, WindMode};
use crate::plant::Plant;
use crate::setup::{setup, SetupError};
use crate::vars::{self, Equilibrium, EquilibriumRefs, InputsRefs, Outputs, OutputsRefs};
use crate::wind::{self, Turbulence};

/// The coarse-stage plant model: variable handles and state.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CoarseStage {
    inputs: InputsRefs,
    outputs: OutputsRefs,
    equilibrium: EquilibriumRefs,
    params: ParamsRefs,
    run: Option<Run>,
}

/// Everything that exists once initialized.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Run {
    params: Params,
    plant: Plant,
    state: [f64; N],
    turbulence: Turbulence,
    /// Slack seen during the last step, per cable.
    slack_seen: [bool; 4],
    /// Warning already given for the current slack event, per cable.
    warned: [bool; 4],
    /// The drum motors' drives.
    motors: Motors,
    /// The torques they deliver now (N m).
    delivered: [f64; 4],
    /// A motor limit cut in during the last step.
    motor_limited: bool,
    /// Warning already given for the current event of a motor at its limit.
    motor_warned: bool,
}

/// The sub-step length the motors' speed limiter is tuned for: that of a 5 ms step.
fn h_sub(p: &Params) -> f64 {
    let h = CoarseStage::INFO.default_step;
    h / printer_physics::integrate::substeps(h, p.internal_step) as f64
}

impl CoarseStage {
    fn run(&self) -> Result<&Run, ModelError> {
        self.run
            .as_ref()
            .ok_or_else(|| ModelError::new("the coarse stage is not initialized"))
    }

    /// Wind force at `time` for the inputs `u` (N).
    fn wind_force(run: &mut Run, u: &vars::Inputs, time: f64) -> [f64; 2] {
        match run.params.wind_mode {
            WindMode::Off => [0.0; 2],
            WindMode::Model => wind::force(
                run.plant.drag,
                run.turbulence.speed(time),
                run.params.wind_direction_mean,
            ),
            WindMode::External => wind::force(run.plant.drag, u.wind_speed, u.wind_direction),
        }
    }
}

impl Model for CoarseStage {
    const INFO: ModelInfo = ModelInfo::new(
        "CoarseStage",
        env!("CARGO_PKG_VERSION"),
        "Coarse stage of the dual-stage 3D concrete printer: printing unit on a crane and four sagging cables wound on torque-driven drums, with wind, misalignment and support deflection (thesis 3-3, 4-4)",
    );

    fn declare(d: &mut Declare) -> Self {
        CoarseStage {
            inputs: d.group::<vars::Inputs>(),
            outputs: d.group::<Outputs>(),
            equilibrium: d.group::<Equilibrium>(),
            params: d.group::<Params>(),
            run: None,
        }
    }

    fn initialize(&mut self, start_time: f64, v: &mut Values, _cx: &mut Context) -> Outcome {
        self.run = None;
        let params = v.read(&self.params)?;
        let s = setup(&params).map_err(|e| match e {
            // "parameter r_m = 0: must be positive and finite"
            SetupError::Param(p) => ModelError::new(p),
            other => ModelError::new(other),
        })?;
        let equilibrium = Equilibrium {
            tau_eq: s.equilibrium.tau,
            tension_eq: s.equilibrium.tension,
        };
        v.write(&self.equilibrium, &equilibrium);
        let turbulence = Turbulence::new(
            params.wind_seed,
            params.wind_mean,
            params.wind_std,
            params.wind_length_scale,
            start_time,
        );
        let dt = h_sub(&params);
        self.run = Some(Run {
            motors: Motors::new(&params, dt),
            // The motors start holding the start equilibrium.
            delivered: s.equilibrium.tau,
            motor_limited: false,
            motor_warned: false,
            params,
            plant: s.plant,
            state: s.start.into(),
            turbulence,
            slack_seen: [false; 4],
            warned: [false; 4],
        });
        Ok(())
    }

    fn outputs(&mut self, time: f64, v: &mut Values, _cx: &mut Context) -> Outcome {
        let u = v.read(&self.inputs)?;
        let run = self
            .run
            .as_mut()
            .ok_or_else(|| ModelError::new("the coarse stage is not initialized"))?;
        let x = State::from(run.state);
        let wind = Self::wind_force(run, &u, time);
        let ev = evaluate(
            &run.plant,
            &x,
            &Inputs {
                tau: [0.0; 4],
                wind,
            },
        );
        let cable = run.plant.cable();
        let mut out = Outputs {
            pose: std::array::from_fn(|j| x[j]),
            rate: std::array::from_fn(|j| x[VEL + j]),
            f_wind: wind,
            wind_now: match run.params.wind_mode {
                WindMode::Off => 0.0,
                WindMode::Model => run.turbulence.speed(time),
                WindMode::External => u.wind_speed,
            },
            crane: ev.crane.tension,
            clock: time,
            motor_torque: run.delivered,
            motor_limited: run.motor_limited,
            ..Outputs::default()
        };
        for i in 0..4 {
            let c = &ev.cables[i];
            out.phi_m[i] = x[DRUM + i];
            out.omega_m[i] = x[VEL + DRUM + i];
            out.tension[i] = c.t;
            out.horizontal[i] = c.h;
            out.sag[i] = if c.slack {
                0.0
            } else {
                catenary::sag(c.h, c.length, &cable)
            };
            out.deflection[i] = x[DEF + i];
            out.slack |= c.slack || run.slack_seen[i];
        }
        v.write(&self.outputs, &out);
        Ok(())
    }

    fn step(&mut self, time: f64, h: f64, v: &mut Values, cx: &mut Context) -> Outcome {
        self.run()?;
        let u = v.read(&self.inputs)?;
        let tau = u.tau;
        for (i, t) in tau.iter().enumerate() {
            if !t.is_finite() {
                return Err(ModelError::new(format_args!(
                    "input tau_{} = {t} is not a finite number",
                    i + 1
                )));
            }
        }
        let run = self
            .run
            .as_mut()
            .ok_or_else(|| ModelError::new("the coarse stage is not initialized"))?;
        if run.params.wind_mode == WindMode::External
            && !(u.wind_speed.is_finite() && u.wind_direction.is_finite())
        {
            return Err(ModelError::new(
                "inputs wind_speed and wind_direction must be finite numbers",
            ));
        }
        let step = {
            let plant: &Plant = &run.plant;
            let mode = run.params.wind_mode;
            let dir_mean = run.params.wind_direction_mean;
            let external = wind::force(plant.drag, u.wind_speed, u.wind_direction);
            let turbulence = &mut run.turbulence;
            let mut wind = |t: f64| match mode {
                WindMode::Off => [0.0; 2],
                WindMode::Model => wind::force(plant.drag, turbulence.speed(t), dir_mean),
                WindMode::External => external,
            };
            integrate::advance_driven(
                plant,
                (&run.motors, &mut run.delivered),
                &State::from(run.state),
                tau,
                &mut wind,
                time,
                h,
                run.params.internal_step,
            )
        };
        let (y, seen) = (step.state, step.slack);
        if step.motor_limited && !run.motor_warned {
            cx.warning(format_args!(
                "a drum motor reached its torque, slew-rate or speed limit between t = {time} s and {} s (motor_tau_max = {} N m, motor_tau_rate_max = {} N m/s, motor_omega_max = {} rad/s); output motor_limited is set while it lasts",
                time + h,
                run.params.motor_tau_max,
                run.params.motor_tau_rate_max,
                run.params.motor_omega_max
            ));
        }
        run.motor_warned = step.motor_limited;
        run.motor_limited = step.motor_limited;
        if y.iter().any(|s| !s.is_finite()) {
            return Err(ModelError::new(format_args!(
                "the state became non-finite in the step from t = {time} s; the step is refused"
            )));
        }
        run.state = y.into();
        let end = evaluate(&run.plant, &y, &Inputs::zero());
        for (i, (&seen, cable)) in seen.iter().zip(&end.cables).enumerate() {
            if seen && !run.warned[i] {
                cx.warning(format_args!(
                    "cable {} went slack between t = {time} s and {} s (horizontal tension below slack_tension = {} N); it carries no force until taut again",
                    i + 1,
                    time + h,
                    run.params.slack_tension
                ));
                run.warned[i] = true;
            }
            // Taut over a whole step: the next slack event warns again.
            if !cable.slack && !seen {
                run.warned[i] = false;
            }
        }
        run.slack_seen = seen;
        Ok(())
    }
}
