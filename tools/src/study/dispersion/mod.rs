//! Local parameter dispersion (paper Figure 16, section 4.2.5), its large-N extension
//! (SPEC section 10: "the same at large N with statistics that converge") and a
//! trimmed-start variant.
//!
//! Case k (k = 0, 1, ...) draws three independent factors 1 + u, u ~ U[-0.05, +0.05], from
//! a ChaCha8 generator seeded with the study seed on stream k, and scales the nominal
//! structural mass, structural pitch inertia and aerodynamic reference area with them;
//! variable-property-aware controller, nominal mission, calm air. The paper's N = 20
//! ensemble is cases 0..19 of the large one, so both are one seeded family.
//!
//! Every case flies twice. **As drawn** (the paper's) it starts from the nominal start state,
//! empty tanks at 50 m, so +-5 % of structural mass (+-69 kg) swamps the 0.33 kg trim
//! margin: the pass rate mixes the controller's robustness with the start-trim problem.
//! **Trimmed start** it is first weighed off as an operator would ([`super::trim`]): the
//! same gas fill for the whole family buys a 70 kg water reserve, and each ship's water
//! restores the nominal static heaviness, so the variant measures the controller's robustness to the rest of the
//! dispersion alone.
//!
//! The large ensembles keep no trajectory: each run is reduced to its metrics (a row of its
//! variant's cases CSV, written at once, and 64 bytes for the distributions) and pushed
//! into per-sample streaming statistics (Welford) of altitude and pitch, in case order
//! (chunk by chunk), so the bands are reproducible bit for bit and memory stays flat.

mod ensemble;
mod figures;

use anyhow::{Context as _, Result};
use plotters::style::RGBColor;
use serde::Serialize;

use super::cases::{self, Case, CaseSeed, Controller, OutcomesCsv, Systems};
use super::report::{self, Claim, Kind, Rerun, Summary, Tolerance, Verdict};
use airship_cosim::stats::{Welford, Z_95};
use super::trim::{NominalStart, Trim, WeighOff, RESERVE_KG};
use super::Context;
use airship_cosim::metrics::MAX_ALTITUDE_ERROR_M;
use airship_cosim::Flight;
use crate::plot::{Stroke, BLUE, ORANGE};
use ensemble::{
    write_band_csv, write_convergence_csv, write_distributions_csv, write_pass_by_mass_csv, Ensemble, Paired, Reduced, METRICS,
};
use figures::{convergence_figure, ensemble_figure, variants_figure};

pub use airship_cosim::dispersion::{draw, DEFAULT_SEED, DISPERSED, HALF_WIDTH};
/// The paper's N = 20 terminal pitch (mean, standard deviation) [deg] and terminal-altitude
/// standard deviation [m].
const PAPER_TERMINAL_PITCH: (f64, f64) = (12.41, 2.15);
const PAPER_TERMINAL_ALTITUDE_STD_M: f64 = 85.0;
/// Chi-square quantiles with 19 degrees of freedom (N = 20), 2.5 % and 97.5 % (tabulated).
const CHI2_19_LOWER: f64 = 8.9065;
const CHI2_19_UPPER: f64 = 32.8523;
const MEAN_REASON: &str = "the 95 % interval of the difference of two N = 20 means, 1.96 sqrt((s_paper^2 + s_ours^2) / 20): \
    the paper's mean is itself a 20-run sample";
const STD_DEV_REASON: &str = "the 95 % interval of a standard deviation from N = 20 runs (chi-square, 19 degrees of freedom): \
    the paper's 85 m is itself a 20-run sample";

/// Half-width of the 95 % interval of (our mean - the paper's), both means of N = 20 runs.
fn paper_mean_tolerance(paper_std_dev: f64, ours: &Welford) -> f64 {
    let n = PAPER_N as f64;
    Z_95 * ((paper_std_dev.powi(2) + ours.std_dev().powi(2)) / n).sqrt()
}

