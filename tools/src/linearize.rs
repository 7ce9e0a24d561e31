//! `tools linearize`: the descent loop linearised about the hover reference state by finite
//! differences through the airship FMU (paper section 3.1, eqs. 15-19; SPEC 7).
//!
//! The reference state is the end of the descent: level, at the hover altitude (3 m), sinking
//! at the descent speed (0.7 m/s), cargo attached, the ballast water in the middle tank at
//! the amount that makes this a steady descent (heaviness = drag). Every evaluation is a
//! fresh FMU instance set to a perturbed state; its outputs after initialization (computed
//! from the start state, no time step) give the vertical acceleration, the heaviness and the
//! mass. Central differences then identify the local model
//!
//! ```text
//!     M_ref dV' + D dV + K dz = g dm_w        (V sink speed, z = -h, m_w ballast water)
//! ```
//!
//! i.e. the paper's eq. 18, G(s) = dV(s) / U_m(s) = g / (s (M_ref s + D)) with U_m = s dm_w,
//! plus the altitude stiffness K of the lift gradient that eq. 18 leaves out (2.6 N/m, SPEC 5).
//! With the controller's final gains (crate `fmu-controller`, module `gains`) it reports the
//! closed-loop poles of the descent-speed loop as implemented (PD on the climb rate with its
//! derivative filter, the mass balance over the horizon T, the pump servo's lag), the same
//! with the hover's altitude loop, the poles of the paper's eq. 19 reading with the
//! identified M_ref and D, and the paper's scalar diagnostic pole -Kp / (1 + Kd).

use std::fmt;
use std::path::Path;

use anyhow::{Context as _, Result};
use fmu_controller::gains;
use fmu_sbs::SbsParams;
use nalgebra::DMatrix;
use serde::Serialize;

use airship_cosim::fmi::{BaseType, Fmu, Logging};

/// Standard gravity (m/s^2).
const G: f64 = 9.80665;
/// Central-difference steps: ballast water (kg), sink speed (m/s), altitude (m).
const WATER_STEP_KG: f64 = 0.5;
const SPEED_STEP_M_S: f64 = 0.01;
const ALTITUDE_STEP_M: f64 = 0.5;

/// Where the descent loop is linearised.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Reference {
    pub altitude_m: f64,
    /// Sink speed, positive down (m/s).
    pub sink_speed_m_s: f64,
}

impl Default for Reference {
    /// The hover reference state of the mission: 3 m, arriving at the 0.7 m/s descent speed.
    fn default() -> Self {
        Self {
            altitude_m: gains::HOVER_ALTITUDE_M,
            sink_speed_m_s: gains::DESCENT_SPEED_M_S,
        }
    }
}

/// The identified local vertical dynamics.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Identified {
    /// Ballast water of the steady descent at the reference (kg).
    pub water_kg: f64,
    /// Ballast water that makes the ship neutral at the reference altitude (kg).
    pub neutral_water_kg: f64,
    /// Total mass at the reference (kg).
    pub total_mass_kg: f64,
    /// Equivalent mass M_ref = g / (d V' / d m_w) (kg).
    pub mass_ref_kg: f64,
    /// Damping D = -M_ref d V' / d V (N s/m).
    pub damping_n_s_m: f64,
    /// Altitude stiffness K = M_ref d V' / d h (N/m), the lift gradient's.
    pub stiffness_n_m: f64,
    /// Vertical acceleration left at the reference state (m/s^2, should be ~0).
    pub residual_accel_m_s2: f64,
}

/// A complex pole (1/s).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Pole {
    pub re: f64,
    pub im: f64,
}

impl fmt::Display for Pole {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.im.abs() < 1e-12 {
            write!(f, "{:.4}", self.re)
        } else {
            write!(
                f,
                "{:.4} {} {:.4}i",
                self.re,
                if self.im < 0.0 { "-" } else { "+" },
                self.im.abs()
            )
        }
    }
}

/// The controller terms of the descent loop (crate `fmu-controller`'s final values).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct DescentGains {
    pub kp: f64,
    pub kd: f64,
    /// Time constant of the derivative filter (s).
    pub derivative_filter_s: f64,
    /// Mass-balance horizon T (s).
    pub mass_horizon_s: f64,
    /// Pump servo time constant gamma T_c,p (s).
    pub pump_lag_s: f64,
    /// Gain of the hover's altitude loop v_d = k (h_hover - h) (1/s).
    pub altitude_gain_1_s: f64,
}

