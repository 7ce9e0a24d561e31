//! The Pi_HPC design screening made quantitative (paper section 4.2.6, Figure 17 was only
//! conceptual): a grid over the maximum ballast flow Q_max, the cargo mass M_cargo and a
//! tank-capacity scale, mapping pass/fail over (Pi_HPC, capacity ratio rho_w V_tanks /
//! M_cargo) and the peak transient hydraulic load. Each design is first classified by the
//! controller's own ballast plan (`fmu_controller::ballast_plan`): infeasible when the water
//! the hover needs exceeds the tanks, or when the middle-first routing leaves the side tanks
//! less than the climb must drain from them to reach 167 m at 12 deg. Only feasible designs
//! are flown; the infeasible region is the map's boundary, not the controller's failure.
//!
//! The capacity scale multiplies every tank's capacity and the tanks' floor area on both sides
//! of the interface (`sbs.*` and `controller.*`): wider tanks of the same height, so the level
//! transmitters' range and the drains' heads at a given level stay as designed.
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
//! one and must take in M_cargo of seawater during the transfer. The controller's design data
//! are the design's (`controller.structural_mass`, `controller.cargo_design_mass`): a ship
//! knows its own airframe.

use anyhow::Result;

use super::cases::{self, Case, Controller, Outcome};
use super::report::{self, Claim, Summary, Verdict};
use super::Context;
use airship_cosim::metrics::{MAX_ALTITUDE_ERROR_M, MAX_PITCH_RMS_DEG};
use airship_cosim::stats::Welford;
use crate::plot::{Chart, Shape, Sheet, Stroke, CYCLE, GREEN, GREY, ORANGE, RED};
use fmu_controller::ballast_plan::{isa_air_data, BallastPlan, Feasibility, TankLayout};
use fmu_controller::design::DesignData;
use fmu_controller::gains;
use fmu_sbs::params::tank_parameter_names;
use fmu_sbs::tanks::TankId;

/// Q_max = (10 + 5 k) L/s, k = 0..=6: 0.010 .. 0.040 m^3/s.
fn flows_m3_s() -> Vec<f64> {
    (0..=6).map(|k| f64::from(10 + 5 * k) / 1000.0).collect()
}
/// M_cargo = 500 .. 1500 kg in 250 kg steps.
fn cargo_masses_kg() -> Vec<f64> {
    (0..=4).map(|k| f64::from(500 + 250 * k)).collect()
}
/// Tank-capacity scales: from tanks whose middle passes 500 kg of water on to the sides, to
/// tanks that hold 1500 kg.
const CAPACITY_SCALES: [f64; 5] = [0.6, 0.8, 1.0, 1.25, 1.5];
/// Pi_HPC contour levels drawn on the flow-cargo map.
const CONTOURS: [f64; 5] = [0.5, 1.0, 1.5, 2.0, 3.0];
/// Every feasible design from this Pi_HPC on must pass (issue 16; its claim text says 1.3).
const AUTHORITY_PI_HPC: f64 = 1.3;

/// A design's class by its ballast plan (`Feasibility` without its numbers).
#[derive(Clone, Copy, PartialEq, Eq)]
enum Class {
    Feasible,
    ExceedsCapacity,
    TrimUnreachable,
}

impl serde::Serialize for Class {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.name())
    }
}

impl Class {
    fn name(self) -> &'static str {
        match self {
            Class::Feasible => "feasible",
            Class::ExceedsCapacity => "exceeds capacity",
            Class::TrimUnreachable => "trim unreachable",
        }
    }
}

#[derive(Clone, serde::Serialize)]
struct Point {
    q_max_m3_s: f64,
    cargo_kg: f64,
    capacity_scale: f64,
    /// rho_w V_tanks / M_cargo.
    capacity_ratio: f64,
    pi_hpc: f64,
    /// The ballast plan's class of the design.
    feasibility: Class,
    /// The plan's numbers for an infeasible design, the failed criteria for a failed flight.
    reason: String,
    /// The ballast plan's water [front, middle, rear] at the hover and at the end (kg).
    plan_hover_kg: [f64; 3],
    plan_end_kg: [f64; 3],
    /// None for a design not flown (infeasible).
    pass: Option<bool>,
    peak_line_force_n: f64,
    suction_load_estimate_n: f64,
    altitude_error_m: f64,
    pitch_rms_deg: f64,
    saturation_fraction: f64,
}

impl Point {
    fn flown(&self) -> bool {
        self.pass.is_some()
    }
    fn passed(&self) -> bool {
        self.pass == Some(true)
    }
}

/// The nominal ship of the packaged system as the controller's design data and tanks.
struct Ship {
    design: DesignData,
    tanks: TankLayout,
    floor_area_m2: f64,
}

