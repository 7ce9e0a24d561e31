//! `tools bench`: the co-simulation measured against its limits and its peers, side by side in
//! one run, printed as ratios beside the targets of the performance issue.
//!
//! 1. The nominal mission through our master and the FMI C API against the same models
//!    linked in and driven by the same `master::run` and plan ([`crate::direct`]: only the
//!    FMI boundary differs) and against the typed monolithic loop ([`crate::typed`]: no value
//!    references, checked set/get or export layer), in time and instructions per base step
//!    ([`baselines`]). Also: only the acceptance columns recorded (what the studies keep), and
//!    the full CSV written.
//! 2. / 3. The same .ssp through the fmpy master (`python/airship_cosim`) and libcosimpy, each
//!    timed inside its own Python process around the stepping only (loading excluded, as for
//!    ours). fmpy flies a shorter span (`--fmpy-stop-time`), scaled to the mission; libcosim
//!    runs once on every core (its default worker pool) and once pinned to one core.
//! 4. Missions per second in rayon pools of 1 and 2 threads.
//! 5. moc cell updates per second through the FMI API and calling `MocPipe` directly.
//! 6. Peak resident memory (wait4's ru_maxrss, through GNU time) of one `tools run` and of the
//!    2000-case dispersion study (`tools study dispersion`, or, where that command is missing
//!    or fails, a loop of as many missions keeping only their streamed metrics).
//! 7. The native engine from Python (our master in-process, `airship_cosim._native`) against
//!    `tools run` and against the fmpy engine of section 2.
//! 8. The dispersion study on Dask (`python -m airship_cosim study`'s code) with 1 and 2 local
//!    worker processes, in cases per second, against rayon pools of 1 and 2 threads flying the
//!    same cases, measured just before it (the machine's speed drifts over a bench run).
//!
//! Timings are the fastest of `--repeats` runs (wall clock, with the thread's CPU time beside
//! it); the load average is printed with them, since other work on the cores slows every
//! number down, the scaling of section 4 most.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use anyhow::{bail, Context as _, Result};
use rayon::prelude::*;
use serde_json::Value;

use airship_cosim::fmi::{BaseType, Fmu, Logging};
use airship_cosim::master::{Options, Recorder, Simulation};
use airship_cosim::{dispersion, ACCEPTANCE_COLUMNS};
use crate::{mission, study};

mod baselines;
mod instructions;

use baselines::Path as FlightPath;

#[derive(clap::Args)]
pub struct BenchArgs {
    /// The system to fly (from `tools build`); its folder must also hold the frozen system
    /// for the dispersion study.
    #[arg(long, default_value = "out/ssp/cargo_airship_vpa.ssp")]
    ssp: PathBuf,
    /// The moc FMU.
    #[arg(long, default_value = "out/fmu/moc.fmu")]
    moc: PathBuf,
    /// Python with fmpy, libcosimpy and airship_cosim (scripts/setup-python.sh).
    #[arg(long, default_value = ".venv/bin/python")]
    python: PathBuf,
    /// Timed repetitions of each measurement; the fastest counts.
    #[arg(long, default_value_t = 3)]
    repeats: usize,
    /// Simulated seconds the fmpy master flies (scaled to the whole mission).
    #[arg(long, default_value_t = 120.0)]
    fmpy_stop_time: f64,
    /// Missions per pool size in the scaling measurement.
    #[arg(long, default_value_t = 8)]
    missions: usize,
    /// Cases of the dispersion study whose peak memory is measured (0: leave it out).
    #[arg(long, default_value_t = 2000)]
    study_runs: usize,
    /// Dispersion cases per LocalCluster size in the Dask measurement, flown also by rayon pools
    /// of 1 and 2 threads to compare with, each `--repeats` times (0: leave it out). (At 32
    /// the LocalCluster's start and first chunks dominated, 2 workers gave 1.43 x of 1; at 100
    /// and 200, 1.8-2.0 x.)
    #[arg(long, default_value_t = 100)]
    dask_cases: usize,
    /// Leave out the Python peers (fmpy, libcosimpy, the native engine, Dask).
    #[arg(long)]
    no_python: bool,
    /// Internal (the memory probe without the study): fly this many missions on 2 threads
    /// keeping only their streamed metrics, then exit.
    #[arg(long, hide = true)]
    memory_loop: Option<usize>,
    /// Simulated seconds each path flies under callgrind for its instructions per base step
    /// (default the whole mission; 0: leave them out).
    #[arg(long)]
    instructions_stop_time: Option<f64>,
    /// Internal (the instruction counts' probe): fly the system once along this path, print
    /// the base steps, then exit.
    #[arg(long, hide = true, value_enum)]
    fly: Option<FlightPath>,
    /// Internal: the stop time of `--fly`.
    #[arg(long, hide = true)]
    fly_stop_time: Option<f64>,
}

