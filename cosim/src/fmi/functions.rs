//! The FMI 2.0 Co-Simulation function set of one loaded binary (`fmi2FunctionTypes.h`),
//! resolved once when the library is loaded. A binary that lacks any of the functions is
//! refused with the list of the missing names.

use std::ffi::CStr;
use std::path::Path;

use fmi2_export::abi::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Integer,
    fmi2Real, fmi2Status, fmi2StatusKind, fmi2String, fmi2Type, fmi2TypesPlatform,
    fmi2ValueReference, fmi2Version,
};
use libloading::Library;

use super::error::{FmiError, Result};

type Vr = *const fmi2ValueReference;

macro_rules! fmi2_functions {
    ($($field:ident = $symbol:literal : $ty:ty,)*) => {
        /// Pointers into the loaded library; valid while the `Library` they came from is loaded
        /// (the owning `Fmu` keeps both together).
        // Every function is resolved so that an incomplete binary is refused at load time,
        // even those this importer does not call.
        #[allow(dead_code)]
        pub struct Fmi2Functions {
            $(pub $field: $ty,)*
        }

        impl Fmi2Functions {
            /// # Safety
            /// `library` must be an FMI 2.0 binary, whose symbols have the types of the standard.
            unsafe fn resolve(library: &Library, path: &Path) -> Result<Fmi2Functions> {
                let mut missing = Vec::new();
                $(
                    let $field = library
                        .get::<$ty>(concat!($symbol, "\0").as_bytes())
                        .map(|symbol| *symbol)
                        .ok();
                    if $field.is_none() {
                        missing.push($symbol);
                    }
                )*
                match ($($field,)*) {
                    ($(Some($field),)*) => Ok(Fmi2Functions { $($field,)* }),
                    _ => Err(FmiError::MissingFunctions { path: path.to_owned(), missing }),
                }
            }
        }
    };
}

fmi2_functions! {
    get_types_platform = "fmi2GetTypesPlatform": unsafe extern "C" fn() -> fmi2String,
    get_version = "fmi2GetVersion": unsafe extern "C" fn() -> fmi2String,
    set_debug_logging = "fmi2SetDebugLogging":
        unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status,
    instantiate = "fmi2Instantiate": unsafe extern "C" fn(
        fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions,
        fmi2Boolean, fmi2Boolean,
    ) -> fmi2Component,
    free_instance = "fmi2FreeInstance": unsafe extern "C" fn(fmi2Component),
    setup_experiment = "fmi2SetupExperiment": unsafe extern "C" fn(
        fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real,
    ) -> fmi2Status,
    enter_initialization_mode = "fmi2EnterInitializationMode":
        unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    exit_initialization_mode = "fmi2ExitInitializationMode":
        unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    terminate = "fmi2Terminate": unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    reset = "fmi2Reset": unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    get_real = "fmi2GetReal":
        unsafe extern "C" fn(fmi2Component, Vr, usize, *mut fmi2Real) -> fmi2Status,
    get_integer = "fmi2GetInteger":
        unsafe extern "C" fn(fmi2Component, Vr, usize, *mut fmi2Integer) -> fmi2Status,
    get_boolean = "fmi2GetBoolean":
        unsafe extern "C" fn(fmi2Component, Vr, usize, *mut fmi2Boolean) -> fmi2Status,
    get_string = "fmi2GetString":
        unsafe extern "C" fn(fmi2Component, Vr, usize, *mut fmi2String) -> fmi2Status,
    set_real = "fmi2SetReal":
        unsafe extern "C" fn(fmi2Component, Vr, usize, *const fmi2Real) -> fmi2Status,
    set_integer = "fmi2SetInteger":
        unsafe extern "C" fn(fmi2Component, Vr, usize, *const fmi2Integer) -> fmi2Status,
    set_boolean = "fmi2SetBoolean":
        unsafe extern "C" fn(fmi2Component, Vr, usize, *const fmi2Boolean) -> fmi2Status,
    set_string = "fmi2SetString":
        unsafe extern "C" fn(fmi2Component, Vr, usize, *const fmi2String) -> fmi2Status,
    get_fmu_state = "fmi2GetFMUstate":
        unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    set_fmu_state = "fmi2SetFMUstate":
        unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status,
    free_fmu_state = "fmi2FreeFMUstate":
        unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    serialized_fmu_state_size = "fmi2SerializedFMUstateSize":
        unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status,
    serialize_fmu_state = "fmi2SerializeFMUstate":
        unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status,
    deserialize_fmu_state = "fmi2DeSerializeFMUstate":
        unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status,
    get_directional_derivative = "fmi2GetDirectionalDerivative": unsafe extern "C" fn(
        fmi2Component, Vr, usize, Vr, usize, *const fmi2Real, *mut fmi2Real,
    ) -> fmi2Status,
    set_real_input_derivatives = "fmi2SetRealInputDerivatives": unsafe extern "C" fn(
        fmi2Component, Vr, usize, *const fmi2Integer, *const fmi2Real,
    ) -> fmi2Status,
    get_real_output_derivatives = "fmi2GetRealOutputDerivatives": unsafe extern "C" fn(
        fmi2Component, Vr, usize, *const fmi2Integer, *mut fmi2Real,
    ) -> fmi2Status,
    do_step = "fmi2DoStep":
        unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status,
    cancel_step = "fmi2CancelStep": unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    get_status = "fmi2GetStatus":
        unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Status) -> fmi2Status,
    get_real_status = "fmi2GetRealStatus":
        unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Real) -> fmi2Status,
    get_integer_status = "fmi2GetIntegerStatus":
        unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Integer) -> fmi2Status,
    get_boolean_status = "fmi2GetBooleanStatus":
        unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status,
    get_string_status = "fmi2GetStringStatus":
        unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2String) -> fmi2Status,
}

