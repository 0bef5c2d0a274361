//! The Sensors FMU: the true plant signals in, the instruments' readings out.
//!
//! The plants' signals reach the instruments stamped with the plants' clocks (`time_A`,
//! `time_B`), so each instrument keeps a true history of what it samples whatever order a
//! master steps the FMUs in: a Gauss-Seidel master that steps the plants first hands over
//! their outputs at t + h before this FMU steps from t, a Jacobi master those at t. With a
//! latency of at least one communication step the readings are then the same under either;
//! with less, a Jacobi master cannot give the instrument the plant's newest instant, and it
//! shows the newest sample the history reaches.
//!
//! The readings are computed when the outputs are read, from the history recorded at every
//! set of inputs; a step only records. With `ideal` every output is its input.

use fmi_export::{Context, Declare, Model, ModelError, ModelInfo, Outcome, Values};
use serde::{Deserialize, Serialize};

use crate::instrument::{ComponentError, Instrument, Timing};
use crate::params::{Params, ParamsRefs};
use crate::vars::{Inputs, InputsRefs, Outputs, OutputsRefs};

/// The smallest communication step the histories are sized for without allocating (s).
const SMALLEST_STEP: f64 = 1e-3;

/// The Sensors FMU's model.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Sensors {
    inputs: InputsRefs,
    outputs: OutputsRefs,
    params: ParamsRefs,
    run: Option<Run>,
}

/// The instruments, once initialized.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Run {
    params: Params,
    unit: Instrument,
    plate: Instrument,
    drums: Instrument,
    cells: Instrument,
}

/// Channels of the instruments' random streams under one seed.
#[derive(Clone, Copy)]
enum Channel {
    UnitTracker = 1,
    PlateTracker = 2,
    Encoders = 3,
    LoadCells = 4,
}

impl Run {
    fn new(p: &Params, t0: f64) -> Self {
        let instrument = |timing: Timing, errors: Vec<ComponentError>, channel: Channel| {
            let span = timing.latency + 2.0 / timing.rate;
            let capacity = (span / SMALLEST_STEP).ceil() as usize + 4;
            Instrument::new(timing, errors, p.sensor_seed, channel as u64, t0, capacity)
        };
        let pose = || {
            let position = ComponentError::noise(p.tracker_noise);
            let angle = ComponentError::noise(p.tracker_angle_noise);
            vec![position, position, position, angle, angle, angle]
        };
        let tracker = Timing {
            dropout: p.tracker_dropout,
            dropout_length: p.tracker_dropout_length as u32,
            ..Timing::every(p.tracker_rate, p.tracker_latency)
        };
        let encoder = ComponentError {
            noise: 0.0,
            bias: 0.0,
            quantum: std::f64::consts::TAU / f64::from(p.encoder_counts),
        };
        let cell = ComponentError {
            noise: p.loadcell_noise,
            bias: p.loadcell_bias,
            quantum: 0.0,
        };
        Run {
            params: p.clone(),
            unit: instrument(tracker, pose(), Channel::UnitTracker),
            plate: instrument(tracker, pose(), Channel::PlateTracker),
            drums: instrument(
                Timing::every(p.encoder_rate, p.encoder_latency),
                vec![encoder; 4],
                Channel::Encoders,
            ),
            cells: instrument(
                Timing::every(p.loadcell_rate, p.loadcell_latency),
                vec![cell; 4],
                Channel::LoadCells,
            ),
        }
    }

    /// Records the signals, stamped with the plants' clocks or with `own`.
    fn record(&mut self, u: &Inputs, own: f64) {
        let (a, b) = if self.params.use_plant_clocks {
            (u.clock_a, u.clock_b)
        } else {
            (own, own)
        };
        self.unit.record(a, &u.unit);
        self.drums.record(a, &u.drum);
        self.cells.record(a, &u.tension);
        self.plate.record(b, &u.plate);
    }

    fn read(&mut self, now: f64) -> Outputs {
        let mut out = Outputs {
            frame_time: now,
            ..Outputs::default()
        };
        let (stamp, v, valid) = self.unit.read(now);
        (out.unit_stamp, out.unit_valid) = (stamp, valid);
        out.unit.copy_from_slice(v);
        let (stamp, v, valid) = self.plate.read(now);
        (out.plate_stamp, out.plate_valid) = (stamp, valid);
        out.plate.copy_from_slice(v);
        let (stamp, v, _) = self.drums.read(now);
        out.drum_stamp = stamp;
        out.drum.copy_from_slice(v);
        let (stamp, v, _) = self.cells.read(now);
        out.tension_stamp = stamp;
        out.tension.copy_from_slice(v);
        out
    }
}

/// The inputs passed through: what ideal instruments report.
fn ideal(u: &Inputs, now: f64) -> Outputs {
    Outputs {
        unit: u.unit,
        unit_stamp: now,
        unit_valid: true,
        plate: u.plate,
        plate_stamp: now,
        plate_valid: true,
        drum: u.drum,
        drum_stamp: now,
        tension: u.tension,
        tension_stamp: now,
        frame_time: now,
    }
}

impl Sensors {
    fn run_mut(&mut self) -> Result<&mut Run, ModelError> {
        self.run
            .as_mut()
            .ok_or_else(|| ModelError::new("the instruments are not initialized"))
    }
}

impl Model for Sensors {
    const INFO: ModelInfo = ModelInfo::new(
        "Sensors",
        env!("CARGO_PKG_VERSION"),
        "Instruments of the dual-stage 3D concrete printer: laser trackers with 6-DoF probes on the platform and on the unit, drum encoders and load cells, with seeded noise, sample rates, latency, quantization and dropouts",
    );

    fn declare(d: &mut Declare) -> Self {
        Sensors {
            inputs: d.group::<Inputs>(),
            outputs: d.group::<Outputs>(),
            params: d.group::<Params>(),
            run: None,
        }
    }

    fn initialize(&mut self, start: f64, v: &mut Values, _cx: &mut Context) -> Outcome {
        let params = v.read(&self.params)?;
        params.validate().map_err(|e| {
            ModelError::invalid_parameter(e.name, format_args!("{} ({})", e.why, e.value))
        })?;
        let mut run = Run::new(&params, start);
        run.record(&v.read(&self.inputs)?, start);
        self.run = Some(run);
        Ok(())
    }

    fn outputs(&mut self, time: f64, v: &mut Values, _cx: &mut Context) -> Outcome {
        let u = v.read(&self.inputs)?;
        let run = self.run_mut()?;
        let out = if run.params.ideal {
            ideal(&u, time)
        } else {
            if run.params.use_plant_clocks {
                run.record(&u, time);
            }
            run.read(time)
        };
        v.write(&self.outputs, &out);
        Ok(())
    }

    fn step(&mut self, time: f64, _h: f64, v: &mut Values, _cx: &mut Context) -> Outcome {
        let u = v.read(&self.inputs)?;
        let run = self.run_mut()?;
        if !run.params.ideal {
            run.record(&u, time);
        }
        Ok(())
    }
}
