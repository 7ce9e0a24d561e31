//! Mission metrics and the acceptance test of paper Table 5 (SPEC sections 10 and 12),
//! defined once here for every command that judges a run.
//!
//! Definitions, on the 10 Hz record of a mission:
//! - climb initiation: the first sample in phase 4 (CLIMB);
//! - final-altitude error: |h(t_end) - 167 m| (the paper's definition);
//! - steady-climb window: from climb initiation + [`STEADY_CLIMB_DELAY_S`] to the end of the
//!   mission. It is anchored on the climb start, not on the end, so it cannot settle on a
//!   hover the ship happens to have reached by then; empty (RMS NaN, the run fails) when
//!   the mission ends less than that after the climb start;
//! - pitch RMS error over a window: sqrt(mean (theta - 12 deg)^2) over its samples. Three
//!   windows are reported: the steady-climb one (the Table 5 criterion), the last
//!   [`LAST_WINDOW_S`] of the mission and the whole of phase 4;
//! - sustained settling time, counted from climb initiation (the paper's "418.6 s after
//!   climb initiation"): the first phase-4 sample after which |theta - 12 deg| <= 0.5 deg
//!   holds at every later sample, minus the climb-initiation time; none if the last sample
//!   is out;
//! - capacity-saturation fraction: the fraction of all samples flagged saturated (the
//!   ballast system could not store pump water where it was routed, or a drain needed more
//!   than its fully open valve);
//! - allocation residual P95 and max: over the phase-4 samples (the allocation runs only
//!   there), P95 by linear interpolation between order statistics (as numpy's default);
//! - the run passes when phase 4 is reached, the altitude error is <= 5 m, the steady-climb
//!   pitch RMS <= 1 deg, the saturation fraction <= 10 %, every state is finite,
//!   max |theta| <= 45 deg and max |h| <= 1000 m;
//! - equilibrium (SPEC 12, not a Table 5 criterion): the same system flown to
//!   [`EQUILIBRIUM_STOP_TIME_S`] stays within 5 m of 167 m and 1 deg of 12 deg at every
//!   sample from [`EQUILIBRIUM_FROM_S`] on. The 1201 s end state can be held up by a
//!   decaying forward glide; 600 s more of flight shows whether it is a trim.

use serde::Serialize;

pub const TARGET_ALTITUDE_M: f64 = 167.0;
pub const TARGET_PITCH_DEG: f64 = 12.0;
/// The steady-climb window opens this long after climb initiation. Why 300 s: climb
/// initiation steps the pitch command from the hover attitude to 12 deg, and the hull's
/// pitch pendulum swings with a period of about 67 s; after 300 s (4.5 periods) even a
/// lightly damped mode (damping ratio 0.1) has decayed to exp(-0.1 * 2 pi / 67 s * 300 s)
/// = 6 % of its start, so the window measures the regulated climb, not the step response.
/// It is the SPEC 12 default, fixed before any run was judged with it.
pub const STEADY_CLIMB_DELAY_S: f64 = 300.0;
/// Length of the end-anchored window reported beside the steady-climb one (the previous
/// Table 5 window, kept for comparison).
pub const LAST_WINDOW_S: f64 = 300.0;
pub const SETTLING_BAND_DEG: f64 = 0.5;
pub const CLIMB_PHASE: i32 = 4;

/// Table 5 limits.
pub const MAX_ALTITUDE_ERROR_M: f64 = 5.0;
pub const MAX_PITCH_RMS_DEG: f64 = 1.0;
pub const MAX_SATURATION_FRACTION: f64 = 0.10;
pub const MAX_ABS_PITCH_DEG: f64 = 45.0;
pub const MAX_ABS_ALTITUDE_M: f64 = 1000.0;

/// The equilibrium check (SPEC 12): flown to this time...
pub const EQUILIBRIUM_STOP_TIME_S: f64 = 2400.0;
/// ...every sample from this time on stays within the bands.
pub const EQUILIBRIUM_FROM_S: f64 = 1800.0;
pub const EQUILIBRIUM_ALTITUDE_BAND_M: f64 = 5.0;
pub const EQUILIBRIUM_PITCH_BAND_DEG: f64 = 1.0;
/// Sample times are sums of steps; a boundary sample may sit this far to either side.
const TIME_EPS_S: f64 = 1e-9;

