//! Parameters of the seawater ballast system (paper Table 4, SPEC section 6) and their
//! physical-range checks. Error messages name the FMU variable.

use crate::exchange_momentum::ExchangeForm;
use crate::line_inertance::LineModel;
use crate::servo::{PiGains, PAPER_GAINS};
use crate::tanks::{Tank, TankId, DEFAULT_TANKS};
use serde::{Deserialize, Serialize};
use std::fmt;

/// 1450 rpm in rad/s.
pub const RATED_SPEED_RAD_S: f64 = 1450.0 * std::f64::consts::PI / 30.0;

/// Everything the model needs, SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SbsParams {
    /// H0: pump shut-off head at rated speed.
    pub pump_max_head_m: f64,
    /// H_R: head at the rated flow and speed.
    pub pump_rated_head_m: f64,
    /// Q_R: rated flow, also the delivery cap.
    pub pump_rated_flow_m3_s: f64,
    /// N_R: rated speed, also the top of the speed range.
    pub pump_rated_speed_rad_s: f64,
    /// Suction pipe; it hangs from the middle tank, so it also sets how high the ship can be
    /// and still take in water.
    pub pipe_length_m: f64,
    pub pipe_diameter_m: f64,
    /// Darcy friction factor f of the suction pipe.
    pub pipe_friction_factor: f64,
    /// C_d of the drain valves.
    pub discharge_coefficient: f64,
    /// A_v of each drain valve, fully open.
    pub valve_area_m2: f64,
    /// A_w of each tank.
    pub tank_floor_area_m2: f64,
    /// Front, middle, rear.
    pub tanks: [Tank; 3],
    pub initial_volumes_m3: [f64; 3],
    /// T_c,p and T_c,v (nominal, before gamma).
    pub pump_time_constant_s: f64,
    pub valve_time_constant_s: f64,
    /// Actuator time-constant scale gamma.
    pub gamma: f64,
    pub pump_gains: PiGains,
    pub valve_gains: PiGains,
    pub line_model: LineModel,
    /// L_eff of the reduced line inertance.
    pub line_inertance_length_m: f64,
    pub exchange_form: ExchangeForm,
    pub water_density_kg_m3: f64,
    /// Upper bound of the internal step; each communication step is split evenly. The default
    /// 10 ms is one internal step per 10 ms communication step: the servos are exact at any
    /// step, drainage is exact, and against a 0.1 ms reference the nominal mission's volumes
    /// differ by at most 8 g (README, "Internal step").
    pub max_internal_step_s: f64,
}

impl Default for SbsParams {
    fn default() -> Self {
        SbsParams {
            pump_max_head_m: 120.0,
            pump_rated_head_m: 110.0,
            pump_rated_flow_m3_s: 0.02,
            pump_rated_speed_rad_s: RATED_SPEED_RAD_S,
            pipe_length_m: 50.0,
            pipe_diameter_m: 0.2,
            pipe_friction_factor: 0.02,
            discharge_coefficient: 0.62,
            valve_area_m2: 0.012,
            tank_floor_area_m2: 0.5,
            tanks: DEFAULT_TANKS,
            initial_volumes_m3: [0.0; 3],
            pump_time_constant_s: 0.10,
            valve_time_constant_s: 0.15,
            gamma: 1.0,
            pump_gains: PAPER_GAINS,
            valve_gains: PAPER_GAINS,
            line_model: LineModel::Transient,
            line_inertance_length_m: 55.240,
            exchange_form: ExchangeForm::Paper,
            water_density_kg_m3: 1025.0,
            max_internal_step_s: 1e-2,
        }
    }
}

/// A parameter outside its physical range; `parameter` is the FMU variable name.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    pub parameter: &'static str,
    pub value: f64,
    pub requirement: &'static str,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "parameter '{}' = {} must be {}",
            self.parameter, self.value, self.requirement
        )
    }
}

impl std::error::Error for ParamError {}

fn require(
    ok: bool,
    parameter: &'static str,
    value: f64,
    requirement: &'static str,
) -> Result<(), ParamError> {
    if ok {
        Ok(())
    } else {
        Err(ParamError {
            parameter,
            value,
            requirement,
        })
    }
}

fn positive(parameter: &'static str, value: f64) -> Result<(), ParamError> {
    require(
        value.is_finite() && value > 0.0,
        parameter,
        value,
        "finite and > 0",
    )
}

fn nonnegative(parameter: &'static str, value: f64) -> Result<(), ParamError> {
    require(
        value.is_finite() && value >= 0.0,
        parameter,
        value,
        "finite and >= 0",
    )
}

