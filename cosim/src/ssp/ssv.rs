//! SSP 1.0 parameter sets: `.ssv` files, or the same `ssv:ParameterSet` inline in an
//! `ssd:ParameterBinding/ssd:ParameterValues`.
//!
//! ```xml
//! <ssv:ParameterSet version="1.0" name="nominal" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
//!   <ssv:Parameters>
//!     <ssv:Parameter name="cells"><ssv:Integer value="100"/></ssv:Parameter>
//!   </ssv:Parameters>
//! </ssv:ParameterSet>
//! ```

use std::path::Path;

use super::error::{Location, Result};
use super::xml::{Document, Element};

/// A typed parameter value (`ssv:Real`, `ssv:Integer`, `ssv:Boolean`, `ssv:String`).
#[derive(Debug, Clone, PartialEq)]
pub enum ParameterValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl ParameterValue {
    /// The SSP/FMI type name ("Real", ...), for messages.
    pub fn type_name(&self) -> &'static str {
        match self {
            ParameterValue::Real(_) => "Real",
            ParameterValue::Integer(_) => "Integer",
            ParameterValue::Boolean(_) => "Boolean",
            ParameterValue::String(_) => "String",
        }
    }
}

/// xs:boolean: `true`, `false`, `1`, `0`.
pub fn parse_boolean(text: &str) -> Option<bool> {
    match text.trim() {
        "true" | "1" => Some(true),
        "false" | "0" => Some(false),
        _ => None,
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    pub name: String,
    pub value: ParameterValue,
    pub location: Location,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ParameterSet {
    pub name: String,
    pub parameters: Vec<Parameter>,
}

impl ParameterSet {
    /// Reads an `.ssv` file.
    /// Reads `path`, named `shown` in messages.
    pub fn from_file(path: &Path, shown: &Path) -> Result<ParameterSet> {
        let document = Document::read(path, shown)?;
        if document.root.name != "ssv:ParameterSet" {
            return Err(document.error(
                &document.root,
                format!(
                    "root element is <{}>, expected <ssv:ParameterSet> (standard prefix ssv:)",
                    document.root.name
                ),
            ));
        }
        ParameterSet::from_element(&document, &document.root)
    }

    /// Interprets an `ssv:ParameterSet` element of `document`.
    pub fn from_element(document: &Document, set: &Element) -> Result<ParameterSet> {
        let version = document.required(set, "version")?;
        if version != "1.0" {
            return Err(document.error(
                set,
                format!("SSP version \"{version}\" is not supported (SSP 1.0 only)"),
            ));
        }
        let mut parameters = Vec::new();
        for list in set.children_named("ssv:Parameters") {
            for parameter in list.children_named("ssv:Parameter") {
                parameters.push(Parameter {
                    name: document.required(parameter, "name")?.to_owned(),
                    value: value(document, parameter)?,
                    location: document.location(parameter),
                });
            }
        }
        Ok(ParameterSet {
            name: document.required(set, "name")?.to_owned(),
            parameters,
        })
    }
}

fn value(document: &Document, parameter: &Element) -> Result<ParameterValue> {
    let name = parameter.attribute("name").unwrap_or_default();
    let Some(typed) = parameter
        .children
        .iter()
        .find(|c| c.name.starts_with("ssv:"))
    else {
        return Err(document.error(
            parameter,
            format!("parameter '{name}' has no value element (ssv:Real, ssv:Integer, ssv:Boolean or ssv:String)"),
        ));
    };
    Ok(match typed.name.as_str() {
        "ssv:Real" => ParameterValue::Real(document.required_parsed(typed, "value")?),
        "ssv:Integer" => ParameterValue::Integer(document.required_parsed(typed, "value")?),
        "ssv:Boolean" => {
            let text = document.required(typed, "value")?;
            ParameterValue::Boolean(parse_boolean(text).ok_or_else(|| {
                document.error(typed, format!("parameter '{name}': \"{text}\" is not a boolean (true/false/1/0)"))
            })?)
        }
        "ssv:String" => ParameterValue::String(document.required(typed, "value")?.to_owned()),
        other => {
            return Err(document.error(
                typed,
                format!("parameter '{name}': <{other}> is not supported (ssv:Real, ssv:Integer, ssv:Boolean, ssv:String)"),
            ))
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<ParameterSet> {
        let document = Document::parse(text, Path::new("p.ssv"))?;
        ParameterSet::from_element(&document, &document.root)
    }

    #[test]
    fn every_value_type_is_read_with_its_line() {
        let set = parse(
            r#"<ssv:ParameterSet version="1.0" name="nominal">
  <ssv:Parameters>
    <ssv:Parameter name="a"><ssv:Real value="-1.5e3" unit="m"/></ssv:Parameter>
    <ssv:Parameter name="n"><ssv:Integer value="100"/></ssv:Parameter>
    <ssv:Parameter name="on"><ssv:Boolean value="1"/></ssv:Parameter>
    <ssv:Parameter name="s"><ssv:String value="x &lt; y"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>"#,
        )
        .unwrap();
        assert_eq!(set.name, "nominal");
        let values: Vec<_> = set
            .parameters
            .iter()
            .map(|p| (p.name.as_str(), p.value.clone(), p.location.line))
            .collect();
        assert_eq!(
            values,
            [
                ("a", ParameterValue::Real(-1500.0), 3),
                ("n", ParameterValue::Integer(100), 4),
                ("on", ParameterValue::Boolean(true), 5),
                ("s", ParameterValue::String("x < y".into()), 6),
            ]
        );
    }

    #[test]
    fn bad_values_name_file_and_line() {
        let set = |body: &str| {
            parse(&format!(
                "<ssv:ParameterSet version=\"1.0\" name=\"n\">\n<ssv:Parameters>\n{body}\n</ssv:Parameters></ssv:ParameterSet>"
            ))
            .err()
            .unwrap()
            .to_string()
        };
        assert_eq!(
            set(r#"<ssv:Parameter name="n"><ssv:Integer value="1.5"/></ssv:Parameter>"#),
            "p.ssv:3: <ssv:Integer> attribute value=\"1.5\" is not a valid 32-bit integer"
        );
        assert_eq!(
            set(r#"<ssv:Parameter name="b"><ssv:Boolean value="yes"/></ssv:Parameter>"#),
            "p.ssv:3: parameter 'b': \"yes\" is not a boolean (true/false/1/0)"
        );
        assert_eq!(
            set(r#"<ssv:Parameter name="r"><ssv:Real/></ssv:Parameter>"#),
            "p.ssv:3: <ssv:Real> lacks the required attribute 'value'"
        );
        assert!(set(r#"<ssv:Parameter name="r"/>"#)
            .starts_with("p.ssv:3: parameter 'r' has no value element"));
    }

    #[test]
    fn a_file_with_another_root_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("q.ssv");
        std::fs::write(&path, "<ParameterSet version=\"1.0\" name=\"x\"/>").unwrap();
        let error = ParameterSet::from_file(&path, &path).err().unwrap().to_string();
        assert!(error.ends_with("q.ssv:1: root element is <ParameterSet>, expected <ssv:ParameterSet> (standard prefix ssv:)"), "{error}");
    }
}