/// The signals a mission is judged on, sampled together.
#[derive(Clone, Debug, Default)]
pub struct Trace {
    pub time_s: Vec<f64>,
    pub altitude_m: Vec<f64>,
    pub pitch_rad: Vec<f64>,
    pub mission_phase: Vec<i32>,
    pub saturated: Vec<bool>,
    pub allocation_residual: Vec<f64>,
    pub ballast_mass_kg: Vec<f64>,
    /// Every recorded state was finite (the master stops on a non-finite state, so a run
    /// that ended early is not finite either).
    pub states_finite: bool,
}

impl Trace {
    pub fn push(&mut self, s: Sample) {
        self.time_s.push(s.time_s);
        self.altitude_m.push(s.altitude_m);
        self.pitch_rad.push(s.pitch_rad);
        self.mission_phase.push(s.mission_phase);
        self.saturated.push(s.saturated);
        self.allocation_residual.push(s.allocation_residual);
        self.ballast_mass_kg.push(s.ballast_mass_kg);
    }

    pub fn len(&self) -> usize {
        self.time_s.len()
    }

    /// The time of the first phase-4 sample (climb initiation).
    pub fn climb_start_s(&self) -> Option<f64> {
        self.mission_phase.iter().position(|&p| p == CLIMB_PHASE).map(|k| self.time_s[k])
    }

    /// max |signal - target| over the samples from `from_s` on, and its time; NaN if none,
    /// infinite at the first non-finite sample.
    fn max_deviation(&self, signal: &[f64], target: f64, from_s: f64) -> (f64, f64) {
        let mut worst = (f64::NAN, f64::NAN);
        for (&t, &x) in self.time_s.iter().zip(signal).filter(|(t, _)| **t >= from_s - TIME_EPS_S) {
            let d = (x - target).abs();
            if !d.is_finite() {
                return (f64::INFINITY, t);
            }
            if worst.0.is_nan() || d > worst.0 {
                worst = (d, t);
            }
        }
        worst
    }
}

/// One sample of a [`Trace`].
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    pub time_s: f64,
    pub altitude_m: f64,
    pub pitch_rad: f64,
    pub mission_phase: i32,
    pub saturated: bool,
    pub allocation_residual: f64,
    pub ballast_mass_kg: f64,
}

/// The Table 6 columns and the Table 5 verdict of one run.
#[derive(Clone, Debug, Serialize)]
pub struct Acceptance {
    pub phase4_reached: bool,
    /// Climb initiation: the first phase-4 sample time.
    pub climb_start_s: Option<f64>,
    pub final_altitude_m: f64,
    pub altitude_error_m: f64,
    /// Steady-climb pitch RMS error: from climb initiation + 300 s to the end (Table 5).
    pub pitch_rms_deg: f64,
    /// Pitch RMS error over the last 300 s of the mission.
    pub pitch_rms_last_300s_deg: f64,
    /// Pitch RMS error over every phase-4 sample.
    pub pitch_rms_phase4_deg: f64,
    pub saturation_fraction: f64,
    pub states_finite: bool,
    pub max_abs_pitch_deg: f64,
    pub max_abs_altitude_m: f64,
    pub residual_p95: f64,
    pub residual_max: f64,
    pub residual_max_time_s: f64,
    /// Sustained settling time counted from climb initiation.
    pub settling_after_climb_s: Option<f64>,
    pub final_ballast_kg: f64,
    pub failures: Vec<String>,
    pub pass: bool,
}

/// Percentile `p` (0..=100) by linear interpolation between order statistics; NaN if empty.
pub fn percentile(values: &[f64], p: f64) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let rank = p / 100.0 * (sorted.len() - 1) as f64;
    let (lo, hi) = (rank.floor() as usize, rank.ceil() as usize);
    sorted[lo] + (sorted[hi] - sorted[lo]) * (rank - lo as f64)
}

/// RMS of theta - 12 deg over the samples `k` for which `inside(k)`, in degrees; NaN if none.
fn pitch_rms_over(pitch_rad: &[f64], inside: impl Fn(usize) -> bool) -> f64 {
    let (sum, count) = (0..pitch_rad.len())
        .filter(|&k| inside(k))
        .map(|k| (pitch_rad[k].to_degrees() - TARGET_PITCH_DEG).powi(2))
        .fold((0.0, 0usize), |(s, n), e2| (s + e2, n + 1));
    if count == 0 { f64::NAN } else { (sum / count as f64).sqrt() }
}