/// FMU names of the per-tank parameters: position x, y, z, capacity, initial volume.
pub fn tank_parameter_names(id: TankId) -> [&'static str; 5] {
    match id {
        TankId::Front => [
            "tank_front_x",
            "tank_front_y",
            "tank_front_z",
            "tank_front_capacity",
            "tank_front_initial_volume",
        ],
        TankId::Middle => [
            "tank_middle_x",
            "tank_middle_y",
            "tank_middle_z",
            "tank_middle_capacity",
            "tank_middle_initial_volume",
        ],
        TankId::Rear => [
            "tank_rear_x",
            "tank_rear_y",
            "tank_rear_z",
            "tank_rear_capacity",
            "tank_rear_initial_volume",
        ],
    }
}

impl SbsParams {
    /// Checks every parameter; the first violation is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        positive("pump_max_head", self.pump_max_head_m)?;
        require(
            self.pump_rated_head_m.is_finite()
                && self.pump_rated_head_m > 0.0
                && self.pump_rated_head_m < self.pump_max_head_m,
            "pump_rated_head",
            self.pump_rated_head_m,
            "finite, > 0 and < pump_max_head (the pump curve must fall with flow)",
        )?;
        positive("pump_rated_flow", self.pump_rated_flow_m3_s)?;
        positive("pump_rated_speed", self.pump_rated_speed_rad_s)?;
        positive("pipe_length", self.pipe_length_m)?;
        positive("pipe_diameter", self.pipe_diameter_m)?;
        nonnegative("pipe_friction_factor", self.pipe_friction_factor)?;
        require(
            self.discharge_coefficient.is_finite()
                && self.discharge_coefficient > 0.0
                && self.discharge_coefficient <= 1.0,
            "discharge_coefficient",
            self.discharge_coefficient,
            "in (0, 1]",
        )?;
        positive("valve_area", self.valve_area_m2)?;
        positive("tank_floor_area", self.tank_floor_area_m2)?;
        for id in TankId::ALL {
            let names = tank_parameter_names(id);
            let tank = &self.tanks[id.index()];
            for (axis, name) in names[..3].iter().enumerate() {
                let value = tank.position_m[axis];
                require(value.is_finite(), name, value, "finite")?;
            }
            positive(names[3], tank.capacity_m3)?;
            let v0 = self.initial_volumes_m3[id.index()];
            require(
                v0.is_finite() && (0.0..=tank.capacity_m3).contains(&v0),
                names[4],
                v0,
                "between 0 and the tank's capacity",
            )?;
        }
        positive("pump_time_constant", self.pump_time_constant_s)?;
        positive("valve_time_constant", self.valve_time_constant_s)?;
        positive("gamma", self.gamma)?;
        nonnegative("pump_servo_kp", self.pump_gains.kp)?;
        positive("pump_servo_ki", self.pump_gains.ki)?;
        nonnegative("valve_servo_kp", self.valve_gains.kp)?;
        positive("valve_servo_ki", self.valve_gains.ki)?;
        nonnegative("line_inertance_length", self.line_inertance_length_m)?;
        positive("water_density", self.water_density_kg_m3)?;
        positive("internal_step", self.max_internal_step_s)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_table_4_and_valid() {
        let p = SbsParams::default();
        assert_eq!(p.validate(), Ok(()));
        assert!((p.pump_rated_speed_rad_s - 151.8436).abs() < 1e-4);
    }

    #[test]
    fn violations_name_the_parameter() {
        let p = SbsParams {
            pump_rated_head_m: 130.0,
            ..SbsParams::default()
        };
        assert_eq!(p.validate().unwrap_err().parameter, "pump_rated_head");
        let mut p = SbsParams::default();
        p.initial_volumes_m3[2] = 0.31;
        let e = p.validate().unwrap_err();
        assert_eq!(e.parameter, "tank_rear_initial_volume");
        assert_eq!(
            e.to_string(),
            "parameter 'tank_rear_initial_volume' = 0.31 must be between 0 and the tank's capacity"
        );
        let mut p = SbsParams::default();
        p.tanks[1].position_m[2] = f64::NAN;
        assert_eq!(p.validate().unwrap_err().parameter, "tank_middle_z");
        let p = SbsParams {
            gamma: 0.0,
            ..SbsParams::default()
        };
        assert_eq!(p.validate().unwrap_err().parameter, "gamma");
        let p = SbsParams {
            discharge_coefficient: 1.2,
            ..SbsParams::default()
        };
        assert_eq!(p.validate().unwrap_err().parameter, "discharge_coefficient");
    }
}
