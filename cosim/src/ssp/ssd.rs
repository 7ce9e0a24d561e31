//! SSP 1.0 `SystemStructure.ssd`: one flat system of FMU components, their connectors, the
//! connections between them, parameter bindings, the default experiment and the Open
//! Simulation Platform step-size annotations.
//!
//! Only the standard prefixes `ssd:`, `ssc:`, `ssv:` (and `osp:` for the OSP annotations)
//! are recognised, literally, as libcosim and ecos do. Where libcosim reads them:
//!
//! ```xml
//! <ssd:DefaultExperiment startTime="0" stopTime="1201">
//!   <ssd:Annotations>
//!     <ssc:Annotation type="com.opensimulationplatform">
//!       <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.01"/></osp:Algorithm>
//!     </ssc:Annotation>
//!   </ssd:Annotations>
//! </ssd:DefaultExperiment>
//! ...
//! <ssd:Component name="controller" source="resources/controller_vpa.fmu">
//!   ...
//!   <ssd:Annotations>
//!     <ssc:Annotation type="com.opensimulationplatform"><osp:StepSizeHint value="0.02"/></ssc:Annotation>
//!   </ssd:Annotations>
//! </ssd:Component>
//! ```
//!
//! An `osp:FixedStepAlgorithm` or `osp:StepSizeHint` anywhere else is an error rather than
//! silently ignored (libcosim would ignore it and run without it). What this reader does not
//! support is refused with its line, never skipped: nested systems, connections to the
//! system's own connectors, transformations on connections, parameter mappings and binding
//! prefixes.
//!
//! Checks that need only the .ssd: unique component and connector names, connections that
//! name declared connectors, go from an `output` connector to an `input` one with the same
//! type, and at most one connection into each input.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use crate::fmi::BaseType;

use super::error::{Location, Result};
use super::package::{in_folder, PackageFile};
use super::ssv::ParameterSet;
use super::xml::{Document, Element};

/// OSP annotation type (`ssc:Annotation type=...`).
pub const OSP_ANNOTATION_TYPE: &str = "com.opensimulationplatform";

/// SSP 1.0 connector kinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConnectorKind {
    Input,
    Output,
    Parameter,
    CalculatedParameter,
    Inout,
    Unspecified,
}

impl ConnectorKind {
    fn parse(text: &str) -> Option<ConnectorKind> {
        Some(match text {
            "input" => ConnectorKind::Input,
            "output" => ConnectorKind::Output,
            "parameter" => ConnectorKind::Parameter,
            "calculatedParameter" => ConnectorKind::CalculatedParameter,
            "inout" => ConnectorKind::Inout,
            "unspecified" => ConnectorKind::Unspecified,
            _ => return None,
        })
    }

    pub fn name(self) -> &'static str {
        match self {
            ConnectorKind::Input => "input",
            ConnectorKind::Output => "output",
            ConnectorKind::Parameter => "parameter",
            ConnectorKind::CalculatedParameter => "calculatedParameter",
            ConnectorKind::Inout => "inout",
            ConnectorKind::Unspecified => "unspecified",
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Connector {
    pub name: String,
    pub kind: ConnectorKind,
    /// The `ssc:Real`/`ssc:Integer`/... child; SSP 1.0 allows leaving it to the FMU.
    pub base_type: Option<BaseType>,
    pub location: Location,
}

/// A parameter set bound to a component, from an .ssv file or inline.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterBinding {
    /// The `source` attribute (relative to the .ssd) or None for inline values.
    pub source: Option<String>,
    pub set: ParameterSet,
    pub location: Location,
}

#[derive(Debug, Clone, PartialEq)]
pub struct StepSizeHint {
    pub seconds: f64,
    pub location: Location,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    pub name: String,
    /// The FMU, relative to the .ssd (`resources/<name>.fmu`).
    pub source: String,
    /// The `type` attribute (MIME type), if given.
    pub component_type: Option<String>,
    pub connectors: Vec<Connector>,
    pub parameter_bindings: Vec<ParameterBinding>,
    pub step_size_hint: Option<StepSizeHint>,
    pub location: Location,
}

impl Component {
    pub fn connector(&self, name: &str) -> Option<&Connector> {
        self.connectors.iter().find(|c| c.name == name)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    pub start_element: String,
    pub start_connector: String,
    pub end_element: String,
    pub end_connector: String,
    pub location: Location,
}

#[derive(Debug, Clone, PartialEq)]
pub struct BaseStep {
    pub seconds: f64,
    pub location: Location,
}

#[derive(Debug, Clone, PartialEq)]
pub struct System {
    pub file: PathBuf,
    /// `ssd:SystemStructureDescription name`.
    pub name: String,
    /// `ssd:System name`.
    pub system_name: String,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    /// `ssd:DefaultExperiment startTime` (0 when absent).
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// `osp:FixedStepAlgorithm baseStepSize`.
    pub base_step: Option<BaseStep>,
}

impl System {
    /// Reads an .ssd file and the .ssv files its bindings name (relative to the .ssd).
    pub fn from_file(path: &Path) -> Result<System> {
        let folder = path.parent().unwrap_or(Path::new("."));
        System::read(path, path, &in_folder(folder))
    }

