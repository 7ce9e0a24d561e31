//! Mass-property evolution of the nominal run (paper Figures 7-9, section 4.2.1): tank
//! volumes, pump flow, total mass and valve openings; the CG path; the relative changes
//! of the inertias about O_b, dI_yy/dt and the I_yy-x_cg phase portrait. Changes are
//! final state minus initial state (with cargo), as the paper quotes them.

use anyhow::Result;

use super::cases::{self, Case, Controller, Outcome};
use super::report::{self, Claim, Kind, Summary, Tolerance, Verdict};
use super::Context;
use airship_cosim::Flight;
use crate::plot::{Chart, Shape, Sheet, Stroke, BLUE, GREEN, GREY, ORANGE};

const KEEP: [&str; 15] = [
    "sbs.volume_front",
    "sbs.volume_middle",
    "sbs.volume_rear",
    "sbs.pump_flow",
    "airship.total_mass",
    "sbs.valve_front",
    "sbs.valve_middle",
    "sbs.valve_rear",
    "airship.cg_x",
    "airship.cg_z",
    "airship.inertia_xx",
    "airship.inertia_yy",
    "airship.inertia_zz",
    "airship.inertia_yy_rate",
    "airship.cargo_mass",
];
const TANKS: [&str; 3] = ["front", "middle", "rear"];

#[derive(serde::Serialize)]
struct Changes {
    inertia_xx_pct: f64,
    inertia_yy_pct: f64,
    inertia_zz_pct: f64,
    cg_x_mm: f64,
    cg_x_range_mm: f64,
    cg_z_mm: f64,
    final_ballast_kg: f64,
    /// max |dI_yy/dt| by central differences of the 10 Hz log (the paper's method), and of the FMU output.
    max_abs_inertia_rate_differentiated_kg_m2_s: f64,
    max_abs_inertia_rate_output_kg_m2_s: f64,
    /// When the middle tank is full (within 0.1 %) and when the first side tank holds 1 % of its capacity.
    middle_full_s: Option<f64>,
    side_tanks_start_s: Option<f64>,
}

/// Central differences (one-sided at the ends) of `v` on `t`.
fn differentiate(t: &[f64], v: &[f64]) -> Vec<f64> {
    let n = v.len();
    (0..n)
        .map(|k| {
            let (a, b) = (k.saturating_sub(1), (k + 1).min(n - 1));
            if b > a { (v[b] - v[a]) / (t[b] - t[a]) } else { 0.0 }
        })
        .collect()
}

impl Changes {
    fn of(f: &Flight, capacity_m3: &[f64; 3]) -> Changes {
        let c = &f.columns;
        let change = |name: &str| {
            let v = c.get(name);
            (v[0], v[v.len() - 1])
        };
        let pct = |name: &str| {
            let (a, b) = change(name);
            100.0 * (b - a) / a
        };
        let mm = |name: &str| {
            let (a, b) = change(name);
            1e3 * (b - a)
        };
        let x = c.get("airship.cg_x");
        let (x_lo, x_hi) = x.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
        let max_abs = |v: &[f64]| v.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
        let first = |pred: &dyn Fn(usize) -> bool| (0..c.time_s.len()).find(|&k| pred(k)).map(|k| c.time_s[k]);
        let (front, middle, rear) = (c.get("sbs.volume_front"), c.get("sbs.volume_middle"), c.get("sbs.volume_rear"));
        Changes {
            inertia_xx_pct: pct("airship.inertia_xx"),
            inertia_yy_pct: pct("airship.inertia_yy"),
            inertia_zz_pct: pct("airship.inertia_zz"),
            cg_x_mm: mm("airship.cg_x"),
            cg_x_range_mm: 1e3 * (x_hi - x_lo),
            cg_z_mm: mm("airship.cg_z"),
            final_ballast_kg: f.acceptance.final_ballast_kg,
            max_abs_inertia_rate_differentiated_kg_m2_s: max_abs(&differentiate(&c.time_s, c.get("airship.inertia_yy"))),
            max_abs_inertia_rate_output_kg_m2_s: max_abs(c.get("airship.inertia_yy_rate")),
            middle_full_s: first(&|k| middle[k] >= 0.999 * capacity_m3[1]),
            side_tanks_start_s: first(&|k| front[k] >= 0.01 * capacity_m3[0] || rear[k] >= 0.01 * capacity_m3[2]),
        }
    }
}

