//! The coarse stage as an FMI model: SPEC 7's variable names over the plant physics.
//!
//! Initialization validates the parameters (naming the bad one), builds the plant and puts it
//! in the pre-tension equilibrium of the start pose, so the torques `tau_eq_1..4` (2000 N m at
//! the origin) hold it at rest. Each step integrates with RK4 sub-steps of at most
//! `internal_step`, the torques held over the step and the wind force a function of time.
//! A cable that goes slack at any sub-step sets `slack` for that step and logs one warning per
//! event (on entering; a cable that is taut again re-arms its warning); the slack cable carries
//! no force and the simulation goes on.

use fmi_export::{BoolRef, Context, Declare, Model, ModelError, ModelInfo, RealRef, Values};
use printer_physics::interface::{UNIT_POSE, UNIT_RATE};
use serde::{Deserialize, Serialize};

use printer_physics::catenary;

use crate::dynamics::{evaluate, Inputs, State, DEF, DRUM, N, VEL};
use crate::integrate;
use crate::params::{Params, WindMode};
use crate::plant::Plant;
use crate::setup::{setup, SetupError};
use crate::vars::{declare_params, ParamRefs};
use crate::wind::{self, Turbulence};

/// The coarse-stage plant model: variable handles and state.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CoarseStage {
    tau: [RealRef; 4],
    wind_speed: RealRef,
    wind_direction: RealRef,
    pose: [RealRef; 6],
    rate: [RealRef; 6],
    phi_m: [RealRef; 4],
    omega_m: [RealRef; 4],
    tension: [RealRef; 4],
    horizontal: [RealRef; 4],
    sag: [RealRef; 4],
    deflection: [RealRef; 4],
    f_wind: [RealRef; 2],
    wind_now: RealRef,
    crane: RealRef,
    slack: BoolRef,
    tau_eq: [RealRef; 4],
    tension_eq: [RealRef; 4],
    params_ref: ParamRefs,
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
}

fn four(d: &mut Declare, name: &str, unit: &'static str, desc: &str) -> [RealRef; 4] {
    std::array::from_fn(|i| d.output_real(&format!("{name}_{}", i + 1), unit, desc))
}

impl CoarseStage {
    fn run(&self) -> Result<&Run, ModelError> {
        self.run
            .as_ref()
            .ok_or_else(|| ModelError::new("the coarse stage is not initialized"))
    }

    /// Wind force at `time` for the current inputs (N).
    fn wind_force(run: &mut Run, v: &Values, speed: RealRef, dir: RealRef, time: f64) -> [f64; 2] {
        match run.params.wind_mode {
            WindMode::Off => [0.0; 2],
            WindMode::Model => wind::force(
                run.plant.drag,
                run.turbulence.speed(time),
                run.params.wind_direction_mean,
            ),
            WindMode::External => wind::force(run.plant.drag, v[speed], v[dir]),
        }
    }
}

impl Model for CoarseStage {
    const INFO: ModelInfo = ModelInfo {
        model_name: "CoarseStage",
        model_identifier: "CoarseStage",
        description: "Coarse stage of the dual-stage 3D concrete printer: printing unit on a crane and four sagging cables wound on torque-driven drums, with wind, misalignment and support deflection (thesis 3-3, 4-4)",
        version: env!("CARGO_PKG_VERSION"),
        default_stop_time: 10.0,
        default_step: 0.005,
    };

    fn declare(d: &mut Declare) -> Self {
        let tau = std::array::from_fn(|i| {
            d.input_real(
                &format!("tau_{}", i + 1),
                "N.m",
                2000.0,
                "drum torque (3-6); positive winds cable in",
            )
        });
        let wind_speed = d.input_real(
            "wind_speed",
            "m/s",
            0.0,
            "wind speed, used when wind_mode = external",
        );
        let wind_direction = d.input_real(
            "wind_direction",
            "rad",
            0.0,
            "wind direction from +Y (4-10), (4-11), used when wind_mode = external",
        );
        let pose = UNIT_POSE.map(|(n, u, desc)| d.output_real(n, u, desc));
        let rate = UNIT_RATE.map(|(n, u, desc)| d.output_real(n, u, desc));
        let phi_m = four(
            d,
            "phi_m",
            "rad",
            "drum angle; cable length l = l_0 - r_m phi_m",
        );
        let omega_m = four(d, "omega_m", "rad/s", "drum angular velocity");
        let tension = four(
            d,
            "tension",
            "N",
            "cable tension at the drum, t_m of (3-6) (0 when slack)",
        );
        let horizontal = four(
            d,
            "H",
            "N",
            "horizontal cable tension of the catenary (3-13) (0 when slack)",
        );
        let sag = four(
            d,
            "sag",
            "m",
            "mid-span sag of the cable below its chord (3-9)",
        );
        let deflection = four(
            d,
            "deflection",
            "m",
            "support deflection of the anchor along its cable, towards the unit (0 when off)",
        );
        let f_wind = [
            d.output_real("F_wind_x", "N", "wind force x at the centre of mass (4-10)"),
            d.output_real("F_wind_y", "N", "wind force y at the centre of mass (4-11)"),
        ];
        for f in f_wind {
            d.depends(f, &[&wind_speed, &wind_direction]);
        }
        let wind_now = d.output_real(
            "wind_speed_actual",
            "m/s",
            "wind speed acting on the unit (model, input or 0)",
        );
        d.depends(wind_now, &[&wind_speed]);
        let crane = d.output_real("crane_tension", "N", "crane cable tension");
        let slack = d.output_bool(
            "slack",
            "a cable was slack during the last step (it then carries no force)",
        );
        let tau_eq = std::array::from_fn(|i| {
            d.calculated_parameter_real(
                &format!("tau_eq_{}", i + 1),
                "N.m",
                "drum torque of the start equilibrium (holds the unit at rest)",
            )
        });
        let tension_eq = std::array::from_fn(|i| {
            d.calculated_parameter_real(
                &format!("tension_eq_{}", i + 1),
                "N",
                "cable tension of the start equilibrium",
            )
        });
        let params_ref = declare_params(d);
        CoarseStage {
            tau,
            wind_speed,
            wind_direction,
            pose,
            rate,
            phi_m,
            omega_m,
            tension,
            horizontal,
            sag,
            deflection,
            f_wind,
            wind_now,
            crane,
            slack,
            tau_eq,
            tension_eq,
            params_ref,
            run: None,
        }
    }

