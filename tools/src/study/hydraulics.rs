//! Transient line inertance versus quasi-static hydraulics under the same aggressive
//! manoeuvre (paper Figure 13, section 4.2.3).
//!
//! The aggressive manoeuvre (ours; the paper does not define it): the pump and valve
//! servos 3.3 times faster than nominal (gamma = 0.3: T_c,p = 0.03 s, T_c,v = 0.045 s), so
//! the drain flows follow the controller's commands with steeper dQ/dt, which the reduced
//! line inertance F = rho L_eff dQ/dt turns into force; and the cargo released at 19 kg/s
//! instead of 15 kg/s, so the intake must follow a faster unloading, just inside the pump's
//! rated 0.02 m^3/s (20.5 kg/s). The two runs differ only in `sbs.line_model`.

use anyhow::Result;

use super::cases::{self, Case, Controller, Outcome};
use super::report::{self, yes_no, Claim, Summary, Verdict};
use super::spectrum::amplitude_spectrum;
use super::Context;
use airship_cosim::metrics::{Acceptance, TARGET_ALTITUDE_M, TARGET_PITCH_DEG};
use airship_cosim::Flight;
use crate::mission::{self, PaperRow};
use crate::plot::{Chart, Sheet, Stroke, BLUE, GREY, ORANGE};

pub const AGGRESSIVE_GAMMA: f64 = 0.3;
pub const AGGRESSIVE_CARGO_RELEASE_KG_S: f64 = 19.0;
/// `sbs.line_model`: 0 transient (reduced line inertance), 1 quasi-static (no line force).
const LINE_MODELS: [(i32, &str, &str); 2] = [(0, "transient", "transient hydraulic"), (1, "quasi_static", "quasi-static")];

const PAPER_TRANSIENT: PaperRow = PaperRow {
    altitude_error_m: 2.954,
    pitch_rms_deg: 0.149,
    saturation_fraction: 0.0,
    residual_p95: 0.00715,
    residual_max: 1.124,
    residual_max_time_s: 150.2,
};
/// The paper gives no time for the quasi-static residual maximum.
const PAPER_QUASI_STATIC: PaperRow = PaperRow {
    altitude_error_m: 4.576,
    pitch_rms_deg: 0.204,
    saturation_fraction: 0.0,
    residual_p95: 0.00736,
    residual_max: 0.00991,
    residual_max_time_s: f64::NAN,
};

const KEEP: [&str; 5] = ["airship.altitude", "airship.pitch", "airship.q", "sbs.line_force_z", "sbs.line_moment_y"];
/// A pitch discrepancy the pitch panel resolves (deg): the models "differ measurably" above it.
const DISCERNIBLE_PITCH_DEG: f64 = 0.05;

/// The claim that `acceptance`'s run passes Table 5, beside the paper's numbers.
fn passes(claim: &str, paper: &str, acceptance: &Acceptance) -> Claim {
    let a = acceptance;
    Claim::new(
        claim,
        paper,
        format!("{}: {:.3} m, {:.3} deg, saturation {:.3}", yes_no(a.pass), a.altitude_error_m, a.pitch_rms_deg, a.saturation_fraction),
        "passes Table 5",
        report::EXACT,
        Verdict::of(a.pass),
    )
}

