//! The part of an FMI 2.0 `modelDescription.xml` an importer needs: identity, the
//! Co-Simulation capabilities, the default experiment and the scalar variables.
//!
//! Parsed with quick-xml; every error names the file and the line (quick-xml reports byte
//! offsets, converted here to 1-based line numbers). Elements the importer does not use
//! (UnitDefinitions, TypeDefinitions, LogCategories, ModelStructure, VendorAnnotations) are
//! skipped.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

use super::error::{FmiError, Result};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
    /// Read and written through the Integer functions.
    Enumeration,
}

impl BaseType {
    pub fn name(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
            BaseType::Enumeration => "Enumeration",
        }
    }

    fn from_element(name: &[u8]) -> Option<BaseType> {
        Some(match name {
            b"Real" => BaseType::Real,
            b"Integer" => BaseType::Integer,
            b"Boolean" => BaseType::Boolean,
            b"String" => BaseType::String,
            b"Enumeration" => BaseType::Enumeration,
            _ => return None,
        })
    }

    /// The type whose fmi2Get/fmi2Set functions access a variable of this type.
    fn access(self) -> BaseType {
        match self {
            BaseType::Enumeration => BaseType::Integer,
            other => other,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub base_type: BaseType,
    pub causality: Causality,
    pub variability: Variability,
    pub start: Option<Start>,
}

/// The `<CoSimulation>` element: the binary's name and what the FMU can do.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct CoSimulation {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub co_simulation: CoSimulation,
    pub default_experiment: Option<DefaultExperiment>,
    pub variables: Vec<ScalarVariable>,
    by_name: HashMap<String, usize>,
}

impl ModelDescription {
    pub fn from_file(path: &Path) -> Result<ModelDescription> {
        let xml = std::fs::read_to_string(path).map_err(|source| FmiError::Io {
            path: path.to_owned(),
            source,
        })?;
        ModelDescription::parse(&xml, path)
    }

    /// Parses `xml`; `origin` is the file name used in error messages.
    pub fn parse(xml: &str, origin: &Path) -> Result<ModelDescription> {
        Parser {
            xml,
            origin,
            reader: Reader::from_str(xml),
        }
        .run()
    }

    pub fn variable(&self, name: &str) -> Result<&ScalarVariable> {
        self.by_name
            .get(name)
            .map(|&index| &self.variables[index])
            .ok_or_else(|| FmiError::UnknownVariable {
                model: self.model_name.clone(),
                name: name.to_owned(),
            })
    }

    /// The value reference of variable `name`, checked to be accessed through the fmi2Get/Set
    /// functions of `access` (an Enumeration is accessed as Integer).
    pub fn value_reference(&self, name: &str, access: BaseType) -> Result<u32> {
        let variable = self.variable(name)?;
        if variable.base_type.access() != access.access() {
            return Err(FmiError::VariableType {
                model: self.model_name.clone(),
                name: name.to_owned(),
                found: variable.base_type.name(),
                expected: access.name(),
            });
        }
        Ok(variable.value_reference)
    }
}

/// 1-based line of byte offset `position` in `text`.
pub(crate) fn line_of(text: &str, position: usize) -> usize {
    let end = position.min(text.len());
    1 + text.as_bytes()[..end]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
}

/// A variable whose `<ScalarVariable>` start tag was read but whose type element was not yet.
struct PendingVariable {
    line: usize,
    name: String,
    value_reference: u32,
    causality: Causality,
    variability: Variability,
    base_type: Option<(BaseType, Option<Start>)>,
}

struct Parser<'a> {
    xml: &'a str,
    origin: &'a Path,
    reader: Reader<&'a [u8]>,
}

impl<'a> Parser<'a> {
    fn error_at(&self, line: usize, message: impl Into<String>) -> FmiError {
        FmiError::ModelDescription {
            file: PathBuf::from(self.origin),
            line,
            message: message.into(),
        }
    }

    /// Line of the element just read: its `<` is the last one before the reader's position
    /// (attribute values cannot contain a raw `<`).
    fn element_line(&self) -> usize {
        let end = usize::try_from(self.reader.buffer_position()).unwrap_or(usize::MAX);
        let end = end.min(self.xml.len());
        let start = self.xml[..end].rfind('<').unwrap_or(end);
        line_of(self.xml, start)
    }

