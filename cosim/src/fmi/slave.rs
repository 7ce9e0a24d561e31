//! A safe handle on one FMI 2.0 Co-Simulation instance.
//!
//! Every call checks the returned status: fmi2OK and fmi2Warning succeed, anything else becomes
//! an [`FmiError::Call`] carrying the function name, the status and the messages the FMU
//! logged during that call. After fmi2Fatal no further function is called (FMI 2.0 section
//! 2.1.3), not even fmi2FreeInstance. Get/set take slices of value references and values and
//! do not allocate per call (Boolean conversion reuses one buffer); strings are the exception.
//! The call order itself is the FMU's to check.

use std::ffi::{c_void, CString};
use std::sync::Arc;

use fmi2_export::abi::{
    fmi2Boolean, fmi2CallbackFunctions, fmi2CoSimulation, fmi2Component, fmi2False, fmi2Status,
    fmi2String, fmi2True,
};

use super::error::{FmiError, Result, Status};
use super::fmu::FmuShared;
use super::functions::Fmi2Functions;
use super::logger::{tools_fmi2_logger, LogSink, Mark};

extern "C" {
    // The C library's allocator, handed to the FMU as allocateMemory / freeMemory.
    fn calloc(count: usize, size: usize) -> *mut c_void;
    fn free(pointer: *mut c_void);
}

/// How an instance logs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Logging {
    /// `loggingOn` of fmi2Instantiate: lets the FMU log its informational categories. Errors
    /// are logged by our export layer (and the Reference FMUs) whatever this is.
    pub logging_on: bool,
    /// Print each message to stderr as it arrives, besides keeping it.
    pub echo: bool,
}

fn boolean(value: bool) -> fmi2Boolean {
    if value {
        fmi2True
    } else {
        fmi2False
    }
}

pub struct Slave {
    component: fmi2Component,
    instance_name: String,
    fatal: bool,
    booleans: Vec<fmi2Boolean>,
    // The FMU may keep pointers to these until fmi2FreeInstance: boxed so they never move.
    log: Box<LogSink>,
    _callbacks: Box<fmi2CallbackFunctions>,
    _instance_name_c: CString,
    // Last: keeps the library loaded and the unpacked files in place while the instance lives.
    fmu: Arc<FmuShared>,
}

// SAFETY: an FMI 2.0 instance has no thread affinity, and our FMUs keep no global state. Every
// method takes `&mut self`, so one instance is never called from two threads at once (Slave is
// deliberately not Sync); the log sink it shares with the FMU is behind a mutex.
unsafe impl Send for Slave {}