pub fn run(ctx: &Context) -> Result<Summary> {
    let systems = ctx.systems();
    let cases: Vec<Case> = LINE_MODELS
        .iter()
        .map(|&(model, id, _)| {
            Case::new(
                id,
                Controller::Vpa,
                vec![
                    cases::parameter("sbs.gamma", AGGRESSIVE_GAMMA),
                    cases::parameter("airship.cargo_release_rate", AGGRESSIVE_CARGO_RELEASE_KG_S),
                    cases::parameter("sbs.line_model", model),
                ],
            )
        })
        .collect();
    let bar = cases::progress("hydraulics", cases.len());
    let flights: Vec<(Outcome, Flight)> =
        cases::fly(systems, &cases, &KEEP, None, &bar, |case, f| Ok((Outcome::of(systems, &ctx.dir, case, &f), f)))?;
    let (transient, quasi) = (&flights[0], &flights[1]);
    let outcomes: Vec<Outcome> = flights.iter().map(|(o, _)| o.clone()).collect();

    let traces: Vec<(&str, &Flight)> = flights.iter().map(|(o, f)| (o.case.id.as_str(), f)).collect();
    cases::write_traces_csv(&ctx.dir.join("traces.csv"), &traces, &KEEP)?;
    let comparison = Comparison::of(&transient.1, &quasi.1);
    cases::write_outcomes_csv(
        &ctx.dir.join("cases.csv"),
        &outcomes,
        &[("peak_abs_line_force_n", flights.iter().map(|(_, f)| cases::peak_abs(f, "sbs.line_force_z")).collect())],
    )?;
    ctx.json("results.json", &serde_json::json!({ "cases": outcomes, "comparison": comparison }))?;
    let figures = vec![
        ctx.figure(&figure_13(&transient.1, &quasi.1, &comparison), "fig13_hydraulics", "Figure 13: transient-hydraulic (blue, solid) versus quasi-static (orange, dashed) under the same aggressive manoeuvre: (a) altitude, (b) descent detail, (c) pitch, (d) pitch discrepancy, (e) pitch-rate spectrum, (f) cumulative |pitch discrepancy|; targets grey dashed.")?,
        ctx.figure(&line_load(&transient.1), "fig13_line_load", "Reduced line-inertance load of the transient-hydraulic run (zero by definition in the quasi-static one): vertical force (whole mission, descent detail) and pitch moment (whole mission, climb-start detail).")?,
    ];

    let (at, aq) = (&transient.0.acceptance, &quasi.0.acceptance);
    let table = mission::acceptance_table(&[
        ("transient (line_model 0)", at, Some(&PAPER_TRANSIENT)),
        ("quasi-static (line_model 1)", aq, Some(&PAPER_QUASI_STATIC)),
    ]);
    let claims = vec![
        passes("The aggressive transient-hydraulic case passes", "2.954 m, 0.149 deg, saturation 0", at),
        passes("The aggressive quasi-static case passes", "4.576 m, 0.204 deg, saturation 0", aq),
        report::lower_in_both(
            "The transient-hydraulic run has the lower terminal errors",
            ("transient", "quasi-static"),
            [at, aq],
            [&PAPER_TRANSIENT, &PAPER_QUASI_STATIC],
        ),
        Claim::new(
            "The hydraulic model matters at flight level (model-level sensitivity, Figure 13d/f)",
            "visible pitch discrepancy (values not given)",
            format!(
                "max |dtheta| {:.3} deg at {:.1} s, integral |dtheta| {:.1} deg s, peak line force {:.2} kN",
                comparison.max_abs_pitch_discrepancy_deg, comparison.max_discrepancy_time_s, comparison.cumulative_abs_discrepancy_deg_s, comparison.peak_line_force_n / 1e3
            ),
            "max |dtheta| >= 0.05 deg",
            "none: the paper gives no number; 0.05 deg is what the pitch panel resolves",
            Verdict::of(comparison.max_abs_pitch_discrepancy_deg >= DISCERNIBLE_PITCH_DEG),
        ),
    ];
    let body = format!(
        "Manoeuvre (ours, the paper does not define it): `sbs.gamma = {AGGRESSIVE_GAMMA}` (pump and valve \
         servos 3.3 times faster: steeper drain-flow changes, which the line inertance turns into force) and \
         `airship.cargo_release_rate = {AGGRESSIVE_CARGO_RELEASE_KG_S}` kg/s instead of 15 (the intake must follow a \
         faster unloading, just inside the pump's rated 20.5 kg/s); variable-property-aware controller. \
         The two runs differ only in `sbs.line_model` (0 transient, 1 quasi-static).\n\n```text\n{table}```\n\n\
         Pitch discrepancy theta_transient - theta_quasi-static: max |.| {:.4} deg at {:.1} s, RMS {:.4} deg, \
         integral of |.| {:.2} deg s; altitude discrepancy max |.| {:.3} m. Peak |line force z| {:.3} kN at {:.1} s \
         (transient run). Traces: `hydraulics/traces.csv`.\n",
        comparison.max_abs_pitch_discrepancy_deg,
        comparison.max_discrepancy_time_s,
        comparison.rms_pitch_discrepancy_deg,
        comparison.cumulative_abs_discrepancy_deg_s,
        comparison.max_abs_altitude_discrepancy_m,
        comparison.peak_line_force_n / 1e3,
        comparison.peak_line_force_time_s,
    );
    Ok(Summary::of_outcomes(
        "hydraulics",
        "Transient-hydraulic versus quasi-static (Figure 13)",
        ctx.threads,
        &outcomes,
        claims,
        body,
        figures,
    ))
}

