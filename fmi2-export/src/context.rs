//! What a model sees of its instance: name, resources and logging.

use std::ffi::CString;
use std::path::{Path, PathBuf};

use crate::abi::{self, fmi2CallbackFunctions, fmi2Status};

/// Per-instance environment handed to the model's callbacks.
pub struct Context {
    instance_name: CString,
    callbacks: fmi2CallbackFunctions,
    logging_on: bool,
    resource_dir: Option<PathBuf>,
    start_time: f64,
}

// The callback struct holds C function pointers and the importer's opaque environment
// pointer; FMI 2.0 lets an instance be used from any one thread at a time.
unsafe impl Send for Context {}

impl Context {
    pub(crate) fn new(
        instance_name: &str,
        callbacks: fmi2CallbackFunctions,
        logging_on: bool,
        resource_dir: Option<PathBuf>,
    ) -> Self {
        Context {
            instance_name: to_c_string(instance_name),
            callbacks,
            logging_on,
            resource_dir,
            start_time: 0.0,
        }
    }

    /// A context that logs to nowhere, for driving a model directly from Rust.
    pub fn detached(resource_dir: Option<PathBuf>) -> Self {
        Context::new(
            "detached",
            fmi2CallbackFunctions {
                logger: None,
                allocateMemory: None,
                freeMemory: None,
                stepFinished: None,
                componentEnvironment: std::ptr::null_mut(),
            },
            false,
            resource_dir,
        )
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    /// The unpacked `resources/` folder of the FMU, if the importer gave a usable location.
    pub fn resource_dir(&self) -> Option<&Path> {
        self.resource_dir.as_deref()
    }

    /// `startTime` of fmi2SetupExperiment (0 if it was not called).
    pub fn start_time(&self) -> f64 {
        self.start_time
    }

    /// What `fmi2SetupExperiment` sets; also for a model driven directly from Rust.
    pub fn set_start_time(&mut self, start_time: f64) {
        self.start_time = start_time;
    }

    pub(crate) fn set_logging(&mut self, on: bool) {
        self.logging_on = on;
    }

    pub fn log_info(&self, message: &str) {
        if self.logging_on {
            self.log(abi::fmi2OK, "logInfo", message);
        }
    }

    pub fn log_warning(&self, message: &str) {
        self.log(abi::fmi2Warning, "logStatusWarning", message);
    }

    pub(crate) fn log_error(&self, message: &str) {
        self.log(abi::fmi2Error, "logStatusError", message);
    }

    fn log(&self, status: fmi2Status, category: &str, message: &str) {
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let category = to_c_string(category);
        let message = to_c_string(message);
        // SAFETY: the importer promised a valid logger for the instance's lifetime; the
        // message goes through "%s" so no format directive in it is interpreted.
        unsafe {
            logger(
                self.callbacks.componentEnvironment,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

/// A C string from arbitrary text (interior NULs become spaces).
fn to_c_string(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).unwrap_or_default()
}

/// The folder behind an `fmuResourceLocation` URI (`file:///a/b`, `file:/a/b`,
/// `file://localhost/a/b`), with %XX escapes decoded.
pub fn resource_path_from_uri(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // authority: empty or localhost
        let slash = after.find('/')?;
        let (authority, path) = after.split_at(slash);
        if !(authority.is_empty() || authority.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        path
    } else {
        rest
    };
    if !path.starts_with('/') {
        return None;
    }
    let bytes = path.as_bytes();
    let mut decoded = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            decoded.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            decoded.push(bytes[i]);
            i += 1;
        }
    }
    let text = String::from_utf8(decoded).ok()?;
    Some(PathBuf::from(text))
}

#[cfg(test)]
mod tests {
    use super::resource_path_from_uri as p;
    use std::path::PathBuf;

    #[test]
    fn uri_forms() {
        assert_eq!(p("file:///tmp/a%20b/resources"), Some(PathBuf::from("/tmp/a b/resources")));
        assert_eq!(p("file:/tmp/x/"), Some(PathBuf::from("/tmp/x/")));
        assert_eq!(p("file://localhost/tmp/x"), Some(PathBuf::from("/tmp/x")));
        assert_eq!(p("file://host/tmp/x"), None);
        assert_eq!(p("http://x/y"), None);
        assert_eq!(p("file:///bad%2"), None);
    }
}