    /// Reads the .ssd at `path`, named `shown` in messages, with the .ssv files its
    /// bindings name found by `files` (an error there is reported at the binding's line).
    pub fn read(path: &Path, shown: &Path, files: &PackageFiles) -> Result<System> {
        let document = Document::read(path, shown)?;
        Reader {
            document: &document,
            files,
        }
        .system()
    }

    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }

    pub fn component_index(&self, name: &str) -> Option<usize> {
        self.components.iter().position(|c| c.name == name)
    }
}

/// Finds a file named by a `source` attribute, or says why not.
pub type PackageFiles<'a> = dyn Fn(&str) -> std::result::Result<PackageFile, String> + 'a;

struct Reader<'a> {
    document: &'a Document,
    files: &'a PackageFiles<'a>,
}

impl Reader<'_> {
    fn system(&self) -> Result<System> {
        let doc = self.document;
        let root = &doc.root;
        if root.name != "ssd:SystemStructureDescription" {
            return Err(doc.error(
                root,
                format!(
                    "root element is <{}>, expected <ssd:SystemStructureDescription> (standard prefix ssd:)",
                    root.name
                ),
            ));
        }
        let version = doc.required(root, "version")?;
        if version != "1.0" {
            return Err(doc.error(
                root,
                format!("SSP version \"{version}\" is not supported (SSP 1.0 only)"),
            ));
        }
        check_osp_placement(doc, root, &[])?;
        let system = root
            .child("ssd:System")
            .ok_or_else(|| doc.error(root, "no <ssd:System> element"))?;
        let mut components = Vec::new();
        if let Some(elements) = system.child("ssd:Elements") {
            for element in &elements.children {
                match element.name.as_str() {
                    "ssd:Component" => components.push(self.component(element)?),
                    "ssd:System" => {
                        return Err(doc.error(element, "nested systems are not supported"))
                    }
                    _ => {}
                }
            }
        }
        let mut connections = Vec::new();
        if let Some(list) = system.child("ssd:Connections") {
            for connection in list.children_named("ssd:Connection") {
                connections.push(self.connection(connection)?);
            }
        }
        let (start_time, stop_time, base_step) = match root.child("ssd:DefaultExperiment") {
            Some(experiment) => (
                doc.parsed(experiment, "startTime")?.unwrap_or(0.0),
                doc.parsed::<f64>(experiment, "stopTime")?,
                self.base_step(experiment)?,
            ),
            None => (0.0, None, None),
        };
        if let Some(stop) = stop_time {
            if stop <= start_time || stop.is_nan() {
                let experiment = root
                    .child("ssd:DefaultExperiment")
                    .expect("stop time read from it");
                return Err(doc.error(
                    experiment,
                    format!("stopTime {stop} is not after startTime {start_time}"),
                ));
            }
        }
        let system = System {
            file: doc.file.clone(),
            name: doc.required(root, "name")?.to_owned(),
            system_name: doc.required(system, "name")?.to_owned(),
            components,
            connections,
            start_time,
            stop_time,
            base_step,
        };
        check_structure(&system)?;
        Ok(system)
    }

    fn component(&self, element: &Element) -> Result<Component> {
        let doc = self.document;
        let mut connectors = Vec::new();
        if let Some(list) = element.child("ssd:Connectors") {
            for connector in list.children_named("ssd:Connector") {
                connectors.push(self.connector(connector)?);
            }
        }
        let mut parameter_bindings = Vec::new();
        if let Some(list) = element.child("ssd:ParameterBindings") {
            for binding in list.children_named("ssd:ParameterBinding") {
                parameter_bindings.push(self.binding(binding)?);
            }
        }
        let mut step_size_hint = None;
        for annotation in osp_annotations(element) {
            if let Some(hint) = annotation.child("osp:StepSizeHint") {
                let seconds: f64 = doc.required_parsed(hint, "value")?;
                if !(seconds > 0.0 && seconds.is_finite()) {
                    return Err(doc.error(
                        hint,
                        format!("osp:StepSizeHint value {seconds} must be > 0"),
                    ));
                }
                step_size_hint = Some(StepSizeHint {
                    seconds,
                    location: doc.location(hint),
                });
            }
        }
        Ok(Component {
            name: doc.required(element, "name")?.to_owned(),
            source: doc.required(element, "source")?.to_owned(),
            component_type: element.attribute("type").map(str::to_owned),
            connectors,
            parameter_bindings,
            step_size_hint,
            location: doc.location(element),
        })
    }

    fn connector(&self, element: &Element) -> Result<Connector> {
        let doc = self.document;
        let name = doc.required(element, "name")?;
        let kind_text = doc.required(element, "kind")?;
        let kind = ConnectorKind::parse(kind_text).ok_or_else(|| {
            doc.error(
                element,
                format!("connector '{name}': unknown kind \"{kind_text}\""),
            )
        })?;
        let mut base_type = None;
        for child in &element.children {
            let found = match child.name.as_str() {
                "ssc:Real" => BaseType::Real,
                "ssc:Integer" => BaseType::Integer,
                "ssc:Boolean" => BaseType::Boolean,
                "ssc:String" => BaseType::String,
                "ssc:Enumeration" => BaseType::Enumeration,
                "ssc:Binary" => {
                    return Err(doc.error(
                        child,
                        format!("connector '{name}': ssc:Binary is not supported"),
                    ))
                }
                _ => continue,
            };
            base_type = Some(found);
        }
        Ok(Connector {
            name: name.to_owned(),
            kind,
            base_type,
            location: doc.location(element),
        })
    }

    fn binding(&self, element: &Element) -> Result<ParameterBinding> {
        let doc = self.document;
        if element.attribute("prefix").is_some_and(|p| !p.is_empty()) {
            return Err(doc.error(element, "ParameterBinding prefix is not supported"));
        }
        if element.child("ssd:ParameterMapping").is_some() {
            return Err(doc.error(element, "ssd:ParameterMapping is not supported"));
        }
        let source = element.attribute("source").map(str::to_owned);
        let set = match &source {
            Some(source) => {
                let file = (self.files)(source)
                    .map_err(|message| doc.error(element, format!("parameter set '{source}' {message}")))?;
                ParameterSet::from_file(&file.path, &file.shown)?
            }
            None => {
                let inline = element
                    .child("ssd:ParameterValues")
                    .and_then(|values| values.child("ssv:ParameterSet"))
                    .ok_or_else(|| {
                        doc.error(element, "ParameterBinding has neither a source nor ssd:ParameterValues/ssv:ParameterSet")
                    })?;
                ParameterSet::from_element(doc, inline)?
            }
        };
        Ok(ParameterBinding {
            source,
            set,
            location: doc.location(element),
        })
    }

    fn connection(&self, element: &Element) -> Result<Connection> {
        let doc = self.document;
        if element.attribute("startElement").is_none() || element.attribute("endElement").is_none()
        {
            return Err(doc.error(
                element,
                "connections to the system's own connectors (no startElement/endElement) are not supported",
            ));
        }
        for unsupported in [
            "ssc:LinearTransformation",
            "ssc:BooleanMappingTransformation",
            "ssc:IntegerMappingTransformation",
            "ssc:EnumerationMappingTransformation",
        ] {
            if let Some(child) = element.child(unsupported) {
                return Err(doc.error(
                    child,
                    format!("{unsupported} on connections is not supported"),
                ));
            }
        }
        Ok(Connection {
            start_element: doc.required(element, "startElement")?.to_owned(),
            start_connector: doc.required(element, "startConnector")?.to_owned(),
            end_element: doc.required(element, "endElement")?.to_owned(),
            end_connector: doc.required(element, "endConnector")?.to_owned(),
            location: doc.location(element),
        })
    }

    fn base_step(&self, experiment: &Element) -> Result<Option<BaseStep>> {
        let doc = self.document;
        let mut base_step = None;
        for annotation in osp_annotations(experiment) {
            for algorithm in annotation.children_named("osp:Algorithm") {
                for child in &algorithm.children {
                    if child.name != "osp:FixedStepAlgorithm" {
                        return Err(
                            doc.error(child, format!("unknown OSP algorithm <{}>", child.name))
                        );
                    }
                    let seconds: f64 = doc.required_parsed(child, "baseStepSize")?;
                    if !(seconds > 0.0 && seconds.is_finite()) {
                        return Err(doc.error(child, format!("baseStepSize {seconds} must be > 0")));
                    }
                    base_step = Some(BaseStep {
                        seconds,
                        location: doc.location(child),
                    });
                }
            }
        }
        Ok(base_step)
    }
}

