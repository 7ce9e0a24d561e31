//! A small element tree read with quick-xml, for the SSP files (.ssd, .ssv): they are small,
//! so reading them whole and then interpreting the tree keeps each reader simple. Every
//! element keeps its 1-based line, so every later error can name `file:line`. Text content
//! and comments are dropped (SSP 1.0 carries its data in attributes).

use crate::fmi::line_of;
use std::path::{Path, PathBuf};
use std::str::FromStr;

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

use super::error::{Location, SspError};

/// One element: its qualified name as written (`ssd:Connector`: SSP tools match the standard
/// prefixes literally), attributes in document order, line, and child elements.
#[derive(Debug, Clone)]
pub struct Element {
    pub name: String,
    pub attributes: Vec<(String, String)>,
    pub line: usize,
    pub children: Vec<Element>,
}

/// A parsed XML file: its root element and the file name used in messages.
pub struct Document {
    pub file: PathBuf,
    pub root: Element,
}

impl Document {
    /// Reads `path`; `shown` names it in errors (`x.ssp/SystemStructure.ssd` for a file
    /// unpacked from an archive).
    pub fn read(path: &Path, shown: &Path) -> Result<Document, SspError> {
        let text = std::fs::read_to_string(path).map_err(|source| SspError::Io {
            path: shown.to_owned(),
            source,
        })?;
        Document::parse(&text, shown)
    }

    /// Parses `text`; `file` names it in errors.
    pub fn parse(text: &str, file: &Path) -> Result<Document, SspError> {
        let at = |line, message: String| SspError::at(file, line, message);
        let mut reader = Reader::from_str(text);
        // Open elements; the root is the first one, popped last.
        let mut open: Vec<Element> = Vec::new();
        let mut root: Option<Element> = None;
        loop {
            let event = reader.read_event().map_err(|e| {
                let position = usize::try_from(reader.error_position()).unwrap_or(usize::MAX);
                at(line_of(text, position), format!("malformed XML: {e}"))
            })?;
            // The element just read starts at the last '<' before the reader's position
            // (attribute values cannot contain a raw '<').
            let line = || {
                let end = usize::try_from(reader.buffer_position())
                    .unwrap_or(usize::MAX)
                    .min(text.len());
                line_of(text, text[..end].rfind('<').unwrap_or(end))
            };
            match event {
                Event::Start(start) => open.push(element(&start, line(), file)?),
                Event::Empty(start) => {
                    let element = element(&start, line(), file)?;
                    attach(element, &mut open, &mut root, file)?;
                }
                Event::End(_) => {
                    // quick-xml has checked that the end tag matches the open element.
                    let element = open.pop().expect("quick-xml checks end tags");
                    attach(element, &mut open, &mut root, file)?;
                }
                Event::Eof => break,
                _ => {}
            }
        }
        if let Some(unclosed) = open.last() {
            return Err(at(
                line_of(text, text.len()),
                format!(
                    "malformed XML: <{}> (line {}) is not closed",
                    unclosed.name, unclosed.line
                ),
            ));
        }
        let root = root.ok_or_else(|| at(1, "malformed XML: no root element".to_owned()))?;
        Ok(Document {
            file: file.to_owned(),
            root,
        })
    }

    pub fn location(&self, element: &Element) -> Location {
        Location::new(&self.file, element.line)
    }

    pub fn error(&self, element: &Element, message: impl Into<String>) -> SspError {
        SspError::At {
            location: self.location(element),
            message: message.into(),
        }
    }

    /// The attribute `name` of `element`, which must be present.
    pub fn required<'e>(&self, element: &'e Element, name: &str) -> Result<&'e str, SspError> {
        element.attribute(name).ok_or_else(|| {
            self.error(
                element,
                format!("<{}> lacks the required attribute '{name}'", element.name),
            )
        })
    }

    /// The attribute `name` parsed as `T`, if present.
    pub fn parsed<T: FromStr>(&self, element: &Element, name: &str) -> Result<Option<T>, SspError> {
        element
            .attribute(name)
            .map(|text| {
                text.trim().parse().map_err(|_| {
                    self.error(
                        element,
                        format!(
                            "<{}> attribute {name}=\"{text}\" is not a valid {}",
                            element.name,
                            type_word::<T>()
                        ),
                    )
                })
            })
            .transpose()
    }

    /// The attribute `name` parsed as `T`, which must be present.
    pub fn required_parsed<T: FromStr>(
        &self,
        element: &Element,
        name: &str,
    ) -> Result<T, SspError> {
        self.required(element, name)?;
        Ok(self.parsed(element, name)?.expect("checked present"))
    }
}

