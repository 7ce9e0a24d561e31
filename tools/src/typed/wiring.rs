//! The nominal system's connections as typed field copies: the table below is the .ssd's
//! connection list, grouped by consumer, written once; it expands into the connection names
//! (checked against a run's plan and, in the tests, against ssp/SystemStructure.ssd) and into
//! plain assignments `consumer.input = producer.output`, which the compiler checks for names
//! and types.

use std::collections::BTreeSet;

use anyhow::{bail, Result};
use fmu_controller::fmu::{ControllerFrozen, ControllerVpa};

use airship_cosim::master::Plan;

use super::Nominal;

/// Which models are at the end of a step at this base instant: the due ones step from here,
/// and only these have outputs of this instant (the others' fields already hold the end of
/// their running step).
#[derive(Debug, Clone, Copy)]
pub struct Due {
    pub airship: bool,
    pub sbs: bool,
    pub sensors: bool,
    pub controller: bool,
}

/// Jacobi coupling, called before any model steps: a connection copies when both its ends
/// are due, i.e. at the multiples of lcm(m_from, m_to) as libcosim's transfer rule; in between
/// the input field holds the last copy (sample-and-hold).
pub trait Wiring {
    fn wire(&mut self, due: Due);
}

/// Hands the connection table to `$then!` after `$args`, so that the table is written once
/// and expanded both into names and into the field copies of each controller type.
macro_rules! nominal_connections {
    ($then:ident! $args:tt) => {
        $then! { $args
            airship {
                ballast_mass: sbs.ballast_mass,
                ballast_first_moment_x: sbs.ballast_first_moment_x,
                ballast_first_moment_y: sbs.ballast_first_moment_y,
                ballast_first_moment_z: sbs.ballast_first_moment_z,
                ballast_inertia_xx: sbs.ballast_inertia_xx,
                ballast_inertia_yy: sbs.ballast_inertia_yy,
                ballast_inertia_zz: sbs.ballast_inertia_zz,
                ballast_inertia_xy: sbs.ballast_inertia_xy,
                ballast_inertia_xz: sbs.ballast_inertia_xz,
                ballast_inertia_yz: sbs.ballast_inertia_yz,
                ballast_mass_rate: sbs.ballast_mass_rate,
                ballast_first_moment_rate_x: sbs.ballast_first_moment_rate_x,
                ballast_first_moment_rate_y: sbs.ballast_first_moment_rate_y,
                ballast_first_moment_rate_z: sbs.ballast_first_moment_rate_z,
                ballast_inertia_rate_xx: sbs.ballast_inertia_rate_xx,
                ballast_inertia_rate_yy: sbs.ballast_inertia_rate_yy,
                ballast_inertia_rate_zz: sbs.ballast_inertia_rate_zz,
                ballast_inertia_rate_xy: sbs.ballast_inertia_rate_xy,
                ballast_inertia_rate_xz: sbs.ballast_inertia_rate_xz,
                ballast_inertia_rate_yz: sbs.ballast_inertia_rate_yz,
                exchange_force_x: sbs.force_x,
                exchange_moment_x: sbs.moment_x,
                exchange_force_y: sbs.force_y,
                exchange_moment_y: sbs.moment_y,
                exchange_force_z: sbs.force_z,
                exchange_moment_z: sbs.moment_z,
                cargo_release: controller.cargo_release,
            }
            sbs {
                altitude: airship.altitude,
                pitch: airship.pitch,
                roll: airship.roll,
                u: airship.u,
                v: airship.v,
                w: airship.w,
                p: airship.p,
                q: airship.q,
                r: airship.r,
                pump_speed_cmd: controller.pump_speed_cmd,
                valve_front_cmd: controller.valve_front_cmd,
                valve_middle_cmd: controller.valve_middle_cmd,
                valve_rear_cmd: controller.valve_rear_cmd,
                fill_split: controller.fill_split,
            }
            sensors {
                altitude: airship.altitude,
                vertical_speed: airship.vertical_speed,
                roll: airship.roll,
                pitch: airship.pitch,
                p: airship.p,
                q: airship.q,
                r: airship.r,
                u: airship.u,
                v: airship.v,
                w: airship.w,
                u_dot: airship.u_dot,
                v_dot: airship.v_dot,
                w_dot: airship.w_dot,
                air_pressure: airship.air_pressure,
                air_temperature: airship.air_temperature,
                cargo_connection_force: airship.cargo_connection_force,
                gas_temperature: airship.air_temperature,
                level_front: sbs.level_front,
                level_middle: sbs.level_middle,
                level_rear: sbs.level_rear,
                pump_speed: sbs.pump_speed,
                pump_flow: sbs.pump_flow,
                valve_front: sbs.valve_front,
                valve_middle: sbs.valve_middle,
                valve_rear: sbs.valve_rear,
            }
            controller {
                baro_altitude: sensors.baro_altitude,
                gnss_altitude: sensors.gnss_altitude,
                gnss_climb_rate: sensors.gnss_climb_rate,
                vertical_acceleration: sensors.vertical_acceleration,
                gnss_velocity_forward: sensors.gnss_velocity_forward,
                gnss_velocity_right: sensors.gnss_velocity_right,
                ahrs_roll: sensors.ahrs_roll,
                ahrs_pitch: sensors.ahrs_pitch,
                gyro_p: sensors.gyro_p,
                gyro_q: sensors.gyro_q,
                gyro_r: sensors.gyro_r,
                tank_level_front: sensors.tank_level_front,
                tank_level_middle: sensors.tank_level_middle,
                tank_level_rear: sensors.tank_level_rear,
                load_cell_force: sensors.load_cell_force,
                pump_speed_measured: sensors.pump_speed_measured,
                intake_flow: sensors.intake_flow,
                valve_front_position: sensors.valve_front_position,
                valve_middle_position: sensors.valve_middle_position,
                valve_rear_position: sensors.valve_rear_position,
                static_pressure: sensors.static_pressure,
                outside_air_temperature: sensors.outside_air_temperature,
                lifting_gas_temperature: sensors.lifting_gas_temperature,
            }
        }
    };
}

