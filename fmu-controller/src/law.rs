//! The control laws of Algorithm 1, one controller sample at a time (50 Hz).
//!
//! - Vertical channel, every phase: a climb-rate loop outputs a vertical acceleration, and
//!   the mass balance turns it into a ballast flow. The neutral mass is m - heaviness and
//!   m_sched = m_neutral - m a_up / g (SPEC 7 writes + m a_ref / g with a_ref positive down).
//!   Phases 1-3 (descent and hover): v_d = clip(k (h_hover - h), -V_des, V_des), the
//!   descent-speed PD, and a net intake (m_sched - m) / (rho_w T) that the pump takes in
//!   (> 0) or the middle drain lets out (< 0). In BALANCE the intake adds the cargo's mass
//!   rate seen by the load cell, -(dF_conn/dt) / (g rho_w) low-passed, so the intake follows
//!   the unloading instead of lagging it; the sbs fills the middle tank first, and the fill
//!   split steers the CG (level hover, pitch damping) once the side tanks take the water.
//!   Phase 4 (climb): altitude PID -> climb-rate target, vertical-speed PID -> a_ref, and the
//!   drain schedule Q_sum = clip((m - m_sched) / (rho_w T_d), 0, Q_max), the lightness it
//!   drains for capped by the lift still to be lost on the way to 167 m.
//! - Pitch channel, phase 4: pitch PID on the rest attitude -> q_d, pitch-rate PID ->
//!   alpha_d, inverse dynamics M_y,req = I_yy alpha_d + M_gyro - M_ext,y with
//!   M_ext,y = -dI_yy/dt q, then the bounded allocation of [Q_sum, M_y,req] to the front and
//!   rear drains and the inverse valve law. The drains act on pitch mainly through the CG
//!   they move; see [`rest_pitch_rad`] and `Controller::pitch_moment_request_n_m` for why the
//!   gravity and aerodynamic moments are handled by the attitude loop, not cancelled.
//!
//! The two FMU variants differ only in [`PitchInertia`].

use crate::allocation::{self, DrainBound, Limit, Problem, Saturation};
use crate::gains;
use crate::inverse::{Hydraulics, Route};
use crate::phase::{Phase, PhaseMachine, PhaseSignals};
use crate::physics::{G, RHO_WATER};
use crate::pid::Pid;
use crate::low_pass::low_pass;
use crate::pump_switch::PumpSwitch;
use crate::valve_positioner::ValvePositioner;
use serde::{Deserialize, Serialize};

/// Where the inverse dynamics takes the pitch inertia from: the one difference between
/// `controller_vpa` and `controller_frozen` (SPEC 7, the paper's fair ablation).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum PitchInertia {
    /// Variable-property-aware: the measured I_yy(t) and the inertia-rate term Idot_yy q.
    Current,
    /// I_yy frozen at 6.674e5 kg m^2, no inertia-rate term.
    Frozen,
}

impl PitchInertia {
    /// (I_yy, dI_yy/dt) the inverse dynamics uses.
    fn pitch_inertia(self, m: &Measurements) -> (f64, f64) {
        match self {
            PitchInertia::Current => (m.inertia_yy_kg_m2, m.inertia_yy_rate_kg_m2_s),
            PitchInertia::Frozen => (gains::FROZEN_PITCH_INERTIA_KG_M2, 0.0),
        }
    }
}

/// The controller's inputs: the airship's and the ballast system's measured states. Body
/// axes FRD about the hull's centre of volume O_b, angles yaw-pitch-roll.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Measurements {
    pub altitude_m: f64,
    /// dh/dt, positive up.
    pub climb_rate_m_s: f64,
    pub roll_rad: f64,
    /// Positive nose up.
    pub pitch_rad: f64,
    /// Body rates p, q, r.
    pub roll_rate_rad_s: f64,
    pub pitch_rate_rad_s: f64,
    pub yaw_rate_rad_s: f64,
    /// Total mass (structure, cargo, helium, ballonet air, ballast).
    pub mass_kg: f64,
    /// Centre of gravity relative to O_b: x (forward) and z (down).
    pub cg_x_m: f64,
    pub cg_z_m: f64,
    /// Inertia tensor elements about O_b: I_xx, I_yy, I_zz and I_xz (= -sum m x z).
    pub inertia_xx_kg_m2: f64,
    pub inertia_yy_kg_m2: f64,
    pub inertia_zz_kg_m2: f64,
    pub inertia_xz_kg_m2: f64,
    pub inertia_yy_rate_kg_m2_s: f64,
    /// Estimated weight minus buoyancy, in kg (> 0 heavy).
    pub static_heaviness_kg: f64,
    /// Persisting pitching moment about O_b besides gravity, from the pitch observer (N m,
    /// nose up): the slow glide's aerodynamic moment once the vertical motion has died out.
    pub persisting_pitch_moment_n_m: f64,
    /// Cargo load-cell force, positive while the cargo hangs on it (N).
    pub connection_force_n: f64,
    /// Cargo mass rate seen by the load cell, low-passed (kg/s, < 0 while unloading).
    pub cargo_mass_rate_kg_s: f64,
    /// Tank volumes [front, middle, rear].
    pub tank_volumes_m3: [f64; 3],
    /// The intake head the pump model misses (m), see `estimation::intake_head`.
    pub intake_head_correction_m: f64,
    /// Measured intake flow, 0 within the flow meter's zero offset (m^3/s).
    pub intake_flow_m3_s: f64,
}

/// Volumes may exceed the capacity by this much before an input is rejected (rounding in
/// the plant's integration).
pub const VOLUME_TOLERANCE_M3: f64 = 1e-9;

impl Measurements {
    /// Rejects values a sensor cannot produce; the message names the FMU input.
    pub fn check(&self, capacities_m3: [f64; 3]) -> Result<(), String> {
        let named = [
            ("altitude", self.altitude_m),
            ("climb_rate", self.climb_rate_m_s),
            ("roll", self.roll_rad),
            ("pitch", self.pitch_rad),
            ("p", self.roll_rate_rad_s),
            ("q", self.pitch_rate_rad_s),
            ("r", self.yaw_rate_rad_s),
            ("mass", self.mass_kg),
            ("cg_x", self.cg_x_m),
            ("cg_z", self.cg_z_m),
            ("inertia_xx", self.inertia_xx_kg_m2),
            ("inertia_yy", self.inertia_yy_kg_m2),
            ("inertia_zz", self.inertia_zz_kg_m2),
            ("inertia_xz", self.inertia_xz_kg_m2),
            ("inertia_yy_rate", self.inertia_yy_rate_kg_m2_s),
            ("static_heaviness", self.static_heaviness_kg),
            ("persisting_pitch_moment", self.persisting_pitch_moment_n_m),
            ("connection_force", self.connection_force_n),
            ("cargo_mass_rate", self.cargo_mass_rate_kg_s),
            ("volume_front", self.tank_volumes_m3[0]),
            ("volume_middle", self.tank_volumes_m3[1]),
            ("volume_rear", self.tank_volumes_m3[2]),
        ];
        if let Some((name, value)) = named.iter().find(|(_, v)| !v.is_finite()) {
            return Err(format!("input '{name}' = {value} is not finite"));
        }
        for (name, value) in [("mass", self.mass_kg), ("inertia_yy", self.inertia_yy_kg_m2)] {
            if value <= 0.0 {
                return Err(format!("input '{name}' = {value} must be > 0"));
            }
        }
        let names = ["volume_front", "volume_middle", "volume_rear"];
        for i in 0..3 {
            let v = self.tank_volumes_m3[i];
            if v < -VOLUME_TOLERANCE_M3 || v > capacities_m3[i] + VOLUME_TOLERANCE_M3 {
                return Err(format!(
                    "input '{}' = {v} m3 is outside [0, {}] m3",
                    names[i], capacities_m3[i]
                ));
            }
        }
        Ok(())
    }