impl Ship {
    fn nominal(ctx: &Context) -> Result<Ship> {
        let systems = ctx.systems();
        let of = |variable: &str| systems.nominal(Controller::Vpa, "controller", variable);
        let tank = |id: TankId| -> Result<([f64; 2], f64)> {
            let [x, _, z, capacity, _] = tank_parameter_names(id);
            Ok(([of(x)?, of(z)?], of(capacity)?))
        };
        let [front, middle, rear] = [tank(TankId::Front)?, tank(TankId::Middle)?, tank(TankId::Rear)?];
        Ok(Ship {
            design: DesignData {
                structure_mass_kg: of("structural_mass")?,
                structure_cg_m: [of("structure_cg_x")?, of("structure_cg_z")?],
                structure_inertia_kg_m2: [of("structure_ixx")?, of("structure_iyy")?, of("structure_izz")?],
                cargo_design_mass_kg: of("cargo_design_mass")?,
                cargo_position_m: [of("cargo_x")?, of("cargo_z")?],
                helium_mass_kg: of("helium_mass")?,
                envelope_volume_m3: of("envelope_volume")?,
                ballonet_volume_m3: of("ballonet_volume")?,
                envelope_overpressure_pa: of("envelope_overpressure")?,
                weigh_off_heaviness_kg: of("weigh_off_heaviness")?,
            },
            tanks: TankLayout { positions_m: [front.0, middle.0, rear.0], capacities_m3: [front.1, middle.1, rear.1] },
            floor_area_m2: of("tank_floor_area")?,
        })
    }

    /// The ship built for `cargo_kg` (gross start mass held) with tanks scaled by `scale`.
    fn carrying(&self, cargo_kg: f64, scale: f64) -> Ship {
        let d = &self.design;
        Ship {
            design: DesignData {
                structure_mass_kg: d.structure_mass_kg + d.cargo_design_mass_kg - cargo_kg,
                cargo_design_mass_kg: cargo_kg,
                ..*d
            },
            tanks: TankLayout { capacities_m3: self.tanks.capacities_m3.map(|v| v * scale), ..self.tanks },
            floor_area_m2: self.floor_area_m2 * scale,
        }
    }

    /// The controller's plan for this ship's transfer at the hover of the ISA day.
    fn plan(&self) -> BallastPlan {
        let hover = isa_air_data(gains::HOVER_ALTITUDE_M);
        let climb_m = gains::CLIMB_ALTITUDE_M - gains::HOVER_ALTITUDE_M;
        BallastPlan::new(&self.design, &self.tanks, &hover, climb_m, gains::CLIMB_PITCH_RAD)
    }

    /// `component.variable=value` of this ship on both sides of the interface.
    fn parameters(&self) -> Vec<String> {
        let mut p = vec![
            cases::parameter("airship.structural_mass", self.design.structure_mass_kg),
            cases::parameter("airship.initial_cargo_mass", self.design.cargo_design_mass_kg),
            cases::parameter("controller.structural_mass", self.design.structure_mass_kg),
            cases::parameter("controller.cargo_design_mass", self.design.cargo_design_mass_kg),
        ];
        for component in ["sbs", "controller"] {
            for (id, capacity) in TankId::ALL.iter().zip(self.tanks.capacities_m3) {
                p.push(cases::parameter(&format!("{component}.{}", tank_parameter_names(*id)[3]), capacity));
            }
            p.push(cases::parameter(&format!("{component}.tank_floor_area"), self.floor_area_m2));
        }
        p
    }
}

/// The plan's class and, for an infeasible plan, its numbers.
fn classify(plan: &BallastPlan) -> (Class, String) {
    match plan.feasibility {
        Feasibility::Feasible => (Class::Feasible, String::new()),
        Feasibility::ExceedsCapacity { water_kg, capacity_kg } => {
            (Class::ExceedsCapacity, format!("the hover needs {water_kg:.0} kg of water, the tanks hold {capacity_kg:.0} kg"))
        }
        Feasibility::TrimUnreachable { side_water_kg, front_drain_kg, rear_drain_kg } => (
            Class::TrimUnreachable,
            format!(
                "the middle tank takes {:.0} kg and the sides {side_water_kg:.0} kg; the climb to 167 m at 12 deg must drain \
                 {front_drain_kg:.0} kg front and {rear_drain_kg:.0} kg rear, the plan ends at [{:.0}, {:.0}] kg",
                plan.hover_kg[1], plan.end_kg[0], plan.end_kg[2]
            ),
        ),
    }
}

