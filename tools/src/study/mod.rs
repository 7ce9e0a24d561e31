//! `tools study <name>`: the paper's section 4 studies (SPEC section 10) as parameter sets
//! on the packaged systems, flown in parallel, each writing CSV, JSON and figures into
//! `<out>/<name>/` and refreshing `<out>/report.md`. Definitions: docs/studies.md.

mod cases;
mod design;
mod dispersion;
mod gamma;
mod hydraulics;
mod inertia;
mod mass_properties;
mod moc;
mod noise;
mod nominal;
mod report;
mod spectrum;
mod tracking;
mod trim;

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context as _, Result};
use clap::ValueEnum;

use crate::bundle::Sensors;
pub(crate) use cases::RECORD_INTERVAL_S;
use cases::Systems;
pub(crate) use dispersion::HEAVINESS;
use report::{FigureRef, Summary};

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum StudyName {
    /// Nominal mission with both controllers (Table 6).
    Nominal,
    /// Transient line inertance versus quasi-static under an aggressive manoeuvre (Figure 13).
    Hydraulics,
    /// Pitch-inertia sweep 0.70..1.30, both controllers (Figure 14).
    Inertia,
    /// Actuator time-constant factor gamma 1.0..3.0 (Figure 15).
    Gamma,
    /// Seeded +-5 % dispersion, N = 20 and N = 2000 with confidence intervals (Figure 16).
    Dispersion,
    /// Tank volumes, CG path and inertia changes of the nominal run (Figures 7-9).
    MassProperties,
    /// MOC refinement and the L_eff fit (Figures 11-12).
    Moc,
    /// Pi_HPC design screening over maximum ballast flow and cargo mass (Figure 17).
    Design,
    /// Sensor-noise Monte Carlo on measurements, both controllers (issue 12; needs the sensors FMU).
    Noise,
    /// Every study, in this order.
    All,
}

impl StudyName {
    const EVERY: [StudyName; 9] = [
        StudyName::Nominal,
        StudyName::Hydraulics,
        StudyName::Inertia,
        StudyName::Gamma,
        StudyName::Dispersion,
        StudyName::MassProperties,
        StudyName::Moc,
        StudyName::Design,
        StudyName::Noise,
    ];

    fn folder(self) -> &'static str {
        match self {
            StudyName::Nominal => "nominal",
            StudyName::Hydraulics => "hydraulics",
            StudyName::Inertia => "inertia",
            StudyName::Gamma => "gamma",
            StudyName::Dispersion => "dispersion",
            StudyName::MassProperties => "mass-properties",
            StudyName::Moc => "moc",
            StudyName::Design => "design",
            StudyName::Noise => "noise",
            StudyName::All => "all",
        }
    }
}

#[derive(clap::Args)]
pub struct StudyArgs {
    /// The study to run, or `all`.
    #[arg(value_enum)]
    pub name: StudyName,
    /// Folder with cargo_airship_vpa.ssp and cargo_airship_frozen.ssp (from `tools build`).
    #[arg(long, default_value = "out/ssp")]
    pub ssp_dir: PathBuf,
    /// The sensors the systems fly with: the sensors FMU's noise, bias and lag (`measured`),
    /// or the truth (`ideal`, the `_ideal.ssp` systems: ideal information, as in the paper).
    #[arg(long, value_enum, default_value = "measured")]
    pub sensors: Sensors,
    /// The moc FMU, for the `moc` study.
    #[arg(long, default_value = "out/fmu/moc.fmu")]
    pub moc_fmu: PathBuf,
    /// Output root: each study writes into <out>/<name>/, the report is <out>/report.md.
    #[arg(long, default_value = "out/study")]
    pub out: PathBuf,
    /// Parallel runs (threads); default: one per core.
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Size of the large dispersion ensemble.
    #[arg(long, default_value_t = 2000)]
    pub dispersion_runs: usize,
    /// Seed of the random draws: dispersion case k uses stream k of ChaCha8 with this seed,
    /// noise case k sets sensors.seed = seed + k.
    #[arg(long, default_value_t = dispersion::DEFAULT_SEED)]
    pub seed: u64,
    /// Sensor-noise seeds per controller in the noise study.
    #[arg(long, default_value_t = noise::DEFAULT_RUNS)]
    pub noise_runs: usize,
}

