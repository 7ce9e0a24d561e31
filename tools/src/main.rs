//! `tools`: builds and bundles the FMUs and the .ssp systems, runs them with our
//! co-simulation master, flies the nominal mission, and runs the L_eff fit.

mod aero;
mod bench;
mod bundle;
mod fit_leff;
mod direct;
mod fmus;
mod leff;
mod linearize;
mod mission;
mod plot;
mod study;
mod supervise;
mod typed;
#[cfg(test)]
mod importer_tests;
#[cfg(test)]
mod master_moc_tests;
#[cfg(test)]
mod nominal_sources;
#[cfg(test)]
mod test_fmus;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context as _, Result};
use clap::{Parser, Subcommand};

use airship_cosim::master::{self, Options, Simulation};
use airship_cosim::{interrupt, metrics};

#[derive(Parser)]
#[command(name = "tools", about = "Cargo-airship co-simulation: build FMUs and systems, run missions, fit L_eff")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(clap::Args)]
struct RunArgs {
    /// Override a parameter: component.variable=value (repeatable), after the .ssv bindings.
    #[arg(long = "param", value_name = "COMPONENT.VARIABLE=VALUE")]
    params: Vec<String>,
    /// End of the run [s]; default the system's DefaultExperiment stopTime.
    #[arg(long)]
    stop_time: Option<f64>,
    /// Seconds between recorded rows (a multiple of the base step).
    #[arg(long, default_value_t = 0.1)]
    record_interval: f64,
}

impl RunArgs {
    fn options(&self) -> Options {
        Options {
            stop_time: self.stop_time,
            record_interval: self.record_interval,
            outputs: None,
            parameters: self.params.clone(),
        }
    }
}

#[derive(Subcommand)]
enum Command {
    /// Compile the FMU crates (release), bundle each as <out>/<id>.fmu, refresh
    /// modelDescription/, and package the systems as <ssp-out>/cargo_airship_{vpa,frozen}.ssp.
    Build {
        /// Output folder for the .fmu files.
        #[arg(long, default_value = "out/fmu")]
        out: PathBuf,
        /// Output folder for the .ssp files.
        #[arg(long, default_value = "out/ssp")]
        ssp_out: PathBuf,
        /// Build only these FMUs (model identifiers); default all, and then the .ssp files too.
        #[arg(long = "only")]
        only: Vec<String>,
    },
    /// Run an .ssp (zip, folder or .ssd) with our master; rows go to a CSV file.
    Run {
        /// The system.
        ssp: PathBuf,
        /// Fly this controller FMU instead of the system's own (same interface, docs/controller-interface.md).
        #[arg(long)]
        controller: Option<PathBuf>,
        /// CSV file for the recorded rows (every output of every component); its folder is
        /// created if missing. A run that fails or is interrupted keeps the rows up to then.
        #[arg(long, default_value = "out/run.csv")]
        out: PathBuf,
        #[command(flatten)]
        run: RunArgs,
    },
    /// Fly the nominal mission with both controllers and print the acceptance table (paper Table 6).
    Mission {
        /// Folder with cargo_airship_vpa.ssp and cargo_airship_frozen.ssp (from `tools build`).
        #[arg(long, default_value = "out/ssp")]
        ssp_dir: PathBuf,
        /// Output folder for the CSV records, acceptance JSON and mission figures.
        #[arg(long, default_value = "out/mission")]
        out: PathBuf,
        #[command(flatten)]
        run: RunArgs,
    },
    /// Plot the airship's aerodynamic table (paper Figure 6); --regenerate rewrites the shipped table first.
    AeroTable {
        /// Coefficient table to plot (CSV: alpha_deg,c_fx,c_fz,c_my); default the shipped one.
        #[arg(long)]
        table: Option<PathBuf>,
        /// Output folder for the figure and the interpolated curves.
        #[arg(long, default_value = "out/aero")]
        out: PathBuf,
        /// Regenerate fmu-airship/resources/aero_coefficients.csv from the semi-empirical model.
        #[arg(long)]
        regenerate: bool,
    },
    /// Linearise the descent loop about the hover by finite differences through the airship FMU (paper eq. 18).
    Linearize {
        /// The airship FMU.
        #[arg(long, default_value = "out/fmu/airship.fmu")]
        fmu: PathBuf,
        /// Output folder for linearize.json.
        #[arg(long, default_value = "out/linearize")]
        out: PathBuf,
    },
    /// Fit the line inertance L_eff on the moc FMU (through the FMI C API) and run the CFL-one refinement.
    FitLeff {
        /// The moc FMU.
        #[arg(long, default_value = "out/fmu/moc.fmu")]
        fmu: PathBuf,
        /// Output folder for leff.json, the CSV tables and the figures.
        #[arg(long, default_value = "out/fit-leff")]
        out: PathBuf,
        /// The valve channel fitted against: the flow (differentiated) or the FMU's dQ/dt.
        #[arg(long, value_enum, default_value_t = fit_leff::ValveChannel::Flow)]
        valve_signal: fit_leff::ValveChannel,
    },
    /// Measure the co-simulation against the monolithic baseline, fmpy, libcosim, core scaling and memory.
    Bench(bench::BenchArgs),
    /// Run a study of the paper's section 4 (or all of them): CSV, JSON, figures and out/study/report.md.
    Study(study::StudyArgs),
}

