//! Every tuning value of the controller, in one place (SPEC 7: "record the final values in
//! one place"). Paper Table 2 is the starting point; values the paper does not give are ours
//! and say so. Mission targets are paper Table 5. The closed-loop retune with the plant FMUs
//! changes values here only, each change with its reason next to it.

use crate::pid::PidGains;

// ---------------------------------------------------------------- mission (paper Table 5)

/// Hover altitude for the cargo transfer, H_h,des (m).
pub const HOVER_ALTITUDE_M: f64 = 3.0;
/// Descent rate target, V_des (m/s, downwards).
pub const DESCENT_SPEED_M_S: f64 = 0.7;
/// Flight-resumption altitude target, h_des (m).
pub const CLIMB_ALTITUDE_M: f64 = 167.0;
/// Flight-resumption pitch target, theta_des = 12 deg (rad, nose up).
pub const CLIMB_PITCH_RAD: f64 = 12.0 * std::f64::consts::PI / 180.0;

// ------------------------------------------------------------ descent and hover (vertical)


/// Descent-speed PD (Kp, Ki, Kd) = (0.8, 0, 1.0) of Table 2, unchanged: climb-rate error
/// (m/s) to vertical acceleration (m/s^2), derivative on the measured climb rate. Local pole
/// -Kp/(1+Kd) = -0.4 1/s (paper section 3.3). Also holds the hover (phases 2 and 3).
pub const DESCENT_SPEED: PidGains = PidGains { kp: 0.8, ki: 0.0, kd: 1.0 };
/// Retuned from Table 2's 0.4 m/s^2 (then 0.1): |a_z| bound of the descent loop. The descent
/// takes water in only (Algorithm 1: drains shut), so heaviness it takes in beyond the drag
/// of the target speed can only be lost again to the lift the ship gains on the way down,
/// 0.263 kg/m, 0.18 kg/s at 0.7 m/s. 0.4 m/s^2 asks the 2.9 t ship for 118 kg of heaviness
/// and 0.1 m/s^2 for 30 kg: with the drains shut the ship then sank at 1.3 m/s and hit the
/// sea. 0.02 m/s^2 (6 kg, about the 5.7 kg drag of the 0.7 m/s descent) is lost again within
/// half a minute. A hover that must shed water uses the middle drain (phases 2 and 3).
pub const DESCENT_ACCEL_LIMIT_M_S2: f64 = 0.02;
/// Ours: angular frequency of the descent's braking branch (1/s), see
/// `law::hover_climb_rate_target_m_s`. With the drains shut the only braking force is the
/// lift the ship gains on the way down, G = 0.263 kg/m: against the 3.1 t it moves (mass and
/// added mass, `tools linearize`) that is a pendulum of w = sqrt(g G / M) = 0.029 1/s (the
/// 220 s altitude period of SPEC 7), which stops a ship entering it at 0.7 m/s within
/// V / w = 24 m. The branch uses 70 % of w: the ship's drag, which carried its heaviness at
/// 0.7 m/s, fades as it slows, so it brakes less than the bare pendulum; the pump makes up
/// the rest. A target that brakes harder than the lift can (the linear 0.1 1/s approach of
/// the old descent, 7 m before the hover) can only be met by draining.
pub const DESCENT_BRAKING_FREQUENCY_1_S: f64 = 0.25 * 0.0288;
/// Ours: the descent's intake at most (m^3/s). The intake overshoots the request by what
/// comes in before the estimator sees it (the flow meter's 0.25 s, the head observer's first
/// samples); at 2-2.5 L/s that was 1-1.5 kg beyond the heaviness cap, which the drain-less
/// descent cannot undo. The whole descent takes in about 12 kg.
pub const DESCENT_INTAKE_MAX_M3_S: f64 = 1e-3;
/// Ours: the speed at which the drain-less descent may enter the hover (m/s), see
/// `law::descent_heaviness_bounds_kg`: below the descent-end speed band (0.1 m/s), so that BALANCE
/// fires as it arrives and its middle drain takes out what the ship has too much.
pub const DESCENT_HOVER_ENTRY_SPEED_M_S: f64 = 0.07;
/// Ours: derivative low-pass of the descent PD (s). The derivative of the measured climb rate
/// is an acceleration, and every drain-valve move puts a line-inertance force of up to 9 kN
/// on the hull (3 m/s^2 on the ship): unfiltered, Kd = 1 closes a fast loop through the
/// valve and the hover in TRIM wandered by 3.6 m; filtered at 1 s it stays within 1 mm.
pub const DESCENT_DERIVATIVE_FILTER_S: f64 = 1.0;
/// Ours: the climb-rate target approaches the hover altitude as
/// v_d = clip(k (h_hover - h), -V_des, +V_des); with k = 0.1 1/s the descent starts slowing
/// 7 m above the hover and the hover is held by the same law (a 10 s altitude time constant).
pub const HOVER_APPROACH_GAIN_1_S: f64 = 0.1;
/// Ours: horizon T over which the mass balance removes a heaviness error while descending and
/// hovering, Q = (m_sched - m) / (rho_w T) (s). The mass balance puts a first-order lag T in
/// front of the PD: the loop T s^2 + (1 + Kd) s + Kp = 0 has s = -0.2 +- 0.35i at T = 5 s
/// (damping 0.5). It was critically damped at T = 1.25 s (double pole -0.8 1/s), which is
/// too fast for a measured climb rate: the estimate carries about +-5 mm/s at about 1 Hz, Kp
/// and Kd make that +-0.01 m/s^2 of request, and at 1.25 s that was +-2 L/s of flow request.
/// In TRIM the middle drain followed it (up to 20 reversals a minute over seeds 1-8) and the
/// heaviness swung between the PD's bounds (+-6 kg), pump and drain taking turns. At 5 s the
/// noise is a quarter, the middle drain reverses at most 4 times a minute, and with ideal
/// information the mission's numbers move by less than 0.05 m and 0.05 deg.
pub const HOVER_MASS_HORIZON_S: f64 = 5.0;
/// Ours: low-pass time constant of the load-cell rate feedforward in BALANCE (s). The load
/// cell carries the cargo's share of every acceleration of its attachment; the filtered
/// rate halves the hover's altitude excursion during the transfer (0.04 m instead of 0.08 m).
pub const CARGO_RATE_FILTER_S: f64 = 0.5;
/// Ours: side-tank fill split per metre of CG offset (1/m): split to the front
/// = clip(0.5 - k (x_G - x_G*), 0, 1). At the 15 kg/s transfer a full split moves x_G by
/// 5 cm/s, so k = 20 1/m steers the CG with a 0.5 s time constant. (The first law, split from
/// the pitch angle, was bang-bang against the 45 s pendulum: x_G swung +-0.2 m and the pitch
/// +-78 deg.)
pub const FILL_SPLIT_CG_GAIN_1_M: f64 = 20.0;
/// Ours: CG target per pitch rate while the side tanks fill, x_G* = K q (m per rad/s). The
/// CG moment -m g x_G* then damps the pitch pendulum, which the fins hardly do at hover
/// speeds: K = 2 zeta sqrt(z_G I_yy / (m g)) = 3.5 m s for zeta = 0.7. The +-0.8 deg swing
/// the descent's aerodynamic moment leaves dies out during the transfer: TRIM stays within
/// -0.2..+0.03 deg (undamped it swings +-0.9 deg through TRIM, and the TRIM -> CLIMB
/// condition only fires near a turning point of the swing).
pub const FILL_PITCH_DAMPING_M_S_RAD: f64 = 3.5;