    fn phase_signals(&self) -> PhaseSignals {
        PhaseSignals {
            altitude_m: self.altitude_m,
            climb_rate_m_s: self.climb_rate_m_s,
            pitch_rad: self.pitch_rad,
            pitch_rate_rad_s: self.pitch_rate_rad_s,
            connection_force_n: self.connection_force_n,
        }
    }
}

/// The controller's outputs for one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Commands {
    pub pump_speed_rad_s: f64,
    /// Valve openings [front, middle, rear] in [0, 1].
    pub valve_openings: [f64; 3],
    /// Share of the side-tank fill going to the front tank, in [0, 1].
    pub fill_split: f64,
    /// Latched from the start of BALANCE.
    pub cargo_release: bool,
    pub phase: Phase,
    /// Net ballast flow the vertical channel asks for (> 0 intake, < 0 drainage, m^3/s).
    pub ballast_flow_request_m3_s: f64,
    /// Pitch moment request M_y,req of the inverse dynamics (N m; 0 outside CLIMB).
    pub pitch_moment_request_n_m: f64,
    /// Drain flows [front, rear] from the allocation (m^3/s; 0 outside CLIMB).
    pub allocated_drain_m3_s: [f64; 2],
    /// Achieved [total drain flow m^3/s, pitch moment N m] of the allocation.
    pub achieved: [f64; 2],
    /// || W (A Q - w_req) || of the allocation (0 outside CLIMB).
    pub allocation_residual: f64,
    /// Some drain flow sits on a bound the optimum presses against.
    pub allocation_saturated: bool,
    /// Some drain asks for more than its fully open valve delivers.
    pub valve_capacity_saturated: bool,
}

impl Commands {
    /// Everything closed and stopped: no water moves, the cargo command is kept.
    fn safe(phase: Phase, cargo_release: bool) -> Self {
        Commands {
            pump_speed_rad_s: 0.0,
            valve_openings: [0.0; 3],
            fill_split: 0.5,
            cargo_release,
            phase,
            ballast_flow_request_m3_s: 0.0,
            pitch_moment_request_n_m: 0.0,
            allocated_drain_m3_s: [0.0; 2],
            achieved: [0.0; 2],
            allocation_residual: 0.0,
            allocation_saturated: false,
            valve_capacity_saturated: false,
        }
    }
}

/// Net intake flow (m^3/s; > 0 in, < 0 out) that brings the mass to the schedule
/// m_sched = m_neutral - m a_up / g within `horizon_s` (paper section 3.2.2).
pub fn mass_balance_intake_m3_s(
    mass_kg: f64,
    heaviness_kg: f64,
    accel_up_m_s2: f64,
    horizon_s: f64,
) -> f64 {
    let neutral_kg = mass_kg - heaviness_kg;
    let scheduled_kg = neutral_kg - mass_kg * accel_up_m_s2 / G;
    (scheduled_kg - mass_kg) / (RHO_WATER * horizon_s)
}

/// Climb-rate target of phases 1-3 (m/s, up positive): towards the hover altitude at
/// v = min(V_des, k |dh|, v_b(|dh|)), dh = h - h_hover. The braking branch
/// v_b = w sqrt(dh (2 A - dh)), A = V_des / w, is the half swing of the altitude pendulum
/// (lift gradient against the ship's mass) that stops a ship entering it at V_des within A
/// without draining: the ship only has to become lighter, and the lift it gains on the way
/// down does that (see [`gains::DESCENT_BRAKING_FREQUENCY_1_S`]). The linear branch holds
/// the hover with a 10 s time constant.
pub fn hover_climb_rate_target_m_s(altitude_m: f64) -> f64 {
    let above_m = (altitude_m - gains::HOVER_ALTITUDE_M).abs();
    let w = gains::DESCENT_BRAKING_FREQUENCY_1_S;
    let swing_m = gains::DESCENT_SPEED_M_S / w;
    let braking = w * (above_m * (2.0 * swing_m - above_m)).max(0.0).sqrt();
    let braking = if above_m < swing_m { braking } else { f64::INFINITY };
    let speed = (gains::HOVER_APPROACH_GAIN_1_S * above_m)
        .min(braking)
        .min(gains::DESCENT_SPEED_M_S);
    if altitude_m > gains::HOVER_ALTITUDE_M { -speed } else { speed }
}

/// The heaviness range (kg) in which a drain-less descent enters the hover slowly enough for
/// BALANCE (whose middle drain can then lighten it). Moving, the ship gains or loses lift
/// G_lift per metre, so about the height where it is neutral it swings as a pendulum of
/// w^2 = g G_lift / M_eff (M_eff with the vertical added mass), and its energy about the
/// hover is conserved (the drag, neglected, only helps): from x above the hover (< 0 below)
/// at climb rate v with heaviness H it passes the hover at v_h with
/// (v_h / w)^2 = (v / w)^2 - x^2 + 2 x H / G_lift, so v_h <= v_b for
/// 2 x H / G_lift <= x^2 - (v / w)^2 + (v_b / w)^2: an upper bound on H above the hover, a
/// lower one below it while it rises (a ship rising towards the hover too fast must be heavy
/// enough to brake), where it is also never heavier than neutral unless braking needs it;
/// sinking below the hover it is never heavier than neutral (the energy would ask for water
/// that takes it further towards the sea before it returns). |x| counts
/// at least the hover band's half width, within which the phase ends anyway.
/// (A cap at G_lift x, the energy at rest, let ships sinking at 0.35 m/s through 15 m take
/// in 5 kg and pass the hover by 7 m; without the lower bound, a ship that had passed the
/// hover swung through the band on the 220 s pendulum for minutes.)
pub fn descent_heaviness_bounds_kg(m: &Measurements) -> (f64, f64) {
    let above_m = m.altitude_m - gains::HOVER_ALTITUDE_M;
    let band_m = gains::DESCENT_END_ALTITUDE_BAND_M;
    let x = if above_m >= 0.0 { above_m.max(band_m) } else { above_m.min(-band_m) };
    let w = (G * gains::LIFT_GRADIENT_KG_M / (m.mass_kg + gains::VERTICAL_ADDED_MASS_KG)).sqrt();
    let coast_m = m.climb_rate_m_s / w;
    let entry_m = gains::DESCENT_HOVER_ENTRY_SPEED_M_S / w;
    let bound_kg = gains::LIFT_GRADIENT_KG_M * (x * x - coast_m * coast_m + entry_m * entry_m) / (2.0 * x);
    if x > 0.0 {
        (f64::NEG_INFINITY, bound_kg)
    } else if m.climb_rate_m_s > 0.0 {
        (bound_kg, bound_kg.max(0.0))
    } else {
        // sinking below the hover, towards the sea: never heavier than neutral
        (f64::NEG_INFINITY, 0.0)
    }
}

