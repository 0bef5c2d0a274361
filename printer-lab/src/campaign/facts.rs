//! What a campaign's plan needs to know of the printer system before any run: when each
//! track ends at each speed (the Controller's `start_delay` plus its calculated parameter
//! `track_duration`), where
//! the nominal anchors are (the Coarse stage's parameters `anchor_x_i`, `anchor_y_i`), and the
//! system's own value of a parameter a sweep starts from (an instrument's default).
//! The system says it itself: [`Probe`] initializes it through the engine and reads them, so
//! no crate outside the FMUs repeats their geometry.

use std::path::{Path, PathBuf};

use cosim::execution::{Execution, Source, System};
use cosim::master::{ConfigError, ParamSetting, Simulation, Value, VarRef};

use super::CampaignError;

/// The printer system's own figures a plan reads.
pub trait Facts {
    /// When (s) the reference `track` driven at `speed` (m/s) comes to rest at its end: the
    /// start delay, then the track with its ramps.
    fn track_end(&mut self, track: &'static str, speed: f64) -> Result<f64, CampaignError>;
    /// The nominal anchor (drum) positions (x, y) (m), numbered as the Coarse stage does.
    fn nominal_anchors(&mut self) -> Result<[[f64; 2]; 4], CampaignError>;
    /// The value of the Real or Integer parameter `component.variable` in the system as it
    /// is described (its default).
    fn parameter(&mut self, component: &str, variable: &str) -> Result<f64, CampaignError>;
}

/// [`Facts`] read from the printer system of an SSP file, which it loads once, when first
/// asked; each answer initializes a fresh instance of the system (nothing is stepped).
pub struct Probe {
    ssp: PathBuf,
    system: Option<System>,
    durations: Vec<(&'static str, f64, f64)>,
    anchors: Option<[[f64; 2]; 4]>,
    parameters: Vec<(String, f64)>,
}

/// Where a probe's settings come from, in errors.
const ORIGIN: &str = "reading the printer's plan";

impl Probe {
    /// A probe of the system in `ssp`.
    pub fn new(ssp: &Path) -> Self {
        Probe {
            ssp: ssp.to_path_buf(),
            system: None,
            durations: Vec::new(),
            anchors: None,
            parameters: Vec::new(),
        }
    }

    /// The system initialized with `settings` after its own values; the anchors are read on
    /// the way (once), since every initialization has them.
    fn initialized(&mut self, settings: Vec<ParamSetting>) -> Result<Simulation, CampaignError> {
        let system = match &mut self.system {
            Some(s) => s,
            slot => slot.insert(System::load(&Source::Ssp(self.ssp.clone()))?),
        };
        let mut sim = Execution::new(system)
            .parameters(settings)
            .stop(system.start_time().unwrap_or(0.0))
            .build()?;
        sim.initialize().map_err(|cause| CampaignError::Probe {
            file: self.ssp.clone(),
            cause: Box::new(cause),
        })?;
        if self.anchors.is_none() {
            self.anchors = Some(self.anchors_of(&mut sim)?);
        }
        Ok(sim)
    }

    /// The Coarse stage's `anchor_x_i`, `anchor_y_i` of an initialized system.
    fn anchors_of(&self, sim: &mut Simulation) -> Result<[[f64; 2]; 4], CampaignError> {
        let mut anchors = [[0.0; 2]; 4];
        for (i, anchor) in anchors.iter_mut().enumerate() {
            for (axis, value) in ["x", "y"].into_iter().zip(anchor.iter_mut()) {
                *value = self.number(sim, "Coarse", &format!("anchor_{axis}_{}", i + 1))?;
            }
        }
        Ok(anchors)
    }

    /// A Real or Integer of the initialized system, as a number.
    fn number(
        &self,
        sim: &mut Simulation,
        component: &str,
        variable: &str,
    ) -> Result<f64, CampaignError> {
        let target = VarRef::new(component, variable);
        let unreadable = |cause: ConfigError| CampaignError::Unreadable {
            file: self.ssp.clone(),
            cause: Box::new(cause),
        };
        let handle = sim.resolve(&target).map_err(unreadable)?;
        let value = sim.read(&handle).map_err(|cause| CampaignError::Probe {
            file: self.ssp.clone(),
            cause: Box::new(cause),
        })?;
        match value {
            Value::Real(v) => Ok(v),
            Value::Integer(v) => Ok(f64::from(v)),
            other => Err(unreadable(ConfigError::TypeMismatch {
                left: format!("{component}.{variable} is {other:?}"),
                right: "a Real or an Integer".into(),
                context: format!("reading {component}.{variable}"),
            })),
        }
    }
}

fn setting(variable: &str, value: impl ToString) -> ParamSetting {
    ParamSetting {
        target: VarRef::new("Controller", variable),
        value: value.to_string(),
        declared: None,
        origin: ORIGIN.into(),
    }
}

impl Facts for Probe {
    fn track_end(&mut self, track: &'static str, speed: f64) -> Result<f64, CampaignError> {
        if let Some(&(_, _, d)) = self
            .durations
            .iter()
            .find(|(t, s, _)| *t == track && *s == speed)
        {
            return Ok(d);
        }
        let settings = vec![setting("trajectory", track), setting("speed", speed)];
        let mut sim = self.initialized(settings)?;
        let duration = self.number(&mut sim, "Controller", "start_delay")?
            + self.number(&mut sim, "Controller", "track_duration")?;
        self.durations.push((track, speed, duration));
        Ok(duration)
    }

    fn nominal_anchors(&mut self) -> Result<[[f64; 2]; 4], CampaignError> {
        if let Some(a) = self.anchors {
            return Ok(a);
        }
        let mut sim = self.initialized(Vec::new())?;
        self.anchors_of(&mut sim)
    }

    fn parameter(&mut self, component: &str, variable: &str) -> Result<f64, CampaignError> {
        let key = format!("{component}.{variable}");
        if let Some(&(_, v)) = self.parameters.iter().find(|(k, _)| *k == key) {
            return Ok(v);
        }
        let mut sim = self.initialized(Vec::new())?;
        let value = self.number(&mut sim, component, variable)?;
        self.parameters.push((key, value));
        Ok(value)
    }
}