pub fn run(ctx: &Context) -> Result<Summary> {
    let systems = ctx.systems();
    let cases = vec![Case::new("nominal_vpa", Controller::Vpa, Vec::new())];
    let bar = cases::progress("mass-properties", 1);
    let mut flights: Vec<(Outcome, Flight)> =
        cases::fly(systems, &cases, &KEEP, None, &bar, |case, f| Ok((Outcome::of(systems, &ctx.dir, case, &f), f)))?;
    let (outcome, flight) = flights.remove(0);
    let mut capacity_m3 = [0.0; 3];
    for (i, tank) in TANKS.iter().enumerate() {
        capacity_m3[i] = systems.nominal(Controller::Vpa, "sbs", &format!("tank_{tank}_capacity"))?;
    }
    let changes = Changes::of(&flight, &capacity_m3);
    cases::write_traces_csv(&ctx.dir.join("traces.csv"), &[("nominal_vpa", &flight)], &KEEP)?;
    ctx.json("results.json", &serde_json::json!({ "case": &outcome, "changes": &changes }))?;
    let phases = cases::phase_starts(&flight);
    let figures = vec![
        ctx.figure(&figure_7(&flight, &phases, &capacity_m3), "fig07_ballast", "Figure 7: nominal ballast actuation and mass exchange: tank volumes with capacities, pump flow, total mass, drain-valve openings; dashed: start of the cargo transfer, dotted: flight resumption.")?,
        ctx.figure(&figure_8(&flight, &phases), "fig08_cg", "Figure 8: centre-of-gravity evolution: x_cg-z_cg path coloured by time, x_cg and z_cg histories (relative to O_b, z down).")?,
        ctx.figure(&figure_9(&flight, &phases), "fig09_inertia", "Figure 9: relative changes of Ixx, Iyy, Izz about O_b, dI_yy/dt (FMU output and the 10 Hz log differentiated), and the I_yy-x_cg phase portrait coloured by time.")?,
    ];
    let ch = &changes;
    let order_ok = match (ch.middle_full_s, ch.side_tanks_start_s) {
        (Some(m), Some(s)) => m <= s,
        (Some(_), None) => true,
        _ => false,
    };
    const INERTIA: &str = "five units of the paper's last printed digit: structure, cargo and tanks are the paper's design data \
        (SPEC 5), so the change is the same bookkeeping; only the final water and its split between the tanks, which our \
        closed loop sets, may differ";
    let magnitude = |claim: &str, paper: &str, ours: String, values: (f64, f64), unit: &str, tolerance: Tolerance| {
        Claim::numeric(claim, paper, ours, values, unit, Kind::Magnitude, &tolerance)
    };
    let claims = vec![
        magnitude("Ixx change, final vs initial", "-0.59 %", format!("{:+.2} %", ch.inertia_xx_pct), (ch.inertia_xx_pct, -0.59), "percentage points", Tolerance::absolute(0.05, INERTIA)),
        magnitude("Iyy change, final vs initial", "+5.44 %", format!("{:+.2} %", ch.inertia_yy_pct), (ch.inertia_yy_pct, 5.44), "percentage points", Tolerance::absolute(0.05, INERTIA)),
        magnitude("Izz change, final vs initial", "+5.59 %", format!("{:+.2} %", ch.inertia_zz_pct), (ch.inertia_zz_pct, 5.59), "percentage points", Tolerance::absolute(0.05, INERTIA)),
        magnitude(
            "z_cg change, final vs initial",
            "-231.6 mm",
            format!("{:+.1} mm", ch.cg_z_mm),
            (ch.cg_z_mm, -231.6),
            "mm",
            Tolerance::absolute(2.0, "about 1 % of the paper's change: z_cg follows the stored water, whose total and split our closed loop sets"),
        ),
        magnitude(
            "x_cg change (the trim CG shift)",
            "51.23 mm",
            format!("{:+.2} mm (range over the mission {:.2} mm)", ch.cg_x_mm, ch.cg_x_range_mm),
            (ch.cg_x_mm.abs(), 51.23),
            "mm",
            Tolerance::absolute(10.0, "about 20 % of the paper's shift: x_cg is set by the front/rear split of the water, which our allocation weights (fmu-controller/src/gains.rs) choose differently from the paper's"),
        ),
        magnitude(
            "Final ballast water",
            "965.97 kg",
            format!("{:.2} kg", ch.final_ballast_kg),
            (ch.final_ballast_kg, 965.97),
            "kg",
            Tolerance::absolute(1.0, "the heaviness change of 3.8 m of altitude (0.263 kg/m), inside Table 5's 5 m band: a smaller difference is a different end trim, not a different mission"),
        ),
        magnitude(
            "Maximum |dI_yy/dt| (10 Hz log differentiated)",
            "2030.33 kg m^2/s",
            format!("{:.1} kg m^2/s (FMU output {:.1})", ch.max_abs_inertia_rate_differentiated_kg_m2_s, ch.max_abs_inertia_rate_output_kg_m2_s),
            (ch.max_abs_inertia_rate_differentiated_kg_m2_s, 2030.33),
            "kg m^2/s",
            Tolerance::absolute(203.0, "10 % of the paper's value: the peak rate follows the pump flow history, which our controller shapes differently"),
        ),
        Claim::new(
            "The middle tank reaches its capacity first; front and rear then take the rest",
            "middle first",
            format!("middle full at {}, side tanks start at {}", cases::seconds(ch.middle_full_s), cases::seconds(ch.side_tanks_start_s)),
            "middle full before either side tank holds 1 % of its capacity",
            report::EXACT,
            Verdict::of(order_ok),
        ),
    ];
    let body = format!(
        "The nominal run of the variable-property-aware controller, changes taken as final state minus initial state \
         (with cargo). Cargo transfer starts at {}, flight resumption at {}. x_cg changes by {:+.2} mm (range {:.2} mm), \
         z_cg by {:+.1} mm; Ixx {:+.2} %, Iyy {:+.2} %, Izz {:+.2} %; final ballast {:.2} kg; max |dI_yy/dt| {:.1} kg m^2/s \
         differentiated from the 10 Hz log ({:.1} from the FMU's own rate output). Traces: `mass-properties/traces.csv`.\n",
        phases.iter().find(|p| p.0 == 2).map_or("-".to_owned(), |p| format!("{:.1} s", p.1)),
        phases.iter().find(|p| p.0 == 4).map_or("-".to_owned(), |p| format!("{:.1} s", p.1)),
        ch.cg_x_mm,
        ch.cg_x_range_mm,
        ch.cg_z_mm,
        ch.inertia_xx_pct,
        ch.inertia_yy_pct,
        ch.inertia_zz_pct,
        ch.final_ballast_kg,
        ch.max_abs_inertia_rate_differentiated_kg_m2_s,
        ch.max_abs_inertia_rate_output_kg_m2_s,
    );
    Ok(Summary::of_outcomes(
        "mass-properties",
        "Mass-property evolution of the nominal run (Figures 7-9)",
        ctx.threads,
        std::slice::from_ref(&outcome),
        claims,
        body,
        figures,
    ))
}

