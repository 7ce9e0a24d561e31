//! The SSP reader, checks and writer on the two-moc fixture and broken variants of it.

use std::path::Path;

use super::error::{Location, Result};
use super::fixtures::{moc_model_description, step_size_hint, two_moc_ssd, write_system, B_SSV};
use super::package::SSD_NAME;
use super::ssd::ConnectorKind;
use super::*;
use crate::fmi::BaseType;

/// Reads `ssd` (with b.ssv = `ssv`) from a fresh folder; returns the folder too.
fn read(ssd: &str, ssv: &str) -> (tempfile::TempDir, Result<System>) {
    let dir = tempfile::tempdir().unwrap();
    let path = write_system(dir.path(), ssd, ssv);
    let system = System::from_file(&path);
    (dir, system)
}

/// The error of reading `ssd`, with the folder replaced by `DIR` so messages are comparable.
fn error_of(ssd: &str, ssv: &str) -> String {
    let (dir, system) = read(ssd, ssv);
    let message = system.expect_err("the system is refused").to_string();
    message.replace(&dir.path().display().to_string(), "DIR")
}

/// The line of the first line of the fixture containing `needle`.
fn line_with(text: &str, needle: &str) -> usize {
    1 + text
        .lines()
        .position(|l| l.contains(needle))
        .expect("needle in fixture")
}

#[test]
fn the_fixture_is_read_completely() {
    let ssd = two_moc_ssd(&step_size_hint("0.01"));
    let (dir, system) = read(&ssd, B_SSV);
    let system = system.unwrap();
    assert_eq!(system.name, "two_moc");
    assert_eq!(system.system_name, "pipes");
    assert_eq!((system.start_time, system.stop_time), (0.0, Some(0.5)));
    let base = system.base_step.as_ref().unwrap();
    assert_eq!(base.seconds, 0.005);
    assert_eq!(
        base.location.line,
        line_with(&ssd, "osp:FixedStepAlgorithm")
    );

    let names: Vec<_> = system.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["A", "B"]);
    let b = &system.components[1];
    assert_eq!(b.source, "resources/moc.fmu");
    assert_eq!(
        b.component_type.as_deref(),
        Some("application/x-fmu-sharedlibrary")
    );
    let hint = b.step_size_hint.as_ref().unwrap();
    assert_eq!(hint.seconds, 0.01);
    assert_eq!(hint.location.line, line_with(&ssd, "osp:StepSizeHint"));
    assert_eq!(system.components[0].step_size_hint, None);

    let input = b.connector("valve_flow_in").unwrap();
    assert_eq!(
        (input.kind, input.base_type),
        (ConnectorKind::Input, Some(BaseType::Real))
    );
    assert_eq!(
        input.location.line,
        line_with(&ssd, "name=\"valve_flow_in\"")
    );

    let binding = &b.parameter_bindings[0];
    assert_eq!(binding.source.as_deref(), Some("b.ssv"));
    assert_eq!(binding.set.name, "driven");
    let parameter = &binding.set.parameters[0];
    assert_eq!(parameter.name, "external_valve_flow");
    assert_eq!(parameter.value, ParameterValue::Boolean(true));
    assert_eq!(
        parameter.location,
        Location::new(&dir.path().join("b.ssv"), 4)
    );

    let connection = &system.connections[0];
    assert_eq!(
        (
            connection.start_element.as_str(),
            connection.start_connector.as_str()
        ),
        ("A", "valve_flow")
    );
    assert_eq!(
        (
            connection.end_element.as_str(),
            connection.end_connector.as_str()
        ),
        ("B", "valve_flow_in")
    );
    assert_eq!(
        connection.location.line,
        line_with(&ssd, "<ssd:Connection ")
    );
}