/// A loaded FMI 2.0 binary with its resolved functions. Field order matters: the function
/// pointers are dropped before the library is unloaded.
pub struct Fmi2Library {
    pub functions: Fmi2Functions,
    _library: Library,
}

impl Fmi2Library {
    /// Loads `path` and checks that it is an FMI 2.0 binary with the default types platform.
    pub fn load(path: &Path) -> Result<Fmi2Library> {
        // SAFETY: loading runs the library's initialisers; an FMU binary is trusted code by
        // the nature of co-simulation (we are about to call into it anyway).
        let library = unsafe { Library::new(path) }.map_err(|source| FmiError::Load {
            path: path.to_owned(),
            source,
        })?;
        // SAFETY: symbols named fmi2* in an FMU binary have the types of the FMI 2.0 standard.
        let functions = unsafe { Fmi2Functions::resolve(&library, path)? };
        let check = |function: &'static str, found: fmi2String, expected: &'static CStr| {
            // SAFETY: both functions return a static NUL-terminated string (or null).
            let found = if found.is_null() {
                String::new()
            } else {
                unsafe { CStr::from_ptr(found) }
                    .to_string_lossy()
                    .into_owned()
            };
            if found.as_bytes() == expected.to_bytes() {
                Ok(())
            } else {
                Err(FmiError::Incompatible {
                    path: path.to_owned(),
                    function,
                    found,
                    expected: expected.to_str().unwrap_or_default(),
                })
            }
        };
        // SAFETY: argument-less functions of the standard.
        check(
            "fmi2GetVersion",
            unsafe { (functions.get_version)() },
            fmi2Version,
        )?;
        check(
            "fmi2GetTypesPlatform",
            unsafe { (functions.get_types_platform)() },
            fmi2TypesPlatform,
        )?;
        Ok(Fmi2Library {
            functions,
            _library: library,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A shared library with only the two version functions, compiled with the system C compiler.
    fn incomplete_binary(dir: &Path) -> std::path::PathBuf {
        let source = dir.join("partial.c");
        std::fs::write(
            &source,
            "const char *fmi2GetVersion(void) { return \"2.0\"; }\n\
             const char *fmi2GetTypesPlatform(void) { return \"default\"; }\n",
        )
        .unwrap();
        let binary = dir.join("partial.so");
        let status = std::process::Command::new("cc")
            .args(["-shared", "-fPIC", "-o"])
            .arg(&binary)
            .arg(&source)
            .status()
            .unwrap();
        assert!(status.success());
        binary
    }

    #[test]
    fn a_binary_missing_functions_is_refused_with_every_missing_name() {
        let dir = tempfile::tempdir().unwrap();
        let binary = incomplete_binary(dir.path());
        let Err(FmiError::MissingFunctions { path, missing }) = Fmi2Library::load(&binary) else {
            panic!("an incomplete binary must be refused");
        };
        assert_eq!(path, binary);
        // The FMI 2.0 CS set has 34 functions; the test binary defines 2 of them.
        assert_eq!(missing.len(), 32, "{missing:?}");
        assert!(missing.contains(&"fmi2DoStep"));
        assert!(missing.contains(&"fmi2DeSerializeFMUstate"));
        assert!(!missing.contains(&"fmi2GetVersion"));
    }

    #[test]
    fn a_missing_binary_is_an_error_naming_it() {
        let error = Fmi2Library::load(Path::new("/nonexistent/binaries/linux64/x.so"))
            .err()
            .unwrap()
            .to_string();
        assert!(
            error.contains("/nonexistent/binaries/linux64/x.so"),
            "{error}"
        );
    }
}
