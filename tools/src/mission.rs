//! Flying a mission on an .ssp with our master (the library's [`airship_cosim::fly`], with
//! every column in a CSV file if asked), the acceptance table beside the paper's Table 6, and
//! the mission figures.

use std::path::{Path, PathBuf};

use anyhow::Result;

use airship_cosim::master::{CsvRecorder, Options, Simulation};
use airship_cosim::metrics::{self, Acceptance, Equilibrium};
use airship_cosim::{Columns, Flight};
use crate::plot::{Figure, Panel, Series};

/// [`airship_cosim::fly`], with every recorded column also written to `csv` if given.
pub fn fly(simulation: &Simulation, options: &Options, keep: &[&str], csv: Option<&Path>) -> Result<Flight> {
    Ok(match csv {
        Some(path) => {
            let mut file = CsvRecorder::create(path)?;
            airship_cosim::fly(simulation, options, keep, Some(&mut file))?
        }
        None => airship_cosim::fly(simulation, options, keep, None)?,
    })
}

/// The paper's Table 6 row for a controller, if it has one.
pub struct PaperRow {
    pub altitude_error_m: f64,
    pub pitch_rms_deg: f64,
    pub saturation_fraction: f64,
    pub residual_p95: f64,
    pub residual_max: f64,
    pub residual_max_time_s: f64,
}

pub const PAPER_VPA: PaperRow = PaperRow {
    altitude_error_m: 2.985,
    pitch_rms_deg: 0.165,
    saturation_fraction: 0.0,
    residual_p95: 0.00761,
    residual_max: 1.611,
    residual_max_time_s: 157.3,
};

pub const PAPER_FROZEN: PaperRow = PaperRow {
    altitude_error_m: 2.806,
    pitch_rms_deg: 0.157,
    saturation_fraction: 0.0,
    residual_p95: 0.00758,
    residual_max: 1.606,
    residual_max_time_s: 157.3,
};

/// The acceptance table (paper Table 6 columns) with the paper's row under each of ours.
/// Pitch RMS over three windows (metrics.rs): "climb+300" is the Table 5 steady-climb one,
/// "last 300" and "phase 4" are reported beside it; settling is counted from climb
/// initiation. The paper gives one pitch RMS per case (its window is not stated).
pub fn acceptance_table(rows: &[(&str, &Acceptance, Option<&PaperRow>)]) -> String {
    let mut text = format!(
        "{:<30} {:>9} {:>9} {:>9} {:>9} {:>8} {:>10} {:>16} {:>9} {:>10}\n",
        "case", "alt err", "RMS", "RMS", "RMS", "sat", "resid", "resid max", "settle s", "ballast"
    );
    text.push_str(&format!(
        "{:<30} {:>9} {:>9} {:>9} {:>9} {:>8} {:>10} {:>16} {:>9} {:>10} {:>4}\n",
        "", "m", "climb+300", "last 300", "phase 4", "frac", "P95", "(t s)", "of climb", "kg", "pass"
    ));
    let opt = |v: Option<f64>, decimals: usize| v.map_or("-".to_owned(), |t| format!("{t:.decimals$}"));
    for (label, a, paper) in rows {
        text.push_str(&format!(
            "{:<30} {:>9.3} {:>9.3} {:>9.3} {:>9.3} {:>8.3} {:>10.5} {:>16} {:>9} {:>10.2} {:>4}\n",
            label,
            a.altitude_error_m,
            a.pitch_rms_deg,
            a.pitch_rms_last_300s_deg,
            a.pitch_rms_phase4_deg,
            a.saturation_fraction,
            a.residual_p95,
            format!("{:.3} ({:.1})", a.residual_max, a.residual_max_time_s),
            opt(a.settling_after_climb_s, 1),
            a.final_ballast_kg,
            if a.pass { "yes" } else { "NO" }
        ));
        if let Some(p) = paper {
            text.push_str(&format!(
                "{:<30} {:>9.3} {:>9.3} {:>9} {:>9} {:>8.3} {:>10.5} {:>16} {:>9} {:>10} {:>4}\n",
                "  paper",
                p.altitude_error_m,
                p.pitch_rms_deg,
                "-",
                "-",
                p.saturation_fraction,
                p.residual_p95,
                format!("{:.3} ({:.1})", p.residual_max, p.residual_max_time_s),
                "-",
                "965.97",
                "yes"
            ));
        }
        for failure in &a.failures {
            text.push_str(&format!("{:<30} fails: {failure}\n", ""));
        }
    }
    text
}

