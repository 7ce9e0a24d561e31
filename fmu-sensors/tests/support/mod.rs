//! Driving `SensorsFmu` directly, by variable name, as an importer would.

#![allow(dead_code)] // each test file uses part of it

use fmi2_export::{Causality, Context, Model, Variables};
use fmu_sensors::SensorsFmu;

/// (output, the input it reads), every channel but the vertical accelerometer.
pub const PASS_THROUGH: [(&str, &str); 20] = [
    ("baro_altitude", "altitude"),
    ("gnss_altitude", "altitude"),
    ("gnss_climb_rate", "vertical_speed"),
    ("ahrs_roll", "roll"),
    ("ahrs_pitch", "pitch"),
    ("gyro_p", "p"),
    ("gyro_q", "q"),
    ("gyro_r", "r"),
    ("tank_level_front", "level_front"),
    ("tank_level_middle", "level_middle"),
    ("tank_level_rear", "level_rear"),
    ("load_cell_force", "cargo_connection_force"),
    ("pump_speed_measured", "pump_speed"),
    ("intake_flow", "pump_flow"),
    ("valve_front_position", "valve_front"),
    ("valve_middle_position", "valve_middle"),
    ("valve_rear_position", "valve_rear"),
    ("static_pressure", "air_pressure"),
    ("outside_air_temperature", "air_temperature"),
    ("lifting_gas_temperature", "gas_temperature"),
];

pub fn vr(name: &str) -> u32 {
    SensorsFmu::variable_by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

pub fn get(fmu: &SensorsFmu, name: &str) -> f64 {
    fmu.get_real(vr(name)).unwrap()
}

pub fn set(fmu: &mut SensorsFmu, name: &str, value: f64) {
    assert!(fmu.set_real(vr(name), value), "cannot set {name}");
}

pub fn names(causality: Causality) -> Vec<&'static str> {
    SensorsFmu::variables()
        .iter()
        .filter(|v| v.causality == causality)
        .map(|v| v.name)
        .collect()
}

pub fn initialized(setup: impl FnOnce(&mut SensorsFmu)) -> SensorsFmu {
    let mut fmu = SensorsFmu::default();
    setup(&mut fmu);
    fmu.initialize(&Context::detached(None))
        .expect("initialize");
    fmu
}

/// Every output after each of `steps` steps of `step` s, inputs set by `inputs(fmu, t)`
/// before the step from t.
pub fn run(
    fmu: &mut SensorsFmu,
    step: f64,
    steps: usize,
    mut inputs: impl FnMut(&mut SensorsFmu, f64),
) -> Vec<(f64, Vec<f64>)> {
    let outputs: Vec<u32> = names(Causality::Output).iter().map(|n| vr(n)).collect();
    let ctx = Context::detached(None);
    (0..steps)
        .map(|i| {
            let t = i as f64 * step;
            inputs(fmu, t);
            fmu.do_step(&ctx, t, step).expect("step");
            (
                (i + 1) as f64 * step,
                outputs.iter().map(|&r| fmu.get_real(r).unwrap()).collect(),
            )
        })
        .collect()
}
