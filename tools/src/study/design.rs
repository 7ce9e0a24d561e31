//! The Pi_HPC design screening made quantitative (paper section 4.2.6, Figure 17 was only
//! conceptual): a grid over the maximum ballast flow Q_max and the cargo mass M_cargo, each
//! point a full mission, mapping pass/fail and the peak transient hydraulic load.
//!
//! Pi_HPC = rho_w Q_max tau_resp / M_cargo, with tau_resp the cargo-transfer duration: the
//! time over which the intake must replace the released payload. It is held at the nominal
//! transfer duration, tau_resp = M_cargo,0 / mdot_0 (996.581 kg at the airship's 15 kg/s =
//! 66.4 s), by releasing each design's cargo at M_cargo / tau_resp; then Pi_HPC = 1 is
//! exactly the design whose rated intake rho_w Q_max equals the unloading rate.
//!
//! Peak transient hydraulic load: the sbs FMU's line force (`sbs.line_force_z`, its reduced
//! line inertance rho L_eff dQ/dt, which it applies to the drain lines), and beside it a
//! post-hoc estimate for the 50 m suction line the MOC reference models, rho L_eff
//! max |dQ_pump/dt| from the 10 Hz record of the pump flow (a lower bound: the record
//! averages faster changes), because the paper's trade-off concerns the intake line.
//!
//! A design point sets Q_max on both sides of the interface (`sbs.pump_rated_flow`, the
//! pump's rated flow and flow cap, and `controller.pump_rated_flow`, what the controller
//! assumes) and keeps the gross mass at the start: `airship.structural_mass` = m_o +
//! M_cargo,0 - M_cargo, so every design starts neutrally buoyant at 50 m like the nominal
//! one and must take in M_cargo of seawater during the transfer.

use anyhow::Result;

use super::cases::{self, Case, Controller, Outcome};
use super::report::{self, Claim, Summary, Verdict};
use super::Context;
use airship_cosim::metrics::MAX_ALTITUDE_ERROR_M;
use crate::plot::{Chart, Shape, Sheet, Stroke, CYCLE, GREEN, GREY, RED};

/// Q_max = (10 + 5 k) L/s, k = 0..=6: 0.010 .. 0.040 m^3/s.
fn flows_m3_s() -> Vec<f64> {
    (0..=6).map(|k| f64::from(10 + 5 * k) / 1000.0).collect()
}
/// M_cargo = 500 .. 1500 kg in 250 kg steps.
fn cargo_masses_kg() -> Vec<f64> {
    (0..=4).map(|k| f64::from(500 + 250 * k)).collect()
}
/// Pi_HPC contour levels drawn on the map.
const CONTOURS: [f64; 5] = [0.5, 1.0, 1.5, 2.0, 3.0];

#[derive(Clone, serde::Serialize)]
struct Point {
    q_max_m3_s: f64,
    cargo_kg: f64,
    pi_hpc: f64,
    pass: bool,
    peak_line_force_n: f64,
    suction_load_estimate_n: f64,
    altitude_error_m: f64,
    pitch_rms_deg: f64,
    saturation_fraction: f64,
}

