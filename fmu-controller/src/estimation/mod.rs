//! What the controller knows, from its design data and the measurements only (SPEC 11).
//!
//! Each sample turns the sensor readings into the states the control laws use:
//! - altitude: barometric altitude, its slow bias removed against the GNSS altitude (a
//!   running mean of the fixes until it has as many as the bias filter's time constant);
//! - altitude and climb rate from that and the vertical accelerometer ([`vertical_motion`]);
//! - attitude as measured, body rates low-passed;
//! - ballast water: the tank volumes propagated with the sbs's own routing and drain laws
//!   from the measured intake flow and valve positions, pulled towards the measured levels
//!   (level x floor area) with a time constant;
//! - the intake head the pump model misses, from the measured pump speed and flow
//!   ([`intake_head`]);
//! - cargo mass from the load cell (within 0 .. the design mass), its rate low-passed;
//! - mass, CG, inertia and dI_yy/dt from the design data plus water and cargo ([`mass`]);
//! - heaviness from the buoyancy model on the air data ([`mass`]) corrected by the vertical
//!   observer ([`vertical`]);
//! - the persisting pitching moment from the pitch observer ([`pitch_moment`]).

pub mod intake_head;
pub mod mass;
pub mod pitch_moment;
pub mod rate_tracker;
pub mod vertical;
pub mod vertical_motion;

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::design::DesignData;
use crate::gains;
use crate::inverse::{Hydraulics, Route};
use crate::law::Measurements;
use crate::low_pass::low_pass;
use crate::physics::{G, RHO_WATER};
use intake_head::IntakeHeadObserver;
use mass::{AirData, MassInputs};
use fmu_airship::aerodynamics::Aerodynamics;
use pitch_moment::PitchMomentObserver;
use rate_tracker::RateTracker;
use vertical::HeavinessObserver;
use vertical_motion::VerticalMotionFilter;

/// One sample of the controller's inputs: the sensors FMU's measurement outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Readings {
    pub baro_altitude_m: f64,
    pub gnss_altitude_m: f64,
    /// Up positive.
    pub gnss_climb_rate_m_s: f64,
    /// Accelerometer: up positive, gravity removed.
    pub vertical_acceleration_m_s2: f64,
    /// Horizontal ground velocity in the heading frame [forward, right].
    pub gnss_horizontal_velocity_m_s: [f64; 2],
    pub roll_rad: f64,
    pub pitch_rad: f64,
    /// Gyro p, q, r.
    pub rates_rad_s: [f64; 3],
    /// [front, middle, rear].
    pub tank_levels_m: [f64; 3],
    pub load_cell_force_n: f64,
    pub pump_speed_rad_s: f64,
    /// Flow meter in the pump line.
    pub intake_flow_m3_s: f64,
    pub valve_positions: [f64; 3],
    pub air: AirData,
}

impl Readings {
    /// Rejects readings no sensor produces; the message names the FMU input.
    pub fn check(&self) -> Result<(), String> {
        let named = [
            ("baro_altitude", self.baro_altitude_m),
            ("gnss_altitude", self.gnss_altitude_m),
            ("gnss_climb_rate", self.gnss_climb_rate_m_s),
            ("vertical_acceleration", self.vertical_acceleration_m_s2),
            ("gnss_velocity_forward", self.gnss_horizontal_velocity_m_s[0]),
            ("gnss_velocity_right", self.gnss_horizontal_velocity_m_s[1]),
            ("ahrs_roll", self.roll_rad),
            ("ahrs_pitch", self.pitch_rad),
            ("gyro_p", self.rates_rad_s[0]),
            ("gyro_q", self.rates_rad_s[1]),
            ("gyro_r", self.rates_rad_s[2]),
            ("tank_level_front", self.tank_levels_m[0]),
            ("tank_level_middle", self.tank_levels_m[1]),
            ("tank_level_rear", self.tank_levels_m[2]),
            ("load_cell_force", self.load_cell_force_n),
            ("pump_speed_measured", self.pump_speed_rad_s),
            ("intake_flow", self.intake_flow_m3_s),
            ("valve_front_position", self.valve_positions[0]),
            ("valve_middle_position", self.valve_positions[1]),
            ("valve_rear_position", self.valve_positions[2]),
            ("static_pressure", self.air.static_pressure_pa),
            ("outside_air_temperature", self.air.outside_air_temperature_k),
            ("lifting_gas_temperature", self.air.lifting_gas_temperature_k),
        ];
        if let Some((name, value)) = named.iter().find(|(_, v)| !v.is_finite()) {
            return Err(format!("input '{name}' = {value} is not finite"));
        }
        let positive = [
            ("static_pressure", self.air.static_pressure_pa),
            ("outside_air_temperature", self.air.outside_air_temperature_k),
            ("lifting_gas_temperature", self.air.lifting_gas_temperature_k),
        ];
        if let Some((name, value)) = positive.iter().find(|(_, v)| *v <= 0.0) {
            return Err(format!("input '{name}' = {value} must be > 0"));
        }
        Ok(())
    }
}