/// Ours: deadband of the vertical channel's net flow request in phases 1-3 (m^3/s): a
/// request within +-0.05 L/s (0.06 kg of mass error at the 1.25 s mass horizon) moves no
/// water. The first value, 0.2 L/s, stopped the request crossing zero several times a second
/// in the steady descent, when the climb rate was the GNSS fix's; on the filtered estimates
/// (`estimation::vertical_motion`) the crossings are gone, and 0.2 L/s (0.26 kg) was as much
/// as the last metres' heaviness budget (`law::descent_heaviness_bounds_kg`, 0.3 kg two metres
/// above the hover): ships stalled there, neutral, for the rest of the mission.
pub const VERTICAL_FLOW_DEADBAND_M3_S: f64 = 5e-5;
/// Ours: start/stop of the pump in phases 1-3 (see `pump_switch`). A pump start costs wear
/// and kicks the hull through the suction line's inertance (up to 1.1 kN measured in the
/// old descent, which started the pump 44 times a minute). The pump starts at a request of
/// 0.1 L/s (0.13 kg of mass deficit), stops when the request has fallen to zero (a heavy ship
/// idles it; the drains, not the pump, take water out), and once switched stays so for
/// 10 s: at most 3 starts a minute (`pump_switch::max_starts_per_minute`), the bound the
/// actuator-activity test holds every phase to. (A start at 1 L/s, 1.3 kg, could not
/// deliver the few tenths of a kilogram the drain-less descent may still take in near the
/// hover.)
pub const PUMP_SWITCH: crate::pump_switch::PumpSwitchSettings = crate::pump_switch::PumpSwitchSettings {
    start_flow_m3_s: 1e-4,
    stop_flow_m3_s: 0.0,
    min_on_s: 10.0,
    min_off_s: 10.0,
};
/// Ours: in BALANCE the cargo is released once the pump has run this long (s). The load
/// cell's mass rate is 15 kg/s from the first sample of the release, so the intake must be
/// ready: an earlier build released on entering BALANCE while the pump still sat out its
/// minimum off-time from the descent, and the ship, 70 kg light within 5 s, rose from the
/// 3 m hover to 40 m. The pump speed servo settles to its idle in 5 gamma T_c,p = 1.5 s at
/// the slowest actuators of the sweep (gamma = 3).
pub const PUMP_RUN_UP_S: f64 = 1.5;
/// Ours: low-pass time constant of the middle drain's flow command in the hover (s). The
/// TRIM limit cycle of the middle drain (134 reversals in 60 s) was a fast loop through the
/// hull, not the heaviness observer: each move of the valve changes the drain jet and the
/// line-inertance force on the hull, the measured climb rate answers within a few samples
/// (+-0.5 mm/s at a 0.22 s period, while the heaviness estimate moved smoothly), and the
/// descent PD (Kp, and Kd through its 1 s filter) turned that into a new drain request,
/// 0.2..0.9 L/s and back every 11 samples. Filtered at 2 s the command cuts that loop's gain
/// 57 times at 4.5 Hz; the slow hover loop, T_f T s^3 + T s^2 + (1 + Kd) s + Kp, stays
/// stable (Routh: T (1 + Kd) = 10 > T_f T Kp = 8 at T = 5 s; at any T the filter must stay
/// below (1 + Kd) / Kp = 2.5 s).
pub const MIDDLE_DRAIN_FILTER_S: f64 = 2.0;
/// Ours: deadband of the middle drain's positioner (of the stroke). The filtered request
/// still wiggles by a few thousandths of opening on measurements (the climb-rate estimate's
/// noise through the hover PD), each wiggle a reversal of the valve; typical positioners hold
/// 0.1-1 % of the stroke. 0.5 % is a tenth of the 0.05 openings the hover drains at.
pub const MIDDLE_DRAIN_DEADBAND: f64 = 0.005;
/// Ours: a running pump with nothing to take in idles at this fraction of the speed whose
/// shut-off head just lifts the water to the receiving tank. Near zero flow the delivery is
/// Q = sqrt(surplus / (b + c)), about 6 L/s per metre of surplus head, so idling exactly at
/// the shut-off speed would let a head error of centimetres through; at 0.9 the surplus is
/// -19 % of the head (-0.6 m at the 3 m hover) and the check valve holds.
pub const PUMP_IDLE_SPEED_FRACTION: f64 = 0.9;

