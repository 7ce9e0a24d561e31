//! Structural pitch-inertia sweep, both controllers (paper Figure 14, section 4.2.3):
//! `airship.pitch_inertia_scale` at 0.70, 0.85, 1.00, 1.15, 1.30 times nominal, everything
//! else identical; the frozen controller keeps its 6.674e5 kg m^2 in every run.

use anyhow::Result;

use super::cases::{self, Case, Controller, Outcome};
use super::report::{self, Claim, Kind, Summary, Verdict, EFFECT_SIZE};
use airship_cosim::stats::{spread, spread_of};
use super::Context;
use airship_cosim::metrics::{SETTLING_BAND_DEG, TARGET_PITCH_DEG};
use airship_cosim::Flight;
use crate::plot::{Chart, Shape, Sheet, Stroke, BLUE, CYCLE, GREY, ORANGE};

pub const SCALES: [f64; 5] = [0.7, 0.85, 1.0, 1.15, 1.3];

/// One controller's sweep, point by point in `SCALES` order.
#[derive(serde::Serialize)]
struct Sweep {
    controller: Controller,
    pitch_rms_deg: Vec<f64>,
    settling_after_climb_s: Vec<Option<f64>>,
    pass: Vec<bool>,
    /// Sensitivity spread: max - min over the sweep.
    rms_spread_deg: f64,
    settling_spread_s: Option<f64>,
    worst_rms_deg: f64,
}

impl Sweep {
    fn of(controller: Controller, outcomes: &[Outcome]) -> Sweep {
        let mine: Vec<&Outcome> = outcomes.iter().filter(|o| o.case.controller == controller).collect();
        let pitch_rms_deg: Vec<f64> = mine.iter().map(|o| o.acceptance.pitch_rms_deg).collect();
        let settling_after_climb_s: Vec<Option<f64>> = mine.iter().map(|o| o.acceptance.settling_after_climb_s).collect();
        Sweep {
            controller,
            rms_spread_deg: spread(&pitch_rms_deg),
            settling_spread_s: spread_of(&settling_after_climb_s),
            worst_rms_deg: pitch_rms_deg.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            pass: mine.iter().map(|o| o.acceptance.pass).collect(),
            pitch_rms_deg,
            settling_after_climb_s,
        }
    }

    fn range(&self) -> String {
        let lo = self.pitch_rms_deg.iter().copied().fold(f64::INFINITY, f64::min);
        format!("{lo:.4}-{:.4} deg (spread {:.4})", self.worst_rms_deg, self.rms_spread_deg)
    }
}

fn case_id(c: Controller, scale: f64) -> String {
    format!("{}_inertia_{scale:.2}", c.short())
}

