//! The system description: an SSP 1.0 `SystemStructure.ssd`, bare or inside a `.ssp` archive
//! (libcosim's "system structure" layer). It names the components and their FMUs, the
//! connections, the parameter values, and the experiment.
//!
//! The step size is not part of SSP 1.0; it is read where libcosim reads it, so the same file
//! runs in both: `DefaultExperiment/Annotations/Annotation[@type="com.opensimulationplatform"]`
//! `/Algorithm/FixedStepAlgorithm@baseStepSize`. Supported subset: one flat system of FMU
//! components, connections between component connectors (no linear transformations),
//! ParameterBindings with inline ParameterValues or `.ssv` sources (no ParameterMapping).

mod error;
mod ssv;

#[cfg(test)]
mod tests;

use std::fs::File;
use std::path::{Path, PathBuf};

use fmi_schema::ssp::{self as schema, SystemStructureDescription, FMU_TYPE, OSP_ANNOTATION};
use fmi_schema::Attr;
use tempfile::TempDir;

pub use error::SspError;
pub use ssv::{load_system_parameters, parse_system_parameters};

use crate::master::{Connection, ParamSetting, VarRef};

/// A component: an instance of an FMU.
#[derive(Debug, Clone, PartialEq)]
pub struct ComponentDescription {
    /// The instance name.
    pub name: String,
    /// The `.fmu` file, resolved against the description's directory.
    pub source: PathBuf,
}

/// A system read from an SSP file.
#[derive(Debug)]
pub struct SystemDescription {
    /// The file it was read from.
    pub file: PathBuf,
    /// The system's name.
    pub name: String,
    /// Components, in document order.
    pub components: Vec<ComponentDescription>,
    /// Connections, in document order.
    pub connections: Vec<Connection>,
    /// Parameter values from the ParameterBindings.
    pub parameters: Vec<ParamSetting>,
    /// DefaultExperiment@startTime (s).
    pub start_time: Option<f64>,
    /// DefaultExperiment@stopTime (s).
    pub stop_time: Option<f64>,
    /// The OSP FixedStepAlgorithm@baseStepSize (s).
    pub step_size: Option<f64>,
    /// Keeps an unpacked `.ssp` (and the FMUs in it) alive while the description is used.
    _unpacked: Option<TempDir>,
}

impl SystemDescription {
    /// Reads a `.ssp` archive or a bare `.ssd` file (decided by the zip signature).
    pub fn load(file: &Path) -> Result<Self, SspError> {
        let io = |source| SspError::Io {
            file: file.to_path_buf(),
            cause: source,
        };
        let bytes = std::fs::read(file).map_err(io)?;
        if bytes.starts_with(b"PK\x03\x04") {
            let zip_err = |source| SspError::Zip {
                file: file.to_path_buf(),
                cause: source,
            };
            let mut zip = zip::ZipArchive::new(File::open(file).map_err(io)?).map_err(zip_err)?;
            let dir = tempfile::Builder::new()
                .prefix("cosim-ssp-")
                .tempdir()
                .map_err(io)?;
            zip.extract(dir.path()).map_err(zip_err)?;
            let ssd = dir.path().join("SystemStructure.ssd");
            let text = std::fs::read_to_string(&ssd).map_err(|_| SspError::Invalid {
                file: file.to_path_buf(),
                element: "archive".into(),
                message: "no SystemStructure.ssd at its root".into(),
            })?;
            let mut system = Self::parse(&text, &file.join("SystemStructure.ssd"), dir.path())?;
            system.file = file.to_path_buf();
            system._unpacked = Some(dir);
            Ok(system)
        } else {
            let text = String::from_utf8(bytes)
                .map_err(|e| io(std::io::Error::new(std::io::ErrorKind::InvalidData, e)))?;
            let base = file.parent().unwrap_or(Path::new("."));
            Self::parse(&text, file, base)
        }
    }