/// The `ssc:Annotation type="com.opensimulationplatform"` children of `element`'s
/// `ssd:Annotations`.
fn osp_annotations(element: &Element) -> impl Iterator<Item = &Element> {
    element
        .children_named("ssd:Annotations")
        .flat_map(|list| list.children_named("ssc:Annotation"))
        .filter(|annotation| annotation.attribute("type") == Some(OSP_ANNOTATION_TYPE))
}

/// OSP step-size elements are honoured only where libcosim reads them; anywhere else they
/// are an error naming the expected place.
fn check_osp_placement(doc: &Document, element: &Element, path: &[&str]) -> Result<()> {
    let expected = match element.name.as_str() {
        "osp:FixedStepAlgorithm" => Some((
            &[
                "ssd:SystemStructureDescription",
                "ssd:DefaultExperiment",
                "ssd:Annotations",
                "ssc:Annotation",
                "osp:Algorithm",
            ][..],
            "ssd:DefaultExperiment/ssd:Annotations/ssc:Annotation/osp:Algorithm",
        )),
        "osp:StepSizeHint" => Some((
            &[
                "ssd:SystemStructureDescription",
                "ssd:System",
                "ssd:Elements",
                "ssd:Component",
                "ssd:Annotations",
                "ssc:Annotation",
            ][..],
            "ssd:Component/ssd:Annotations/ssc:Annotation",
        )),
        _ => None,
    };
    if let Some((wanted, description)) = expected {
        if path != wanted {
            return Err(doc.error(
                element,
                format!(
                    "<{}> must be inside {description} (where libcosim reads it)",
                    element.name
                ),
            ));
        }
    }
    let mut inner = path.to_vec();
    inner.push(&element.name);
    for child in &element.children {
        check_osp_placement(doc, child, &inner)?;
    }
    Ok(())
}

