//! SSP reader tests on small hand-written descriptions.

use std::io::Write;
use std::path::Path;

use super::*;
use crate::master::VarType;

const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="demo"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations">
  <ssd:System name="sys">
    <ssd:Elements>
      <ssd:Component name="plant" source="resources/plant.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="x" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="plant-params">
                <ssv:Parameters>
                  <ssv:Parameter name="mass"><ssv:Real value="2.5"/></ssv:Parameter>
                  <ssv:Parameter name="enabled"><ssv:Boolean value="true"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
          <ssd:ParameterBinding source="ctrl.ssv" prefix="p_"/>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="ctrl" source="resources/ctrl.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="plant" startConnector="x" endElement="ctrl" endConnector="x"/>
      <ssd:Connection startElement="ctrl" startConnector="u" endElement="plant" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="12.5">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.005"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#;

const SSV: &str = r#"<?xml version="1.0"?>
<ssv:ParameterSet version="1.0" name="gains" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssv:Parameters>
    <ssv:Parameter name="k"><ssv:Integer value="3"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#;

fn write_demo(dir: &Path) -> std::path::PathBuf {
    std::fs::write(dir.join("ctrl.ssv"), SSV).unwrap();
    let ssd = dir.join("SystemStructure.ssd");
    std::fs::write(&ssd, SSD).unwrap();
    ssd
}

#[test]
fn reads_components_connections_parameters_and_step() {
    let dir = tempfile::tempdir().unwrap();
    let sys = SystemDescription::load(&write_demo(dir.path())).unwrap();
    assert_eq!(sys.name, "demo");
    let names: Vec<&str> = sys.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["plant", "ctrl"]);
    assert_eq!(
        sys.components[0].source,
        dir.path().join("resources/plant.fmu")
    );
    assert_eq!(sys.connections.len(), 2);
    assert_eq!(
        (
            sys.connections[1].from.component.as_str(),
            sys.connections[1].from.variable.as_str()
        ),
        ("ctrl", "u")
    );
    let params: Vec<(String, String, Option<VarType>)> = sys
        .parameters
        .iter()
        .map(|p| (p.target.variable.clone(), p.value.clone(), p.declared))
        .collect();
    assert_eq!(
        params,
        [
            ("mass".into(), "2.5".into(), Some(VarType::Real)),
            ("enabled".into(), "true".into(), Some(VarType::Boolean)),
            ("p_k".into(), "3".into(), Some(VarType::Integer)),
        ]
    );
    assert!(sys.parameters[2].origin.contains("ctrl.ssv"));
    assert_eq!(
        (sys.start_time, sys.stop_time, sys.step_size),
        (Some(0.0), Some(12.5), Some(0.005))
    );
}

#[test]
fn reads_the_same_system_from_an_ssp_archive() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("demo.ssp");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    for (name, text) in [("SystemStructure.ssd", SSD), ("ctrl.ssv", SSV)] {
        zip.start_file(name, zip::write::SimpleFileOptions::default())
            .unwrap();
        zip.write_all(text.as_bytes()).unwrap();
    }
    zip.finish().unwrap();
    let sys = SystemDescription::load(&path).unwrap();
    assert_eq!(sys.file, path);
    assert_eq!(sys.parameters.len(), 3);
    assert!(sys.components[1].source.ends_with("resources/ctrl.fmu"));
    assert!(sys.components[1].source.starts_with(std::env::temp_dir()));
}

#[test]
fn syntax_error_names_file_line_and_column() {
    let broken = SSD.replace("</ssd:Elements>", "</ssd:Element>");
    let err = SystemDescription::parse(&broken, Path::new("sys.ssd"), Path::new(".")).unwrap_err();
    let text = err.to_string();
    let line = SSD
        .lines()
        .position(|l| l.contains("</ssd:Elements>"))
        .unwrap()
        + 1;
    // The end tag starts after four spaces of indentation: column 5.
    assert!(
        text.starts_with(&format!("sys.ssd:{line}:5: XML syntax error")),
        "{text}"
    );
}

#[test]
fn unsupported_features_are_named() {
    let cases = [
        (
            SSD.replace(
                r#"endConnector="u"/>"#,
                r#"endConnector="u"><ssc:LinearTransformation factor="2"/></ssd:Connection>"#,
            ),
            "LinearTransformation",
        ),
        (
            SSD.replace(r#"startElement="ctrl" "#, ""),
            "system's own connectors",
        ),
        (
            SSD.replace(
                r#"version="1.0" name="demo""#,
                r#"version="2.0" name="demo""#,
            ),
            "not SSP 1.x",
        ),
        (
            SSD.replace(r#"name="ctrl" source"#, r#"name="plant" source"#),
            "Component 'plant': the name is used twice",
        ),
        (
            SSD.replace(r#"stopTime="12.5""#, r#"stopTime="long""#),
            "DefaultExperiment@stopTime: 'long' is not a number",
        ),
    ];
    let dir = tempfile::tempdir().unwrap();
    write_demo(dir.path());
    for (text, want) in cases {
        let err = SystemDescription::parse(&text, Path::new("s.ssd"), dir.path())
            .unwrap_err()
            .to_string();
        assert!(
            err.contains(want) && err.starts_with("s.ssd"),
            "'{err}' lacks '{want}'"
        );
    }
}

#[test]
fn missing_ssv_and_missing_attribute_are_errors_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("SystemStructure.ssd"), SSD).unwrap();
    let err = SystemDescription::load(&dir.path().join("SystemStructure.ssd"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("ctrl.ssv") && err.contains("cannot read"),
        "{err}"
    );
    let no_source = SSD.replace(r#" source="resources/ctrl.fmu""#, "");
    let err = SystemDescription::parse(&no_source, Path::new("s.ssd"), dir.path())
        .unwrap_err()
        .to_string();
    assert!(err.starts_with("s.ssd") && err.contains("source"), "{err}");
}

#[test]
fn a_parameter_set_for_the_system_names_component_and_variable() {
    let text = r#"<?xml version="1.0"?>
<ssv:ParameterSet version="1.0" name="scenario" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssv:Parameters>
    <ssv:Parameter name="plant.mass"><ssv:Real value="2.5"/></ssv:Parameter>
    <ssv:Parameter name="ctrl.der(x).y"><ssv:String value="on"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#;
    let set = parse_system_parameters(text, Path::new("s.ssv")).unwrap();
    let got: Vec<(&str, &str, &str, Option<VarType>)> = set
        .iter()
        .map(|p| {
            let t = &p.target;
            (
                t.component.as_str(),
                t.variable.as_str(),
                p.value.as_str(),
                p.declared,
            )
        })
        .collect();
    assert_eq!(
        got,
        [
            ("plant", "mass", "2.5", Some(VarType::Real)),
            ("ctrl", "der(x).y", "on", Some(VarType::String)),
        ]
    );
    assert_eq!(
        set[0].origin,
        "s.ssv: ParameterSet 'scenario' Parameter 'plant.mass'"
    );
    let err = parse_system_parameters(&text.replace("plant.mass", "mass"), Path::new("s.ssv"))
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with("s.ssv: ParameterSet 'scenario' Parameter 'mass': expected COMPONENT."),
        "{err}"
    );
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("scenario.ssv");
    std::fs::write(&file, text).unwrap();
    assert_eq!(load_system_parameters(&file).unwrap().len(), 2);
    let missing = load_system_parameters(&dir.path().join("none.ssv")).unwrap_err();
    assert!(
        missing.to_string().contains("none.ssv: cannot read"),
        "{missing}"
    );
}
