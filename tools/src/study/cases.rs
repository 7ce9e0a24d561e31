//! Study cases: parameter sets on the one packaged .ssp per controller (no copied system
//! files), flown in parallel, each reproducible alone with `tools run ... --param ...`.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context as _, Result};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde::Serialize;

use crate::bundle::{Sensors, SYSTEMS};
use airship_cosim::master::{Options, Simulation};
use airship_cosim::metrics::Acceptance;
use airship_cosim::{Flight, ACCEPTANCE_COLUMNS};
use crate::mission;
use crate::plot::{Chart, Stroke, GREY};

/// Seconds between recorded rows: the paper's 10 Hz log.
pub const RECORD_INTERVAL_S: f64 = 0.1;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Controller {
    /// Variable-property-aware (`controller_vpa`).
    Vpa,
    /// Frozen-inertia ablation (`controller_frozen`).
    Frozen,
}

impl Controller {
    pub const BOTH: [Controller; 2] = [Controller::Vpa, Controller::Frozen];

    /// The controller FMU's model identifier.
    pub fn fmu(self) -> &'static str {
        match self {
            Controller::Vpa => "controller_vpa",
            Controller::Frozen => "controller_frozen",
        }
    }

    pub fn short(self) -> &'static str {
        match self {
            Controller::Vpa => "vpa",
            Controller::Frozen => "frozen",
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            Controller::Vpa => "variable-property-aware",
            Controller::Frozen => "frozen-inertia",
        }
    }

    /// The packaged system of this controller (`bundle::SYSTEMS`).
    fn system_stem(self) -> &'static str {
        SYSTEMS.iter().find(|(_, c)| *c == self.fmu()).map(|(stem, _)| *stem).expect("bundle::SYSTEMS lists both controllers")
    }
}

/// The packaged system of controller `c` with `sensors` in `ssp_dir`.
fn system_path(ssp_dir: &Path, c: Controller, sensors: Sensors) -> PathBuf {
    ssp_dir.join(format!("{}.ssp", sensors.named(c.system_stem())))
}

/// The seed of a randomly drawn case: a ChaCha8 generator seeded with `seed` on `stream`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct CaseSeed {
    pub seed: u64,
    pub stream: u64,
}

/// One run: a controller's system with `component.variable=value` overrides.
#[derive(Clone, Debug, Serialize)]
pub struct Case {
    /// File-name safe and unique within its study.
    pub id: String,
    pub controller: Controller,
    pub parameters: Vec<String>,
    pub seed: Option<CaseSeed>,
}

impl Case {
    pub fn new(id: impl Into<String>, controller: Controller, parameters: Vec<String>) -> Case {
        Case { id: id.into(), controller, parameters, seed: None }
    }
}

pub use airship_cosim::parameter;

/// The two packaged systems, opened once; each serves many parallel runs.
pub struct Systems {
    ssp_dir: PathBuf,
    sensors: Sensors,
    vpa: Simulation,
    frozen: Simulation,
}

impl Systems {
    /// Opens both controllers' systems in the `sensors` configuration.
    pub fn open(ssp_dir: &Path, sensors: Sensors) -> Result<Systems> {
        let open = |c: Controller| -> Result<Simulation> {
            let path = system_path(ssp_dir, c, sensors);
            if !path.is_file() {
                bail!("{} is missing: run `tools build` first", path.display());
            }
            Simulation::open(&path, &[]).with_context(|| format!("opening {}", path.display()))
        };
        Ok(Systems { ssp_dir: ssp_dir.to_owned(), sensors, vpa: open(Controller::Vpa)?, frozen: open(Controller::Frozen)? })
    }

    pub fn simulation(&self, c: Controller) -> &Simulation {
        match c {
            Controller::Vpa => &self.vpa,
            Controller::Frozen => &self.frozen,
        }
    }

    pub fn ssp_path(&self, c: Controller) -> PathBuf {
        system_path(&self.ssp_dir, c, self.sensors)
    }

    /// The value the nominal run gives a Real parameter ([`Simulation::nominal`]).
    pub fn nominal(&self, c: Controller, component: &str, variable: &str) -> Result<f64> {
        Ok(self.simulation(c).nominal(component, variable)?)
    }

    /// The command line that reruns `case` alone, writing every output to `<dir>/<id>.csv`.
    pub fn command(&self, case: &Case, dir: &Path) -> String {
        let mut command = format!(
            "tools run {} --out {}",
            self.ssp_path(case.controller).display(),
            dir.join(format!("{}.csv", case.id)).display()
        );
        for p in &case.parameters {
            command.push_str(&format!(" --param {p}"));
        }
        command
    }
}