/// The pitch RMS error over the three windows, in degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PitchRms {
    /// From climb initiation + [`STEADY_CLIMB_DELAY_S`] to the end.
    pub steady_climb_deg: f64,
    /// The last [`LAST_WINDOW_S`] of the record.
    pub last_window_deg: f64,
    /// Every phase-4 sample.
    pub phase4_deg: f64,
}

pub fn pitch_rms(trace: &Trace) -> PitchRms {
    let (t, theta) = (&trace.time_s, &trace.pitch_rad);
    let steady_from = trace.climb_start_s().map_or(f64::NAN, |c| c + STEADY_CLIMB_DELAY_S);
    let last_from = t.last().map_or(f64::NAN, |end| end - LAST_WINDOW_S);
    PitchRms {
        // NaN bounds compare false: no window without a climb or a record
        steady_climb_deg: pitch_rms_over(theta, |k| t[k] >= steady_from - TIME_EPS_S),
        last_window_deg: pitch_rms_over(theta, |k| t[k] >= last_from - TIME_EPS_S),
        phase4_deg: pitch_rms_over(theta, |k| trace.mission_phase[k] == CLIMB_PHASE),
    }
}

/// Sustained settling counted from climb initiation: the first phase-4 sample after which
/// the pitch stays within the settling band, minus the climb-initiation time.
pub fn sustained_settling_after_climb_s(trace: &Trace) -> Option<f64> {
    let inside = |k: usize| (trace.pitch_rad[k].to_degrees() - TARGET_PITCH_DEG).abs() <= SETTLING_BAND_DEG;
    let mut first_inside = None;
    for k in (0..trace.len()).rev() {
        if trace.mission_phase[k] != CLIMB_PHASE || !inside(k) {
            break;
        }
        first_inside = Some(trace.time_s[k]);
    }
    first_inside.zip(trace.climb_start_s()).map(|(settled, climb)| settled - climb)
}

/// Pushes `what` onto `failures` unless `ok`.
fn require(failures: &mut Vec<String>, ok: bool, what: impl FnOnce() -> String) {
    if !ok {
        failures.push(what());
    }
}

pub fn evaluate(trace: &Trace) -> Acceptance {
    let n = trace.len();
    let last = n.checked_sub(1);
    let final_altitude_m = last.map_or(f64::NAN, |k| trace.altitude_m[k]);
    let altitude_error_m = (final_altitude_m - TARGET_ALTITUDE_M).abs();
    let rms = pitch_rms(trace);
    let pitch_rms_deg = rms.steady_climb_deg;
    let saturation_fraction = trace.saturated.iter().filter(|s| **s).count() as f64 / n.max(1) as f64;
    let max_abs = |v: &[f64]| v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let max_abs_pitch_deg = max_abs(&trace.pitch_rad).to_degrees();
    let max_abs_altitude_m = max_abs(&trace.altitude_m);
    let climb: Vec<usize> = (0..n).filter(|&k| trace.mission_phase[k] == CLIMB_PHASE).collect();
    let residuals: Vec<f64> = climb.iter().map(|&k| trace.allocation_residual[k]).collect();
    let (residual_max, residual_max_time_s) = climb.iter().fold((f64::NAN, f64::NAN), |(m, t), &k| {
        let r = trace.allocation_residual[k];
        if m.is_nan() || r > m { (r, trace.time_s[k]) } else { (m, t) }
    });
    let states_finite = trace.states_finite
        && trace.altitude_m.iter().chain(&trace.pitch_rad).all(|x| x.is_finite());

    let mut failures = Vec::new();
    let phase4_reached = !climb.is_empty();
    let end_s = trace.time_s.last().copied().unwrap_or(f64::NAN);
    // no steady-climb window to judge: no climb, or it started too late
    let no_window = trace.climb_start_s().is_none_or(|c| c + STEADY_CLIMB_DELAY_S > end_s + TIME_EPS_S);
    let f = &mut failures;
    require(f, phase4_reached, || "phase 4 not reached".into());
    require(f, altitude_error_m <= MAX_ALTITUDE_ERROR_M, || format!("final altitude error {altitude_error_m:.3} m > {MAX_ALTITUDE_ERROR_M} m"));
    require(f, !no_window || !phase4_reached, || {
        format!("no steady-climb window: the mission ends less than {STEADY_CLIMB_DELAY_S} s after climb initiation")
    });
    require(f, pitch_rms_deg <= MAX_PITCH_RMS_DEG || no_window, || {
        format!("steady-climb pitch RMS {pitch_rms_deg:.3} deg > {MAX_PITCH_RMS_DEG} deg")
    });
    require(f, saturation_fraction <= MAX_SATURATION_FRACTION, || {
        format!("capacity-saturation fraction {saturation_fraction:.3} > {MAX_SATURATION_FRACTION}")
    });
    require(f, states_finite, || "a state is not finite (or the run stopped early)".into());
    require(f, max_abs_pitch_deg <= MAX_ABS_PITCH_DEG, || format!("max |pitch| {max_abs_pitch_deg:.1} deg > {MAX_ABS_PITCH_DEG} deg"));
    require(f, max_abs_altitude_m <= MAX_ABS_ALTITUDE_M, || format!("max |altitude| {max_abs_altitude_m:.1} m > {MAX_ABS_ALTITUDE_M} m"));
    let pass = failures.is_empty();
    Acceptance {
        phase4_reached,
        climb_start_s: trace.climb_start_s(),
        final_altitude_m,
        altitude_error_m,
        pitch_rms_deg,
        pitch_rms_last_300s_deg: rms.last_window_deg,
        pitch_rms_phase4_deg: rms.phase4_deg,
        saturation_fraction,
        states_finite,
        max_abs_pitch_deg,
        max_abs_altitude_m,
        residual_p95: percentile(&residuals, 95.0),
        residual_max,
        residual_max_time_s,
        settling_after_climb_s: sustained_settling_after_climb_s(trace),
        final_ballast_kg: last.map_or(f64::NAN, |k| trace.ballast_mass_kg[k]),
        failures,
        pass,
    }
}