/// `x` with the band +-`band` around zero removed (0 inside it, continuous outside).
pub fn deadband(x: f64, band: f64) -> f64 {
    x.signum() * (x.abs() - band).max(0.0)
}

/// Side-tank share of the intake going to the front tank (paper Algorithm 1, BALANCE):
/// split = clip(0.5 - k (x_G - x_G*), 0, 1) steers the measured CG to x_G* = K_q q (CG
/// forward: more water aft). The target is under O_b, so the hover stays level, moved forward
/// while the nose rises: the CG moment -m g x_G then damps the pitch pendulum, which the
/// fins hardly do at hover speeds.
pub fn fill_split(cg_x_m: f64, pitch_rate_rad_s: f64) -> f64 {
    let target_m = gains::FILL_PITCH_DAMPING_M_S_RAD * pitch_rate_rad_s;
    (0.5 - gains::FILL_SPLIT_CG_GAIN_1_M * (cg_x_m - target_m)).clamp(0.0, 1.0)
}

/// Total drain flow of the climb (paper section 3.2.2): the mass schedule
/// m_sched = m_neutral - m a_ref / g drained over T_d, Q_sum = clip((m - m_sched) / (rho_w T_d),
/// 0, Q_max), with m - m_sched = heaviness + m a_ref / g. Drainage cannot be undone, so the
/// lightness it asks for, m a_ref / g, is capped by the lift the ship still loses on the way
/// up, G_lift (h_target - h): the ship is never lighter than neutral at the target altitude.
/// While the acceleration sets the lightness, the schedule also drains the lift the climb
/// loses, G_lift dh/dt, so that the heaviness follows the schedule without a standing error
/// (an earlier build left it to the proportional term, which then drained in pulses). Once
/// the cap sets it, that loss is what brings the ship to neutral at the target, and nothing
/// is drained for it.
pub fn climb_drain_m3_s(m: &Measurements, accel_up_m_s2: f64) -> f64 {
    // negative above the target: a ship neutral there is heavy by G_lift (h - h_target) here
    let lift_to_lose_kg = gains::LIFT_GRADIENT_KG_M * (gains::CLIMB_ALTITUDE_M - m.altitude_m);
    let scheduled_kg = m.mass_kg * accel_up_m_s2 / G;
    let (lightness_kg, lift_loss_kg_s) = if scheduled_kg < lift_to_lose_kg {
        (scheduled_kg, gains::LIFT_GRADIENT_KG_M * m.climb_rate_m_s.max(0.0))
    } else {
        (lift_to_lose_kg, 0.0)
    };
    let excess_kg = m.static_heaviness_kg + lightness_kg;
    ((lift_loss_kg_s + excess_kg / gains::CLIMB_DRAIN_HORIZON_S) / RHO_WATER)
        .clamp(0.0, gains::CLIMB_DRAIN_MAX_M3_S)
}

/// The pitch the ship settles at with its present ballast, which the climb's attitude loop
/// regulates instead of the measured pitch: drainage cannot be undone, so the trim left when
/// the water stops moving must give the target. It is the attitude that puts the measured CG
/// under the centre of buoyancy O_b, tan(theta) = -x_G / z_G (where the gravity moment
/// -m g (z_G sin(theta) + x_G cos(theta)) vanishes), plus the deflection M_aero / k by the
/// aerodynamic moment that persists once the vertical motion has died out (the slow forward
/// glide the climb leaves), k = m g (z_G cos(theta) - x_G sin(theta)) the pendulum stiffness.
/// While the ship still climbs or sinks the aerodynamic moment is the vertical motion's own
/// and vanishes with it, so it is faded out linearly, fully left out from |climb rate| =
/// [`gains::REST_PITCH_AERO_FADE_M_S`] on. A CG at or above O_b has no rest attitude; the
/// measured pitch stands in.
pub fn rest_pitch_rad(m: &Measurements) -> f64 {
    let theta = m.pitch_rad;
    let stiffness_n_m = m.mass_kg * G * (m.cg_z_m * theta.cos() - m.cg_x_m * theta.sin());
    if m.cg_z_m <= 0.0 || stiffness_n_m <= 0.0 {
        return theta;
    }
    let persisting = (1.0 - m.climb_rate_m_s.abs() / gains::REST_PITCH_AERO_FADE_M_S).max(0.0);
    (-m.cg_x_m).atan2(m.cg_z_m) + persisting * m.persisting_pitch_moment_n_m / stiffness_n_m
}

/// Gyroscopic pitch term (w x I w)_y for a tensor symmetric about the x-z plane:
/// (I_xx - I_zz) p r + I_xz (r^2 - p^2) (N m).
pub fn gyroscopic_pitch_moment_n_m(m: &Measurements) -> f64 {
    let (p, r) = (m.roll_rate_rad_s, m.yaw_rate_rad_s);
    (m.inertia_xx_kg_m2 - m.inertia_zz_kg_m2) * p * r + m.inertia_xz_kg_m2 * (r * r - p * p)
}

/// The mission controller (one instance per FMU instance).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Controller {
    inertia: PitchInertia,
    hydraulics: Hydraulics,
    period_s: f64,
    phases: PhaseMachine,
    cargo_release: bool,
    /// Descent-speed PD, used for the descent and the hover (phases 1-3).
    hover_speed: Pid,
    climb_altitude: Pid,
    climb_speed: Pid,
    climb_pitch: Pid,
    climb_pitch_rate: Pid,
    /// Pump start/stop with minimum on and off times (phases 1-3).
    pump: PumpSwitch,
    /// Middle-drain flow command after its low-pass (m^3/s, >= 0, phases 2-3).
    middle_drain_m3_s: f64,
    middle_drain_valve: ValvePositioner,
    previous_drain_m3_s: [f64; 2],
}

