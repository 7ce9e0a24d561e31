//! The `sensors` FMU: [`Sensors`] behind the FMI 2.0 Co-Simulation interface.
//!
//! Readings are computed in DoStep from the inputs held over the step (no direct
//! feedthrough), so plant -> sensors -> controller adds exactly one macro step of delay in
//! a Jacobi master. The defaults of every parameter come from a named sensor class; README.md
//! lists them with their sources. Random-walk coefficients (unit per sqrt(s)) are declared in
//! the channel's unit: the value is the spread the walk reaches after 1 s.

use fmi2_export::{internal_steps, Context, Fmi2Model, Model, ModelError, StepWork, MAX_INTERNAL_STEPS_PER_DO_STEP};
use serde::{Deserialize, Serialize};

use crate::bias::BiasSpec;
use crate::channel::ChannelSpec;
use crate::channels::{ChannelId, Truth};
use crate::kinematics::BodyMotion;
use crate::quantisation::Readout;
use crate::sensors::{Sensors, SensorsConfig};

/// Sensors of the cargo airship's flight computer: barometric and GNSS altitude, GNSS climb rate, AHRS attitude, gyro rates, vertical accelerometer, tank levels, cargo load cell, pump tachometer, valve position feedback, air data and lifting-gas temperature, each with its own update rate, lag, latency, noise, bias and resolution; ideal = true passes the truth through unchanged.
#[derive(Fmi2Model, Clone, Serialize, Deserialize)]
#[fmi2(model_identifier = "sensors", stop_time = 1201.0, step_size = 0.01)]
pub struct SensorsFmu {
    /// Ideal sensors: every reading is its truth input, unchanged, at every step
    #[var(causality = "parameter", start = false)]
    pub ideal: bool,
    /// Seed of all sensor noise (each channel draws from its own stream of it)
    #[var(causality = "parameter", start = 1)]
    pub seed: i32,

    /// Barometer (MS5611 class) update period
    #[var(causality = "parameter", unit = "s", start = 0.02, min = 1e-4)]
    pub baro_update_period: f64,
    /// Barometer first-order lag time constant (0: none)
    #[var(causality = "parameter", unit = "s", start = 0.1, min = 0.0)]
    pub baro_lag_time_constant: f64,
    /// Barometric altitude white noise, standard deviation per sample
    #[var(causality = "parameter", unit = "m", start = 0.2, min = 0.0)]
    pub baro_noise: f64,
    /// Barometric altitude turn-on bias, standard deviation
    #[var(causality = "parameter", unit = "m", start = 1.0, min = 0.0)]
    pub baro_bias: f64,
    /// Barometric altitude bias random walk, spread after 1 s (m/sqrt(s); 0.02 is 1.2 m after an hour)
    #[var(causality = "parameter", unit = "m", start = 0.02, min = 0.0)]
    pub baro_bias_random_walk: f64,

    /// GNSS receiver (single-frequency, u-blox M8 class) update period
    #[var(causality = "parameter", unit = "s", start = 0.2, min = 1e-4)]
    pub gnss_update_period: f64,
    /// GNSS latency from the measurement epoch to the output
    #[var(causality = "parameter", unit = "s", start = 0.15, min = 0.0)]
    pub gnss_latency: f64,
    /// GNSS altitude white noise, standard deviation per fix
    #[var(causality = "parameter", unit = "m", start = 2.0, min = 0.0)]
    pub gnss_altitude_noise: f64,
    /// GNSS climb-rate white noise, standard deviation per fix
    #[var(causality = "parameter", unit = "m/s", start = 0.08, min = 0.0)]
    pub gnss_climb_rate_noise: f64,
    /// GNSS horizontal velocity white noise, standard deviation per fix and axis
    #[var(causality = "parameter", unit = "m/s", start = 0.05, min = 0.0)]
    pub gnss_velocity_noise: f64,

