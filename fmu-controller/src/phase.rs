//! Mission phase machine (paper Algorithm 1, k_phase; SPEC 7 mission steps 1-4).
//!
//! The phases only move forward, one step per controller sample at most, on measured states:
//!
//! | from | to | fires when |
//! |---|---|---|
//! | 1 DESCENT | 2 BALANCE | abs(h - h_hover) <= 0.5 m and abs(climb rate) <= 0.05 m/s |
//! | 2 BALANCE | 3 TRIM | load-cell force <= 1 kg x g (the cargo is off) |
//! | 3 TRIM | 4 CLIMB | time in TRIM >= 30 s and abs(h - h_hover) <= 0.5 m, abs(climb rate) <= 0.05 m/s, abs(theta) <= 1 deg, abs(q) <= 0.05 deg/s; or time in TRIM >= 120 s |
//!
//! CLIMB is final. The thresholds are in [`crate::gains`]. Time in phase counts controller
//! samples (including the sample of the transition's evaluation) and restarts at zero on entry.

use crate::gains;
use serde::{Deserialize, Serialize};

/// Mission phase; the discriminant is the FMU's Integer `mission_phase`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum Phase {
    /// Descend from the start altitude to the hover at V_des.
    #[default]
    Descent = 1,
    /// Hover while the cargo is released and seawater taken in.
    Balance = 2,
    /// Post-transfer trim: hover until settled.
    Trim = 3,
    /// Flight resumption: climb to 167 m and 12 deg on drainage.
    Climb = 4,
}

impl Phase {
    /// The phase number of Algorithm 1 (1..4).
    pub fn number(self) -> i32 {
        self as i32
    }
}

/// The measured states the transitions look at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhaseSignals {
    pub altitude_m: f64,
    /// Positive up (m/s).
    pub climb_rate_m_s: f64,
    /// Positive nose up (rad).
    pub pitch_rad: f64,
    pub pitch_rate_rad_s: f64,
    /// Force the cargo exerts on its connection (load cell), positive while carrying (N).
    pub connection_force_n: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct PhaseMachine {
    phase: Phase,
    time_in_phase_s: f64,
}

impl PhaseMachine {
    pub fn phase(&self) -> Phase {
        self.phase
    }

    pub fn time_in_phase_s(&self) -> f64 {
        self.time_in_phase_s
    }

    /// Advances by one controller period and takes at most one transition.
    pub fn update(&mut self, s: &PhaseSignals, period_s: f64) -> Phase {
        self.time_in_phase_s += period_s;
        // half a sample of slack, so that a sum of periods does not miss a threshold by rounding
        let elapsed = |threshold_s: f64| self.time_in_phase_s + 0.5 * period_s >= threshold_s;
        let next = match self.phase {
            Phase::Descent => arriving(s).then_some(Phase::Balance),
            Phase::Balance => {
                (s.connection_force_n <= gains::CARGO_RELEASED_FORCE_N).then_some(Phase::Trim)
            }
            Phase::Trim => {
                let settled = elapsed(gains::TRIM_MIN_S)
                    && hovering(s)
                    && s.pitch_rad.abs() <= gains::TRIM_PITCH_BAND_RAD
                    && s.pitch_rate_rad_s.abs() <= gains::TRIM_PITCH_RATE_BAND_RAD_S;
                (settled || elapsed(gains::TRIM_MAX_S)).then_some(Phase::Climb)
            }
            Phase::Climb => None,
        };
        if let Some(phase) = next {
            self.phase = phase;
            self.time_in_phase_s = 0.0;
        }
        self.phase
    }
}

/// Near the hover altitude and slow enough for BALANCE's middle drain to catch the ship.
fn arriving(s: &PhaseSignals) -> bool {
    (s.altitude_m - gains::HOVER_ALTITUDE_M).abs() <= gains::DESCENT_END_ALTITUDE_BAND_M
        && s.climb_rate_m_s.abs() <= gains::DESCENT_END_SPEED_BAND_M_S
}