/// Keeps only the last recorded row: recording costs what it costs any in-memory consumer,
/// and the final state can be compared between runs.
#[derive(Default)]
struct LastRow {
    rows: u64,
    values: Vec<f64>,
}

impl Recorder for LastRow {
    fn header(&mut self, columns: &[String]) -> std::io::Result<()> {
        self.values = vec![0.0; columns.len()];
        Ok(())
    }

    fn row(&mut self, _time: f64, values: &[f64]) -> std::io::Result<()> {
        self.rows += 1;
        self.values.copy_from_slice(values);
        Ok(())
    }
}

/// Relative difference of two values (0 when bit-identical or both NaN).
fn relative_difference(x: f64, y: f64) -> f64 {
    if x == y || (x.is_nan() && y.is_nan()) {
        0.0
    } else {
        (x - y).abs() / x.abs().max(y.abs()).max(f64::MIN_POSITIVE)
    }
}

/// CPU time of the calling thread (its on-CPU time from the scheduler): with other work on
/// the cores this stays close to what the run itself costs, where wall time grows.
fn thread_cpu_s() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map_or(f64::NAN, |ns| ns * 1e-9)
}

/// Wall and CPU time of the fastest of `repeats` runs of `f`, with the last run's value.
struct Timed<T> {
    wall_s: f64,
    cpu_s: f64,
    value: T,
}

fn fastest<T>(repeats: usize, mut f: impl FnMut() -> Result<T>) -> Result<Timed<T>> {
    let (mut wall_s, mut cpu_s, mut value) = (f64::INFINITY, f64::INFINITY, None);
    for _ in 0..repeats.max(1) {
        let (start, cpu) = (Instant::now(), thread_cpu_s());
        let v = f()?;
        wall_s = wall_s.min(start.elapsed().as_secs_f64());
        cpu_s = cpu_s.min(thread_cpu_s() - cpu);
        value = Some(v);
    }
    Ok(Timed { wall_s, cpu_s, value: value.expect("at least one run") })
}

/// One line of the summary.
struct Verdict {
    what: String,
    measured: String,
    target: &'static str,
    met: Option<bool>,
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "?".to_owned())
}

/// Runs a Python script in `python` and parses the JSON object it prints last.
fn python_json(python: &Path, script: &str, args: &[String]) -> Result<Value> {
    let mut all = vec!["-c".to_owned(), script.to_owned()];
    all.extend(args.iter().cloned());
    command_json(python, &all)
}

/// Runs `program` and parses the JSON object it prints last.
fn command_json(program: &Path, args: &[String]) -> Result<Value> {
    let output = Command::new(program)
        .args(args)
        .output()
        .with_context(|| format!("cannot run {}", program.display()))?;
    if !output.status.success() {
        bail!("{} failed: {}", program.display(), String::from_utf8_lossy(&output.stderr).trim());
    }
    let stdout = String::from_utf8_lossy(&output.stdout);
    let last = stdout.lines().last().unwrap_or_default();
    serde_json::from_str(last).with_context(|| format!("unexpected output of the Python script: {stdout}"))
}

fn number(value: &Value, key: &str) -> Result<f64> {
    value[key].as_f64().with_context(|| format!("no number '{key}' in {value}"))
}