    fn initialize(
        &mut self,
        start_time: f64,
        v: &mut Values,
        _cx: &mut Context,
    ) -> Result<(), ModelError> {
        self.run = None;
        let params = self.params_ref.read(v).map_err(ModelError::new)?;
        let s = setup(&params).map_err(|e| match e {
            // "parameter r_m = 0: must be positive and finite"
            SetupError::Param(p) => ModelError::new(p),
            other => ModelError::new(other),
        })?;
        for i in 0..4 {
            v[self.tau_eq[i]] = s.equilibrium.tau[i];
            v[self.tension_eq[i]] = s.equilibrium.tension[i];
        }
        let turbulence = Turbulence::new(
            params.wind_seed,
            params.wind_mean,
            params.wind_std,
            params.wind_length_scale,
            start_time,
        );
        self.run = Some(Run {
            params,
            plant: s.plant,
            state: s.start.into(),
            turbulence,
            slack_seen: [false; 4],
            warned: [false; 4],
        });
        Ok(())
    }

    fn outputs(&mut self, time: f64, v: &mut Values, _cx: &mut Context) -> Result<(), ModelError> {
        let (speed, dir) = (self.wind_speed, self.wind_direction);
        let run = self
            .run
            .as_mut()
            .ok_or_else(|| ModelError::new("the coarse stage is not initialized"))?;
        let x = State::from(run.state);
        let wind = Self::wind_force(run, v, speed, dir, time);
        let ev = evaluate(
            &run.plant,
            &x,
            &Inputs {
                tau: [0.0; 4],
                wind,
            },
        );
        for j in 0..6 {
            v[self.pose[j]] = x[j];
            v[self.rate[j]] = x[VEL + j];
        }
        let cable = run.plant.cable();
        let mut slack = false;
        for i in 0..4 {
            let c = &ev.cables[i];
            v[self.phi_m[i]] = x[DRUM + i];
            v[self.omega_m[i]] = x[VEL + DRUM + i];
            v[self.tension[i]] = c.t;
            v[self.horizontal[i]] = c.h;
            v[self.sag[i]] = if c.slack {
                0.0
            } else {
                catenary::sag(c.h, c.length, &cable)
            };
            v[self.deflection[i]] = x[DEF + i];
            slack |= c.slack || run.slack_seen[i];
        }
        v[self.f_wind[0]] = wind[0];
        v[self.f_wind[1]] = wind[1];
        v[self.wind_now] = match run.params.wind_mode {
            WindMode::Off => 0.0,
            WindMode::Model => run.turbulence.speed(time),
            WindMode::External => v[speed],
        };
        v[self.crane] = ev.crane.tension;
        v[self.slack] = slack;
        Ok(())
    }

    fn step(
        &mut self,
        time: f64,
        h: f64,
        v: &mut Values,
        cx: &mut Context,
    ) -> Result<(), ModelError> {
        self.run()?;
        let tau: [f64; 4] = self.tau.map(|r| v[r]);
        for (i, t) in tau.iter().enumerate() {
            if !t.is_finite() {
                return Err(ModelError::new(format_args!(
                    "input tau_{} = {t} is not a finite number",
                    i + 1
                )));
            }
        }
        let (speed, dir) = (self.wind_speed, self.wind_direction);
        let run = self
            .run
            .as_mut()
            .ok_or_else(|| ModelError::new("the coarse stage is not initialized"))?;
        if run.params.wind_mode == WindMode::External
            && !(v[speed].is_finite() && v[dir].is_finite())
        {
            return Err(ModelError::new(
                "inputs wind_speed and wind_direction must be finite numbers",
            ));
        }
        let step = {
            let plant: &Plant = &run.plant;
            let mode = run.params.wind_mode;
            let dir_mean = run.params.wind_direction_mean;
            let external = wind::force(plant.drag, v[speed], v[dir]);
            let turbulence = &mut run.turbulence;
            let mut wind = |t: f64| match mode {
                WindMode::Off => [0.0; 2],
                WindMode::Model => wind::force(plant.drag, turbulence.speed(t), dir_mean),
                WindMode::External => external,
            };
            integrate::advance(
                plant,
                &State::from(run.state),
                tau,
                &mut wind,
                time,
                h,
                run.params.internal_step,
            )
        };
        let (y, seen) = (step.state, step.slack);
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