/// At the hover altitude and nearly at rest vertically.
fn hovering(s: &PhaseSignals) -> bool {
    (s.altitude_m - gains::HOVER_ALTITUDE_M).abs() <= gains::HOVER_ALTITUDE_BAND_M
        && s.climb_rate_m_s.abs() <= gains::HOVER_SPEED_BAND_M_S
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::G;

    const T: f64 = 0.02;

    /// Settled hover with the cargo still attached.
    fn hover() -> PhaseSignals {
        PhaseSignals {
            altitude_m: gains::HOVER_ALTITUDE_M,
            climb_rate_m_s: 0.0,
            pitch_rad: 0.0,
            pitch_rate_rad_s: 0.0,
            connection_force_n: 996.581 * G,
        }
    }

    fn machine_in(phase: Phase) -> PhaseMachine {
        PhaseMachine { phase, time_in_phase_s: 0.0 }
    }

    #[test]
    fn descent_ends_only_at_the_hover_altitude_and_nearly_at_rest() {
        let mut m = PhaseMachine::default();
        assert_eq!(m.phase(), Phase::Descent);
        // high up, descending: stays
        let mut s = PhaseSignals { altitude_m: 50.0, climb_rate_m_s: -0.7, ..hover() };
        assert_eq!(m.update(&s, T), Phase::Descent);
        // at the altitude but still moving down faster than the band
        s.altitude_m = 3.2;
        s.climb_rate_m_s = -0.11;
        assert_eq!(m.update(&s, T), Phase::Descent);
        // slow enough but 1.1 m too high
        s.altitude_m = 4.1;
        s.climb_rate_m_s = -0.09;
        assert_eq!(m.update(&s, T), Phase::Descent);
        // below the band too
        s.altitude_m = 1.9;
        assert_eq!(m.update(&s, T), Phase::Descent);
        // inside both bands: fires, and the time in phase restarts
        s.altitude_m = 3.95;
        assert_eq!(m.update(&s, T), Phase::Balance);
        assert_eq!(m.time_in_phase_s(), 0.0);
    }

    #[test]
    fn balance_ends_only_when_the_load_cell_is_unloaded() {
        let mut m = machine_in(Phase::Balance);
        let mut s = hover();
        for force in [996.581 * G, 500.0 * G, 1.01 * G] {
            s.connection_force_n = force;
            assert_eq!(m.update(&s, T), Phase::Balance, "{force}");
        }
        // a hover disturbance does not matter in BALANCE
        s.altitude_m = 10.0;
        s.connection_force_n = 0.99 * G;
        assert_eq!(m.update(&s, T), Phase::Trim);
    }

    #[test]
    fn trim_waits_for_the_minimum_time_and_the_settled_hover() {
        let released = PhaseSignals { connection_force_n: 0.0, ..hover() };
        // settled from the start: fires at exactly TRIM_MIN_S
        let mut m = machine_in(Phase::Trim);
        let steps = (gains::TRIM_MIN_S / T).round() as usize;
        for _ in 1..steps {
            assert_eq!(m.update(&released, T), Phase::Trim);
        }
        assert_eq!(m.update(&released, T), Phase::Climb);

        // each settling condition alone holds the climb back
        let unsettled = [
            PhaseSignals { altitude_m: 3.6, ..released },
            PhaseSignals { climb_rate_m_s: 0.06, ..released },
            PhaseSignals { pitch_rad: 1.1f64.to_radians(), ..released },
            PhaseSignals { pitch_rate_rad_s: 0.06f64.to_radians(), ..released },
        ];
        for s in unsettled {
            let mut m = machine_in(Phase::Trim);
            for _ in 0..2 * steps {
                assert_eq!(m.update(&s, T), Phase::Trim, "{s:?}");
            }
        }
    }

    #[test]
    fn trim_times_out_into_the_climb() {
        let s = PhaseSignals { pitch_rad: 5f64.to_radians(), connection_force_n: 0.0, ..hover() };
        let mut m = machine_in(Phase::Trim);
        let steps = (gains::TRIM_MAX_S / T).round() as usize;
        for _ in 1..steps {
            assert_eq!(m.update(&s, T), Phase::Trim);
        }
        assert_eq!(m.update(&s, T), Phase::Climb);
    }

    #[test]
    fn climb_is_final_and_phases_never_go_back() {
        let mut m = machine_in(Phase::Climb);
        for s in [hover(), PhaseSignals { altitude_m: 50.0, ..hover() }] {
            assert_eq!(m.update(&s, T), Phase::Climb);
        }
        // BALANCE does not return to DESCENT when the ship leaves the hover band
        let mut m = machine_in(Phase::Balance);
        assert_eq!(m.update(&PhaseSignals { altitude_m: 20.0, ..hover() }, T), Phase::Balance);
        assert_eq!([1, 2, 3, 4], [Phase::Descent, Phase::Balance, Phase::Trim, Phase::Climb].map(Phase::number));
    }

    #[test]
    fn one_transition_per_sample() {
        // Conditions of every transition true at once: DESCENT moves to BALANCE only.
        let s = PhaseSignals { connection_force_n: 0.0, ..hover() };
        let mut m = PhaseMachine::default();
        assert_eq!(m.update(&s, T), Phase::Balance);
        assert_eq!(m.update(&s, T), Phase::Trim);
        assert_eq!(m.update(&s, T), Phase::Trim);
    }
}