/// The equilibrium check of one run flown to [`EQUILIBRIUM_STOP_TIME_S`].
#[derive(Clone, Debug, Serialize)]
pub struct Equilibrium {
    pub end_time_s: f64,
    /// max |h - 167 m| from [`EQUILIBRIUM_FROM_S`] on, and when.
    pub max_altitude_deviation_m: f64,
    pub max_altitude_deviation_time_s: f64,
    /// max |theta - 12 deg| from [`EQUILIBRIUM_FROM_S`] on, and when.
    pub max_pitch_deviation_deg: f64,
    pub max_pitch_deviation_time_s: f64,
    pub final_altitude_m: f64,
    pub final_pitch_deg: f64,
    pub failures: Vec<String>,
    pub pass: bool,
}

pub fn equilibrium(trace: &Trace) -> Equilibrium {
    let end_time_s = trace.time_s.last().copied().unwrap_or(f64::NAN);
    let (dh, dh_at) = trace.max_deviation(&trace.altitude_m, TARGET_ALTITUDE_M, EQUILIBRIUM_FROM_S);
    let pitch_deg: Vec<f64> = trace.pitch_rad.iter().map(|p| p.to_degrees()).collect();
    let (dtheta, dtheta_at) = trace.max_deviation(&pitch_deg, TARGET_PITCH_DEG, EQUILIBRIUM_FROM_S);
    let mut failures = Vec::new();
    let f = &mut failures;
    require(f, end_time_s >= EQUILIBRIUM_STOP_TIME_S - TIME_EPS_S && trace.states_finite, || {
        format!("the run ended at {end_time_s:.1} s, before {EQUILIBRIUM_STOP_TIME_S} s, or with a non-finite state")
    });
    require(f, dh <= EQUILIBRIUM_ALTITUDE_BAND_M, || {
        format!("|h - {TARGET_ALTITUDE_M} m| reaches {dh:.2} m at {dh_at:.1} s (band {EQUILIBRIUM_ALTITUDE_BAND_M} m from {EQUILIBRIUM_FROM_S} s)")
    });
    require(f, dtheta <= EQUILIBRIUM_PITCH_BAND_DEG, || {
        format!("|theta - {TARGET_PITCH_DEG} deg| reaches {dtheta:.2} deg at {dtheta_at:.1} s (band {EQUILIBRIUM_PITCH_BAND_DEG} deg from {EQUILIBRIUM_FROM_S} s)")
    });
    let pass = failures.is_empty();
    Equilibrium {
        end_time_s,
        max_altitude_deviation_m: dh,
        max_altitude_deviation_time_s: dh_at,
        max_pitch_deviation_deg: dtheta,
        max_pitch_deviation_time_s: dtheta_at,
        final_altitude_m: trace.altitude_m.last().copied().unwrap_or(f64::NAN),
        final_pitch_deg: pitch_deg.last().copied().unwrap_or(f64::NAN),
        failures,
        pass,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DT: f64 = 0.1;

    /// 0..=`end` s at 10 Hz: phase 4 from `climb` s, pitch `theta_deg(t)`, altitude `h(t)`.
    fn flown(end: f64, climb: f64, theta_deg: impl Fn(f64) -> f64, h: impl Fn(f64) -> f64) -> Trace {
        let mut trace = Trace { states_finite: true, ..Trace::default() };
        for k in 0..=(end / DT).round() as usize {
            let t = k as f64 * DT;
            trace.push(Sample {
                time_s: t,
                altitude_m: h(t),
                pitch_rad: theta_deg(t).to_radians(),
                mission_phase: if t >= climb - 1e-6 { 4 } else { 1 },
                saturated: false,
                allocation_residual: if t >= climb - 1e-6 { (t - climb) / (end - climb) } else { 99.0 },
                ballast_mass_kg: 966.0,
            });
        }
        trace
    }

    /// The 1201 s mission with the climb from 150 s.
    fn trace(theta_deg: impl Fn(f64) -> f64, h: impl Fn(f64) -> f64) -> Trace {
        flown(1201.0, 150.0, theta_deg, h)
    }

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn the_steady_climb_window_opens_300_s_after_climb_initiation_and_runs_to_the_end() {
        // climb from 150 s: the window is [450 s, 1201 s], 7511 samples. A 1 deg error at the
        // one sample t = 450.0 s counts; one at 449.9 s does not.
        let rms = |err_at: f64| pitch_rms(&trace(|t| if close(t, err_at, 1e-6) { 13.0 } else { 12.0 }, |_| 167.0)).steady_climb_deg;
        assert!(close(rms(450.0), (1.0f64 / 7511.0).sqrt(), 1e-9), "{}", rms(450.0));
        assert!(rms(449.9) < 1e-9, "{}", rms(449.9));
        assert!(close(rms(1201.0), (1.0f64 / 7511.0).sqrt(), 1e-9), "the last sample is in the window");
        // the window follows the climb start, not the end: climb from 400 s opens it at 700 s
        let late = flown(1201.0, 400.0, |t| if t < 700.0 - 1e-6 { 40.0 } else { 12.5 }, |_| 167.0);
        assert!(close(evaluate(&late).pitch_rms_deg, 0.5, 1e-9));
        // and it is not end-anchored: a mission flown longer keeps the same start
        let longer = flown(2400.0, 150.0, |t| if t < 450.0 - 1e-6 { 40.0 } else { 12.5 }, |_| 167.0);
        assert!(close(pitch_rms(&longer).steady_climb_deg, 0.5, 1e-9));
    }

    #[test]
    fn the_three_windows_have_their_analytic_rms() {
        // error 3 deg in [150, 450), 1 deg in [450, 901), 0.5 deg in [901, 1201], 9 deg
        // before the climb: sample counts 3000, 4510 and 3001
        let error = |t: f64| match t {
            t if t < 150.0 - 1e-6 => 9.0,
            t if t < 450.0 - 1e-6 => 3.0,
            t if t < 901.0 - 1e-6 => 1.0,
            _ => 0.5,
        };
        let r = pitch_rms(&trace(|t| 12.0 - error(t), |_| 167.0));
        let (a, b, c): (f64, f64, f64) = (3000.0, 4510.0, 3001.0);
        assert!(close(r.steady_climb_deg, ((b * 1.0 + c * 0.25) / (b + c)).sqrt(), 1e-9), "{r:?}");
        assert!(close(r.last_window_deg, 0.5, 1e-9), "{r:?}");
        assert!(close(r.phase4_deg, ((a * 9.0 + b * 1.0 + c * 0.25) / (a + b + c)).sqrt(), 1e-9), "{r:?}");
        // the last 300 s are [901, 1201]: an error at 900.9 s stays out of them
        let r = pitch_rms(&trace(|t| if close(t, 900.9, 1e-6) { 14.0 } else { 12.0 }, |_| 167.0));
        assert!(r.last_window_deg < 1e-9 && r.steady_climb_deg > 0.0 && r.phase4_deg > 0.0, "{r:?}");
        // a sine of amplitude A over whole periods has RMS A/sqrt(2) in every window
        let r = pitch_rms(&trace(|t| 12.0 + 0.8 * (2.0 * std::f64::consts::PI * t / 30.0).sin(), |_| 167.0));
        for rms in [r.steady_climb_deg, r.last_window_deg, r.phase4_deg] {
            assert!(close(rms, 0.8 / 2f64.sqrt(), 2e-3), "{r:?}");
        }
        // the acceptance reports the three, and judges the steady-climb one
        let tr = trace(|t| 12.0 - error(t), |_| 167.0);
        let (a, r) = (evaluate(&tr), pitch_rms(&tr));
        assert_eq!((a.pitch_rms_deg, a.pitch_rms_last_300s_deg, a.pitch_rms_phase4_deg), (r.steady_climb_deg, r.last_window_deg, r.phase4_deg));
        let tr = trace(|t| if t < 901.0 - 1e-6 { 14.0 } else { 12.0 }, |_| 167.0);
        let a = evaluate(&tr);
        assert!(!a.pass && a.pitch_rms_last_300s_deg < 1e-9, "a calm last 300 s does not pass a rough climb");
    }

    #[test]
    fn a_mission_that_ends_before_the_window_opens_fails_on_it() {
        let a = evaluate(&flown(1201.0, 1000.0, |_| 12.0, |_| 167.0));
        assert!(a.pitch_rms_deg.is_nan() && !a.pass);
        assert_eq!(a.failures, ["no steady-climb window: the mission ends less than 300 s after climb initiation"]);
        // exactly 300 s: one sample in the window
        let a = evaluate(&flown(1201.0, 901.0, |_| 12.0, |_| 167.0));
        assert!(a.pass && a.pitch_rms_deg < 1e-9, "{:?}", a.failures);
    }

    #[test]
    fn sustained_settling_is_counted_from_climb_initiation() {
        // climb from 150 s; leaves the band for the last time at 600 s (0.6 deg), inside
        // afterwards: settled at 600.1 s, 450.1 s after climb initiation
        let tr = trace(|t| if (599.95..=600.05).contains(&t) { 12.6 } else if t < 300.0 { 20.0 } else { 12.2 }, |_| 167.0);
        let a = evaluate(&tr);
        assert_eq!(a.climb_start_s, Some(150.0));
        assert!(close(a.settling_after_climb_s.unwrap(), 450.1, 1e-6), "{:?}", a.settling_after_climb_s);
        // the same pitch history with the climb from 400 s settles 200.1 s after it
        let tr = flown(1201.0, 400.0, |t| if (599.95..=600.05).contains(&t) { 12.6 } else { 12.2 }, |_| 167.0);
        assert!(close(evaluate(&tr).settling_after_climb_s.unwrap(), 200.1, 1e-6));
        // inside the whole climb: settled at climb initiation
        assert_eq!(evaluate(&trace(|_| 12.0, |_| 167.0)).settling_after_climb_s, Some(0.0));
        // outside at the end: never settled; no climb: never settled
        assert_eq!(evaluate(&trace(|t| if t > 1200.0 { 13.0 } else { 12.0 }, |_| 167.0)).settling_after_climb_s, None);
        assert_eq!(evaluate(&flown(1201.0, 1e9, |_| 12.0, |_| 167.0)).settling_after_climb_s, None);
    }

    #[test]
    fn saturation_fraction_and_residual_statistics() {
        let mut tr = trace(|_| 12.0, |_| 167.0);
        for k in 0..1201 {
            tr.saturated[k * 10] = true; // one sample in ten
        }
        let a = evaluate(&tr);
        assert!((a.saturation_fraction - 1201.0 / 12011.0).abs() < 1e-12);
        assert!(a.pass, "{:?}", a.failures);
        // residual grows linearly from 0 to 1 over phase 4: P95 = 0.95, max 1 at the end;
        // the 99.0 before phase 4 does not count
        assert!((a.residual_p95 - 0.95).abs() < 1e-4, "{}", a.residual_p95);
        assert!((a.residual_max - 1.0).abs() < 1e-12);
        assert!((a.residual_max_time_s - 1201.0).abs() < 1e-9);
        assert_eq!(percentile(&[3.0, 1.0, 2.0, 4.0], 50.0), 2.5);
        assert_eq!(percentile(&[5.0], 95.0), 5.0);
    }

    #[test]
    fn each_criterion_fails_on_its_own() {
        let ok = evaluate(&trace(|_| 12.0, |_| 167.0));
        assert!(ok.pass && ok.failures.is_empty());
        assert!(!evaluate(&trace(|_| 12.0, |_| 172.5)).pass);
        assert!(evaluate(&trace(|_| 12.0, |_| 171.9)).pass);
        assert!(!evaluate(&trace(|_| 13.1, |_| 167.0)).pass);
        assert!(!evaluate(&trace(|t| if t < 100.0 { 46.0 } else { 12.0 }, |_| 167.0)).pass);
        assert!(!evaluate(&trace(|_| 12.0, |t| if t < 50.0 { 1001.0 } else { 167.0 })).pass);
        let mut tr = trace(|_| 12.0, |_| 167.0);
        tr.mission_phase.iter_mut().for_each(|p| *p = 3);
        let a = evaluate(&tr);
        assert!(!a.pass && a.failures == ["phase 4 not reached"], "{:?}", a.failures);
        let mut tr = trace(|_| 12.0, |_| 167.0);
        tr.saturated.iter_mut().take(1300).for_each(|s| *s = true);
        assert!(!evaluate(&tr).pass);
        let mut tr = trace(|_| 12.0, |_| 167.0);
        tr.states_finite = false;
        assert!(!evaluate(&tr).pass);
    }

    #[test]
    fn the_equilibrium_check_holds_its_bands_from_1800_s_to_2400_s() {
        let check = |h: &dyn Fn(f64) -> f64, theta: &dyn Fn(f64) -> f64| equilibrium(&flown(2400.0, 150.0, theta, h));
        let e = check(&|_| 167.0, &|_| 12.0);
        assert!(e.pass && e.failures.is_empty() && e.end_time_s == 2400.0, "{e:?}");
        // the altitude band: 4.999 m in, 5.001 m out, on either side of 167 m
        assert!(check(&|t| if t >= 1800.0 { 171.999 } else { 167.0 }, &|_| 12.0).pass);
        assert!(check(&|t| if t >= 1800.0 { 162.001 } else { 167.0 }, &|_| 12.0).pass);
        let e = check(&|t| if close(t, 2100.0, 1e-6) { 172.001 } else { 167.0 }, &|_| 12.0);
        assert!(!e.pass && close(e.max_altitude_deviation_m, 5.001, 1e-9) && close(e.max_altitude_deviation_time_s, 2100.0, 1e-6), "{e:?}");
        assert!(!check(&|_| 161.999, &|_| 12.0).pass);
        // the pitch band: 0.999 deg in, 1.001 deg out
        assert!(check(&|_| 167.0, &|_| 12.999).pass);
        assert!(check(&|_| 167.0, &|_| 11.001).pass);
        let e = check(&|_| 167.0, &|t| if close(t, 2400.0, 1e-6) { 13.001 } else { 12.0 });
        assert!(!e.pass && close(e.max_pitch_deviation_deg, 1.001, 1e-9), "{e:?}");
        // the window starts at 1800 s: a deviation at 1799.9 s is outside it, one at 1800.0 s inside
        assert!(check(&|t| if close(t, 1799.9, 1e-6) { 200.0 } else { 167.0 }, &|t| if t < 1799.95 { 30.0 } else { 12.0 }).pass);
        assert!(!check(&|t| if close(t, 1800.0, 1e-6) { 200.0 } else { 167.0 }, &|_| 12.0).pass);
        assert!(!check(&|_| 167.0, &|t| if close(t, 1800.0, 1e-6) { 14.0 } else { 12.0 }).pass);
        // a drift that leaves the band late: 167 m + 1 cm/s from 1800 s is 6 m off at 2400 s
        let e = check(&|t| 167.0 + (t - 1800.0).max(0.0) * 0.01, &|_| 12.0);
        assert!(!e.pass && close(e.max_altitude_deviation_m, 6.0, 1e-9) && close(e.final_altitude_m, 173.0, 1e-9), "{e:?}");
        // a run that ends early or with a non-finite state fails
        assert!(!equilibrium(&flown(2399.9, 150.0, |_| 12.0, |_| 167.0)).pass);
        let mut tr = flown(2400.0, 150.0, |_| 12.0, |_| 167.0);
        tr.states_finite = false;
        assert!(!equilibrium(&tr).pass);
        let mut tr = flown(2400.0, 150.0, |_| 12.0, |_| 167.0);
        tr.altitude_m[20000] = f64::NAN;
        assert!(!equilibrium(&tr).pass, "a NaN sample is a deviation");
    }
}