pub fn run(ctx: &Context) -> Result<Summary> {
    let systems = ctx.systems();
    let nominal = |component: &str, variable: &str| systems.nominal(Controller::Vpa, component, variable);
    let structure_kg = nominal("airship", "structural_mass")?;
    let cargo0_kg = nominal("airship", "initial_cargo_mass")?;
    let release0_kg_s = nominal("airship", "cargo_release_rate")?;
    let inertance_m = nominal("sbs", "line_inertance_length")?;
    let rho_w = nominal("sbs", "water_density")?;
    let tau_resp_s = cargo0_kg / release0_kg_s;
    let pi = |q: f64, m: f64| rho_w * q * tau_resp_s / m;

    let mut grid = Vec::new();
    let mut cases = Vec::new();
    for &m in &cargo_masses_kg() {
        for &q in &flows_m3_s() {
            grid.push((q, m));
            cases.push(Case::new(
                format!("design_q{:.0}_m{m:.0}", q * 1e3),
                Controller::Vpa,
                vec![
                    cases::parameter("sbs.pump_rated_flow", q),
                    cases::parameter("controller.pump_rated_flow", q),
                    cases::parameter("airship.initial_cargo_mass", m),
                    cases::parameter("airship.structural_mass", structure_kg + cargo0_kg - m),
                    cases::parameter("airship.cargo_release_rate", m / tau_resp_s),
                ],
            ));
        }
    }
    let bar = cases::progress("design", cases.len());
    let results: Vec<(Outcome, f64, f64)> = cases::fly(systems, &cases, &["sbs.line_force_z", "sbs.pump_flow"], None, &bar, |case, f| {
        let c = &f.columns;
        let q = c.get("sbs.pump_flow");
        let max_rate_m3_s2 = (1..q.len()).map(|k| ((q[k] - q[k - 1]) / (c.time_s[k] - c.time_s[k - 1])).abs()).fold(0.0, f64::max);
        Ok((Outcome::of(systems, &ctx.dir, case, &f), cases::peak_abs(&f, "sbs.line_force_z"), rho_w * inertance_m * max_rate_m3_s2))
    })?;
    let points: Vec<Point> = grid
        .iter()
        .zip(&results)
        .map(|(&(q, m), (o, peak, suction))| Point {
            q_max_m3_s: q,
            cargo_kg: m,
            pi_hpc: pi(q, m),
            pass: o.acceptance.pass,
            peak_line_force_n: *peak,
            suction_load_estimate_n: *suction,
            altitude_error_m: o.acceptance.altitude_error_m,
            pitch_rms_deg: o.acceptance.pitch_rms_deg,
            saturation_fraction: o.acceptance.saturation_fraction,
        })
        .collect();
    let outcomes: Vec<Outcome> = results.iter().map(|(o, _, _)| o.clone()).collect();
    cases::write_outcomes_csv(
        &ctx.dir.join("cases.csv"),
        &outcomes,
        &[
            ("q_max_m3_s", points.iter().map(|p| p.q_max_m3_s).collect()),
            ("cargo_kg", points.iter().map(|p| p.cargo_kg).collect()),
            ("pi_hpc", points.iter().map(|p| p.pi_hpc).collect()),
            ("peak_abs_line_force_n", points.iter().map(|p| p.peak_line_force_n).collect()),
            ("suction_load_estimate_n", points.iter().map(|p| p.suction_load_estimate_n).collect()),
        ],
    )?;
    ctx.json("results.json", &serde_json::json!({ "tau_resp_s": tau_resp_s, "rho_w": rho_w, "points": &points, "cases": &outcomes }))?;
    let figures = vec![ctx.figure(
        &figure_17(&points, rho_w * tau_resp_s),
        "fig17_design",
        format!("Figure 17, quantitative: (a) pass/fail over maximum ballast flow and cargo mass with Pi_HPC contours (tau_resp = {tau_resp_s:.1} s), (b) peak transient line load (sbs line force) against Pi_HPC, (c) the same against Q_max per cargo mass (coinciding curves overlap), (d) the suction-line load estimate against Q_max, (e) final-altitude error against Pi_HPC with the 5 m limit."),
    )?];

    let fraction = |pred: &dyn Fn(&Point) -> bool| {
        let set: Vec<&Point> = points.iter().filter(|p| pred(p)).collect();
        (set.iter().filter(|p| p.pass).count(), set.len())
    };
    let (pass_hi, n_hi) = fraction(&|p| p.pi_hpc >= 1.0);
    let (pass_lo, n_lo) = fraction(&|p| p.pi_hpc < 1.0);
    let rate = |p: usize, n: usize| if n == 0 { f64::NAN } else { p as f64 / n as f64 };
    // per cargo mass: is the load higher at the largest Q_max than at the smallest?
    let rising = |load: fn(&Point) -> f64| -> Vec<bool> {
        cargo_masses_kg()
            .iter()
            .map(|&m| {
                let row: Vec<&Point> = points.iter().filter(|p| p.cargo_kg == m).collect();
                row.last().map(|p| load(p)) > row.first().map(|p| load(p))
            })
            .collect()
    };
    let (rising_model, rising_suction) = (rising(|p| p.peak_line_force_n), rising(|p| p.suction_load_estimate_n));
    let count = |r: &[bool]| r.iter().filter(|x| **x).count();
    let claims = vec![
        Claim::new(
            "A small Pi_HPC indicates insufficient compensation authority",
            "conceptual (no sweep)",
            format!("pass {pass_lo}/{n_lo} designs with Pi_HPC < 1, {pass_hi}/{n_hi} with Pi_HPC >= 1"),
            "higher pass fraction at Pi_HPC >= 1 than below",
            report::NO_NUMBER,
            Verdict::of(rate(pass_hi, n_hi) > rate(pass_lo, n_lo)),
        ),
        Claim::new(
            "Increasing Q_max increases the transient hydraulic load (sbs line force, drain lines)",
            "conceptual (no sweep)",
            format!("peak |line force z| higher at 40 than at 10 L/s for {} of {} cargo masses", count(&rising_model), rising_model.len()),
            "yes: for every cargo mass; partly: for some",
            report::NO_NUMBER,
            Verdict::of_all(&rising_model),
        ),
        Claim::new(
            "Increasing Q_max increases the transient hydraulic load (suction-line estimate rho L_eff max|dQ_pump/dt|)",
            "conceptual (no sweep)",
            format!("estimate higher at 40 than at 10 L/s for {} of {} cargo masses", count(&rising_suction), rising_suction.len()),
            "yes: for every cargo mass; partly: for some",
            report::NO_NUMBER,
            Verdict::of_all(&rising_suction),
        ),
    ];
    let mut table = String::from("| M_cargo [kg] |");
    for q in flows_m3_s() {
        table.push_str(&format!(" Q_max {:.0} L/s |", q * 1e3));
    }
    table.push_str("\n|---|");
    table.push_str(&"---|".repeat(flows_m3_s().len()));
    table.push('\n');
    for m in cargo_masses_kg() {
        table.push_str(&format!("| {m:.0} |"));
        for p in points.iter().filter(|p| p.cargo_kg == m) {
            table.push_str(&format!(
                " {} Pi {:.2}, {:.2} / {:.2} kN |",
                if p.pass { "pass" } else { "FAIL" },
                p.pi_hpc,
                p.peak_line_force_n / 1e3,
                p.suction_load_estimate_n / 1e3
            ));
        }
        table.push('\n');
    }
    let body = format!(
        "Grid: Q_max = 10..40 L/s (step 5) on `sbs.pump_rated_flow` and `controller.pump_rated_flow` together, \
         M_cargo = 500..1500 kg (step 250) on `airship.initial_cargo_mass`; gross start mass held (`airship.structural_mass` = \
         {structure_kg} + {cargo0_kg} - M_cargo) so every design starts neutral at 50 m; cargo released at M_cargo / tau_resp. \
         tau_resp = M_cargo,0 / mdot_0 = {cargo0_kg} kg / {release0_kg_s} kg/s = {tau_resp_s:.2} s (the nominal transfer \
         duration), so Pi_HPC = rho_w Q_max tau_resp / M_cargo = 1 where the rated intake equals the unloading rate. \
         Cells: verdict, Pi_HPC, peak load of the model (max |`sbs.line_force_z`|, the reduced line inertance \
         rho L_eff dQ/dt that the sbs FMU applies to the drain lines) / suction-line estimate rho L_eff max |dQ_pump/dt| \
         (L_eff = {inertance_m} m, pump flow differenced on the 10 Hz record: a lower bound). \
         Variable-property-aware controller, {} missions.\n\n{table}\nPass fraction: {pass_lo}/{n_lo} below Pi_HPC = 1, \
         {pass_hi}/{n_hi} at or above. Per design: `design/cases.csv` (failures named), `design/results.json`.\n",
        points.len()
    );
    Ok(Summary::of_outcomes(
        "design",
        "Pi_HPC design screening (Figure 17 made quantitative)",
        ctx.threads,
        &outcomes,
        claims,
        body,
        figures,
    ))
}

