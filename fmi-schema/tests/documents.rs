//! The documents read as the standards' own examples and other tools write them, and read
//! back what this crate writes.

use fmi_schema::fmi2::{BaseType, Causality, ModelDescription, TypeElement, TypeElementError};
use fmi_schema::ssp::{
    Component, Connection, Connections, Connector, ConnectorReal, Elements, Parameter,
    ParameterSet, Parameters, System, SystemStructureDescription, ValueElementError, NS_SSC,
    NS_SSD, NS_SSV,
};
use fmi_schema::{Attr, Indices};

/// A model description in the style of the FMI reference FMUs: type definitions, an
/// enumeration, a derivative, every attribute the importer reads.
const REFERENCE_STYLE: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="BouncingBall" guid="{1AE5E10D-9521-4DE3-80B9-D0EAAA7D5AF1}"
  description="This model calculates the trajectory" generationTool="Reference FMUs" numberOfEventIndicators="1">
  <CoSimulation modelIdentifier="BouncingBall" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="1">
    <SourceFiles><File name="all.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Acceleration"><Real quantity="Acceleration" unit="m/s2"/></SimpleType>
    <SimpleType name="Mode"><Enumeration><Item name="a" value="1"/><Item name="b" value="2"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <LogCategories><Category name="logEvents" description="Log events"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="1e-2"/>
  <VendorAnnotations><Tool name="x"><any/></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="h" valueReference="1" causality="output" initial="exact"><Real start="1" unit="m"/></ScalarVariable>
    <ScalarVariable name="der(v)" valueReference="4"><Real declaredType="Acceleration" derivative="3"/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="5" causality="parameter" variability="fixed"><Enumeration declaredType="Mode" start="2"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies=""/></Outputs>
    <Derivatives><Unknown index="3" dependencies="2" dependenciesKind="dependent"/></Derivatives>
    <InitialUnknowns><Unknown index="2"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;

#[test]
fn a_reference_style_model_description_reads_with_every_attribute_the_importer_needs() {
    let md = ModelDescription::from_xml(REFERENCE_STYLE).unwrap();
    assert_eq!(md.model_name, "BouncingBall");
    let cs = md.co_simulation.as_ref().unwrap();
    assert_eq!(cs.model_identifier, "BouncingBall");
    assert_eq!(
        cs.can_get_and_set_fmu_state.as_ref().unwrap().parse(),
        Ok(true)
    );
    let step = md.default_experiment.as_ref().unwrap().step_size.as_ref();
    assert_eq!(step.unwrap().parse(), Ok(0.01));
    let types = &md.type_definitions.as_ref().unwrap().simple_types;
    assert_eq!(
        types[0].real.as_ref().unwrap().unit.as_deref(),
        Some("m/s2")
    );
    assert_eq!(types[1].enumeration.as_ref().unwrap().items.len(), 2);
    let vars = &md.model_variables.variables;
    assert_eq!(vars.len(), 4);
    assert_eq!(
        vars[0].causality.as_ref().unwrap().parse(),
        Ok(Causality::Independent)
    );
    assert!(
        vars[2].causality.is_none(),
        "absent causality stays absent (local)"
    );
    let der = vars[2].type_element().unwrap();
    assert_eq!(der.declared_type(), Some("Acceleration"));
    let mode = vars[3].type_element().unwrap();
    assert!(matches!(mode, TypeElement::Enumeration(_)));
    assert_eq!(mode.base_type(), BaseType::Integer);
    assert_eq!(mode.start(), Some("2"));
    let structure = md.model_structure.as_ref().unwrap();
    let out = &structure.outputs.as_ref().unwrap().unknowns[0];
    assert_eq!(
        out.dependencies.as_ref().unwrap().parse(),
        Ok(Indices(vec![]))
    );
    let init = &structure.initial_unknowns.as_ref().unwrap().unknowns[0];
    assert!(init.dependencies.is_none(), "absent: depends on everything");
    let again = ModelDescription::from_xml(&md.to_xml().unwrap()).unwrap();
    assert_eq!(again, md);
}

