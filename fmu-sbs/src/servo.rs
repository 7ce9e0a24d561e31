//! Pump-speed and valve-opening servos (paper section 3.2.3, Table 2, SPEC section 6).
//!
//! Each actuator is a first-order mechanism x' = (u - x) / T_m driven by a local PI loop
//! u = Kp e + (Ki / T_s) integral(e), e = r - x, with T_s = gamma T_c (T_c,p for the pump,
//! T_c,v for the valves). The mechanism lag is T_m = 2 gamma T_c, the ratio Kp/Ki of the
//! paper's gains (2.0, 1.0): the PI zero then cancels the mechanism pole and the closed loop
//! is exactly first order, x/r = 1 / (T_s/Ki s + 1), i.e. the declared time constant
//! gamma T_c. Other gains give the response such a loop would give on that mechanism.
//!
//! The position x stays within its end stops [lo, hi] (speed in [0, N_R], opening in
//! [0, 1]). The drive u has one span of authority beyond each end stop, enough that any
//! in-range step with the paper's gains stays linear (u(0+) = 2 r - x0); beyond it u
//! saturates and the integrator stops (conditional-integration anti-windup).
//!
//! Integration. Within its limits the loop is linear with constant coefficients: for the
//! deviation d = (x - r, I - r) of the state from its equilibrium (r, r), d' = A d. A step
//! with the command held is then its exact solution d(h) = exp(A h) d(0) (the zero-order-hold
//! discretization), and the step-mean position is r + row 1 of ((1/h) int_0^h exp(A s) ds) d(0).
//! Both matrices are computed once per step length. The step is exact only if the whole
//! trajectory stays linear, i.e. the position within its end stops and the drive within its
//! authority, not only at the two ends. Each is a combination of the loop's two modes, and
//! the derivative of such a combination has at most one zero within a step, where it changes
//! sign (for real eigenvalues on any step, for an oscillating loop on a step shorter than half
//! its period): where its derivatives at the two ends of the step do not have opposite signs
//! it is monotone, and its end values bound it. A step that fails this check (or any of the
//! end values) falls back to the nonlinear loop (saturation, end stops,
//! conditional integration) integrated with classical RK4 in substeps of at most 1 % of the
//! loop's fastest time constant. With the paper's gains and an in-range command the state
//! stays on the mode x = I and never leaves the linear region, so the exact step is the rule.

use fmi2_export::STEP_ROUNDING;
use serde::{Deserialize, Serialize};

/// Proportional and integral gains of a local loop (dimensionless; time normalised by T_s).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PiGains {
    pub kp: f64,
    pub ki: f64,
}

/// Paper Table 2: pump (2.0, 1.0, 0) and valve (2.0, 1.0, 0).
pub const PAPER_GAINS: PiGains = PiGains { kp: 2.0, ki: 1.0 };

/// Mechanism lag as a multiple of gamma T_c: Kp/Ki of the paper's gains.
pub const MECHANISM_LAG_RATIO: f64 = 2.0;

/// Longest RK4 substep of the nonlinear fallback, as a fraction of the fastest time constant
/// of the loop (the relative error per substep is then about 1e-12).
const FALLBACK_STEP_FRACTION: f64 = 0.01;

/// A cached step length is reused for step lengths within the importers' rounding of
/// t_{k+1} - t_k ([`STEP_ROUNDING`]). The servo then advances by up to 1e-9 of a step more
/// or less: a clock error of at most 1.2 us over the 1201 s mission (scatter averages out),
/// against time constants of 0.1 s.
const STEP_LENGTH_TOLERANCE: f64 = STEP_ROUNDING;

type Matrix = [[f64; 2]; 2];

const IDENTITY: Matrix = [[1.0, 0.0], [0.0, 1.0]];

fn mul(a: &Matrix, b: &Matrix) -> Matrix {
    [
        [
            a[0][0] * b[0][0] + a[0][1] * b[1][0],
            a[0][0] * b[0][1] + a[0][1] * b[1][1],
        ],
        [
            a[1][0] * b[0][0] + a[1][1] * b[1][0],
            a[1][0] * b[0][1] + a[1][1] * b[1][1],
        ],
    ]
}