    /// Parses SSD text; relative sources resolve against `base`, errors name `file`.
    pub fn parse(text: &str, file: &Path, base: &Path) -> Result<Self, SspError> {
        let raw: SystemStructureDescription = crate::xml::parse(text, file)?;
        let unsupported = |element: &str, what: &str| SspError::Unsupported {
            file: file.to_path_buf(),
            element: element.into(),
            what: what.into(),
        };
        let invalid = |element: &str, message: String| SspError::Invalid {
            file: file.to_path_buf(),
            element: element.into(),
            message,
        };
        if !raw.version.starts_with("1.") {
            return Err(invalid(
                "SystemStructureDescription",
                format!("version '{}' is not SSP 1.x", raw.version),
            ));
        }
        let system = raw.system;
        let elements = system.elements.unwrap_or_default();
        if !elements.systems.is_empty() {
            return Err(unsupported(
                &format!("System '{}'", system.name),
                "a nested System",
            ));
        }
        if system.parameter_bindings.is_some() {
            return Err(unsupported(
                &format!("System '{}'", system.name),
                "a system-level ParameterBindings",
            ));
        }
        let mut components = Vec::new();
        let mut parameters = Vec::new();
        for c in elements.components {
            let element = format!("Component '{}'", c.name);
            if c.kind.as_deref().is_some_and(|k| k != FMU_TYPE) {
                return Err(unsupported(
                    &element,
                    &format!("type '{}'", c.kind.unwrap_or_default()),
                ));
            }
            if components
                .iter()
                .any(|d: &ComponentDescription| d.name == c.name)
            {
                return Err(invalid(&element, "the name is used twice".into()));
            }
            parameters.extend(bindings(&c, file, base)?);
            components.push(ComponentDescription {
                source: resolve(base, &c.source),
                name: c.name,
            });
        }
        let mut connections = Vec::new();
        for c in system
            .connections
            .map(|c| c.connections)
            .unwrap_or_default()
        {
            let element = format!(
                "Connection {}.{} -> {}.{}",
                c.start_element.as_deref().unwrap_or(""),
                c.start_connector,
                c.end_element.as_deref().unwrap_or(""),
                c.end_connector
            );
            let (Some(from), Some(to)) = (c.start_element, c.end_element) else {
                return Err(unsupported(
                    &element,
                    "a connection to the system's own connectors",
                ));
            };
            if c.linear_transformation.is_some() {
                return Err(unsupported(&element, "LinearTransformation"));
            }
            connections.push(Connection {
                from: VarRef {
                    component: from,
                    variable: c.start_connector,
                },
                to: VarRef {
                    component: to,
                    variable: c.end_connector,
                },
            });
        }
        let number =
            |element: &str, a: &Attr<f64>| a.parse().map_err(|e| invalid(element, e.to_string()));
        let (mut start_time, mut stop_time, mut step_size) = (None, None, None);
        if let Some(d) = raw.default_experiment {
            start_time = d
                .start_time
                .as_ref()
                .map(|t| number("DefaultExperiment@startTime", t))
                .transpose()?;
            stop_time = d
                .stop_time
                .as_ref()
                .map(|t| number("DefaultExperiment@stopTime", t))
                .transpose()?;
            for a in d.annotations.map(|a| a.annotations).unwrap_or_default() {
                if let (true, Some(step)) = (
                    a.kind == OSP_ANNOTATION,
                    a.algorithm.and_then(|a| a.fixed_step),
                ) {
                    step_size = Some(number(
                        "FixedStepAlgorithm@baseStepSize",
                        &step.base_step_size,
                    )?);
                }
            }
        }
        Ok(SystemDescription {
            file: file.to_path_buf(),
            name: raw.name.unwrap_or(system.name),
            components,
            connections,
            parameters,
            start_time,
            stop_time,
            step_size,
            _unpacked: None,
        })
    }
}

/// A relative URI or path resolved against the description's directory (`file:` stripped).
fn resolve(base: &Path, source: &str) -> PathBuf {
    let source = source
        .strip_prefix("file://")
        .or_else(|| source.strip_prefix("file:"))
        .unwrap_or(source);
    base.join(source)
}

fn bindings(
    c: &schema::Component,
    file: &Path,
    base: &Path,
) -> Result<Vec<ParamSetting>, SspError> {
    let element = format!("Component '{}' ParameterBinding", c.name);
    let mut out = Vec::new();
    for b in c.parameter_bindings.iter().flat_map(|b| &b.bindings) {
        if b.mapping.is_some() {
            return Err(SspError::Unsupported {
                file: file.to_path_buf(),
                element,
                what: "ParameterMapping".into(),
            });
        }
        let prefix = b.prefix.as_deref().unwrap_or("");
        match (&b.source, &b.values) {
            (Some(src), None) => out.extend(ssv::load_file(&resolve(base, src), &c.name, prefix)?),
            (None, Some(values)) => out.extend(ssv::settings(&values.set, &c.name, prefix, file)?),
            _ => {
                return Err(SspError::Invalid {
                    file: file.to_path_buf(),
                    element,
                    message: "needs either a source or inline ParameterValues".into(),
                })
            }
        }
    }
    Ok(out)
}
