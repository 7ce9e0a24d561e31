//! The controller FMUs, both variants from one declaration: [`ControllerVpa`]
//! (`controller_vpa`) and [`ControllerFrozen`] (`controller_frozen`); the only difference is
//! the [`PitchInertia`] of the law. Both types are in the rlib; the cdylib exports one of
//! them, `controller_frozen` when the cargo feature `frozen` is on. The interface is the published contract of
//! docs/controller-interface.md.
//!
//! Sampling: the control law runs at the instants start + k T (T = `sample_period`, 0.02 s).
//! `fmi2DoStep(t, h)` runs every sample in [t, t + h) with the inputs set at t (held), so a
//! master stepping at 0.02 s runs one sample per step, one stepping at 0.01 s (OMSimulator
//! runs every FMU at one step) one every other step; the outputs are those of the last
//! sample (zero-order hold) and depend on no input of the same instant.

use fmi2_export::{Context, Fmi2Model, Model, ModelError, StepWork};
use serde::{Deserialize, Serialize};

use crate::ballast_plan::{BallastPlan, Feasibility};
use crate::design::DesignData;
use crate::estimation::mass::AirData;
use crate::estimation::{Estimator, Readings};
use crate::inverse::Hydraulics;
use crate::gains;
use crate::law::{Commands, Controller, Measurements, PitchInertia};
use crate::phase::Phase;
use crate::physics::G;

