//! Section 1 of `tools bench`: the nominal mission through our master and the FMI C API
//! against its two baselines, every output recorded every 0.1 s into memory (no CSV), final
//! rows compared:
//! - `direct`: the same models linked in and driven by the same `master::run`, plan and
//!   export-layer instances ([`crate::direct`]): only the C boundary is left out;
//! - `typed`: the typed monolithic loop ([`crate::typed`]): the models as plain structs,
//!   connections as field copies, no value references or checked set/get.
//!
//! Wall and CPU time of each (interleaved, so that a change of load hits all alike) and,
//! where valgrind is installed, instructions per base step ([`super::instructions`]).

use anyhow::{bail, Result};

use airship_cosim::master::{self, Options, Plan, Simulation};

use super::{fastest, instructions, relative_difference, BenchArgs, LastRow, Timed, Verdict};
use crate::{direct, typed};

/// One way to fly a system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Path {
    Fmi,
    Direct,
    Typed,
}

impl Path {
    pub const ALL: [Path; 3] = [Path::Fmi, Path::Direct, Path::Typed];

    fn label(self) -> &'static str {
        match self {
            Path::Fmi => "through FMI",
            Path::Direct => "linked, master + export layer (direct)",
            Path::Typed => "typed monolithic loop",
        }
    }

    /// Flies `simulation` once, keeping the last row.
    pub fn fly(self, simulation: &Simulation, options: &Options) -> Result<LastRow> {
        let mut last = LastRow::default();
        match self {
            Path::Fmi => {
                simulation.run(options, &mut last)?;
            }
            Path::Direct => {
                let plan = simulation.plan(options)?;
                master::run(&plan, direct::slaves(simulation, &plan)?, &mut last)?;
            }
            Path::Typed => {
                typed::run(simulation, &simulation.plan(options)?, &mut last)?;
            }
        }
        Ok(last)
    }
}

/// The fastest of `repeats` interleaved runs of every path, in the order of [`Path::ALL`].
fn interleaved(simulation: &Simulation, options: &Options, repeats: usize) -> Result<Vec<Timed<LastRow>>> {
    let mut best: Vec<Option<Timed<LastRow>>> = Path::ALL.iter().map(|_| None).collect();
    for _ in 0..repeats.max(1) {
        for (path, best) in Path::ALL.iter().zip(&mut best) {
            let new = fastest(1, || path.fly(simulation, options))?;
            *best = Some(match best.take() {
                Some(b) if b.wall_s <= new.wall_s => Timed { cpu_s: b.cpu_s.min(new.cpu_s), ..b },
                Some(b) => Timed { cpu_s: b.cpu_s.min(new.cpu_s), ..new },
                None => new,
            });
        }
    }
    Ok(best.into_iter().map(|b| b.expect("one run")).collect())
}

/// The largest relative difference of two final rows, and its column; refused above 1e-9
/// (the FMUs were not built from these sources).
fn final_rows_agree(plan: &Plan, fmi: &LastRow, other: &LastRow, path: Path) -> Result<f64> {
    let (worst, difference) = plan
        .column_names
        .iter()
        .zip(fmi.values.iter().zip(&other.values))
        .map(|(name, (&x, &y))| (name.as_str(), relative_difference(x, y)))
        .fold(("-", 0.0), |a, b| if b.1 > a.1 { b } else { a });
    if fmi.rows != other.rows || difference > 1e-9 {
        bail!(
            "the FMUs and the {} disagree: the final rows differ by {difference:e} relative (most in {worst}); \
             rebuild the FMUs from these sources (`tools build`) and this binary",
            path.label()
        );
    }
    Ok(difference)
}

