//! Errors of the FMI importer. Each one names the place it comes from: the file (and line,
//! for modelDescription.xml), the missing symbol, or the instance, function and status of a
//! failed call together with the messages the FMU logged during that call.

use std::fmt;
use std::path::PathBuf;

use fmi2_export::abi::{
    fmi2Discard, fmi2Error, fmi2Fatal, fmi2OK, fmi2Pending, fmi2Status, fmi2Warning,
};

use super::logger::LogMessage;

/// An `fmi2Status` as returned by an FMU. Decoded from the C integer without trusting it to be
/// in range (an out-of-range value is kept as `Invalid`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
    Invalid(fmi2Status),
}

impl Status {
    #[allow(non_upper_case_globals)] // the C names of the constants
    pub fn from_raw(raw: fmi2Status) -> Status {
        match raw {
            fmi2OK => Status::Ok,
            fmi2Warning => Status::Warning,
            fmi2Discard => Status::Discard,
            fmi2Error => Status::Error,
            fmi2Fatal => Status::Fatal,
            fmi2Pending => Status::Pending,
            other => Status::Invalid(other),
        }
    }

    /// fmi2OK and fmi2Warning mean the call did its job (FMI 2.0 section 2.1.3: with a warning
    /// "the computation can continue"); everything else is a failure of the call.
    pub fn is_success(self) -> bool {
        matches!(self, Status::Ok | Status::Warning)
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Status::Ok => f.write_str("fmi2OK"),
            Status::Warning => f.write_str("fmi2Warning"),
            Status::Discard => f.write_str("fmi2Discard"),
            Status::Error => f.write_str("fmi2Error"),
            Status::Fatal => f.write_str("fmi2Fatal"),
            Status::Pending => f.write_str("fmi2Pending"),
            Status::Invalid(raw) => write!(f, "invalid fmi2Status {raw}"),
        }
    }
}

/// The messages of a failed call, appended to its error text.
pub struct Messages<'a>(pub &'a [LogMessage]);

impl fmt::Display for Messages<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.0.is_empty() {
            return f.write_str(" (the FMU logged no message)");
        }
        for message in self.0 {
            write!(f, "\n  {message}")?;
        }
        Ok(())
    }
}

#[derive(Debug, thiserror::Error)]
pub enum FmiError {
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

    #[error("{}:{line}: {message}", file.display())]
    ModelDescription {
        file: PathBuf,
        line: usize,
        message: String,
    },

    #[error("{}: cannot load the FMU binary: {source}", path.display())]
    Load {
        path: PathBuf,
        source: libloading::Error,
    },

    #[error("{}: missing FMI 2.0 function(s): {}", path.display(), missing.join(", "))]
    MissingFunctions {
        path: PathBuf,
        missing: Vec<&'static str>,
    },

    #[error("{}: {function} returned \"{found}\", expected \"{expected}\"", path.display())]
    Incompatible {
        path: PathBuf,
        function: &'static str,
        found: String,
        expected: &'static str,
    },

    #[error("{model}: no variable named '{name}'")]
    UnknownVariable { model: String, name: String },

    #[error("{model}: variable '{name}' is of type {found}, not {expected}")]
    VariableType {
        model: String,
        name: String,
        found: &'static str,
        expected: &'static str,
    },

    #[error("{instance}: {what} contains a NUL byte")]
    NulByte {
        instance: String,
        what: &'static str,
    },

    #[error("{instance}: fmi2Instantiate returned NULL{}", Messages(messages))]
    Instantiate {
        instance: String,
        messages: Vec<LogMessage>,
    },

    #[error("{instance}: {function} returned {status}{}", Messages(messages))]
    Call {
        instance: String,
        function: &'static str,
        status: Status,
        messages: Vec<LogMessage>,
    },

    #[error("{instance}: {function} not called: an earlier call returned fmi2Fatal")]
    AfterFatal {
        instance: String,
        function: &'static str,
    },
}

pub type Result<T> = std::result::Result<T, FmiError>;