/// exp(A h) and (1/h) int_0^h exp(A s) ds: Taylor series of degree 16 on A h / 2^k with
/// ||A h / 2^k||_1 <= 1/2 (truncation below 1e-19), then k doublings,
/// exp(2t A) = exp(t A)^2 and mean(2t) = (I + exp(t A)) mean(t) / 2.
fn exponential_and_mean(a: &Matrix, h_s: f64) -> (Matrix, Matrix) {
    let norm = (a[0][0].abs() + a[1][0].abs()).max(a[0][1].abs() + a[1][1].abs()) * h_s;
    let doublings = if norm > 0.5 {
        (norm / 0.5).log2().ceil() as i32
    } else {
        0
    };
    let t = h_s / f64::powi(2.0, doublings);
    let at = a.map(|row| row.map(|e| e * t));
    // exp = sum (At)^n / n!, mean = sum (At)^n / (n + 1)!, summed from the smallest term.
    let mut powers = [IDENTITY; 17];
    for n in 1..17 {
        powers[n] = mul(&powers[n - 1], &at);
    }
    let mut exp = [[0.0; 2]; 2];
    let mut mean = [[0.0; 2]; 2];
    let factorial = |n: usize| (1..=n).map(|k| k as f64).product::<f64>();
    for n in (0..17).rev() {
        for i in 0..2 {
            for j in 0..2 {
                exp[i][j] += powers[n][i][j] / factorial(n);
                mean[i][j] += powers[n][i][j] / factorial(n + 1);
            }
        }
    }
    for _ in 0..doublings {
        (exp, mean) = doubled(&exp, &mean);
    }
    (exp, mean)
}

/// exp(2t A) = exp(t A)^2 and mean(2t) = (I + exp(t A)) mean(t) / 2 from exp(t A), mean(t).
fn doubled(exp: &Matrix, mean: &Matrix) -> (Matrix, Matrix) {
    let mut sum = *exp;
    sum[0][0] += 1.0;
    sum[1][1] += 1.0;
    (
        mul(exp, exp),
        mul(&sum, mean).map(|row| row.map(|e| 0.5 * e)),
    )
}

/// The exact linear step for one step length.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct LinearStep {
    h_s: f64,
    /// exp(A h).
    transition: Matrix,
    /// exp(A h / 2).
    half_transition: Matrix,
    /// (1/h) int_0^h exp(A s) ds.
    mean_transition: Matrix,
    /// The monotonicity check is conclusive: h is shorter than half a period of the loop.
    check_holds: bool,
}

/// What a servo did over a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stroke {
    /// Position half-way through the step.
    pub midpoint: f64,
    /// Position at the end of the step.
    pub end: f64,
    /// Mean position over the step.
    pub mean: f64,
}

/// One actuator with its local PI loop.
///
/// The integrator is kept as the drive it contributes, (Ki / T_s) integral(e), and the gains
/// as Ki / T_s and 1 / T_m: the same dynamics with the divisions done once, at construction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Servo {
    proportional_gain: f64,
    /// Ki / T_s (1/s).
    integral_gain_per_s: f64,
    /// 1 / T_m (1/s).
    lag_rate_per_s: f64,
    range: [f64; 2],
    /// The drive's limits: one span of authority beyond each end stop.
    drive_range: [f64; 2],
    /// A of the linear loop for the deviation (x - r, I - r).
    linear: Matrix,
    /// The drive's rate u' = -Kp x' + I' as a row acting on the deviation.
    drive_rate_row: [f64; 2],
    /// Largest |eigenvalue| of A (1/s).
    fastest_rate_per_s: f64,
    /// Angular frequency of an oscillating loop, 0 for real eigenvalues (rad/s).
    oscillation_rad_s: f64,
    position: f64,
    /// (Ki / T_s) integral(e), in units of the position.
    integral_drive: f64,
    /// The exact step for the last step length (initially that of length 0).
    linear_step: LinearStep,
}

