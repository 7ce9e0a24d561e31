//! `airship_cosim._native`: the library crate `airship-cosim` for Python. The Python package
//! (`python/airship_cosim/native.py`) turns what it returns into NumPy arrays; this module
//! only converts arguments and results at the boundary.
//!
//! Every mission flies with the GIL released ([`Python::detach`]), so other Python threads
//! run meanwhile and several missions fly in parallel from Python threads. Errors are raised
//! as `MasterError` or `SspError` carrying the library's message; a panic inside the library
//! is caught and raised as `MasterError` too, never carried across the boundary.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use airship_cosim::master::MasterError as RustMasterError;
use airship_cosim::master::Kind;
use airship_cosim::{dispersion, Columns, Options, Simulation};
use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use pyo3::types::PyByteArray;

mod records;
use records::Records;

create_exception!(_native, MasterError, PyException, "A run that could not be set up, or a component that failed.");
create_exception!(_native, SspError, PyException, "A system description (.ssp, .ssd, .ssv) that cannot be read or does not fit its FMUs.");

fn raise(error: RustMasterError) -> PyErr {
    match error {
        RustMasterError::Ssp(e) => SspError::new_err(e.to_string()),
        other => MasterError::new_err(other.to_string()),
    }
}

/// `f()`, with a panic turned into an error naming it.
fn guarded<T>(f: impl FnOnce() -> Result<T, RustMasterError>) -> Result<T, RustMasterError> {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|payload| {
        let what = payload
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "(no message)".to_owned());
        Err(RustMasterError::Plan(format!("internal error, please report: the library panicked: {what}")))
    })
}

fn from_bytes(what: &str, bytes: &[u8]) -> PyResult<Vec<f64>> {
    if bytes.len() % 8 != 0 {
        return Err(MasterError::new_err(format!("{what}: {} bytes is not a whole number of float64 values", bytes.len())));
    }
    Ok(bytes.chunks_exact(8).map(|c| f64::from_ne_bytes(c.try_into().expect("8 bytes"))).collect())
}

/// An opened system (.ssp zip, folder or .ssd) with its FMUs loaded, serving any number of
/// runs, from any number of threads, until it is closed: closing frees the FMUs and the
/// unpacked files at once (a run still flying keeps them until it ends), rather than whenever
/// Python collects the object.
#[pyclass(frozen, module = "airship_cosim._native")]
struct System {
    simulation: Mutex<Option<Arc<Simulation>>>,
}

impl System {
    fn simulation(&self) -> PyResult<Arc<Simulation>> {
        let guard = self.simulation.lock().unwrap_or_else(|e| e.into_inner());
        guard.clone().ok_or_else(|| MasterError::new_err("the system is closed"))
    }
}

/// What a run recorded: column names, their kinds ("Real", "Integer", "Boolean"), the rows
/// as the records of the structured array (see [`records`]) and why the run stopped early if
/// a component failed (the rows up to then are kept).
type Recorded<'py> = (Vec<String>, Vec<&'static str>, Bound<'py, PyByteArray>, Option<String>);

#[pymethods]
impl System {
    /// Opens `ssp`; `fmus` is a list of (component, FMU file) used instead of the packaged ones.
    #[new]
    #[pyo3(signature = (ssp, fmus = Vec::new()))]
    fn new(py: Python<'_>, ssp: PathBuf, fmus: Vec<(String, PathBuf)>) -> PyResult<System> {
        let simulation = py.detach(|| guarded(|| Simulation::open(&ssp, &fmus))).map_err(raise)?;
        Ok(System { simulation: Mutex::new(Some(Arc::new(simulation))) })
    }

    /// Frees the FMUs and the unpacked files (once no run uses them); later calls raise.
    fn close(&self, py: Python<'_>) {
        let taken = self.simulation.lock().unwrap_or_else(|e| e.into_inner()).take();
        py.detach(move || drop(taken));
    }

    /// The component names, in .ssd order.
    fn components(&self) -> PyResult<Vec<String>> {
        Ok(self.simulation()?.system().components.iter().map(|c| c.name.clone()).collect())
    }

    /// One run. `parameters`: `component.variable=value` overrides (after the .ssv bindings);
    /// `outputs`: recorded `component.variable` names (default every output).
    #[pyo3(signature = (parameters = Vec::new(), stop_time = None, record_interval = 0.1, outputs = None))]
    fn run<'py>(
        &self,
        py: Python<'py>,
        parameters: Vec<String>,
        stop_time: Option<f64>,
        record_interval: f64,
        outputs: Option<Vec<String>>,
    ) -> PyResult<Recorded<'py>> {
        let options = Options { stop_time, record_interval, outputs, parameters };
        let simulation = self.simulation()?;
        let (records, failure) = py
            .detach(|| {
                guarded(|| {
                    let plan = simulation.plan(&options)?;
                    let mut records = Records::new(plan.columns.iter().map(|c| c.kind).collect(), plan.rows());
                    let failure = match simulation.run(&options, &mut records) {
                        Ok(_) => None,
                        Err(e @ RustMasterError::Component { .. }) => Some(e.to_string()),
                        Err(e) => return Err(e),
                    };
                    Ok((records, failure))
                })
            })
            .map_err(raise)?;
        let kinds = records.kinds().map(Kind::name).collect();
        Ok((records.names, kinds, PyByteArray::new(py, &records.bytes), failure))
    }

    /// The value the nominal run gives a Real or Integer parameter `component.variable`.
    fn nominal(&self, name: &str) -> PyResult<f64> {
        let (component, variable) =
            name.split_once('.').ok_or_else(|| MasterError::new_err(format!("'{name}': expected component.variable")))?;
        self.simulation()?.nominal(component, variable).map_err(raise)
    }

    /// The `component.variable=value` overrides of dispersion case `k` of `seed` as drawn
    /// (the same as `tools study dispersion`'s case k).
    #[pyo3(signature = (k, seed = dispersion::DEFAULT_SEED))]
    fn dispersion_parameters(&self, k: u64, seed: u64) -> PyResult<Vec<String>> {
        let simulation = self.simulation()?;
        let nominal = dispersion::nominal(&simulation).map_err(raise)?;
        Ok(dispersion::parameters(k, seed, &nominal))
    }
}