/// A progress bar on stderr (hidden when stderr is not a terminal).
pub fn progress(prefix: &str, runs: usize) -> ProgressBar {
    let bar = ProgressBar::new(runs as u64).with_prefix(prefix.to_owned());
    bar.set_style(
        ProgressStyle::with_template("{prefix:>16} [{bar:32}] {pos}/{len} runs  {elapsed_precise} (eta {eta})")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar
}

/// Fly every case in parallel (on the current rayon pool), recording the acceptance
/// columns and `keep` (or, with `csv_dir`, every output, streamed to `<csv_dir>/<id>.csv`),
/// and hand each flight to `reduce` as soon as it lands, so that only what `reduce` returns
/// outlives the run. Results are in case order.
pub fn fly<T: Send>(
    systems: &Systems,
    cases: &[Case],
    keep: &[&str],
    csv_dir: Option<&Path>,
    bar: &ProgressBar,
    reduce: impl Fn(&Case, Flight) -> Result<T> + Sync,
) -> Result<Vec<T>> {
    let mut outputs: Vec<String> = ACCEPTANCE_COLUMNS.iter().map(|s| s.to_string()).collect();
    outputs.extend(keep.iter().filter(|k| !ACCEPTANCE_COLUMNS.contains(k)).map(|s| s.to_string()));
    let results = cases
        .par_iter()
        .map(|case| {
            let options = Options {
                stop_time: None,
                record_interval: RECORD_INTERVAL_S,
                outputs: if csv_dir.is_some() { None } else { Some(outputs.clone()) },
                parameters: case.parameters.clone(),
            };
            let csv = csv_dir.map(|d| d.join(format!("{}.csv", case.id)));
            let flight = mission::fly(systems.simulation(case.controller), &options, keep, csv.as_deref())
                .with_context(|| format!("case {}", case.id))?;
            let result = reduce(case, flight);
            bar.inc(1);
            result
        })
        .collect();
    // a study may fly its cases in several calls on one bar
    if Some(bar.position()) == bar.length() {
        bar.finish();
    }
    results
}

/// What every study keeps of a run: its case, Table 5 acceptance and the derived times.
#[derive(Clone, Debug, Serialize)]
pub struct Outcome {
    pub case: Case,
    pub acceptance: Acceptance,
    pub terminal_pitch_deg: f64,
    pub terminal_altitude_m: f64,
    /// Why the run stopped early, if it did.
    pub failure: Option<String>,
    pub command: String,
}

impl Outcome {
    pub fn of(systems: &Systems, dir: &Path, case: &Case, flight: &Flight) -> Outcome {
        let c = &flight.columns;
        let a = flight.acceptance.clone();
        Outcome {
            case: case.clone(),
            terminal_pitch_deg: c.get("airship.pitch").last().map_or(f64::NAN, |p| p.to_degrees()),
            terminal_altitude_m: a.final_altitude_m,
            acceptance: a,
            failure: flight.failure.clone(),
            command: systems.command(case, dir),
        }
    }
}

/// `Some(x)` as "x" with `decimals`, None as "not settled".
pub fn seconds(value: Option<f64>) -> String {
    value.map_or("not settled".to_owned(), |v| format!("{v:.1} s"))
}

/// One row per outcome: the case, its Table 6 metrics and times, the `extra` columns
/// (name, value per outcome) and the rerun command.
pub fn write_outcomes_csv(path: &Path, outcomes: &[Outcome], extra: &[(&str, Vec<f64>)]) -> Result<()> {
    let names: Vec<&str> = extra.iter().map(|(name, _)| *name).collect();
    let mut w = OutcomesCsv::create(path, &names)?;
    for (k, o) in outcomes.iter().enumerate() {
        let values: Vec<f64> = extra.iter().map(|(_, values)| values[k]).collect();
        w.push(o, &values)?;
    }
    w.finish()
}

/// The rows of [`write_outcomes_csv`] written one outcome at a time, so that a large
/// ensemble need not hold its outcomes.
pub struct OutcomesCsv {
    writer: csv::Writer<std::fs::File>,
    extra: usize,
}

impl OutcomesCsv {
    /// Creates the file and writes the header with the `extra` column names.
    pub fn create(path: &Path, extra: &[&str]) -> Result<OutcomesCsv> {
        let mut writer = csv::Writer::from_path(path).with_context(|| format!("creating {}", path.display()))?;
        let mut header = vec![
            "case", "controller", "parameters", "seed", "stream", "pass", "altitude_error_m", "pitch_rms_deg",
            "pitch_rms_last_300s_deg", "pitch_rms_phase4_deg", "saturation_fraction", "residual_p95", "residual_max", "residual_max_time_s", "climb_start_s",
            "settling_after_climb_s", "terminal_pitch_deg", "terminal_altitude_m", "max_abs_pitch_deg",
            "max_abs_altitude_m", "final_ballast_kg", "failures",
        ];
        header.extend(extra);
        header.push("command");
        writer.write_record(&header)?;
        Ok(OutcomesCsv { writer, extra: extra.len() })
    }

    /// One row: `o` with the values of the extra columns.
    pub fn push(&mut self, o: &Outcome, extra: &[f64]) -> Result<()> {
        if extra.len() != self.extra {
            bail!("case {}: {} extra values for {} extra columns", o.case.id, extra.len(), self.extra);
        }
        let a = &o.acceptance;
        let opt = |v: Option<f64>| v.map_or(String::new(), |x| x.to_string());
        let mut failures = a.failures.clone();
        failures.extend(o.failure.clone());
        let mut row = vec![
            o.case.id.clone(),
            o.case.controller.fmu().to_owned(),
            o.case.parameters.join(" "),
            o.case.seed.map_or(String::new(), |s| s.seed.to_string()),
            o.case.seed.map_or(String::new(), |s| s.stream.to_string()),
            a.pass.to_string(),
            a.altitude_error_m.to_string(),
            a.pitch_rms_deg.to_string(),
            a.pitch_rms_last_300s_deg.to_string(),
            a.pitch_rms_phase4_deg.to_string(),
            a.saturation_fraction.to_string(),
            a.residual_p95.to_string(),
            a.residual_max.to_string(),
            a.residual_max_time_s.to_string(),
            opt(a.climb_start_s),
            opt(a.settling_after_climb_s),
            o.terminal_pitch_deg.to_string(),
            o.terminal_altitude_m.to_string(),
            a.max_abs_pitch_deg.to_string(),
            a.max_abs_altitude_m.to_string(),
            a.final_ballast_kg.to_string(),
            failures.join("; "),
        ];
        row.extend(extra.iter().map(|v| v.to_string()));
        row.push(o.command.clone());
        self.writer.write_record(&row)?;
        Ok(())
    }

    pub fn finish(mut self) -> Result<()> {
        self.writer.flush()?;
        Ok(())
    }
}

/// Kept time series of several flights side by side: `time`, then `<case>:<column>` for
/// each flight and column (empty cells after a run that stopped early).
pub fn write_traces_csv(path: &Path, flights: &[(&str, &Flight)], columns: &[&str]) -> Result<()> {
    let mut w = csv::Writer::from_path(path).with_context(|| format!("creating {}", path.display()))?;
    let mut header = vec!["time".to_owned()];
    for (id, _) in flights {
        header.extend(columns.iter().map(|c| format!("{id}:{c}")));
    }
    w.write_record(&header)?;
    let longest = flights.iter().max_by_key(|(_, f)| f.columns.time_s.len());
    let Some((_, longest)) = longest else { return Ok(()) };
    for (k, t) in longest.columns.time_s.iter().enumerate() {
        let mut row = vec![t.to_string()];
        for (_, f) in flights {
            for c in columns {
                row.push(f.columns.get(c).get(k).map_or(String::new(), |v| v.to_string()));
            }
        }
        w.write_record(&row)?;
    }
    w.flush()?;
    Ok(())
}

/// max |column| over a run.
pub fn peak_abs(flight: &Flight, column: &str) -> f64 {
    flight.columns.get(column).iter().fold(0.0, |m: f64, v| m.max(v.abs()))
}

/// (time, scale x value) of a kept column.
pub fn series(flight: &Flight, column: &str, scale: f64) -> Vec<(f64, f64)> {
    let c = &flight.columns;
    c.time_s.iter().zip(c.get(column)).map(|(&t, &v)| (t, v * scale)).collect()
}

/// The first recorded time of each mission phase after the first: (phase, time).
pub fn phase_starts(flight: &Flight) -> Vec<(i32, f64)> {
    let c = &flight.columns;
    let phase = c.get("controller.mission_phase");
    (1..phase.len()).filter(|&k| phase[k] != phase[k - 1]).map(|k| (phase[k] as i32, c.time_s[k])).collect()
}

/// The paper's two event lines: the start of the cargo transfer (phase 2, BALANCE) and of
/// the flight resumption (phase 4, CLIMB).
pub fn mark_phases(chart: Chart, starts: &[(i32, f64)]) -> Chart {
    starts.iter().fold(chart, |chart, &(phase, t)| match phase {
        2 => chart.reference("cargo transfer", t, false, GREY, Stroke::Dashed),
        4 => chart.event("flight resumption", t, GREY),
        _ => chart,
    })
}