/// Declares one controller FMU type. Both variants come from this single declaration and
/// differ only in the [`PitchInertia`] their law uses (SPEC section 7).
macro_rules! controller_fmu {
    ($name:ident, $id:tt, $inertia:expr, $doc:tt) => {
fmu_sbs::ballast_design_parameters! {
#[doc = $doc]
#[derive(Fmi2Model, Clone, Serialize, Deserialize)]
#[fmi2(model_identifier = $id, stop_time = 1201.0, step_size = 0.02)]
pub struct $name {
    /// Control sample period T; the law runs at start + k T
    #[var(causality = "parameter", unit = "s", start = 0.02, min = 1.0e-4, max = 10.0)]
    pub sample_period: f64,
    /// Design data: structural mass m_o of the empty ship
    #[var(causality = "parameter", unit = "kg", start = 1383.31, min = 0.0)]
    pub structural_mass: f64,
    /// Design data: structure CG x in body axes (forward)
    #[var(causality = "parameter", unit = "m", start = 0.0)]
    pub structure_cg_x: f64,
    /// Design data: structure CG z in body axes (down)
    #[var(causality = "parameter", unit = "m", start = 0.2)]
    pub structure_cg_z: f64,
    /// Design data: structure roll inertia about its own CG
    #[var(causality = "parameter", unit = "kg.m2", start = 150000.0, min = 0.0)]
    pub structure_ixx: f64,
    /// Design data: structure pitch inertia about its own CG
    #[var(causality = "parameter", unit = "kg.m2", start = 628000.0, min = 0.0)]
    pub structure_iyy: f64,
    /// Design data: structure yaw inertia about its own CG
    #[var(causality = "parameter", unit = "kg.m2", start = 628000.0, min = 0.0)]
    pub structure_izz: f64,
    /// Design data: cargo design mass (the load cell's reading is kept within 0 .. this)
    #[var(causality = "parameter", unit = "kg", start = 996.581, min = 0.0)]
    pub cargo_design_mass: f64,
    /// Design data: cargo attachment x in body axes
    #[var(causality = "parameter", unit = "m", start = 0.0)]
    pub cargo_x: f64,
    /// Design data: cargo attachment z in body axes (down)
    #[var(causality = "parameter", unit = "m", start = 1.0)]
    pub cargo_z: f64,
    /// Design data: helium mass
    #[var(causality = "parameter", unit = "kg", start = 380.0, min = 0.0)]
    pub helium_mass: f64,
    /// Design data: envelope volume V (displaced air rho V)
    #[var(causality = "parameter", unit = "m3", start = 2383.0, min = 0.0)]
    pub envelope_volume: f64,
    /// Design data: ballonet volume V_b (145 kg of air at 50 m in the standard atmosphere)
    #[var(causality = "parameter", unit = "m3", start = 118.70034112543131, min = 0.0)]
    pub ballonet_volume: f64,
    /// Design data: ballonet air overpressure over ambient
    #[var(causality = "parameter", unit = "Pa", start = 200.0, min = 0.0)]
    pub envelope_overpressure: f64,
    /// Static heaviness at the start from the pre-flight weigh-off, positive heavy (start: the nominal ship's, the airship FMU's static_heaviness at its nominal start)
    #[var(causality = "parameter", unit = "kg", start = -0.3261696286822371, min = -1000.0, max = 1000.0)]
    pub weigh_off_heaviness: f64,
    /// Barometric altitude (sensors)
    #[var(causality = "input", unit = "m", start = 50.0)]
    pub baro_altitude: f64,
    /// GNSS altitude (sensors)
    #[var(causality = "input", unit = "m", start = 50.0)]
    pub gnss_altitude: f64,
    /// GNSS climb rate dh/dt, positive up (sensors)
    #[var(causality = "input", unit = "m/s", start = 0.0)]
    pub gnss_climb_rate: f64,
    /// Vertical acceleration, up positive, gravity removed (sensors, accelerometer)
    #[var(causality = "input", unit = "m/s2", start = 0.0)]
    pub vertical_acceleration: f64,
    /// GNSS horizontal ground velocity along the heading (sensors)
    #[var(causality = "input", unit = "m/s", start = 0.0)]
    pub gnss_velocity_forward: f64,
    /// GNSS horizontal ground velocity to the right of the heading (sensors)
    #[var(causality = "input", unit = "m/s", start = 0.0)]
    pub gnss_velocity_right: f64,
    /// AHRS roll angle phi (sensors)
    #[var(causality = "input", unit = "rad", display_unit = "deg", start = 0.0)]
    pub ahrs_roll: f64,
    /// AHRS pitch angle theta, positive nose up (sensors)
    #[var(causality = "input", unit = "rad", display_unit = "deg", start = 0.0)]
    pub ahrs_pitch: f64,
    /// Gyro body roll rate p (sensors)
    #[var(causality = "input", unit = "rad/s", display_unit = "deg/s", start = 0.0)]
    pub gyro_p: f64,
    /// Gyro body pitch rate q, positive nose up (sensors)
    #[var(causality = "input", unit = "rad/s", display_unit = "deg/s", start = 0.0)]
    pub gyro_q: f64,
    /// Gyro body yaw rate r (sensors)
    #[var(causality = "input", unit = "rad/s", display_unit = "deg/s", start = 0.0)]
    pub gyro_r: f64,
    /// Front tank water level (sensors)
    #[var(causality = "input", unit = "m", start = 0.0)]
    pub tank_level_front: f64,
    /// Middle tank water level (sensors)
    #[var(causality = "input", unit = "m", start = 0.0)]
    pub tank_level_middle: f64,
    /// Rear tank water level (sensors)
    #[var(causality = "input", unit = "m", start = 0.0)]
    pub tank_level_rear: f64,
    /// Cargo load-cell force, positive while the cargo hangs on it (sensors)
    #[var(causality = "input", unit = "N", start = 9773.12106365)]
    pub load_cell_force: f64,
    /// Pump speed, tachometer (sensors)
    #[var(causality = "input", unit = "rad/s", display_unit = "rpm", start = 0.0)]
    pub pump_speed_measured: f64,
    /// Intake flow in the pump line, flow meter (sensors)
    #[var(causality = "input", unit = "m3/s", display_unit = "L/s", start = 0.0)]
    pub intake_flow: f64,
    /// Front drain-valve position feedback, 0..1 (sensors)
    #[var(causality = "input", unit = "1", start = 0.0)]
    pub valve_front_position: f64,
    /// Middle drain-valve position feedback, 0..1 (sensors)
    #[var(causality = "input", unit = "1", start = 0.0)]
    pub valve_middle_position: f64,
    /// Rear drain-valve position feedback, 0..1 (sensors)
    #[var(causality = "input", unit = "1", start = 0.0)]
    pub valve_rear_position: f64,
    /// Ambient static pressure (sensors)
    #[var(causality = "input", unit = "Pa", start = 100725.77656192872)]
    pub static_pressure: f64,
    /// Outside-air temperature (sensors)
    #[var(causality = "input", unit = "K", start = 287.825)]
    pub outside_air_temperature: f64,
    /// Lifting-gas temperature, envelope thermistors (sensors)
    #[var(causality = "input", unit = "K", start = 287.825)]
    pub lifting_gas_temperature: f64,

    /// Pump speed command (to sbs pump_speed_cmd), 0..pump_rated_speed
    #[var(causality = "output", unit = "rad/s", display_unit = "rpm")]
    pub pump_speed_cmd: f64,
    /// Front drain-valve opening command (to sbs valve_front_cmd), 0..1
    #[var(causality = "output", unit = "1")]
    pub valve_front_cmd: f64,
    /// Middle drain-valve opening command (to sbs valve_middle_cmd), 0..1
    #[var(causality = "output", unit = "1")]
    pub valve_middle_cmd: f64,
    /// Rear drain-valve opening command (to sbs valve_rear_cmd), 0..1
    #[var(causality = "output", unit = "1")]
    pub valve_rear_cmd: f64,
    /// Share of the side-tank fill going to the front tank (to sbs fill_split), 0..1
    #[var(causality = "output", unit = "1")]
    pub fill_split: f64,
    /// Cargo release command (to airship), latched true from the start of phase 2
    #[var(causality = "output")]
    pub cargo_release: bool,
    /// Mission phase: 1 DESCENT, 2 BALANCE, 3 TRIM, 4 CLIMB
    #[var(causality = "output")]
    pub mission_phase: i32,
    /// Time since the current phase began
    #[var(causality = "output", unit = "s")]
    pub phase_time: f64,
    /// Net ballast flow the vertical channel asks for (positive intake, negative drainage)
    #[var(causality = "output", unit = "m3/s", display_unit = "L/s")]
    pub ballast_flow_request: f64,
    /// Pitch moment request M_y,req of the inverse dynamics (phase 4, else 0)
    #[var(causality = "output", unit = "N.m")]
    pub pitch_moment_request: f64,
    /// Allocated front drain flow (phase 4, else 0)
    #[var(causality = "output", unit = "m3/s", display_unit = "L/s")]
    pub drain_front_request: f64,
    /// Allocated rear drain flow (phase 4, else 0)
    #[var(causality = "output", unit = "m3/s", display_unit = "L/s")]
    pub drain_rear_request: f64,
    /// Total drain flow achieved by the allocation, first row of A Q
    #[var(causality = "output", unit = "m3/s", display_unit = "L/s")]
    pub achieved_drain_flow: f64,
    /// Pitch moment achieved by the allocation, second row of A Q
    #[var(causality = "output", unit = "N.m")]
    pub achieved_pitch_moment: f64,
    /// Weighted allocation residual ||W (A Q - w_req)|| (phase 4, else 0)
    #[var(causality = "output", unit = "1")]
    pub allocation_residual: f64,
    /// Some drain flow is held by a bound the allocation optimum presses against
    #[var(causality = "output")]
    pub allocation_saturated: bool,
    /// Some drain would need more than its fully open valve delivers
    #[var(causality = "output")]
    pub valve_capacity_saturated: bool,
    /// The inputs of the last sample were rejected; the safe command (pump stopped, valves shut) is out
    #[var(causality = "output")]
    pub input_fault: bool,
    /// Estimated altitude: barometric, its bias removed against the GNSS, filtered with the accelerometer
    #[var(causality = "output", unit = "m")]
    pub altitude_estimate: f64,
    /// Estimated climb rate dh/dt, positive up: the baro/accelerometer filter's
    #[var(causality = "output", unit = "m/s")]
    pub climb_rate_estimate: f64,
    /// Estimated body pitch rate q: the gyro's, low-passed
    #[var(causality = "output", unit = "rad/s", display_unit = "deg/s")]
    pub pitch_rate_estimate: f64,
    /// Estimated static heaviness: air-data buoyancy model corrected by the vertical observer (positive = heavy)
    #[var(causality = "output", unit = "kg")]
    pub heaviness_estimate: f64,
    /// Estimated total mass: design data plus measured water and cargo
    #[var(causality = "output", unit = "kg")]
    pub mass_estimate: f64,
    /// Estimated CG x from O_b, body axes
    #[var(causality = "output", unit = "m")]
    pub cg_x_estimate: f64,
    /// Estimated CG z from O_b, body axes (down)
    #[var(causality = "output", unit = "m")]
    pub cg_z_estimate: f64,
    /// Estimated I_yy about O_b
    #[var(causality = "output", unit = "kg.m2")]
    pub inertia_yy_estimate: f64,
    /// Estimated dI_yy/dt
    #[var(causality = "output", unit = "kg.m2/s")]
    pub inertia_yy_rate_estimate: f64,
    /// Observed persisting pitching moment about O_b besides gravity (nose up positive)
    #[var(causality = "output", unit = "N.m")]
    pub pitch_moment_estimate: f64,
    /// Ballast plan of the cargo transfer, made on entering BALANCE from the weighed cargo: 0 not made yet, 1 feasible, 2 the water exceeds the tanks, 3 the climb's trim is out of reach (ballast_plan.rs)
    #[var(causality = "output")]
    pub ballast_plan_status: i32,
    /// Planned water after the transfer, neutral at the hover
    #[var(causality = "output", unit = "kg")]
    pub planned_hover_water: f64,
    /// Planned water at the end of the climb, neutral at 167 m and 12 deg
    #[var(causality = "output", unit = "kg")]
    pub planned_end_water: f64,

    controller: Option<(Controller, Estimator)>,
    samples_done: u64,
    /// The last rejection message, to log each fault episode once.
    last_fault: Option<String>,
}
}

impl $name {
    fn readings(&self) -> Readings {
        Readings {
            baro_altitude_m: self.baro_altitude,
            gnss_altitude_m: self.gnss_altitude,
            gnss_climb_rate_m_s: self.gnss_climb_rate,
            vertical_acceleration_m_s2: self.vertical_acceleration,
            gnss_horizontal_velocity_m_s: [self.gnss_velocity_forward, self.gnss_velocity_right],
            roll_rad: self.ahrs_roll,
            pitch_rad: self.ahrs_pitch,
            rates_rad_s: [self.gyro_p, self.gyro_q, self.gyro_r],
            tank_levels_m: [self.tank_level_front, self.tank_level_middle, self.tank_level_rear],
            load_cell_force_n: self.load_cell_force,
            pump_speed_rad_s: self.pump_speed_measured,
            intake_flow_m3_s: self.intake_flow,
            valve_positions: [
                self.valve_front_position,
                self.valve_middle_position,
                self.valve_rear_position,
            ],
            air: AirData {
                static_pressure_pa: self.static_pressure,
                outside_air_temperature_k: self.outside_air_temperature,
                lifting_gas_temperature_k: self.lifting_gas_temperature,
            },
        }
    }

    fn publish_estimates(&mut self, e: &Measurements) {
        self.altitude_estimate = e.altitude_m;
        self.climb_rate_estimate = e.climb_rate_m_s;
        self.pitch_rate_estimate = e.pitch_rate_rad_s;
        self.heaviness_estimate = e.static_heaviness_kg;
        self.mass_estimate = e.mass_kg;
        [self.cg_x_estimate, self.cg_z_estimate] = [e.cg_x_m, e.cg_z_m];
        self.inertia_yy_estimate = e.inertia_yy_kg_m2;
        self.inertia_yy_rate_estimate = e.inertia_yy_rate_kg_m2_s;
        self.pitch_moment_estimate = e.persisting_pitch_moment_n_m;
    }

    /// The ballast plan for the cargo the load cell weighs at the hover (published, logged).
    fn plan_ballast(&mut self, ctx: &Context, e: &Measurements, air: &AirData, hydraulics: &Hydraulics) {
        let cargo_kg = e.connection_force_n / G;
        let design = self.design_data();
        let climb_m = gains::CLIMB_ALTITUDE_M - e.altitude_m;
        let plan = BallastPlan::new(&design, &hydraulics.tank_layout(), air, climb_m, gains::CLIMB_PITCH_RAD);
        self.ballast_plan_status = match plan.feasibility {
            Feasibility::Feasible => 1,
            Feasibility::ExceedsCapacity { .. } => 2,
            Feasibility::TrimUnreachable { .. } => 3,
        };
        self.planned_hover_water = plan.hover_water_kg();
        self.planned_end_water = plan.end_water_kg();
        let message = format!(
            "ballast plan for {cargo_kg:.1} kg of cargo: {:.1} kg of water at the hover [{:.1}, {:.1}, {:.1}], \
             {:.1} kg at {} m [{:.1}, {:.1}, {:.1}]: {:?}",
            plan.hover_water_kg(),
            plan.hover_kg[0],
            plan.hover_kg[1],
            plan.hover_kg[2],
            self.planned_end_water,
            gains::CLIMB_ALTITUDE_M,
            plan.end_kg[0],
            plan.end_kg[1],
            plan.end_kg[2],
            plan.feasibility
        );
        if plan.feasibility == Feasibility::Feasible {
            ctx.log_info(&message);
        } else {
            ctx.log_warning(&message);
        }
    }

    fn design_data(&self) -> DesignData {
        DesignData {
            structure_mass_kg: self.structural_mass,
            structure_cg_m: [self.structure_cg_x, self.structure_cg_z],
            structure_inertia_kg_m2: [self.structure_ixx, self.structure_iyy, self.structure_izz],
            cargo_design_mass_kg: self.cargo_design_mass,
            cargo_position_m: [self.cargo_x, self.cargo_z],
            helium_mass_kg: self.helium_mass,
            envelope_volume_m3: self.envelope_volume,
            ballonet_volume_m3: self.ballonet_volume,
            envelope_overpressure_pa: self.envelope_overpressure,
            weigh_off_heaviness_kg: self.weigh_off_heaviness,
        }
    }

    fn publish(&mut self, c: &Commands, phase_time_s: f64, input_fault: bool) {
        self.pump_speed_cmd = c.pump_speed_rad_s;
        [self.valve_front_cmd, self.valve_middle_cmd, self.valve_rear_cmd] = c.valve_openings;
        self.fill_split = c.fill_split;
        self.cargo_release = c.cargo_release;
        self.mission_phase = c.phase.number();
        self.phase_time = phase_time_s;
        self.ballast_flow_request = c.ballast_flow_request_m3_s;
        self.pitch_moment_request = c.pitch_moment_request_n_m;
        [self.drain_front_request, self.drain_rear_request] = c.allocated_drain_m3_s;
        [self.achieved_drain_flow, self.achieved_pitch_moment] = c.achieved;
        self.allocation_residual = c.allocation_residual;
        self.allocation_saturated = c.allocation_saturated;
        self.valve_capacity_saturated = c.valve_capacity_saturated;
        self.input_fault = input_fault;
    }

    /// One control sample with the present inputs.
    fn sample(&mut self, ctx: &Context, (controller, estimator): &mut (Controller, Estimator)) {
        let readings = self.readings();
        let result = readings.check().and_then(|()| {
            // a rejected sample leaves the estimator untouched too
            let mut next = estimator.clone();
            let estimates = next.update(&readings, self.fill_split, controller.hydraulics());
            let before = controller.phase();
            let commands = controller.step(&estimates)?;
            *estimator = next;
            self.publish_estimates(&estimates);
            if before == Phase::Descent && controller.phase() == Phase::Balance {
                self.plan_ballast(ctx, &estimates, &readings.air, controller.hydraulics());
            }
            Ok(commands)
        });
        match result {
            Ok(c) => {
                if self.last_fault.take().is_some() {
                    ctx.log_info("inputs valid again; control resumed");
                }
                self.publish(&c, controller.time_in_phase_s(), false);
            }
            Err(message) => {
                if self.last_fault.as_deref() != Some(message.as_str()) {
                    ctx.log_warning(&format!(
                        "{message}: sample skipped, safe command (pump stopped, valves shut)"
                    ));
                }
                self.publish(&controller.safe_commands(), controller.time_in_phase_s(), true);
                self.last_fault = Some(message);
            }
        }
    }
}

impl Model for $name {
    fn initialize(&mut self, _ctx: &Context) -> Result<(), ModelError> {
        if !self.sample_period.is_finite() || self.sample_period <= 0.0 {
            return Err(ModelError::new(format!(
                "parameter 'sample_period' = {} must be > 0",
                self.sample_period
            )));
        }
        let hydraulics = Hydraulics::new(&self.design_params()).map_err(|e| {
            // the sbs names its tank parameters like ours
            ModelError::new(e.to_string())
        })?;
        let design = self.design_data();
        design.check().map_err(ModelError::new)?;
        let controller = Controller::new($inertia, hydraulics, self.sample_period);
        self.publish(&controller.safe_commands(), 0.0, false);
        self.controller = Some((controller, Estimator::new(design, self.sample_period)));
        self.samples_done = 0;
        self.last_fault = None;
        Ok(())
    }

    /// Each control sample is an internal step.
    fn step_work(&self, step: f64) -> Option<StepWork> {
        Some(StepWork::internal_steps(step, self.sample_period))
    }

    fn do_step(&mut self, ctx: &Context, time: f64, step: f64) -> Result<(), ModelError> {
        let Some(mut controller) = self.controller.take() else {
            return Err(ModelError::new("the controller is not initialized"));
        };
        // samples strictly before time + step; the slack keeps a sample that falls on the
        // step's end (up to rounding) for the next step
        let end = time + step - ctx.start_time() - 1e-6 * self.sample_period;
        while (self.samples_done as f64) * self.sample_period < end {
            self.sample(ctx, &mut controller);
            self.samples_done += 1;
        }
        self.controller = Some(controller);
        Ok(())
    }
}

    };
}