/// The 95 % interval of the true standard deviation behind a sample one of N = 20 runs.
fn paper_std_dev_interval(sample_std_dev: f64) -> (f64, f64) {
    let dof = (PAPER_N - 1) as f64;
    (sample_std_dev * (dof / CHI2_19_UPPER).sqrt(), sample_std_dev * (dof / CHI2_19_LOWER).sqrt())
}
/// The paper's ensemble size.
pub const PAPER_N: usize = 20;
/// Cases flown (in both variants) between two merges into the streaming statistics.
const CHUNK: usize = 32;
/// Every this many samples in the drawn trajectories (0.5 s): the figure, not the statistics.
const DRAWN_EVERY: usize = 5;
/// Bins of the structural-mass factor over [1 - HALF_WIDTH, 1 + HALF_WIDTH] for the pass rate.
const MASS_BINS: usize = 10;
/// Kept beyond the acceptance columns: its first sample is the start's static heaviness.
pub(crate) const HEAVINESS: &str = "airship.static_heaviness";

/// Case `k` as drawn: the nominal values of [`DISPERSED`] times its factors.
pub fn case(k: usize, seed: u64, nominal: &[f64; 3]) -> Case {
    let parameters = airship_cosim::dispersion::parameters(k as u64, seed, nominal);
    Case { id: format!("dispersion_{k:04}"), controller: Controller::Vpa, parameters, seed: Some(CaseSeed { seed, stream: k as u64 }) }
}

/// Case `k` with its start trimmed by `weigh_off`: the dispersed values of [`case`] and the
/// trim's gas fill and middle-tank water.
pub fn trimmed_case(k: usize, seed: u64, nominal: &[f64; 3], weigh_off: &WeighOff) -> (Case, Trim) {
    let mut c = case(k, seed, nominal);
    let trim = weigh_off.trim(nominal[0] * draw(seed, k as u64)[0]);
    c.id = format!("dispersion_trimmed_{k:04}");
    c.parameters.extend(weigh_off.parameters(&trim));
    (c, trim)
}

/// How a case starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Variant {
    /// The paper's: the nominal start state whatever the draw.
    AsDrawn,
    /// Weighed off to the nominal static heaviness before departure ([`super::trim`]).
    Trimmed,
}

impl Variant {
    fn label(self) -> &'static str {
        match self {
            Variant::AsDrawn => "as drawn",
            Variant::Trimmed => "trimmed start",
        }
    }

    /// File-name suffix of the variant's outputs (none for the paper's).
    fn suffix(self) -> &'static str {
        match self {
            Variant::AsDrawn => "",
            Variant::Trimmed => "_trimmed",
        }
    }

    fn colour(self) -> RGBColor {
        match self {
            Variant::AsDrawn => ORANGE,
            Variant::Trimmed => BLUE,
        }
    }

    fn stroke(self) -> Stroke {
        match self {
            Variant::AsDrawn => Stroke::Solid,
            Variant::Trimmed => Stroke::Dashed,
        }
    }
}