/// The equilibrium check of each flight flown to 2400 s (SPEC 12).
pub fn equilibrium_table(rows: &[(&str, &Equilibrium)]) -> String {
    let mut text = format!(
        "equilibrium: flown to {} s, from {} s on within {} m of {} m and {} deg of {} deg\n",
        metrics::EQUILIBRIUM_STOP_TIME_S,
        metrics::EQUILIBRIUM_FROM_S,
        metrics::EQUILIBRIUM_ALTITUDE_BAND_M,
        metrics::TARGET_ALTITUDE_M,
        metrics::EQUILIBRIUM_PITCH_BAND_DEG,
        metrics::TARGET_PITCH_DEG
    );
    text.push_str(&format!(
        "{:<30} {:>18} {:>20} {:>11} {:>12} {:>5}\n",
        "case", "max |dh| m (t s)", "max |dtheta| (t s)", "h end m", "theta end", "pass"
    ));
    for (label, e) in rows {
        text.push_str(&format!(
            "{:<30} {:>18} {:>20} {:>11.2} {:>12.3} {:>5}\n",
            label,
            format!("{:.2} ({:.1})", e.max_altitude_deviation_m, e.max_altitude_deviation_time_s),
            format!("{:.3} ({:.1})", e.max_pitch_deviation_deg, e.max_pitch_deviation_time_s),
            e.final_altitude_m,
            e.final_pitch_deg,
            if e.pass { "yes" } else { "NO" }
        ));
        for failure in &e.failures {
            text.push_str(&format!("{:<30} fails: {failure}\n", ""));
        }
    }
    text
}

/// Columns the mission figures draw.
pub const FIGURE_COLUMNS: [&str; 14] = [
    "airship.altitude",
    "airship.vertical_speed",
    "airship.pitch",
    "airship.q",
    "airship.total_mass",
    "sbs.volume_front",
    "sbs.volume_middle",
    "sbs.volume_rear",
    "sbs.pump_speed",
    "sbs.valve_front",
    "sbs.valve_middle",
    "sbs.valve_rear",
    "sbs.pump_flow",
    "controller.mission_phase",
];

fn series(columns: &Columns, name: &str, label: &str, scale: f64) -> Series {
    let points = columns.time_s.iter().zip(columns.get(name)).map(|(&t, &v)| (t, v * scale)).collect();
    Series::line(label, points)
}

/// The times at which the mission phase changes.
fn phase_changes(columns: &Columns) -> Vec<(i32, f64)> {
    let phase = columns.get("controller.mission_phase");
    (1..phase.len()).filter(|&k| phase[k] != phase[k - 1]).map(|k| (phase[k] as i32, columns.time_s[k])).collect()
}

/// The mission figure of each flight (label, flight): altitude, vertical speed, pitch, pitch
/// rate, total mass, pump speed and flow of every flight; the tank volumes and drain openings
/// of the first (three lines a flight would crowd them); the targets and phase changes drawn.
pub fn mission_figure(flights: &[(&str, &Flight)]) -> Figure {
    let first = flights.first().map_or("", |(label, _)| *label);
    let mut panels = vec![
        Panel::new("altitude", "time [s]", "altitude [m]").with_target("target 167 m", metrics::TARGET_ALTITUDE_M),
        Panel::new("vertical speed", "time [s]", "dh/dt [m/s]").with_target("descent -0.7 m/s", -0.7),
        Panel::new("pitch", "time [s]", "pitch [deg]").with_target("target 12 deg", metrics::TARGET_PITCH_DEG),
        Panel::new("pitch rate", "time [s]", "q [deg/s]"),
        Panel::new("total mass", "time [s]", "mass [kg]"),
        Panel::new(format!("tank volumes, {first}"), "time [s]", "volume [m3]"),
        Panel::new("pump speed", "time [s]", "speed [rpm]"),
        Panel::new("pump flow", "time [s]", "flow [L/s]"),
        Panel::new(format!("drain valves, {first}"), "time [s]", "opening [-]"),
    ];
    let rpm = 60.0 / (2.0 * std::f64::consts::PI);
    for (label, flight) in flights {
        let c = &flight.columns;
        panels[0].series.push(series(c, "airship.altitude", label, 1.0));
        panels[1].series.push(series(c, "airship.vertical_speed", label, 1.0));
        panels[2].series.push(series(c, "airship.pitch", label, 1f64.to_degrees()));
        panels[3].series.push(series(c, "airship.q", label, 1f64.to_degrees()));
        panels[4].series.push(series(c, "airship.total_mass", label, 1.0));
        panels[6].series.push(series(c, "sbs.pump_speed", label, rpm));
        panels[7].series.push(series(c, "sbs.pump_flow", label, 1e3));
    }
    if let Some((_, first)) = flights.first() {
        for tank in ["front", "middle", "rear"] {
            panels[5].series.push(series(&first.columns, &format!("sbs.volume_{tank}"), tank, 1.0));
            panels[8].series.push(series(&first.columns, &format!("sbs.valve_{tank}"), tank, 1.0));
        }
        for (phase, t) in phase_changes(&first.columns) {
            panels = panels.into_iter().map(|p| p.with_x_marker(format!("phase {phase}"), t)).collect();
        }
    }
    Figure::new(panels, 3)
}

/// Write `mission.png` and `mission.svg` into `dir`.
pub fn write_mission_figure(flights: &[(&str, &Flight)], dir: &Path) -> Result<Vec<PathBuf>> {
    mission_figure(flights).write(&dir.join("mission"))
}
