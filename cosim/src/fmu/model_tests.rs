//! modelDescription.xml parsing: types, causalities, units, feedthrough, and errors that name
//! the variable.

use std::path::Path;

use super::*;
use crate::master::Dependencies;

const MD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="spring" guid="{abc}" generationTool="test">
  <CoSimulation modelIdentifier="spring" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions><Unit name="N"/></UnitDefinitions>
  <TypeDefinitions><SimpleType name="Force"><Real quantity="Force" unit="N"/></SimpleType></TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.005"/>
  <ModelVariables>
    <ScalarVariable name="F" valueReference="0" causality="input"><Real declaredType="Force" start="0"/></ScalarVariable>
    <ScalarVariable name="x" valueReference="1" causality="output" variability="continuous"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="a" valueReference="2" causality="output"><Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="m" valueReference="3" causality="parameter" variability="fixed"><Real start="1.5" unit="kg"/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="4" causality="parameter" variability="fixed"><Integer start="2"/></ScalarVariable>
    <ScalarVariable name="slack" valueReference="5" causality="output"><Boolean/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies="1"/>
      <Unknown index="6"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
"#;

fn parse(text: &str) -> Result<ModelDescription, String> {
    ModelDescription::parse(text, Path::new("spring.fmu/modelDescription.xml"))
        .map_err(|e| e.to_string())
}

#[test]
fn parses_variables_with_types_causalities_and_units() {
    let md = parse(MD).unwrap();
    assert_eq!(
        (md.model_name.as_str(), md.guid.as_str()),
        ("spring", "{abc}")
    );
    assert_eq!(md.co_simulation.model_identifier, "spring");
    assert!(md.co_simulation.can_handle_variable_step);
    assert_eq!(md.default_experiment.step_size, Some(0.005));
    let f = &md.variables[0];
    assert_eq!(
        (f.ty, f.causality, f.variability),
        (
            VariableType::Real,
            Causality::Input,
            Variability::Continuous
        )
    );
    assert_eq!(
        f.unit.as_deref(),
        Some("N"),
        "unit comes from the declared type"
    );
    let mode = &md.variables[4];
    assert_eq!(
        (mode.ty, mode.value_reference, mode.start.as_deref()),
        (VariableType::Integer, 4, Some("2"))
    );
    assert_eq!(
        md.variables[5].variability,
        Variability::Discrete,
        "non-Real default variability"
    );
}

#[test]
fn feedthrough_follows_declared_dependencies() {
    let md = parse(MD).unwrap();
    let slave = slave_description(&md);
    assert!(
        !slave.feeds_through(0, 1),
        "empty dependencies: no feedthrough"
    );
    assert!(slave.feeds_through(0, 2), "a depends on F");
    assert!(
        slave.feeds_through(0, 5),
        "absent attribute: depends on everything"
    );
    assert_eq!(md.output_dependencies[&1], Dependencies::On(vec![]));
}

#[test]
fn outputs_missing_from_model_structure_depend_on_everything() {
    let md = parse(&MD.replace(r#"<Unknown index="2" dependencies=""/>"#, "")).unwrap();
    assert_eq!(md.output_dependencies[&1], Dependencies::All);
}

#[test]
fn errors_name_the_file_and_variable() {
    let cases = [
        (MD.replace(r#"fmiVersion="2.0""#, r#"fmiVersion="3.0""#), "only FMI 2.0"),
        (MD.replace(r#"<CoSimulation modelIdentifier="spring" canHandleVariableCommunicationStepSize="true"/>"#, ""), "does not support co-simulation"),
        (MD.replace(r#"valueReference="3""#, r#"valueReference="-3""#), "ScalarVariable 'm': valueReference '-3'"),
        (MD.replace(r#"causality="parameter" variability="fixed"><Integer"#, r#"causality="sometimes" variability="fixed"><Integer"#), "ScalarVariable 'mode': unknown causality 'sometimes'"),
        (MD.replace(r#"<Boolean/>"#, ""), "ScalarVariable 'slack': no type element"),
        (MD.replace(r#"dependencies="1""#, r#"dependencies="9""#), "dependency '9' is not a variable index"),
        (MD.replace(r#"canHandleVariableCommunicationStepSize="true""#, r#"canHandleVariableCommunicationStepSize="yes""#), "is not a boolean"),
    ];
    for (text, want) in cases {
        let err = parse(&text).unwrap_err();
        assert!(
            err.starts_with("spring.fmu/modelDescription.xml: ") && err.contains(want),
            "'{err}' lacks '{want}'"
        );
    }
}

#[test]
fn the_master_sees_the_variables_in_its_own_terms() {
    use crate::master;
    let slave = slave_description(&parse(MD).unwrap());
    assert_eq!(slave.name, "spring");
    let seen: Vec<(&str, u32, master::VarType, master::Causality)> = slave
        .variables
        .iter()
        .map(|v| (v.name.as_str(), v.value_reference, v.ty, v.causality))
        .collect();
    assert_eq!(
        seen[..],
        [
            ("F", 0, master::VarType::Real, master::Causality::Input),
            ("x", 1, master::VarType::Real, master::Causality::Output),
            ("a", 2, master::VarType::Real, master::Causality::Output),
            ("m", 3, master::VarType::Real, master::Causality::Parameter),
            (
                "mode",
                4,
                master::VarType::Integer,
                master::Causality::Parameter
            ),
            (
                "slack",
                5,
                master::VarType::Boolean,
                master::Causality::Output
            ),
        ]
    );
    assert_eq!(slave.output_dependencies[&2], Dependencies::On(vec![0]));
}