/// `rho_tau` = rho_w tau_resp (kg s/m^3), the slope of the Pi_HPC = 1 ray.
fn figure_17(points: &[Point], rho_tau: f64) -> Sheet {
    let (q_lo, q_hi) = (flows_m3_s()[0] * 1e3, flows_m3_s()[6] * 1e3);
    let (m_lo, m_hi) = (cargo_masses_kg()[0], cargo_masses_kg()[4]);
    let split = |pick: &dyn Fn(&Point) -> (f64, f64)| {
        let pass: Vec<(f64, f64)> = points.iter().filter(|p| p.pass).map(pick).collect();
        let fail: Vec<(f64, f64)> = points.iter().filter(|p| !p.pass).map(pick).collect();
        (pass, fail)
    };
    let (pass, fail) = split(&|p| (p.q_max_m3_s * 1e3, p.cargo_kg));
    let margin = (0.05 * (q_hi - q_lo), 0.06 * (m_hi - m_lo));
    let mut map = Chart::new("(a) pass/fail map with Pi_HPC contours", "maximum ballast flow Q_max [L/s]", "cargo mass M_cargo [kg]")
        .x_range(q_lo - margin.0, q_hi + margin.0)
        .y_range(m_lo - margin.1, m_hi + margin.1);
    for level in CONTOURS {
        // M = rho_w Q tau / Pi: a ray through the origin of the (Q, M) plane
        let line: Vec<(f64, f64)> = (0..=60)
            .map(|k| q_lo - margin.0 + (q_hi - q_lo + 2.0 * margin.0) * k as f64 / 60.0)
            .map(|q_l_s| (q_l_s, rho_tau * q_l_s * 1e-3 / level))
            .filter(|&(_, m)| m >= m_lo - margin.1 && m <= m_hi + margin.1)
            .collect();
        if let Some(&at) = line.get(line.len() / 2) {
            map = map.line("", line, GREY, if level == 1.0 { Stroke::Solid } else { Stroke::Dashed }).text(format!("Pi = {level}"), at, GREY);
        }
    }
    let map = map.markers("pass", pass, GREEN, Shape::Circle).markers("fail", fail, RED, Shape::Cross);
    let (pass_load, fail_load) = split(&|p| (p.pi_hpc, p.peak_line_force_n / 1e3));
    let load = Chart::new("(b) peak transient hydraulic load", "Pi_HPC [-]", "peak |line force z| [kN]")
        .markers("pass", pass_load, GREEN, Shape::Circle)
        .markers("fail", fail_load, RED, Shape::Cross)
        .reference("Pi_HPC = 1", 1.0, false, GREY, Stroke::Dotted)
        .log_x();
    let by_flow = |title: &str, y: &str, load: fn(&Point) -> f64| {
        let mut chart = Chart::new(title, "maximum ballast flow Q_max [L/s]", y);
        for (k, m) in cargo_masses_kg().iter().enumerate() {
            let row: Vec<(f64, f64)> = points.iter().filter(|p| p.cargo_kg == *m).map(|p| (p.q_max_m3_s * 1e3, load(p) / 1e3)).collect();
            let colour = CYCLE[k % CYCLE.len()];
            chart = chart.line("", row.clone(), colour, Stroke::Solid).markers(format!("{m:.0} kg"), row, colour, Shape::Circle);
        }
        chart
    };
    let (pass_err, fail_err) = split(&|p| (p.pi_hpc, p.altitude_error_m.min(1e3)));
    let error = Chart::new("(e) final-altitude error", "Pi_HPC [-]", "|h_end - 167 m| [m] (capped at 1000)")
        .markers("pass", pass_err, GREEN, Shape::Circle)
        .markers("fail", fail_err, RED, Shape::Cross)
        .target("5 m limit", MAX_ALTITUDE_ERROR_M, RED)
        .reference("Pi_HPC = 1", 1.0, false, GREY, Stroke::Dotted)
        .log_x()
        .log_y();
    Sheet::new(
        vec![
            map,
            load,
            by_flow("(c) model line load against maximum flow", "peak |line force z| [kN]", |p| p.peak_line_force_n),
            by_flow("(d) suction-line load estimate against maximum flow", "rho L_eff max|dQ_pump/dt| [kN]", |p| p.suction_load_estimate_n),
            error,
        ],
        2,
    )
}