    /// IMU/AHRS (MEMS, Xsens MTi-600 / VectorNav VN-100 class) update period of attitude, rates and acceleration
    #[var(causality = "parameter", unit = "s", start = 0.01, min = 1e-4)]
    pub imu_update_period: f64,
    /// AHRS roll and pitch white noise, standard deviation per sample (0.1 deg)
    #[var(
        causality = "parameter",
        unit = "rad",
        display_unit = "deg",
        start = 0.0017453292519943296,
        min = 0.0
    )]
    pub ahrs_attitude_noise: f64,
    /// AHRS roll and pitch turn-on bias, standard deviation (0.2 deg)
    #[var(
        causality = "parameter",
        unit = "rad",
        display_unit = "deg",
        start = 0.003490658503988659,
        min = 0.0
    )]
    pub ahrs_attitude_bias: f64,
    /// Gyro angle random walk, integrated-rate spread after 1 s (rad/sqrt(s); 0.3 deg/sqrt(h)); per sample sigma = ARW/sqrt(imu_update_period)
    #[var(
        causality = "parameter",
        unit = "rad",
        display_unit = "deg",
        start = 8.726646259971648e-5,
        min = 0.0
    )]
    pub gyro_angle_random_walk: f64,
    /// Gyro turn-on bias, standard deviation (3 deg/h)
    #[var(
        causality = "parameter",
        unit = "rad/s",
        display_unit = "deg/s",
        start = 1.454441043328608e-5,
        min = 0.0
    )]
    pub gyro_bias: f64,
    /// Gyro bias random walk, spread after 1 s (rad/s/sqrt(s); 3 deg/h per sqrt(h))
    #[var(
        causality = "parameter",
        unit = "rad/s",
        display_unit = "deg/s",
        start = 2.42406840554768e-7,
        min = 0.0
    )]
    pub gyro_bias_random_walk: f64,
    /// Accelerometer velocity random walk, spread of the integrated acceleration after 1 s (m/s/sqrt(s); 1e-3 m/s2 per sample at 50 Hz); per sample sigma = VRW/sqrt(imu_update_period)
    #[var(
        causality = "parameter",
        unit = "m/s",
        start = 1.414213562373095e-4,
        min = 0.0
    )]
    pub accelerometer_velocity_random_walk: f64,
    /// Vertical accelerometer turn-on bias, standard deviation (1 mg)
    #[var(causality = "parameter", unit = "m/s2", start = 9.80665e-3, min = 0.0)]
    pub accelerometer_bias: f64,
    /// Vertical accelerometer bias random walk, spread after 1 s (m/s2/sqrt(s))
    #[var(causality = "parameter", unit = "m/s2", start = 1e-5, min = 0.0)]
    pub accelerometer_bias_random_walk: f64,

    /// Tank level transmitters (hydrostatic, 0.1 % FS class) update period
    #[var(causality = "parameter", unit = "s", start = 0.1, min = 1e-4)]
    pub tank_level_update_period: f64,
    /// Tank level measuring range (readings limited to 0..full scale)
    #[var(causality = "parameter", unit = "m", start = 1.2, min = 0.0)]
    pub tank_level_full_scale: f64,
    /// Tank level white noise, standard deviation per sample as a fraction of full scale
    #[var(causality = "parameter", unit = "1", start = 0.001, min = 0.0)]
    pub tank_level_noise_fraction: f64,
    /// Tank level resolution (0: not quantised)
    #[var(causality = "parameter", unit = "m", start = 0.0003, min = 0.0)]
    pub tank_level_quantum: f64,

    /// Cargo load cell (strain gauge, OIML R60 C3 class) update period
    #[var(causality = "parameter", unit = "s", start = 0.02, min = 1e-4)]
    pub load_cell_update_period: f64,
    /// Load cell measuring range (readings limited to -full scale..full scale)
    #[var(
        causality = "parameter",
        unit = "N",
        display_unit = "kN",
        start = 20000.0,
        min = 0.0
    )]
    pub load_cell_full_scale: f64,
    /// Load cell white noise, standard deviation per sample as a fraction of full scale
    #[var(causality = "parameter", unit = "1", start = 0.0003, min = 0.0)]
    pub load_cell_noise_fraction: f64,

    /// Pump tachometer update period
    #[var(causality = "parameter", unit = "s", start = 0.01, min = 1e-4)]
    pub pump_speed_update_period: f64,
    /// Pump tachometer white noise, standard deviation per sample
    #[var(
        causality = "parameter",
        unit = "rad/s",
        display_unit = "rpm",
        start = 0.1,
        min = 0.0
    )]
    pub pump_speed_noise: f64,
    /// Pump tachometer resolution (0.1 rpm; 0: not quantised)
    #[var(
        causality = "parameter",
        unit = "rad/s",
        display_unit = "rpm",
        start = 0.010471975511965976,
        min = 0.0
    )]
    pub pump_speed_quantum: f64,

    /// Intake flow meter (electromagnetic, in the pump line) update period
    #[var(causality = "parameter", unit = "s", start = 0.1, min = 1e-4)]
    pub intake_flow_update_period: f64,
    /// Intake flow meter damping (first-order lag time constant; 0: none)
    #[var(causality = "parameter", unit = "s", start = 0.2, min = 0.0)]
    pub intake_flow_lag_time_constant: f64,
    /// Intake flow meter white noise, standard deviation per sample
    #[var(causality = "parameter", unit = "m3/s", display_unit = "L/s", start = 2e-5, min = 0.0)]
    pub intake_flow_noise: f64,
    /// Intake flow meter zero offset, standard deviation (turn-on)
    #[var(causality = "parameter", unit = "m3/s", display_unit = "L/s", start = 3e-5, min = 0.0)]
    pub intake_flow_bias: f64,
    /// Valve position feedback (potentiometer, 10-bit) update period
    #[var(causality = "parameter", unit = "s", start = 0.01, min = 1e-4)]
    pub valve_position_update_period: f64,
    /// Valve position white noise, standard deviation per sample (readings limited to 0..1)
    #[var(causality = "parameter", unit = "1", start = 0.002, min = 0.0)]
    pub valve_position_noise: f64,
    /// Valve position resolution (1/1024; 0: not quantised)
    #[var(causality = "parameter", unit = "1", start = 0.0009765625, min = 0.0)]
    pub valve_position_quantum: f64,

    /// Static pressure sensor (air data, 0.1 hPa class) update period
    #[var(causality = "parameter", unit = "s", start = 0.1, min = 1e-4)]
    pub static_pressure_update_period: f64,
    /// Static pressure white noise, standard deviation per sample
    #[var(causality = "parameter", unit = "Pa", start = 2.0, min = 0.0)]
    pub static_pressure_noise: f64,
    /// Static pressure turn-on bias, standard deviation (0.1 hPa)
    #[var(causality = "parameter", unit = "Pa", start = 10.0, min = 0.0)]
    pub static_pressure_bias: f64,
    /// Static pressure resolution (0.01 hPa; 0: not quantised)
    #[var(causality = "parameter", unit = "Pa", start = 1.0, min = 0.0)]
    pub static_pressure_quantum: f64,

    /// Outside air temperature probe (Pt100 IEC 60751 class A, shielded) update period
    #[var(causality = "parameter", unit = "s", start = 1.0, min = 1e-4)]
    pub outside_air_temperature_update_period: f64,
    /// Outside air temperature probe lag time constant (0: none)
    #[var(causality = "parameter", unit = "s", start = 5.0, min = 0.0)]
    pub outside_air_temperature_lag_time_constant: f64,
    /// Outside air temperature white noise, standard deviation per sample
    #[var(causality = "parameter", unit = "K", start = 0.05, min = 0.0)]
    pub outside_air_temperature_noise: f64,
    /// Outside air temperature turn-on bias, standard deviation
    #[var(causality = "parameter", unit = "K", start = 0.3, min = 0.0)]
    pub outside_air_temperature_bias: f64,

    /// Lifting-gas temperature (envelope thermistors) update period
    #[var(causality = "parameter", unit = "s", start = 1.0, min = 1e-4)]
    pub lifting_gas_temperature_update_period: f64,
    /// Lifting-gas temperature lag time constant (0: none)
    #[var(causality = "parameter", unit = "s", start = 10.0, min = 0.0)]
    pub lifting_gas_temperature_lag_time_constant: f64,
    /// Lifting-gas temperature white noise, standard deviation per sample
    #[var(causality = "parameter", unit = "K", start = 0.1, min = 0.0)]
    pub lifting_gas_temperature_noise: f64,
    /// Lifting-gas temperature turn-on bias, standard deviation
    #[var(causality = "parameter", unit = "K", start = 0.5, min = 0.0)]
    pub lifting_gas_temperature_bias: f64,

    /// True altitude of O_b (airship altitude)
    #[var(causality = "input", unit = "m", start = 50.0)]
    pub altitude: f64,
    /// True climb rate dh/dt, up positive (airship vertical_speed)
    #[var(causality = "input", unit = "m/s", start = 0.0)]
    pub vertical_speed: f64,
    /// True roll angle phi
    #[var(causality = "input", unit = "rad", display_unit = "deg", start = 0.0)]
    pub roll: f64,
    /// True pitch angle theta
    #[var(causality = "input", unit = "rad", display_unit = "deg", start = 0.0)]
    pub pitch: f64,
    /// True roll rate
    #[var(
        causality = "input",
        unit = "rad/s",
        display_unit = "deg/s",
        start = 0.0
    )]
    pub p: f64,
    /// True pitch rate
    #[var(
        causality = "input",
        unit = "rad/s",
        display_unit = "deg/s",
        start = 0.0
    )]
    pub q: f64,
    /// True yaw rate
    #[var(
        causality = "input",
        unit = "rad/s",
        display_unit = "deg/s",
        start = 0.0
    )]
    pub r: f64,
    /// True body velocity u (forward)
    #[var(causality = "input", unit = "m/s", start = 0.0)]
    pub u: f64,
    /// True body velocity v (right)
    #[var(causality = "input", unit = "m/s", start = 0.0)]
    pub v: f64,
    /// True body velocity w (down)
    #[var(causality = "input", unit = "m/s", start = 0.0)]
    pub w: f64,
    /// Body-frame derivative of u
    #[var(causality = "input", unit = "m/s2", start = 0.0)]
    pub u_dot: f64,
    /// Body-frame derivative of v
    #[var(causality = "input", unit = "m/s2", start = 0.0)]
    pub v_dot: f64,
    /// Body-frame derivative of w
    #[var(causality = "input", unit = "m/s2", start = 0.0)]
    pub w_dot: f64,
    /// True ambient static pressure (start: ISA at 50 m)
    #[var(causality = "input", unit = "Pa", start = 100725.77656192872)]
    pub air_pressure: f64,
    /// True ambient temperature (start: ISA at 50 m)
    #[var(causality = "input", unit = "K", start = 287.825)]
    pub air_temperature: f64,
    /// True lifting-gas temperature (the plant keeps the gas at ambient temperature)
    #[var(causality = "input", unit = "K", start = 287.825)]
    pub gas_temperature: f64,
    /// True load-cell force of the cargo connection, tension positive (start: the 996.581 kg cargo at rest)
    #[var(
        causality = "input",
        unit = "N",
        display_unit = "kN",
        start = 9773.12106365
    )]
    pub cargo_connection_force: f64,
    /// True front tank water level
    #[var(causality = "input", unit = "m", start = 0.0)]
    pub level_front: f64,
    /// True middle tank water level
    #[var(causality = "input", unit = "m", start = 0.0)]
    pub level_middle: f64,
    /// True rear tank water level
    #[var(causality = "input", unit = "m", start = 0.0)]
    pub level_rear: f64,
    /// True pump speed
    #[var(causality = "input", unit = "rad/s", display_unit = "rpm", start = 0.0)]
    pub pump_speed: f64,
    /// True intake flow through the pump line (sbs pump_flow)
    #[var(causality = "input", unit = "m3/s", display_unit = "L/s", start = 0.0)]
    pub pump_flow: f64,
    /// True front drain valve opening
    #[var(causality = "input", unit = "1", start = 0.0)]
    pub valve_front: f64,
    /// True middle drain valve opening
    #[var(causality = "input", unit = "1", start = 0.0)]
    pub valve_middle: f64,
    /// True rear drain valve opening
    #[var(causality = "input", unit = "1", start = 0.0)]
    pub valve_rear: f64,

    /// Barometric altitude (MEMS barometer: lag, bias random walk, noise)
    #[var(causality = "output", unit = "m", initial_depends_on = ["altitude"])]
    pub baro_altitude: f64,
    /// GNSS altitude (5 Hz fixes, latency, noise)
    #[var(causality = "output", unit = "m", initial_depends_on = ["altitude"])]
    pub gnss_altitude: f64,
    /// GNSS climb rate, up positive (5 Hz fixes, latency, noise)
    #[var(causality = "output", unit = "m/s", initial_depends_on = ["vertical_speed"])]
    pub gnss_climb_rate: f64,
    /// GNSS horizontal ground velocity along the heading (5 Hz fixes, latency, noise)
    #[var(causality = "output", unit = "m/s", initial_depends_on = ["roll", "pitch", "u", "v", "w"])]
    pub gnss_velocity_forward: f64,
    /// GNSS horizontal ground velocity to the right of the heading (5 Hz fixes, latency, noise)
    #[var(causality = "output", unit = "m/s", initial_depends_on = ["roll", "v", "w"])]
    pub gnss_velocity_right: f64,
    /// AHRS roll angle (noise, turn-on bias)
    #[var(causality = "output", unit = "rad", display_unit = "deg", initial_depends_on = ["roll"])]
    pub ahrs_roll: f64,
    /// AHRS pitch angle (noise, turn-on bias)
    #[var(causality = "output", unit = "rad", display_unit = "deg", initial_depends_on = ["pitch"])]
    pub ahrs_pitch: f64,
    /// Gyro roll rate (angle random walk, bias random walk)
    #[var(causality = "output", unit = "rad/s", display_unit = "deg/s", initial_depends_on = ["p"])]
    pub gyro_p: f64,
    /// Gyro pitch rate (angle random walk, bias random walk)
    #[var(causality = "output", unit = "rad/s", display_unit = "deg/s", initial_depends_on = ["q"])]
    pub gyro_q: f64,
    /// Gyro yaw rate (angle random walk, bias random walk)
    #[var(causality = "output", unit = "rad/s", display_unit = "deg/s", initial_depends_on = ["r"])]
    pub gyro_r: f64,
    /// Vertical acceleration of O_b, gravity removed, up positive (velocity random walk, bias random walk)
    #[var(causality = "output", unit = "m/s2", initial_depends_on = ["roll", "pitch", "u", "v", "w", "p", "q", "r", "u_dot", "v_dot", "w_dot"])]
    pub vertical_acceleration: f64,
    /// Front tank level (noise, resolution, 0..full scale)
    #[var(causality = "output", unit = "m", initial_depends_on = ["level_front"])]
    pub tank_level_front: f64,
    /// Middle tank level (noise, resolution, 0..full scale)
    #[var(causality = "output", unit = "m", initial_depends_on = ["level_middle"])]
    pub tank_level_middle: f64,
    /// Rear tank level (noise, resolution, 0..full scale)
    #[var(causality = "output", unit = "m", initial_depends_on = ["level_rear"])]
    pub tank_level_rear: f64,
    /// Cargo load-cell force, tension positive (noise, -full scale..full scale)
    #[var(causality = "output", unit = "N", display_unit = "kN", initial_depends_on = ["cargo_connection_force"])]
    pub load_cell_force: f64,
    /// Pump speed from the tachometer (noise, resolution, not negative)
    #[var(causality = "output", unit = "rad/s", display_unit = "rpm", initial_depends_on = ["pump_speed"])]
    pub pump_speed_measured: f64,
    /// Intake flow from the flow meter in the pump line (lag, noise, zero offset, not negative)
    #[var(causality = "output", unit = "m3/s", display_unit = "L/s", initial_depends_on = ["pump_flow"])]
    pub intake_flow: f64,
    /// Front drain valve position feedback (noise, resolution, 0..1)
    #[var(causality = "output", unit = "1", initial_depends_on = ["valve_front"])]
    pub valve_front_position: f64,
    /// Middle drain valve position feedback (noise, resolution, 0..1)
    #[var(causality = "output", unit = "1", initial_depends_on = ["valve_middle"])]
    pub valve_middle_position: f64,
    /// Rear drain valve position feedback (noise, resolution, 0..1)
    #[var(causality = "output", unit = "1", initial_depends_on = ["valve_rear"])]
    pub valve_rear_position: f64,
    /// Ambient static pressure (noise, turn-on bias, resolution)
    #[var(causality = "output", unit = "Pa", initial_depends_on = ["air_pressure"])]
    pub static_pressure: f64,
    /// Outside air temperature (lag, noise, turn-on bias)
    #[var(causality = "output", unit = "K", initial_depends_on = ["air_temperature"])]
    pub outside_air_temperature: f64,
    /// Lifting-gas temperature (lag, noise, turn-on bias)
    #[var(causality = "output", unit = "K", initial_depends_on = ["gas_temperature"])]
    pub lifting_gas_temperature: f64,

    start_time_s: f64,
    sensors: Option<Sensors>,
}