#[test]
fn inline_parameter_values_are_read() {
    let ssd = two_moc_ssd("").replace(
        r#"<ssd:ParameterBinding source="b.ssv"/>"#,
        r#"<ssd:ParameterBinding><ssd:ParameterValues>
            <ssv:ParameterSet version="1.0" name="inline"><ssv:Parameters>
              <ssv:Parameter name="cells"><ssv:Integer value="50"/></ssv:Parameter>
            </ssv:Parameters></ssv:ParameterSet>
          </ssd:ParameterValues></ssd:ParameterBinding>"#,
    );
    let (_dir, system) = read(&ssd, B_SSV);
    let binding = &system.unwrap().components[1].parameter_bindings[0];
    assert_eq!(binding.source, None);
    assert_eq!(binding.set.parameters[0].value, ParameterValue::Integer(50));
    assert_eq!(
        binding.set.parameters[0].location.line,
        line_with(&ssd, "name=\"cells\"")
    );
}

#[test]
fn malformed_xml_names_file_and_line() {
    let ssd = two_moc_ssd("").replacen(
        "</ssd:Connectors>",
        "</ssd:Connector><!-- mismatched -->",
        1,
    );
    let error = error_of(&ssd, B_SSV);
    let line = line_with(&ssd, "mismatched");
    assert!(
        error.starts_with(&format!("DIR/SystemStructure.ssd:{line}: malformed XML")),
        "{error}"
    );
}

#[test]
fn a_missing_attribute_names_element_and_line() {
    let ssd = two_moc_ssd("").replace(
        r#"<ssd:Connector name="valve_flow_in" kind="input">"#,
        r#"<ssd:Connector name="valve_flow_in">"#,
    );
    assert_eq!(
        error_of(&ssd, B_SSV),
        format!(
            "DIR/SystemStructure.ssd:{}: <ssd:Connector> lacks the required attribute 'kind'",
            line_with(&ssd, "name=\"valve_flow_in\"")
        )
    );
}

