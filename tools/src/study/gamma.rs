//! Actuator time-constant sweep (paper Figure 15, section 4.2.4): `sbs.gamma` scales the
//! pump and valve servo time constants T_c,p = 0.10 s and T_c,v = 0.15 s together,
//! gamma = 1.0, 1.1, ..., 3.0, 21 independent runs with the variable-property-aware
//! controller.

use anyhow::Result;

use super::cases::{self, Case, Controller, Outcome};
use super::report::{self, Claim, Summary, Verdict};
use super::Context;
use airship_cosim::metrics::{MAX_ALTITUDE_ERROR_M, MAX_PITCH_RMS_DEG, MAX_SATURATION_FRACTION, TARGET_ALTITUDE_M, TARGET_PITCH_DEG};
use airship_cosim::Flight;
use crate::plot::{viridis, Chart, Shape, Sheet, Stroke, BLUE, GREY, RED};

/// gamma_k = (10 + k) / 10, k = 0..=20: exact decimals, so the rerun commands read 1.1, not 1.1000000000000001.
pub fn gammas() -> Vec<f64> {
    (0..=20).map(|k| f64::from(10 + k) / 10.0).collect()
}

pub fn run(ctx: &Context) -> Result<Summary> {
    let systems = ctx.systems();
    let gammas = gammas();
    let cases: Vec<Case> =
        gammas.iter().map(|&g| Case::new(format!("gamma_{g:.1}"), Controller::Vpa, vec![cases::parameter("sbs.gamma", g)])).collect();
    let bar = cases::progress("gamma", cases.len());
    let flights: Vec<(Outcome, Flight)> =
        cases::fly(systems, &cases, &[], None, &bar, |case, f| Ok((Outcome::of(systems, &ctx.dir, case, &f), f)))?;
    let outcomes: Vec<Outcome> = flights.iter().map(|(o, _)| o.clone()).collect();
    cases::write_outcomes_csv(&ctx.dir.join("cases.csv"), &outcomes, &[("gamma", gammas.clone())])?;
    ctx.json("results.json", &serde_json::json!({ "gamma": gammas, "cases": outcomes }))?;
    let traces: Vec<(&str, &Flight)> = flights.iter().map(|(o, f)| (o.case.id.as_str(), f)).collect();
    cases::write_traces_csv(&ctx.dir.join("traces.csv"), &traces, &["airship.altitude", "airship.pitch"])?;
    let figures = vec![ctx.figure(
        &figure_15(&gammas, &flights),
        "fig15_gamma",
        "Figure 15: actuator time-constant sweep, gamma = 1.0..3.0 (colour, dark = 1.0, yellow = 3.0): altitude and pitch histories with the 167 m and 12 deg targets (grey dashed), and per run the steady-climb pitch RMS, final-altitude error and saturation fraction with their Table 5 limits (red dashed), and each run's pitch minus the gamma = 1.0 run's (the histories nearly coincide).",
    )?];

    let passed = outcomes.iter().filter(|o| o.acceptance.pass).count();
    let worst = |f: fn(&Outcome) -> f64| outcomes.iter().map(f).fold(f64::NEG_INFINITY, f64::max);
    let worst_rms = worst(|o| o.acceptance.pitch_rms_deg);
    let worst_altitude = worst(|o| o.acceptance.altitude_error_m);
    let worst_saturation = worst(|o| o.acceptance.saturation_fraction);
    let rms: Vec<f64> = outcomes.iter().map(|o| o.acceptance.pitch_rms_deg).collect();
    let monotonic = rms.windows(2).all(|w| w[1] >= w[0]) || rms.windows(2).all(|w| w[1] <= w[0]);
    let largest_passing = gammas.iter().zip(&outcomes).filter(|(_, o)| o.acceptance.pass).map(|(g, _)| *g).fold(f64::NAN, f64::max);
    let claims = vec![
        Claim::new("All 21 actuator-time-constant cases pass", "21 of 21", format!("{passed} of {}", outcomes.len()), "all pass", report::EXACT, Verdict::of(passed == outcomes.len())),
        Claim::new(
            "The worst pitch RMS over the sweep stays within the 1 deg limit",
            "0.315 deg",
            format!("{worst_rms:.3} deg"),
            "worst <= 1 deg",
            "none: the claim is the Table 5 bound, not the paper's number",
            Verdict::of(worst_rms <= MAX_PITCH_RMS_DEG),
        ),
        Claim::new(
            "The worst final-altitude error stays within the 5 m limit",
            "2.985 m",
            format!("{worst_altitude:.3} m"),
            "worst <= 5 m",
            "none: the claim is the Table 5 bound, not the paper's number",
            Verdict::of(worst_altitude <= MAX_ALTITUDE_ERROR_M),
        ),
        Claim::new(
            "No capacity-saturation sample is logged in the sweep",
            "0",
            format!("largest saturation fraction {worst_saturation:.4}"),
            "every fraction zero",
            "none: the paper logs no saturated sample, and one sample is a difference",
            Verdict::of(worst_saturation == 0.0),
        ),
        Claim::new(
            "The RMS varies non-monotonically with gamma (actuator lag is not the only error source)",
            "non-monotonic",
            if monotonic { "monotonic".into() } else { "non-monotonic".into() },
            "not monotonic",
            report::EXACT,
            Verdict::of(!monotonic),
        ),
    ];
    let mut table = String::from(
        "| gamma | pass | altitude error [m] | pitch RMS climb+300 s [deg] | last 300 s [deg] | phase 4 [deg] | saturation fraction | settling after climb |\n|---|---|---|---|---|---|---|---|\n",
    );
    for (g, o) in gammas.iter().zip(&outcomes) {
        let a = &o.acceptance;
        table.push_str(&format!(
            "| {g:.1} | {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.4} | {} |\n",
            a.pass,
            a.altitude_error_m,
            a.pitch_rms_deg,
            a.pitch_rms_last_300s_deg,
            a.pitch_rms_phase4_deg,
            a.saturation_fraction,
            cases::seconds(o.acceptance.settling_after_climb_s)
        ));
    }
    let body = format!(
        "`sbs.gamma` = 1.0, 1.1, ..., 3.0 (pump and valve servo time constants scaled together), \
         variable-property-aware controller, 21 independent runs. Largest passing factor: {largest_passing:.1}.\n\n{table}\n\
         Traces: `gamma/traces.csv`.\n"
    );
    Ok(Summary::of_outcomes(
        "gamma",
        "Actuator time-constant sweep (Figure 15)",
        ctx.threads,
        &outcomes,
        claims,
        body,
        figures,
    ))
}