fn run(ssp: &Path, controller: Option<PathBuf>, out: &Path, args: &RunArgs) -> Result<()> {
    let replacements: Vec<(String, PathBuf)> = controller.into_iter().map(|c| ("controller".to_owned(), c)).collect();
    let simulation = Simulation::open(ssp, &replacements)?;
    let stopped = |e: master::MasterError, until: &str| anyhow::Error::new(e).context(format!("the run stopped; the rows up to {until} are in {}", out.display()));
    let summary = match simulation.run_to_csv(&args.options(), out) {
        Err(e @ master::MasterError::Component { .. }) => return Err(stopped(e, "the failure")),
        Err(e @ master::MasterError::Interrupted { .. }) => return Err(stopped(e, "then")),
        result => result?,
    };
    println!("{} steps to t = {} s, {} rows in {}", summary.steps, summary.end_time, summary.rows, out.display());
    Ok(())
}

/// Flies the nominal mission with both controllers, on measurements (the default sensors)
/// and with ideal information (acceptance table beside the paper's rows, CSV, JSON, figures),
/// then the same systems to 2400 s for the equilibrium check. The exit status follows the
/// Table 5 acceptance; the equilibrium check is printed and recorded beside it.
fn mission(ssp_dir: &Path, out: &Path, args: &RunArgs) -> Result<bool> {
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let options = args.options();
    let equilibrium_options = Options { stop_time: Some(metrics::EQUILIBRIUM_STOP_TIME_S), ..args.options() };
    let mut flights = Vec::new();
    for (stem, controller) in bundle::SYSTEMS {
        for sensors in bundle::Sensors::ALL {
            // the case: `controller_vpa` on measurements, `controller_vpa_ideal` with ideal information
            let case = sensors.named(controller);
            let simulation = Simulation::open(&ssp_dir.join(format!("{}.ssp", sensors.named(stem))), &[])?;
            let fly = |options: &Options, csv: PathBuf| -> Result<airship_cosim::Flight> {
                let flight = mission::fly(&simulation, options, &mission::FIGURE_COLUMNS, Some(&csv))?;
                if let Some(failure) = &flight.failure {
                    eprintln!("{case}: {failure} (rows up to it in {})", csv.display());
                }
                Ok(flight)
            };
            let flight = fly(&options, out.join(format!("{case}.csv")))?;
            let equilibrium = fly(&equilibrium_options, out.join(format!("{case}_equilibrium.csv")))?.equilibrium();
            let label = format!("{controller} ({})", sensors.label());
            // the paper's row after each controller's last configuration
            let paper = (sensors == bundle::Sensors::ALL[bundle::Sensors::ALL.len() - 1])
                .then_some(if controller == "controller_vpa" { &mission::PAPER_VPA } else { &mission::PAPER_FROZEN });
            flights.push(MissionFlight { case, label, paper, flight, equilibrium });
        }
    }
    let rows: Vec<_> = flights.iter().map(|f| (f.label.as_str(), &f.flight.acceptance, f.paper)).collect();
    print!("{}", mission::acceptance_table(&rows));
    let equilibria: Vec<_> = flights.iter().map(|f| (f.label.as_str(), &f.equilibrium)).collect();
    print!("{}", mission::equilibrium_table(&equilibria));
    let json: serde_json::Map<String, serde_json::Value> = flights
        .iter()
        .map(|f| (f.case.clone(), serde_json::json!({ "mission": &f.flight.acceptance, "equilibrium": &f.equilibrium })))
        .collect();
    let json_path = out.join("acceptance.json");
    std::fs::write(&json_path, serde_json::to_string_pretty(&json)? + "\n")?;
    let labelled: Vec<(&str, &airship_cosim::Flight)> = flights.iter().map(|f| (f.label.as_str(), &f.flight)).collect();
    for path in mission::write_mission_figure(&labelled, out)? {
        println!("wrote {}", path.display());
    }
    println!("wrote {}", json_path.display());
    Ok(flights.iter().all(|f| f.flight.acceptance.pass))
}