// ------------------------------------------------------------------- estimation (SPEC 11)

/// Ours: bandwidth of the vertical observer that corrects the air-data heaviness (1/s), a
/// double pole at -0.05 1/s (20 s): faster than the 220 s altitude pendulum, so the estimate
/// has converged long before the climb trims the ship light (the descent and hover last
/// over 200 s), slow enough that the climb-rate noise moves it little. (The TRIM limit cycle
/// an earlier build blamed on it was the hover loop through the line inertance, cut by
/// [`MIDDLE_DRAIN_FILTER_S`], and the return from 40 m after a release the pump could not
/// follow, [`PUMP_RUN_UP_S`].)
pub const HEAVINESS_OBSERVER_BANDWIDTH_1_S: f64 = 0.05;
/// Ours: the vertical added mass the observer moves with the ship (kg): rho_A V k2 of the
/// plant's design (paper eqs. 6, 23: 0.089 kg/m^3 x 2383 m^3 x 0.87).
pub const VERTICAL_ADDED_MASS_KG: f64 = 0.089 * 2383.0 * 0.87;
/// Ours: low-pass of the pitch-moment observer (s), longer than the 67 s pitch pendulum's
/// half swing, which it must average out; what persists is the slow glide's moment.
pub const PITCH_MOMENT_OBSERVER_S: f64 = 30.0;
/// Ours: the weight of the baro bias's prior, zero (samples): the barometer's 1 m turn-on
/// bias against the GNSS's 2 m per fix is (2/1)^2 = 4 fixes, 40 controller samples at the 5 Hz
/// fixes. The first fix alone put the altitude estimate 5.5 m off.
pub const BARO_BIAS_PRIOR_SAMPLES: f64 = 40.0;
/// Ours: time constant of the baro-minus-GNSS bias estimate (s): the baro's bias walks over
/// minutes, the GNSS noise (1-3 m) averages down by sqrt(100 s x 5 Hz) to about 0.1 m.
pub const BARO_BIAS_FILTER_S: f64 = 100.0;
/// Ours: bandwidth of the altitude and climb-rate filter (1/s), `estimation::vertical_motion`,
/// a triple pole at -0.3 1/s: the climb rate then carries the 0.2 m baro noise as about
/// 5 mm/s (the GNSS fix: 0.08 m/s), the accelerometer's 1 mg bias is learned within about
/// 20 s.
pub const VERTICAL_MOTION_FILTER_BANDWIDTH_1_S: f64 = 0.3;
/// Ours: bandwidth of the load-cell tracker (1/s): force and force rate, a critically
/// damped alpha-beta filter (gains 2 w T and w^2 T), which follows the 15 kg/s release
/// (147 N/s) without lag. The C3-class cell's noise is 6 N per sample (0.6 kg of cargo) and
/// went straight into the mass and heaviness: the largest sample-to-sample noise of the
/// heaviness estimate in the descent (0.5 kg; 0.14 kg without it); tracked at 3 1/s it is
/// about 1.6 N. The release's start and end cost a transient of about rate / w e^-1 = 18 N.
/// (A low-pass with a 5-sigma gate lagged the release in a 3 kg sawtooth.)
pub const LOAD_CELL_TRACKER_BANDWIDTH_1_S: f64 = 3.0;
/// Ours: low-pass of the gyro rates (s). The gyro's angle random walk is 0.05 deg/s
/// (8.7e-4 rad/s) per sample, 40 % of the climb's whole pitch-rate range (0.002 rad/s) and as
/// much as the TRIM -> CLIMB band: through the pitch-rate loop that is a moment request of
/// about 7 N m of noise, above the 3 N m the drains meet exactly, and the allocation threw the
/// drain from side to side (the pitch ended at 3.2 deg). Averaged over 2 s it is a tenth;
/// the lag is 11 deg of phase at the 67 s pitch pendulum.
pub const GYRO_FILTER_S: f64 = 2.0;
/// Ours: low-pass of the outside-air and lifting-gas temperature readings (s). The envelope
/// displaces about 3 t of air, so each reading's white noise (0.05 K and 0.1 K per 1 Hz
/// sample) is about 0.5 and 0.9 kg of air-data heaviness (10 kg/K of buoyancy; 9.2 kg/K of
/// ballonet air, which the helium's expansion pushes out), which the observer passes on and
/// the 1.25 s mass horizon turned into intake requests of +-0.8 L/s. Both temperatures move
/// together (the gas follows the ambient), and their effects nearly cancel (0.8 kg/K), so
/// the filter's lag costs little: at the descent's 0.7 m/s through the 6.5 K/km lapse rate
/// 0.14 K of both, 0.1 kg. Averaged over 30 s the noise is about 0.15 kg, the size of the
/// last metres' heaviness budget (`law::descent_heaviness_bounds_kg`).
pub const AIR_TEMPERATURE_FILTER_S: f64 = 30.0;
/// Ours: an intake-flow reading at or below this is no flow (m^3/s): 1.5 % of the 20 L/s
/// rated flow, as a magnetic flow meter's low-flow cut-off does it, about 8 sigma of the
/// meter's zero offset and noise (fmu-sensors: 0.03 and 0.02 L/s). At 0.1 L/s (3 sigma) the
/// idling pump's zero reading crossed it now and then, the head observer read the idle as a
/// delivering pump 19 % below its shut-off head, lowered the idle speed with its correction
/// and ran away to its bound (the idle command went to zero: pump starts 40 ms apart).
pub const INTAKE_FLOW_CUTOFF_M3_S: f64 = 3e-4;
/// Ours: time constant of the intake-head correction (s), `estimation::intake_head`: longer
/// than the line's own response to a speed change (the inertance head L/(g A) dQ/dt is about
/// 0.2 m while the flow changes by 1 L/s per second) and the flow meter's 0.2 s damping, short
/// against the descent's minutes.
pub const INTAKE_HEAD_FILTER_S: f64 = 0.5;
/// Ours: the pump's first start begins this far below the modelled intake head (m), 3 sigma
/// of the altitude estimate's start (the baro's 1 m turn-on bias): it starts below the
/// shut-off head, and while nothing flows each sample raises the correction to the shut-off
/// head of the measured speed (about 1.2 m/s), so the delivery rises from zero instead of
/// starting with a burst (6 L/s per metre of head near shut-off).
pub const INTAKE_HEAD_START_MARGIN_M: f64 = 3.0;
/// Ours: until the requested intake flows, the pump is commanded for at least this (m^3/s).
/// Each sample the head observer raises its correction to the shut-off head of the measured
/// speed, and the command sits the request's surplus head above that: for the descent's
/// 0.3 L/s, 2 mm, and the correction crept up 0.5 m in 40 s while the request waited, then
/// came in as a burst. 2 L/s is 0.1 m of surplus: the 0.5 m of a restart in about a second.
pub const INTAKE_PROBE_FLOW_M3_S: f64 = 2e-3;
/// Ours: a tachometer reading at or below this is a stopped pump (rad/s): 10 sigma of its
/// 0.1 rad/s noise, far below any delivering speed (about 30 rad/s lifts the water at the
/// 3 m hover). At the check valve's 0.15 rad/s the stopped pump's noisy zero flickered
/// across it, and each flicker took the head correction another restart margin down.
pub const PUMP_STOPPED_SPEED_RAD_S: f64 = 1.0;
/// Ours: the flow meter's lag behind the pump (s): its 0.2 s damping and half its 0.1 s
/// update (fmu-sensors).
pub const INTAKE_FLOW_METER_LAG_S: f64 = 0.25;
/// Ours: the head observer learns from a flowing pump only while its measured speed is within
/// this of the speed through the meter's lag (rad/s, about 1 m of shut-off head): a flow read
/// while the speed changes belongs to an earlier speed. Against a stopping pump whose last
/// litres the meter still showed (0.36 L/s at a third of the speed), the evidence put the
/// head 15 m below the model; the correction ran to its bound, the idle command went to
/// zero, and the pump started in pairs 40 ms apart.
pub const STEADY_PUMP_SPEED_BAND_RAD_S: f64 = 1.0;
/// Ours: a restart begins this far below the correction learned while the pump last
/// delivered (m): the altitude estimate moves by about 0.1 m per minute once its bias has
/// converged; 0.5 m is half a second of the rise above, 3 m of head cost 2.4 s in which the
/// descent loop's request grew to 3.7 L/s and came in as a 3.5 kg burst.
pub const INTAKE_HEAD_RESTART_MARGIN_M: f64 = 0.5;
/// Ours: bound of the intake-head correction (m): several times the altitude estimate's
/// worst start (one GNSS fix, 2 m sigma, plus the baro's 1 m turn-on bias).
pub const INTAKE_HEAD_CORRECTION_LIMIT_M: f64 = 20.0;
/// Ours: time constant with which the flow-propagated tank volumes follow the measured
/// levels (s): the flow model carries the fast changes, the level sensors (1-3 mm, a few
/// tenths of a kg per tank, quantised) the long-term truth.
pub const TANK_LEVEL_FILTER_S: f64 = 10.0;

