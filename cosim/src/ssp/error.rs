//! Errors of the SSP reader, writer and checks. Each names its place: the file and line of
//! the element at fault (quick-xml gives byte offsets; they are turned into lines), or the
//! file that could not be read.

use std::fmt;
use std::path::{Path, PathBuf};

use crate::fmi::FmiError;

/// `file:line` of an element in an .ssd or .ssv file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    pub file: PathBuf,
    pub line: usize,
}

impl Location {
    pub fn new(file: &Path, line: usize) -> Location {
        Location {
            file: file.to_owned(),
            line,
        }
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.file.display(), self.line)
    }
}

#[derive(Debug, thiserror::Error)]
pub enum SspError {
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },

    #[error("{}: {source}", path.display())]
    Archive {
        path: PathBuf,
        source: crate::unpack::UnpackError,
    },

    /// Malformed XML, a missing or invalid attribute, or a system that does not fit its FMUs.
    #[error("{location}: {message}")]
    At { location: Location, message: String },

    /// A component's FMU could not be opened.
    #[error("{location}: component '{component}': {source}")]
    Fmu {
        location: Location,
        component: String,
        source: Box<FmiError>,
    },
}

impl SspError {
    pub fn at(file: &Path, line: usize, message: impl Into<String>) -> SspError {
        SspError::At {
            location: Location::new(file, line),
            message: message.into(),
        }
    }
}

pub type Result<T> = std::result::Result<T, SspError>;