/// The checks that need only the .ssd (module documentation).
fn check_structure(system: &System) -> Result<()> {
    let error = |location: &Location, message: String| super::error::SspError::At {
        location: location.clone(),
        message,
    };
    let mut names: HashMap<&str, &Location> = HashMap::new();
    for component in &system.components {
        if let Some(first) = names.insert(&component.name, &component.location) {
            return Err(error(
                &component.location,
                format!(
                    "component name '{}' is used twice (first at line {})",
                    component.name, first.line
                ),
            ));
        }
        let mut connectors: HashMap<&str, usize> = HashMap::new();
        for connector in &component.connectors {
            if let Some(first) = connectors.insert(&connector.name, connector.location.line) {
                return Err(error(
                    &connector.location,
                    format!(
                        "component '{}': connector '{}' is declared twice (first at line {first})",
                        component.name, connector.name
                    ),
                ));
            }
        }
    }
    let mut sources: HashMap<(&str, &str), usize> = HashMap::new();
    for connection in &system.connections {
        let here = &connection.location;
        let end = |element: &str, connector: &str| -> Result<&Connector> {
            let component = system.component(element).ok_or_else(|| {
                error(
                    here,
                    format!("connection names unknown component '{element}'"),
                )
            })?;
            component.connector(connector).ok_or_else(|| {
                error(here, format!("connection names connector '{connector}', which component '{element}' does not declare"))
            })
        };
        let start = end(&connection.start_element, &connection.start_connector)?;
        let finish = end(&connection.end_element, &connection.end_connector)?;
        let described = |element: &str, connector: &Connector| {
            format!("{element}.{} ({})", connector.name, connector.kind.name())
        };
        if start.kind != ConnectorKind::Output || finish.kind != ConnectorKind::Input {
            return Err(error(
                here,
                format!(
                    "connection {} -> {} must go from an output to an input",
                    described(&connection.start_element, start),
                    described(&connection.end_element, finish)
                ),
            ));
        }
        if let (Some(a), Some(b)) = (start.base_type, finish.base_type) {
            if a != b {
                return Err(error(
                    here,
                    format!(
                        "connection {}.{} -> {}.{}: type mismatch, {} -> {}",
                        connection.start_element,
                        start.name,
                        connection.end_element,
                        finish.name,
                        a.name(),
                        b.name()
                    ),
                ));
            }
        }
        let input = (
            connection.end_element.as_str(),
            connection.end_connector.as_str(),
        );
        if let Some(first) = sources.insert(input, here.line) {
            return Err(error(
                here,
                format!(
                    "input {}.{} has a second source (the first connection is at line {first})",
                    input.0, input.1
                ),
            ));
        }
    }
    Ok(())
}