    /// The attributes of `element`, unescaped; an attribute the importer does not know is kept
    /// too and simply never asked for.
    fn attributes(&self, element: &BytesStart, line: usize) -> Result<Attributes<'a>> {
        let mut values = Vec::new();
        for attribute in element.attributes() {
            let attribute = attribute.map_err(|e| self.error_at(line, e.to_string()))?;
            let value = attribute
                .unescape_value()
                .map_err(|e| self.error_at(line, e.to_string()))?;
            let key = String::from_utf8_lossy(attribute.key.as_ref()).into_owned();
            values.push((key, value.into_owned()));
        }
        Ok(Attributes {
            file: self.origin,
            element: String::from_utf8_lossy(element.name().as_ref()).into_owned(),
            line,
            values,
        })
    }

    fn run(mut self) -> Result<ModelDescription> {
        let mut path: Vec<Vec<u8>> = Vec::new();
        let mut root: Option<(usize, String, String, String)> = None;
        let mut co_simulation: Option<CoSimulation> = None;
        let mut default_experiment = None;
        let mut variables: Vec<ScalarVariable> = Vec::new();
        let mut by_name: HashMap<String, usize> = HashMap::new();
        let mut pending: Option<PendingVariable> = None;

        loop {
            let event = match self.reader.read_event() {
                Ok(event) => event,
                Err(e) => {
                    let position =
                        usize::try_from(self.reader.error_position()).unwrap_or(usize::MAX);
                    return Err(self.error_at(line_of(self.xml, position), e.to_string()));
                }
            };
            let (element, is_empty) = match &event {
                Event::Start(e) => (e.clone(), false),
                Event::Empty(e) => (e.clone(), true),
                Event::End(_) => {
                    let closed = path.pop();
                    if closed.as_deref() == Some(b"ScalarVariable".as_slice()) {
                        if let Some(variable) = pending.take() {
                            self.finish_variable(variable, &mut variables, &mut by_name)?;
                        }
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let line = self.element_line();
            let name = element.name().as_ref().to_vec();
            let parent = path.last().map(Vec::as_slice);
            match (parent, name.as_slice()) {
                (None, b"fmiModelDescription") => {
                    let a = self.attributes(&element, line)?;
                    let version = a.required("fmiVersion")?.to_owned();
                    if version != "2.0" {
                        return Err(self.error_at(
                            line,
                            format!("fmiVersion \"{version}\" is not supported (FMI 2.0 only)"),
                        ));
                    }
                    root = Some((
                        line,
                        version,
                        a.required("modelName")?.to_owned(),
                        a.required("guid")?.to_owned(),
                    ));
                }
                (None, other) => {
                    return Err(self.error_at(
                        line,
                        format!(
                            "root element is <{}>, expected <fmiModelDescription>",
                            String::from_utf8_lossy(other)
                        ),
                    ))
                }
                (Some(b"fmiModelDescription"), b"CoSimulation") => {
                    co_simulation = Some(self.attributes(&element, line)?.co_simulation()?);
                }
                (Some(b"fmiModelDescription"), b"DefaultExperiment") => {
                    let a = self.attributes(&element, line)?;
                    default_experiment = Some(DefaultExperiment {
                        start_time: a.optional_real("startTime")?,
                        stop_time: a.optional_real("stopTime")?,
                        tolerance: a.optional_real("tolerance")?,
                        step_size: a.optional_real("stepSize")?,
                    });
                }
                (Some(b"ModelVariables"), b"ScalarVariable") => {
                    let a = self.attributes(&element, line)?;
                    let variable = PendingVariable {
                        line,
                        name: a.required("name")?.to_owned(),
                        value_reference: a
                            .parsed("valueReference", a.required("valueReference")?)?,
                        causality: a.causality()?,
                        variability: a.variability()?,
                        base_type: None,
                    };
                    if is_empty {
                        self.finish_variable(variable, &mut variables, &mut by_name)?;
                    } else {
                        pending = Some(variable);
                    }
                }
                (Some(b"ScalarVariable"), type_name) => {
                    if let (Some(base_type), Some(variable)) =
                        (BaseType::from_element(type_name), pending.as_mut())
                    {
                        let a = self.attributes(&element, line)?;
                        let start = a.start(base_type)?;
                        if variable.base_type.is_some() {
                            return Err(self.error_at(
                                line,
                                format!(
                                    "variable '{}' has more than one type element",
                                    variable.name
                                ),
                            ));
                        }
                        variable.base_type = Some((base_type, start));
                    }
                }
                _ => {}
            }
            if !is_empty {
                path.push(name);
            }
        }

        let Some((root_line, fmi_version, model_name, guid)) = root else {
            return Err(self.error_at(
                line_of(self.xml, self.xml.len()),
                "no <fmiModelDescription> element",
            ));
        };
        let co_simulation = co_simulation.ok_or_else(|| {
            self.error_at(
                root_line,
                format!("model '{model_name}' has no <CoSimulation> element (only Co-Simulation FMUs are supported)"),
            )
        })?;
        Ok(ModelDescription {
            fmi_version,
            model_name,
            guid,
            co_simulation,
            default_experiment,
            variables,
            by_name,
        })
    }

    fn finish_variable(
        &self,
        variable: PendingVariable,
        variables: &mut Vec<ScalarVariable>,
        by_name: &mut HashMap<String, usize>,
    ) -> Result<()> {
        let Some((base_type, start)) = variable.base_type else {
            return Err(self.error_at(
                variable.line,
                format!("variable '{}' has no type element (Real, Integer, Boolean, String or Enumeration)", variable.name),
            ));
        };
        if by_name
            .insert(variable.name.clone(), variables.len())
            .is_some()
        {
            return Err(self.error_at(
                variable.line,
                format!("variable name '{}' is used twice", variable.name),
            ));
        }
        variables.push(ScalarVariable {
            name: variable.name,
            value_reference: variable.value_reference,
            base_type,
            causality: variable.causality,
            variability: variable.variability,
            start,
        });
        Ok(())
    }
}

/// The attributes of one element, with typed accessors whose errors name the line.
struct Attributes<'p> {
    file: &'p Path,
    element: String,
    line: usize,
    values: Vec<(String, String)>,
}

impl Attributes<'_> {
    fn error(&self, message: String) -> FmiError {
        FmiError::ModelDescription {
            file: self.file.to_owned(),
            line: self.line,
            message,
        }
    }

    fn get(&self, key: &str) -> Option<&str> {
        self.values
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    fn required(&self, key: &str) -> Result<&str> {
        self.get(key).ok_or_else(|| {
            self.error(format!(
                "<{}> lacks the required attribute {key}",
                self.element
            ))
        })
    }

    fn parsed<T: std::str::FromStr>(&self, key: &str, text: &str) -> Result<T> {
        text.trim().parse().map_err(|_| {
            self.error(format!(
                "<{}> attribute {key}=\"{text}\" is not a valid {}",
                self.element,
                std::any::type_name::<T>()
            ))
        })
    }

    fn optional_real(&self, key: &str) -> Result<Option<f64>> {
        self.get(key).map(|text| self.parsed(key, text)).transpose()
    }

    fn flag(&self, key: &str) -> Result<bool> {
        match self.get(key).map(str::trim) {
            None | Some("false") | Some("0") => Ok(false),
            Some("true") | Some("1") => Ok(true),
            Some(other) => Err(self.error(format!(
                "<{}> attribute {key}=\"{other}\" is not a boolean",
                self.element
            ))),
        }
    }

    fn co_simulation(&self) -> Result<CoSimulation> {
        Ok(CoSimulation {
            model_identifier: self.required("modelIdentifier")?.to_owned(),
            needs_execution_tool: self.flag("needsExecutionTool")?,
            can_handle_variable_communication_step_size: self
                .flag("canHandleVariableCommunicationStepSize")?,
            can_interpolate_inputs: self.flag("canInterpolateInputs")?,
            max_output_derivative_order: self
                .get("maxOutputDerivativeOrder")
                .map(|text| self.parsed("maxOutputDerivativeOrder", text))
                .transpose()?
                .unwrap_or(0),
            can_run_asynchronuously: self.flag("canRunAsynchronuously")?,
            can_be_instantiated_only_once_per_process: self
                .flag("canBeInstantiatedOnlyOncePerProcess")?,
            can_not_use_memory_management_functions: self
                .flag("canNotUseMemoryManagementFunctions")?,
            can_get_and_set_fmu_state: self.flag("canGetAndSetFMUstate")?,
            can_serialize_fmu_state: self.flag("canSerializeFMUstate")?,
            provides_directional_derivative: self.flag("providesDirectionalDerivative")?,
        })
    }

    fn causality(&self) -> Result<Causality> {
        Ok(match self.get("causality").unwrap_or("local") {
            "parameter" => Causality::Parameter,
            "calculatedParameter" => Causality::CalculatedParameter,
            "input" => Causality::Input,
            "output" => Causality::Output,
            "local" => Causality::Local,
            "independent" => Causality::Independent,
            other => return Err(self.error(format!("unknown causality \"{other}\""))),
        })
    }

    fn variability(&self) -> Result<Variability> {
        Ok(match self.get("variability").unwrap_or("continuous") {
            "constant" => Variability::Constant,
            "fixed" => Variability::Fixed,
            "tunable" => Variability::Tunable,
            "discrete" => Variability::Discrete,
            "continuous" => Variability::Continuous,
            other => return Err(self.error(format!("unknown variability \"{other}\""))),
        })
    }

    fn start(&self, base_type: BaseType) -> Result<Option<Start>> {
        let Some(text) = self.get("start") else {
            return Ok(None);
        };
        Ok(Some(match base_type {
            BaseType::Real => Start::Real(self.parsed("start", text)?),
            BaseType::Integer | BaseType::Enumeration => {
                Start::Integer(self.parsed("start", text)?)
            }
            BaseType::Boolean => Start::Boolean(self.flag("start")?),
            BaseType::String => Start::String(text.to_owned()),
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MOC_LIKE: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="moc" guid="{8c4e810f-3df3-4a00-8276-176fa3c9f000}"
    description="pipe &amp; valve" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="moc" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUstate="true" canSerializeFMUstate="true" maxOutputDerivativeOrder="0"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Profile"><Enumeration><Item name="cosine" value="0"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="1e-3"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="pipe_length" valueReference="1" causality="parameter" variability="fixed">
      <Real unit="m" start="50.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cells" valueReference="2" causality="parameter" variability="fixed">
      <Integer start="100"/>
    </ScalarVariable>
    <ScalarVariable name="external_valve_flow" valueReference="3" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="label" valueReference="4" causality="parameter" variability="fixed">
      <String start="a &lt;b&gt;"/>
    </ScalarVariable>
    <ScalarVariable name="profile" valueReference="5" causality="parameter" variability="fixed">
      <Enumeration declaredType="Profile" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reaction_force" valueReference="6" causality="output">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="7" dependencies=""/></Outputs>
  </ModelStructure>
</fmiModelDescription>
"#;

    fn parse(xml: &str) -> Result<ModelDescription> {
        ModelDescription::parse(xml, Path::new("dir/modelDescription.xml"))
    }

    /// The "file:line" prefix and message of a parse error.
    fn error(xml: &str) -> (usize, String) {
        match parse(xml) {
            Err(FmiError::ModelDescription {
                file,
                line,
                message,
            }) => {
                assert_eq!(file, Path::new("dir/modelDescription.xml"));
                (line, message)
            }
            other => panic!("expected a modelDescription error, got {other:?}"),
        }
    }

    #[test]
    fn reads_identity_capabilities_experiment_and_variables() {
        let md = parse(MOC_LIKE).unwrap();
        assert_eq!(md.fmi_version, "2.0");
        assert_eq!(md.model_name, "moc");
        assert_eq!(md.guid, "{8c4e810f-3df3-4a00-8276-176fa3c9f000}");
        assert_eq!(md.co_simulation.model_identifier, "moc");
        assert!(md.co_simulation.can_handle_variable_communication_step_size);
        assert!(md.co_simulation.can_get_and_set_fmu_state);
        assert!(md.co_simulation.can_serialize_fmu_state);
        assert!(!md.co_simulation.provides_directional_derivative);
        assert_eq!(
            md.default_experiment,
            Some(DefaultExperiment {
                start_time: Some(0.0),
                stop_time: Some(2.0),
                tolerance: None,
                step_size: Some(1e-3),
            })
        );
        // The Enumeration inside TypeDefinitions is not a variable.
        assert_eq!(md.variables.len(), 7);

        let time = md.variable("time").unwrap();
        assert_eq!(time.causality, Causality::Independent);
        assert_eq!(time.variability, Variability::Continuous);
        assert_eq!(time.start, None);

        let length = md.variable("pipe_length").unwrap();
        assert_eq!(length.value_reference, 1);
        assert_eq!(length.base_type, BaseType::Real);
        assert_eq!(length.causality, Causality::Parameter);
        assert_eq!(length.variability, Variability::Fixed);
        assert_eq!(length.start, Some(Start::Real(50.0)));

        assert_eq!(
            md.variable("cells").unwrap().start,
            Some(Start::Integer(100))
        );
        assert_eq!(
            md.variable("external_valve_flow").unwrap().start,
            Some(Start::Boolean(true))
        );
        assert_eq!(
            md.variable("label").unwrap().start,
            Some(Start::String("a <b>".to_owned()))
        );
        let profile = md.variable("profile").unwrap();
        assert_eq!(profile.base_type, BaseType::Enumeration);
        assert_eq!(profile.start, Some(Start::Integer(0)));

        let force = md.variable("reaction_force").unwrap();
        assert_eq!(force.causality, Causality::Output);
        assert_eq!(force.value_reference, 6);
    }

    #[test]
    fn value_references_are_looked_up_by_name_and_type() {
        let md = parse(MOC_LIKE).unwrap();
        assert_eq!(
            md.value_reference("reaction_force", BaseType::Real)
                .unwrap(),
            6
        );
        // Enumerations go through the Integer functions.
        assert_eq!(md.value_reference("profile", BaseType::Integer).unwrap(), 5);
        let wrong = md
            .value_reference("cells", BaseType::Real)
            .unwrap_err()
            .to_string();
        assert_eq!(wrong, "moc: variable 'cells' is of type Integer, not Real");
        let unknown = md
            .value_reference("pipe_lenght", BaseType::Real)
            .unwrap_err()
            .to_string();
        assert_eq!(unknown, "moc: no variable named 'pipe_lenght'");
    }

    /// MOC_LIKE with `from` replaced by `to` (which must occur exactly once).
    fn with(from: &str, to: &str) -> String {
        assert_eq!(MOC_LIKE.matches(from).count(), 1, "{from}");
        MOC_LIKE.replace(from, to)
    }

    #[test]
    fn a_bad_attribute_value_names_the_line_of_its_element() {
        let (line, message) = error(&with(r#"valueReference="2""#, r#"valueReference="two""#));
        assert_eq!(line, 20);
        assert!(message.contains(r#"valueReference="two""#), "{message}");

        let (line, message) = error(&with(
            r#"<Integer start="100"/>"#,
            r#"<Integer start="1.5"/>"#,
        ));
        assert_eq!(line, 21);
        assert!(message.contains(r#"start="1.5""#), "{message}");

        let (line, message) = error(&with(r#"causality="output""#, r#"causality="outptu""#));
        assert_eq!(line, 32);
        assert_eq!(message, "unknown causality \"outptu\"");
    }

    #[test]
    fn a_missing_required_attribute_names_the_line() {
        let (line, message) = error(&with(
            r#"<CoSimulation modelIdentifier="moc""#,
            "<CoSimulation",
        ));
        assert_eq!(line, 4);
        assert_eq!(
            message,
            "<CoSimulation> lacks the required attribute modelIdentifier"
        );
    }

    #[test]
    fn an_xml_syntax_error_names_its_line() {
        // Mismatched end tag on line 19.
        let (line, message) = error(&with(
            "    </ScalarVariable>\n    <ScalarVariable name=\"cells\"",
            "    </ScalarVariabel>\n    <ScalarVariable name=\"cells\"",
        ));
        assert_eq!(line, 19);
        assert!(message.contains("ScalarVariabel"), "{message}");
    }

    #[test]
    fn duplicate_names_and_missing_types_are_refused() {
        let (line, message) = error(&with(r#"name="cells""#, r#"name="pipe_length""#));
        assert_eq!(line, 20);
        assert_eq!(message, "variable name 'pipe_length' is used twice");

        let (line, message) = error(&with("<Real unit=\"N\"/>", ""));
        assert_eq!(line, 32);
        assert!(
            message.starts_with("variable 'reaction_force' has no type element"),
            "{message}"
        );
    }

    #[test]
    fn only_fmi_2_co_simulation_is_accepted() {
        let (line, message) = error(&with(r#"fmiVersion="2.0""#, r#"fmiVersion="3.0""#));
        assert_eq!(line, 2);
        assert_eq!(
            message,
            "fmiVersion \"3.0\" is not supported (FMI 2.0 only)"
        );

        let no_cs = with(
            r#"<CoSimulation modelIdentifier="moc" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUstate="true" canSerializeFMUstate="true" maxOutputDerivativeOrder="0"/>"#,
            "<ModelExchange modelIdentifier=\"moc\"/>\n",
        );
        let (line, message) = error(&no_cs);
        assert_eq!(line, 2);
        assert!(
            message.contains("has no <CoSimulation> element"),
            "{message}"
        );
    }

    #[test]
    fn from_file_names_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("modelDescription.xml");
        std::fs::write(&path, with(r#"stopTime="2.0""#, r#"stopTime="soon""#)).unwrap();
        let message = ModelDescription::from_file(&path).unwrap_err().to_string();
        assert!(
            message.starts_with(&format!("{}:12: ", path.display())),
            "{message}"
        );
    }
}
