//! A flight: one run of a system with the acceptance columns kept in memory (and any other
//! recorded columns the caller wants), judged by the Table 5 acceptance of [`crate::metrics`].

use std::io;

use crate::master::{MasterError, Options, Recorder, Simulation};
use crate::metrics::{self, Acceptance, Equilibrium, Sample, Trace};

/// Columns the acceptance needs, as `component.variable`.
const ALTITUDE: &str = "airship.altitude";
const PITCH: &str = "airship.pitch";
const PHASE: &str = "controller.mission_phase";
const TANK_SATURATED: &str = "sbs.capacity_saturated";
const VALVE_SATURATED: &str = "controller.valve_capacity_saturated";
const RESIDUAL: &str = "controller.allocation_residual";
const BALLAST: &str = "sbs.ballast_mass";
pub const ACCEPTANCE_COLUMNS: [&str; 7] = [ALTITUDE, PITCH, PHASE, TANK_SATURATED, VALVE_SATURATED, RESIDUAL, BALLAST];

/// Keeps chosen columns of the recorded rows in memory (or every recorded column).
#[derive(Clone, Debug, Default)]
pub struct Columns {
    /// The kept columns' names; None until the header when every column is kept.
    wanted: Option<Vec<String>>,
    index: Vec<Option<usize>>,
    pub time_s: Vec<f64>,
    pub values: Vec<Vec<f64>>,
}

impl Columns {
    pub fn new(wanted: &[&str]) -> Columns {
        Columns {
            wanted: Some(wanted.iter().map(|s| s.to_string()).collect()),
            index: Vec::new(),
            time_s: Vec::new(),
            values: vec![Vec::new(); wanted.len()],
        }
    }

    /// Keeps every column the run records, in the run's order.
    pub fn every() -> Columns {
        Columns::default()
    }

    /// Columns recorded elsewhere (for instance by another master), to be judged: `values`
    /// holds one vector per name, each as long as `time_s`.
    pub fn from_values(names: Vec<String>, time_s: Vec<f64>, values: Vec<Vec<f64>>) -> Result<Columns, String> {
        if names.len() != values.len() {
            return Err(format!("{} column names for {} columns of values", names.len(), values.len()));
        }
        if let Some((name, column)) = names.iter().zip(&values).find(|(_, v)| v.len() != time_s.len()) {
            return Err(format!("column '{name}' has {} values for {} times", column.len(), time_s.len()));
        }
        Ok(Columns { index: (0..names.len()).map(Some).collect(), wanted: Some(names), time_s, values })
    }

    /// The kept columns' names, in the order of [`Columns::values`].
    pub fn names(&self) -> &[String] {
        self.wanted.as_deref().unwrap_or(&[])
    }

    /// The recorded values of `name`, if it is kept.
    pub fn try_get(&self, name: &str) -> Option<&[f64]> {
        let k = self.names().iter().position(|w| w == name)?;
        Some(&self.values[k])
    }

    /// The recorded values of `name` (one of the wanted columns).
    pub fn get(&self, name: &str) -> &[f64] {
        self.try_get(name).unwrap_or_else(|| panic!("column {name} not kept"))
    }
}

impl Recorder for Columns {
    fn header(&mut self, columns: &[String]) -> io::Result<()> {
        let wanted = self.wanted.get_or_insert_with(|| columns.to_vec());
        self.values.resize(wanted.len(), Vec::new());
        self.index = wanted.iter().map(|w| columns.iter().position(|c| c == w)).collect();
        if let Some(missing) = wanted.iter().zip(&self.index).find(|(_, i)| i.is_none()) {
            return Err(io::Error::new(io::ErrorKind::NotFound, format!("the run records no column '{}'", missing.0)));
        }
        Ok(())
    }

    fn row(&mut self, time: f64, values: &[f64]) -> io::Result<()> {
        self.time_s.push(time);
        for (column, index) in self.values.iter_mut().zip(&self.index) {
            column.push(index.map_or(f64::NAN, |i| values[i]));
        }
        Ok(())
    }
}