// ------------------------------------------------------------ flight resumption (phase 4)

/// Retuned from Table 2's (0.5, 0.05, 0): altitude PID, altitude error (m) to climb-rate
/// target (m/s). A drain-only ship cannot brake: it can only stop draining and let the lift
/// it loses (0.263 kg/m) slow it. With Kp = 0.5 the target stays at its limit until 2 m below
/// 167 m and the ship overshot to 175.7 m; Kp = 0.01 1/s makes the last 50 m an exponential
/// creep (100 s time constant) that arrives from below (max 167.03 m) and keeps a trickle of
/// drainage, the pitch trim's only actuator, going until about 1000 s (with Table 2's gains
/// the pitch RMS is 0.11 deg instead of 0.045). No integral: the creep and the lift cap of
/// [`LIFT_GRADIENT_KG_M`] make the ship neutral at 167 m without one.
pub const CLIMB_ALTITUDE: PidGains = PidGains { kp: 0.01, ki: 0.0, kd: 0.0 };
/// Ours: limit on the climb-rate target (m/s). The passive reference of SPEC 7 climbs the
/// 164 m in about 3 min, about 1 m/s on average; the acceleration bound below keeps the
/// actual climb at 0.52 m/s.
pub const CLIMB_SPEED_LIMIT_M_S: f64 = 0.5;
/// Retuned from Table 2's (10, 0.2, 0.3) (WIP, see the branch's last commit): climb-rate
/// error (m/s) to the reference acceleration a_ref (m/s^2) of the mass schedule. The schedule
/// reaches a_ref through the drainage horizon T_d = 20 s, a first-order lag: with Kp = 10 the
/// loop saturated a_ref at +-0.02 on errors of 2 mm/s and drained in pulses (a relay, 6-7
/// reversals a minute per side valve). Kp = 0.033 1/s puts the crossover at 60 deg phase
/// margin against that lag (w_c T_d = 0.58), integral time 100 s.
pub const CLIMB_VERTICAL_SPEED: PidGains = PidGains { kp: 0.033, ki: 3.3e-4, kd: 0.0 };
/// Ours: |a_ref| bound of the mass schedule m_sched = m_neutral - m a_ref / g (m/s^2).
/// Drainage cannot be undone in the climb, so the bound is small: 0.02 m/s^2 is about 6 kg
/// below neutral for a 2.9 t ship (a 0.52 m/s climb), against the 43 kg the whole climb
/// needs (SPEC 7).
pub const CLIMB_ACCEL_LIMIT_M_S2: f64 = 0.02;
/// Ours: lift the ship loses per metre of climb at fixed ballast (kg/m), SPEC 5: -0.263 kg/m
/// at 167 m, -0.266 at 3 m. Caps the lightness the schedule may drain for at
/// G (h_target - h): the ship is never lighter than neutral at 167 m, so it cannot end above
/// it. With the creep gain above the cap does not bind in the nominal mission; it is what
/// keeps a faster approach safe: with Table 2's altitude gains and no cap (the paper's
/// m_neutral at the present altitude) the ship drained 3.2 kg too much and ended at 180 m.
pub const LIFT_GRADIENT_KG_M: f64 = 0.263;
/// Ours: derivative low-pass of the climb's vertical-speed and pitch-rate loops (s), for the
/// same line-inertance reason as [`DESCENT_DERIVATIVE_FILTER_S`]; unfiltered, the pitch-rate
/// derivative made the drains chatter and the pitch ended 8.6 deg off.
pub const CLIMB_DERIVATIVE_FILTER_S: f64 = 1.0;
/// Ours: drainage horizon T_d of Q_sum = clip((m - m_sched) / (rho_w T_d), 0, Q_max) (s).
pub const CLIMB_DRAIN_HORIZON_S: f64 = 20.0;
/// Ours: Q_max of the drain schedule (m^3/s), a quarter of the two side valves' combined
/// capacity at the 0.38 m post-transfer head (2 x 0.62 x 0.012 x sqrt(2 g 0.38) = 0.041).
/// It never binds in the nominal mission (the schedule asks for at most 0.3 L/s).
pub const CLIMB_DRAIN_MAX_M3_S: f64 = 0.01;
/// Retuned from Table 2's (1.0, 0.25, 0): pitch-angle PID, error of the rest attitude (rad,
/// see `law::rest_pitch_rad`) to pitch-rate target (rad/s). The drains move the rest
/// attitude at most ~0.1 deg/s (the climb drains ~0.1 kg/s in all), so the loop must be
/// slow: Kp = 0.1 1/s (10 s), integral time Kp/Ki = 33 s. With Table 2's gains and Table 2's
/// pitch-rate gains the ideal cascade has the roots +0.063 +- 0.246i (unstable): in the first
/// closed loop the pitch limit-cycled +-1.5 deg at 28 s and ended 3.5 deg high. With the
/// pitch-rate gains below, Table 2's (1.0, 0.25) passes but with 3x the RMS (0.13..0.15 deg).
pub const CLIMB_PITCH: PidGains = PidGains { kp: 0.1, ki: 0.003, kd: 0.0 };
/// Retuned from our first 0.5 deg/s: limit on the pitch-rate target, 0.002 rad/s
/// (0.11 deg/s), about the fastest the drains can move the rest attitude. 0.0005 rad/s is
/// too slow to reach 12 deg before the drainage ends (3.9 deg short); 0.5 deg/s passes with
/// RMS 0.062 deg instead of 0.045 and a saturated allocation more often (residual P95 0.019).
pub const CLIMB_PITCH_RATE_LIMIT_RAD_S: f64 = 0.002;
/// Nominal post-transfer pitch inertia (kg m^2): the frozen variant's I_yy.
pub const FROZEN_PITCH_INERTIA_KG_M2: f64 = 6.674e5;
/// Retuned: pitch-rate PID, pitch-rate error (rad/s) to angular acceleration alpha_d
/// (rad/s^2), derivative on the measured rate. Table 2's (1.58645 x 10^5, 0, 2.98 x 10^6),
/// read as moment gains divided by the nominal inertia (Kp = 0.2377 1/s, Kd = 4.465), is
/// scaled down by 47.5 with Table 2's ratio Kd/Kp = 18.8 s kept. Why: the drains act on
/// pitch through the CG they move, the jets' own reaction C L Q is only ~3 N m at the climb's
/// flows, so the allocation meets M_y,req = I_yy alpha_d exactly only below ~3 N m and
/// otherwise pushes the whole drain to one side. Table 2's reading passes (RMS 0.057 deg)
/// but keeps the allocation saturated, the drains switching side to side (residual P95
/// 0.085); with Kp = 0.005 the request stays achievable (P95 0.0015, RMS 0.045 deg). The
/// rest attitude then moves at about twice the rate error, and the Kd term is what damps
/// the pendulum (rest attitude ~ -q); without it the RMS is 0.33 deg.
pub const CLIMB_PITCH_RATE: PidGains =
    PidGains { kp: 0.005, ki: 0.0, kd: 0.005 * 2.98e6 / 1.58645e5 };