impl Servo {
    /// A servo with T_s = `time_constant_s` at rest at `position` (the integrator holds it
    /// there: bumpless start).
    pub fn new(time_constant_s: f64, gains: PiGains, range: [f64; 2], position: f64) -> Servo {
        let position = position.clamp(range[0], range[1]);
        let span = range[1] - range[0];
        let lag_rate_per_s = 1.0 / (MECHANISM_LAG_RATIO * time_constant_s);
        let integral_gain_per_s = gains.ki / time_constant_s;
        // x' = (Kp (r - x) + I - x) / T_m, I' = (Ki / T_s) (r - x).
        let linear = [
            [-(1.0 + gains.kp) * lag_rate_per_s, lag_rate_per_s],
            [-integral_gain_per_s, 0.0],
        ];
        // Eigenvalues mu +- sqrt(mu^2 - det).
        let mu = 0.5 * linear[0][0];
        let det = lag_rate_per_s * integral_gain_per_s;
        let discriminant = mu * mu - det;
        let (fastest_rate_per_s, oscillation_rad_s) = if discriminant >= 0.0 {
            (-mu + discriminant.sqrt(), 0.0)
        } else {
            (det.sqrt(), (-discriminant).sqrt())
        };
        Servo {
            drive_range: [range[0] - span, range[1] + span],
            proportional_gain: gains.kp,
            integral_gain_per_s,
            lag_rate_per_s,
            range,
            linear,
            drive_rate_row: [
                -gains.kp * linear[0][0] + linear[1][0],
                -gains.kp * linear[0][1] + linear[1][1],
            ],
            fastest_rate_per_s,
            oscillation_rad_s,
            position,
            integral_drive: position,
            linear_step: LinearStep {
                h_s: 0.0,
                transition: IDENTITY,
                half_transition: IDENTITY,
                mean_transition: IDENTITY,
                check_holds: false,
            },
        }
    }

    pub fn position(&self) -> f64 {
        self.position
    }

    /// Advances the loop over `h_s` with `command` held: exactly while it stays linear, else
    /// with the RK4 fallback (see the module docs).
    ///
    /// Position and integral below the smallest normal f64 (2.2e-308) are set to zero: a
    /// closed valve or stopped pump decays into subnormal numbers and, as their spacing is
    /// absolute, sticks there, each later operation on them costing about a hundred times a
    /// normal one. What is dropped is below 1e-307 of a quantity whose resolution is 1e-16.
    pub fn advance(&mut self, command: f64, h_s: f64) -> Stroke {
        let [lo, hi] = self.range;
        let r = within(command, lo, hi);
        let (x, i) = (self.position, self.integral_drive);
        if x == r && i == r {
            // The equilibrium: every derivative is zero, nothing moves.
            return Stroke {
                midpoint: x,
                end: x,
                mean: x,
            };
        }
        self.advance_from(r, h_s)
    }

    /// [`Servo::advance`] away from the equilibrium, towards the clamped command `r`. Out of
    /// line, so that an idle servo costs only the equilibrium test.
    #[inline(never)]
    fn advance_from(&mut self, r: f64, h_s: f64) -> Stroke {
        let [lo, hi] = self.range;
        let (x, i) = (self.position, self.integral_drive);
        if (self.linear_step.h_s - h_s).abs() > STEP_LENGTH_TOLERANCE * self.linear_step.h_s {
            self.prepare_linear_step(h_s);
        }
        let step = &self.linear_step;
        let row = |m: &Matrix, k: usize, v: [f64; 2]| m[k][0] * v[0] + m[k][1] * v[1];
        let d = [x - r, i - r];
        let d_end = [row(&step.transition, 0, d), row(&step.transition, 1, d)];
        let x_end = r + d_end[0];
        // Drive, position rate and drive rate at both ends (see the module docs).
        let drive = |d: [f64; 2]| r - self.proportional_gain * d[0] + d[1];
        let rate = |d: [f64; 2]| row(&self.linear, 0, d);
        let drive_rate =
            |d: [f64; 2]| self.drive_rate_row[0] * d[0] + self.drive_rate_row[1] * d[1];
        let [drive_lo, drive_hi] = self.drive_range;
        let (drive_start, drive_end) = (drive(d), drive(d_end));
        let linear_throughout = step.check_holds
            && x_end >= lo
            && x_end <= hi
            && drive_start >= drive_lo
            && drive_start <= drive_hi
            && drive_end >= drive_lo
            && drive_end <= drive_hi
            && rate(d) * rate(d_end) >= 0.0
            && drive_rate(d) * drive_rate(d_end) >= 0.0;
        if !linear_throughout {
            return self.advance_nonlinear(r, h_s);
        }
        let midpoint = r + row(&step.half_transition, 0, d);
        let mean = r + row(&step.mean_transition, 0, d);
        self.position = flush_subnormal(x_end);
        self.integral_drive = flush_subnormal(r + d_end[1]);
        // Both lie between the step's end positions; the clamp only guards the last bit.
        Stroke {
            midpoint: within(midpoint, lo, hi),
            end: self.position,
            mean: within(mean, lo, hi),
        }
    }