const TANK_COLOURS: [plotters::style::RGBColor; 3] = [BLUE, ORANGE, GREEN];

fn figure_7(f: &Flight, phases: &[(i32, f64)], capacity_m3: &[f64; 3]) -> Sheet {
    let mut volumes = Chart::new("(a) tank volumes", "time [s]", "volume [m3]");
    let mut valves = Chart::new("(d) drain-valve openings", "time [s]", "opening tau [-]");
    for (i, tank) in TANKS.iter().enumerate() {
        volumes = volumes.line(*tank, cases::series(f, &format!("sbs.volume_{tank}"), 1.0), TANK_COLOURS[i], Stroke::Solid);
        valves = valves.line(*tank, cases::series(f, &format!("sbs.valve_{tank}"), 1.0), TANK_COLOURS[i], Stroke::Solid);
    }
    let volumes = volumes
        .target(format!("capacity middle {} m3", capacity_m3[1]), capacity_m3[1], GREY)
        .reference(format!("capacity front/rear {} m3", capacity_m3[0]), capacity_m3[0], true, GREY, Stroke::Dotted);
    Sheet::new(
        vec![
            cases::mark_phases(volumes, phases),
            cases::mark_phases(Chart::new("(b) pump flow", "time [s]", "pump flow [L/s]").line("pump", cases::series(f, "sbs.pump_flow", 1e3), BLUE, Stroke::Solid), phases),
            cases::mark_phases(
                Chart::new("(c) total simulated mass", "time [s]", "total mass [kg]").line("airship total", cases::series(f, "airship.total_mass", 1.0), BLUE, Stroke::Solid),
                phases,
            ),
            cases::mark_phases(valves, phases),
        ],
        2,
    )
}