/// |q_dot_c| <= 0.002 rad/s^2 on the pitch-rate loop output (Table 2, unchanged; it does not
/// bind with the gains above).
pub const PITCH_ACCEL_LIMIT_RAD_S2: f64 = 0.002;
/// Ours: climb rate from which the rest attitude leaves the aerodynamic moment out (m/s);
/// below it the moment is faded in linearly. The climb's own aerodynamic moment (-250 N m,
/// 2.5 deg of deflection at 0.5 m/s) vanishes when the ship stops, while the moment of the
/// forward glide the climb leaves (+30..50 N m at 0.3..0.6 m/s, slowly decaying) stays:
/// without it the pitch ended 0.3 deg high (RMS 0.30 instead of 0.045 deg).
pub const REST_PITCH_AERO_FADE_M_S: f64 = 0.1;

// ------------------------------------------------------------------- allocation (SPEC 7)
// (the lever arms are the tank positions of the sbs parameters, x = +-10 m by default)

/// Ours: weight of the total-flow row of W, 1/(0.1 L/s) (s/m^3). The flow row dominates:
/// drainage cannot be undone, so the total follows the mass schedule and the pitch request
/// decides how it is shared between front and rear (the differential drain moves the CG,
/// the pitch effect that lasts).
pub const ALLOCATION_FLOW_WEIGHT: f64 = 1e4;
/// Ours: weight of the pitch-moment row of W, 1/(1 kN m) (1/(N m)).
pub const ALLOCATION_MOMENT_WEIGHT: f64 = 1e-3;
/// Retuned from our first 1e6: lambda, the command-change penalty ((s/m^3)^2). It must stay
/// below the moment row's weight on the front/rear difference, (W_M C L)^2 ~ 800 at the
/// post-transfer head, or the split lags the request: with 1e6 (a ~13 s lag) the pitch RMS
/// is 0.063 deg instead of 0.045 and the settling 134 s later. 300 smooths the split over
/// about two samples.
pub const ALLOCATION_SMOOTHING: f64 = 300.0;
/// Ours: low-pass of the side drains' allocated flows in the climb (s). On measurements the
/// allocation's inputs carry the estimates' noise (the rest attitude from the CG of noisy
/// levels, the pitch rate's derivative), and the front and rear valves, modulating at
/// openings of about 0.01, reversed 270-280 times a minute; filtered at 6 s, at most 4 in
/// any minute (bound 6), against the 67 s pitch pendulum a lag of 30 deg at its frequency,
/// which the pitch-rate loop's derivative covers (ideal information: climb+300 RMS 0.86 deg
/// before, see the README for this build's).
pub const CLIMB_DRAIN_FILTER_S: f64 = 6.0;
/// Ours: drain command rate limit (m^3/s per s): a full side tank's 0.0255 m^3/s valve
/// capacity in 2.5 s.
pub const DRAIN_RATE_LIMIT_M3_S2: f64 = 0.01;