controller_fmu!(
    ControllerVpa,
    "controller_vpa",
    PitchInertia::Current,
    "Variable-property-aware mission controller of the cargo airship (paper Algorithm 1): phase logic, cascaded PID, inverse dynamics with the current pitch inertia and inertia rate, bounded front/rear drain allocation, inverse pump and valve laws. 50 Hz."
);
controller_fmu!(
    ControllerFrozen,
    "controller_frozen",
    PitchInertia::Frozen,
    "Frozen-inertia mission controller of the cargo airship (paper Algorithm 1, fair ablation): identical to controller_vpa except that the inverse dynamics uses I_yy = 6.674e5 kg m2 and no inertia-rate term. 50 Hz."
);

// One cdylib exports one FMU: the `frozen` feature selects which.
#[cfg(all(feature = "export", not(feature = "frozen")))]
fmi2_export::export_fmu!(ControllerVpa);
#[cfg(all(feature = "export", feature = "frozen"))]
fmi2_export::export_fmu!(ControllerFrozen);


#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::{Causality, Variables};
    use fmu_sbs::params::tank_parameter_names;
    use fmu_sbs::tanks::TankId;
    use crate::gains;

    /// docs/controller-interface.md is the published contract: its three tables list exactly
    /// the FMU's variables, in order, with causality (the section), type, unit and start.
    #[test]
    fn conforms_to_the_interface_document() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/controller-interface.md");
        let doc = std::fs::read_to_string(path).unwrap();
        let mut section = "";
        let mut documented = Vec::new();
        for line in doc.lines() {
            if let Some(heading) = line.strip_prefix("## ") {
                section = heading;
            }
            let cells: Vec<&str> = line.split('|').map(str::trim).collect();
            if cells.len() < 6 || !cells[1].starts_with('`') {
                continue;
            }
            let causality = match section {
                "Parameters" => Causality::Parameter,
                "Inputs" => Causality::Input,
                "Outputs" => Causality::Output,
                _ => continue,
            };
            documented.push((causality, cells[1].trim_matches('`'), cells[2], cells[3], cells[4]));
        }
        let variables = ControllerVpa::variables();
        assert_eq!(documented.len(), variables.len(), "{documented:?}");
        for (d, v) in documented.iter().zip(variables) {
            let base_type = match v.base_type {
                fmi2_export::BaseType::Real => "Real",
                fmi2_export::BaseType::Integer => "Integer",
                fmi2_export::BaseType::Boolean => "Boolean",
                fmi2_export::BaseType::String => "String",
            };
            let start = match v.start {
                Some(fmi2_export::Start::Real(x)) => Some(x),
                _ => None,
            };
            assert_eq!((d.0, d.1, d.2, d.3), (v.causality, v.name, base_type, v.unit.unwrap_or("-")));
            assert_eq!(d.4.parse::<f64>().ok(), start, "start of {}", v.name);
        }
    }

    /// The FMU variable names of the tank parameters agree with the sbs's.
    #[test]
    fn tank_parameter_names_match_the_sbs() {
        let names: Vec<&str> = ControllerVpa::variables().iter().map(|v| v.name).collect();
        for id in TankId::ALL {
            for name in &tank_parameter_names(id)[..4] {
                assert!(names.contains(name), "{name}");
            }
        }
    }

    fn initialized() -> (ControllerVpa, Context) {
        let ctx = Context::detached(None);
        let mut fmu = ControllerVpa::default();
        fmu.initialize(&ctx).unwrap();
        (fmu, ctx)
    }

    /// A descent script: altitude falling at 0.7 m/s from 50 m to the hover.
    fn set_inputs(fmu: &mut ControllerVpa, t: f64) {
        let altitude = (50.0 - 0.7 * t).max(gains::HOVER_ALTITUDE_M);
        (fmu.baro_altitude, fmu.gnss_altitude) = (altitude, altitude);
        fmu.gnss_climb_rate = if altitude > gains::HOVER_ALTITUDE_M { -0.7 } else { 0.0 };
        fmu.static_pressure = 100725.8 + 50.0 * (0.3 * t).sin();
    }

    fn outputs(f: &ControllerVpa) -> (f64, f64, i32, f64, bool) {
        (f.pump_speed_cmd, f.valve_middle_cmd, f.mission_phase, f.phase_time, f.cargo_release)
    }

    #[test]
    fn samples_at_fifty_hertz_whatever_the_communication_step() {
        let (mut coarse, ctx) = initialized();
        let (mut fine, _) = initialized();
        assert_eq!(coarse.mission_phase, 1);
        for k in 0..4000 {
            let t = 0.02 * k as f64;
            set_inputs(&mut coarse, t);
            coarse.do_step(&ctx, t, 0.02).unwrap();
            set_inputs(&mut fine, t);
            fine.do_step(&ctx, t, 0.01).unwrap();
            set_inputs(&mut fine, t + 0.01);
            fine.do_step(&ctx, t + 0.01, 0.01).unwrap();
            assert_eq!(outputs(&coarse), outputs(&fine), "t = {t}");
        }
        // the script reached the hover and the cargo release
        assert_eq!(coarse.mission_phase, 2);
        assert!(coarse.cargo_release);
        // a step of 0.1 s runs five samples with the inputs held; a tiny step runs none
        let before = coarse.phase_time;
        coarse.do_step(&ctx, 80.0, 0.1).unwrap();
        assert!((coarse.phase_time - before - 0.1).abs() < 1e-9);
        coarse.do_step(&ctx, 80.1, 2e-14).unwrap();
        assert!((coarse.phase_time - before - 0.1).abs() < 1e-9);
    }

    #[test]
    fn rejected_inputs_give_the_safe_command_and_a_fault_flag() {
        let (mut fmu, ctx) = initialized();
        fmu.do_step(&ctx, 0.0, 0.02).unwrap();
        assert!(fmu.pump_speed_cmd > 0.0 && !fmu.input_fault);
        fmu.static_pressure = 0.0; // no air data sensor reads that
        fmu.do_step(&ctx, 0.02, 0.02).unwrap();
        assert!(fmu.input_fault);
        assert_eq!(fmu.pump_speed_cmd, 0.0);
        assert_eq!([fmu.valve_front_cmd, fmu.valve_middle_cmd, fmu.valve_rear_cmd], [0.0; 3]);
        assert!(fmu.last_fault.as_deref().unwrap().contains("static_pressure"));
        fmu.static_pressure = 100725.8;
        fmu.ahrs_pitch = f64::NAN; // the FMI layer refuses this on set; a direct caller may not
        fmu.do_step(&ctx, 0.04, 0.02).unwrap();
        assert!(fmu.input_fault && fmu.last_fault.as_deref().unwrap().contains("'ahrs_pitch'"));
        fmu.ahrs_pitch = 0.0;
        fmu.do_step(&ctx, 0.06, 0.02).unwrap();
        assert!(!fmu.input_fault && fmu.pump_speed_cmd > 0.0);
        assert_eq!(fmu.last_fault, None);
    }

    #[test]
    fn parameters_are_checked_at_initialization() {
        let ctx = Context::detached(None);
        let mut fmu = ControllerVpa { valve_area: 0.0, ..ControllerVpa::default() };
        let err = fmu.initialize(&ctx).unwrap_err();
        assert!(err.0.contains("'valve_area'"), "{err}");
        let mut fmu = ControllerVpa { sample_period: 0.0, ..ControllerVpa::default() };
        assert!(fmu.initialize(&ctx).unwrap_err().0.contains("'sample_period'"));
        let mut fmu = ControllerVpa { pump_rated_head: 130.0, ..ControllerVpa::default() };
        assert!(fmu.initialize(&ctx).unwrap_err().0.contains("'pump_rated_head'"));
        let mut fmu = ControllerVpa { structural_mass: -1.0, ..ControllerVpa::default() };
        assert!(fmu.initialize(&ctx).unwrap_err().0.contains("'structural_mass'"));
    }

    #[test]
    fn the_variants_share_the_interface_and_differ_in_identity() {
        let (vpa, frozen) = (ControllerVpa::variables(), ControllerFrozen::variables());
        assert_eq!(vpa.len(), frozen.len());
        for (a, b) in vpa.iter().zip(frozen) {
            assert_eq!((a.name, a.base_type, a.causality, a.unit, a.start), (b.name, b.base_type, b.causality, b.unit, b.start));
        }
        assert_ne!(ControllerVpa::GUID, ControllerFrozen::GUID);
        let xml = fmi2_export::model_description_xml::<ControllerFrozen>();
        assert!(xml.contains("modelIdentifier=\"controller_frozen\""));
        assert!(fmi2_export::model_description_xml::<ControllerVpa>().contains("modelIdentifier=\"controller_vpa\""));
    }
}