/// A path coloured by time, with legend entries at the start, middle and end of the record
/// and markers where the mission starts, the flight resumes and the record ends.
fn time_coloured(chart: Chart, f: &Flight, path: Vec<(f64, f64)>, phases: &[(i32, f64)]) -> Chart {
    let t = &f.columns.time_s;
    let end = t.last().copied().unwrap_or(0.0);
    let legend = [0.0, 0.5 * end, end].iter().map(|&t| (format!("t = {t:.0} s"), t)).collect();
    let at = |time: f64| t.iter().position(|&x| x >= time).map(|k| path[k]);
    let resumption = phases.iter().find(|p| p.0 == 4).and_then(|p| at(p.1));
    let mut chart = chart.gradient(path.clone(), t.clone(), legend);
    chart = chart.markers("start", path.first().copied().into_iter().collect(), BLUE, Shape::OpenCircle);
    chart = chart.markers("flight resumption", resumption.into_iter().collect(), ORANGE, Shape::OpenCircle);
    chart.markers("end", path.last().copied().into_iter().collect(), GREEN, Shape::Cross)
}

fn figure_8(f: &Flight, phases: &[(i32, f64)]) -> Sheet {
    let c = &f.columns;
    let path: Vec<(f64, f64)> = c.get("airship.cg_x").iter().zip(c.get("airship.cg_z")).map(|(x, z)| (1e3 * x, 1e3 * z)).collect();
    Sheet::new(
        vec![
            time_coloured(Chart::new("(a) CG migration path", "x_cg [mm] (forward +)", "z_cg [mm] (down +)"), f, path, phases),
            cases::mark_phases(Chart::new("(b) longitudinal CG", "time [s]", "x_cg [mm]").line("x_cg", cases::series(f, "airship.cg_x", 1e3), BLUE, Stroke::Solid), phases),
            cases::mark_phases(Chart::new("(c) vertical CG", "time [s]", "z_cg [mm]").line("z_cg", cases::series(f, "airship.cg_z", 1e3), BLUE, Stroke::Solid), phases),
        ],
        2,
    )
}

fn figure_9(f: &Flight, phases: &[(i32, f64)]) -> Sheet {
    let c = &f.columns;
    let relative = |name: &str| {
        let v = c.get(name);
        c.time_s.iter().zip(v).map(|(&t, &x)| (t, 100.0 * (x - v[0]) / v[0])).collect::<Vec<_>>()
    };
    let mut change = Chart::new("(a) relative inertia change", "time [s]", "(I - I(0)) / I(0) [%]");
    for (i, (axis, name)) in [("Ixx", "airship.inertia_xx"), ("Iyy", "airship.inertia_yy"), ("Izz", "airship.inertia_zz")].iter().enumerate() {
        change = change.line(*axis, relative(name), TANK_COLOURS[i], if i == 2 { Stroke::Dashed } else { Stroke::Solid });
    }
    let differentiated: Vec<(f64, f64)> = c.time_s.iter().copied().zip(differentiate(&c.time_s, c.get("airship.inertia_yy"))).collect();
    let portrait: Vec<(f64, f64)> = c.get("airship.cg_x").iter().zip(c.get("airship.inertia_yy")).map(|(x, i)| (1e3 * x, *i)).collect();
    Sheet::new(
        vec![
            cases::mark_phases(change, phases),
            cases::mark_phases(
                Chart::new("(b) pitch-inertia rate", "time [s]", "dI_yy/dt [kg m2/s]")
                    .line("10 Hz log differentiated", differentiated, ORANGE, Stroke::Solid)
                    .line("FMU output inertia_yy_rate", cases::series(f, "airship.inertia_yy_rate", 1.0), BLUE, Stroke::Dashed),
                phases,
            ),
            time_coloured(Chart::new("(c) I_yy - x_cg phase portrait", "x_cg [mm]", "I_yy [kg m2]"), f, portrait, phases),
        ],
        2,
    )
}