pub fn run(ctx: &Context) -> Result<Summary> {
    let systems = ctx.systems();
    let n_total = ctx.dispersion_runs.max(1);
    let n_small = PAPER_N.min(n_total);
    let nominal = nominal_values(systems)?;
    let start = NominalStart::read(|name| nominal_of(systems, name))?;
    let weigh_off = WeighOff::new(start, RESERVE_KG).context("the start trim's gas fill")?;

    let bar = cases::progress("dispersion", 2 * n_total + 1);
    let keep = [HEAVINESS];
    let reduce = |case: &Case, f: Flight| Ok(Reduced::of(systems, ctx, case, &f));
    // the trimmed family's own nominal ship: the reserve and its gas fill, nothing dispersed
    let reference_trim = weigh_off.trim(nominal[0]);
    let reference_case = Case::new("dispersion_trimmed_nominal", Controller::Vpa, weigh_off.parameters(&reference_trim).to_vec());
    let reference = cases::fly(systems, std::slice::from_ref(&reference_case), &keep, None, &bar, reduce)?.remove(0);

    let mut ensembles = [Ensemble::new(Variant::AsDrawn, n_small, n_total, ctx)?, Ensemble::new(Variant::Trimmed, n_small, n_total, ctx)?];
    let mut time_s: Vec<f64> = Vec::new();
    for first in (0..n_total).step_by(CHUNK) {
        let ks: Vec<usize> = (first..(first + CHUNK).min(n_total)).collect();
        let trimmed: Vec<(Case, Trim)> = ks.iter().map(|&k| trimmed_case(k, ctx.seed, &nominal, &weigh_off)).collect();
        let mut chunk: Vec<Case> = ks.iter().map(|&k| case(k, ctx.seed, &nominal)).collect();
        chunk.extend(trimmed.iter().map(|(c, _)| c.clone()));
        let mut reduced = cases::fly(systems, &chunk, &keep, None, &bar, reduce)?;
        if let Some(longest) = reduced.iter().map(|r| &r.time_s).max_by_key(|t| t.len()).filter(|t| t.len() > time_s.len()) {
            time_s = longest.clone();
        }
        let trimmed_runs = reduced.split_off(ks.len());
        for ((&k, r), (rt, (_, trim))) in ks.iter().zip(reduced).zip(trimmed_runs.into_iter().zip(&trimmed)) {
            let factors = draw(ctx.seed, k as u64);
            ensembles[0].push(r, &time_s, factors, None)?;
            ensembles[1].push(rt, &time_s, factors, Some(trim))?;
        }
    }
    let [as_drawn, trimmed] = ensembles;
    for e in [&as_drawn, &trimmed] {
        let s = e.variant.suffix();
        write_band_csv(&ctx.dir.join(format!("band{s}_n{n_small}.csv")), &time_s, &e.band_small)?;
        write_band_csv(&ctx.dir.join(format!("band{s}_n{n_total}.csv")), &time_s, &e.band_all)?;
        write_convergence_csv(&ctx.dir.join(format!("convergence{s}.csv")), &e.convergence)?;
    }
    write_distributions_csv(&ctx.dir.join("distributions.csv"), &[&as_drawn, &trimmed])?;
    write_pass_by_mass_csv(&ctx.dir.join("pass_by_mass.csv"), &[&as_drawn, &trimmed])?;
    let paired = Paired::of(&as_drawn, &trimmed);
    let untrimmable = trimmed.metrics.iter().filter(|m| !m.trimmable).count();
    // how far the trimmed starts are from the target, as the plant reports them at t = 0
    let start_offset_kg = trimmed.metrics.iter().map(|m| (m.start_heaviness_kg - weigh_off.target_heaviness_kg).abs()).fold(0.0, f64::max);
    let variant_json = |e: &Ensemble| {
        let distributions: serde_json::Map<String, serde_json::Value> =
            METRICS.iter().map(|m| (format!("{}_{}", m.key, m.unit), serde_json::json!(e.distribution(m.pick)))).collect();
        serde_json::json!({
            "small": { "n": n_small, "bounded": e.bounded(n_small), "statistics": e.small(), "wilson_95": e.small().wilson() },
            "large": { "n": n_total, "bounded": e.bounded(n_total), "statistics": e.running, "wilson_95": e.running.wilson() },
            "distributions": distributions,
        })
    };
    ctx.json(
        "results.json",
        &serde_json::json!({
            "seed": ctx.seed,
            "half_width": HALF_WIDTH,
            "dispersed": DISPERSED,
            "nominal": nominal,
            // the paper's variant at the top level, as before the trimmed one was added
            "small": variant_json(&as_drawn)["small"],
            "large": variant_json(&as_drawn)["large"],
            "variants": { "as_drawn": variant_json(&as_drawn), "trimmed": variant_json(&trimmed) },
            "trim": {
                "rule": weigh_off,
                "untrimmable": untrimmable,
                "max_start_heaviness_offset_kg": start_offset_kg,
                "trimmed_nominal": reference.outcome,
            },
            "paired": paired,
        }),
    )?;

    let figures = vec![
        ctx.figure(
            &ensemble_figure(&time_s, &as_drawn.band_small, Some(&as_drawn.drawn), n_small, Variant::AsDrawn),
            &format!("fig16_dispersion_n{n_small}"),
            format!("Figure 16: local dispersion, N = {n_small} (+-5 % structural mass, pitch inertia, aerodynamic reference area), as drawn: ensemble mean (bold), +-1 standard deviation band and every trajectory (grey); targets dashed."),
        )?,
        ctx.figure(
            &ensemble_figure(&time_s, &as_drawn.band_all, None, n_total, Variant::AsDrawn),
            &format!("fig16_dispersion_n{n_total}"),
            format!("The same family at N = {n_total}, as drawn: mean, +-1 standard deviation band and the min-max envelope, from streaming per-sample statistics (no trajectory kept)."),
        )?,
        ctx.figure(
            &ensemble_figure(&time_s, &trimmed.band_small, Some(&trimmed.drawn), n_small, Variant::Trimmed),
            &format!("fig16_trimmed_n{n_small}"),
            format!("The same {n_small} cases with the start trimmed (each ship weighed off to the nominal static heaviness with middle-tank water, {RESERVE_KG:.0} kg reserve): mean, +-1 standard deviation band and every trajectory."),
        )?,
        ctx.figure(
            &ensemble_figure(&time_s, &trimmed.band_all, None, n_total, Variant::Trimmed),
            &format!("fig16_trimmed_n{n_total}"),
            format!("All {n_total} cases with the start trimmed: mean, +-1 standard deviation band and min-max envelope."),
        )?,
        ctx.figure(
            &convergence_figure(&[&as_drawn, &trimmed], n_small),
            "fig16_convergence",
            "Convergence with the number of runs n, as drawn (orange, solid) and trimmed start (blue, dashed): pass rate with its Wilson 95 % interval, terminal altitude and pitch means with mean +- 1.96 s/sqrt(n), and the 95 % half-widths relative to their n = 20 value against the 1/sqrt(n) law.",
        )?,
        ctx.figure(
            &variants_figure(&[&as_drawn, &trimmed]),
            "fig16_variants",
            format!("As drawn against trimmed start, all {n_total} cases: (a) pass rate in bins of the structural-mass factor with Wilson 95 % intervals, (b) terminal altitude against the structural-mass factor, (c, d) empirical distribution functions of the final-altitude error and the steady-climb pitch RMS with their Table 5 limits (a run without a value never counts, so a curve ends below 1 by the share of such runs)."),
        )?,
    ];

    let half = |w: &Welford| 0.5 * (w.mean_interval(Z_95).1 - w.mean_interval(Z_95).0);
    let (small, large) = (as_drawn.small(), as_drawn.running);
    let bounded_small = as_drawn.bounded(n_small);
    let (ws, wl) = (small.wilson(), large.wilson());
    let ratio_alt = half(&large.terminal_altitude_m) / half(&small.terminal_altitude_m);
    let ratio_pitch = half(&large.terminal_pitch_deg) / half(&small.terminal_pitch_deg);
    let s_alt = &small.terminal_altitude_m;
    let s_pitch = &small.terminal_pitch_deg;
    let t_large = trimmed.running;
    let (t_alt, t_pitch) = (&trimmed.small().terminal_altitude_m, &trimmed.small().terminal_pitch_deg);
    let wt = t_large.wilson();
    let pitch_claim = |claim: &str, w: &Welford| {
        let tolerance = paper_mean_tolerance(PAPER_TERMINAL_PITCH.1, w);
        Claim::numeric(
            claim,
            "mean 12.41 deg, standard deviation 2.15 deg",
            format!("mean {:.2} deg, standard deviation {:.3} deg", w.mean, w.std_dev()),
            (w.mean, PAPER_TERMINAL_PITCH.0),
            "deg",
            Kind::Magnitude,
            &Tolerance::absolute(tolerance, MEAN_REASON),
        )
    };
    let spread_claim = |claim: &str, w: &Welford| {
        let (lo, hi) = paper_std_dev_interval(PAPER_TERMINAL_ALTITUDE_STD_M);
        let sd = w.std_dev();
        Claim::new(
            claim,
            "terminal altitude mean 170 m, standard deviation 85 m",
            format!("mean {:.2} m, standard deviation {:.3} m", w.mean, sd),
            &format!("yes: standard deviation in [{lo:.1}, {hi:.1}] m; partly: wider than the 5 m acceptance band"),
            STD_DEV_REASON,
            Verdict::graded((lo..=hi).contains(&sd), sd > MAX_ALTITUDE_ERROR_M),
        )
    };
    let mut claims = vec![
        Claim::new(
            "All 20 trajectories stay finite and within the declared state bounds (|theta| <= 45 deg, |h| <= 1000 m)",
            "20 of 20",
            format!("{bounded_small} of {n_small}"),
            "all bounded",
            report::EXACT,
            Verdict::of(bounded_small == n_small),
        ),
        pitch_claim("Terminal pitch of the N = 20 ensemble", s_pitch),
        spread_claim("The altitude spread is wide: boundedness is not uniform tracking", s_alt),
        pitch_claim("Terminal pitch of the N = 20 ensemble (ours with the start trimmed)", t_pitch),
        spread_claim("The altitude spread is wide (ours with the start trimmed)", t_alt),
        Claim::new(
            "N = 20 is a local sensitivity illustration, not a converged reliability estimate",
            "not converged",
            format!(
                "pass rate {:.3}, Wilson 95 % [{:.3}, {:.3}] at N = {n_small}; {:.4} [{:.4}, {:.4}] at N = {n_total}",
                small.pass_rate(),
                ws.0,
                ws.1,
                large.pass_rate(),
                wl.0,
                wl.1
            ),
            "the N = 20 interval is wider than 0.1",
            "none: the paper gives no number; an interval wider than 0.1 cannot tell a 0.9 from a 0.8 pass rate",
            Verdict::of(ws.1 - ws.0 > 0.1),
        ),
    ];
    if n_total >= 5 * n_small {
        let law = (n_small as f64 / n_total as f64).sqrt();
        claims.push(Claim::new(
            "(ours, SPEC 10) At large N the statistics converge",
            "not done in the paper",
            format!(
                "N = {n_total}: terminal altitude {:.2} +- {:.2} m, pitch {:.3} +- {:.3} deg (95 %); half-widths {:.2} and {:.2} x their N = {n_small} value (1/sqrt(n) law: {law:.2})",
                large.terminal_altitude_m.mean,
                half(&large.terminal_altitude_m),
                large.terminal_pitch_deg.mean,
                half(&large.terminal_pitch_deg),
                ratio_alt,
                ratio_pitch,
            ),
            "both half-widths at most twice the 1/sqrt(n) law",
            "ours (no paper number): a factor of two on the law allows for the sampling error of the N = 20 half-width itself",
            Verdict::of(ratio_alt <= 2.0 * law && ratio_pitch <= 2.0 * law),
        ));
    }
    claims.push(Claim::new(
        "(ours) The as-drawn failures are the start trim's, not the controller's",
        "not done in the paper",
        format!(
            "N = {n_total}: pass rate as drawn {:.4} [{:.4}, {:.4}], trimmed start {:.4} [{:.4}, {:.4}] (Wilson 95 %); {} trimmed runs fail, {untrimmable} cases could not be trimmed",
            large.pass_rate(),
            wl.0,
            wl.1,
            t_large.pass_rate(),
            wt.0,
            wt.1,
            t_large.n - t_large.passes,
        ),
        "the trimmed interval lies above the as-drawn one",
        "ours (no paper number): disjoint 95 % intervals",
        Verdict::of(wt.0 > wl.1),
    ));

    let body = body(ctx, &nominal, &weigh_off, &reference, [&as_drawn, &trimmed], &paired, untrimmable, start_offset_kg);
    let mut reruns: Vec<Rerun> = Vec::new();
    for e in [&as_drawn, &trimmed] {
        reruns.extend(e.first.iter().map(|o| Rerun { case: o.case.id.clone(), command: o.command.clone() }));
    }
    reruns.push(Rerun { case: reference.outcome.case.id.clone(), command: reference.outcome.command.clone() });
    [as_drawn.csv, trimmed.csv].into_iter().try_for_each(OutcomesCsv::finish)?;
    Ok(Summary {
        study: "dispersion".into(),
        title: "Local parameter dispersion, N = 20 and large N, as drawn and with the start trimmed (Figure 16)".into(),
        runs: 2 * n_total + 1,
        threads: ctx.threads,
        wall_time_s: 0.0,
        claims,
        body,
        figures,
        reruns,
        more_reruns: Some(format!(
            "The command lines of all {n_total} cases are in `dispersion/cases.csv` (as drawn) and \
             `dispersion/cases_trimmed.csv` (trimmed start), column `command`; case k is \
             `dispersion::case(k, {}, nominal)` (ChaCha8 seed {} stream k), trimmed by `trim::WeighOff::trim`.",
            ctx.seed, ctx.seed
        )),
    })
}