/// The transient-minus-quasi-static discrepancy on the common samples.
#[derive(serde::Serialize)]
struct Comparison {
    /// (t, theta_T - theta_QS) [deg].
    #[serde(skip)]
    pitch_discrepancy_deg: Vec<(f64, f64)>,
    /// (t, integral of |theta_T - theta_QS| dt) [deg s], rectangle rule on the 10 Hz record.
    #[serde(skip)]
    cumulative_deg_s: Vec<(f64, f64)>,
    max_abs_pitch_discrepancy_deg: f64,
    max_discrepancy_time_s: f64,
    rms_pitch_discrepancy_deg: f64,
    cumulative_abs_discrepancy_deg_s: f64,
    max_abs_altitude_discrepancy_m: f64,
    peak_line_force_n: f64,
    peak_line_force_time_s: f64,
}

impl Comparison {
    fn of(transient: &Flight, quasi: &Flight) -> Comparison {
        let (t, q) = (&transient.columns, &quasi.columns);
        let n = t.time_s.len().min(q.time_s.len());
        let (pt, pq) = (t.get("airship.pitch"), q.get("airship.pitch"));
        let (ht, hq) = (t.get("airship.altitude"), q.get("airship.altitude"));
        let pitch_discrepancy_deg: Vec<(f64, f64)> = (0..n).map(|k| (t.time_s[k], (pt[k] - pq[k]).to_degrees())).collect();
        let mut integral = 0.0;
        let cumulative_deg_s: Vec<(f64, f64)> = pitch_discrepancy_deg
            .iter()
            .enumerate()
            .map(|(k, &(time, d))| {
                if k > 0 {
                    integral += d.abs() * (time - pitch_discrepancy_deg[k - 1].0);
                }
                (time, integral)
            })
            .collect();
        let (max_time, max_abs) = pitch_discrepancy_deg.iter().fold((0.0, 0.0), |m, &(time, d)| if d.abs() > m.1 { (time, d.abs()) } else { m });
        let rms = (pitch_discrepancy_deg.iter().map(|p| p.1 * p.1).sum::<f64>() / n.max(1) as f64).sqrt();
        let force = t.get("sbs.line_force_z");
        let k_peak = (0..force.len()).max_by(|&a, &b| force[a].abs().total_cmp(&force[b].abs())).unwrap_or(0);
        Comparison {
            max_abs_pitch_discrepancy_deg: max_abs,
            max_discrepancy_time_s: max_time,
            rms_pitch_discrepancy_deg: rms,
            cumulative_abs_discrepancy_deg_s: integral,
            max_abs_altitude_discrepancy_m: (0..n).map(|k| (ht[k] - hq[k]).abs()).fold(0.0, f64::max),
            peak_line_force_n: force.get(k_peak).map_or(0.0, |f| f.abs()),
            peak_line_force_time_s: t.time_s.get(k_peak).copied().unwrap_or(f64::NAN),
            pitch_discrepancy_deg,
            cumulative_deg_s,
        }
    }
}