/// Section 1; returns the FMI path's timing for the sections after it.
pub fn compare(args: &BenchArgs, simulation: &Simulation, plan: &Plan, verdicts: &mut Vec<Verdict>) -> Result<Timed<LastRow>> {
    let (options, repeats) = (Options::default(), args.repeats);
    let mission_s = plan.stop_time - plan.start_time;
    let mut timed = interleaved(simulation, &options, repeats)?.into_iter();
    let (fmi, linked, typed) = (timed.next().expect("fmi"), timed.next().expect("direct"), timed.next().expect("typed"));
    let direct_difference = final_rows_agree(plan, &fmi.value, &linked.value, Path::Direct)?;
    let typed_difference = final_rows_agree(plan, &fmi.value, &typed.value, Path::Typed)?;

    let minimal = Options { outputs: Some(airship_cosim::ACCEPTANCE_COLUMNS.map(String::from).to_vec()), ..Options::default() };
    let fmi_minimal = fastest(repeats, || Path::Fmi.fly(simulation, &minimal))?;
    let csv = tempfile::NamedTempFile::new()?;
    let with_csv = fastest(repeats, || Ok(simulation.run_to_csv(&options, csv.path())?))?;
    let counted = match args.instructions_stop_time.unwrap_or(plan.stop_time) {
        stop if stop > 0.0 => instructions::per_base_step(&args.ssp, stop)?,
        _ => None,
    };
    let line = |what: &str, wall_s: f64, cpu_s: f64, instructions: Option<f64>| {
        let counted = instructions.map_or(String::new(), |n| format!(", {:.1}k instructions per base step", n / 1e3));
        println!("   {what:<40} {wall_s:7.3} s (CPU {cpu_s:.3} s) = {:6.0} x real time{counted}", mission_s / wall_s)
    };
    let count = |path: Path| counted.as_ref().map(|c| c[Path::ALL.iter().position(|&p| p == path).expect("a path")]);
    line(Path::Fmi.label(), fmi.wall_s, fmi.cpu_s, count(Path::Fmi));
    line(Path::Direct.label(), linked.wall_s, linked.cpu_s, count(Path::Direct));
    line(Path::Typed.label(), typed.wall_s, typed.cpu_s, count(Path::Typed));
    line("through FMI, acceptance columns only", fmi_minimal.wall_s, fmi_minimal.cpu_s, None);
    line("through FMI, CSV of every output", with_csv.wall_s, with_csv.cpu_s, None);
    let ratio = |a: &Timed<LastRow>, b: &Timed<LastRow>| (a.wall_s / b.wall_s, a.cpu_s / b.cpu_s);
    for (what, (wall, cpu), instructions) in [
        ("FMI / direct", ratio(&fmi, &linked), count(Path::Fmi).zip(count(Path::Direct))),
        ("FMI / typed", ratio(&fmi, &typed), count(Path::Fmi).zip(count(Path::Typed))),
        ("direct / typed", ratio(&linked, &typed), count(Path::Direct).zip(count(Path::Typed))),
    ] {
        let instructions = instructions.map_or(String::new(), |(a, b)| format!(", instructions {:.3}", a / b));
        println!("   {what:<15} = {wall:.3} wall (CPU {cpu:.3}){instructions}");
    }
    let identical = |difference: f64| {
        if difference == 0.0 {
            "bit-identical".to_owned()
        } else {
            format!("identical to {difference:e} relative")
        }
    };
    println!(
        "   final rows: direct {}, typed {} (to the FMI path's)",
        identical(direct_difference),
        identical(typed_difference)
    );

    let realtime = mission_s / fmi.wall_s;
    verdicts.push(Verdict {
        what: "mission through FMI, one core, every output recorded (no CSV)".into(),
        measured: format!("{:.3} s = {realtime:.0} x real time", fmi.wall_s),
        target: ">= 5000 x (<= 0.240 s)",
        met: Some(realtime >= 5000.0),
    });
    verdicts.push(Verdict {
        what: "mission through FMI, acceptance columns only".into(),
        measured: format!("{:.3} s = {:.0} x real time", fmi_minimal.wall_s, mission_s / fmi_minimal.wall_s),
        target: ">= 5000 x (<= 0.240 s)",
        met: Some(mission_s / fmi_minimal.wall_s >= 5000.0),
    });
    let overhead = fmi.wall_s / linked.wall_s;
    verdicts.push(Verdict {
        what: "FMI / monolithic (direct.rs: master and export layer linked)".into(),
        measured: format!("{overhead:.3} ({:.3} s vs {:.3} s)", fmi.wall_s, linked.wall_s),
        target: "<= 1.15",
        met: Some(overhead <= 1.15),
    });
    let limit = fmi.wall_s / typed.wall_s;
    let instructions = count(Path::Fmi)
        .zip(count(Path::Typed))
        .map_or(String::new(), |(a, b)| format!("; {:.1}k vs {:.1}k instructions per base step", a / 1e3, b / 1e3));
    verdicts.push(Verdict {
        what: "FMI / typed monolithic loop".into(),
        measured: format!("{limit:.3} ({:.3} s vs {:.3} s{instructions})", fmi.wall_s, typed.wall_s),
        target: "<= 1.3",
        met: Some(limit <= 1.3),
    });
    Ok(fmi)
}