/// The report section: setup, the trim rule, both variants side by side.
#[allow(clippy::too_many_arguments)]
fn body(
    ctx: &Context,
    nominal: &[f64; 3],
    weigh_off: &WeighOff,
    reference: &Reduced,
    variants: [&Ensemble; 2],
    paired: &Paired,
    untrimmable: usize,
    start_offset_kg: f64,
) -> String {
    let n_total = variants[0].metrics.len();
    let n_small = variants[0].n_small;
    let mut md = format!(
        "Case k multiplies the nominal `airship.structural_mass` ({:.2} kg), `airship.pitch_inertia_scale` ({}) and \
         `airship.aero_area_scale` ({}) by three independent factors 1 + u, u ~ U[-0.05, 0.05], drawn from ChaCha8 \
         seeded with **{}** on stream k (`--seed`); variable-property-aware controller. The N = {n_small} ensemble is \
         cases 0..{}, the large one all {n_total}; the large one keeps per-run metrics and per-sample Welford statistics \
         only (no trajectory). Terminal statistics are over the runs that reached t_end with finite states.\n\n\
         Every case flies twice. **As drawn** (the paper's setup) it starts from the nominal start, at rest at 50 m \
         with empty tanks, so its static heaviness there is -0.33 kg plus its structural-mass change (+-69 kg at \
         +-5 %): heavy ships have no water to drain and sink, light ones rise above the reach of the 50 m suction \
         pipe. **Trimmed start**, each ship is first weighed off as an operator would (`tools/src/study/trim.rs`): \
         the family departs with a {:.0} kg water reserve (more than +5 % of the structure, {:.2} kg), paid for by \
         one gas fill for all (helium topped up at its density displacing ballonet air: helium {:.2} -> {:.3} kg, \
         ballonet reference air {:.2} -> {:.3} kg), and each ship loads the water into the middle tank (x = 0, no \
         pitch trim) that brings its static heaviness at the start to the nominal {:.4} kg: W = {:.0} kg + (m_o,nominal \
         - m_o), {:.1} to {:.1} kg over the ensemble. {untrimmable} of {n_total} cases could not be trimmed (water \
         below zero or above the middle tank). As the plant reports it at t = 0, the largest |H - H_nominal| of \
         a trimmed start is {:.2e} kg. The trimmed family's own nominal ship (reserve and gas fill, nothing dispersed; \
         `dispersion_trimmed_nominal`) {}: altitude error {:.3} m, pitch RMS {:.3} deg, final ballast {:.2} kg.\n\n",
        nominal[0],
        nominal[1],
        nominal[2],
        ctx.seed,
        n_small - 1,
        weigh_off.reserve_kg,
        HALF_WIDTH * nominal[0],
        weigh_off.nominal.helium_mass_kg,
        weigh_off.gas.helium_mass_kg,
        weigh_off.nominal.ballonet_air_mass_kg,
        weigh_off.gas.ballonet_air_mass_kg,
        weigh_off.target_heaviness_kg,
        weigh_off.reserve_kg,
        variants[1].distribution(|m| m.trim_water_kg).min,
        variants[1].distribution(|m| m.trim_water_kg).max,
        start_offset_kg,
        if reference.outcome.acceptance.pass { "passes" } else { "**fails**" },
        reference.outcome.acceptance.altitude_error_m,
        reference.outcome.acceptance.pitch_rms_deg,
        reference.outcome.acceptance.final_ballast_kg,
    );
    md.push_str(
        "| start | ensemble | runs | pass | bounded | pass rate (Wilson 95 %) | terminal altitude [m] mean +- s | terminal pitch [deg] mean +- s |\n\
         |---|---|---|---|---|---|---|---|\n",
    );
    for e in variants {
        for (n, r) in [(n_small, e.small()), (n_total, e.running)] {
            let w = r.wilson();
            md.push_str(&format!(
                "| {} | N = {n} | {n} | {} | {} | {:.4} [{:.4}, {:.4}] | {:.2} +- {:.2} | {:.3} +- {:.3} |\n",
                e.variant.label(),
                r.passes,
                e.bounded(n),
                r.pass_rate(),
                w.0,
                w.1,
                r.terminal_altitude_m.mean,
                r.terminal_altitude_m.std_dev(),
                r.terminal_pitch_deg.mean,
                r.terminal_pitch_deg.std_dev(),
            ));
        }
    }
    md.push_str(&format!(
        "\nDistributions over all {n_total} cases: median [P5, P95], and how many runs have the value (a run that \
         stopped early has no terminal state).\n\n| metric | as drawn | trimmed start |\n|---|---|---|\n"
    ));
    for m in &METRICS {
        let cell = |e: &Ensemble| {
            let d = e.distribution(m.pick);
            format!("{:.4} [{:.4}, {:.4}] ({} runs)", d.median, d.p5, d.p95, d.finite)
        };
        md.push_str(&format!("| {} [{}] | {} | {} |\n", m.label, m.unit, cell(variants[0]), cell(variants[1])));
    }
    md.push_str(&format!(
        "\nCase by case (N = {n_total}): both pass {}, only as drawn {}, only trimmed {}, neither {}.\n\n\
         Files: `dispersion/cases.csv` and `cases_trimmed.csv` (every case: factors, start heaviness, trim water, \
         metrics, rerun command), `band_n{n_small}.csv`, `band_n{n_total}.csv`, `band_trimmed_n{n_small}.csv`, \
         `band_trimmed_n{n_total}.csv` (per-sample mean, standard deviation, min, max), `convergence.csv` and \
         `convergence_trimmed.csv` (running estimates and intervals by n), `distributions.csv`, `pass_by_mass.csv`, \
         `results.json`.\n",
        paired.both_pass, paired.only_as_drawn_passes, paired.only_trimmed_passes, paired.neither_passes,
    ));
    md
}