/// The fmpy master: a one-step run (the setup: unpacking, loading, instantiation) and a
/// `stop`-second run, each timed around `simulate_ssp`, so the stepping rate excludes setup.
const FMPY_SCRIPT: &str = r#"
import json, sys, time
from airship_cosim import simulate_ssp
ssp, stop, repeats = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
def timed(t):
    best = None
    for _ in range(repeats):
        start = time.perf_counter()
        rows = simulate_ssp(ssp, stop_time=t, record_interval=0.1, engine="fmpy")
        elapsed = time.perf_counter() - start
        best = elapsed if best is None else min(best, elapsed)
    return best, rows
setup, _ = timed(0.01)
run, rows = timed(stop)
print(json.dumps({"setup": setup, "run": run, "altitude": float(rows["airship.altitude"][-1])}))
"#;

/// The native engine (our master in the Python process, `airship_cosim._native`): the whole
/// `simulate_ssp` call (opening the system, the run, the NumPy array) and a run on a system
/// already open, every output recorded every 0.1 s.
const NATIVE_SCRIPT: &str = r#"
import json, sys, time
from airship_cosim import System, simulate_ssp
ssp, repeats = sys.argv[1], int(sys.argv[2])
def fastest(f):
    best = None
    for _ in range(repeats):
        start = time.perf_counter()
        rows = f()
        elapsed = time.perf_counter() - start
        best = elapsed if best is None else min(best, elapsed)
    return best, rows
whole, rows = fastest(lambda: simulate_ssp(ssp))
with System(ssp) as system:
    run, _ = fastest(lambda: system.simulate())
print(json.dumps({"whole": whole, "run": run, "altitude": float(rows["airship.altitude"][-1])}))
"#;

