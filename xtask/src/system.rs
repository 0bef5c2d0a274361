//! The printer system, `systems/printer.ssd`: its component list is edited by hand, its
//! connectors and connections are completed from the FMUs' model descriptions.
//!
//! A component is one line, `<ssd:Component name="Coarse" source="resources/CoarseStage.fmu"
//! type="application/x-fmu-sharedlibrary"/>`; everything else the file says (the default
//! experiment, the communication step in libcosim's annotation) is kept as written. Each
//! component's connectors are its FMU's inputs and outputs, which libcosim requires declared.
//! SPEC section 7 makes the names the interface: every input of a component is fed by the one
//! output of the same name in another component (the controller reads `x_A` from the coarse
//! stage and `x_B` from the fine stage; the plants read `tau_i` and `f_i` from the controller).
//! Generating the connections from that rule keeps the system file from drifting from the
//! FMUs; an input that two components could feed is an error, one that none feeds stays open.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use fmi_schema::fmi2::{BaseType, Causality, ModelDescription, ScalarVariable, TypeElement};
use fmi_schema::ssp::{
    Component, Connection, Connections, Connector, ConnectorEnumeration, ConnectorReal,
    ConnectorType, Connectors, SystemStructureDescription,
};

use crate::descriptions;
use crate::workspace::{Fmu, Workspace};

/// The system file.
pub fn path(ws: &Workspace) -> PathBuf {
    ws.root.join("systems").join("printer.ssd")
}

/// The system file as it is.
pub fn read(ws: &Workspace) -> Result<SystemStructureDescription> {
    let path = path(ws);
    let text =
        std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    SystemStructureDescription::from_xml(&text).with_context(|| format!("{}", path.display()))
}

/// The FMU of each component, in the system's order.
pub fn fmus<'w>(ws: &'w Workspace, ssd: &SystemStructureDescription) -> Result<Vec<&'w Fmu>> {
    components(ssd)
        .iter()
        .map(|c| fmu_of(ws, c).with_context(|| format!("{}", path(ws).display())))
        .collect()
}

fn components(ssd: &SystemStructureDescription) -> &[Component] {
    ssd.system
        .elements
        .as_ref()
        .map_or(&[], |e| e.components.as_slice())
}

fn fmu_of<'w>(ws: &'w Workspace, c: &Component) -> Result<&'w Fmu> {
    let id = c
        .source
        .strip_prefix("resources/")
        .and_then(|s| s.strip_suffix(".fmu"));
    let Some(id) = id else {
        bail!(
            "component {}: source `{}` is not `resources/<modelIdentifier>.fmu`",
            c.name,
            c.source
        );
    };
    ws.fmu(id).with_context(|| {
        format!(
            "component {}: source `{}` is no FMU of this workspace",
            c.name, c.source
        )
    })
}

/// `ssd` with every component's connectors and the system's connections written anew.
pub fn complete(
    ws: &Workspace,
    mut ssd: SystemStructureDescription,
) -> Result<SystemStructureDescription> {
    let file = path(ws).display().to_string();
    let mut parts = Vec::new();
    for (c, fmu) in components(&ssd).iter().zip(fmus(ws, &ssd)?) {
        parts.push((c.name.clone(), descriptions::read(ws, &fmu.id)?.1));
    }
    let links = connections(&parts).with_context(|| file.clone())?;
    if let Some(elements) = ssd.system.elements.as_mut() {
        for (c, (_, md)) in elements.components.iter_mut().zip(&parts) {
            let mut connectors = Vec::new();
            for v in &md.model_variables.variables {
                let of = || format!("{file}: component {}: variable {}", c.name, v.name);
                connectors.extend(connector(v).with_context(of)?);
            }
            c.connectors = Some(Connectors { connectors });
        }
    }
    ssd.system.connections = Some(Connections { connections: links });
    Ok(ssd)
}

fn causality(v: &ScalarVariable) -> Option<Causality> {
    v.causality.as_ref().and_then(|c| c.parse().ok())
}

/// `v`'s type, if it has the causality `want`.
fn typed(v: &ScalarVariable, want: Causality) -> Result<Option<BaseType>> {
    if causality(v) != Some(want) {
        return Ok(None);
    }
    let t = v
        .type_element()
        .with_context(|| format!("variable {}", v.name))?;
    Ok(Some(t.base_type()))
}

