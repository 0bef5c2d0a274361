//! The printer system as an SSP 1.0 description, generated from the FMUs' variable tables.
//!
//! SPEC section 7 makes the names the interface: every input of a component is fed by the one
//! output of the same name in another component (the controller reads `x_A` from the coarse
//! stage and `x_B` from the fine stage; the plants read `tau_i` and `f_i` from the controller).
//! Generating the connections from that rule keeps the system file from drifting from the
//! FMUs; an input that two components could feed is an error, one that none feeds stays open.

use anyhow::{bail, Result};
use fmi_export::{Causality, Table, VarType};
use fmi_schema::ssp::{
    Annotation, Annotations, Component as SsdComponent, Connection, Connections, Connector,
    ConnectorReal, ConnectorType, Connectors, DefaultExperiment, Elements, FixedStepAlgorithm,
    OspAlgorithm, System, SystemStructureDescription, FMU_TYPE, NS_OSP, NS_SSC, NS_SSD,
    OSP_ANNOTATION,
};
use fmi_schema::Attr;

use crate::fmus::FMUS;

/// One component of the system: its name in the SSD and its FMU's variable table.
struct Component {
    name: &'static str,
    id: &'static str,
    table: Table,
}

fn components() -> Result<Vec<Component>> {
    let mut out = Vec::new();
    for f in FMUS {
        if let Some(name) = f.component {
            let table = (f.table)()?;
            out.push(Component {
                name,
                id: f.id,
                table,
            });
        }
    }
    Ok(out)
}

/// (from component, to component, variable) for every input fed by another component.
fn connections(parts: &[Component]) -> Result<Vec<(&'static str, &'static str, String)>> {
    let mut out = Vec::new();
    for to in parts {
        for v in to.table.variables() {
            if v.causality != Causality::Input {
                continue;
            }
            let feeds: Vec<&Component> = parts
                .iter()
                .filter(|from| from.name != to.name)
                .filter(|from| {
                    from.table.by_name(&v.name).is_some_and(|(_, o)| {
                        o.causality == Causality::Output && o.var_type() == v.var_type()
                    })
                })
                .collect();
            match feeds.as_slice() {
                [] => {}
                [from] => out.push((from.name, to.name, v.name.clone())),
                _ => bail!(
                    "input {}.{} could be fed by several components",
                    to.name,
                    v.name
                ),
            }
        }
    }
    Ok(out)
}

/// The connector of a variable that is an input or an output, `None` for any other.
fn connector(v: &fmi_export::Variable) -> Option<Connector> {
    let kind = match v.causality {
        Causality::Input => "input",
        Causality::Output => "output",
        _ => return None,
    };
    let mut c = Connector {
        name: v.name.clone(),
        kind: kind.to_string(),
        ..Connector::default()
    };
    match v.var_type() {
        VarType::Real => c.real = Some(ConnectorReal::default()),
        VarType::Integer => c.integer = Some(ConnectorType {}),
        VarType::Boolean => c.boolean = Some(ConnectorType {}),
        VarType::String => c.string = Some(ConnectorType {}),
    }
    Some(c)
}

/// The printer system (coarse + fine + controller) as an SSP system structure.
pub fn printer_system() -> Result<SystemStructureDescription> {
    let parts = components()?;
    let links = connections(&parts)?;
    let components = parts
        .iter()
        .map(|c| SsdComponent {
            name: c.name.to_string(),
            source: format!("resources/{}.fmu", c.id),
            kind: Some(FMU_TYPE.to_string()),
            connectors: Some(Connectors {
                connectors: c.table.variables().iter().filter_map(connector).collect(),
            }),
            ..SsdComponent::default()
        })
        .collect();
    let connections = links
        .into_iter()
        .map(|(from, to, name)| Connection {
            start_element: Some(from.to_string()),
            start_connector: name.clone(),
            end_element: Some(to.to_string()),
            end_connector: name,
            ..Connection::default()
        })
        .collect();
    // libcosim reads the communication step from its own annotation.
    let algorithm = OspAlgorithm {
        fixed_step: Some(FixedStepAlgorithm {
            base_step_size: Attr::new(0.005),
        }),
    };
    Ok(SystemStructureDescription {
        version: "1.0".to_string(),
        name: Some("printer".to_string()),
        xmlns_ssd: Some(NS_SSD.to_string()),
        xmlns_ssc: Some(NS_SSC.to_string()),
        xmlns_osp: Some(NS_OSP.to_string()),
        system: System {
            name: "printer".to_string(),
            elements: Some(Elements {
                components,
                systems: Vec::new(),
            }),
            connections: Some(Connections { connections }),
            ..System::default()
        },
        default_experiment: Some(DefaultExperiment {
            start_time: Some(Attr::new(0.0)),
            stop_time: Some(Attr::new(140.0)),
            annotations: Some(Annotations {
                annotations: vec![Annotation {
                    kind: OSP_ANNOTATION.to_string(),
                    algorithm: Some(algorithm),
                }],
            }),
        }),
        ..SystemStructureDescription::default()
    })
}

/// The SystemStructure.ssd of the printer system.
pub fn printer_ssd() -> Result<String> {
    Ok(printer_system()?.to_xml()?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_input_of_the_plants_has_at_most_one_source_and_names_match() {
        let parts = components().expect("tables");
        let links = connections(&parts).expect("unambiguous");
        for (from, to, name) in &links {
            assert_ne!(from, to, "{name}");
        }
        let fine_base: Vec<_> = links.iter().filter(|(_, to, _)| *to == "Fine").collect();
        for pose in ["x_A", "y_A", "z_A", "phi_A", "theta_A", "psi_A"] {
            assert!(
                fine_base
                    .iter()
                    .any(|(from, _, n)| *from == "Coarse" && n == pose),
                "Fine.{pose} must come from Coarse"
            );
        }
    }

    #[test]
    fn the_system_description_reads_back_as_written() {
        let system = printer_system().expect("system");
        let text = system.to_xml().expect("xml");
        assert_eq!(
            SystemStructureDescription::from_xml(&text).expect("readable"),
            system
        );
    }

    #[test]
    fn committed_system_description_matches_the_code() {
        let path = crate::package::workspace_root()
            .join("systems")
            .join("printer.ssd");
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == printer_ssd().expect("system"),
            "{} is stale: run `cargo xtask descriptions`",
            path.display()
        );
    }
}