/// The dispersion study on Dask (`airship_cosim.study`) on a LocalCluster of `workers` worker
/// processes: cases per second once every worker has flown a warm-up case.
const DASK_SCRIPT: &str = r#"
import json, os, sys, tempfile
from distributed import Client, LocalCluster
from airship_cosim import study
ssp, cases, workers = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
with tempfile.TemporaryDirectory(prefix="airship-cosim-bench-") as scratch:
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        study.dispersion(ssp, workers, os.path.join(scratch, "warm.parquet"), first=cases, chunk=1, client=client,
                         progress=False)
        done = study.dispersion(ssp, cases, os.path.join(scratch, "cases.parquet"), chunk=max(1, cases // (2 * workers)),
                                client=client, progress=False)
print(json.dumps({"rate": done.cases_per_s}))
"#;

/// libcosimpy on the same .ssp: loading timed apart from stepping; once without observers
/// (only the connections are read) and once with the last-value observer (every variable of
/// every slave read after each step, which is about what recording every output costs us).
const LIBCOSIM_SCRIPT: &str = r#"
import json, sys, time
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
log_output_level(CosimLogLevel.ERROR)
ssp, steps, repeats = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
def timed(observed):
    best = None
    for _ in range(repeats):
        start = time.perf_counter()
        execution = CosimExecution.from_ssp_file(ssp_path=ssp)
        observer = CosimObserver.create_last_value()
        if observed:
            execution.add_observer(observer=observer)
        loaded = time.perf_counter()
        cpu = time.process_time()
        assert execution.step(steps), "libcosim stopped"
        run, cpu = time.perf_counter() - loaded, time.process_time() - cpu
        best = (run, cpu, loaded - start) if best is None or run < best[0] else best
    altitude = None
    if observed:
        index = {i.name.decode(): i.index for i in execution.slave_infos()}["airship"]
        ref = {v.name.decode(): v.reference for v in execution.slave_variables(index)}["altitude"]
        altitude = observer.last_real_values(index, [ref])[0]
    return best, altitude
(bare, bare_cpu, load), _ = timed(False)
(observed, observed_cpu, _), altitude = timed(True)
print(json.dumps({"load": load, "bare": bare, "bare_cpu": bare_cpu, "observed": observed,
                  "observed_cpu": observed_cpu, "altitude": altitude}))
"#;

/// Peak resident set (MiB) and wall time (s) of a command, from GNU time (wait4's ru_maxrss).
fn peak_memory(program: &Path, args: &[String]) -> Result<(f64, f64)> {
    let output = Command::new("/usr/bin/time")
        .args(["-f", "peak_kib=%M wall_s=%e"])
        .arg(program)
        .args(args)
        .output()
        .context("cannot run /usr/bin/time (GNU time)")?;
    let stderr = String::from_utf8_lossy(&output.stderr);
    if !output.status.success() {
        bail!("{} {} failed: {}", program.display(), args.join(" "), stderr.trim());
    }
    let line = stderr.lines().rev().find(|l| l.starts_with("peak_kib=")).context("no GNU time report")?;
    let field = |key: &str| {
        line.split_whitespace()
            .find_map(|f| f.strip_prefix(key))
            .and_then(|v| v.parse::<f64>().ok())
            .with_context(|| format!("no {key} in '{line}'"))
    };
    Ok((field("peak_kib=")? / 1024.0, field("wall_s=")?))
}

/// The instruction counts' probe: flies `ssp` once along `path` (to `stop_time`, default the
/// system's) and prints the base steps it took.
fn fly_once(ssp: &Path, path: FlightPath, stop_time: Option<f64>) -> Result<()> {
    let simulation = Simulation::open(ssp, &[])?;
    let options = Options { stop_time, ..Options::default() };
    path.fly(&simulation, &options)?;
    println!("{}", simulation.plan(&options)?.steps);
    Ok(())
}

/// The memory probe without the study: `runs` missions on 2 threads, each judged on its
/// streamed columns and dropped; only the pass count survives.
fn memory_loop(ssp: &Path, runs: usize) -> Result<()> {
    let simulation = Simulation::open(ssp, &[])?;
    let options = Options::default();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build()?;
    let passed = pool.install(|| {
        (0..runs)
            .into_par_iter()
            .map(|_| mission::fly(&simulation, &options, &[], None).map(|f| usize::from(f.acceptance.pass)))
            .try_reduce(|| 0, |a, b| Ok(a + b))
    })?;
    println!("{passed} of {runs} missions pass");
    Ok(())
}

/// Cell updates per second of the moc FMU through the FMI API (doStep and one getReal per
/// communication step) and of `MocPipe::advance_to` called directly, for `cells` cells
/// stepped by `step_s` up to `stop_s`.
fn moc_rates(moc: &Path, cells: usize, step_s: f64, stop_s: f64, repeats: usize) -> Result<(f64, f64)> {
    let fmu = Fmu::open(moc)?;
    let md = fmu.model_description();
    let cells_vr = md.value_reference("cells", BaseType::Integer)?;
    let head_vr = md.value_reference("valve_head", BaseType::Real)?;
    let grid_vr = md.value_reference("grid_time", BaseType::Real)?;
    let steps = (stop_s / step_s).round() as u64;
    let params = fmu_moc::MocParams { cells, ..fmu_moc::MocParams::default() };
    let dt_s = params.pipe_length_m / cells as f64 / params.wave_speed_m_s;

    let through_fmi = fastest(repeats, || {
        let mut slave = fmu.instantiate("moc", Logging { logging_on: false, echo: false })?;
        slave.setup_experiment(None, 0.0, Some(stop_s))?;
        slave.set_integer(&[cells_vr], &[cells as i32])?;
        slave.enter_initialization_mode()?;
        slave.exit_initialization_mode()?;
        let mut head = [0.0];
        for k in 0..steps {
            slave.do_step(k as f64 * step_s, step_s)?;
            slave.get_real(&[head_vr], &mut head)?;
        }
        let mut grid = [0.0];
        slave.get_real(&[grid_vr], &mut grid)?;
        Ok((grid[0] / dt_s).round() * cells as f64)
    })?;
    let called = fastest(repeats, || {
        let mut pipe = fmu_moc::MocPipe::new(params.clone()).map_err(|e| anyhow::anyhow!("{e}"))?;
        let (mut taken, mut head) = (0, 0.0);
        for k in 0..steps {
            taken += pipe.advance_to((k + 1) as f64 * step_s, fmu_moc::ValveFlow::Profile)?;
            head += pipe.valve_head_m();
        }
        std::hint::black_box(head);
        Ok(taken as f64 * cells as f64)
    })?;
    Ok((through_fmi.value / through_fmi.wall_s, called.value / called.wall_s))
}

pub fn run(args: &BenchArgs) -> Result<()> {
    if let Some(runs) = args.memory_loop {
        return memory_loop(&args.ssp, runs);
    }
    if let Some(path) = args.fly {
        return fly_once(&args.ssp, path, args.fly_stop_time);
    }
    let repeats = args.repeats;
    let mut verdicts = Vec::new();
    println!("load average at start: {}", load_average());

    // 1. FMI against the monolithic baselines.
    let start = Instant::now();
    let simulation = Simulation::open(&args.ssp, &[])?;
    let open_s = start.elapsed().as_secs_f64();
    let options = Options::default();
    let plan = simulation.plan(&options)?;
    let mission_s = plan.stop_time - plan.start_time;
    println!(
        "\n1. nominal mission {} ({mission_s} s, {} base steps, {} columns every {} s); opening it took {open_s:.3} s",
        args.ssp.display(),
        plan.steps,
        plan.columns.len(),
        options.record_interval,
    );
    let fmi = baselines::compare(args, &simulation, &plan, &mut verdicts)?;

    // 2. and 3. the Python masters.
    let mut fmpy_per_mission = None;
    if args.no_python {
        println!("\n2./3. Python peers left out (--no-python)");
    } else {
        let fmpy_stop = args.fmpy_stop_time.min(mission_s);
        let short = Options { stop_time: Some(plan.start_time + fmpy_stop), ..Options::default() };
        let ours_short = fastest(repeats, || FlightPath::Fmi.fly(&simulation, &short))?;
        let fmpy = python_json(
            &args.python,
            FMPY_SCRIPT,
            &[args.ssp.display().to_string(), fmpy_stop.to_string(), repeats.to_string()],
        )?;
        let (setup, run) = (number(&fmpy, "setup")?, number(&fmpy, "run")?);
        let fmpy_mission = (run - setup) / (fmpy_stop - 0.01) * mission_s;
        fmpy_per_mission = Some(fmpy_mission);
        let ratio = fmpy_mission / fmi.wall_s;
        println!(
            "\n2. fmpy master: {run:.2} s for {fmpy_stop} s (setup {setup:.3} s excluded) -> {fmpy_mission:.1} s per {mission_s} s mission"
        );
        println!(
            "   ours over the same {fmpy_stop} s: {:.3} s -> fmpy / ours = {:.0}; per mission {ratio:.0}",
            ours_short.wall_s,
            (run - setup) / ours_short.wall_s
        );
        verdicts.push(Verdict {
            what: format!("fmpy master / ours (fmpy flown {fmpy_stop} s, scaled)"),
            measured: format!("{ratio:.0} ({fmpy_mission:.1} s vs {:.3} s per mission)", fmi.wall_s),
            target: ">= 50",
            met: Some(ratio >= 50.0),
        });

        // libcosim steps its slaves from a worker-thread pool; across this machine's cores its
        // per-step synchronisation costs more than the models, so it is also timed on one core
        // (taskset), as our master runs.
        let cosim_args = [args.ssp.display().to_string(), plan.steps.to_string(), repeats.to_string()];
        let mut pinned_args = vec!["-c".to_owned(), "0".to_owned(), args.python.display().to_string()];
        pinned_args.extend(["-c".to_owned(), LIBCOSIM_SCRIPT.to_owned()]);
        pinned_args.extend(cosim_args.iter().cloned());
        println!("\n3. libcosimpy 0.0.6 (loading excluded; without observers / with the last-value observer):");
        let mut fastest_libcosim = f64::INFINITY;
        for (how, cosim) in [
            ("on every core", python_json(&args.python, LIBCOSIM_SCRIPT, &cosim_args)?),
            ("on one core (taskset -c 0)", command_json(Path::new("taskset"), &pinned_args)?),
        ] {
            let (bare, observed) = (number(&cosim, "bare")?, number(&cosim, "observed")?);
            println!(
                "   {how}: {bare:.3} s / {observed:.3} s (CPU {:.3} s / {:.3} s) -> libcosim / ours = {:.2} / {:.2}",
                number(&cosim, "bare_cpu")?,
                number(&cosim, "observed_cpu")?,
                bare / fmi.wall_s,
                observed / fmi.wall_s
            );
            let altitude = plan.column_names.iter().position(|c| c == "airship.altitude");
            if let (Some(theirs), Some(k)) = (cosim["altitude"].as_f64(), altitude) {
                println!("      final altitude: libcosim {theirs} m, ours {} m", fmi.value.values[k]);
            }
            verdicts.push(Verdict {
                what: format!("libcosim {how} / ours"),
                measured: format!(
                    "{:.2} without observers, {:.2} with the last-value observer",
                    bare / fmi.wall_s,
                    observed / fmi.wall_s
                ),
                target: "> 1",
                met: Some(bare > fmi.wall_s),
            });
            fastest_libcosim = fastest_libcosim.min(bare);
        }
        println!("   fastest libcosim / ours = {:.2}", fastest_libcosim / fmi.wall_s);
    }

    // 4. Missions per second on 1 and 2 threads (the fastest of the repeats, alternating),
    // with the CPU time the missions got: on a machine busy with other work the pool of 2
    // gets less than two cores.
    println!("\n4. {} missions per pool (load average {}):", args.missions, load_average());
    let pools = [1, 2].map(|threads| rayon::ThreadPoolBuilder::new().num_threads(threads).build());
    let mut best = [(0.0f64, 0.0f64, 0.0f64); 2];
    for _ in 0..repeats.max(1) {
        for (pool, best) in pools.iter().zip(best.iter_mut()) {
            let pool = pool.as_ref().map_err(|e| anyhow::anyhow!("{e}"))?;
            let timed = fastest(1, || {
                pool.install(|| {
                    (0..args.missions)
                        .into_par_iter()
                        .map(|_| {
                            let cpu = thread_cpu_s();
                            FlightPath::Fmi.fly(&simulation, &options).map(|_| thread_cpu_s() - cpu)
                        })
                        .try_reduce(|| 0.0, |a, b| Ok(a + b))
                })
            })?;
            let rate = args.missions as f64 / timed.wall_s;
            if rate > best.0 {
                *best = (rate, timed.value / args.missions as f64, timed.value / timed.wall_s);
            }
        }
    }
    for (threads, (rate, cpu, cores)) in [1, 2].iter().zip(best) {
        println!("   {threads} thread(s): {rate:.2} missions/s, {cpu:.3} s CPU per mission, {cores:.2} cores busy");
    }
    let scaling = best[1].0 / best[0].0;
    println!("   2 threads / 1 thread = {scaling:.2} in missions per second");
    verdicts.push(Verdict {
        what: "missions/s, 2 threads / 1 thread".into(),
        measured: format!(
            "{scaling:.2} ({:.2} vs {:.2} missions/s; the pool of 2 had {:.2} cores)",
            best[1].0, best[0].0, best[1].2
        ),
        target: ">= 1.8",
        met: Some(scaling >= 1.8),
    });

    // 5. moc cell updates.
    // The 10000-cell pipe steps at 0.1 ms: a 1 ms step would be 2.4e6 cell updates, above
    // the FMU's bound of 1e6 per DoStep (fmu-moc README).
    println!("\n5. moc cell updates per second (FMI: doStep + getReal per 1 ms step, 0.1 ms at 10000 cells; direct: MocPipe::advance_to)");
    for (cells, step_s, stop_s) in [(100, 1e-3, 100.0), (10_000, 1e-4, 0.1)] {
        let (fmi_rate, direct_rate) = moc_rates(&args.moc, cells, step_s, stop_s, repeats)?;
        println!(
            "   {cells:>6} cells: FMI {fmi_rate:.3e}/s, direct {direct_rate:.3e}/s, direct / FMI = {:.3}",
            direct_rate / fmi_rate
        );
        verdicts.push(Verdict {
            what: format!("moc, {cells} cells: cell updates/s, FMI (direct)"),
            measured: format!("{fmi_rate:.3e} ({direct_rate:.3e}, x{:.3})", direct_rate / fmi_rate),
            target: "-",
            met: None,
        });
    }

    // 6. Peak memory.
    let exe = std::env::current_exe()?;
    let scratch = tempfile::tempdir()?;
    let ssp = args.ssp.display().to_string();
    let path = |name: &str| scratch.path().join(name).display().to_string();
    let (mission_mib, _) = peak_memory(&exe, &["run".into(), ssp.clone(), "--out".into(), path("run.csv")])?;
    println!("\n6. peak memory of one `tools run` (CSV streamed): {mission_mib:.1} MiB");
    verdicts.push(Verdict {
        what: "peak memory, one mission".into(),
        measured: format!("{mission_mib:.1} MiB"),
        target: "-",
        met: None,
    });
    if args.study_runs > 0 {
        verdicts.push(study_memory(&exe, args, &path("study"))?);
    }

    if !args.no_python {
        verdicts.extend(python_engines(&exe, args, &path("tools_run.csv"), fmpy_per_mission)?);
    }

    println!("\n| measurement | measured | target | met |\n|---|---|---|---|");
    for v in &verdicts {
        let met = match v.met {
            Some(true) => "yes",
            Some(false) => "**no**",
            None => "-",
        };
        println!("| {} | {} | {} | {met} |", v.what, v.measured, v.target);
    }
    println!("\nload average at the end: {}", load_average());
    Ok(())
}

/// Cases per second of the as-drawn dispersion cases `0..cases` of the default seed on a rayon
/// pool of `threads`: the Dask study's cases, recorded (acceptance columns and the static
/// heaviness at the study's interval) and judged as it does, through the library.
fn dispersion_cases_per_s(ssp: &Path, cases: usize, threads: usize) -> Result<f64> {
    let simulation = Simulation::open(ssp, &[])?;
    let nominal = dispersion::nominal(&simulation)?;
    let mut outputs: Vec<String> = ACCEPTANCE_COLUMNS.iter().map(|c| c.to_string()).collect();
    outputs.push(study::HEAVINESS.to_owned());
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build()?;
    let start = Instant::now();
    pool.install(|| {
        (0..cases as u64).into_par_iter().try_for_each(|k| {
            let options = Options {
                stop_time: None,
                record_interval: study::RECORD_INTERVAL_S,
                outputs: Some(outputs.clone()),
                parameters: dispersion::parameters(k, dispersion::DEFAULT_SEED, &nominal),
            };
            airship_cosim::fly(&simulation, &options, &[study::HEAVINESS], None).map(drop)
        })
    })?;
    Ok(cases as f64 / start.elapsed().as_secs_f64())
}

/// 7. The native engine from Python against `tools run` (the whole process, CSV written) and
/// the fmpy engine; 8. the dispersion study on Dask with 1 and 2 local workers against rayon
/// pools of 1 and 2 threads on the same cases.
fn python_engines(exe: &Path, args: &BenchArgs, csv: &str, fmpy_per_mission: Option<f64>) -> Result<Vec<Verdict>> {
    let mut verdicts = Vec::new();
    let repeats = args.repeats.max(1);
    let tools_run = fastest(repeats, || {
        let status = Command::new(exe).args(["run".as_ref(), args.ssp.as_os_str(), "--out".as_ref(), csv.as_ref()]).output()?;
        if !status.status.success() {
            bail!("tools run failed: {}", String::from_utf8_lossy(&status.stderr).trim());
        }
        Ok(())
    })?;
    let native = python_json(&args.python, NATIVE_SCRIPT, &[args.ssp.display().to_string(), repeats.to_string()])?;
    let (whole, run) = (number(&native, "whole")?, number(&native, "run")?);
    let ratio = whole / tools_run.wall_s;
    println!(
        "\n7. native engine (Python, our master in-process): simulate_ssp {whole:.3} s (open, run, array), {run:.3} s on an open System; \
         `tools run` (process, CSV written) {:.3} s -> native / tools run = {ratio:.2}",
        tools_run.wall_s
    );
    verdicts.push(Verdict {
        what: "Python native engine / `tools run`, nominal mission".into(),
        measured: format!("{ratio:.2} ({whole:.3} s vs {:.3} s; {run:.3} s on an open System)", tools_run.wall_s),
        target: "<= 1.15",
        met: Some(ratio <= 1.15),
    });
    if let Some(fmpy) = fmpy_per_mission {
        // both without their setup (unpacking, loading): the fmpy time of section 2 excludes it
        let speedup = fmpy / run;
        println!(
            "   fmpy engine / native engine = {speedup:.0} ({fmpy:.1} s vs {run:.3} s per mission, setup excluded; {:.0} with the native setup)",
            fmpy / whole
        );
        verdicts.push(Verdict {
            what: "fmpy engine / native engine, per mission (setup excluded)".into(),
            measured: format!("{speedup:.0} ({fmpy:.1} s vs {run:.3} s)"),
            target: ">= 25",
            met: Some(speedup >= 25.0),
        });
    }
    if args.dask_cases > 0 {
        // Each Dask rate beside rayon's on the same cases, alternating, the fastest of the
        // repeats: the machine's speed drifts by 10-25 % over minutes, more than the overheads
        // measured here.
        let cases = args.dask_cases;
        let dask = |workers: usize| -> Result<f64> {
            let rate = python_json(&args.python, DASK_SCRIPT, &[args.ssp.display().to_string(), cases.to_string(), workers.to_string()])?;
            number(&rate, "rate")
        };
        let [mut rayon_1, mut one, mut rayon_2, mut two] = [0.0f64; 4];
        for _ in 0..repeats {
            rayon_1 = rayon_1.max(dispersion_cases_per_s(&args.ssp, cases, 1)?);
            one = one.max(dask(1)?);
            rayon_2 = rayon_2.max(dispersion_cases_per_s(&args.ssp, cases, 2)?);
            two = two.max(dask(2)?);
        }
        println!(
            "\n8. dispersion, {cases} cases, fastest of {repeats} alternating runs (load average {}): Dask 1 worker {one:.2} cases/s, \
             2 workers {two:.2} cases/s (2 / 1 = {:.2}); rayon on the same cases 1 thread {rayon_1:.2}, 2 threads {rayon_2:.2} \
             cases/s (Dask 1 / rayon 1 = {:.2}, Dask 2 / rayon 2 = {:.2})",
            load_average(),
            two / one,
            one / rayon_1,
            two / rayon_2
        );
        verdicts.push(Verdict {
            what: "Dask, 2 workers / 1 worker, cases/s".into(),
            measured: format!("{:.2} ({two:.2} vs {one:.2} cases/s)", two / one),
            target: ">= 1.8",
            met: Some(two / one >= 1.8),
        });
        verdicts.push(Verdict {
            what: "Dask 2 workers / rayon 2 threads".into(),
            measured: format!("{:.2} ({two:.2} vs {rayon_2:.2} cases/s)", two / rayon_2),
            target: ">= 0.9",
            met: Some(two / rayon_2 >= 0.9),
        });
    }
    Ok(verdicts)
}

/// Peak memory of the dispersion study (`tools study dispersion` with `--study-runs` cases),
/// or of the memory loop where that command does not run.
fn study_memory(exe: &Path, args: &BenchArgs, out: &str) -> Result<Verdict> {
    let ssp = args.ssp.display().to_string();
    let ssp_dir = args.ssp.parent().map_or_else(|| ".".to_owned(), |d| d.display().to_string());
    let study = [
        "study", "dispersion", "--ssp-dir", &ssp_dir, "--out", out, "--jobs", "2", "--dispersion-runs",
        &args.study_runs.to_string(),
    ]
    .map(String::from);
    let (study_what, (study_mib, study_wall)) = match peak_memory(exe, &study) {
        Ok(measured) => (format!("`tools study dispersion` ({} cases as drawn and trimmed, 2 x {} + 1 runs, 2 threads)", args.study_runs, args.study_runs), measured),
        Err(error) => {
            println!("   `tools study dispersion` did not run ({error}); measuring a loop of missions instead");
            let probe = ["bench".into(), "--ssp".into(), ssp, "--memory-loop".into(), args.study_runs.to_string()];
            (format!("{} missions on 2 threads, metrics streamed", args.study_runs), peak_memory(exe, &probe)?)
        }
    };
    println!("   {study_what}: {study_mib:.1} MiB in {study_wall:.0} s");
    Ok(Verdict {
        what: format!("peak memory, {study_what}"),
        measured: format!("{study_mib:.1} MiB"),
        target: "< 500 MiB",
        met: Some(study_mib < 500.0),
    })
}