/// One flight of `tools mission`: its file and JSON name, its table label, the paper's row
/// to print after it (if any), the mission and its 2400 s equilibrium check.
struct MissionFlight {
    case: String,
    label: String,
    paper: Option<&'static mission::PaperRow>,
    flight: airship_cosim::Flight,
    equilibrium: airship_cosim::Equilibrium,
}

/// `error: ...` with each cause that the message does not already contain (several errors
/// carry their source in their own text), and no backtrace: only a panic, a bug, shows one.
fn report(error: &anyhow::Error) {
    let mut shown = error.to_string();
    eprintln!("error: {shown}");
    for cause in error.chain().skip(1) {
        let text = cause.to_string();
        if !shown.contains(&text) {
            eprintln!("  caused by: {text}");
            shown.push_str(&text);
        }
    }
}

/// 128 + n for a run stopped by signal n (as a shell reports it), else 1.
fn exit_code(error: &anyhow::Error) -> ExitCode {
    let signal = error.chain().find_map(|cause| match cause.downcast_ref::<master::MasterError>() {
        Some(master::MasterError::Interrupted { signal, .. }) => Some(*signal),
        _ => None,
    });
    signal.map_or(ExitCode::FAILURE, |signal| ExitCode::from(128 + signal as u8))
}

fn main() -> ExitCode {
    // Usage errors and --help are answered here, before any child process.
    let cli = Cli::parse();
    let result = if supervise::is_child() {
        execute(cli.command).map(|()| ExitCode::SUCCESS)
    } else {
        supervise::run_in_child()
    };
    result.unwrap_or_else(|error| {
        report(&error);
        exit_code(&error)
    })
}

fn execute(command: Command) -> Result<()> {
    match command {
        Command::Build { out, ssp_out, only } => {
            bundle::build(&out, &only)?;
            if only.is_empty() {
                bundle::package_systems(&ssp_out, &out)?;
            }
        }
        Command::Run { ssp, controller, out, run: args } => {
            interrupt::install()?;
            run(&ssp, controller, &out, &args)?
        }
        Command::Mission { ssp_dir, out, run: args } => {
            interrupt::install()?;
            if !mission(&ssp_dir, &out, &args)? {
                anyhow::bail!("the nominal mission does not pass with every controller");
            }
        }
        Command::AeroTable { table, out, regenerate } => {
            if regenerate {
                println!("wrote {}", aero::regenerate()?.display());
            }
            for p in aero::figure(&table.unwrap_or_else(aero::shipped_table), &out)? {
                println!("wrote {}", p.display());
            }
        }
        Command::Linearize { fmu, out } => print!("{}", linearize::run(&fmu, &out)?),
        Command::FitLeff { fmu, out, valve_signal } => {
            let (runs, paths) = fit_leff::run_on(&fmu, &out, valve_signal)?;
            print!("{}", fit_leff::summary(&runs));
            for p in paths {
                println!("wrote {}", p.display());
            }
        }
        Command::Bench(args) => bench::run(&args)?,
        Command::Study(args) => study::run(&args)?,
    }
    Ok(())
}