/// The nominal values of the dispersed parameters.
fn nominal_values(systems: &Systems) -> Result<[f64; 3]> {
    Ok(airship_cosim::dispersion::nominal(systems.simulation(Controller::Vpa))?)
}

/// The nominal run's value of `component.variable`.
fn nominal_of(systems: &Systems, name: &str) -> Result<f64> {
    let (component, variable) = name.split_once('.').expect("component.variable");
    systems.nominal(Controller::Vpa, component, variable)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::trim::{GasFill, BALLONET_AIR, HELIUM, MIDDLE_TANK};

    #[test]
    fn seeded_draws_are_reproducible_independent_and_within_5_percent() {
        assert_eq!(draw(DEFAULT_SEED, 7), draw(DEFAULT_SEED, 7));
        assert_ne!(draw(DEFAULT_SEED, 7), draw(DEFAULT_SEED, 8));
        assert_ne!(draw(DEFAULT_SEED, 7), draw(DEFAULT_SEED + 1, 7));
        let mut moments = [Welford::default(); 3];
        for k in 0..5000 {
            let f = draw(DEFAULT_SEED, k);
            for i in 0..3 {
                assert!((f[i] - 1.0).abs() <= HALF_WIDTH, "case {k} factor {i} = {}", f[i]);
                moments[i].push(f[i]);
            }
        }
        // U[-a, a]: mean 0, variance a^2/3; 5000 draws: standard error of the mean 0.0004
        for m in &moments {
            assert!((m.mean - 1.0).abs() < 0.002, "mean {}", m.mean);
            assert!((m.variance() / (HALF_WIDTH * HALF_WIDTH / 3.0) - 1.0).abs() < 0.06, "variance {}", m.variance());
        }
        // the three factors of a case are independent: sample correlation near zero
        let (mut sxy, mut sx, mut sy, mut sxx, mut syy) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for k in 0..5000 {
            let f = draw(DEFAULT_SEED, k);
            let (x, y) = (f[0] - 1.0, f[2] - 1.0);
            (sx, sy, sxy, sxx, syy) = (sx + x, sy + y, sxy + x * y, sxx + x * x, syy + y * y);
        }
        let n = 5000.0;
        let r = (sxy / n - sx * sy / n / n) / ((sxx / n - (sx / n).powi(2)) * (syy / n - (sy / n).powi(2))).sqrt();
        assert!(r.abs() < 0.05, "correlation {r}");
    }

    #[test]
    fn cases_scale_the_nominal_values_and_record_their_seed() {
        let nominal = [1383.31, 1.0, 1.0];
        let c = case(3, 42, &nominal);
        assert_eq!(c.id, "dispersion_0003");
        assert_eq!(c.seed, Some(CaseSeed { seed: 42, stream: 3 }));
        let f = draw(42, 3);
        for (i, p) in c.parameters.iter().enumerate() {
            let (name, value) = p.split_once('=').unwrap();
            assert_eq!(name, DISPERSED[i]);
            // the printed value reads back to the very f64 the case uses
            assert_eq!(value.parse::<f64>().unwrap(), nominal[i] * f[i]);
        }
    }

    #[test]
    fn trimmed_cases_fly_the_same_draw_weighed_off_to_the_nominal_heaviness() {
        let (w, nominal) = (WeighOff::new(NominalStart::packaged(), RESERVE_KG).unwrap(), [1383.31, 1.0, 1.0]);
        for k in [0, 5, 19, 1234] {
            let (trimmed, trim) = trimmed_case(k, DEFAULT_SEED, &nominal, &w);
            let drawn = case(k, DEFAULT_SEED, &nominal);
            assert_eq!(trimmed.id, format!("dispersion_trimmed_{k:04}"));
            assert_eq!(trimmed.seed, drawn.seed);
            // the dispersed values first, unchanged, then the gas fill and the middle tank
            assert_eq!(trimmed.parameters[..3], drawn.parameters[..]);
            let value = |name: &str| -> f64 {
                let p = trimmed.parameters.iter().find(|p| p.starts_with(&format!("{name}="))).unwrap();
                p.split_once('=').unwrap().1.parse().unwrap()
            };
            let mass = value(DISPERSED[0]);
            let gas = GasFill { helium_mass_kg: value(HELIUM), ballonet_air_mass_kg: value(BALLONET_AIR) };
            let volumes = [0.0, value(MIDDLE_TANK), 0.0];
            // every +-5 % case is trimmable, and what the overrides say starts at the target
            assert!(trim.trimmable, "case {k}");
            let heaviness = w.nominal.heaviness_kg(mass, &gas, volumes);
            assert!((heaviness - w.target_heaviness_kg).abs() < 1e-9, "case {k}: {heaviness}");
        }
    }

    #[test]
    fn the_paper_comparisons_use_the_sampling_intervals_of_20_runs() {
        // two N = 20 samples of standard deviation 2.15: 1.96 sqrt(2 * 2.15^2 / 20) = 1.3326
        let mut w = Welford::default();
        // 20 values of standard deviation 2.15: +-a alternately, a = 2.15 sqrt(19/20)
        let a = 2.15 * (19.0f64 / 20.0).sqrt();
        (0..20).for_each(|k| w.push(12.0 + if k % 2 == 0 { a } else { -a }));
        assert!((w.std_dev() - 2.15).abs() < 1e-12);
        assert!((paper_mean_tolerance(2.15, &w) - Z_95 * (2.0 * 2.15f64.powi(2) / 20.0).sqrt()).abs() < 1e-12);
        assert!((paper_mean_tolerance(2.15, &w) - 1.3326).abs() < 1e-4);
        // the chi-square interval of 85 m from 20 runs: 0.7605 and 1.4605 times it
        let (lo, hi) = paper_std_dev_interval(85.0);
        assert!((lo / 85.0 - 0.7605).abs() < 1e-4 && (hi / 85.0 - 1.4605).abs() < 1e-4, "{lo} {hi}");
    }
}