impl SensorsFmu {
    /// Parameters that must be strictly positive (the declared minimum 0 admits zero; a zero
    /// resolution or time constant means "none", a zero period or range is an error).
    fn positive_parameters(&self) -> [(&'static str, f64); 13] {
        [
            ("baro_update_period", self.baro_update_period),
            ("gnss_update_period", self.gnss_update_period),
            ("imu_update_period", self.imu_update_period),
            ("tank_level_update_period", self.tank_level_update_period),
            ("tank_level_full_scale", self.tank_level_full_scale),
            ("load_cell_update_period", self.load_cell_update_period),
            ("load_cell_full_scale", self.load_cell_full_scale),
            ("pump_speed_update_period", self.pump_speed_update_period),
            ("intake_flow_update_period", self.intake_flow_update_period),
            (
                "valve_position_update_period",
                self.valve_position_update_period,
            ),
            (
                "static_pressure_update_period",
                self.static_pressure_update_period,
            ),
            (
                "outside_air_temperature_update_period",
                self.outside_air_temperature_update_period,
            ),
            (
                "lifting_gas_temperature_update_period",
                self.lifting_gas_temperature_update_period,
            ),
        ]
    }

    fn config(&self) -> Result<SensorsConfig, ModelError> {
        for (name, value) in self.positive_parameters() {
            if value.is_nan() || value <= 0.0 {
                return Err(ModelError::new(format!(
                    "parameter '{name}' must be > 0, got {value}"
                )));
            }
        }
        if self.ideal {
            return Ok(SensorsConfig::Ideal);
        }
        Ok(SensorsConfig::Measured {
            seed: u64::from(self.seed as u32),
            channels: Box::new(ChannelId::ALL.map(|id| self.spec(id))),
        })
    }

    /// The channel's error model from this FMU's parameters.
    fn spec(&self, id: ChannelId) -> ChannelSpec {
        use ChannelId::*;
        let clean = |period_s| ChannelSpec {
            period_s,
            latency_s: 0.0,
            lag_time_constant_s: 0.0,
            noise_sigma: 0.0,
            bias: BiasSpec::default(),
            readout: Readout::EXACT,
        };
        // A random-walk coefficient N (integrated noise spread N sqrt(t)) is white noise of
        // N / sqrt(T) per sample of period T.
        let imu_sample_sigma = |coefficient: f64| coefficient / self.imu_update_period.sqrt();
        let turn_on = |initial_sigma| BiasSpec {
            initial_sigma,
            random_walk: 0.0,
        };
        match id {
            BaroAltitude => ChannelSpec {
                lag_time_constant_s: self.baro_lag_time_constant,
                noise_sigma: self.baro_noise,
                bias: BiasSpec {
                    initial_sigma: self.baro_bias,
                    random_walk: self.baro_bias_random_walk,
                },
                ..clean(self.baro_update_period)
            },
            GnssAltitude => ChannelSpec {
                latency_s: self.gnss_latency,
                noise_sigma: self.gnss_altitude_noise,
                ..clean(self.gnss_update_period)
            },
            GnssClimbRate => ChannelSpec {
                latency_s: self.gnss_latency,
                noise_sigma: self.gnss_climb_rate_noise,
                ..clean(self.gnss_update_period)
            },
            GnssVelocityForward | GnssVelocityRight => ChannelSpec {
                latency_s: self.gnss_latency,
                noise_sigma: self.gnss_velocity_noise,
                ..clean(self.gnss_update_period)
            },
            AhrsRoll | AhrsPitch => ChannelSpec {
                noise_sigma: self.ahrs_attitude_noise,
                bias: turn_on(self.ahrs_attitude_bias),
                ..clean(self.imu_update_period)
            },
            GyroP | GyroQ | GyroR => ChannelSpec {
                noise_sigma: imu_sample_sigma(self.gyro_angle_random_walk),
                bias: BiasSpec {
                    initial_sigma: self.gyro_bias,
                    random_walk: self.gyro_bias_random_walk,
                },
                ..clean(self.imu_update_period)
            },
            VerticalAcceleration => ChannelSpec {
                noise_sigma: imu_sample_sigma(self.accelerometer_velocity_random_walk),
                bias: BiasSpec {
                    initial_sigma: self.accelerometer_bias,
                    random_walk: self.accelerometer_bias_random_walk,
                },
                ..clean(self.imu_update_period)
            },
            TankLevelFront | TankLevelMiddle | TankLevelRear => ChannelSpec {
                noise_sigma: self.tank_level_noise_fraction * self.tank_level_full_scale,
                readout: Readout {
                    quantum: self.tank_level_quantum,
                    min: 0.0,
                    max: self.tank_level_full_scale,
                },
                ..clean(self.tank_level_update_period)
            },
            LoadCellForce => ChannelSpec {
                noise_sigma: self.load_cell_noise_fraction * self.load_cell_full_scale,
                readout: Readout {
                    min: -self.load_cell_full_scale,
                    max: self.load_cell_full_scale,
                    ..Readout::EXACT
                },
                ..clean(self.load_cell_update_period)
            },
            PumpSpeed => ChannelSpec {
                noise_sigma: self.pump_speed_noise,
                readout: Readout {
                    quantum: self.pump_speed_quantum,
                    min: 0.0,
                    max: f64::INFINITY,
                },
                ..clean(self.pump_speed_update_period)
            },
            IntakeFlow => ChannelSpec {
                lag_time_constant_s: self.intake_flow_lag_time_constant,
                noise_sigma: self.intake_flow_noise,
                bias: turn_on(self.intake_flow_bias),
                readout: Readout {
                    min: 0.0,
                    max: f64::INFINITY,
                    ..Readout::EXACT
                },
                ..clean(self.intake_flow_update_period)
            },
            ValveFrontPosition | ValveMiddlePosition | ValveRearPosition => ChannelSpec {
                noise_sigma: self.valve_position_noise,
                readout: Readout {
                    quantum: self.valve_position_quantum,
                    min: 0.0,
                    max: 1.0,
                },
                ..clean(self.valve_position_update_period)
            },
            StaticPressure => ChannelSpec {
                noise_sigma: self.static_pressure_noise,
                bias: turn_on(self.static_pressure_bias),
                readout: Readout {
                    quantum: self.static_pressure_quantum,
                    ..Readout::EXACT
                },
                ..clean(self.static_pressure_update_period)
            },
            OutsideAirTemperature => ChannelSpec {
                lag_time_constant_s: self.outside_air_temperature_lag_time_constant,
                noise_sigma: self.outside_air_temperature_noise,
                bias: turn_on(self.outside_air_temperature_bias),
                ..clean(self.outside_air_temperature_update_period)
            },
            LiftingGasTemperature => ChannelSpec {
                lag_time_constant_s: self.lifting_gas_temperature_lag_time_constant,
                noise_sigma: self.lifting_gas_temperature_noise,
                bias: turn_on(self.lifting_gas_temperature_bias),
                ..clean(self.lifting_gas_temperature_update_period)
            },
        }
    }

    fn truth(&self) -> Truth {
        Truth {
            altitude_m: self.altitude,
            vertical_speed_m_s: self.vertical_speed,
            roll_rad: self.roll,
            pitch_rad: self.pitch,
            motion: BodyMotion {
                velocity_m_s: [self.u, self.v, self.w],
                rate_rad_s: [self.p, self.q, self.r],
                velocity_rate_m_s2: [self.u_dot, self.v_dot, self.w_dot],
            },
            air_pressure_pa: self.air_pressure,
            air_temperature_k: self.air_temperature,
            gas_temperature_k: self.gas_temperature,
            cargo_connection_force_n: self.cargo_connection_force,
            tank_level_m: [self.level_front, self.level_middle, self.level_rear],
            pump_speed_rad_s: self.pump_speed,
            intake_flow_m3_s: self.pump_flow,
            valve_opening: [self.valve_front, self.valve_middle, self.valve_rear],
        }
    }

    fn output_mut(&mut self, id: ChannelId) -> &mut f64 {
        use ChannelId::*;
        match id {
            BaroAltitude => &mut self.baro_altitude,
            GnssAltitude => &mut self.gnss_altitude,
            GnssClimbRate => &mut self.gnss_climb_rate,
            AhrsRoll => &mut self.ahrs_roll,
            AhrsPitch => &mut self.ahrs_pitch,
            GyroP => &mut self.gyro_p,
            GyroQ => &mut self.gyro_q,
            GyroR => &mut self.gyro_r,
            VerticalAcceleration => &mut self.vertical_acceleration,
            TankLevelFront => &mut self.tank_level_front,
            TankLevelMiddle => &mut self.tank_level_middle,
            TankLevelRear => &mut self.tank_level_rear,
            LoadCellForce => &mut self.load_cell_force,
            PumpSpeed => &mut self.pump_speed_measured,
            IntakeFlow => &mut self.intake_flow,
            ValveFrontPosition => &mut self.valve_front_position,
            ValveMiddlePosition => &mut self.valve_middle_position,
            ValveRearPosition => &mut self.valve_rear_position,
            StaticPressure => &mut self.static_pressure,
            OutsideAirTemperature => &mut self.outside_air_temperature,
            LiftingGasTemperature => &mut self.lifting_gas_temperature,
            GnssVelocityForward => &mut self.gnss_velocity_forward,
            GnssVelocityRight => &mut self.gnss_velocity_right,
        }
    }

    fn publish(&mut self) {
        let Some(sensors) = self.sensors.as_ref() else {
            return;
        };
        let readings = ChannelId::ALL.map(|id| sensors.reading(id));
        for id in ChannelId::ALL {
            *self.output_mut(id) = readings[id.index()];
        }
    }
}

impl Model for SensorsFmu {
    fn initialize(&mut self, ctx: &Context) -> Result<(), ModelError> {
        let config = self.config()?;
        self.start_time_s = ctx.start_time();
        self.sensors = Some(Sensors::new(&config, &self.truth()));
        self.publish();
        Ok(())
    }

    /// Every channel samples on its own clock, so a DoStep takes step / period samples per
    /// channel group: bounded like the other models' internal steps.
    fn step_work(&self, step: f64) -> Option<StepWork> {
        let samples = self
            .positive_parameters()
            .iter()
            .filter(|(name, _)| name.ends_with("_update_period"))
            .map(|&(_, period_s)| internal_steps(step, period_s))
            .sum();
        Some(StepWork {
            amount: samples,
            limit: MAX_INTERNAL_STEPS_PER_DO_STEP,
            unit: "channel samples",
        })
    }

    fn do_step(&mut self, _ctx: &Context, time: f64, step: f64) -> Result<(), ModelError> {
        let truth = self.truth();
        let elapsed_s = time - self.start_time_s + step;
        let Some(sensors) = self.sensors.as_mut() else {
            return Err(ModelError::new("the sensors are not initialized"));
        };
        sensors.advance(elapsed_s, &truth);
        self.publish();
        Ok(())
    }
}

#[cfg(feature = "export")]
fmi2_export::export_fmu!(SensorsFmu);
