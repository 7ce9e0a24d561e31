//! Test fixture shared by the ssp and master tests: two moc pipes, A driving B's valve flow.
//! A runs its built-in closure; B (`external_valve_flow = true` from b.ssv) takes A's
//! `valve_flow` as `valve_flow_in`. Base step 5 ms, 0.5 s; B optionally at a step-size hint.

use std::path::{Path, PathBuf};

/// The .ssd; `b_annotations` is inserted into component B (e.g. an OSP step-size hint).
pub fn two_moc_ssd(b_annotations: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="two_moc"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations">
  <ssd:System name="pipes">
    <ssd:Elements>
      <ssd:Component name="A" source="resources/moc.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="valve_flow" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="B" source="resources/moc.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="valve_flow_in" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="valve_flow" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="b.ssv"/>
        </ssd:ParameterBindings>{b_annotations}
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="A" startConnector="valve_flow" endElement="B" endConnector="valve_flow_in"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.5">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.005"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#
    )
}

/// Component B's OSP step-size hint annotation.
pub fn step_size_hint(seconds: &str) -> String {
    format!(
        r#"
        <ssd:Annotations>
          <ssc:Annotation type="com.opensimulationplatform"><osp:StepSizeHint value="{seconds}"/></ssc:Annotation>
        </ssd:Annotations>"#
    )
}

pub const B_SSV: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet version="1.0" name="driven" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssv:Parameters>
    <ssv:Parameter name="external_valve_flow"><ssv:Boolean value="true"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#;

/// Writes `ssd` as SystemStructure.ssd and `ssv` as b.ssv into `dir`; returns the .ssd path.
pub fn write_system(dir: &Path, ssd: &str, ssv: &str) -> PathBuf {
    let path = dir.join(super::package::SSD_NAME);
    std::fs::write(&path, ssd).unwrap();
    std::fs::write(dir.join("b.ssv"), ssv).unwrap();
    path
}

/// The checked-in moc model description (the reviewed interface contract).
pub fn moc_model_description() -> crate::fmi::ModelDescription {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/moc.xml");
    crate::fmi::ModelDescription::from_file(&path).unwrap()
}