fn shared_design_aerodynamics() -> Arc<Aerodynamics> {
    Arc::new(vertical::design_aerodynamics())
}

/// The controller's estimator state.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Estimator {
    design: DesignData,
    period_s: f64,
    /// Before the first sample: the volumes start from the first levels.
    volumes_m3: Option<[f64; 3]>,
    baro_bias_m: f64,
    /// Samples the baro bias has averaged.
    baro_bias_samples: u64,
    intake_head: IntakeHeadObserver,
    /// The measured pump speed through the flow meter's lag (rad/s).
    lagged_pump_speed_rad_s: Option<f64>,
    /// The gyro rates, low-passed (rad/s).
    rates_rad_s: Option<[f64; 3]>,
    /// The temperature readings, low-passed [outside air, lifting gas] (K).
    temperatures_k: Option<[f64; 2]>,
    /// Started at the first sample.
    vertical_motion: Option<VerticalMotionFilter>,
    previous_cargo_kg: Option<f64>,
    /// The load-cell force (N), tracked.
    load_cell: Option<RateTracker>,
    cargo_rate_kg_s: f64,
    /// Started at the first sample from the weigh-off.
    heaviness: Option<HeavinessObserver>,
    pitch_moment: PitchMomentObserver,
    /// The ship's aerodynamic model (design data; rebuilt, not serialized), shared: a
    /// sample works on a copy of the estimator, which must not copy the tables.
    #[serde(skip, default = "shared_design_aerodynamics")]
    aerodynamics: Arc<Aerodynamics>,
}

impl Estimator {
    pub fn new(design: DesignData, period_s: f64) -> Self {
        Self {
            design,
            period_s,
            volumes_m3: None,
            baro_bias_m: 0.0,
            baro_bias_samples: 0,
            intake_head: IntakeHeadObserver::new(-gains::INTAKE_HEAD_START_MARGIN_M),
            lagged_pump_speed_rad_s: None,
            temperatures_k: None,
            rates_rad_s: None,
            vertical_motion: None,
            previous_cargo_kg: None,
            load_cell: None,
            cargo_rate_kg_s: 0.0,
            heaviness: None,
            pitch_moment: PitchMomentObserver::new(gains::PITCH_MOMENT_OBSERVER_S),
            aerodynamics: shared_design_aerodynamics(),
        }
    }