pub fn run(ctx: &Context) -> Result<Summary> {
    let systems = ctx.systems();
    let cases: Vec<Case> = Controller::BOTH
        .iter()
        .flat_map(|&c| SCALES.iter().map(move |&s| Case::new(case_id(c, s), c, vec![cases::parameter("airship.pitch_inertia_scale", s)])))
        .collect();
    let bar = cases::progress("inertia", cases.len());
    let flights: Vec<(Outcome, Flight)> =
        cases::fly(systems, &cases, &[], None, &bar, |case, f| Ok((Outcome::of(systems, &ctx.dir, case, &f), f)))?;
    let outcomes: Vec<Outcome> = flights.iter().map(|(o, _)| o.clone()).collect();
    let (vpa, frozen) = (Sweep::of(Controller::Vpa, &outcomes), Sweep::of(Controller::Frozen, &outcomes));
    cases::write_outcomes_csv(&ctx.dir.join("cases.csv"), &outcomes, &[])?;
    ctx.json("results.json", &serde_json::json!({ "scales": SCALES, "sweeps": [&vpa, &frozen], "cases": &outcomes }))?;
    let traces: Vec<(&str, &Flight)> = flights.iter().map(|(o, f)| (o.case.id.as_str(), f)).collect();
    cases::write_traces_csv(&ctx.dir.join("traces.csv"), &traces, &["airship.altitude", "airship.pitch", "controller.mission_phase"])?;

    let top = SCALES.len() - 1;
    let detail: Vec<(&Outcome, &Flight)> =
        flights.iter().filter(|(o, _)| o.case.id == case_id(o.case.controller, SCALES[top])).map(|(o, f)| (o, f)).collect();
    let figures = vec![ctx.figure(
        &figure_14(&vpa, &frozen, &detail),
        "fig14_inertia",
        "Figure 14: variable-property-aware (blue, solid, circles) versus frozen-inertia (orange, dashed, open circles) over the pitch-inertia sweep: (a) steady-climb pitch RMS, (b) sustained settling time after the climb start, (c) |pitch error| at 1.30 x nominal with the 0.5 deg band and the settling times, (d) joint-benefit map (positive = variable-property-aware better).",
    )?];

    let all_pass = vpa.pass.iter().chain(&frozen.pass).filter(|p| **p).count();
    let rms_at = |s: &Sweep, k: usize| s.pitch_rms_deg[k];
    // change of the vpa value relative to the frozen one, % (negative: vpa lower)
    let relative = |v: f64, f: f64| 100.0 * (v - f) / f;
    let change_top = relative(rms_at(&vpa, top), rms_at(&frozen, top));
    let settle_gain_top = frozen.settling_after_climb_s[top].zip(vpa.settling_after_climb_s[top]).map(|(f, v)| f - v);
    let vpa_lower: Vec<String> =
        (0..SCALES.len()).filter(|&k| rms_at(&vpa, k) < rms_at(&frozen, k)).map(|k| format!("{:.2}", SCALES[k])).collect();
    let worst_change = relative(vpa.worst_rms_deg, frozen.worst_rms_deg);
    let nominal = SCALES.iter().position(|&s| s == 1.0).expect("1.0 is a sweep point");
    // the paper's effects (Figure 14): vpa relative to frozen, %, and frozen - vpa settling, s
    let reduction = |v: f64, f: f64| 100.0 * (v - f) / f;
    let effect = |claim: &str, paper: &str, ours: String, values: (f64, f64), unit: &str| {
        Claim::numeric(claim, paper, ours, values, unit, Kind::Effect, &EFFECT_SIZE)
    };
    // only vpa settling is earlier in direction, with no size to compare
    let settles_earlier = |mut claim: Claim| {
        if vpa.settling_after_climb_s[top].is_some() && frozen.settling_after_climb_s[top].is_none() {
            claim.verdict = Verdict::Partly;
        }
        claim
    };
    let spread_change = reduction(vpa.rms_spread_deg, frozen.rms_spread_deg);
    let settling_spread_change = vpa.settling_spread_s.zip(frozen.settling_spread_s).map_or(f64::NAN, |(v, f)| reduction(v, f));
    let claims = vec![
        Claim::new(
            "All ten controller/inertia cases pass",
            "10 of 10",
            format!("{all_pass} of {}", outcomes.len()),
            "all pass",
            report::EXACT,
            Verdict::of(all_pass == outcomes.len()),
        ),
        effect(
            "The variable-property-aware pitch RMS is less sensitive to the inertia level (smaller spread over the sweep)",
            "vpa 0.137-0.165 deg (spread 0.028), frozen 0.153-0.230 deg (spread 0.077): vpa spread -63.6 %",
            format!("vpa {}, frozen {}: vpa spread {spread_change:+.1} %", vpa.range(), frozen.range()),
            (spread_change, reduction(0.028, 0.077)),
            "%",
        ),
        effect(
            "The variable-property-aware worst tested-point RMS is lower",
            "vpa -28.4 % against frozen",
            format!("vpa {worst_change:+.1} % against frozen ({:.4} vs {:.4} deg)", vpa.worst_rms_deg, frozen.worst_rms_deg),
            (worst_change, -28.4),
            "%",
        ),
        effect(
            "At 1.30 x nominal inertia the variable-property-aware controller reduces the pitch RMS",
            "frozen 0.229 -> vpa 0.156 deg (-31.8 %)",
            format!("frozen {:.4} -> vpa {:.4} deg ({change_top:+.1} %)", rms_at(&frozen, top), rms_at(&vpa, top)),
            (change_top, -31.8),
            "%",
        ),
        settles_earlier(effect(
            "At 1.30 x nominal inertia it also settles earlier (sustained +-0.5 deg band)",
            "418.6 vs 431.5 s after climb start (12.9 s earlier)",
            format!(
                "{} vs {} after climb start{}",
                cases::seconds(vpa.settling_after_climb_s[top]),
                cases::seconds(frozen.settling_after_climb_s[top]),
                settle_gain_top.map_or(String::new(), |g| format!(" ({g:.1} s earlier)"))
            ),
            (settle_gain_top.unwrap_or(f64::NAN), 12.9),
            "s",
        )),
        effect(
            "Its settling-time spread over the sweep is smaller",
            "9.0 s vs 25.5 s (vpa -64.7 %)",
            format!(
                "{} vs {}{}",
                spread_text(vpa.settling_spread_s),
                spread_text(frozen.settling_spread_s),
                if settling_spread_change.is_finite() { format!(" (vpa {settling_spread_change:+.1} %)") } else { String::new() }
            ),
            (settling_spread_change, reduction(9.0, 25.5)),
            "%",
        ),
        Claim::new(
            "Lower RMS at 0.70, 0.85, 1.15, 1.30 x; the frozen PID slightly better at 1.00 x (no uniform per-point superiority)",
            "vpa lower at 0.70, 0.85, 1.15, 1.30",
            format!("vpa lower at {}", if vpa_lower.is_empty() { "none".to_owned() } else { vpa_lower.join(", ") }),
            "yes: exactly that pattern; partly: vpa lower at both high-inertia points",
            report::EXACT,
            if vpa_lower == ["0.70", "0.85", "1.15", "1.30"] {
                Verdict::Yes
            } else if rms_at(&vpa, top) < rms_at(&frozen, top) && rms_at(&vpa, top - 1) < rms_at(&frozen, top - 1) {
                Verdict::Partly
            } else {
                Verdict::No
            },
        ),
    ];
    let mut table = String::from(
        "| inertia scale | vpa RMS [deg] | frozen RMS [deg] | vpa / frozen RMS last 300 s [deg] | vpa / frozen RMS phase 4 [deg] | vpa settling [s] | frozen settling [s] | vpa pass | frozen pass |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    let acceptance = |c: Controller, k: usize| &outcomes.iter().filter(|o| o.case.controller == c).nth(k).expect("a case per point").acceptance;
    for (k, s) in SCALES.iter().enumerate() {
        let (v, f) = (acceptance(Controller::Vpa, k), acceptance(Controller::Frozen, k));
        table.push_str(&format!(
            "| {s:.2} | {:.4} | {:.4} | {:.4} / {:.4} | {:.4} / {:.4} | {} | {} | {} | {} |\n",
            vpa.pitch_rms_deg[k],
            frozen.pitch_rms_deg[k],
            v.pitch_rms_last_300s_deg,
            f.pitch_rms_last_300s_deg,
            v.pitch_rms_phase4_deg,
            f.pitch_rms_phase4_deg,
            cases::seconds(vpa.settling_after_climb_s[k]),
            cases::seconds(frozen.settling_after_climb_s[k]),
            vpa.pass[k],
            frozen.pass[k]
        ));
    }
    let body = format!(
        "`airship.pitch_inertia_scale` in {SCALES:?} (structure I_yy scaled), both controllers, ten runs. \
         Pitch RMS from climb initiation + 300 s to the end (Table 5), with the last 300 s and the whole of phase 4 beside it; settling times count from the climb start (phase 4), as the paper quotes them. The nominal point (1.00) \
         is the nominal run: vpa {:.3} deg, frozen {:.3} deg.\n\n{table}\nSensitivity spread (max - min over the sweep): \
         pitch RMS vpa {:.3} deg, frozen {:.3} deg; settling vpa {}, frozen {}. Traces: `inertia/traces.csv`.\n",
        vpa.pitch_rms_deg[nominal],
        frozen.pitch_rms_deg[nominal],
        vpa.rms_spread_deg,
        frozen.rms_spread_deg,
        spread_text(vpa.settling_spread_s),
        spread_text(frozen.settling_spread_s),
    );
    Ok(Summary::of_outcomes(
        "inertia",
        "Pitch-inertia sweep (Figure 14)",
        ctx.threads,
        &outcomes,
        claims,
        body,
        figures,
    ))
}

fn spread_text(s: Option<f64>) -> String {
    s.map_or("n/a (a point never settles)".to_owned(), |v| format!("{v:.1} s"))
}

fn style(c: Controller) -> (&'static str, plotters::style::RGBColor, Stroke, Shape) {
    match c {
        Controller::Vpa => (c.label(), BLUE, Stroke::Solid, Shape::Circle),
        Controller::Frozen => (c.label(), ORANGE, Stroke::Dashed, Shape::OpenCircle),
    }
}

fn figure_14(vpa: &Sweep, frozen: &Sweep, detail: &[(&Outcome, &Flight)]) -> Sheet {
    let mut rms = Chart::new("(a) steady-climb pitch RMS error", "pitch-inertia scale [-]", "pitch RMS [deg]");
    let mut settle = Chart::new("(b) sustained settling time", "pitch-inertia scale [-]", "settling after climb start [s]");
    for sweep in [vpa, frozen] {
        let (label, colour, stroke, shape) = style(sweep.controller);
        let points: Vec<(f64, f64)> = SCALES.iter().copied().zip(sweep.pitch_rms_deg.iter().copied()).collect();
        rms = rms.line("", points.clone(), colour, stroke).markers(label, points, colour, shape);
        let settled: Vec<(f64, f64)> = SCALES.iter().zip(&sweep.settling_after_climb_s).filter_map(|(&s, t)| t.map(|t| (s, t))).collect();
        settle = settle.line("", settled.clone(), colour, stroke).markers(label, settled, colour, shape);
    }
    let settle = settle.or_note("no run settles within the sustained +-0.5 deg band");

    let mut error = Chart::new(
        format!("(c) |pitch error| at {:.2} x nominal inertia", SCALES[SCALES.len() - 1]),
        "time since climb start [s]",
        "|theta - 12 deg| [deg]",
    )
    .target("0.5 deg band", SETTLING_BAND_DEG, GREY);
    for (o, f) in detail {
        let (label, colour, stroke, _) = style(o.case.controller);
        let start = o.acceptance.climb_start_s.unwrap_or(0.0);
        let points: Vec<(f64, f64)> = cases::series(f, "airship.pitch", 1f64.to_degrees())
            .into_iter()
            .filter(|(t, _)| *t >= start)
            .map(|(t, p)| (t - start, (p - TARGET_PITCH_DEG).abs()))
            .collect();
        error = error.line(label, points, colour, stroke);
        if let Some(s) = o.acceptance.settling_after_climb_s {
            error = error.reference(format!("{} settles {s:.1} s", o.case.controller.short()), s, false, colour, Stroke::Dotted);
        }
    }

    let mut benefit = Chart::new("(d) joint-benefit map", "pitch-RMS reduction by vpa [%]", "settling earlier by vpa [s]")
        .reference("", 0.0, true, GREY, Stroke::Dashed)
        .reference("", 0.0, false, GREY, Stroke::Dashed);
    let mut unsettled = Vec::new();
    for (k, s) in SCALES.iter().enumerate() {
        let x = 100.0 * (frozen.pitch_rms_deg[k] - vpa.pitch_rms_deg[k]) / frozen.pitch_rms_deg[k];
        match (frozen.settling_after_climb_s[k], vpa.settling_after_climb_s[k]) {
            (Some(f), Some(v)) => benefit = benefit.markers(format!("{s:.2} x"), vec![(x, f - v)], CYCLE[k % CYCLE.len()], Shape::Circle),
            _ => unsettled.push(format!("{s:.2}")),
        }
    }
    if !unsettled.is_empty() && unsettled.len() < SCALES.len() {
        benefit.title = format!("{} (unsettled, not shown: {} x)", benefit.title, unsettled.join(", "));
    }
    let benefit = benefit.or_note("no inertia level where both controllers settle");
    Sheet::new(vec![rms, settle, error, benefit], 2)
}