macro_rules! connection_names {
    (() $($to:ident { $($input:ident: $from:ident . $output:ident),* $(,)? })*) => {
        /// Every connection of the table as `[producer, output, consumer, input]`.
        const CONNECTIONS: &[[&str; 4]] = &[
            $($([stringify!($from), stringify!($output), stringify!($to), stringify!($input)],)*)*
        ];
    };
}

macro_rules! field_copies {
    (($controller:ty) $($to:ident { $($input:ident: $from:ident . $output:ident),* $(,)? })*) => {
        impl Wiring for Nominal<$controller> {
            fn wire(&mut self, due: Due) {
                $(
                    if due.$to {
                        $(
                            if due.$from {
                                self.$to.$input = self.$from.$output;
                            }
                        )*
                    }
                )*
            }
        }
    };
}

nominal_connections!(connection_names!());
nominal_connections!(field_copies!(ControllerVpa));
nominal_connections!(field_copies!(ControllerFrozen));

/// The connections of `plan` as `[producer, output, consumer, input]`.
fn plan_connections(plan: &Plan) -> BTreeSet<[String; 4]> {
    plan.transfers
        .iter()
        .zip(&plan.transfer_ends)
        .map(|(transfer, (output, input))| {
            let (to, input) = input.split_once('.').expect("component.variable");
            [plan.components[transfer.from].name.clone(), output.clone(), to.to_owned(), input.to_owned()]
        })
        .collect()
}

/// Refuses a plan whose connections are not exactly the table's.
pub fn check(plan: &Plan) -> Result<()> {
    let table: BTreeSet<[String; 4]> = CONNECTIONS.iter().map(|c| c.map(str::to_owned)).collect();
    let planned = plan_connections(plan);
    if table != planned {
        let missing: Vec<_> = planned.difference(&table).collect();
        let extra: Vec<_> = table.difference(&planned).collect();
        bail!("the typed wiring is not the system's: not wired {missing:?}, wired but not connected {extra:?}");
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::nominal_sources;
    use airship_cosim::master::Options;

    #[test]
    fn the_typed_wiring_is_exactly_the_ssd_connections() {
        let plan = nominal_sources::plan::<ControllerVpa>(&Options::default());
        assert_eq!(CONNECTIONS.len(), plan.transfers.len(), "a connection written twice");
        check(&plan).unwrap();
    }

    #[test]
    fn a_connection_the_table_lacks_is_refused() {
        let mut plan = nominal_sources::plan::<ControllerVpa>(&Options::default());
        plan.transfer_ends[0].0 = "pitch".to_owned();
        let error = check(&plan).unwrap_err().to_string();
        assert!(error.contains("not wired") && error.contains("\"pitch\""), "{error}");
    }
}
