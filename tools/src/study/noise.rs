//! Sensor-noise Monte Carlo (issue 12 item 6): the nominal mission flown on measurements
//! with N seeded sensor-noise draws, nominal plant, both controllers. Case k sets the
//! sensors FMU's Integer parameter `sensors.seed` to `seed + k` (the study `--seed`), and
//! both controllers fly the same N seeds, so their difference is paired seed by seed. Per
//! controller: the pass rate with its Wilson 95 % interval and the distributions of the
//! final-altitude error and the steady-climb pitch RMS (metrics.rs).

use anyhow::{anyhow, bail, Context as _, Result};
use serde::Serialize;

use super::cases::{self, Case, Controller, Outcome, Systems};
use super::report::{Claim, Summary, Verdict};
use airship_cosim::stats::{ecdf, wilson_interval, Distribution, Z_95};
use super::tracking::TrackingCharts;
use super::Context;
use airship_cosim::metrics::{MAX_ALTITUDE_ERROR_M, MAX_PITCH_RMS_DEG};
use crate::plot::{Chart, Shape, Sheet, Stroke, BLUE, GREY, ORANGE, RED};

/// The paper-sized ensemble of issue 12.
pub const DEFAULT_RUNS: usize = 200;
/// The sensors FMU's noise seed (an FMI Integer parameter).
const SEED_COMPONENT: &str = "sensors";
const SEED_VARIABLE: &str = "seed";
/// The sensors FMU's switch to ideal readings (the packaged systems set it; the study clears it).
const IDEAL_VARIABLE: &str = "ideal";
/// Issue 12's target: the Wilson 95 % lower bound of the pass rate, for each controller.
/// At N = 200 it admits at most one failing run (199/200: 0.972; 198/200: 0.964).
pub const TARGET_PASS_RATE_LOWER: f64 = 0.97;

/// The noise seeds of `runs` cases: `first`, `first + 1`, ...: distinct and deterministic,
/// each within the FMI Integer range of `sensors.seed`.
pub fn noise_seeds(first: u64, runs: usize) -> Result<Vec<i32>> {
    (0..runs as u64)
        .map(|k| {
            first.checked_add(k).and_then(|s| i32::try_from(s).ok()).ok_or_else(|| {
                anyhow!("noise seed {first} + {k} does not fit the FMI Integer {SEED_COMPONENT}.{SEED_VARIABLE} (at most {}); choose a smaller --seed", i32::MAX)
            })
        })
        .collect()
}

/// Case k of each controller flies seed k on measured (not ideal) sensors, whatever the
/// packaged .ssv says; every controller flies every seed.
pub fn noise_cases(seeds: &[i32]) -> Vec<Case> {
    Controller::BOTH
        .iter()
        .flat_map(|&c| {
            seeds.iter().enumerate().map(move |(k, &seed)| {
                let parameters = vec![
                    cases::parameter(&format!("{SEED_COMPONENT}.{IDEAL_VARIABLE}"), false),
                    cases::parameter(&format!("{SEED_COMPONENT}.{SEED_VARIABLE}"), seed),
                ];
                Case::new(format!("noise_{}_{k:04}", c.short()), c, parameters)
            })
        })
        .collect()
}

/// A pass rate over an ensemble and its Wilson 95 % interval.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PassRate {
    pub runs: u64,
    pub passes: u64,
    pub rate: f64,
    pub wilson_95: (f64, f64),
}

impl PassRate {
    pub fn of(passes: impl IntoIterator<Item = bool>) -> PassRate {
        let (runs, passes) = passes.into_iter().fold((0u64, 0u64), |(n, p), pass| (n + 1, p + u64::from(pass)));
        PassRate { runs, passes, rate: passes as f64 / runs.max(1) as f64, wilson_95: wilson_interval(passes, runs, Z_95) }
    }

    pub fn meets_target(&self) -> bool {
        self.wilson_95.0 >= TARGET_PASS_RATE_LOWER
    }

    fn text(&self) -> String {
        format!("{}/{} ({:.3}, Wilson 95 % [{:.3}, {:.3}])", self.passes, self.runs, self.rate, self.wilson_95.0, self.wilson_95.1)
    }
}

/// One controller's ensemble.
#[derive(Serialize)]
struct Ensemble {
    controller: Controller,
    pass_rate: PassRate,
    altitude_error_m: Distribution,
    pitch_rms_deg: Distribution,
    pitch_rms_last_300s_deg: Distribution,
    pitch_rms_phase4_deg: Distribution,
    settling_after_climb_s: Distribution,
}

