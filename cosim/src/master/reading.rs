//! Reading any variable by name between initialization and the run (or after it), so what a
//! slave computes from its parameters (a calculated parameter) is known before the first step.

use super::algorithm::Simulation;
use super::description::VarType;
use super::error::{ConfigError, RunError};
use super::values::{Value, VarRef};

/// A variable resolved by name for [`Simulation::read`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Handle {
    slave: usize,
    vr: u32,
    kind: Readable,
}

/// The get call a readable variable needs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Readable {
    Real,
    Integer,
    Boolean,
}

impl Simulation {
    /// Looks up `component.variable` once, for [`Simulation::read`]. Strings cannot be read.
    pub fn resolve(&self, target: &VarRef) -> Result<Handle, ConfigError> {
        let context = || format!("reading {}.{}", target.component, target.variable);
        let slave = self
            .names
            .iter()
            .position(|n| *n == target.component)
            .ok_or_else(|| ConfigError::UnknownComponent {
                component: target.component.clone(),
                context: context(),
            })?;
        let description = self.slaves[slave].description();
        let v = description
            .index_of(&target.variable)
            .map(|i| &description.variables[i])
            .ok_or_else(|| ConfigError::UnknownVariable {
                component: target.component.clone(),
                variable: target.variable.clone(),
                context: context(),
            })?;
        let kind = match v.ty {
            VarType::Real => Readable::Real,
            VarType::Integer | VarType::Enumeration => Readable::Integer,
            VarType::Boolean => Readable::Boolean,
            VarType::String => {
                return Err(ConfigError::TypeMismatch {
                    left: format!("{}.{} is String", target.component, target.variable),
                    right: "only Real, Integer and Boolean values can be read".into(),
                    context: context(),
                })
            }
        };
        Ok(Handle {
            slave,
            vr: v.value_reference,
            kind,
        })
    }

    /// The current value of a resolved variable: after [`Simulation::initialize`], a calculated
    /// parameter holds what the slave computed from its parameters.
    pub fn read(&mut self, handle: &Handle) -> Result<Value, RunError> {
        let time = self.experiment.start;
        let slave = &mut self.slaves[handle.slave];
        let vrs = [handle.vr];
        let (result, value) = match handle.kind {
            Readable::Real => {
                let mut v = [0.0];
                (slave.get_real(&vrs, &mut v), Value::Real(v[0]))
            }
            Readable::Integer => {
                let mut v = [0];
                (slave.get_integer(&vrs, &mut v), Value::Integer(v[0]))
            }
            Readable::Boolean => {
                let mut v = [0];
                (slave.get_boolean(&vrs, &mut v), Value::Boolean(v[0] != 0))
            }
        };
        self.check(handle.slave, time, result)?;
        Ok(value)
    }
}