impl Default for DescentGains {
    fn default() -> Self {
        let sbs = SbsParams::default();
        Self {
            kp: gains::DESCENT_SPEED.kp,
            kd: gains::DESCENT_SPEED.kd,
            derivative_filter_s: gains::DESCENT_DERIVATIVE_FILTER_S,
            mass_horizon_s: gains::HOVER_MASS_HORIZON_S,
            pump_lag_s: sbs.gamma * sbs.pump_time_constant_s,
            altitude_gain_1_s: gains::HOVER_APPROACH_GAIN_1_S,
        }
    }
}

/// Everything `tools linearize` reports.
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    pub reference: Reference,
    pub plant: Identified,
    pub gains: DescentGains,
    /// Plant time constant M_ref / D (s).
    pub plant_time_constant_s: f64,
    /// The paper's scalar diagnostic pole -Kp / (1 + Kd) (1/s).
    pub paper_scalar_pole: f64,
    /// Roots of the paper's eq. 19, M_ref s^2 + (D + g Kd) s + g Kp, with the identified plant.
    pub paper_eq19_poles: Vec<Pole>,
    /// Descent-speed loop as implemented.
    pub speed_loop_poles: Vec<Pole>,
    /// The same closed by the hover's altitude loop, with the lift stiffness K.
    pub hover_loop_poles: Vec<Pole>,
    /// The implemented speed loop in its ideal limit (no lags, M_ref = m, D = 0): -Kp/(1+Kd).
    pub ideal_limit_poles: Vec<Pole>,
}

/// The airship FMU, evaluated at chosen states.
struct Plant {
    fmu: Fmu,
    /// Middle-tank floor, where the descent's water is (the sbs fills it first).
    tank_m: [f64; 3],
}

/// What one evaluation reads.
#[derive(Clone, Copy, Debug)]
struct Sample {
    /// Downward acceleration, d w / dt at level attitude (m/s^2).
    accel_down_m_s2: f64,
    heaviness_kg: f64,
    total_mass_kg: f64,
}

impl Plant {
    fn open(path: &Path) -> Result<Self> {
        let fmu = Fmu::open(path).with_context(|| format!("opening {}", path.display()))?;
        let identifier = &fmu.model_description().co_simulation.model_identifier;
        anyhow::ensure!(
            identifier == "airship",
            "{} is '{identifier}', not the airship FMU",
            path.display()
        );
        Ok(Self {
            fmu,
            tank_m: SbsParams::default().tanks[1].position_m,
        })
    }

    /// A fresh instance at rest in attitude, at `altitude_m`, sinking at `sink_m_s`, with
    /// `water_kg` of ballast in the middle tank; the outputs right after initialization.
    fn evaluate(&self, altitude_m: f64, sink_m_s: f64, water_kg: f64) -> Result<Sample> {
        let md = self.fmu.model_description();
        let vr = |name: &str| md.value_reference(name, BaseType::Real);
        let [x, y, z] = self.tank_m;
        // the point mass's first moment and inertia tensor about O_b (I_xz = -m x z)
        let ballast = [
            ("ballast_mass", water_kg),
            ("ballast_first_moment_x", water_kg * x),
            ("ballast_first_moment_y", water_kg * y),
            ("ballast_first_moment_z", water_kg * z),
            ("ballast_inertia_xx", water_kg * (y * y + z * z)),
            ("ballast_inertia_yy", water_kg * (x * x + z * z)),
            ("ballast_inertia_zz", water_kg * (x * x + y * y)),
            ("ballast_inertia_xy", -water_kg * x * y),
            ("ballast_inertia_xz", -water_kg * x * z),
            ("ballast_inertia_yz", -water_kg * y * z),
        ];
        let mut slave = self.fmu.instantiate(
            "linearize",
            Logging {
                logging_on: false,
                echo: false,
            },
        )?;
        let state = [("initial_altitude", altitude_m), ("initial_w", sink_m_s)];
        for (name, value) in state.iter().chain(&ballast) {
            slave.set_real(&[vr(name)?], &[*value])?;
        }
        slave.setup_experiment(None, 0.0, None)?;
        slave.enter_initialization_mode()?;
        slave.exit_initialization_mode()?;
        let names = ["w_dot", "static_heaviness", "total_mass", "pitch", "q"];
        let refs = names.iter().map(|n| vr(n)).collect::<Result<Vec<_>, _>>()?;
        let mut v = [0.0; 5];
        slave.get_real(&refs, &mut v)?;
        anyhow::ensure!(
            v[3] == 0.0 && v[4] == 0.0,
            "the reference state must be level and not rotating"
        );
        Ok(Sample {
            accel_down_m_s2: v[0],
            heaviness_kg: v[1],
            total_mass_kg: v[2],
        })
    }