impl Ensemble {
    fn of(controller: Controller, outcomes: &[Outcome]) -> Ensemble {
        let mine: Vec<&Outcome> = outcomes.iter().filter(|o| o.case.controller == controller).collect();
        let metric = |pick: fn(&Outcome) -> f64| Distribution::of(&mine.iter().map(|o| pick(o)).collect::<Vec<_>>());
        Ensemble {
            controller,
            pass_rate: PassRate::of(mine.iter().map(|o| o.acceptance.pass)),
            altitude_error_m: metric(|o| o.acceptance.altitude_error_m),
            pitch_rms_deg: metric(|o| o.acceptance.pitch_rms_deg),
            pitch_rms_last_300s_deg: metric(|o| o.acceptance.pitch_rms_last_300s_deg),
            pitch_rms_phase4_deg: metric(|o| o.acceptance.pitch_rms_phase4_deg),
            settling_after_climb_s: metric(|o| o.acceptance.settling_after_climb_s.unwrap_or(f64::NAN)),
        }
    }
}

/// The packaged systems must carry the sensors FMU with its seed parameter.
pub(super) fn require_sensors(systems: &Systems) -> Result<()> {
    for c in Controller::BOTH {
        let system = systems.simulation(c).system();
        if system.component(SEED_COMPONENT).is_none() {
            bail!(
                "the packaged {} system has no '{SEED_COMPONENT}' component: the noise study sets {SEED_COMPONENT}.{SEED_VARIABLE} \
                 and needs the sensors FMU wired in (issue 12 item 2); run the other studies by name until then",
                c.fmu()
            );
        }
        systems
            .nominal(c, SEED_COMPONENT, SEED_VARIABLE)
            .with_context(|| format!("the noise study sets {SEED_COMPONENT}.{SEED_VARIABLE} in the {} system", c.fmu()))?;
    }
    Ok(())
}

pub fn run(ctx: &Context) -> Result<Summary> {
    let systems = ctx.systems();
    let seeds = noise_seeds(ctx.seed, ctx.noise_runs)?;
    let cases = noise_cases(&seeds);
    let bar = cases::progress("noise", cases.len());
    let outcomes: Vec<Outcome> = cases::fly(systems, &cases, &[], None, &bar, |case, f| Ok(Outcome::of(systems, &ctx.dir, case, &f)))?;
    let both = Controller::BOTH.map(|c| Ensemble::of(c, &outcomes));
    let seed_column: Vec<f64> = Controller::BOTH.iter().flat_map(|_| seeds.iter().map(|&s| f64::from(s))).collect();
    cases::write_outcomes_csv(&ctx.dir.join("cases.csv"), &outcomes, &[("sensors_seed", seed_column)])?;
    write_distributions_csv(&ctx.dir.join("distributions.csv"), &both)?;
    ctx.json("results.json", &serde_json::json!({ "seeds": seeds, "ensembles": &both, "cases": &outcomes }))?;
    let figures = vec![ctx.figure(
        &figure(&outcomes, seeds.len()),
        "noise",
        format!(
            "Sensor-noise Monte Carlo, {} seeds per controller (variable-property-aware blue solid, frozen-inertia orange dashed): \
             (a, b) empirical distribution functions of the final-altitude error and the steady-climb pitch RMS with their Table 5 \
             limits, (c) each run's pitch RMS against its altitude error, (d) the paired difference vpa - frozen of the pitch RMS, seed by seed.",
            seeds.len()
        ),
    )?];

    let [vpa, frozen] = &both;
    let claims = vec![Claim::new(
        "(ours, issue 12) On measurements the nominal mission passes at least 97 % of sensor-noise seeds (Wilson 95 % lower bound), both controllers",
        "not done in the paper (its section 5: no sensor or estimator dynamics)",
        format!("vpa {}, frozen {}", vpa.pass_rate.text(), frozen.pass_rate.text()),
        "Wilson 95 % lower bound >= 0.97 for both",
        "ours (no paper number): issue 12's target; at N = 200 it admits at most one failing run per controller",
        Verdict::of_all(&[vpa.pass_rate.meets_target(), frozen.pass_rate.meets_target()]),
    )];
    Ok(Summary::of_outcomes("noise", "Sensor-noise Monte Carlo (issue 12)", ctx.threads, &outcomes, claims, body(&seeds, &both), figures))
}