    /// Computes the exact step for the step length `h_s`.
    #[cold]
    fn prepare_linear_step(&mut self, h_s: f64) {
        // Over h/2 first, then doubled: exp(A h) = exp(A h/2)^2 and
        // mean(h) = (I + exp(A h/2)) mean(h/2) / 2.
        let (half_transition, half_mean) = exponential_and_mean(&self.linear, 0.5 * h_s);
        let (transition, mean_transition) = doubled(&half_transition, &half_mean);
        self.linear_step = LinearStep {
            h_s,
            transition,
            half_transition,
            mean_transition,
            check_holds: self.oscillation_rad_s * h_s < std::f64::consts::PI,
        };
    }

    /// (x', integral_drive') of the full loop for the command `command` (already within the
    /// range). The drive saturates one span beyond the end stops, where the integrator stops
    /// (conditional integration); at an end stop the position does not move further out.
    fn derivatives(&self, command: f64, x: f64, integral_drive: f64) -> (f64, f64) {
        let [lo, hi] = self.range;
        let [drive_lo, drive_hi] = self.drive_range;
        let error = command - x;
        let drive_raw = self.proportional_gain * error + integral_drive;
        let drive = within(drive_raw, drive_lo, drive_hi);
        let winding_up =
            (drive_raw > drive_hi && error > 0.0) || (drive_raw < drive_lo && error < 0.0);
        let mut rate = (drive - x) * self.lag_rate_per_s;
        if (x >= hi && rate > 0.0) || (x <= lo && rate < 0.0) {
            rate = 0.0;
        }
        (
            rate,
            if winding_up {
                0.0
            } else {
                self.integral_gain_per_s * error
            },
        )
    }

    /// The full loop over `h_s` with classical RK4 in an even number of equal substeps of at
    /// most [`FALLBACK_STEP_FRACTION`] of the fastest time constant; the mean position is the
    /// trapezoidal mean of the substep ends.
    #[cold]
    fn advance_nonlinear(&mut self, r: f64, h_s: f64) -> Stroke {
        let [lo, hi] = self.range;
        let half_substeps = (0.5 * h_s * self.fastest_rate_per_s / FALLBACK_STEP_FRACTION)
            .ceil()
            .max(1.0) as usize;
        let substeps = 2 * half_substeps;
        let h = h_s / substeps as f64;
        let mut mean = 0.0;
        let mut midpoint = self.position;
        for k in 0..substeps {
            if k == half_substeps {
                midpoint = self.position;
            }
            let (x, i) = (self.position, self.integral_drive);
            let (k1x, k1i) = self.derivatives(r, x, i);
            let (dx, di) = if k1x == 0.0 && k1i == 0.0 {
                // At rest (at an end stop with the drive pushing outwards): the other stages
                // would repeat the first.
                (0.0, 0.0)
            } else {
                let k2 = self.derivatives(r, x + 0.5 * h * k1x, i + 0.5 * h * k1i);
                let k3 = self.derivatives(r, x + 0.5 * h * k2.0, i + 0.5 * h * k2.1);
                let k4 = self.derivatives(r, x + h * k3.0, i + h * k3.1);
                (
                    h / 6.0 * (k1x + 2.0 * k2.0 + 2.0 * k3.0 + k4.0),
                    h / 6.0 * (k1i + 2.0 * k2.1 + 2.0 * k3.1 + k4.1),
                )
            };
            self.position = flush_subnormal(within(x + dx, lo, hi));
            self.integral_drive = flush_subnormal(i + di);
            mean += 0.5 * (x + self.position);
        }
        Stroke {
            midpoint,
            end: self.position,
            mean: mean / substeps as f64,
        }
    }
}