    fn accel(&self, altitude_m: f64, sink_m_s: f64, water_kg: f64) -> Result<f64> {
        Ok(self
            .evaluate(altitude_m, sink_m_s, water_kg)?
            .accel_down_m_s2)
    }

    /// d(accel)/d(water) by central differences.
    fn accel_per_water(&self, r: &Reference, water_kg: f64) -> Result<f64> {
        let plus = self.accel(r.altitude_m, r.sink_speed_m_s, water_kg + WATER_STEP_KG)?;
        let minus = self.accel(r.altitude_m, r.sink_speed_m_s, water_kg - WATER_STEP_KG)?;
        Ok((plus - minus) / (2.0 * WATER_STEP_KG))
    }
}

/// Identifies M_ref, D and K about `reference` through the airship FMU at `airship_fmu`.
pub fn identify(airship_fmu: &Path, reference: &Reference) -> Result<Identified> {
    let plant = Plant::open(airship_fmu)?;
    let (h, v) = (reference.altitude_m, reference.sink_speed_m_s);
    // neutral water: the heaviness grows one to one with the water
    let dry = plant.evaluate(h, 0.0, 0.0)?;
    let neutral_water_kg = -dry.heaviness_kg;
    // the steady descent: Newton on the acceleration (linear in the water, so it converges
    // in one step; two more confirm it)
    let mut water_kg = neutral_water_kg;
    for _ in 0..3 {
        let a = plant.accel(h, v, water_kg)?;
        water_kg -= a / plant.accel_per_water(reference, water_kg)?;
    }
    let at = plant.evaluate(h, v, water_kg)?;
    let mass_ref_kg = G / plant.accel_per_water(reference, water_kg)?;
    let d_speed = (plant.accel(h, v + SPEED_STEP_M_S, water_kg)?
        - plant.accel(h, v - SPEED_STEP_M_S, water_kg)?)
        / (2.0 * SPEED_STEP_M_S);
    let d_altitude = (plant.accel(h + ALTITUDE_STEP_M, v, water_kg)?
        - plant.accel(h - ALTITUDE_STEP_M, v, water_kg)?)
        / (2.0 * ALTITUDE_STEP_M);
    Ok(Identified {
        water_kg,
        neutral_water_kg,
        total_mass_kg: at.total_mass_kg,
        mass_ref_kg,
        damping_n_s_m: -mass_ref_kg * d_speed,
        stiffness_n_m: mass_ref_kg * d_altitude,
        residual_accel_m_s2: at.accel_down_m_s2,
    })
}

/// Polynomials with ascending coefficients.
fn poly_mul(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut c = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            c[i + j] += x * y;
        }
    }
    c
}

fn poly_add(a: &[f64], b: &[f64]) -> Vec<f64> {
    (0..a.len().max(b.len()))
        .map(|i| a.get(i).copied().unwrap_or(0.0) + b.get(i).copied().unwrap_or(0.0))
        .collect()
}

/// Roots of a polynomial (ascending coefficients), as the eigenvalues of its companion
/// matrix, sorted by real part (slowest first).
fn roots(p: &[f64]) -> Vec<Pole> {
    let mut p = p.to_vec();
    while p.last() == Some(&0.0) {
        p.pop();
    }
    let n = p.len() - 1;
    if n == 0 {
        return Vec::new();
    }
    let lead = p[n];
    let mut companion = DMatrix::<f64>::zeros(n, n);
    for i in 1..n {
        companion[(i, i - 1)] = 1.0;
    }
    for i in 0..n {
        companion[(i, n - 1)] = -p[i] / lead;
    }
    let mut poles: Vec<Pole> = companion
        .complex_eigenvalues()
        .iter()
        .map(|z| Pole { re: z.re, im: z.im })
        .collect();
    poles.sort_by(|a, b| b.re.total_cmp(&a.re).then(b.im.total_cmp(&a.im)));
    poles
}