// ------------------------------------------------------------- phase machine (documented
// in docs/controller-interface.md; all ours, the paper gives no thresholds)

/// DESCENT -> BALANCE: |h - h_hover| within (m) ...
pub const DESCENT_END_ALTITUDE_BAND_M: f64 = 1.0;
/// ... and |climb rate| within (m/s). Wider than the settled hover's bands below: the
/// drain-less descent can only gain lift on the way down, so it swings about its neutral
/// height on the 220 s lift pendulum, and on measurements a few tenths of a kilogram of
/// heaviness error left ships crossing the 0.5 m, 0.05 m/s band at 0.06-0.14 m/s for minutes
/// (the climb then started late and missed the pitch RMS). BALANCE's middle drain can stop a
/// ship arriving at 0.1 m/s: 0.1 m/s of 3.1 t is 32 kg m/s, a few kilograms over seconds.
pub const DESCENT_END_SPEED_BAND_M_S: f64 = 0.1;
/// The hover conditions of TRIM -> CLIMB: |h - h_hover| within (m).
pub const HOVER_ALTITUDE_BAND_M: f64 = 0.5;
/// ... and |climb rate| within (m/s).
pub const HOVER_SPEED_BAND_M_S: f64 = 0.05;
/// BALANCE -> TRIM: the load cell carries less than 1 kg of cargo (N).
pub const CARGO_RELEASED_FORCE_N: f64 = 1.0 * crate::physics::G;
/// TRIM -> CLIMB: at least this long in TRIM (s), so the last intake settles.
pub const TRIM_MIN_S: f64 = 30.0;
/// TRIM -> CLIMB: |theta| within 1 deg (rad) ...
pub const TRIM_PITCH_BAND_RAD: f64 = 1.0 * std::f64::consts::PI / 180.0;
/// ... and |q| within 0.05 deg/s (rad/s).
pub const TRIM_PITCH_RATE_BAND_RAD_S: f64 = 0.05 * std::f64::consts::PI / 180.0;
/// TRIM -> CLIMB regardless of the settling conditions after this long in TRIM (s), so
/// that a mission cannot stall in the hover.
pub const TRIM_MAX_S: f64 = 120.0;