impl Controller {
    pub fn new(inertia: PitchInertia, hydraulics: Hydraulics, period_s: f64) -> Self {
        Self {
            inertia,
            hydraulics,
            period_s,
            phases: PhaseMachine::default(),
            cargo_release: false,
            hover_speed: Pid::symmetric(gains::DESCENT_SPEED, period_s, gains::DESCENT_ACCEL_LIMIT_M_S2)
                .with_derivative_filter(gains::DESCENT_DERIVATIVE_FILTER_S),
            climb_altitude: Pid::symmetric(gains::CLIMB_ALTITUDE, period_s, gains::CLIMB_SPEED_LIMIT_M_S),
            climb_speed: Pid::symmetric(gains::CLIMB_VERTICAL_SPEED, period_s, gains::CLIMB_ACCEL_LIMIT_M_S2)
                .with_derivative_filter(gains::CLIMB_DERIVATIVE_FILTER_S),
            climb_pitch: Pid::symmetric(gains::CLIMB_PITCH, period_s, gains::CLIMB_PITCH_RATE_LIMIT_RAD_S),
            climb_pitch_rate: Pid::symmetric(gains::CLIMB_PITCH_RATE, period_s, gains::PITCH_ACCEL_LIMIT_RAD_S2)
                .with_derivative_filter(gains::CLIMB_DERIVATIVE_FILTER_S),
            pump: PumpSwitch::new(gains::PUMP_SWITCH),
            middle_drain_m3_s: 0.0,
            middle_drain_valve: ValvePositioner::new(gains::MIDDLE_DRAIN_DEADBAND),
            previous_drain_m3_s: [0.0; 2],
        }
    }

    pub fn phase(&self) -> Phase {
        self.phases.phase()
    }

    pub fn time_in_phase_s(&self) -> f64 {
        self.phases.time_in_phase_s()
    }

    /// The controller's model of the ballast hydraulics.
    pub fn hydraulics(&self) -> &Hydraulics {
        &self.hydraulics
    }

    /// The commands of a sample whose inputs were rejected: see [`Controller::step`].
    pub fn safe_commands(&self) -> Commands {
        Commands::safe(self.phase(), self.cargo_release)
    }

    /// One controller sample. Invalid inputs (non-finite, a tank volume outside its capacity,
    /// a nonpositive mass or inertia) skip the sample: the error says why, the caller applies
    /// [`Controller::safe_commands`] (pump stopped, valves shut), and the controller's state
    /// (phase, time in phase, integrators) is held.
    pub fn step(&mut self, m: &Measurements) -> Result<Commands, String> {
        m.check(self.hydraulics.capacities_m3())?;
        let before = self.phase();
        let phase = self.phases.update(&m.phase_signals(), self.period_s);
        if phase != before {
            self.enter(phase);
        }
        let commands = match phase {
            Phase::Descent | Phase::Balance | Phase::Trim => self.hover_law(m, phase),
            Phase::Climb => self.climb_law(m),
        };
        Ok(commands)
    }

    fn enter(&mut self, phase: Phase) {
        match phase {
            Phase::Climb => {
                for pid in [
                    &mut self.climb_altitude,
                    &mut self.climb_speed,
                    &mut self.climb_pitch,
                    &mut self.climb_pitch_rate,
                ] {
                    pid.reset();
                }
                self.previous_drain_m3_s = [0.0; 2];
                self.middle_drain_m3_s = 0.0;
                self.middle_drain_valve.shut();
                self.pump.stop();
            }
            Phase::Descent | Phase::Balance | Phase::Trim => {}
        }
    }

    /// Phases 1-3: descend to and hold the hover on intake and middle-tank drainage.
    fn hover_law(&mut self, m: &Measurements, phase: Phase) -> Commands {
        let climb_rate_target = hover_climb_rate_target_m_s(m.altitude_m);
        let accel_up = self.hover_speed.update(climb_rate_target, m.climb_rate_m_s);
        let mut flow = mass_balance_intake_m3_s(
            m.mass_kg,
            m.static_heaviness_kg,
            accel_up,
            gains::HOVER_MASS_HORIZON_S,
        );
        if phase == Phase::Descent {
            // Algorithm 1's descent cannot drain: within the heaviness that lets it enter the
            // hover slowly
            let (least_kg, most_kg) = descent_heaviness_bounds_kg(m);
            let to = |kg: f64| (kg - m.static_heaviness_kg) / (RHO_WATER * gains::HOVER_MASS_HORIZON_S);
            flow = flow.min(to(most_kg)).max(to(least_kg)).min(gains::DESCENT_INTAKE_MAX_M3_S);
        }
        if phase == Phase::Balance {
            // the seawater intake follows the unloading the load cell sees
            flow -= m.cargo_mass_rate_kg_s / RHO_WATER;
        }
        let flow = deadband(flow, gains::VERTICAL_FLOW_DEADBAND_M3_S);
        // BALANCE: the unloading must be met by intake from its first second, so the pump is
        // started (and idles) first, and the cargo is released once it has run up
        let pump_running = self.pump.update(flow, phase == Phase::Balance, self.period_s);
        if phase == Phase::Balance && self.pump.running_for_s() >= gains::PUMP_RUN_UP_S {
            self.cargo_release = true;
        }
        let fill_split = fill_split(m.cg_x_m, m.pitch_rate_rad_s);
        let mut c = Commands::safe(phase, self.cargo_release);
        c.fill_split = fill_split;
        c.ballast_flow_request_m3_s = flow;
        let route = Route {
            split: fill_split,
            volumes_m3: m.tank_volumes_m3,
            altitude_m: m.altitude_m,
            pitch_rad: m.pitch_rad,
            roll_rad: m.roll_rad,
            head_correction_m: m.intake_head_correction_m,
        };
        if pump_running {
            c.pump_speed_rad_s = if flow > 0.0 {
                // until water flows, the pump is asked for at least the probe flow, so that
                // its speed, and the head observer's shut-off bound with it, rises quickly
                let probing = m.intake_flow_m3_s <= 0.0;
                let commanded_m3_s = if probing { flow.max(gains::INTAKE_PROBE_FLOW_M3_S) } else { flow };
                self.hydraulics.pump_speed_rad_s(commanded_m3_s, &route)
            } else {
                self.hydraulics.idle_pump_speed_rad_s(gains::PUMP_IDLE_SPEED_FRACTION, &route)
            };
        }
        if phase != Phase::Descent {
            // Algorithm 1: the descent takes water in only, its drains stay shut; a ship that
            // arrives heavy at the hover is lightened by the middle drain from BALANCE on,
            // also while the pump idles out its minimum on-time (its check valve holds), the
            // command smoothed (see gains::MIDDLE_DRAIN_FILTER_S) and sent through the
            // positioner's deadband (gains::MIDDLE_DRAIN_DEADBAND)
            let request_m3_s = (-flow).max(0.0);
            self.middle_drain_m3_s +=
                self.period_s / gains::MIDDLE_DRAIN_FILTER_S * (request_m3_s - self.middle_drain_m3_s);
            let opening = self.hydraulics.valve_opening(self.middle_drain_m3_s, m.tank_volumes_m3[1]);
            c.valve_openings[1] = self.middle_drain_valve.command(opening);
        }
        c
    }

