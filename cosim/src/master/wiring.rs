//! Resolves a system's connections and parameter values by name against the models, once,
//! into value-reference arrays and index links, so the stepping loop only copies numbers.

use fmi_schema::AttrValue;

use super::description::{Causality, SlaveDescription, VarType};
use super::error::ConfigError;
use super::values::{Connection, ParamSetting, Ports, Value, VarRef};

/// Which group of [`Ports`] a variable lives in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Group {
    Real,
    Int,
    Bool,
}

/// Copy `outputs[slave]`'s value at `from` into this slave's input at `to`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Link {
    /// The source slave.
    pub slave: usize,
    /// Index into the source's output group.
    pub from: usize,
    /// Index into this slave's input group.
    pub to: usize,
}

/// Everything the algorithm needs about one slave's connections and settings.
#[derive(Debug, Default, Clone)]
pub struct SlaveWiring {
    /// All outputs (observed and available to connections).
    pub outputs: Ports,
    /// The connected inputs.
    pub inputs: Ports,
    /// Links into `inputs.real`.
    pub real_links: Vec<Link>,
    /// Links into `inputs.int`.
    pub int_links: Vec<Link>,
    /// Links into `inputs.bool`.
    pub bool_links: Vec<Link>,
    /// Parameters and start values, as (value reference, value).
    pub settings: Vec<(u32, Value)>,
}

/// A connection resolved to (slave index, variable index) pairs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ResolvedConnection {
    /// The output: slave and index into its model's variables.
    pub from: (usize, usize),
    /// The input.
    pub to: (usize, usize),
}

fn group(ty: VarType) -> Option<Group> {
    match ty {
        VarType::Real => Some(Group::Real),
        VarType::Integer | VarType::Enumeration => Some(Group::Int),
        VarType::Boolean => Some(Group::Bool),
        VarType::String => None,
    }
}

impl Ports {
    fn push(&mut self, group: Group, vr: u32, name: &str) -> usize {
        let name = name.to_string();
        match group {
            Group::Real => {
                self.real_vrs.push(vr);
                self.real_names.push(name);
                self.real.push(0.0);
                self.real.len() - 1
            }
            Group::Int => {
                self.int_vrs.push(vr);
                self.int_names.push(name);
                self.int.push(0);
                self.int.len() - 1
            }
            Group::Bool => {
                self.bool_vrs.push(vr);
                self.bool_names.push(name);
                self.bool.push(0);
                self.bool.len() - 1
            }
        }
    }

    fn index_of(&self, group: Group, name: &str) -> Option<usize> {
        let names = match group {
            Group::Real => &self.real_names,
            Group::Int => &self.int_names,
            Group::Bool => &self.bool_names,
        };
        names.iter().position(|n| n == name)
    }
}

/// Looks a `component.variable` up: (slave index, variable index).
fn find(
    models: &[(&str, &SlaveDescription)],
    r: &VarRef,
    context: &str,
) -> Result<(usize, usize), ConfigError> {
    let slave = models
        .iter()
        .position(|(n, _)| *n == r.component)
        .ok_or_else(|| ConfigError::UnknownComponent {
            component: r.component.clone(),
            context: context.to_string(),
        })?;
    let var =
        models[slave]
            .1
            .index_of(&r.variable)
            .ok_or_else(|| ConfigError::UnknownVariable {
                component: r.component.clone(),
                variable: r.variable.clone(),
                context: context.to_string(),
            })?;
    Ok((slave, var))
}