/// The descent loop as the controller implements it, in the climb rate c = -V (up):
/// plant M c' + D c + K (h - h_ref) = -g dm_w; PD a = Kp (c_d - c) - Kd c' / (1 + T_f s);
/// mass balance m_w' = (-dm_w - m a / g) / T delivered through the pump's lag 1 / (1 + T_a s).
/// Returns the characteristic polynomial of the speed loop (c_d = 0, K = 0) or, with
/// `altitude_loop`, of the hover (c_d = k (h_ref - h)).
fn implemented_loop(plant: &Identified, g: &DescentGains, altitude_loop: bool) -> Vec<f64> {
    let (m_ref, d, m) = (plant.mass_ref_kg, plant.damping_n_s_m, plant.total_mass_kg);
    let filter = [1.0, g.derivative_filter_s];
    // T s (1 + T_a s) + 1
    let mass_balance = [1.0, g.mass_horizon_s, g.mass_horizon_s * g.pump_lag_s];
    if altitude_loop {
        let vertical = [plant.stiffness_n_m, d, m_ref];
        let left = poly_mul(&poly_mul(&vertical, &mass_balance), &filter);
        let proportional = poly_mul(&filter, &[g.altitude_gain_1_s, 1.0])
            .iter()
            .map(|c| m * g.kp * c)
            .collect::<Vec<_>>();
        poly_add(&left, &poly_add(&proportional, &[0.0, 0.0, m * g.kd]))
    } else {
        let vertical = [d, m_ref];
        let left = poly_mul(&poly_mul(&vertical, &mass_balance), &filter);
        poly_add(
            &left,
            &[m * g.kp, m * (g.kp * g.derivative_filter_s + g.kd)],
        )
    }
}

/// Identifies the plant and closes the loops with the final gains.
pub fn analyse(airship_fmu: &Path, reference: &Reference) -> Result<Report> {
    let plant = identify(airship_fmu, reference)?;
    let g = DescentGains::default();
    let ideal = Identified {
        mass_ref_kg: plant.total_mass_kg,
        damping_n_s_m: 0.0,
        ..plant
    };
    let ideal_gains = DescentGains {
        derivative_filter_s: 0.0,
        mass_horizon_s: 0.0,
        pump_lag_s: 0.0,
        ..g
    };
    Ok(Report {
        reference: *reference,
        plant,
        gains: g,
        plant_time_constant_s: plant.mass_ref_kg / plant.damping_n_s_m,
        paper_scalar_pole: -g.kp / (1.0 + g.kd),
        paper_eq19_poles: roots(&[G * g.kp, plant.damping_n_s_m + G * g.kd, plant.mass_ref_kg]),
        speed_loop_poles: roots(&implemented_loop(&plant, &g, false)),
        hover_loop_poles: roots(&implemented_loop(&plant, &g, true)),
        ideal_limit_poles: roots(&implemented_loop(&ideal, &ideal_gains, false)),
    })
}

/// `tools linearize`: analyses the airship FMU at `airship_fmu` about the hover reference
/// state, writes `linearize.json` into `out_dir` and returns the report (its Display is the
/// terminal summary).
pub fn run(airship_fmu: &Path, out_dir: &Path) -> Result<Report> {
    let report = analyse(airship_fmu, &Reference::default())?;
    std::fs::create_dir_all(out_dir).with_context(|| format!("creating {}", out_dir.display()))?;
    let path = out_dir.join("linearize.json");
    std::fs::write(&path, serde_json::to_string_pretty(&report)?)
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(report)
}