/// `v` clamped to [lo, hi] (finite `v`, lo <= hi; without `f64::clamp`'s checks).
fn within(v: f64, lo: f64, hi: f64) -> f64 {
    if v < lo {
        lo
    } else if v > hi {
        hi
    } else {
        v
    }
}

fn flush_subnormal(v: f64) -> f64 {
    if v.abs() < f64::MIN_POSITIVE {
        0.0
    } else {
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Time at which the step response first reaches 1 - 1/e of the step, interpolated.
    fn time_to_63_percent(servo: &mut Servo, from: f64, to: f64, h: f64) -> f64 {
        let target = from + (to - from) * (1.0 - (-1.0f64).exp());
        let mut t = 0.0;
        let mut x = servo.position();
        loop {
            let x_new = servo.advance(to, h).end;
            if (x_new - target) * (to - from) >= 0.0 {
                return t + h * (target - x) / (x_new - x);
            }
            x = x_new;
            t += h;
        }
    }

    #[test]
    fn valve_step_response_has_time_constant_gamma_t_cv() {
        for gamma in [1.0, 1.7, 3.0] {
            let t_s = gamma * 0.15;
            let mut valve = Servo::new(t_s, PAPER_GAINS, [0.0, 1.0], 0.0);
            let t63 = time_to_63_percent(&mut valve, 0.0, 1.0, 1e-3);
            assert_relative_eq!(t63, t_s, max_relative = 1e-3);
        }
    }

    #[test]
    fn pump_step_response_has_time_constant_gamma_t_cp_and_follows_the_exponential() {
        let n_rated = 151.84;
        let gamma = 2.0;
        let t_s = gamma * 0.10;
        let mut pump = Servo::new(t_s, PAPER_GAINS, [0.0, n_rated], 0.2 * n_rated);
        let (from, to) = (0.2 * n_rated, 0.9 * n_rated);
        let h = 1e-3;
        for k in 1..=2000 {
            let x = pump.advance(to, h).end;
            let exact = to + (from - to) * (-(k as f64) * h / t_s).exp();
            assert!(
                (x - exact).abs() < 1e-6 * n_rated,
                "t = {} s: {x} vs {exact}",
                k as f64 * h
            );
        }
        let mut down = Servo::new(t_s, PAPER_GAINS, [0.0, n_rated], n_rated);
        assert_relative_eq!(
            time_to_63_percent(&mut down, n_rated, 0.0, h),
            t_s,
            max_relative = 1e-3
        );
    }

    #[test]
    fn positions_stay_at_the_end_stops_and_leave_them_without_wind_up() {
        // Light damping (Kp = 0.5, Ki = 5): the free response would overshoot the end stop.
        let mut valve = Servo::new(0.15, PiGains { kp: 0.5, ki: 5.0 }, [0.0, 1.0], 0.5);
        let mut peak: f64 = 0.0;
        for _ in 0..5000 {
            let x = valve.advance(3.0, 1e-3).end;
            assert!((0.0..=1.0).contains(&x));
            peak = peak.max(x);
        }
        assert_eq!(peak, 1.0);
        // Paper gains: after 5 s at the end stop, closing is the clean exponential.
        let t_s = 0.15;
        let mut valve = Servo::new(t_s, PAPER_GAINS, [0.0, 1.0], 0.0);
        for _ in 0..5000 {
            valve.advance(1.0, 1e-3);
        }
        assert_relative_eq!(valve.position(), 1.0, max_relative = 1e-9);
        for _ in 0..150 {
            valve.advance(-2.0, 1e-3);
        }
        assert_relative_eq!(valve.position(), (-1.0f64).exp(), max_relative = 1e-4);
        let mut held = Servo::new(t_s, PAPER_GAINS, [0.0, 1.0], 0.4);
        for _ in 0..1000 {
            held.advance(0.4, 1e-3);
        }
        assert_relative_eq!(held.position(), 0.4, max_relative = 1e-12);
    }

    #[test]
    fn exact_step_gives_the_first_order_response_its_midpoint_and_its_mean() {
        // T_s = 0.2 s, 0.2 -> 0.9 N_R at the 10 ms communication step.
        let n_rated = 151.84;
        let t_s = 0.2;
        let (from, to, h) = (0.2 * n_rated, 0.9 * n_rated, 0.01);
        let mut pump = Servo::new(t_s, PAPER_GAINS, [0.0, n_rated], from);
        let response = |t: f64| to + (from - to) * (-t / t_s).exp();
        for k in 0..200 {
            let t = k as f64 * h;
            let stroke = pump.advance(to, h);
            let mean = to + (from - to) * (-t / t_s).exp() * t_s / h * (1.0 - (-h / t_s).exp());
            for (got, exact) in [
                (stroke.end, response(t + h)),
                (stroke.midpoint, response(t + 0.5 * h)),
                (stroke.mean, mean),
            ] {
                assert!(
                    (got - exact).abs() < 1e-12 * n_rated,
                    "t = {t} s: {got} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn exact_step_agrees_with_rk4_of_the_full_loop_where_it_stays_linear() {
        // Lightly damped (complex eigenvalues), within the end stops and the drive's authority.
        let gains = PiGains { kp: 0.5, ki: 5.0 };
        let mut exact = Servo::new(0.15, gains, [0.0, 1.0], 0.3);
        let mut rk4 = exact.clone();
        for k in 0..300 {
            let r = if k < 150 { 0.6 } else { 0.45 };
            let x = exact.advance(r, 0.01).end;
            for _ in 0..100 {
                rk4.advance_nonlinear(r, 1e-4);
            }
            let reference = rk4.position();
            assert!(
                (x - reference).abs() < 1e-11,
                "step {k}: {x} vs {reference}"
            );
            assert!(x > 0.0 && x < 1.0);
        }
    }

    #[test]
    fn an_end_stop_met_inside_a_step_is_not_stepped_over() {
        // Lightly damped: the response to 0.95 overshoots the end stop at 1 and comes back
        // below it within a 0.25 s step (h omega < pi), so both ends of that step are inside
        // the range; the position must still stop at 1 meanwhile, as with fine steps.
        let gains = PiGains { kp: 0.5, ki: 5.0 };
        let mut coarse = Servo::new(0.15, gains, [0.0, 1.0], 0.2);
        let mut fine = coarse.clone();
        let mut free = coarse.clone();
        let mut max_difference: f64 = 0.0;
        let mut max_free_difference: f64 = 0.0;
        for _ in 0..8 {
            let x = coarse.advance(0.95, 0.25).end;
            for _ in 0..2500 {
                fine.advance(0.95, 1e-4);
            }
            // The linear loop alone, ignoring the end stop.
            free.prepare_linear_step(0.25);
            let d = [free.position - 0.95, free.integral_drive - 0.95];
            let t = free.linear_step.transition;
            free.position = 0.95 + t[0][0] * d[0] + t[0][1] * d[1];
            free.integral_drive = 0.95 + t[1][0] * d[0] + t[1][1] * d[1];
            max_difference = max_difference.max((x - fine.position()).abs());
            max_free_difference = max_free_difference.max((x - free.position).abs());
        }
        println!("end stop: coarse vs fine {max_difference:e}, vs the loop without stop {max_free_difference:e}");
        assert!(max_difference < 1e-3, "{max_difference}");
        assert!(max_free_difference > 0.05, "{max_free_difference}");
    }
}
