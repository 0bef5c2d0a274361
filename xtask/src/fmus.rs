//! The registry of the project's FMUs: one line each.

use fmi_export::description::{description_of, documentation, table_of};
use fmi_export::{DeclareError, Model, Table};
use fmi_schema::fmi2::ModelDescription;

/// One FMU: where its export crate is and how to describe it.
pub struct Fmu {
    /// `modelIdentifier`, also the library and archive name.
    pub id: &'static str,
    /// Cargo package of its cdylib.
    pub package: &'static str,
    /// Folder whose `resources/` subfolder (if any) goes into the archive.
    pub dir: &'static str,
    /// The model description.
    pub description: fn() -> Result<ModelDescription, DeclareError>,
    /// documentation/index.html.
    pub doc: fn() -> Result<String, DeclareError>,
    /// Its component name in the printer system, if it is part of it.
    pub component: Option<&'static str>,
    /// The variable table itself.
    pub table: fn() -> Result<Table, DeclareError>,
}

const fn fmu<M: Model>(
    package: &'static str,
    dir: &'static str,
    component: Option<&'static str>,
) -> Fmu {
    Fmu {
        component,
        id: M::INFO.model_identifier,
        package,
        dir,
        description: description_of::<M>,
        doc: documentation::<M>,
        table: table_of::<M>,
    }
}

impl Fmu {
    /// modelDescription.xml.
    pub fn xml(&self) -> Result<String, DeclareError> {
        (self.description)()?
            .to_xml()
            .map_err(|e| DeclareError::Xml(e.to_string()))
    }
}

/// Every FMU the project builds.
pub const FMUS: &[Fmu] = &[
    fmu::<fixture_model::Oscillator>("fixture-export", "tests/fixture", None),
    fmu::<fmu_coarse::CoarseStage>("fmu-coarse-export", "fmu-coarse", Some("Coarse")),
    fmu::<fmu_fine::FineStage>("fmu-fine-export", "fmu-fine", Some("Fine")),
    fmu::<fmu_sensors::Sensors>("fmu-sensors-export", "fmu-sensors", Some("Sensors")),
    fmu::<fmu_controller::Controller>(
        "fmu-controller-export",
        "fmu-controller",
        Some("Controller"),
    ),
];

#[cfg(test)]
mod tests {
    use fmi_schema::fmi2::ModelDescription;

    use super::FMUS;

    #[test]
    fn every_model_description_reads_back_as_written() {
        for f in FMUS {
            let written = (f.description)().expect("valid table");
            let xml = f.xml().expect("valid table");
            let read = ModelDescription::from_xml(&xml).expect("readable");
            assert!(read == written, "{}: the XML does not read back", f.id);
        }
    }

    #[test]
    fn xml_round_trips_to_the_variable_table() {
        for f in FMUS {
            let xml = f.xml().expect("valid table");
            let parsed = ModelDescription::from_xml(&xml).expect("readable");
            let parsed = parsed.model_variables.variables;
            let table = (f.table)().expect("valid table");
            assert_eq!(parsed.len(), table.variables().len(), "{}", f.id);
            for (vr, (v, p)) in table.variables().iter().zip(&parsed).enumerate() {
                let causality = p.causality.as_ref().map(|c| c.parse());
                assert_eq!(
                    (&v.name, Ok(vr as u32), Some(Ok(v.causality))),
                    (&p.name, p.value_reference.parse(), causality)
                );
            }
        }
    }

    #[test]
    fn committed_model_descriptions_match_the_code() {
        let root = crate::package::workspace_root();
        for f in FMUS {
            let path = root.join("modelDescription").join(format!("{}.xml", f.id));
            let committed = std::fs::read_to_string(&path).unwrap_or_default();
            assert!(
                committed == f.xml().expect("valid table"),
                "{} is stale: run `cargo xtask descriptions`",
                path.display()
            );
        }
    }
}