#[test]
fn a_malformed_ssv_names_the_ssv_file_and_line() {
    let ssv = B_SSV.replace(r#"value="true""#, r#"value="maybe""#);
    assert_eq!(
        error_of(&two_moc_ssd(""), &ssv),
        "DIR/b.ssv:4: parameter 'external_valve_flow': \"maybe\" is not a boolean (true/false/1/0)"
    );
}

#[test]
fn a_missing_ssv_names_the_binding() {
    let ssd = two_moc_ssd("").replace("source=\"b.ssv\"", "source=\"nope.ssv\"");
    let error = error_of(&ssd, B_SSV);
    let expected = format!(
        "DIR/SystemStructure.ssd:{}: parameter set 'nope.ssv' is missing from the package",
        line_with(&ssd, "nope.ssv")
    );
    assert!(error.starts_with(&expected), "{error}");
}

#[test]
fn a_parameter_set_outside_the_package_is_refused_naming_the_binding() {
    let outside = tempfile::tempdir().unwrap();
    let absolute = outside.path().join("b.ssv");
    std::fs::write(&absolute, B_SSV).unwrap();
    for source in ["../b.ssv", absolute.to_str().unwrap()] {
        let ssd = two_moc_ssd("").replace("source=\"b.ssv\"", &format!("source=\"{source}\""));
        let error = error_of(&ssd, B_SSV);
        let expected = format!(
            "DIR/SystemStructure.ssd:{}: parameter set '{source}' is not a relative path inside the package (no absolute path, no '..')",
            line_with(&ssd, "ParameterBinding source")
        );
        assert_eq!(error, expected);
    }
}

#[test]
fn an_archive_unpacks_only_what_the_ssd_names_and_its_errors_name_the_archive() {
    let dir = tempfile::tempdir().unwrap();
    let (ssd, out) = packaged_two_moc(dir.path());
    // An extra entry that nothing names.
    let mut zip = zip::ZipWriter::new_append(std::fs::OpenOptions::new().read(true).write(true).open(&out).unwrap()).unwrap();
    zip.start_file("unused.bin", zip::write::SimpleFileOptions::default()).unwrap();
    zip.finish().unwrap();

    let package = SspPackage::open(&out).unwrap();
    let unpacked = package.component_fmu("A").unwrap();
    let root = unpacked.parent().unwrap().parent().unwrap().to_owned();
    let mut files: Vec<String> = std::fs::read_dir(&root).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    files.sort();
    assert_eq!(files, ["SystemStructure.ssd", "b.ssv", "resources"]);
    drop(package);
    assert!(!root.exists(), "the unpacked files go with the package");

    std::fs::write(&ssd, two_moc_ssd("").replace("</ssd:Elements>", "</ssd:Element>")).unwrap();
    let mut zip = zip::ZipWriter::new(std::fs::File::create(dir.path().join("bad.ssp")).unwrap());
    zip.start_file(SSD_NAME, zip::write::SimpleFileOptions::default()).unwrap();
    std::io::Write::write_all(&mut zip, std::fs::read(&ssd).unwrap().as_slice()).unwrap();
    zip.finish().unwrap();
    let error = SspPackage::open(&dir.path().join("bad.ssp")).err().unwrap().to_string();
    let line = line_with(&two_moc_ssd(""), "</ssd:Elements>");
    assert!(
        error.starts_with(&format!("{}/{SSD_NAME}:{line}: malformed XML", dir.path().join("bad.ssp").display())),
        "{error}"
    );
}

#[test]
fn an_unknown_connector_names_component_connector_and_line() {
    let ssd = two_moc_ssd("").replace(
        r#"startConnector="valve_flow""#,
        r#"startConnector="valve_flux""#,
    );
    assert_eq!(
        error_of(&ssd, B_SSV),
        format!(
            "DIR/SystemStructure.ssd:{}: connection names connector 'valve_flux', which component 'A' does not declare",
            line_with(&ssd, "<ssd:Connection ")
        )
    );
}

#[test]
fn a_declared_type_mismatch_is_refused() {
    let ssd = two_moc_ssd("").replace(
        r#"<ssd:Connector name="valve_flow_in" kind="input"><ssc:Real/>"#,
        r#"<ssd:Connector name="valve_flow_in" kind="input"><ssc:Integer/>"#,
    );
    assert_eq!(
        error_of(&ssd, B_SSV),
        format!(
            "DIR/SystemStructure.ssd:{}: connection A.valve_flow -> B.valve_flow_in: type mismatch, Real -> Integer",
            line_with(&ssd, "<ssd:Connection ")
        )
    );
}

#[test]
fn a_connection_must_go_from_output_to_input() {
    let ssd = two_moc_ssd("").replace(
        r#"startElement="A" startConnector="valve_flow" endElement="B" endConnector="valve_flow_in""#,
        r#"startElement="B" startConnector="valve_flow_in" endElement="A" endConnector="valve_flow""#,
    );
    assert!(error_of(&ssd, B_SSV)
        .ends_with("connection B.valve_flow_in (input) -> A.valve_flow (output) must go from an output to an input"));
}

#[test]
fn an_input_with_two_sources_is_refused_naming_both_lines() {
    let connection = r#"<ssd:Connection startElement="A" startConnector="valve_flow" endElement="B" endConnector="valve_flow_in"/>"#;
    let ssd = two_moc_ssd("").replace(
        connection,
        &format!("{connection}\n      <ssd:Connection startElement=\"B\" startConnector=\"valve_flow\" endElement=\"B\" endConnector=\"valve_flow_in\"/>"),
    );
    let first = line_with(&ssd, "<ssd:Connection ");
    assert_eq!(
        error_of(&ssd, B_SSV),
        format!(
            "DIR/SystemStructure.ssd:{}: input B.valve_flow_in has a second source (the first connection is at line {first})",
            first + 1
        )
    );
}

#[test]
fn osp_annotations_elsewhere_are_refused() {
    let ssd = two_moc_ssd("").replace(
        "<ssd:System name=\"pipes\">",
        "<ssd:System name=\"pipes\">\n<ssd:Annotations><ssc:Annotation type=\"com.opensimulationplatform\"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"0.01\"/></osp:Algorithm></ssc:Annotation></ssd:Annotations>",
    );
    let error = error_of(&ssd, B_SSV);
    assert!(
        error.ends_with(&format!(
            "SystemStructure.ssd:{}: <osp:FixedStepAlgorithm> must be inside ssd:DefaultExperiment/ssd:Annotations/ssc:Annotation/osp:Algorithm (where libcosim reads it)",
            line_with(&ssd, "<ssd:System name") + 1
        )),
        "{error}"
    );
}

#[test]
fn ssp_2_and_non_standard_prefixes_are_refused() {
    let error = error_of(
        &two_moc_ssd("").replace(
            "version=\"1.0\" name=\"two_moc\"",
            "version=\"2.0\" name=\"two_moc\"",
        ),
        B_SSV,
    );
    assert!(
        error.ends_with("SSP version \"2.0\" is not supported (SSP 1.0 only)"),
        "{error}"
    );
    let renamed = two_moc_ssd("").replace("ssd:", "s:");
    assert!(error_of(&renamed, B_SSV)
        .contains("expected <ssd:SystemStructureDescription> (standard prefix ssd:)"));
}

fn resolve(ssd: &str) -> Result<Vec<ResolvedConnection>> {
    let (_dir, system) = read(ssd, B_SSV);
    let moc = moc_model_description();
    resolve_connections(&system.unwrap(), &[&moc, &moc])
}

#[test]
fn connections_resolve_to_the_fmus_value_references() {
    let moc = moc_model_description();
    let resolved = resolve(&two_moc_ssd("")).unwrap();
    assert_eq!(
        resolved,
        [ResolvedConnection {
            start: 0,
            start_vr: moc.variable("valve_flow").unwrap().value_reference,
            end: 1,
            end_vr: moc.variable("valve_flow_in").unwrap().value_reference,
            base_type: BaseType::Real,
        }]
    );
}

#[test]
fn a_connector_that_the_fmu_lacks_names_component_connector_and_line() {
    let ssd = two_moc_ssd("")
        .replace(
            r#"name="valve_flow" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="B""#,
            r#"name="valve_flux" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="B""#,
        )
        .replace(
            r#"startConnector="valve_flow""#,
            r#"startConnector="valve_flux""#,
        );
    let error = resolve(&ssd).err().unwrap().to_string();
    assert!(
        error.ends_with(&format!(
            "SystemStructure.ssd:{}: component 'A': connector 'valve_flux' is not a variable of its FMU 'moc' (resources/moc.fmu)",
            line_with(&ssd, "valve_flux")
        )),
        "{error}"
    );
}

#[test]
fn a_type_or_causality_that_differs_from_the_fmu_is_refused() {
    // Both ends declared Integer: consistent in the .ssd, wrong for the FMU.
    let ssd = two_moc_ssd("").replace("<ssc:Real/>", "<ssc:Integer/>");
    let error = resolve(&ssd).err().unwrap().to_string();
    assert!(
        error.ends_with(&format!(
            "SystemStructure.ssd:{}: component 'A': connector 'valve_flow' is declared Integer but the FMU's variable is Real",
            line_with(&ssd, "name=\"valve_flow\"")
        )),
        "{error}"
    );
    // pipe_length is a parameter of the FMU, declared here as an output.
    let ssd = two_moc_ssd("")
        .replace(
            r#"name="valve_flow" kind="output""#,
            r#"name="pipe_length" kind="output""#,
        )
        .replace(
            r#"startElement="A" startConnector="valve_flow""#,
            r#"startElement="A" startConnector="pipe_length""#,
        );
    let error = resolve(&ssd).err().unwrap().to_string();
    assert!(
        error.ends_with("component 'A': connector 'pipe_length' is declared output but the FMU's variable has causality parameter"),
        "{error}"
    );
}

#[test]
fn bound_parameters_must_be_settable_variables_of_the_right_type() {
    let moc = moc_model_description();
    let (_dir, system) = read(&two_moc_ssd(""), B_SSV);
    let system = system.unwrap();
    let values = binding_assignments(&system.components[1], &moc).unwrap();
    let external = moc.variable("external_valve_flow").unwrap().value_reference;
    assert_eq!(
        values,
        [Assignment {
            value_reference: external,
            value: ParameterValue::Boolean(true)
        }]
    );

    let wrong_type = B_SSV.replace(r#"<ssv:Boolean value="true"/>"#, r#"<ssv:Real value="1"/>"#);
    let (_dir, system) = read(&two_moc_ssd(""), &wrong_type);
    let error = binding_assignments(&system.unwrap().components[1], &moc)
        .err()
        .unwrap()
        .to_string();
    assert!(
        error.ends_with("b.ssv:4: component 'B': parameter 'external_valve_flow': the FMU's variable is Boolean, the value is Real"),
        "{error}"
    );
    let output = B_SSV.replace("external_valve_flow", "valve_flow");
    let (_dir, system) = read(&two_moc_ssd(""), &output);
    let error = binding_assignments(&system.unwrap().components[1], &moc)
        .err()
        .unwrap()
        .to_string();
    assert!(
        error.ends_with("variable of causality output cannot be set (only parameters and inputs)"),
        "{error}"
    );

    assert_eq!(
        assignment_from_text(&moc, "cells", "x").err().unwrap(),
        "\"x\" is not a valid Integer value"
    );
    assert_eq!(
        assignment_from_text(&moc, "cels", "1").err().unwrap(),
        "no variable of that name in FMU 'moc'"
    );
    assert_eq!(
        assignment_from_text(&moc, "pipe_length", "12.5")
            .unwrap()
            .value,
        ParameterValue::Real(12.5)
    );
}

/// The two-moc system packaged as `dir`/two.ssp with a fake FMU (the writer does not read
/// it); returns the .ssd and the .ssp.
fn packaged_two_moc(dir: &Path) -> (std::path::PathBuf, std::path::PathBuf) {
    let ssd = write_system(dir, &two_moc_ssd(""), B_SSV);
    let fake_fmu = dir.join("any name.fmu");
    std::fs::write(&fake_fmu, b"not checked by the writer").unwrap();
    let out = dir.join("two.ssp");
    let fmus = [PackagedFmu {
        source: "resources/moc.fmu",
        path: &fake_fmu,
    }];
    write_ssp(&out, &ssd, SsdVariant::AsWritten, &fmus, &[&dir.join("b.ssv")]).unwrap();
    (ssd, out)
}

#[test]
fn written_packages_open_again_and_a_missing_fmu_names_the_component() {
    let dir = tempfile::tempdir().unwrap();
    let (_, out) = packaged_two_moc(dir.path());

    let package = SspPackage::open(&out).unwrap();
    assert_eq!(package.system.components.len(), 2);
    assert_eq!(package.system.file, out.join(SSD_NAME));
    assert_eq!(
        package.system.components[1].parameter_bindings[0]
            .set
            .parameters[0]
            .location
            .file,
        out.join("b.ssv")
    );
    let fmu = package.component_fmu("B").unwrap();
    assert_eq!(std::fs::read(fmu).unwrap(), b"not checked by the writer");

    // The unpacked folder is used in place; an FMU missing from it names the component.
    let error = SspPackage::open(dir.path())
        .unwrap()
        .component_fmu("A")
        .err()
        .unwrap()
        .to_string();
    assert!(
        error.ends_with(&format!(
            "SystemStructure.ssd:{}: component 'A': FMU 'resources/moc.fmu' is missing from the package",
            line_with(&two_moc_ssd(""), "<ssd:Component name=\"A\"")
        )),
        "{error}"
    );
}

#[test]
fn the_writer_refuses_incomplete_packages() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = write_system(dir.path(), &two_moc_ssd(""), B_SSV);
    let fmu = dir.path().join("moc.fmu");
    std::fs::write(&fmu, b"x").unwrap();
    let out = dir.path().join("two.ssp");
    let error = write_ssp(
        &out,
        &ssd,
        SsdVariant::AsWritten,
        &[PackagedFmu {
            source: "resources/moc.fmu",
            path: &fmu,
        }],
        &[],
    )
    .err()
    .unwrap()
    .to_string();
    assert!(
        error.ends_with("parameter set 'b.ssv' is bound but not among the .ssv files to package"),
        "{error}"
    );
    let error = write_ssp(&out, &ssd, SsdVariant::AsWritten, &[], &[Path::new(&dir.path().join("b.ssv"))])
        .err()
        .unwrap()
        .to_string();
    assert!(
        error.ends_with("component 'A': no FMU given for its source 'resources/moc.fmu'"),
        "{error}"
    );
    assert!(!out.exists());
}