fn type_word<T>() -> &'static str {
    match std::any::type_name::<T>() {
        "f64" => "number",
        "i32" => "32-bit integer",
        "bool" => "boolean (true/false)",
        other => other,
    }
}

fn element(start: &BytesStart, line: usize, file: &Path) -> Result<Element, SspError> {
    let mut attributes = Vec::new();
    for attribute in start.attributes() {
        let attribute =
            attribute.map_err(|e| SspError::at(file, line, format!("malformed XML: {e}")))?;
        let value = attribute
            .unescape_value()
            .map_err(|e| SspError::at(file, line, format!("malformed XML: {e}")))?;
        attributes.push((
            String::from_utf8_lossy(attribute.key.as_ref()).into_owned(),
            value.into_owned(),
        ));
    }
    Ok(Element {
        name: String::from_utf8_lossy(start.name().as_ref()).into_owned(),
        attributes,
        line,
        children: Vec::new(),
    })
}

/// A finished element becomes a child of the open one, or the root.
fn attach(
    element: Element,
    open: &mut [Element],
    root: &mut Option<Element>,
    file: &Path,
) -> Result<(), SspError> {
    match open.last_mut() {
        Some(parent) => parent.children.push(element),
        None if root.is_none() => *root = Some(element),
        None => {
            return Err(SspError::at(
                file,
                element.line,
                format!("malformed XML: a second root element <{}>", element.name),
            ))
        }
    }
    Ok(())
}

impl Element {
    pub fn attribute(&self, name: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(key, _)| key == name)
            .map(|(_, value)| value.as_str())
    }

    pub fn children_named<'e>(&'e self, name: &'e str) -> impl Iterator<Item = &'e Element> + 'e {
        self.children.iter().filter(move |child| child.name == name)
    }

    pub fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|child| child.name == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Document, SspError> {
        Document::parse(text, Path::new("x.ssd"))
    }

    #[test]
    fn elements_keep_their_lines_attributes_and_children() {
        let doc = parse(
            "<?xml version=\"1.0\"?>\n<a k=\"1 &amp; 2\">\n  <b/>\n  <c>\n    <d/>\n  </c>\n</a>\n",
        )
        .unwrap();
        assert_eq!(doc.root.name, "a");
        assert_eq!(doc.root.line, 2);
        assert_eq!(doc.root.attribute("k"), Some("1 & 2"));
        let names: Vec<_> = doc
            .root
            .children
            .iter()
            .map(|c| (c.name.as_str(), c.line))
            .collect();
        assert_eq!(names, [("b", 3), ("c", 4)]);
        assert_eq!(doc.root.child("c").unwrap().children[0].line, 5);
    }

    #[test]
    fn mismatched_end_tag_names_its_line() {
        let error = parse("<a>\n<b>\n</c>\n</a>").err().unwrap().to_string();
        assert!(error.starts_with("x.ssd:3: malformed XML"), "{error}");
    }

    #[test]
    fn unclosed_root_is_an_error() {
        let error = parse("<a>\n<b/>\n").err().unwrap().to_string();
        assert!(error.contains("<a> (line 1) is not closed"), "{error}");
    }

    #[test]
    fn bad_number_names_attribute_and_line() {
        let doc = parse("<a>\n<b v=\"0.0x1\"/></a>").unwrap();
        let b = doc.root.child("b").unwrap();
        let error = doc.parsed::<f64>(b, "v").err().unwrap().to_string();
        assert_eq!(
            error,
            "x.ssd:2: <b> attribute v=\"0.0x1\" is not a valid number"
        );
        let error = doc.required(b, "w").err().unwrap().to_string();
        assert_eq!(error, "x.ssd:2: <b> lacks the required attribute 'w'");
    }
}