fn figure_15(gammas: &[f64], flights: &[(Outcome, Flight)]) -> Sheet {
    let deg = 1f64.to_degrees();
    let (lo, hi) = (gammas[0], gammas[gammas.len() - 1]);
    let mut altitude = Chart::new("(a) altitude", "time [s]", "altitude h [m]");
    let mut pitch = Chart::new("(b) pitch", "time [s]", "pitch theta [deg]");
    let mut difference = Chart::new("(f) pitch difference from the gamma = 1.0 run", "time [s]", "theta - theta(gamma = 1.0) [deg]");
    let reference = cases::series(&flights[0].1, "airship.pitch", deg);
    for (g, (_, f)) in gammas.iter().zip(flights) {
        let colour = viridis((g - lo) / (hi - lo));
        // a legend entry every 0.5
        let label = if ((g * 10.0).round() as i64) % 5 == 0 { format!("gamma {g:.1}") } else { String::new() };
        let theta = cases::series(f, "airship.pitch", deg);
        let delta = theta.iter().zip(&reference).map(|(a, b)| (a.0, a.1 - b.1)).collect();
        altitude = altitude.line(label.clone(), cases::series(f, "airship.altitude", 1.0), colour, Stroke::Solid);
        pitch = pitch.line(label.clone(), theta, colour, Stroke::Solid);
        difference = difference.line(label, delta, colour, Stroke::Solid);
    }
    let altitude = altitude.target("target 167 m", TARGET_ALTITUDE_M, GREY);
    let pitch = pitch.target("target 12 deg", TARGET_PITCH_DEG, GREY);
    // log y where the values can sit far below their limit, so both stay readable
    let per_run = |title: &str, y: &str, metric: fn(&Outcome) -> f64, limit: (&str, f64), log: bool| {
        let points: Vec<(f64, f64)> = gammas.iter().zip(flights).map(|(&g, (o, _))| (g, metric(o))).collect();
        let chart = Chart::new(title, "time-constant factor gamma [-]", y)
            .line("", points.clone(), BLUE, Stroke::Solid)
            .markers("independent run", points.clone(), BLUE, Shape::Circle)
            .target(limit.0, limit.1, RED);
        if log && points.iter().all(|p| p.1 > 0.0) { chart.log_y() } else { chart }
    };
    Sheet::new(
        vec![
            altitude,
            pitch,
            per_run("(c) steady-climb pitch RMS error", "pitch RMS [deg]", |o| o.acceptance.pitch_rms_deg, ("1 deg limit", MAX_PITCH_RMS_DEG), true),
            per_run("(d) final-altitude error", "|h_end - 167 m| [m]", |o| o.acceptance.altitude_error_m, ("5 m limit", MAX_ALTITUDE_ERROR_M), true),
            per_run(
                "(e) capacity-saturation fraction",
                "saturated samples [-]",
                |o| o.acceptance.saturation_fraction,
                ("10 % limit", MAX_SATURATION_FRACTION),
                false,
            ),
            difference,
        ],
        2,
    )
}