fn list(poles: &[Pole]) -> String {
    poles
        .iter()
        .map(Pole::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let p = &self.plant;
        let g = &self.gains;
        writeln!(
            f,
            "descent loop about h = {} m, sinking at {} m/s (steady: {:.3} kg of water, neutral {:.3} kg; residual accel {:.1e} m/s^2)",
            self.reference.altitude_m, self.reference.sink_speed_m_s, p.water_kg, p.neutral_water_kg, p.residual_accel_m_s2
        )?;
        writeln!(
            f,
            "plant (finite differences through the airship FMU): M_ref = {:.2} kg (total mass {:.2} kg), D = {:.3} N s/m, K = {:.3} N/m",
            p.mass_ref_kg, p.total_mass_kg, p.damping_n_s_m, p.stiffness_n_m
        )?;
        writeln!(
            f,
            "G(s) = g / (s (M_ref s + D)) = 9.80665 / (s ({:.2} s + {:.3})), time constant M_ref/D = {:.1} s (paper eq. 18)",
            p.mass_ref_kg, p.damping_n_s_m, self.plant_time_constant_s
        )?;
        writeln!(
            f,
            "gains: Kp = {}, Kd = {}, derivative filter {} s, mass horizon {} s, pump lag {} s, hover altitude gain {} 1/s",
            g.kp, g.kd, g.derivative_filter_s, g.mass_horizon_s, g.pump_lag_s, g.altitude_gain_1_s
        )?;
        writeln!(f, "closed-loop poles (1/s):")?;
        writeln!(
            f,
            "  paper's scalar diagnostic -Kp/(1+Kd)          {:.4}",
            self.paper_scalar_pole
        )?;
        writeln!(
            f,
            "  implemented speed loop, ideal limit           {}",
            list(&self.ideal_limit_poles)
        )?;
        writeln!(
            f,
            "  implemented speed loop                        {}",
            list(&self.speed_loop_poles)
        )?;
        writeln!(
            f,
            "  implemented hover (altitude loop, stiffness)  {}",
            list(&self.hover_loop_poles)
        )?;
        write!(
            f,
            "  paper eq. 19 with M_ref, D (PD -> mass flow)  {}",
            list(&self.paper_eq19_poles)
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmu_airship::aero_table::AeroTable;
    use fmu_airship::atmosphere::isa;
    use fmu_airship::AirshipParams;

    /// The identified M_ref and D are the plant's: mass plus the vertical added mass
    /// rho_A V k2, and the derivative of the broadside drag q S_ref |C_Fz(90 deg)| at the
    /// descent speed, rho V S_ref |C_Fz(90 deg)|.
    #[test]
    fn identified_plant_matches_the_airship_parameters() {
        let report = analyse(&crate::test_fmus::path("airship"), &Reference::default()).unwrap();
        let p = AirshipParams::default();
        let plant = &report.plant;
        assert!(
            plant.residual_accel_m_s2.abs() < 1e-9,
            "{}",
            plant.residual_accel_m_s2
        );

        let added = p.added_mass_density_kg_m3 * p.envelope_volume_m3 * p.added_mass_k2;
        let expected_mass = plant.total_mass_kg + added;
        assert!(
            (plant.mass_ref_kg / expected_mass - 1.0).abs() < 1e-4,
            "{} vs {expected_mass}",
            plant.mass_ref_kg
        );

        let c_fz = AeroTable::default_table().coefficients(90f64.to_radians())[1].abs();
        let rho = isa(report.reference.altitude_m).density_kg_m3;
        let area = p.aero_reference_area_m2 * p.aero_area_scale;
        let expected_damping = rho * report.reference.sink_speed_m_s * area * c_fz;
        assert!(
            (plant.damping_n_s_m / expected_damping - 1.0).abs() < 0.01,
            "{} vs {expected_damping}",
            plant.damping_n_s_m
        );
        // the steady descent carries the drag as heaviness: q S |C_Fz| / g
        let drag_kg = 0.5 * rho * report.reference.sink_speed_m_s.powi(2) * area * c_fz / G;
        assert!((plant.water_kg - plant.neutral_water_kg - drag_kg).abs() < 0.01 * drag_kg);
        // the lift gradient of SPEC 5, -0.266 kg/m at 3 m: K = 0.266 g
        assert!(
            (plant.stiffness_n_m / (0.266 * G) - 1.0).abs() < 0.01,
            "{}",
            plant.stiffness_n_m
        );

        // the implemented loop reduces to the paper's pole in its ideal limit
        assert_eq!(report.ideal_limit_poles.len(), 1);
        let ideal = report.ideal_limit_poles[0];
        assert!((ideal.re - report.paper_scalar_pole).abs() < 1e-12 && ideal.im == 0.0);
        assert!((report.paper_scalar_pole + 0.4).abs() < 1e-15);
        // and it is stable as implemented
        for pole in report
            .speed_loop_poles
            .iter()
            .chain(&report.hover_loop_poles)
            .chain(&report.paper_eq19_poles)
        {
            assert!(pole.re < 0.0, "{report}");
        }
    }

    #[test]
    fn polynomial_roots_are_the_companion_eigenvalues() {
        // (s + 1)(s + 2)(s^2 + 2 s + 5): roots -1, -2, -1 +- 2i
        let p = poly_mul(&poly_mul(&[1.0, 1.0], &[2.0, 1.0]), &[5.0, 2.0, 1.0]);
        let r = roots(&p);
        assert_eq!(r.len(), 4);
        for (re, im) in [(-1.0, 2.0), (-1.0, 0.0), (-1.0, -2.0), (-2.0, 0.0)] {
            assert!(
                r.iter()
                    .any(|z| (z.re - re).abs() < 1e-9 && (z.im - im).abs() < 1e-9),
                "{r:?}"
            );
        }
        // slowest first
        assert!(r.windows(2).all(|w| w[0].re >= w[1].re - 1e-9), "{r:?}");
        assert_eq!(poly_add(&[1.0, 2.0], &[0.5, 0.0, 3.0]), vec![1.5, 2.0, 3.0]);
    }
}