fn body(seeds: &[i32], both: &[Ensemble; 2]) -> String {
    let mut table = String::from(
        "| controller | pass rate (Wilson 95 %) | metric | mean | std | median | P95 | max |\n|---|---|---|---|---|---|---|---|\n",
    );
    for e in both {
        let rows: [(&str, &Distribution); 5] = [
            ("final-altitude error [m]", &e.altitude_error_m),
            ("pitch RMS climb+300 s [deg]", &e.pitch_rms_deg),
            ("pitch RMS last 300 s [deg]", &e.pitch_rms_last_300s_deg),
            ("pitch RMS phase 4 [deg]", &e.pitch_rms_phase4_deg),
            ("settling after climb [s]", &e.settling_after_climb_s),
        ];
        for (k, (name, d)) in rows.iter().enumerate() {
            let (label, rate) = if k == 0 { (e.controller.fmu(), e.pass_rate.text()) } else { ("", String::new()) };
            table.push_str(&format!(
                "| {label} | {rate} | {name} | {:.4} | {:.4} | {:.4} | {:.4} | {:.4} |\n",
                d.mean, d.std_dev, d.median, d.p95, d.max
            ));
        }
    }
    format!(
        "The packaged systems on measurements, nominal plant, {} sensor-noise seeds per controller: case k sets \
         `sensors.seed = {}` + k, the same seeds for both controllers. Pass = every Table 5 criterion (metrics.rs, \
         steady-climb window from climb initiation + 300 s to the end). Distributions over the runs with a value (a run \
         that never settles has no settling time: `finite` in `noise/distributions.csv`).\n\n{table}\nPer case: \
         `noise/cases.csv` (seed, metrics, failures, rerun command); distributions: `noise/distributions.csv`.\n",
        seeds.len(),
        seeds.first().copied().unwrap_or_default(),
    )
}

fn write_distributions_csv(path: &std::path::Path, both: &[Ensemble; 2]) -> Result<()> {
    let mut w = csv::Writer::from_path(path)?;
    w.write_record(["controller", "metric", "unit", "runs", "finite", "mean", "std", "min", "p5", "p25", "median", "p75", "p95", "max"])?;
    for e in both {
        for (metric, unit, d) in [
            ("altitude_error", "m", &e.altitude_error_m),
            ("pitch_rms", "deg", &e.pitch_rms_deg),
            ("pitch_rms_last_300s", "deg", &e.pitch_rms_last_300s_deg),
            ("pitch_rms_phase4", "deg", &e.pitch_rms_phase4_deg),
            ("settling_after_climb", "s", &e.settling_after_climb_s),
        ] {
            let mut row = vec![e.controller.fmu().to_owned(), metric.to_owned(), unit.to_owned(), d.runs.to_string(), d.finite.to_string()];
            row.extend([d.mean, d.std_dev, d.min, d.p5, d.p25, d.median, d.p75, d.p95, d.max].map(|v| v.to_string()));
            w.write_record(&row)?;
        }
    }
    w.flush()?;
    Ok(())
}

fn style(c: Controller) -> (plotters::style::RGBColor, Stroke, Shape) {
    match c {
        Controller::Vpa => (BLUE, Stroke::Solid, Shape::Circle),
        Controller::Frozen => (ORANGE, Stroke::Dashed, Shape::OpenCircle),
    }
}