/// What a study runs with.
pub struct Context<'a> {
    systems: Option<&'a Systems>,
    /// `<out>/<name>/`.
    pub dir: PathBuf,
    pub moc_fmu: &'a Path,
    pub seed: u64,
    pub dispersion_runs: usize,
    pub noise_runs: usize,
    pub threads: usize,
}

impl Context<'_> {
    pub fn systems(&self) -> &Systems {
        self.systems.expect("the packaged systems are opened for every study but moc")
    }

    /// Writes `sheet` as `<dir>/<file>.png|svg`; the reference names the PNG relative to
    /// the report (one folder up).
    pub fn figure(&self, sheet: &crate::plot::Sheet, file: &str, caption: impl Into<String>) -> Result<FigureRef> {
        sheet.write(&self.dir.join(file))?;
        Ok(self.existing_figure(file, caption))
    }

    /// A figure another module wrote into `<dir>/<file>.png`.
    pub fn existing_figure(&self, file: &str, caption: impl Into<String>) -> FigureRef {
        let folder = self.dir.file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default();
        FigureRef { png: format!("{folder}/{file}.png"), caption: caption.into() }
    }

    /// Writes `value` as pretty JSON to `<dir>/<file>`.
    pub fn json(&self, file: &str, value: &impl serde::Serialize) -> Result<()> {
        let path = self.dir.join(file);
        std::fs::write(&path, serde_json::to_string_pretty(value)? + "\n").with_context(|| format!("writing {}", path.display()))
    }
}

fn run_one(name: StudyName, context: &Context) -> Result<Summary> {
    match name {
        StudyName::Nominal => nominal::run(context),
        StudyName::Hydraulics => hydraulics::run(context),
        StudyName::Inertia => inertia::run(context),
        StudyName::Gamma => gamma::run(context),
        StudyName::Dispersion => dispersion::run(context),
        StudyName::MassProperties => mass_properties::run(context),
        StudyName::Moc => moc::run(context),
        StudyName::Design => design::run(context),
        StudyName::Noise => noise::run(context),
        StudyName::All => unreachable!("expanded by the caller"),
    }
}

pub fn run(args: &StudyArgs) -> Result<()> {
    let names: Vec<StudyName> = if args.name == StudyName::All { StudyName::EVERY.to_vec() } else { vec![args.name] };
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(jobs) = args.jobs {
        pool = pool.num_threads(jobs);
    }
    let pool = pool.build().context("building the thread pool")?;
    let systems = if names.iter().any(|n| *n != StudyName::Moc) { Some(Systems::open(&args.ssp_dir, args.sensors)?) } else { None };
    // fail before hours of other studies, not after them
    if let (Some(systems), true) = (&systems, names.contains(&StudyName::Noise)) {
        noise::require_sensors(systems)?;
    }
    let started = Instant::now();
    for name in names {
        let dir = args.out.join(name.folder());
        std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        let context = Context {
            systems: systems.as_ref(),
            dir: dir.clone(),
            moc_fmu: &args.moc_fmu,
            seed: args.seed,
            dispersion_runs: args.dispersion_runs,
            noise_runs: args.noise_runs,
            threads: pool.current_num_threads(),
        };
        let t0 = Instant::now();
        let mut summary = pool.install(|| run_one(name, &context)).with_context(|| format!("study {}", name.folder()))?;
        summary.wall_time_s = t0.elapsed().as_secs_f64();
        summary.save(&dir)?;
        println!("study {}: {} runs in {:.1} s -> {}", summary.study, summary.runs, summary.wall_time_s, dir.display());
        for c in &summary.claims {
            println!("  [{:?}] {}: ours {} (paper {})", c.verdict, c.claim, c.ours, c.paper);
        }
    }
    let order: Vec<&str> = StudyName::EVERY.iter().map(|n| n.folder()).collect();
    let report = report::write_report(&args.out, &order, args.sensors)?;
    println!("total {:.1} s; report {}", started.elapsed().as_secs_f64(), report.display());
    Ok(())
}