/// The three dispersion factors (structural mass, pitch inertia, aerodynamic area) of case
/// `k` of `seed`.
#[pyfunction]
#[pyo3(signature = (k, seed = dispersion::DEFAULT_SEED))]
fn dispersion_factors(k: u64, seed: u64) -> [f64; 3] {
    dispersion::draw(seed, k)
}

/// The dispersion study's summary of cases given in case order: whether each passed, whether
/// it flew to its stop time, its terminal altitude and pitch (float64 bytes): a dict of the
/// running statistics (`n`, `passes`, the terminal Welford moments) and `wilson_95`.
#[pyfunction]
fn dispersion_summary<'py>(
    py: Python<'py>,
    passes: Vec<bool>,
    finished: Vec<bool>,
    terminal_altitude_m: &[u8],
    terminal_pitch_deg: &[u8],
) -> PyResult<Bound<'py, PyAny>> {
    let (altitude, pitch) = (from_bytes("terminal_altitude_m", terminal_altitude_m)?, from_bytes("terminal_pitch_deg", terminal_pitch_deg)?);
    let n = passes.len();
    if finished.len() != n || altitude.len() != n || pitch.len() != n {
        return Err(MasterError::new_err(format!(
            "{n} pass flags, {} finished flags, {} terminal altitudes and {} pitches: one of each per case",
            finished.len(),
            altitude.len(),
            pitch.len()
        )));
    }
    let mut running = dispersion::Running::default();
    for k in 0..n {
        running.push(passes[k], finished[k], altitude[k], pitch[k]);
    }
    let summary = python(py, &running)?;
    summary.set_item("wilson_95", running.wilson())?;
    Ok(summary)
}

fn recorded_columns(names: Vec<String>, time: &[u8], values: Vec<Vec<u8>>) -> PyResult<Columns> {
    let time_s = from_bytes("time", time)?;
    let values = names.iter().zip(&values).map(|(name, v)| from_bytes(name, v)).collect::<PyResult<Vec<_>>>()?;
    Columns::from_values(names, time_s, values).map_err(MasterError::new_err)
}

/// A serializable result as Python objects (a dict of its fields; NaN stays a float, an
/// absent value is None).
fn python<'py>(py: Python<'py>, value: &impl serde::Serialize) -> PyResult<Bound<'py, PyAny>> {
    pythonize::pythonize(py, value).map_err(|e| MasterError::new_err(e.to_string()))
}

/// The Table 5 acceptance of recorded columns (float64 bytes each, as `time`), as a dict.
/// `finished`: the run reached its stop time with every state finite.
#[pyfunction]
fn judge<'py>(py: Python<'py>, names: Vec<String>, time: &[u8], values: Vec<Vec<u8>>, finished: bool) -> PyResult<Bound<'py, PyAny>> {
    let columns = recorded_columns(names, time, values)?;
    python(py, &airship_cosim::judge(&columns, finished).map_err(MasterError::new_err)?)
}

/// The equilibrium check (SPEC 12) of recorded columns flown to 2400 s, as a dict.
#[pyfunction]
fn judge_equilibrium<'py>(py: Python<'py>, names: Vec<String>, time: &[u8], values: Vec<Vec<u8>>, finished: bool) -> PyResult<Bound<'py, PyAny>> {
    let columns = recorded_columns(names, time, values)?;
    python(py, &airship_cosim::judge_equilibrium(&columns, finished).map_err(MasterError::new_err)?)
}

#[pymodule]
fn _native(module: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = module.py();
    module.add_class::<System>()?;
    module.add_function(wrap_pyfunction!(dispersion_factors, module)?)?;
    module.add_function(wrap_pyfunction!(dispersion_summary, module)?)?;
    module.add_function(wrap_pyfunction!(judge, module)?)?;
    module.add_function(wrap_pyfunction!(judge_equilibrium, module)?)?;
    module.add("MasterError", py.get_type::<MasterError>())?;
    module.add("SspError", py.get_type::<SspError>())?;
    module.add("ACCEPTANCE_COLUMNS", airship_cosim::ACCEPTANCE_COLUMNS.to_vec())?;
    module.add("DISPERSED", dispersion::DISPERSED.to_vec())?;
    module.add("DEFAULT_SEED", dispersion::DEFAULT_SEED)?;
    Ok(())
}