fn figure(outcomes: &[Outcome], runs: usize) -> Sheet {
    let mut tracking = TrackingCharts::new("(a) final-altitude error", "(b) steady-climb pitch RMS");
    let mut joint = Chart::new("(c) pitch RMS against altitude error, per run", "|h(t_end) - 167 m| [m]", "pitch RMS error [deg]")
        .reference("limit 5 m", MAX_ALTITUDE_ERROR_M, false, RED, Stroke::Dashed)
        .reference("limit 1 deg", MAX_PITCH_RMS_DEG, true, RED, Stroke::Dashed);
    let of = |c: Controller| outcomes.iter().filter(move |o| o.case.controller == c);
    for c in Controller::BOTH {
        let (colour, stroke, shape) = style(c);
        let altitude: Vec<f64> = of(c).map(|o| o.acceptance.altitude_error_m).collect();
        let pitch: Vec<f64> = of(c).map(|o| o.acceptance.pitch_rms_deg).collect();
        tracking = tracking.add(c.label(), &altitude, &pitch, colour, stroke);
        let points = altitude.iter().copied().zip(pitch.iter().copied()).filter(|(a, p)| a.is_finite() && p.is_finite()).collect();
        joint = joint.sized_markers(c.label(), points, colour, shape, 3);
    }
    // cases are in controller order, seed by seed
    let difference: Vec<f64> =
        of(Controller::Vpa).zip(of(Controller::Frozen)).map(|(v, f)| v.acceptance.pitch_rms_deg - f.acceptance.pitch_rms_deg).collect();
    let paired = Chart::new(format!("(d) paired pitch-RMS difference, {runs} seeds"), "vpa - frozen pitch RMS [deg]", "fraction of seeds <= x [-]")
        .line("vpa - frozen", ecdf(&difference, |_| true), BLUE, Stroke::Solid)
        .reference("equal", 0.0, false, GREY, Stroke::Dashed)
        .y_range(-0.02, 1.02);
    let (altitude, pitch) = tracking.finish();
    Sheet::new(vec![altitude, pitch, joint, paired], 2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn noise_seeds_are_distinct_deterministic_and_fmi_integers() {
        let seeds = noise_seeds(20_260_704, DEFAULT_RUNS).unwrap();
        assert_eq!(seeds, noise_seeds(20_260_704, DEFAULT_RUNS).unwrap());
        assert_eq!(seeds.len(), 200);
        assert_eq!((seeds[0], seeds[199]), (20_260_704, 20_260_903));
        let mut unique = seeds.clone();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), 200);
        // the largest Integer is the last seed that fits; one more is a clear error
        assert_eq!(noise_seeds(i32::MAX as u64 - 1, 2).unwrap(), [i32::MAX - 1, i32::MAX]);
        let e = noise_seeds(i32::MAX as u64, 2).unwrap_err().to_string();
        assert!(e.contains("does not fit the FMI Integer sensors.seed"), "{e}");
        assert!(noise_seeds(u64::MAX, 2).is_err());
    }

    #[test]
    fn both_controllers_fly_the_same_seeds_through_the_sensors_parameter() {
        let cases = noise_cases(&[7, 8, 9]);
        assert_eq!(cases.len(), 6);
        let ids: Vec<&str> = cases.iter().map(|c| c.id.as_str()).collect();
        assert_eq!(ids, ["noise_vpa_0000", "noise_vpa_0001", "noise_vpa_0002", "noise_frozen_0000", "noise_frozen_0001", "noise_frozen_0002"]);
        for (k, seed) in [7, 8, 9].iter().enumerate() {
            assert_eq!(cases[k].controller, Controller::Vpa);
            assert_eq!(cases[k + 3].controller, Controller::Frozen);
            assert_eq!(cases[k].parameters, ["sensors.ideal=false".to_owned(), format!("sensors.seed={seed}")]);
            assert_eq!(cases[k + 3].parameters, cases[k].parameters);
        }
    }

    #[test]
    fn the_pass_rate_carries_its_wilson_interval_and_the_target_needs_199_of_200() {
        // 194 of 200: p = 0.97, by hand (p + z^2/2n)/(1 + z^2/n) -+ z sqrt(p(1-p)/n + z^2/4n^2)/(1 + z^2/n)
        let r = PassRate::of((0..200).map(|k| k >= 6));
        assert_eq!((r.runs, r.passes), (200, 194));
        assert!((r.rate - 0.97).abs() < 1e-12);
        let (z2, n, p) = (Z_95 * Z_95, 200.0, 0.97);
        let centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
        let half = Z_95 * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / (1.0 + z2 / n);
        assert!((r.wilson_95.0 - (centre - half)).abs() < 1e-12 && (r.wilson_95.1 - (centre + half)).abs() < 1e-12, "{r:?}");
        assert!((r.wilson_95.0 - 0.936106).abs() < 1e-6, "{r:?}");
        assert!(!r.meets_target(), "a 97 % pass rate has a lower bound far below 97 %");
        // all 200: lower bound n/(n + z^2) = 0.9812; 199: 0.9722; 198: 0.9643
        assert!(PassRate::of([true; 200]).meets_target());
        assert!(PassRate::of((0..200).map(|k| k > 0)).meets_target());
        assert!(!PassRate::of((0..200).map(|k| k > 1)).meets_target());
        let none = PassRate::of(std::iter::empty());
        assert!(none.runs == 0 && none.wilson_95 == (0.0, 1.0) && !none.meets_target());
    }
}