/// Resolves connections and settings for the named models, in the order given.
pub fn wire(
    models: &[(&str, &SlaveDescription)],
    connections: &[Connection],
    params: &[ParamSetting],
) -> Result<(Vec<SlaveWiring>, Vec<ResolvedConnection>), ConfigError> {
    let mut wiring: Vec<SlaveWiring> = models
        .iter()
        .map(|(_, model)| {
            let mut w = SlaveWiring::default();
            for v in model
                .variables
                .iter()
                .filter(|v| v.causality == Causality::Output)
            {
                if let Some(g) = group(v.ty) {
                    w.outputs.push(g, v.value_reference, &v.name);
                }
            }
            w
        })
        .collect();
    let mut resolved = Vec::with_capacity(connections.len());
    for c in connections {
        let context = format!(
            "connection {}.{} -> {}.{}",
            c.from.component, c.from.variable, c.to.component, c.to.variable
        );
        let from = find(models, &c.from, &context)?;
        let to = find(models, &c.to, &context)?;
        let (src, dst) = (
            &models[from.0].1.variables[from.1],
            &models[to.0].1.variables[to.1],
        );
        let causality = |r: &VarRef, found: Causality, expected| ConfigError::Causality {
            component: r.component.clone(),
            variable: r.variable.clone(),
            found: found.to_string(),
            expected,
            context: context.clone(),
        };
        if src.causality != Causality::Output {
            return Err(causality(&c.from, src.causality, "output"));
        }
        if dst.causality != Causality::Input {
            return Err(causality(&c.to, dst.causality, "input"));
        }
        let g = group(src.ty)
            .filter(|&g| Some(g) == group(dst.ty))
            .ok_or_else(|| ConfigError::TypeMismatch {
                left: format!("{}.{} is {}", c.from.component, c.from.variable, src.ty),
                right: format!("{}.{} is {}", c.to.component, c.to.variable, dst.ty),
                context: context.clone(),
            })?;
        let dst_wiring = &mut wiring[to.0];
        if dst_wiring.inputs.index_of(g, &dst.name).is_some() {
            return Err(ConfigError::InputConnectedTwice {
                component: c.to.component.clone(),
                variable: c.to.variable.clone(),
                context,
            });
        }
        let to_index = dst_wiring.inputs.push(g, dst.value_reference, &dst.name);
        let from_index = wiring[from.0]
            .outputs
            .index_of(g, &src.name)
            .unwrap_or_default();
        let link = Link {
            slave: from.0,
            from: from_index,
            to: to_index,
        };
        let links = &mut wiring[to.0];
        match g {
            Group::Real => links.real_links.push(link),
            Group::Int => links.int_links.push(link),
            Group::Bool => links.bool_links.push(link),
        }
        resolved.push(ResolvedConnection { from, to });
    }
    for p in params {
        let context = format!(
            "{} ({}.{} = {})",
            p.origin, p.target.component, p.target.variable, p.value
        );
        let (slave, var) = find(models, &p.target, &context)?;
        let v = &models[slave].1.variables[var];
        if !matches!(v.causality, Causality::Parameter | Causality::Input) {
            return Err(ConfigError::Causality {
                component: p.target.component.clone(),
                variable: p.target.variable.clone(),
                found: v.causality.to_string(),
                expected: "parameter or input",
                context,
            });
        }
        let value = parse_value(v.ty, p, &context)?;
        wiring[slave].settings.push((v.value_reference, value));
    }
    Ok((wiring, resolved))
}

fn parse_value(ty: VarType, p: &ParamSetting, context: &str) -> Result<Value, ConfigError> {
    if let Some(declared) = p
        .declared
        .filter(|d| group(*d) != group(ty) || (*d == VarType::String) != (ty == VarType::String))
    {
        return Err(ConfigError::TypeMismatch {
            left: format!("value declared {declared}"),
            right: format!("{}.{} is {ty}", p.target.component, p.target.variable),
            context: context.to_string(),
        });
    }
    // Values are written as XML attribute values are, in SSP files and on the command line.
    let text = p.value.as_str();
    let value = match ty {
        VarType::Real => f64::from_text(text).map(Value::Real),
        VarType::Integer | VarType::Enumeration => i32::from_text(text).map(Value::Integer),
        VarType::Boolean => bool::from_text(text).map(Value::Boolean),
        VarType::String => Some(Value::String(p.value.clone())),
    };
    value.ok_or_else(|| ConfigError::BadValue {
        component: p.target.component.clone(),
        variable: p.target.variable.clone(),
        ty: ty.to_string(),
        value: p.value.clone(),
        context: context.to_string(),
    })
}
