//! What the dispersion study keeps of its runs, one variant at a time and in case order:
//! per-sample bands, running pass rate and terminal statistics, the few numbers per case the
//! distributions need, and the CSV files they are written to.

use anyhow::Result;
use serde::Serialize;

use super::{Variant, DRAWN_EVERY, HALF_WIDTH, HEAVINESS, MASS_BINS};
use airship_cosim::metrics::{MAX_ABS_ALTITUDE_M, MAX_ABS_PITCH_DEG};
use airship_cosim::Flight;
use crate::plot::Points;
use crate::study::cases::{Case, Outcome, OutcomesCsv, Systems};
pub(super) use airship_cosim::dispersion::Running;
use airship_cosim::stats::{wilson_interval, Distribution, SampleStatistics, Z_95};
use crate::study::trim::Trim;
use crate::study::Context;

/// Per-sample statistics of altitude and pitch over an ensemble.
#[derive(Default)]
pub(super) struct Band {
    pub(super) altitude_m: SampleStatistics,
    pub(super) pitch_deg: SampleStatistics,
}

impl Band {
    pub(super) fn push(&mut self, r: &Reduced) {
        self.altitude_m.push_series(&r.altitude_m);
        self.pitch_deg.push_series(&r.pitch_deg);
    }
}

/// A 95 % interval of a running estimate.
pub(super) type Interval = fn(&Running) -> (f64, f64);

/// A trajectory of the small ensemble, as drawn: altitude [m] and pitch [deg] against time.
pub(super) struct Drawn {
    pub(super) altitude_m: Points,
    pub(super) pitch_deg: Points,
}

/// A run reduced to what the study keeps of it.
pub(super) struct Reduced {
    pub(super) outcome: Outcome,
    pub(super) time_s: Vec<f64>,
    pub(super) altitude_m: Vec<f64>,
    pub(super) pitch_deg: Vec<f64>,
    pub(super) start_heaviness_kg: f64,
}

impl Reduced {
    pub(super) fn of(systems: &Systems, ctx: &Context, case: &Case, f: &Flight) -> Reduced {
        let c = &f.columns;
        Reduced {
            outcome: Outcome::of(systems, &ctx.dir, case, f),
            time_s: c.time_s.clone(),
            altitude_m: c.get("airship.altitude").to_vec(),
            pitch_deg: c.get("airship.pitch").iter().map(|p| p.to_degrees()).collect(),
            start_heaviness_kg: c.get(HEAVINESS).first().copied().unwrap_or(f64::NAN),
        }
    }
}

/// What the distributions keep of a run.
#[derive(Clone, Copy)]
pub(super) struct CaseMetrics {
    pub(super) pass: bool,
    pub(super) bounded: bool,
    pub(super) mass_factor: f64,
    pub(super) altitude_error_m: f64,
    pub(super) pitch_rms_deg: f64,
    pub(super) terminal_altitude_m: f64,
    pub(super) terminal_pitch_deg: f64,
    pub(super) start_heaviness_kg: f64,
    /// The start could be trimmed (always, as drawn: nothing is asked of it).
    pub(super) trimmable: bool,
    /// Water the weigh-off loaded (0 as drawn).
    pub(super) trim_water_kg: f64,
}

/// One variant's ensemble, accumulated in case order.
pub(super) struct Ensemble {
    pub(super) variant: Variant,
    pub(super) n_small: usize,
    pub(super) band_small: Band,
    pub(super) band_all: Band,
    pub(super) drawn: Vec<Drawn>,
    pub(super) running: Running,
    pub(super) convergence: Vec<Running>,
    pub(super) metrics: Vec<CaseMetrics>,
    /// The first `n_small` outcomes, for their rerun commands.
    pub(super) first: Vec<Outcome>,
    pub(super) csv: OutcomesCsv,
}

impl Ensemble {
    pub(super) fn new(variant: Variant, n_small: usize, n_total: usize, ctx: &Context) -> Result<Ensemble> {
        let mut extra = vec!["structural_mass_factor", "pitch_inertia_factor", "aero_area_factor", "start_heaviness_kg"];
        if variant == Variant::Trimmed {
            extra.extend(["trim_water_kg", "trimmable"]);
        }
        Ok(Ensemble {
            variant,
            n_small,
            band_small: Band::default(),
            band_all: Band::default(),
            drawn: Vec::new(),
            running: Running::default(),
            convergence: Vec::with_capacity(n_total),
            metrics: Vec::with_capacity(n_total),
            first: Vec::new(),
            csv: OutcomesCsv::create(&ctx.dir.join(format!("cases{}.csv", variant.suffix())), &extra)?,
        })
    }