#[test]
fn bad_attributes_are_kept_as_written_for_the_importer_to_report() {
    let text = REFERENCE_STYLE
        .replace(r#"valueReference="4""#, r#"valueReference="four""#)
        .replace(r#"causality="output""#, r#"causality="outlet""#);
    let md = ModelDescription::from_xml(&text).unwrap();
    let vars = &md.model_variables.variables;
    let vr = vars[2].value_reference.parse().unwrap_err();
    assert_eq!(vr.to_string(), "'four' is not an unsigned integer");
    let c = vars[1].causality.as_ref().unwrap().parse().unwrap_err();
    assert!(
        c.to_string()
            .starts_with("'outlet' is not one of parameter"),
        "{c}"
    );
}

#[test]
fn a_variable_needs_exactly_one_type_element() {
    let none = REFERENCE_STYLE.replace("<Real/></ScalarVariable>", "</ScalarVariable>");
    let md = ModelDescription::from_xml(&none).unwrap();
    let e = md.model_variables.variables[0].type_element().unwrap_err();
    assert_eq!(e, TypeElementError::Missing);
    let two = REFERENCE_STYLE.replace(
        "<Real/></ScalarVariable>",
        "<Real/><Integer/></ScalarVariable>",
    );
    let md = ModelDescription::from_xml(&two).unwrap();
    let e = md.model_variables.variables[0].type_element().unwrap_err();
    assert_eq!(e, TypeElementError::Several);
}

#[test]
fn a_missing_required_attribute_is_named() {
    let text = REFERENCE_STYLE.replace(r#" guid="{1AE5E10D-9521-4DE3-80B9-D0EAAA7D5AF1}""#, "");
    let e = ModelDescription::from_xml(&text).unwrap_err();
    assert!(e.to_string().contains("guid"), "{e}");
}

fn small_system() -> SystemStructureDescription {
    let connector = |name: &str, kind: &str| Connector {
        name: name.into(),
        kind: kind.into(),
        real: Some(ConnectorReal::default()),
        ..Connector::default()
    };
    let component = |name: &str, c: Connector| Component {
        name: name.into(),
        source: format!("resources/{name}.fmu"),
        kind: Some(fmi_schema::ssp::FMU_TYPE.into()),
        connectors: Some(fmi_schema::ssp::Connectors {
            connectors: vec![c],
        }),
        ..Component::default()
    };
    SystemStructureDescription {
        version: "1.0".into(),
        name: Some("pair".into()),
        xmlns_ssd: Some(NS_SSD.into()),
        xmlns_ssc: Some(NS_SSC.into()),
        system: System {
            name: "pair".into(),
            elements: Some(Elements {
                components: vec![
                    component("A", connector("y", "output")),
                    component("B", connector("u", "input")),
                ],
                systems: vec![],
            }),
            connections: Some(Connections {
                connections: vec![Connection {
                    start_element: Some("A".into()),
                    start_connector: "y".into(),
                    end_element: Some("B".into()),
                    end_connector: "u".into(),
                    ..Connection::default()
                }],
            }),
            ..System::default()
        },
        ..SystemStructureDescription::default()
    }
}

#[test]
fn a_system_is_written_with_the_ssp_prefixes_and_reads_back() {
    let ssd = small_system();
    let text = ssd.to_xml().unwrap();
    assert!(text.starts_with(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssd:SystemStructureDescription"
    ));
    for tag in [
        "<ssd:System ",
        "<ssd:Elements>",
        "<ssd:Component ",
        "<ssd:Connector ",
        "<ssc:Real/>",
        "<ssd:Connection ",
    ] {
        assert!(text.contains(tag), "{tag} in\n{text}");
    }
    assert!(text.contains(&format!("xmlns:ssd=\"{NS_SSD}\"")), "{text}");
    assert_eq!(SystemStructureDescription::from_xml(&text).unwrap(), ssd);
}

#[test]
fn a_system_reads_whatever_prefix_its_namespaces_are_bound_to() {
    let text = small_system()
        .to_xml()
        .unwrap()
        .replace("ssd:", "s:")
        .replace("xmlns:ssd", "xmlns:s")
        .replace("ssc:", "c:")
        .replace("xmlns:ssc", "xmlns:c");
    let read = SystemStructureDescription::from_xml(&text).unwrap();
    assert_eq!(read.system, small_system().system);
}

#[test]
fn parameter_sets_round_trip_and_name_their_value_element() {
    let set = ParameterSet {
        version: Some("1.0".into()),
        name: Some("scenario".into()),
        xmlns_ssv: Some(NS_SSV.into()),
        xmlns_ssc: None,
        parameters: Some(Parameters {
            parameters: vec![
                Parameter::real("speed", 0.3),
                Parameter::integer("wind_seed", 7),
                Parameter::boolean("enable_hinf", true),
                Parameter::string("trajectory", "circle"),
            ],
        }),
    };
    let text = set.to_xml().unwrap();
    assert!(text.contains(r#"<ssv:Real value="0.3"/>"#), "{text}");
    let read = ParameterSet::from_xml(&text).unwrap();
    assert_eq!(read, set);
    let params = &read.parameters.as_ref().unwrap().parameters;
    assert_eq!(params[3].value().unwrap().text(), "circle");
    let empty = Parameter {
        name: "x".into(),
        ..Parameter::default()
    };
    assert_eq!(empty.value(), Err(ValueElementError::Missing));
    let both = Parameter {
        integer: Parameter::integer("x", 1).integer,
        ..Parameter::real("x", 1.0)
    };
    assert_eq!(both.value(), Err(ValueElementError::Several));
    let raw: Attr<f64> = Attr::from_raw("fast");
    assert!(raw.parse().is_err());
}