    /// One sample: the readings, the fill split the controller commanded over the last
    /// sample (where the pump water went) and the hydraulics. Returns the law's states.
    pub fn update(&mut self, r: &Readings, split: f64, hydraulics: &Hydraulics) -> Measurements {
        let t = self.period_s;

        // altitude: the baro's slow bias against the GNSS, a running mean of the fixes and
        // its zero prior (gain 1/n) until n reaches the filter's memory tau/T, then the
        // low-pass: one fix is 2 m off, and the intake head depends on the altitude
        self.baro_bias_samples += 1;
        let memory_s = ((gains::BARO_BIAS_PRIOR_SAMPLES + (self.baro_bias_samples - 1) as f64) * t)
            .min(gains::BARO_BIAS_FILTER_S);
        self.baro_bias_m = low_pass(self.baro_bias_m, r.baro_altitude_m - r.gnss_altitude_m, memory_s, t);
        // the filter runs on the raw baro altitude: its climb rate does not see the bias
        // estimate converge (a start 1 m off read as 0.25 m/s of climb)
        let vertical_motion = self.vertical_motion.get_or_insert_with(|| {
            VerticalMotionFilter::new(
                gains::VERTICAL_MOTION_FILTER_BANDWIDTH_1_S,
                r.baro_altitude_m,
                r.gnss_climb_rate_m_s,
            )
        });
        let (baro_altitude_m, climb_rate_m_s) =
            vertical_motion.update(r.vertical_acceleration_m_s2, r.baro_altitude_m, t);
        let altitude_m = baro_altitude_m - self.baro_bias_m;
        let acceleration_up_m_s2 = vertical_motion.corrected_acceleration_m_s2(r.vertical_acceleration_m_s2);

        // the intake: the flow meter (a reading within its zero offset is no flow), and what
        // it says about the head the pump model misses
        let intake_m3_s =
            if r.intake_flow_m3_s > gains::INTAKE_FLOW_CUTOFF_M3_S { r.intake_flow_m3_s } else { 0.0 };
        let levels_m3 = r.tank_levels_m.map(|l| l * hydraulics.floor_area_m2());
        let previous = *self.volumes_m3.get_or_insert(levels_m3);
        let route = Route {
            split,
            volumes_m3: previous,
            altitude_m,
            pitch_rad: r.pitch_rad,
            roll_rad: r.roll_rad,
            head_correction_m: 0.0,
        };
        // the pump speed through the flow meter's lag: the speed the reading belongs to
        let lagged_speed_rad_s = self.lagged_pump_speed_rad_s.get_or_insert(r.pump_speed_rad_s);
        *lagged_speed_rad_s = low_pass(*lagged_speed_rad_s, r.pump_speed_rad_s, gains::INTAKE_FLOW_METER_LAG_S, t);
        let steady = (r.pump_speed_rad_s - *lagged_speed_rad_s).abs() <= gains::STEADY_PUMP_SPEED_BAND_RAD_S;
        let head_correction_m = if r.pump_speed_rad_s <= gains::PUMP_STOPPED_SPEED_RAD_S {
            self.intake_head
                .stopped(-gains::INTAKE_HEAD_START_MARGIN_M, gains::INTAKE_HEAD_RESTART_MARGIN_M)
        } else {
            self.intake_head.update(
                hydraulics.intake_head_evidence(&route, r.pump_speed_rad_s, intake_m3_s, steady),
                gains::INTAKE_HEAD_FILTER_S,
                gains::INTAKE_HEAD_CORRECTION_LIMIT_M,
                t,
            )
        };

        // ballast water: the measured intake and the drain law, pulled to the measured levels
        let (predicted, net_m3_s) =
            hydraulics.advance_volumes(previous, split, intake_m3_s, r.valve_positions, t);
        let capacities = hydraulics.capacities_m3();
        let volumes = [0, 1, 2].map(|k| {
            low_pass(predicted[k], levels_m3[k], gains::TANK_LEVEL_FILTER_S, t).clamp(0.0, capacities[k])
        });
        self.volumes_m3 = Some(volumes);

        // cargo from the load cell, its force tracked with its rate
        // (gains::LOAD_CELL_TRACKER_BANDWIDTH_1_S): it carries m_c (g cos(theta) cos(phi) +
        // a_up), the cargo's weight and its share of the ship's vertical acceleration (1 kg
        // per 0.01 m/s^2, the whole descent's start)
        let force_n = self
            .load_cell
            .get_or_insert(RateTracker::new(r.load_cell_force_n))
            .update(r.load_cell_force_n, gains::LOAD_CELL_TRACKER_BANDWIDTH_1_S, t);
        let gravity_z = G * r.pitch_rad.cos() * r.roll_rad.cos() + acceleration_up_m_s2;
        let cargo_kg = (force_n / gravity_z).clamp(0.0, self.design.cargo_design_mass_kg);
        if let Some(previous) = self.previous_cargo_kg {
            let rate_kg_s = (cargo_kg - previous) / t;
            self.cargo_rate_kg_s = low_pass(self.cargo_rate_kg_s, rate_kg_s, gains::CARGO_RATE_FILTER_S, t);
        }
        self.previous_cargo_kg = Some(cargo_kg);

        // body rates: the gyros averaged (see gains::GYRO_FILTER_S)
        let rates = self.rates_rad_s.get_or_insert(r.rates_rad_s);
        *rates = [0, 1, 2].map(|k| low_pass(rates[k], r.rates_rad_s[k], gains::GYRO_FILTER_S, t));
        let rates_rad_s = *rates;

        // air data: the temperatures averaged (see gains::AIR_TEMPERATURE_FILTER_S)
        let measured_k = [r.air.outside_air_temperature_k, r.air.lifting_gas_temperature_k];
        let temperatures_k = self.temperatures_k.get_or_insert(measured_k);
        *temperatures_k = [0, 1].map(|k| {
            low_pass(temperatures_k[k], measured_k[k], gains::AIR_TEMPERATURE_FILTER_S, t)
        });
        let air = AirData {
            outside_air_temperature_k: temperatures_k[0],
            lifting_gas_temperature_k: temperatures_k[1],
            ..r.air
        };
        let ship = mass::ship_mass(
            &self.design,
            &MassInputs {
                cargo_mass_kg: cargo_kg,
                cargo_mass_rate_kg_s: self.cargo_rate_kg_s,
                water_kg: volumes.map(|v| RHO_WATER * v),
                water_rate_kg_s: net_m3_s.map(|q| RHO_WATER * q),
                tank_positions_m: hydraulics.tank_positions_m(),
                air,
            },
        );
        let flight = vertical::FlightState {
            air_density_kg_m3: mass::air_density_kg_m3(&air),
            horizontal_velocity_m_s: r.gnss_horizontal_velocity_m_s,
            roll_rad: r.roll_rad,
            pitch_rad: r.pitch_rad,
            rates_rad_s,
        };
        let aerodynamics = &self.aerodynamics;
        let weigh_off_kg = self.design.weigh_off_heaviness_kg;
        let observer = self.heaviness.get_or_insert_with(|| {
            HeavinessObserver::new(
                gains::HEAVINESS_OBSERVER_BANDWIDTH_1_S,
                climb_rate_m_s,
                weigh_off_kg - ship.air_data_heaviness_kg,
            )
        });
        let heaviness_kg = observer.update(
            ship.air_data_heaviness_kg,
            |climb_rate_m_s| flight.aerodynamic_lift_kg(aerodynamics, climb_rate_m_s),
            ship.mass_kg + gains::VERTICAL_ADDED_MASS_KG,
            climb_rate_m_s,
            t,
        );
        let persisting_moment_n_m = self.pitch_moment.update(
            r.pitch_rad,
            rates_rad_s[1],
            ship.mass_kg,
            ship.cg_m,
            ship.inertia_kg_m2[1],
            t,
        );
        Measurements {
            altitude_m,
            climb_rate_m_s,
            roll_rad: r.roll_rad,
            pitch_rad: r.pitch_rad,
            roll_rate_rad_s: rates_rad_s[0],
            pitch_rate_rad_s: rates_rad_s[1],
            yaw_rate_rad_s: rates_rad_s[2],
            mass_kg: ship.mass_kg,
            cg_x_m: ship.cg_m[0],
            cg_z_m: ship.cg_m[1],
            inertia_xx_kg_m2: ship.inertia_kg_m2[0],
            inertia_yy_kg_m2: ship.inertia_kg_m2[1],
            inertia_zz_kg_m2: ship.inertia_kg_m2[2],
            inertia_xz_kg_m2: ship.inertia_kg_m2[3],
            inertia_yy_rate_kg_m2_s: ship.inertia_yy_rate_kg_m2_s,
            static_heaviness_kg: heaviness_kg,
            persisting_pitch_moment_n_m: persisting_moment_n_m,
            connection_force_n: r.load_cell_force_n,
            cargo_mass_rate_kg_s: self.cargo_rate_kg_s,
            tank_volumes_m3: volumes,
            intake_head_correction_m: head_correction_m,
            intake_flow_m3_s: intake_m3_s,
        }
    }
}