/// Every input fed by another component's output of the same name and type.
fn connections(parts: &[(String, ModelDescription)]) -> Result<Vec<Connection>> {
    let mut out = Vec::new();
    for (to, md) in parts {
        for v in &md.model_variables.variables {
            let Some(ty) = typed(v, Causality::Input)? else {
                continue;
            };
            let mut feeds = Vec::new();
            for (from, other) in parts.iter().filter(|(n, _)| n != to) {
                let vars = &other.model_variables.variables;
                if let Some(o) = vars.iter().find(|o| o.name == v.name) {
                    if typed(o, Causality::Output)? == Some(ty) {
                        feeds.push(from);
                    }
                }
            }
            match feeds.as_slice() {
                [] => {}
                [from] => out.push(Connection {
                    start_element: Some(from.to_string()),
                    start_connector: v.name.clone(),
                    end_element: Some(to.clone()),
                    end_connector: v.name.clone(),
                    ..Connection::default()
                }),
                _ => bail!("input {to}.{} could be fed by several components", v.name),
            }
        }
    }
    Ok(out)
}

/// The connector of a variable that is an input or an output, `None` for any other.
fn connector(v: &ScalarVariable) -> Result<Option<Connector>> {
    let kind = match causality(v) {
        Some(Causality::Input) => "input",
        Some(Causality::Output) => "output",
        _ => return Ok(None),
    };
    let mut c = Connector {
        name: v.name.clone(),
        kind: kind.to_string(),
        ..Connector::default()
    };
    match v.type_element()? {
        TypeElement::Real(_) => c.real = Some(ConnectorReal::default()),
        TypeElement::Integer(_) => c.integer = Some(ConnectorType {}),
        TypeElement::Boolean(_) => c.boolean = Some(ConnectorType {}),
        TypeElement::String(_) => c.string = Some(ConnectorType {}),
        TypeElement::Enumeration(e) => {
            c.enumeration = Some(ConnectorEnumeration {
                name: e.declared_type.clone(),
            })
        }
    }
    Ok(Some(c))
}

/// Completes the system file in place.
pub fn write(ws: &Workspace) -> Result<()> {
    let path = path(ws);
    let text = complete(ws, read(ws)?)?.to_xml()?;
    std::fs::write(&path, text).with_context(|| format!("writing {}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn committed() -> (Workspace, SystemStructureDescription) {
        let ws = Workspace::load().expect("cargo metadata");
        let ssd = read(&ws).expect("systems/printer.ssd");
        (ws, ssd)
    }

    #[test]
    fn committed_system_description_is_complete() {
        let (ws, ssd) = committed();
        let text = std::fs::read_to_string(path(&ws)).expect("readable");
        let completed = complete(&ws, ssd).expect("complete").to_xml().expect("xml");
        assert!(
            completed == text,
            "{} is stale: run `cargo xtask descriptions`",
            path(&ws).display()
        );
    }

    #[test]
    fn the_component_list_alone_completes_to_the_committed_file() {
        let (ws, ssd) = committed();
        let mut bare = ssd.clone();
        bare.system.connections = None;
        for c in &mut bare
            .system
            .elements
            .as_mut()
            .expect("components")
            .components
        {
            c.connectors = None;
        }
        assert_eq!(complete(&ws, bare).expect("complete"), ssd);
    }

    #[test]
    fn every_input_of_the_fine_stage_base_comes_from_the_coarse_stage() {
        let (_, ssd) = committed();
        let links = ssd.system.connections.expect("connections").connections;
        for l in &links {
            assert_ne!(l.start_element, l.end_element, "{}", l.end_connector);
            assert_eq!(l.start_connector, l.end_connector);
        }
        for pose in ["x_A", "y_A", "z_A", "phi_A", "theta_A", "psi_A"] {
            let from = links
                .iter()
                .find(|l| l.end_element.as_deref() == Some("Fine") && l.end_connector == pose)
                .and_then(|l| l.start_element.as_deref());
            assert_eq!(from, Some("Coarse"), "Fine.{pose}");
        }
    }

    #[test]
    fn a_component_of_no_workspace_fmu_is_refused_by_name() {
        let (ws, mut ssd) = committed();
        let elements = ssd.system.elements.as_mut().expect("components");
        elements.components[1].source = "resources/Extruder.fmu".into();
        let e = format!("{:#}", complete(&ws, ssd).expect_err("no such FMU"));
        assert!(
            e.contains("printer.ssd") && e.contains("component Fine") && e.contains("Extruder"),
            "{e}"
        );
    }
}