/// End of the descent detail: 30 s after the hover is reached (phase 2), or 150 s.
fn descent_window_s(flight: &Flight) -> f64 {
    cases::phase_starts(flight).iter().find(|(p, _)| *p == 2).map_or(150.0, |(_, t)| t + 30.0)
}

fn figure_13(transient: &Flight, quasi: &Flight, comparison: &Comparison) -> Sheet {
    let both = |chart: Chart, column: &str, scale: f64| {
        chart
            .line("transient hydraulic", cases::series(transient, column, scale), BLUE, Stroke::Solid)
            .line("quasi-static", cases::series(quasi, column, scale), ORANGE, Stroke::Dashed)
    };
    let deg = 1f64.to_degrees();
    let phases = cases::phase_starts(transient);
    let spectrum = |f: &Flight| {
        let q: Vec<f64> = f.columns.get("airship.q").iter().map(|v| v.to_degrees()).collect();
        // the zero bin has no amplitude (mean removed) and cannot go on a log axis
        amplitude_spectrum(&q, cases::RECORD_INTERVAL_S).into_iter().skip(1).map(|(f, a)| (f, a.max(1e-9))).collect::<Vec<_>>()
    };
    let end = descent_window_s(transient);
    Sheet::new(
        vec![
            cases::mark_phases(both(Chart::new("(a) altitude", "time [s]", "altitude h [m]"), "airship.altitude", 1.0), &phases)
                .target("target 167 m", TARGET_ALTITUDE_M, GREY),
            both(Chart::new("(b) descent detail", "time [s]", "altitude h [m]"), "airship.altitude", 1.0)
                .target("hover 3 m", 3.0, GREY)
                .x_range(0.0, end),
            cases::mark_phases(both(Chart::new("(c) pitch", "time [s]", "pitch theta [deg]"), "airship.pitch", deg), &phases)
                .target("target 12 deg", TARGET_PITCH_DEG, GREY),
            Chart::new("(d) pitch discrepancy", "time [s]", "theta_transient - theta_quasi-static [deg]")
                .line("transient - quasi-static", comparison.pitch_discrepancy_deg.clone(), BLUE, Stroke::Solid)
                .target("zero", 0.0, GREY),
            Chart::new("(e) pitch-rate spectrum (10 Hz log)", "frequency [Hz]", "amplitude of q [deg/s]")
                .line("transient hydraulic", spectrum(transient), BLUE, Stroke::Solid)
                .line("quasi-static", spectrum(quasi), ORANGE, Stroke::Dashed)
                .log_x()
                .log_y(),
            Chart::new("(f) cumulative absolute pitch discrepancy", "time [s]", "integral |d theta| dt [deg s]")
                .line("transient vs quasi-static", comparison.cumulative_deg_s.clone(), BLUE, Stroke::Solid),
        ],
        2,
    )
}

fn line_load(transient: &Flight) -> Sheet {
    let end = descent_window_s(transient);
    let force = cases::series(transient, "sbs.line_force_z", 1e-3);
    let moment = cases::series(transient, "sbs.line_moment_y", 1e-3);
    let phases = cases::phase_starts(transient);
    let climb = phases.iter().find(|(p, _)| *p == 4).map_or(0.0, |(_, t)| *t).max(10.0);
    Sheet::new(
        vec![
            cases::mark_phases(Chart::new("line force, whole mission", "time [s]", "line force z [kN]"), &phases)
                .line("transient hydraulic", force.clone(), BLUE, Stroke::Solid),
            Chart::new("line force, descent detail", "time [s]", "line force z [kN]")
                .line("transient hydraulic", force, BLUE, Stroke::Solid)
                .x_range(0.0, end),
            cases::mark_phases(Chart::new("line pitch moment, whole mission", "time [s]", "line moment y [kN m]"), &phases)
                .line("transient hydraulic", moment.clone(), BLUE, Stroke::Solid),
            Chart::new("line pitch moment, climb-start detail", "time [s]", "line moment y [kN m]")
                .line("transient hydraulic", moment, BLUE, Stroke::Solid)
                .x_range(climb - 10.0, climb + 60.0),
        ],
        2,
    )
}