impl Slave {
    pub(super) fn instantiate(
        fmu: Arc<FmuShared>,
        instance_name: &str,
        logging: Logging,
    ) -> Result<Slave> {
        let nul_error = |what| FmiError::NulByte {
            instance: instance_name.to_owned(),
            what,
        };
        let instance_name_c =
            CString::new(instance_name).map_err(|_| nul_error("the instance name"))?;
        let guid =
            CString::new(fmu.model_description.guid.as_str()).map_err(|_| nul_error("the GUID"))?;
        let resource_uri = CString::new(fmu.directory.resource_uri())
            .map_err(|_| nul_error("the resource URI"))?;
        let log = Box::new(LogSink::new(logging.echo));
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(tools_fmi2_logger),
            allocateMemory: Some(calloc),
            freeMemory: Some(free),
            stepFinished: None,
            componentEnvironment: log.as_environment(),
        });
        let mark = log.mark();
        // SAFETY: all strings are NUL-terminated and outlive the call; the callbacks and the
        // sink they point to are boxed and owned by the Slave until after fmi2FreeInstance.
        let component = unsafe {
            (fmu.library.functions.instantiate)(
                instance_name_c.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                resource_uri.as_ptr(),
                &*callbacks,
                fmi2False,
                boolean(logging.logging_on),
            )
        };
        if component.is_null() {
            return Err(FmiError::Instantiate {
                instance: instance_name.to_owned(),
                messages: log.since(mark),
            });
        }
        Ok(Slave {
            component,
            instance_name: instance_name.to_owned(),
            fatal: false,
            booleans: Vec::new(),
            log,
            _callbacks: callbacks,
            _instance_name_c: instance_name_c,
            fmu,
        })
    }

    /// Runs one FMI call and turns its status into a result.
    fn call(
        &mut self,
        function: &'static str,
        body: impl FnOnce(&Fmi2Functions, fmi2Component) -> fmi2Status,
    ) -> Result<()> {
        if self.fatal {
            return Err(FmiError::AfterFatal {
                instance: self.instance_name.clone(),
                function,
            });
        }
        let mark = self.log.mark();
        let status = Status::from_raw(body(&self.fmu.library.functions, self.component));
        self.check(function, status, mark)
    }

    fn check(&mut self, function: &'static str, status: Status, mark: Mark) -> Result<()> {
        if status.is_success() {
            return Ok(());
        }
        if status == Status::Fatal {
            self.fatal = true;
        }
        Err(FmiError::Call {
            instance: self.instance_name.clone(),
            function,
            status,
            messages: self.log.since(mark),
        })
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<()> {
        self.call("fmi2SetupExperiment", |f, c| unsafe {
            (f.setup_experiment)(
                c,
                boolean(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start_time,
                boolean(stop_time.is_some()),
                stop_time.unwrap_or(0.0),
            )
        })
    }

    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        self.call("fmi2EnterInitializationMode", |f, c| unsafe {
            (f.enter_initialization_mode)(c)
        })
    }

    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        self.call("fmi2ExitInitializationMode", |f, c| unsafe {
            (f.exit_initialization_mode)(c)
        })
    }

    /// Advances from `current_time` by `step`. We never roll back, so
    /// noSetFMUStatePriorToCurrentPoint is true.
    pub fn do_step(&mut self, current_time: f64, step: f64) -> Result<()> {
        self.call("fmi2DoStep", |f, c| unsafe {
            (f.do_step)(c, current_time, step, fmi2True)
        })
    }

    pub fn terminate(&mut self) -> Result<()> {
        self.call("fmi2Terminate", |f, c| unsafe { (f.terminate)(c) })
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<()> {
        assert_eq!(vrs.len(), values.len(), "get_real: one value per reference");
        self.call("fmi2GetReal", |f, c| unsafe {
            (f.get_real)(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        })
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        assert_eq!(vrs.len(), values.len(), "set_real: one value per reference");
        self.call("fmi2SetReal", |f, c| unsafe {
            (f.set_real)(c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<()> {
        assert_eq!(
            vrs.len(),
            values.len(),
            "get_integer: one value per reference"
        );
        self.call("fmi2GetInteger", |f, c| unsafe {
            (f.get_integer)(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        })
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        assert_eq!(
            vrs.len(),
            values.len(),
            "set_integer: one value per reference"
        );
        self.call("fmi2SetInteger", |f, c| unsafe {
            (f.set_integer)(c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<()> {
        assert_eq!(
            vrs.len(),
            values.len(),
            "get_boolean: one value per reference"
        );
        let mut raw = std::mem::take(&mut self.booleans);
        raw.clear();
        raw.resize(vrs.len(), fmi2False);
        let result = self.call("fmi2GetBoolean", |f, c| unsafe {
            (f.get_boolean)(c, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr())
        });
        for (value, &raw_value) in values.iter_mut().zip(&raw) {
            *value = raw_value != fmi2False;
        }
        self.booleans = raw;
        result
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<()> {
        assert_eq!(
            vrs.len(),
            values.len(),
            "set_boolean: one value per reference"
        );
        let mut raw = std::mem::take(&mut self.booleans);
        raw.clear();
        raw.extend(values.iter().map(|&value| boolean(value)));
        let result = self.call("fmi2SetBoolean", |f, c| unsafe {
            (f.set_boolean)(c, vrs.as_ptr(), vrs.len(), raw.as_ptr())
        });
        self.booleans = raw;
        result
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<()> {
        assert_eq!(
            vrs.len(),
            values.len(),
            "set_string: one value per reference"
        );
        let owned = values
            .iter()
            .map(|&value| CString::new(value))
            .collect::<std::result::Result<Vec<_>, _>>()
            .map_err(|_| FmiError::NulByte {
                instance: self.instance_name.clone(),
                what: "a String value",
            })?;
        let pointers: Vec<fmi2String> = owned.iter().map(|value| value.as_ptr()).collect();
        self.call("fmi2SetString", |f, c| unsafe {
            (f.set_string)(c, vrs.as_ptr(), vrs.len(), pointers.as_ptr())
        })
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        if !self.fatal {
            // SAFETY: the component came from fmi2Instantiate of this library and is freed once.
            unsafe { (self.fmu.library.functions.free_instance)(self.component) }
        }
    }
}