    /// Pitch inverse dynamics (Algorithm 1 line 27): M_y,req = I_yy alpha_d + M_gyro - M_ext,y
    /// with M_ext,y = -dI_yy/dt q, the moment of the changing inertia (Euler's equation for
    /// d(I w)/dt). The gravity and aerodynamic moments are not cancelled here: the gravity
    /// moment of the ballast is what the drains change (its CG), so cancelling it would make
    /// the allocation chase its own effect, and the climb's aerodynamic moment is transient,
    /// so cancelling it with ballast that cannot be moved back leaves a wrong trim when the
    /// ship stops; the attitude loop's rest attitude accounts for both. (With the paper's
    /// M_ext,y = gravity + aerodynamic - dI_yy/dt q the nominal mission ends 6.7 deg low.)
    fn pitch_moment_request_n_m(&self, m: &Measurements, pitch_accel_rad_s2: f64) -> f64 {
        let (inertia, inertia_rate) = self.inertia.pitch_inertia(m);
        let external = -inertia_rate * m.pitch_rate_rad_s;
        inertia * pitch_accel_rad_s2 + gyroscopic_pitch_moment_n_m(m) - external
    }

    /// Phase 4: climb cascade, inverse dynamics and bounded drain allocation.
    fn climb_law(&mut self, m: &Measurements) -> Commands {
        let climb_rate_target = self.climb_altitude.update(gains::CLIMB_ALTITUDE_M, m.altitude_m);
        let accel_up = self.climb_speed.update(climb_rate_target, m.climb_rate_m_s);
        let total_drain = climb_drain_m3_s(m, accel_up);

        let pitch_rate_target = self.climb_pitch.update(gains::CLIMB_PITCH_RAD, rest_pitch_rad(m));
        let pitch_accel = self.climb_pitch_rate.update(pitch_rate_target, m.pitch_rate_rad_s);
        let moment = self.pitch_moment_request_n_m(m, pitch_accel);

        let volumes = [m.tank_volumes_m3[0], m.tank_volumes_m3[2]];
        let bounds = [0, 1].map(|i| {
            DrainBound::new(
                self.hydraulics.valve_capacity_m3_s(volumes[i]),
                volumes[i],
                self.period_s,
                gains::DRAIN_RATE_LIMIT_M3_S2,
                self.previous_drain_m3_s[i],
            )
        });
        let problem = Problem {
            effectiveness: allocation::effectiveness(
                volumes.map(|v| self.hydraulics.level_m(v)),
                self.hydraulics.side_drain_x_m(),
            ),
            weights: [gains::ALLOCATION_FLOW_WEIGHT, gains::ALLOCATION_MOMENT_WEIGHT],
            smoothing: gains::ALLOCATION_SMOOTHING,
            request: [total_drain, moment],
            previous_m3_s: self.previous_drain_m3_s,
            bounds,
        };
        let a = problem.solve();
        // the side drains get the allocation low-passed (see gains::CLIMB_DRAIN_FILTER_S)
        let drains_m3_s = [0, 1].map(|i| {
            low_pass(self.previous_drain_m3_s[i], a.flows_m3_s[i], gains::CLIMB_DRAIN_FILTER_S, self.period_s)
        });
        self.previous_drain_m3_s = drains_m3_s;

        let mut c = Commands::safe(Phase::Climb, self.cargo_release);
        c.valve_openings[0] = self.hydraulics.valve_opening(drains_m3_s[0], volumes[0]);
        c.valve_openings[2] = self.hydraulics.valve_opening(drains_m3_s[1], volumes[1]);
        c.ballast_flow_request_m3_s = -total_drain;
        c.pitch_moment_request_n_m = moment;
        c.allocated_drain_m3_s = a.flows_m3_s;
        c.achieved = a.achieved;
        c.allocation_residual = a.weighted_residual;
        c.allocation_saturated = a.saturation.iter().any(|s| *s != Saturation::Free);
        c.valve_capacity_saturated =
            a.saturation.contains(&Saturation::Upper(Limit::ValveCapacity));
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmu_sbs::SbsParams;

    const T: f64 = 0.02;

    fn controller(inertia: PitchInertia) -> Controller {
        Controller::new(inertia, Hydraulics::new(&SbsParams::default()).unwrap(), T)
    }

    /// A neutral ship at rest: 2.9 t, CG 0.23 m below O_b, the nominal pitch inertia.
    fn at_rest(altitude_m: f64) -> Measurements {
        Measurements {
            altitude_m,
            mass_kg: 2900.0,
            cg_z_m: 0.23,
            inertia_xx_kg_m2: 1.6e5,
            inertia_yy_kg_m2: gains::FROZEN_PITCH_INERTIA_KG_M2,
            inertia_zz_kg_m2: 6.5e5,
            connection_force_n: 996.581 * G,
            ..Measurements::default()
        }
    }

    /// A controller driven into BALANCE at the hover and held there until it releases the
    /// cargo (its pump has run up).
    fn released(mut c: Controller) -> Controller {
        let hover = at_rest(gains::HOVER_ALTITUDE_M);
        for _ in 0..10_000 {
            if c.step(&hover).unwrap().cargo_release {
                assert_eq!(c.phase(), Phase::Balance);
                return c;
            }
        }
        panic!("no release");
    }

    /// A controller driven into CLIMB through its phase conditions.
    fn climbing(inertia: PitchInertia, m: &Measurements) -> Controller {
        let mut c = released(controller(inertia));
        let hover = at_rest(gains::HOVER_ALTITUDE_M);
        c.step(&Measurements { connection_force_n: 0.0, ..hover }).unwrap(); // -> TRIM
        while c.phase() != Phase::Climb {
            c.step(&Measurements { connection_force_n: 0.0, ..*m }).unwrap();
        }
        c
    }

    #[test]
    fn mass_balance_schedules_the_neutral_mass_shifted_by_the_acceleration() {
        // neutral, no acceleration: nothing to do
        assert_eq!(mass_balance_intake_m3_s(2900.0, 0.0, 0.0, 5.0), 0.0);
        // 10 kg heavy: drain 10 kg over 5 s
        let q = mass_balance_intake_m3_s(2900.0, 10.0, 0.0, 5.0);
        assert!((q + 10.0 / (RHO_WATER * 5.0)).abs() < 1e-15);
        // to accelerate up at a the ship must be m a / g lighter than neutral (SPEC 7)
        let q = mass_balance_intake_m3_s(2900.0, 0.0, 0.1, 20.0);
        assert!((q + 2900.0 * 0.1 / G / (RHO_WATER * 20.0)).abs() < 1e-15);
    }

    #[test]
    fn rest_attitude_puts_the_cg_under_the_centre_of_buoyancy() {
        // at rest the gravity moment -m g (z_G sin(theta) + x_G cos(theta)) vanishes there
        let m = Measurements { cg_x_m: -0.0438, cg_z_m: 0.206, ..at_rest(167.0) };
        let theta = rest_pitch_rad(&m);
        assert!((m.cg_z_m * theta.sin() + m.cg_x_m * theta.cos()).abs() < 1e-15);
        assert!((theta.to_degrees() - 12.0).abs() < 0.01, "{}", theta.to_degrees());
        // the measured pitch does not matter while the ship climbs...
        let climbing = Measurements {
            pitch_rad: 0.1,
            climb_rate_m_s: 0.5,
            persisting_pitch_moment_n_m: -250.0,
            ..m
        };
        assert_eq!(rest_pitch_rad(&climbing), theta);
        // ...but at rest vertically the persisting aerodynamic moment deflects it by M / k
        let gliding = Measurements { climb_rate_m_s: 0.0, persisting_pitch_moment_n_m: 40.0, ..m };
        let k = m.mass_kg * G * (m.cg_z_m * m.pitch_rad.cos() - m.cg_x_m * m.pitch_rad.sin());
        assert!((rest_pitch_rad(&gliding) - theta - 40.0 / k).abs() < 1e-15);
        // half way through the fade, half of it
        let half = Measurements { climb_rate_m_s: -0.5 * gains::REST_PITCH_AERO_FADE_M_S, ..gliding };
        assert!((rest_pitch_rad(&half) - theta - 20.0 / k).abs() < 1e-15);
        // a CG above O_b has no rest attitude: the measured pitch stands in
        let top_heavy = Measurements { cg_z_m: -0.1, pitch_rad: 0.2, ..m };
        assert_eq!(rest_pitch_rad(&top_heavy), 0.2);
    }

    #[test]
    fn gyroscopic_moment_matches_the_vector_product() {
        // (w x I w)_y with the full tensor [[Ixx, 0, Ixz], [0, Iyy, 0], [Ixz, 0, Izz]]
        let m = Measurements {
            roll_rate_rad_s: 0.03,
            pitch_rate_rad_s: -0.02,
            yaw_rate_rad_s: 0.05,
            inertia_xz_kg_m2: -4.0e3,
            ..at_rest(100.0)
        };
        let w = [m.roll_rate_rad_s, m.pitch_rate_rad_s, m.yaw_rate_rad_s];
        let i = [
            [m.inertia_xx_kg_m2, 0.0, m.inertia_xz_kg_m2],
            [0.0, m.inertia_yy_kg_m2, 0.0],
            [m.inertia_xz_kg_m2, 0.0, m.inertia_zz_kg_m2],
        ];
        let iw = [0, 1, 2].map(|r| i[r][0] * w[0] + i[r][1] * w[1] + i[r][2] * w[2]);
        let expected = w[2] * iw[0] - w[0] * iw[2];
        assert!((gyroscopic_pitch_moment_n_m(&m) - expected).abs() < 1e-9);
    }

    #[test]
    fn climb_drain_is_capped_by_the_lift_still_to_lose() {
        let horizon_m3 = RHO_WATER * gains::CLIMB_DRAIN_HORIZON_S;
        // far below the target: the acceleration's lightness m a / g, plus the heaviness
        let low = Measurements { static_heaviness_kg: 1.0, ..at_rest(20.0) };
        let expected = (1.0 + low.mass_kg * 0.02 / G) / horizon_m3;
        assert!((climb_drain_m3_s(&low, 0.02) - expected).abs() < 1e-15);
        // 2 m below: never lighter than neutral at 167 m, G_lift * 2 m
        let near = Measurements { static_heaviness_kg: 1.0, ..at_rest(165.0) };
        let expected = (1.0 + 2.0 * gains::LIFT_GRADIENT_KG_M) / horizon_m3;
        assert!((climb_drain_m3_s(&near, 0.02) - expected).abs() < 1e-15);
        // 3 m above the target a ship neutral at 167 m is G_lift * 3 m heavy: only what it
        // carries beyond that is drained, a light ship drains nothing
        let above = Measurements { static_heaviness_kg: 1.0, ..at_rest(170.0) };
        let expected = (1.0 - 3.0 * gains::LIFT_GRADIENT_KG_M) / horizon_m3;
        assert!((climb_drain_m3_s(&above, 0.02) - expected).abs() < 1e-15);
        let held_up = Measurements { static_heaviness_kg: 0.5, ..above };
        assert_eq!(climb_drain_m3_s(&held_up, 0.02), 0.0);
        let light = Measurements { static_heaviness_kg: -1.0, ..above };
        assert_eq!(climb_drain_m3_s(&light, 0.02), 0.0);
        // decelerating: the ship may stay heavy, nothing to drain
        assert_eq!(climb_drain_m3_s(&low, -0.02), 0.0);
        // and never more than Q_max
        let heavy = Measurements { static_heaviness_kg: 1e4, ..at_rest(20.0) };
        assert_eq!(climb_drain_m3_s(&heavy, 0.0), gains::CLIMB_DRAIN_MAX_M3_S);
    }

    #[test]
    fn descent_heaviness_bounds_let_the_ship_enter_the_hover_slowly() {
        // the pendulum of the lift gradient against the ship's mass and added mass
        let entry_speed = |m: &Measurements, x: f64, heaviness_kg: f64| {
            let w = (G * gains::LIFT_GRADIENT_KG_M / (m.mass_kg + gains::VERTICAL_ADDED_MASS_KG)).sqrt();
            w * ((m.climb_rate_m_s / w).powi(2) - x * x + 2.0 * x * heaviness_kg / gains::LIFT_GRADIENT_KG_M).sqrt()
        };
        // from 10 m above, sinking at 0.3 m/s, with the bound's heaviness: the energy about
        // the hover leaves exactly the entry speed
        let sinking = Measurements { climb_rate_m_s: -0.3, ..at_rest(13.0) };
        let (least, most) = descent_heaviness_bounds_kg(&sinking);
        assert_eq!(least, f64::NEG_INFINITY);
        assert!((entry_speed(&sinking, 10.0, most) - gains::DESCENT_HOVER_ENTRY_SPEED_M_S).abs() < 1e-12);
        // rising away from the hover counts the same: it comes back at that speed
        let rising = Measurements { climb_rate_m_s: 0.3, ..sinking };
        assert_eq!(descent_heaviness_bounds_kg(&rising).1, most);
        // at rest 47 m up: half the lift still to gain, and a little for the entry speed
        let high = descent_heaviness_bounds_kg(&at_rest(50.0)).1;
        assert!(high > 0.5 * 47.0 * gains::LIFT_GRADIENT_KG_M && high < 0.51 * 47.0 * gains::LIFT_GRADIENT_KG_M);
        // 2 m below the hover rising at 0.14 m/s: heavy enough to brake into it
        let below = Measurements { climb_rate_m_s: 0.14, ..at_rest(1.0) };
        let (least, most) = descent_heaviness_bounds_kg(&below);
        assert!(least > 0.0 && most == least);
        assert!((entry_speed(&below, -2.0, least) - gains::DESCENT_HOVER_ENTRY_SPEED_M_S).abs() < 1e-12);
        // ... at rest or sinking below it: never heavier than neutral, nothing forced in
        assert_eq!(descent_heaviness_bounds_kg(&at_rest(1.0)), (f64::NEG_INFINITY, 0.0));
        let sinking_below = Measurements { climb_rate_m_s: -0.1, ..at_rest(1.0) };
        assert_eq!(descent_heaviness_bounds_kg(&sinking_below), (f64::NEG_INFINITY, 0.0));
    }

    #[test]
    fn descent_takes_water_in_with_the_valves_shut() {
        let mut c = controller(PitchInertia::Current);
        let m = at_rest(50.0);
        let out = c.step(&m).unwrap();
        assert_eq!(out.phase, Phase::Descent);
        assert!(!out.cargo_release);
        // v_d = -0.7 m/s from rest: Kp e = -0.56 m/s^2 clipped to the limit, i.e. m a / g
        // heavier (4.7 L/s at the mass horizon), within the heaviness bound (6.2 kg at 47 m
        // above the hover), at most the descent's intake limit, less the deadband
        let scheduled = m.mass_kg * gains::DESCENT_ACCEL_LIMIT_M_S2 / G / (RHO_WATER * gains::HOVER_MASS_HORIZON_S);
        assert!(scheduled > gains::DESCENT_INTAKE_MAX_M3_S);
        let expected = gains::DESCENT_INTAKE_MAX_M3_S - gains::VERTICAL_FLOW_DEADBAND_M3_S;
        assert!((out.ballast_flow_request_m3_s - expected).abs() < 1e-15);
        assert!(out.pump_speed_rad_s > 0.0);
        assert_eq!(out.valve_openings, [0.0; 3]);
        // descending too fast and heavy: the descent never drains (Algorithm 1); the pump,
        // started on the previous sample, idles out its minimum on-time, then stops
        let heavy = Measurements {
            climb_rate_m_s: -1.5,
            static_heaviness_kg: 20.0,
            tank_volumes_m3: [0.0, 0.05, 0.0],
            ..m
        };
        let idle = c.step(&heavy).unwrap();
        assert!(idle.ballast_flow_request_m3_s < 0.0);
        assert_eq!(idle.valve_openings, [0.0; 3]);
        assert!(idle.pump_speed_rad_s > 0.0 && idle.pump_speed_rad_s < out.pump_speed_rad_s);
        let on_samples = (gains::PUMP_SWITCH.min_on_s / T).round() as usize;
        let mut last = idle;
        for _ in 0..on_samples {
            last = c.step(&heavy).unwrap();
            assert_eq!(last.valve_openings, [0.0; 3]);
        }
        assert_eq!(last.pump_speed_rad_s, 0.0);
    }

    #[test]
    fn small_requests_fall_in_the_deadband() {
        assert_eq!(deadband(1e-4, 2e-4), 0.0);
        assert_eq!(deadband(-2e-4, 2e-4), 0.0);
        assert!((deadband(5e-4, 2e-4) - 3e-4).abs() < 1e-18);
        assert!((deadband(-5e-4, 2e-4) + 3e-4).abs() < 1e-18);
        // a hovering ship 0.03 kg off neutral (the deadband is 0.06 kg at the mass horizon)
        // moves no water; the pump, started in BALANCE, idles out its minimum on-time and stops
        let mut c = released(controller(PitchInertia::Current));
        let hover = Measurements {
            static_heaviness_kg: -0.03,
            connection_force_n: 0.0,
            ..at_rest(gains::HOVER_ALTITUDE_M)
        };
        let mut out = c.step(&hover).unwrap();
        assert_eq!(out.phase, Phase::Trim);
        for _ in 0..(gains::PUMP_SWITCH.min_on_s / T).round() as usize {
            assert_eq!(out.ballast_flow_request_m3_s, 0.0);
            assert_eq!(out.valve_openings, [0.0; 3]);
            out = c.step(&hover).unwrap();
        }
        assert_eq!((out.ballast_flow_request_m3_s, out.pump_speed_rad_s), (0.0, 0.0));
        assert_eq!(out.valve_openings, [0.0; 3]);
    }

    #[test]
    fn balance_releases_the_cargo_and_takes_in_its_mass_rate() {
        // BALANCE starts the pump and releases the cargo once it has run up
        let hover = at_rest(gains::HOVER_ALTITUDE_M);
        let mut c = controller(PitchInertia::Current);
        let run_up_samples = (gains::PUMP_RUN_UP_S / T).round() as usize;
        for _ in 0..run_up_samples {
            let out = c.step(&hover).unwrap();
            assert_eq!(out.phase, Phase::Balance);
            assert!(!out.cargo_release && out.pump_speed_rad_s > 0.0);
        }
        let out = c.step(&hover).unwrap();
        assert!(out.cargo_release && out.pump_speed_rad_s > 0.0);
        // Two controllers in BALANCE see the same states, one with the cargo unloading at
        // 15 kg/s: its intake is 15 kg/s of seawater less the deadband.
        let mut steady = released(controller(PitchInertia::Current));
        let mut unloading = released(controller(PitchInertia::Current));
        for k in 1..=1000 {
            let force = hover.connection_force_n - 15.0 * G * T * k as f64;
            let x = steady.step(&hover).unwrap();
            let y = unloading
                .step(&Measurements { connection_force_n: force, cargo_mass_rate_kg_s: -15.0, ..hover })
                .unwrap();
            assert_eq!((x.phase, y.phase), (Phase::Balance, Phase::Balance));
            assert_eq!(x.ballast_flow_request_m3_s, 0.0);
            let expected = 15.0 / RHO_WATER - gains::VERTICAL_FLOW_DEADBAND_M3_S;
            assert!((y.ballast_flow_request_m3_s - expected).abs() < 1e-15);
            assert!(y.pump_speed_rad_s > 0.0);
        }
        // the release command stays latched through TRIM and CLIMB
        let c = climbing(PitchInertia::Current, &hover);
        assert!(c.safe_commands().cargo_release);
    }

    #[test]
    fn fill_split_holds_the_cg_under_o_b_and_damps_the_pitch() {
        let mut c = controller(PitchInertia::Current);
        let hover = at_rest(gains::HOVER_ALTITUDE_M);
        c.step(&hover).unwrap();
        // CG under O_b, no rotation: an even split
        assert_eq!(c.step(&hover).unwrap().fill_split, 0.5);
        // CG 5 mm forward: more water aft
        let forward = c.step(&Measurements { cg_x_m: 0.005, ..hover }).unwrap();
        assert!((forward.fill_split - (0.5 - gains::FILL_SPLIT_CG_GAIN_1_M * 0.005)).abs() < 1e-12);
        // nose rising with the CG under O_b: the CG target moves forward, more water forward
        let q = 0.001;
        let rising = c.step(&Measurements { pitch_rate_rad_s: q, ..hover }).unwrap();
        let expected = 0.5 + gains::FILL_SPLIT_CG_GAIN_1_M * gains::FILL_PITCH_DAMPING_M_S_RAD * q;
        assert!((rising.fill_split - expected).abs() < 1e-12);
        // saturates within [0, 1]
        assert_eq!(c.step(&Measurements { cg_x_m: 1.0, ..hover }).unwrap().fill_split, 0.0);
        assert_eq!(c.step(&Measurements { cg_x_m: -1.0, ..hover }).unwrap().fill_split, 1.0);
    }

    #[test]
    fn climb_drains_front_and_rear_only() {
        // 2 kg heavy at the hover with water in every tank, pitch below the 12 deg target
        let m = Measurements {
            static_heaviness_kg: 2.0,
            tank_volumes_m3: [0.19, 0.6, 0.19],
            ..at_rest(gains::HOVER_ALTITUDE_M)
        };
        let mut c = climbing(PitchInertia::Current, &m);
        let mut out = c.safe_commands();
        for _ in 0..500 {
            out = c.step(&m).unwrap();
            assert_eq!(out.pump_speed_rad_s, 0.0);
            assert_eq!(out.valve_openings[1], 0.0);
            assert!(out.allocated_drain_m3_s.iter().all(|q| *q >= 0.0));
        }
        assert_eq!(out.phase, Phase::Climb);
        // the nose must come up: a positive moment request, met by draining the front more
        assert!(out.pitch_moment_request_n_m > 0.0);
        assert!(out.allocated_drain_m3_s[0] > out.allocated_drain_m3_s[1]);
        assert!(out.valve_openings[0] > 0.0);
        // heavy and below the target: the schedule drains, bounded by Q_max
        assert!(-out.ballast_flow_request_m3_s > 0.0);
        assert!(-out.ballast_flow_request_m3_s <= gains::CLIMB_DRAIN_MAX_M3_S);
    }

    #[test]
    fn inverse_dynamics_uses_the_variant_inertia_and_the_inertia_rate() {
        // Same climb state for both variants, with I_yy 30 % above nominal and falling.
        let m = Measurements {
            inertia_yy_kg_m2: 1.3 * gains::FROZEN_PITCH_INERTIA_KG_M2,
            inertia_yy_rate_kg_m2_s: -50.0,
            pitch_rate_rad_s: 0.004,
            pitch_rad: 0.1,
            cg_x_m: -0.02,
            tank_volumes_m3: [0.19, 0.6, 0.19],
            ..at_rest(gains::HOVER_ALTITUDE_M)
        };
        let mut vpa = climbing(PitchInertia::Current, &m);
        let mut frozen = climbing(PitchInertia::Frozen, &m);
        let (a, b) = (vpa.step(&m).unwrap(), frozen.step(&m).unwrap());
        // identical cascades, so the same alpha_d; M = I alpha + Idot q (+ gyro, 0 here)
        let alpha_vpa = (a.pitch_moment_request_n_m
            - m.inertia_yy_rate_kg_m2_s * m.pitch_rate_rad_s)
            / m.inertia_yy_kg_m2;
        let alpha_frozen = b.pitch_moment_request_n_m / gains::FROZEN_PITCH_INERTIA_KG_M2;
        assert!(alpha_vpa.abs() > 1e-5);
        assert!((alpha_vpa - alpha_frozen).abs() < 1e-15 * alpha_vpa.abs().max(1.0) + 1e-18);
    }

    #[test]
    fn variants_are_identical_at_constant_nominal_inertia() {
        // A scripted mission through all four phases with I_yy = 6.674e5 and no inertia rate.
        let mut vpa = controller(PitchInertia::Current);
        let mut frozen = controller(PitchInertia::Frozen);
        let mut phases = Vec::new();
        for k in 0..20_000 {
            let t = k as f64 * T;
            let altitude = (50.0 - 0.7 * t).max(gains::HOVER_ALTITUDE_M) + 0.01 * (0.1 * t).sin();
            let m = Measurements {
                altitude_m: altitude,
                climb_rate_m_s: if altitude > 3.1 { -0.7 } else { 0.001 * (0.1 * t).cos() },
                pitch_rad: 0.002 * (0.05 * t).sin(),
                pitch_rate_rad_s: 1e-4 * (0.05 * t).cos(),
                roll_rate_rad_s: 1e-3,
                yaw_rate_rad_s: 2e-3,
                inertia_xz_kg_m2: -500.0,
                static_heaviness_kg: 3.0 * (0.02 * t).sin(),
                connection_force_n: (996.581 - 15.0 * (t - 80.0).max(0.0)).max(0.0) * G,
                tank_volumes_m3: [0.1, (t / 200.0).min(0.6), 0.12],
                ..at_rest(altitude)
            };
            let (a, b) = (vpa.step(&m).unwrap(), frozen.step(&m).unwrap());
            assert_eq!(a, b, "t = {t}");
            phases.push(a.phase);
        }
        for phase in [Phase::Descent, Phase::Balance, Phase::Trim, Phase::Climb] {
            assert!(phases.contains(&phase), "{phase:?} not reached");
        }
    }

    #[test]
    fn bad_inputs_give_the_safe_command_and_hold_the_state() {
        let mut c = released(controller(PitchInertia::Current));
        let hover = at_rest(gains::HOVER_ALTITUDE_M);
        let before = c.clone();
        let nan = Measurements { pitch_rad: f64::NAN, ..hover };
        let err = c.step(&nan).unwrap_err();
        assert!(err.contains("'pitch'"), "{err}");
        let overfull = Measurements { tank_volumes_m3: [0.0, 0.61, 0.0], ..hover };
        let err = c.step(&overfull).unwrap_err();
        assert!(err.contains("'volume_middle'"), "{err}");
        let negative = Measurements { tank_volumes_m3: [-1e-6, 0.0, 0.0], ..hover };
        assert!(c.step(&negative).unwrap_err().contains("'volume_front'"));
        let safe = c.safe_commands();
        assert_eq!((safe.pump_speed_rad_s, safe.valve_openings), (0.0, [0.0; 3]));
        assert!(safe.cargo_release);
        assert_eq!(safe.phase, Phase::Balance);
        // the rejected samples changed nothing: the next good sample is as if they never were
        let mut untouched = before;
        assert_eq!(c.step(&hover).unwrap(), untouched.step(&hover).unwrap());
        assert_eq!(c.phases, untouched.phases);
    }
}