/// Sends every row to two recorders.
struct Tee<'a>(&'a mut dyn Recorder, &'a mut dyn Recorder);

impl Recorder for Tee<'_> {
    fn header(&mut self, columns: &[String]) -> io::Result<()> {
        self.0.header(columns)?;
        self.1.header(columns)
    }

    fn row(&mut self, time: f64, values: &[f64]) -> io::Result<()> {
        self.0.row(time, values)?;
        self.1.row(time, values)
    }
}

/// One flown mission: what was kept, its acceptance, and why it stopped early if it did.
pub struct Flight {
    pub columns: Columns,
    pub acceptance: Acceptance,
    pub failure: Option<String>,
}

impl Flight {
    /// The equilibrium check (SPEC 12) on this flight; meaningful for a flight flown to
    /// `metrics::EQUILIBRIUM_STOP_TIME_S`.
    pub fn equilibrium(&self) -> Equilibrium {
        metrics::equilibrium(&trace(&self.columns, self.failure.is_none()))
    }
}

/// The Table 5 acceptance of recorded columns (which must include [`ACCEPTANCE_COLUMNS`]);
/// `finished`: the run reached its stop time with every state finite.
pub fn judge(columns: &Columns, finished: bool) -> Result<Acceptance, String> {
    Ok(metrics::evaluate(&trace_of(columns, finished)?))
}

/// The equilibrium check (SPEC 12) of recorded columns flown to
/// `metrics::EQUILIBRIUM_STOP_TIME_S`.
pub fn judge_equilibrium(columns: &Columns, finished: bool) -> Result<Equilibrium, String> {
    Ok(metrics::equilibrium(&trace_of(columns, finished)?))
}

fn trace_of(columns: &Columns, finished: bool) -> Result<Trace, String> {
    match ACCEPTANCE_COLUMNS.iter().find(|c| columns.try_get(c).is_none()) {
        Some(missing) => Err(format!("the acceptance needs the column '{missing}'")),
        None => Ok(trace(columns, finished)),
    }
}

fn trace(columns: &Columns, finished: bool) -> Trace {
    let mut trace = Trace { states_finite: finished, ..Trace::default() };
    let (h, theta, phase) = (columns.get(ALTITUDE), columns.get(PITCH), columns.get(PHASE));
    let (tank, valve, residual, ballast) =
        (columns.get(TANK_SATURATED), columns.get(VALVE_SATURATED), columns.get(RESIDUAL), columns.get(BALLAST));
    for k in 0..columns.time_s.len() {
        trace.push(Sample {
            time_s: columns.time_s[k],
            altitude_m: h[k],
            pitch_rad: theta[k],
            mission_phase: phase[k] as i32,
            saturated: tank[k] != 0.0 || valve[k] != 0.0,
            allocation_residual: residual[k],
            ballast_mass_kg: ballast[k],
        });
    }
    trace
}

/// Fly `simulation` with `options`, keeping `keep` (besides the acceptance columns) in
/// memory and, with `also`, handing every recorded row to that recorder too (a CSV file, for
/// instance). A run that an FMU stops is judged on what it recorded (and fails: its states
/// are not all finite or it ended early); any other error is returned.
pub fn fly(
    simulation: &Simulation,
    options: &Options,
    keep: &[&str],
    also: Option<&mut dyn Recorder>,
) -> Result<Flight, MasterError> {
    let mut wanted: Vec<&str> = ACCEPTANCE_COLUMNS.to_vec();
    wanted.extend(keep.iter().filter(|k| !ACCEPTANCE_COLUMNS.contains(k)));
    let mut columns = Columns::new(&wanted);
    let outcome = match also {
        Some(other) => simulation.run(options, &mut Tee(&mut columns, other)),
        None => simulation.run(options, &mut columns),
    };
    let failure = match outcome {
        Ok(_) => None,
        Err(e @ MasterError::Component { .. }) => Some(e.to_string()),
        Err(e) => return Err(e),
    };
    let acceptance = metrics::evaluate(&trace(&columns, failure.is_none()));
    Ok(Flight { columns, acceptance, failure })
}