    /// The next case's run: `time_s` is the longest time grid so far (every run's is a prefix).
    pub(super) fn push(&mut self, r: Reduced, time_s: &[f64], factors: [f64; 3], trim: Option<&Trim>) -> Result<()> {
        let k = self.metrics.len();
        self.band_all.push(&r);
        if k < self.n_small {
            self.band_small.push(&r);
            let every = |v: &[f64]| time_s.iter().zip(v).step_by(DRAWN_EVERY).map(|(&t, &x)| (t, x)).collect();
            self.drawn.push(Drawn { altitude_m: every(&r.altitude_m), pitch_deg: every(&r.pitch_deg) });
        }
        let o = &r.outcome;
        self.running.push(o.acceptance.pass, o.failure.is_none(), o.terminal_altitude_m, o.terminal_pitch_deg);
        self.convergence.push(self.running);
        let mut extra = vec![factors[0], factors[1], factors[2], r.start_heaviness_kg];
        if let Some(t) = trim {
            extra.extend([t.water_kg, f64::from(u8::from(t.trimmable))]);
        }
        self.csv.push(o, &extra)?;
        self.metrics.push(CaseMetrics {
            pass: o.acceptance.pass,
            bounded: bounded(o),
            mass_factor: factors[0],
            altitude_error_m: o.acceptance.altitude_error_m,
            pitch_rms_deg: o.acceptance.pitch_rms_deg,
            terminal_altitude_m: if o.failure.is_none() { o.terminal_altitude_m } else { f64::NAN },
            terminal_pitch_deg: if o.failure.is_none() { o.terminal_pitch_deg } else { f64::NAN },
            start_heaviness_kg: r.start_heaviness_kg,
            trimmable: trim.is_none_or(|t| t.trimmable),
            trim_water_kg: trim.map_or(0.0, |t| t.water_kg),
        });
        if k < self.n_small {
            self.first.push(r.outcome);
        }
        Ok(())
    }

    pub(super) fn small(&self) -> Running {
        self.convergence[self.n_small - 1]
    }

    pub(super) fn bounded(&self, n: usize) -> usize {
        self.metrics[..n].iter().filter(|m| m.bounded).count()
    }

    pub(super) fn distribution(&self, pick: fn(&CaseMetrics) -> f64) -> Distribution {
        Distribution::of(&self.metrics.iter().map(pick).collect::<Vec<_>>())
    }

    /// (factor bin low, high, runs, passes) over the structural-mass factor.
    pub(super) fn pass_by_mass(&self) -> Vec<(f64, f64, u64, u64)> {
        let width = 2.0 * HALF_WIDTH / MASS_BINS as f64;
        let mut bins: Vec<(f64, f64, u64, u64)> =
            (0..MASS_BINS).map(|b| (1.0 - HALF_WIDTH + b as f64 * width, 1.0 - HALF_WIDTH + (b + 1) as f64 * width, 0, 0)).collect();
        for m in &self.metrics {
            let b = (((m.mass_factor - (1.0 - HALF_WIDTH)) / width).floor().max(0.0) as usize).min(MASS_BINS - 1);
            bins[b].2 += 1;
            bins[b].3 += u64::from(m.pass);
        }
        bins
    }
}

/// A metric whose distribution is reported per variant.
pub(super) struct Metric {
    /// File and JSON name.
    pub(super) key: &'static str,
    pub(super) label: &'static str,
    pub(super) unit: &'static str,
    pub(super) pick: fn(&CaseMetrics) -> f64,
}

pub(super) const METRICS: [Metric; 6] = [
    Metric { key: "altitude_error", label: "final-altitude error", unit: "m", pick: |m| m.altitude_error_m },
    Metric { key: "pitch_rms", label: "steady-climb pitch RMS", unit: "deg", pick: |m| m.pitch_rms_deg },
    Metric { key: "terminal_altitude", label: "terminal altitude", unit: "m", pick: |m| m.terminal_altitude_m },
    Metric { key: "terminal_pitch", label: "terminal pitch", unit: "deg", pick: |m| m.terminal_pitch_deg },
    Metric { key: "start_heaviness", label: "static heaviness at t = 0", unit: "kg", pick: |m| m.start_heaviness_kg },
    Metric { key: "trim_water", label: "trim water loaded", unit: "kg", pick: |m| m.trim_water_kg },
];

/// Case by case, the two variants' verdicts.
#[derive(Clone, Copy, Debug, Default, Serialize)]
pub(super) struct Paired {
    pub(super) both_pass: usize,
    pub(super) only_as_drawn_passes: usize,
    pub(super) only_trimmed_passes: usize,
    pub(super) neither_passes: usize,
}