/// The largest capacity scale of `ship` carrying `cargo_kg` whose plan still reaches the
/// trim, by bisection over [lo, hi] (the plan is feasible at `lo`).
fn largest_trimmable_scale(ship: &Ship, cargo_kg: f64, lo: f64, hi: f64) -> f64 {
    let trimmable = |s: f64| !matches!(ship.carrying(cargo_kg, s).plan().feasibility, Feasibility::TrimUnreachable { .. });
    let (mut lo, mut hi) = (lo, hi);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if trimmable(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

pub fn run(ctx: &Context) -> Result<Summary> {
    let systems = ctx.systems();
    let nominal = |component: &str, variable: &str| systems.nominal(Controller::Vpa, component, variable);
    let cargo0_kg = nominal("airship", "initial_cargo_mass")?;
    let release0_kg_s = nominal("airship", "cargo_release_rate")?;
    let inertance_m = nominal("sbs", "line_inertance_length")?;
    let rho_w = nominal("sbs", "water_density")?;
    let tau_resp_s = cargo0_kg / release0_kg_s;
    let pi = |q: f64, m: f64| rho_w * q * tau_resp_s / m;
    let ship = Ship::nominal(ctx)?;
    let tanks_kg = |scale: f64| rho_w * scale * ship.tanks.capacities_m3.iter().sum::<f64>();

    // every design, classified by its plan before it flies
    let mut points = Vec::new();
    let mut cases = Vec::new();
    for &m in &cargo_masses_kg() {
        for &scale in &CAPACITY_SCALES {
            let designed = ship.carrying(m, scale);
            let plan = designed.plan();
            let (feasibility, reason) = classify(&plan);
            for &q in &flows_m3_s() {
                if feasibility == Class::Feasible {
                    let mut parameters = designed.parameters();
                    parameters.extend([
                        cases::parameter("sbs.pump_rated_flow", q),
                        cases::parameter("controller.pump_rated_flow", q),
                        cases::parameter("airship.cargo_release_rate", m / tau_resp_s),
                    ]);
                    cases.push(Case::new(format!("design_q{:.0}_m{m:.0}_s{:.0}", q * 1e3, scale * 100.0), Controller::Vpa, parameters));
                }
                points.push(Point {
                    q_max_m3_s: q,
                    cargo_kg: m,
                    capacity_scale: scale,
                    capacity_ratio: tanks_kg(scale) / m,
                    pi_hpc: pi(q, m),
                    feasibility,
                    reason: reason.clone(),
                    plan_hover_kg: plan.hover_kg,
                    plan_end_kg: plan.end_kg,
                    pass: None,
                    peak_line_force_n: f64::NAN,
                    suction_load_estimate_n: f64::NAN,
                    altitude_error_m: f64::NAN,
                    pitch_rms_deg: f64::NAN,
                    saturation_fraction: f64::NAN,
                });
            }
        }
    }
    let bar = cases::progress("design", cases.len());
    let results: Vec<(Outcome, f64, f64)> = cases::fly(systems, &cases, &["sbs.line_force_z", "sbs.pump_flow"], None, &bar, |case, f| {
        let c = &f.columns;
        let q = c.get("sbs.pump_flow");
        let max_rate_m3_s2 = (1..q.len()).map(|k| ((q[k] - q[k - 1]) / (c.time_s[k] - c.time_s[k - 1])).abs()).fold(0.0, f64::max);
        Ok((Outcome::of(systems, &ctx.dir, case, &f), cases::peak_abs(&f, "sbs.line_force_z"), rho_w * inertance_m * max_rate_m3_s2))
    })?;
    for (p, (o, peak, suction)) in points.iter_mut().filter(|p| p.feasibility == Class::Feasible).zip(&results) {
        let a = &o.acceptance;
        p.pass = Some(a.pass);
        p.reason = a.failures.join("; ");
        p.peak_line_force_n = *peak;
        p.suction_load_estimate_n = *suction;
        p.altitude_error_m = a.altitude_error_m;
        p.pitch_rms_deg = a.pitch_rms_deg;
        p.saturation_fraction = a.saturation_fraction;
    }
    let outcomes: Vec<Outcome> = results.iter().map(|(o, _, _)| o.clone()).collect();
    let flown: Vec<&Point> = points.iter().filter(|p| p.flown()).collect();
    cases::write_outcomes_csv(
        &ctx.dir.join("cases.csv"),
        &outcomes,
        &[
            ("q_max_m3_s", flown.iter().map(|p| p.q_max_m3_s).collect()),
            ("cargo_kg", flown.iter().map(|p| p.cargo_kg).collect()),
            ("capacity_scale", flown.iter().map(|p| p.capacity_scale).collect()),
            ("capacity_ratio", flown.iter().map(|p| p.capacity_ratio).collect()),
            ("pi_hpc", flown.iter().map(|p| p.pi_hpc).collect()),
            ("peak_abs_line_force_n", flown.iter().map(|p| p.peak_line_force_n).collect()),
            ("suction_load_estimate_n", flown.iter().map(|p| p.suction_load_estimate_n).collect()),
        ],
    )?;
    write_designs_csv(&ctx.dir.join("designs.csv"), &points)?;

    // the boundaries of the feasible region, per cargo: the tanks hold the hover's water from
    // the capacity ratio W_hover / M on, and the sides still get enough up to the ratio of the
    // largest trimmable scale
    let boundaries: Vec<Boundary> = cargo_masses_kg()
        .iter()
        .map(|&m| {
            let water_kg = ship.carrying(m, 1.0).plan().hover_water_kg();
            let holding_scale = water_kg / tanks_kg(1.0);
            Boundary {
                cargo_kg: m,
                pi_range: (pi(flows_m3_s()[0], m), pi(flows_m3_s()[6], m)),
                capacity_ratio: water_kg / m,
                trim_ratio: tanks_kg(largest_trimmable_scale(&ship, m, holding_scale, 4.0)) / m,
            }
        })
        .collect();
    ctx.json("results.json", &serde_json::json!({ "tau_resp_s": tau_resp_s, "rho_w": rho_w, "points": &points, "cases": &outcomes }))?;
    let figures = vec![ctx.figure(
        &figure_17(&points, &boundaries, rho_w * tau_resp_s),
        "fig17_design",
        format!("Figure 17, quantitative: (a) pass/fail of the feasible designs over Pi_HPC and the capacity ratio rho_w V_tanks / M_cargo, the infeasible ones (not flown) marked by why, with the Pi_HPC = 1 line and, per cargo, the capacity boundary (the tanks hold the hover's water above it) and the trim boundary (the middle-first routing leaves the side tanks enough below it); (b) the flow-cargo map at capacity scale 1 with Pi_HPC contours (tau_resp = {tau_resp_s:.1} s); (c) peak transient line load (sbs line force) against Q_max per cargo, (d) the suction-line load estimate against Q_max, both at each cargo's smallest feasible capacity scale of at least 1; (e) final-altitude error of the flown designs against Pi_HPC with the 5 m limit; (f) the steady-climb pitch RMS of those that reach 167 m, the margin that binds above Pi_HPC = 1, with the 1 deg limit."),
    )?];

    // the feasible designs are the flown ones
    let fraction = |pred: &dyn Fn(&Point) -> bool| {
        let set: Vec<&&Point> = flown.iter().filter(|p| pred(p)).collect();
        (set.iter().filter(|p| p.passed()).count(), set.len())
    };
    let (pass_hi, n_hi) = fraction(&|p| p.pi_hpc >= 1.0);
    let (pass_lo, n_lo) = fraction(&|p| p.pi_hpc < 1.0);
    let (pass_authority, n_authority) = fraction(&|p| p.pi_hpc >= AUTHORITY_PI_HPC);
    let rate = |p: usize, n: usize| if n == 0 { f64::NAN } else { p as f64 / n as f64 };
    let rows = feasible_rows(&points);
    let thresholds: Vec<(f64, f64, f64, Option<f64>)> = rows
        .iter()
        .map(|row| (row[0].cargo_kg, row[0].capacity_scale, row[0].capacity_ratio, passing_from(row)))
        .collect();
    // per feasible row (cargo, capacity scale): is the load higher at the largest Q_max than at the smallest?
    let rising = |load: fn(&Point) -> f64| -> Vec<bool> { rows.iter().map(|row| load(row[row.len() - 1]) > load(row[0])).collect() };
    let (rising_model, rising_suction) = (rising(|p| p.peak_line_force_n), rising(|p| p.suction_load_estimate_n));
    let count = |r: &[bool]| r.iter().filter(|x| **x).count();
    let infeasible = points.iter().filter(|p| !p.flown()).count();
    // the climb pitch RMS over the feasible designs with authority: the spread the failures there come from
    let mut authority_rms = Welford::default();
    let mut rms_max = f64::NEG_INFINITY;
    for p in flown.iter().filter(|p| p.pi_hpc >= AUTHORITY_PI_HPC) {
        authority_rms.push(p.pitch_rms_deg);
        rms_max = rms_max.max(p.pitch_rms_deg);
    }
    let (rms_mean, rms_sd) = (authority_rms.mean, authority_rms.std_dev());
    let claims = vec![
        Claim::new(
            "A small Pi_HPC indicates insufficient compensation authority (feasible designs only)",
            "conceptual (no sweep)",
            format!("pass {pass_lo}/{n_lo} feasible designs with Pi_HPC < 1, {pass_hi}/{n_hi} with Pi_HPC >= 1 ({infeasible} of {} designs infeasible by capacity or trim, not flown)", points.len()),
            "higher pass fraction at Pi_HPC >= 1 than below, on feasible designs",
            report::NO_NUMBER,
            Verdict::of(rate(pass_hi, n_hi) > rate(pass_lo, n_lo)),
        ),
        Claim::new(
            "(ours, issue 16) Every feasible design with Pi_HPC >= 1.3 passes",
            "not done in the paper",
            format!("{pass_authority}/{n_authority}"),
            "all of them",
            report::NO_NUMBER,
            Verdict::of(pass_authority == n_authority),
        ),
        Claim::new(
            "Increasing Q_max increases the transient hydraulic load (sbs line force, drain lines)",
            "conceptual (no sweep)",
            format!("peak |line force z| higher at 40 than at 10 L/s for {} of {} feasible (cargo, capacity) rows", count(&rising_model), rising_model.len()),
            "yes: for every row; partly: for some",
            report::NO_NUMBER,
            Verdict::of_all(&rising_model),
        ),
        Claim::new(
            "Increasing Q_max increases the transient hydraulic load (suction-line estimate rho L_eff max|dQ_pump/dt|)",
            "conceptual (no sweep)",
            format!("estimate higher at 40 than at 10 L/s for {} of {} feasible (cargo, capacity) rows", count(&rising_suction), rising_suction.len()),
            "yes: for every row; partly: for some",
            report::NO_NUMBER,
            Verdict::of_all(&rising_suction),
        ),
    ];
    let body = format!(
        "Grid: Q_max = 10..40 L/s (step 5) on `sbs.pump_rated_flow` and `controller.pump_rated_flow` together, \
         M_cargo = 500..1500 kg (step 250) on `airship.initial_cargo_mass`, and a tank-capacity scale {scales} on every tank's \
         capacity and the tanks' floor area (`sbs.*` and `controller.*`: wider tanks, same heights); gross start mass held \
         (`airship.structural_mass` = m_o + {cargo0_kg} - M_cargo, and the controller's design data the same) so every design \
         starts neutral at 50 m; cargo released at M_cargo / tau_resp. tau_resp = M_cargo,0 / mdot_0 = {cargo0_kg} kg / \
         {release0_kg_s} kg/s = {tau_resp_s:.2} s (the nominal transfer duration), so Pi_HPC = rho_w Q_max tau_resp / M_cargo \
         = 1 where the rated intake equals the unloading rate. Capacity ratio = rho_w V_tanks / M_cargo.\n\n\
         **Feasibility first.** Each design is classified by the controller's ballast plan (`fmu-controller/src/ballast_plan.rs`, \
         the same code the controller runs on entering BALANCE): the water to hover neutral after the transfer, where the sbs puts \
         it (middle tank first, its overflow to the sides, split for a level hover) and the side-tank water the climb must drain to \
         end neutral at 167 m with its CG on the 12 deg rest attitude. *Exceeds capacity*: the hover needs more water than the \
         tanks hold. *Trim unreachable*: the middle tank takes so much of the water that the sides hold less than the climb \
         must drain from them (the climb drains the side tanks only; the middle tank's water is at x = 0 and cannot trim). \
         This is why every 500 kg design stalled at the hover in the previous map: its 512 kg of water all went to the 615 kg \
         middle tank, the side tanks stayed empty, and the climb had nothing to drain (capacity-saturated from its first \
         sample). It is the routing and the tank split, not the flow rate: a middle tank below the water less the climb's \
         side drain lets the same cargo climb and trim. {infeasible} of {} designs are infeasible and not flown; {} feasible \
         designs flown with the variable-property-aware controller.\n\n\
         Cells: verdict (`cap`: exceeds capacity, `trim`: trim unreachable, not flown) and Pi_HPC.\n\n{grid}\n\
         Pass fraction on feasible designs: {pass_lo}/{n_lo} below Pi_HPC = 1, {pass_hi}/{n_hi} at or above; \
         {pass_authority}/{n_authority} at Pi_HPC >= {AUTHORITY_PI_HPC}. Their steady-climb pitch RMS: mean {rms_mean:.3} deg, \
         standard deviation {rms_sd:.3} deg, largest {rms_max:.3} deg against the 1 deg limit.\n\n\
         **Where designs start to pass** (per feasible cargo and capacity row: the smallest Pi_HPC from which every larger one \
         passes; the paper's conceptual threshold is 1):\n\n{threshold_table}\n\
         **Failures of feasible designs** (the failed criteria; the plan's water [front, middle, rear] at the hover and \
         the end, and the design's capacity ratio against its cargo's trim boundary):\n\n{failure_list}\n\
         **Boundaries** (per cargo: the capacity ratio above which the tanks hold the hover's water, and below which the sides \
         get what the climb drains):\n\n{boundary_table}\n\
         Transient loads (per feasible row, peak model line load / suction-line estimate, kN, at 10 and 40 L/s):\n\n{load_table}\n\
         Per design (all {}, with the reason for every infeasible design and every failure): `design/designs.csv`; flown cases \
         `design/cases.csv`, `design/results.json`.\n",
        points.len(),
        outcomes.len(),
        points.len(),
        scales = CAPACITY_SCALES.map(|s| format!("{s}")).join(", "),
        grid = grid_table(&points),
        threshold_table = threshold_table(&thresholds),
        failure_list = failure_list(&points, &boundaries),
        boundary_table = boundary_table(&boundaries),
        load_table = load_table(&rows),
    );
    Ok(Summary::of_outcomes(
        "design",
        "Pi_HPC design screening over capacity (Figure 17 made quantitative)",
        ctx.threads,
        &outcomes,
        claims,
        body,
        figures,
    ))
}

/// Per cargo, the feasible region's edges in capacity ratio over the cargo's Pi_HPC range.
struct Boundary {
    cargo_kg: f64,
    pi_range: (f64, f64),
    capacity_ratio: f64,
    trim_ratio: f64,
}

/// The flown designs grouped by (cargo, capacity scale), each row in ascending Q_max.
fn feasible_rows(points: &[Point]) -> Vec<Vec<&Point>> {
    let mut rows: Vec<Vec<&Point>> = Vec::new();
    for p in points.iter().filter(|p| p.flown()) {
        match rows.last_mut() {
            Some(row) if row[0].cargo_kg == p.cargo_kg && row[0].capacity_scale == p.capacity_scale => row.push(p),
            _ => rows.push(vec![p]),
        }
    }
    rows
}

/// The smallest Pi_HPC of `row` from which every design passes, if its largest passes.
fn passing_from(row: &[&Point]) -> Option<f64> {
    let first_of_tail = row.iter().rposition(|p| !p.passed()).map_or(0, |k| k + 1);
    row.get(first_of_tail).map(|p| p.pi_hpc)
}

fn grid_table(points: &[Point]) -> String {
    let mut table = String::from("| M_cargo [kg] | scale | capacity ratio |");
    for q in flows_m3_s() {
        table.push_str(&format!(" {:.0} L/s |", q * 1e3));
    }
    table.push_str(&format!("\n|---|---|---|{}\n", "---|".repeat(flows_m3_s().len())));
    for m in cargo_masses_kg() {
        for s in CAPACITY_SCALES {
            let row: Vec<&Point> = points.iter().filter(|p| p.cargo_kg == m && p.capacity_scale == s).collect();
            table.push_str(&format!("| {m:.0} | {s} | {:.2} |", row[0].capacity_ratio));
            for p in row {
                let verdict = match (p.pass, p.feasibility) {
                    (Some(true), _) => "pass",
                    (Some(false), _) => "FAIL",
                    (None, Class::ExceedsCapacity) => "cap",
                    (None, _) => "trim",
                };
                table.push_str(&format!(" {verdict} {:.2} |", p.pi_hpc));
            }
            table.push('\n');
        }
    }
    table
}

fn threshold_table(thresholds: &[(f64, f64, f64, Option<f64>)]) -> String {
    let mut table = String::from("| M_cargo [kg] | scale | capacity ratio | passes from Pi_HPC |\n|---|---|---|---|\n");
    for (m, s, ratio, from) in thresholds {
        let from = from.map_or("none passes at 40 L/s".to_owned(), |pi| format!("{pi:.2}"));
        table.push_str(&format!("| {m:.0} | {s} | {ratio:.2} | {from} |\n"));
    }
    table
}

fn failure_list(points: &[Point], boundaries: &[Boundary]) -> String {
    let kg = |w: [f64; 3]| format!("[{:.0}, {:.0}, {:.0}]", w[0], w[1], w[2]);
    let failed: Vec<String> = points
        .iter()
        .filter(|p| p.pass == Some(false))
        .map(|p| {
            let trim_ratio = boundaries.iter().find(|b| b.cargo_kg == p.cargo_kg).map_or(f64::NAN, |b| b.trim_ratio);
            format!(
                "- {:.0} kg, scale {}, {:.0} L/s (Pi_HPC {:.2}): {} (plan {} kg -> {} kg; capacity ratio {:.2}, trim boundary {:.2})\n",
                p.cargo_kg,
                p.capacity_scale,
                p.q_max_m3_s * 1e3,
                p.pi_hpc,
                p.reason,
                kg(p.plan_hover_kg),
                kg(p.plan_end_kg),
                p.capacity_ratio,
                trim_ratio
            )
        })
        .collect();
    if failed.is_empty() { "none\n".to_owned() } else { failed.concat() }
}

fn boundary_table(boundaries: &[Boundary]) -> String {
    let mut table = String::from("| M_cargo [kg] | tanks hold the water from ratio | sides get enough up to ratio |\n|---|---|---|\n");
    for b in boundaries {
        table.push_str(&format!("| {:.0} | {:.3} | {:.3} |\n", b.cargo_kg, b.capacity_ratio, b.trim_ratio));
    }
    table
}

fn load_table(rows: &[Vec<&Point>]) -> String {
    let mut table = String::from("| M_cargo [kg] | scale | 10 L/s | 40 L/s |\n|---|---|---|---|\n");
    for row in rows {
        let (lo, hi) = (row[0], row[row.len() - 1]);
        table.push_str(&format!(
            "| {:.0} | {} | {:.2} / {:.2} | {:.2} / {:.2} |\n",
            lo.cargo_kg,
            lo.capacity_scale,
            lo.peak_line_force_n / 1e3,
            lo.suction_load_estimate_n / 1e3,
            hi.peak_line_force_n / 1e3,
            hi.suction_load_estimate_n / 1e3
        ));
    }
    table
}

/// `designs.csv`: every design with its class, verdict and reason.
fn write_designs_csv(path: &std::path::Path, points: &[Point]) -> Result<()> {
    let mut w = csv::Writer::from_path(path)?;
    w.write_record([
        "q_max_m3_s", "cargo_kg", "capacity_scale", "capacity_ratio", "pi_hpc", "feasibility", "flown", "pass", "reason",
        "plan_hover_front_kg", "plan_hover_middle_kg", "plan_hover_rear_kg", "plan_end_front_kg", "plan_end_middle_kg", "plan_end_rear_kg",
        "peak_abs_line_force_n", "suction_load_estimate_n", "altitude_error_m", "pitch_rms_deg", "saturation_fraction",
    ])?;
    for p in points {
        let pass = p.pass.map_or(String::new(), |b| b.to_string());
        w.write_record([
            p.q_max_m3_s.to_string(),
            p.cargo_kg.to_string(),
            p.capacity_scale.to_string(),
            p.capacity_ratio.to_string(),
            p.pi_hpc.to_string(),
            p.feasibility.name().to_owned(),
            p.flown().to_string(),
            pass,
            p.reason.clone(),
            p.plan_hover_kg[0].to_string(),
            p.plan_hover_kg[1].to_string(),
            p.plan_hover_kg[2].to_string(),
            p.plan_end_kg[0].to_string(),
            p.plan_end_kg[1].to_string(),
            p.plan_end_kg[2].to_string(),
            p.peak_line_force_n.to_string(),
            p.suction_load_estimate_n.to_string(),
            p.altitude_error_m.to_string(),
            p.pitch_rms_deg.to_string(),
            p.saturation_fraction.to_string(),
        ])?;
    }
    w.flush()?;
    Ok(())
}

/// `rho_tau` = rho_w tau_resp (kg s/m^3), the slope of the Pi_HPC = 1 ray.
fn figure_17(points: &[Point], boundaries: &[Boundary], rho_tau: f64) -> Sheet {
    let (q_lo, q_hi) = (flows_m3_s()[0] * 1e3, flows_m3_s()[6] * 1e3);
    let (m_lo, m_hi) = (cargo_masses_kg()[0], cargo_masses_kg()[4]);
    let pick = |pred: &dyn Fn(&Point) -> bool, xy: &dyn Fn(&Point) -> (f64, f64)| -> Vec<(f64, f64)> {
        points.iter().filter(|p| pred(p)).map(xy).collect()
    };
    let at_map = |p: &Point| (p.pi_hpc, p.capacity_ratio);
    let mut capacity = Chart::new("(a) feasible designs over authority and capacity", "Pi_HPC [-]", "capacity ratio rho_w V_tanks / M_cargo [-]")
        .reference("Pi_HPC = 1", 1.0, false, GREY, Stroke::Solid)
        .log_x()
        .log_y();
    for (k, b) in boundaries.iter().enumerate() {
        let (lo, hi) = b.pi_range;
        let label = |what: &str| if k == 0 { what.to_owned() } else { String::new() };
        capacity = capacity
            .line(label("capacity boundary (per cargo)"), vec![(lo, b.capacity_ratio), (hi, b.capacity_ratio)], RED, Stroke::Dashed)
            .line(label("trim boundary (per cargo)"), vec![(lo, b.trim_ratio), (hi, b.trim_ratio)], ORANGE, Stroke::Dashed)
            .text(format!("{:.0} kg", b.cargo_kg), (hi, b.trim_ratio), GREY);
    }
    let capacity = capacity
        .markers("pass", pick(&|p| p.passed(), &at_map), GREEN, Shape::Circle)
        .markers("fail", pick(&|p| p.pass == Some(false), &at_map), RED, Shape::Cross)
        .markers("exceeds capacity (not flown)", pick(&|p| p.feasibility == Class::ExceedsCapacity, &at_map), RED, Shape::OpenCircle)
        .markers("trim unreachable (not flown)", pick(&|p| p.feasibility == Class::TrimUnreachable, &at_map), ORANGE, Shape::OpenCircle);
    let margin = (0.05 * (q_hi - q_lo), 0.06 * (m_hi - m_lo));
    let mut map = Chart::new("(b) capacity scale 1: pass/fail with Pi_HPC contours", "maximum ballast flow Q_max [L/s]", "cargo mass M_cargo [kg]")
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
    let unit = |p: &Point| p.capacity_scale == 1.0;
    let at_flow = |p: &Point| (p.q_max_m3_s * 1e3, p.cargo_kg);
    let map = map
        .markers("pass", pick(&|p| unit(p) && p.passed(), &at_flow), GREEN, Shape::Circle)
        .markers("fail", pick(&|p| unit(p) && p.pass == Some(false), &at_flow), RED, Shape::Cross)
        .markers("infeasible (not flown)", pick(&|p| unit(p) && !p.flown(), &at_flow), GREY, Shape::OpenCircle);
    // per cargo, its smallest feasible capacity scale of at least 1 (the nominal tanks where they suffice)
    let load_rows: Vec<Vec<&Point>> = cargo_masses_kg()
        .iter()
        .filter_map(|&m| {
            CAPACITY_SCALES.iter().filter(|&&s| s >= 1.0).find_map(|&s| {
                let row: Vec<&Point> = points.iter().filter(|p| p.cargo_kg == m && p.capacity_scale == s && p.flown()).collect();
                (!row.is_empty()).then_some(row)
            })
        })
        .collect();
    let by_flow = |title: &str, y: &str, load: fn(&Point) -> f64| {
        let mut chart = Chart::new(title, "maximum ballast flow Q_max [L/s]", y);
        for (k, row) in load_rows.iter().enumerate() {
            let line: Vec<(f64, f64)> = row.iter().map(|p| (p.q_max_m3_s * 1e3, load(p) / 1e3)).collect();
            let colour = CYCLE[k % CYCLE.len()];
            let label = format!("{:.0} kg, scale {}", row[0].cargo_kg, row[0].capacity_scale);
            chart = chart.line("", line.clone(), colour, Stroke::Solid).markers(label, line, colour, Shape::Circle);
        }
        chart
    };
    let at_error = |p: &Point| (p.pi_hpc, p.altitude_error_m.min(1e3));
    let error = Chart::new("(e) final-altitude error (flown designs)", "Pi_HPC [-]", "|h_end - 167 m| [m] (capped at 1000)")
        .markers("pass", pick(&|p| p.passed(), &at_error), GREEN, Shape::Circle)
        .markers("fail", pick(&|p| p.pass == Some(false), &at_error), RED, Shape::Cross)
        .target("5 m limit", MAX_ALTITUDE_ERROR_M, RED)
        .reference("Pi_HPC = 1", 1.0, false, GREY, Stroke::Dotted)
        .log_x()
        .log_y();
    // the binding margin of the designs that climb: the steady-climb pitch RMS
    let at_rms = |p: &Point| (p.pi_hpc, p.pitch_rms_deg);
    let climbing = |p: &Point| p.flown() && p.altitude_error_m <= MAX_ALTITUDE_ERROR_M;
    let pitch = Chart::new("(f) steady-climb pitch RMS (flown designs that reach 167 m)", "Pi_HPC [-]", "pitch RMS, climb+300 [deg]")
        .markers("pass", pick(&|p| climbing(p) && p.passed(), &at_rms), GREEN, Shape::Circle)
        .markers("fail", pick(&|p| climbing(p) && !p.passed(), &at_rms), RED, Shape::Cross)
        .target("1 deg limit", MAX_PITCH_RMS_DEG, RED)
        .reference("Pi_HPC = 1", 1.0, false, GREY, Stroke::Dotted)
        .log_x();
    Sheet::new(
        vec![
            capacity,
            map,
            by_flow("(c) model line load against maximum flow", "peak |line force z| [kN]", |p| p.peak_line_force_n),
            by_flow("(d) suction-line load estimate against maximum flow", "rho L_eff max|dQ_pump/dt| [kN]", |p| p.suction_load_estimate_n),
            error,
            pitch,
        ],
        2,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(pi_hpc: f64, pass: Option<bool>) -> Point {
        Point {
            q_max_m3_s: 0.0,
            cargo_kg: 0.0,
            capacity_scale: 1.0,
            capacity_ratio: 1.0,
            pi_hpc,
            feasibility: Class::Feasible,
            reason: String::new(),
            plan_hover_kg: [0.0; 3],
            plan_end_kg: [0.0; 3],
            pass,
            peak_line_force_n: 0.0,
            suction_load_estimate_n: 0.0,
            altitude_error_m: 0.0,
            pitch_rms_deg: 0.0,
            saturation_fraction: 0.0,
        }
    }

    #[test]
    fn designs_pass_from_the_first_of_the_passing_tail() {
        let row = [point(0.7, Some(false)), point(1.0, Some(true)), point(1.4, Some(false)), point(1.7, Some(true)), point(2.0, Some(true))];
        assert_eq!(passing_from(&row.iter().collect::<Vec<_>>()), Some(1.7));
        let failing_last = [point(1.0, Some(true)), point(2.0, Some(false))];
        assert_eq!(passing_from(&failing_last.iter().collect::<Vec<_>>()), None);
        let all = [point(1.0, Some(true)), point(2.0, Some(true))];
        assert_eq!(passing_from(&all.iter().collect::<Vec<_>>()), Some(1.0));
    }

    #[test]
    fn rows_group_the_flown_designs_of_one_cargo_and_capacity() {
        let mut points = vec![point(1.0, Some(true)), point(2.0, Some(false)), point(1.0, None)];
        points[2].feasibility = Class::TrimUnreachable;
        let mut other = point(3.0, Some(true));
        other.capacity_scale = 1.5;
        points.push(other);
        let rows = feasible_rows(&points);
        assert_eq!(rows.iter().map(Vec::len).collect::<Vec<_>>(), [2, 1]);
    }
}
