//! Parameter sets (SSP 1.0 SystemStructureParameterValues), inline in a ParameterBinding or in
//! an `.ssv` file, turned into [`ParamSetting`]s.
//!
//! A set bound to a component names that component's variables. A set applied to the whole
//! system names each parameter `component.variable`, the dotted form SSP uses for the
//! connectors of a system's elements, so one file can set several components (a scenario).

use std::path::Path;

use fmi_schema::ssp::{ParameterSet, ParameterValue};

use super::error::SspError;
use crate::master::{ParamSetting, VarRef};

/// Converts a set; `target` maps a parameter name to the variable it sets, or says why not.
fn convert(
    set: &ParameterSet,
    file: &Path,
    target: impl Fn(&str) -> Result<VarRef, String>,
) -> Result<Vec<ParamSetting>, SspError> {
    let set_name = set.name.as_deref().unwrap_or_default();
    let mut out = Vec::new();
    for p in set.parameters.iter().flat_map(|p| &p.parameters) {
        let element = format!("ParameterSet '{set_name}' Parameter '{}'", p.name);
        let invalid = |message: String| SspError::Invalid {
            file: file.to_path_buf(),
            element: element.clone(),
            message,
        };
        let value = p.value().map_err(|e| invalid(e.to_string()))?;
        if let ParameterValue::Enumeration(v) = value {
            if v.value.trim().parse::<i32>().is_err() {
                return Err(SspError::Unsupported {
                    file: file.to_path_buf(),
                    element,
                    what: format!(
                        "enumeration item name '{}' (give the integer value)",
                        v.value
                    ),
                });
            }
        }
        out.push(ParamSetting {
            target: target(&p.name).map_err(invalid)?,
            value: value.text().to_string(),
            declared: Some(value.kind().into()),
            origin: format!("{}: {element}", file.display()),
        });
    }
    Ok(out)
}

/// Converts a parameter set bound to `component`; `prefix` is prepended to every parameter
/// name before it is matched against the component's variables (SSP 1.0 ParameterBinding).
pub fn settings(
    set: &ParameterSet,
    component: &str,
    prefix: &str,
    file: &Path,
) -> Result<Vec<ParamSetting>, SspError> {
    convert(set, file, |name| {
        Ok(VarRef::new(component, &format!("{prefix}{name}")))
    })
}

fn read(path: &Path) -> Result<ParameterSet, SspError> {
    let text = std::fs::read_to_string(path).map_err(|source| SspError::Io {
        file: path.to_path_buf(),
        cause: source,
    })?;
    Ok(crate::xml::parse(&text, path)?)
}

/// Reads an `.ssv` file and converts it as [`settings`] does.
pub fn load_file(
    path: &Path,
    component: &str,
    prefix: &str,
) -> Result<Vec<ParamSetting>, SspError> {
    settings(&read(path)?, component, prefix, path)
}

/// Parses the text of a parameter set for the whole system (parameters named
/// `component.variable`, split at the first dot); `file` names it in errors and origins.
pub fn parse_system_parameters(text: &str, file: &Path) -> Result<Vec<ParamSetting>, SspError> {
    system_settings(&crate::xml::parse(text, file)?, file)
}

/// Reads an `.ssv` file of parameters for the whole system, as [`parse_system_parameters`].
pub fn load_system_parameters(path: &Path) -> Result<Vec<ParamSetting>, SspError> {
    system_settings(&read(path)?, path)
}

fn system_settings(set: &ParameterSet, file: &Path) -> Result<Vec<ParamSetting>, SspError> {
    convert(set, file, |name| match name.split_once('.') {
        Some((component, variable)) if !component.is_empty() && !variable.is_empty() => {
            Ok(VarRef::new(component, variable))
        }
        _ => Err("expected COMPONENT.VARIABLE (a set for the whole system)".into()),
    })
}