impl Paired {
    pub(super) fn of(as_drawn: &Ensemble, trimmed: &Ensemble) -> Paired {
        let mut p = Paired::default();
        for (a, t) in as_drawn.metrics.iter().zip(&trimmed.metrics) {
            match (a.pass, t.pass) {
                (true, true) => p.both_pass += 1,
                (true, false) => p.only_as_drawn_passes += 1,
                (false, true) => p.only_trimmed_passes += 1,
                (false, false) => p.neither_passes += 1,
            }
        }
        p
    }
}

/// Finite states to the end and within the declared bounds (paper: "state-boundedness").
pub(super) fn bounded(o: &Outcome) -> bool {
    let a = &o.acceptance;
    a.states_finite && a.max_abs_pitch_deg <= MAX_ABS_PITCH_DEG && a.max_abs_altitude_m <= MAX_ABS_ALTITUDE_M
}

pub(super) fn write_band_csv(path: &std::path::Path, time_s: &[f64], band: &Band) -> Result<()> {
    let mut w = csv::Writer::from_path(path)?;
    w.write_record([
        "time", "runs", "altitude_mean_m", "altitude_std_m", "altitude_min_m", "altitude_max_m", "pitch_mean_deg", "pitch_std_deg",
        "pitch_min_deg", "pitch_max_deg",
    ])?;
    for (k, t) in time_s.iter().enumerate() {
        let (a, p) = (&band.altitude_m, &band.pitch_deg);
        w.write_record(
            [*t, a.moments[k].count as f64, a.moments[k].mean, a.moments[k].std_dev(), a.min[k], a.max[k], p.moments[k].mean, p.moments[k].std_dev(), p.min[k], p.max[k]]
                .map(|v| v.to_string()),
        )?;
    }
    w.flush()?;
    Ok(())
}

pub(super) fn write_convergence_csv(path: &std::path::Path, convergence: &[Running]) -> Result<()> {
    let mut w = csv::Writer::from_path(path)?;
    w.write_record([
        "n", "passes", "pass_rate", "wilson_low", "wilson_high", "terminal_altitude_mean_m", "terminal_altitude_ci_low_m",
        "terminal_altitude_ci_high_m", "terminal_altitude_std_m", "terminal_pitch_mean_deg", "terminal_pitch_ci_low_deg",
        "terminal_pitch_ci_high_deg", "terminal_pitch_std_deg",
    ])?;
    for r in convergence {
        let (wl, wh) = r.wilson();
        let (al, ah) = r.terminal_altitude_m.mean_interval(Z_95);
        let (pl, ph) = r.terminal_pitch_deg.mean_interval(Z_95);
        w.write_record(
            [
                r.n as f64,
                r.passes as f64,
                r.pass_rate(),
                wl,
                wh,
                r.terminal_altitude_m.mean,
                al,
                ah,
                r.terminal_altitude_m.std_dev(),
                r.terminal_pitch_deg.mean,
                pl,
                ph,
                r.terminal_pitch_deg.std_dev(),
            ]
            .map(|v| v.to_string()),
        )?;
    }
    w.flush()?;
    Ok(())
}

pub(super) fn write_distributions_csv(path: &std::path::Path, variants: &[&Ensemble]) -> Result<()> {
    let mut w = csv::Writer::from_path(path)?;
    w.write_record(["variant", "metric", "unit", "runs", "finite", "mean", "std", "min", "p5", "p25", "median", "p75", "p95", "max"])?;
    for e in variants {
        for m in &METRICS {
            let d = e.distribution(m.pick);
            let mut row = vec![e.variant.label().to_owned(), m.key.to_owned(), m.unit.to_owned(), d.runs.to_string(), d.finite.to_string()];
            row.extend([d.mean, d.std_dev, d.min, d.p5, d.p25, d.median, d.p75, d.p95, d.max].map(|v| v.to_string()));
            w.write_record(&row)?;
        }
    }
    w.flush()?;
    Ok(())
}

pub(super) fn write_pass_by_mass_csv(path: &std::path::Path, variants: &[&Ensemble]) -> Result<()> {
    let mut w = csv::Writer::from_path(path)?;
    w.write_record(["variant", "mass_factor_low", "mass_factor_high", "runs", "passes", "pass_rate", "wilson_low", "wilson_high"])?;
    for e in variants {
        for (lo, hi, n, passes) in e.pass_by_mass() {
            let (wl, wh) = wilson_interval(passes, n, Z_95);
            let rate = if n > 0 { passes as f64 / n as f64 } else { f64::NAN };
            w.write_record([e.variant.label().to_owned(), lo.to_string(), hi.to_string(), n.to_string(), passes.to_string(), rate.to_string(), wl.to_string(), wh.to_string()])?;
        }
    }
    w.flush()?;
    Ok(())
}
