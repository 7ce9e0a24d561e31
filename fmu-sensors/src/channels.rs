//! The measurement channels and the plant truth each one measures.

use crate::kinematics::{heading_frame_velocity_m_s, vertical_acceleration_m_s2, BodyMotion};

/// Plant and ballast-system truth, as the sensors FMU receives it (SI units).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Truth {
    pub altitude_m: f64,
    /// dh/dt, up positive.
    pub vertical_speed_m_s: f64,
    pub roll_rad: f64,
    pub pitch_rad: f64,
    pub motion: BodyMotion,
    pub air_pressure_pa: f64,
    pub air_temperature_k: f64,
    pub gas_temperature_k: f64,
    /// Load-cell force of the cargo connection (tension positive).
    pub cargo_connection_force_n: f64,
    /// Front, middle, rear.
    pub tank_level_m: [f64; 3],
    pub pump_speed_rad_s: f64,
    /// Intake flow through the pump line (m^3/s).
    pub intake_flow_m3_s: f64,
    /// Front, middle, rear drain valve openings.
    pub valve_opening: [f64; 3],
}

/// Every channel. The discriminant is the channel's noise stream: fixed, so adding a
/// channel at the end never changes another channel's noise.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ChannelId {
    BaroAltitude = 0,
    GnssAltitude = 1,
    GnssClimbRate = 2,
    AhrsRoll = 3,
    AhrsPitch = 4,
    GyroP = 5,
    GyroQ = 6,
    GyroR = 7,
    VerticalAcceleration = 8,
    TankLevelFront = 9,
    TankLevelMiddle = 10,
    TankLevelRear = 11,
    LoadCellForce = 12,
    PumpSpeed = 13,
    ValveFrontPosition = 14,
    ValveMiddlePosition = 15,
    ValveRearPosition = 16,
    StaticPressure = 17,
    OutsideAirTemperature = 18,
    LiftingGasTemperature = 19,
    GnssVelocityForward = 20,
    GnssVelocityRight = 21,
    IntakeFlow = 22,
}

impl ChannelId {
    pub const ALL: [ChannelId; 23] = [
        ChannelId::BaroAltitude,
        ChannelId::GnssAltitude,
        ChannelId::GnssClimbRate,
        ChannelId::AhrsRoll,
        ChannelId::AhrsPitch,
        ChannelId::GyroP,
        ChannelId::GyroQ,
        ChannelId::GyroR,
        ChannelId::VerticalAcceleration,
        ChannelId::TankLevelFront,
        ChannelId::TankLevelMiddle,
        ChannelId::TankLevelRear,
        ChannelId::LoadCellForce,
        ChannelId::PumpSpeed,
        ChannelId::ValveFrontPosition,
        ChannelId::ValveMiddlePosition,
        ChannelId::ValveRearPosition,
        ChannelId::StaticPressure,
        ChannelId::OutsideAirTemperature,
        ChannelId::LiftingGasTemperature,
        ChannelId::GnssVelocityForward,
        ChannelId::GnssVelocityRight,
        ChannelId::IntakeFlow,
    ];

    /// Position in [`ChannelId::ALL`] and number of the channel's noise stream.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The true value this channel measures.
    pub fn truth(self, truth: &Truth) -> f64 {
        use ChannelId::*;
        match self {
            BaroAltitude | GnssAltitude => truth.altitude_m,
            GnssClimbRate => truth.vertical_speed_m_s,
            AhrsRoll => truth.roll_rad,
            AhrsPitch => truth.pitch_rad,
            GyroP => truth.motion.rate_rad_s[0],
            GyroQ => truth.motion.rate_rad_s[1],
            GyroR => truth.motion.rate_rad_s[2],
            VerticalAcceleration => {
                vertical_acceleration_m_s2(&truth.motion, truth.roll_rad, truth.pitch_rad)
            }
            TankLevelFront => truth.tank_level_m[0],
            TankLevelMiddle => truth.tank_level_m[1],
            TankLevelRear => truth.tank_level_m[2],
            LoadCellForce => truth.cargo_connection_force_n,
            PumpSpeed => truth.pump_speed_rad_s,
            IntakeFlow => truth.intake_flow_m3_s,
            ValveFrontPosition => truth.valve_opening[0],
            ValveMiddlePosition => truth.valve_opening[1],
            ValveRearPosition => truth.valve_opening[2],
            StaticPressure => truth.air_pressure_pa,
            OutsideAirTemperature => truth.air_temperature_k,
            LiftingGasTemperature => truth.gas_temperature_k,
            GnssVelocityForward => {
                heading_frame_velocity_m_s(&truth.motion, truth.roll_rad, truth.pitch_rad)[0]
            }
            GnssVelocityRight => {
                heading_frame_velocity_m_s(&truth.motion, truth.roll_rad, truth.pitch_rad)[1]
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_lists_every_channel_at_its_index() {
        for (i, id) in ChannelId::ALL.iter().enumerate() {
            assert_eq!(id.index(), i);
        }
    }
}
