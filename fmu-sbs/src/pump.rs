//! Ballast pump on the suction line: pump curve against system curve (paper section 2.5,
//! SPEC section 6), with the check valve and the rated-flow cap, and the inverse the
//! controller uses to turn a requested intake flow into a speed command.

use serde::{Deserialize, Serialize};

/// The check valve keeps the line closed at or below this fraction of the rated speed.
pub const CHECK_VALVE_SPEED_FRACTION: f64 = 1e-3;

/// Height above the sea surface of the receiving water surface: the static head H_static.
///
/// `port_m` is the tank's reference point (its floor, where the lumped water mass sits) in
/// body axes FRD relative to O_b; its height above O_b is minus the NED down-component of
/// A_bg r = Rz Ry(theta) Rx(phi) r (yaw does not change heights). `level_m` is the water
/// depth above that point (measured along -z_b; tank tilt is not resolved).
pub fn static_head_m(
    altitude_m: f64,
    port_m: [f64; 3],
    pitch_rad: f64,
    roll_rad: f64,
    level_m: f64,
) -> f64 {
    altitude_m + height_above_origin_m(port_m, pitch_rad, roll_rad) + level_m
}

/// Height of a body point above O_b for the given attitude (positive up).
pub fn height_above_origin_m(point_m: [f64; 3], pitch_rad: f64, roll_rad: f64) -> f64 {
    Tilt::new(pitch_rad, roll_rad).height_above_origin_m(point_m)
}

/// Pitch and roll as their sines and cosines, computed once for the heights of several points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tilt {
    sin_pitch: f64,
    cos_pitch: f64,
    sin_roll: f64,
    cos_roll: f64,
}

impl Tilt {
    pub fn new(pitch_rad: f64, roll_rad: f64) -> Tilt {
        let (sin_pitch, cos_pitch) = pitch_rad.sin_cos();
        let (sin_roll, cos_roll) = roll_rad.sin_cos();
        Tilt {
            sin_pitch,
            cos_pitch,
            sin_roll,
            cos_roll,
        }
    }

    /// Height of a body point above O_b (positive up).
    pub fn height_above_origin_m(&self, point_m: [f64; 3]) -> f64 {
        let (st, ct, sp, cp) = (self.sin_pitch, self.cos_pitch, self.sin_roll, self.cos_roll);
        let down = -st * point_m[0] + ct * sp * point_m[1] + ct * cp * point_m[2];
        -down
    }
}

/// Pump and suction-pipe constants: H_pump = H0 (N/N_R)^2 - b Q^2, H_sys = H_static + c Q^2.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pump {
    /// Shut-off head at rated speed, H0.
    pub max_head_m: f64,
    pub rated_speed_rad_s: f64,
    /// Rated flow Q_R; the delivered flow never exceeds it.
    pub rated_flow_m3_s: f64,
    /// b = (H0 - H_R) / Q_R^2.
    pub curve_coefficient_s2_m5: f64,
    /// c = f L / (2 g D A^2), A = pi D^2 / 4 (Darcy friction of the suction pipe).
    pub friction_coefficient_s2_m5: f64,
}

impl Pump {
    /// Builds the two curves from Table 4 quantities.
    pub fn new(
        max_head_m: f64,
        rated_head_m: f64,
        rated_flow_m3_s: f64,
        rated_speed_rad_s: f64,
        pipe_length_m: f64,
        pipe_diameter_m: f64,
        friction_factor: f64,
    ) -> Pump {
        let area_m2 = std::f64::consts::PI * pipe_diameter_m * pipe_diameter_m / 4.0;
        Pump {
            max_head_m,
            rated_speed_rad_s,
            rated_flow_m3_s,
            curve_coefficient_s2_m5: (max_head_m - rated_head_m)
                / (rated_flow_m3_s * rated_flow_m3_s),
            friction_coefficient_s2_m5: friction_factor * pipe_length_m
                / (2.0 * crate::G * pipe_diameter_m * area_m2 * area_m2),
        }
    }

    /// Pump head at `speed_rad_s` and flow `flow_m3_s`.
    pub fn pump_head_m(&self, speed_rad_s: f64, flow_m3_s: f64) -> f64 {
        let n = speed_rad_s / self.rated_speed_rad_s;
        self.max_head_m * n * n - self.curve_coefficient_s2_m5 * flow_m3_s * flow_m3_s
    }

    /// Head the line needs to carry `flow_m3_s` up to a surface `static_head_m` above the sea.
    pub fn system_head_m(&self, static_head_m: f64, flow_m3_s: f64) -> f64 {
        static_head_m + self.friction_coefficient_s2_m5 * flow_m3_s * flow_m3_s
    }

    /// Delivered flow: the nonnegative root of H_pump = H_sys,
    /// Q = sqrt((H0 n^2 - H_static) / (b + c)), zero when the check valve is closed (speed at
    /// or below 1e-3 N_R, or no head surplus to lift the water), capped at Q_R.
    pub fn flow_m3_s(&self, speed_rad_s: f64, static_head_m: f64) -> f64 {
        if self.check_valve_shut_by_speed(speed_rad_s) {
            return 0.0;
        }
        let n = speed_rad_s / self.rated_speed_rad_s;
        self.flow_at_surplus_m3_s(self.max_head_m * n * n - static_head_m)
    }

    /// Mean delivered flow over a step in which the speed passes monotonically through
    /// `speeds_rad_s` (start, middle, end) against a static head held at `static_head_m`.
    ///
    /// The delivered flow is a function of the surplus head S = H0 (N/N_R)^2 - H_static alone,
    /// Q(S) = min(sqrt(S / (b + c)), Q_R) for S > 0, else 0, with a kink at each end: it
    /// rises as sqrt(S) from the lift threshold, where its slope is infinite, and stops at the
    /// cap. A quadrature of Q over time is poor across them (the trapezoidal rule on the
    /// operating points at a 10 ms step's ends was off by 0.3 kg over the nominal mission).
    /// Instead S(t) is taken piecewise linear through its values at the three instants and Q
    /// integrated exactly over each half-step: dt = dS / S', so the half's mean is
    /// (F(S_b) - F(S_a)) / (S_b - S_a) with F the antiderivative of Q(S). Within the part of a
    /// half with the speed at or below the check valve's threshold, located by linear
    /// interpolation of the speed, no water flows. Whole steps above the cap or below the lift
    /// give Q_R or 0 exactly.
    pub fn mean_flow_m3_s(&self, speeds_rad_s: [f64; 3], static_head_m: f64) -> f64 {
        let [start, mid, end] = speeds_rad_s;
        0.5 * (self.half_step_mean_flow_m3_s(start, mid, static_head_m)
            + self.half_step_mean_flow_m3_s(mid, end, static_head_m))
    }

    /// [`Pump::mean_flow_m3_s`] over a half step from speed `a` to speed `b`.
    fn half_step_mean_flow_m3_s(&self, a_rad_s: f64, b_rad_s: f64, static_head_m: f64) -> f64 {
        let threshold = CHECK_VALVE_SPEED_FRACTION * self.rated_speed_rad_s;
        let (a_open, b_open) = (a_rad_s > threshold, b_rad_s > threshold);
        if !(a_open || b_open) {
            return 0.0;
        }
        let surplus = |speed: f64| {
            let n = speed / self.rated_speed_rad_s;
            self.max_head_m * n * n - static_head_m
        };
        if a_open && b_open {
            return self.mean_flow_for_linear_surplus_m3_s(surplus(a_rad_s), surplus(b_rad_s));
        }
        // The check valve opens or closes within the half: the open part's fraction.
        let (open_rad_s, shut_rad_s) = if a_open {
            (a_rad_s, b_rad_s)
        } else {
            (b_rad_s, a_rad_s)
        };
        let open_fraction = (open_rad_s - threshold) / (open_rad_s - shut_rad_s);
        open_fraction
            * self.mean_flow_for_linear_surplus_m3_s(surplus(threshold), surplus(open_rad_s))
    }

    /// Mean of Q(S) while S moves linearly from `a_m` to `b_m`.
    fn mean_flow_for_linear_surplus_m3_s(&self, a_m: f64, b_m: f64) -> f64 {
        let cap_m = self.cap_surplus_m();
        if a_m <= 0.0 && b_m <= 0.0 {
            return 0.0;
        }
        if a_m >= cap_m && b_m >= cap_m {
            return self.rated_flow_m3_s;
        }
        // Below a relative change of 3e-5 the midpoint rule (relative error (dS/S)^2 / 96) is
        // more accurate than the difference quotient (rounding error about 2e-16 S/dS).
        if (b_m - a_m).abs() <= 3e-5 * a_m.abs().max(b_m.abs()) {
            return self.flow_at_surplus_m3_s(0.5 * (a_m + b_m));
        }
        (self.flow_antiderivative_m4_s(b_m) - self.flow_antiderivative_m4_s(a_m)) / (b_m - a_m)
    }

    /// S = (b + c) Q_R^2: the surplus at which the cap binds.
    fn cap_surplus_m(&self) -> f64 {
        (self.curve_coefficient_s2_m5 + self.friction_coefficient_s2_m5)
            * self.rated_flow_m3_s
            * self.rated_flow_m3_s
    }

    /// Q(S).
    fn flow_at_surplus_m3_s(&self, surplus_m: f64) -> f64 {
        if surplus_m <= 0.0 {
            return 0.0;
        }
        (surplus_m / (self.curve_coefficient_s2_m5 + self.friction_coefficient_s2_m5))
            .sqrt()
            .min(self.rated_flow_m3_s)
    }

    /// F(S) = int_0^S Q(s) ds: (2/3) S sqrt(S / (b + c)) up to the cap, then growing at Q_R.
    fn flow_antiderivative_m4_s(&self, surplus_m: f64) -> f64 {
        let cap_m = self.cap_surplus_m();
        if surplus_m <= 0.0 {
            0.0
        } else if surplus_m < cap_m {
            let k = self.curve_coefficient_s2_m5 + self.friction_coefficient_s2_m5;
            2.0 / 3.0 * surplus_m * (surplus_m / k).sqrt()
        } else {
            self.rated_flow_m3_s * (surplus_m - cap_m / 3.0)
        }
    }

    /// At or below 1e-3 N_R the check valve is shut whatever the head: no flow.
    pub fn check_valve_shut_by_speed(&self, speed_rad_s: f64) -> bool {
        speed_rad_s <= CHECK_VALVE_SPEED_FRACTION * self.rated_speed_rad_s
    }

    /// Speed whose operating point delivers `flow_m3_s` against `static_head_m`: the inverse
    /// of [`Pump::flow_m3_s`], N = N_R sqrt((H_static + (b + c) Q^2) / H0).
    ///
    /// Saturating: a request <= 0 gives 0 (pump stopped, check valve shut), a request above
    /// Q_R is treated as Q_R, and a speed above N_R is returned as N_R (the flow is then
    /// smaller than requested, possibly zero). Below sea level (negative static head) the
    /// line would siphon; the returned speed then follows the same formula clipped at 0.
    pub fn speed_for_flow_rad_s(&self, flow_m3_s: f64, static_head_m: f64) -> f64 {
        if flow_m3_s.is_nan() || flow_m3_s <= 0.0 {
            return 0.0;
        }
        let q = flow_m3_s.min(self.rated_flow_m3_s);
        let head_m = static_head_m
            + (self.curve_coefficient_s2_m5 + self.friction_coefficient_s2_m5) * q * q;
        let n = (head_m.max(0.0) / self.max_head_m).sqrt();
        n.min(1.0) * self.rated_speed_rad_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    const RPM: f64 = std::f64::consts::PI / 30.0;

    fn table4() -> Pump {
        Pump::new(120.0, 110.0, 0.02, 1450.0 * RPM, 50.0, 0.2, 0.02)
    }

    /// Largest Q in [0, 1] with pump head >= system head, by bisection on the curves alone.
    fn bisected_intersection(p: &Pump, speed: f64, h_static: f64) -> f64 {
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if p.pump_head_m(speed, mid) >= p.system_head_m(h_static, mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        lo
    }

    #[test]
    fn coefficients_match_spec() {
        let p = table4();
        assert_relative_eq!(p.curve_coefficient_s2_m5, 25000.0, max_relative = 1e-12);
        // SPEC section 6: c = 258.3 s^2/m^5.
        assert!(
            (p.friction_coefficient_s2_m5 - 258.3).abs() < 0.05,
            "{}",
            p.friction_coefficient_s2_m5
        );
    }

    #[test]
    fn operating_point_is_the_intersection_of_the_two_quadratics() {
        let p = table4();
        for (frac, h_static) in [
            (0.2, 2.6),
            (0.3, 3.0),
            (0.31, 10.0),
            (0.5, 28.0),
            (0.95, 105.0),
        ] {
            let speed = frac * p.rated_speed_rad_s;
            let q = p.flow_m3_s(speed, h_static);
            let q_bisected = bisected_intersection(&p, speed, h_static);
            assert!(
                q > 0.0 && q < p.rated_flow_m3_s,
                "uncapped case expected: {q}"
            );
            assert_relative_eq!(q, q_bisected, max_relative = 1e-10);
            assert_relative_eq!(
                p.pump_head_m(speed, q),
                p.system_head_m(h_static, q),
                max_relative = 1e-12
            );
        }
    }

    #[test]
    fn rated_flow_cap_binds_at_rated_speed() {
        let p = table4();
        let uncapped = bisected_intersection(&p, p.rated_speed_rad_s, 3.0);
        assert!(
            uncapped > 3.0 * p.rated_flow_m3_s,
            "pump could deliver {uncapped}"
        );
        assert_eq!(p.flow_m3_s(p.rated_speed_rad_s, 3.0), p.rated_flow_m3_s);
    }

    #[test]
    fn speed_for_rated_flow_at_three_metres_is_about_a_third_of_rated() {
        let p = table4();
        // Middle tank floor 0.4 m below O_b, empty tank, level attitude, 3 m altitude.
        let h_static = static_head_m(3.0, [0.0, 0.0, 0.4], 0.0, 0.0, 0.0);
        assert_relative_eq!(h_static, 2.6, max_relative = 1e-12);
        let n = p.speed_for_flow_rad_s(0.02, h_static) / p.rated_speed_rad_s;
        assert!((n - 0.33).abs() < 0.01, "N/N_R = {n}");
        // Full middle tank (1.2 m of water) still about a third.
        let n_full = p.speed_for_flow_rad_s(0.02, h_static + 1.2) / p.rated_speed_rad_s;
        assert!((n_full - 0.33).abs() < 0.011, "N/N_R = {n_full}");
    }

    #[test]
    fn speed_for_flow_inverts_the_operating_point() {
        let p = table4();
        for h_static in [2.6, 20.0, 90.0] {
            for q in [1e-4, 0.005, 0.0137, 0.02] {
                let speed = p.speed_for_flow_rad_s(q, h_static);
                assert_relative_eq!(p.flow_m3_s(speed, h_static), q, max_relative = 1e-9);
            }
        }
        assert_eq!(p.speed_for_flow_rad_s(0.0, 2.6), 0.0);
        assert_eq!(p.speed_for_flow_rad_s(-1.0, 2.6), 0.0);
        assert_eq!(
            p.speed_for_flow_rad_s(0.05, 2.6),
            p.speed_for_flow_rad_s(0.02, 2.6)
        );
        // 130 m cannot be lifted at any admissible speed: saturates at N_R, which gives no flow.
        assert_eq!(p.speed_for_flow_rad_s(0.01, 130.0), p.rated_speed_rad_s);
        assert_eq!(p.flow_m3_s(p.rated_speed_rad_s, 130.0), 0.0);
    }

    #[test]
    fn check_valve_closes_below_threshold_speed_and_against_unliftable_head() {
        let p = table4();
        let threshold = CHECK_VALVE_SPEED_FRACTION * p.rated_speed_rad_s;
        // Tank below the sea surface (negative static head): the line would siphon at any
        // speed, so only the speed threshold keeps it shut.
        assert_eq!(p.flow_m3_s(0.9 * threshold, -0.3), 0.0);
        assert_eq!(p.flow_m3_s(threshold, -0.3), 0.0);
        assert!(p.flow_m3_s(1.1 * threshold, -0.3) > 0.0);
        // At 3 m the shut-off head H0 n^2 must exceed 2.6 m: n = 0.147 is just enough.
        let n_lift = (2.6_f64 / 120.0).sqrt();
        assert_eq!(p.flow_m3_s(0.999 * n_lift * p.rated_speed_rad_s, 2.6), 0.0);
        assert!(p.flow_m3_s(1.001 * n_lift * p.rated_speed_rad_s, 2.6) > 0.0);
        // At 167 m nothing can be lifted even at rated speed (H0 = 120 m).
        assert_eq!(p.flow_m3_s(p.rated_speed_rad_s, 167.0), 0.0);
        assert_eq!(p.flow_m3_s(0.0, 2.6), 0.0);
    }

    #[test]
    fn pitch_raises_the_front_tank() {
        let theta = 12f64.to_radians();
        let h = height_above_origin_m([10.0, 0.0, 0.2], theta, 0.0);
        assert_relative_eq!(
            h,
            10.0 * theta.sin() - 0.2 * theta.cos(),
            max_relative = 1e-12
        );
        assert!(h > 1.8);
        assert_relative_eq!(height_above_origin_m([0.0, 0.0, 0.4], 0.0, 0.0), -0.4);
        // Roll lifts a starboard point (+y) when the right wing goes up (phi < 0).
        assert!(height_above_origin_m([0.0, 1.0, 0.0], 0.0, -0.1) > 0.0);
    }

    /// int_0^h Q(n(t), H) dt / h by the midpoint rule on 100 000 points.
    fn fine_mean_flow(p: &Pump, speed: &dyn Fn(f64) -> f64, h: f64, h_static: f64) -> f64 {
        let n = 100_000;
        (0..n)
            .map(|k| p.flow_m3_s(speed((k as f64 + 0.5) * h / n as f64), h_static))
            .sum::<f64>()
            / n as f64
    }

    #[test]
    fn step_mean_flow_is_exact_across_the_lift_threshold_and_the_cap() {
        let p = table4();
        let n_rated = p.rated_speed_rad_s;
        let h = 0.01;
        let h_static = 2.6;
        // Spin-up from rest to N_R with T = 0.1 s and spin-down: the lift threshold (0.147 N_R)
        // is crossed at 16 ms, the cap (0.325 N_R) at 39 ms; coming down at 112 and 192 ms.
        let up = |t: f64| n_rated * (1.0 - (-t / 0.1).exp());
        let down = |t: f64| n_rated * (-t / 0.1).exp();
        let (mut worst, mut worst_trapezoid): (f64, f64) = (0.0, 0.0);
        let (mut volume_error_m3, mut trapezoid_volume_error_m3, mut volume_m3) = (0.0, 0.0, 0.0);
        for speed in [&up as &dyn Fn(f64) -> f64, &down] {
            for k in 0..30 {
                let t0 = k as f64 * h;
                let shifted = |t: f64| speed(t0 + t);
                let mean = p.mean_flow_m3_s([shifted(0.0), shifted(0.5 * h), shifted(h)], h_static);
                let reference = fine_mean_flow(&p, &shifted, h, h_static);
                let trapezoid =
                    0.5 * (p.flow_m3_s(shifted(0.0), h_static) + p.flow_m3_s(shifted(h), h_static));
                worst = worst.max((mean - reference).abs());
                worst_trapezoid = worst_trapezoid.max((trapezoid - reference).abs());
                volume_error_m3 += (mean - reference) * h;
                trapezoid_volume_error_m3 += (trapezoid - reference) * h;
                volume_m3 += reference * h;
            }
        }
        println!(
            "largest error of a step mean {:.2e} Q_R (trapezoidal rule {:.2e} Q_R); over the \
             spin-up and spin-down {:.2} g of {:.1} kg (trapezoidal rule {:.2} g)",
            worst / p.rated_flow_m3_s,
            worst_trapezoid / p.rated_flow_m3_s,
            volume_error_m3 * 1025e3,
            volume_m3 * 1025.0,
            trapezoid_volume_error_m3 * 1025e3,
        );
        // What remains is the curvature of S(t) within the half steps, 1e-3 of the flow.
        assert!(worst < 5e-3 * p.rated_flow_m3_s, "{worst}");
        assert!(
            volume_error_m3.abs() < 3e-4 * volume_m3,
            "{volume_error_m3}"
        );
        // Whole steps above the cap or below the lift threshold are exact.
        let capped = [0.5, 0.6, 0.7].map(|f| f * n_rated);
        assert_eq!(p.mean_flow_m3_s(capped, h_static), p.rated_flow_m3_s);
        let shut = [0.1, 0.12, 0.14].map(|f| f * n_rated);
        assert_eq!(p.mean_flow_m3_s(shut, h_static), 0.0);
        // Held speed: the operating point itself.
        let held = [0.25 * n_rated; 3];
        assert_relative_eq!(
            p.mean_flow_m3_s(held, h_static),
            p.flow_m3_s(held[0], h_static),
            max_relative = 1e-14
        );
    }

    #[test]
    fn step_mean_flow_closes_the_check_valve_at_its_speed_threshold() {
        // Below sea level the line siphons at any speed above the threshold (1e-3 N_R).
        let p = table4();
        let threshold = CHECK_VALVE_SPEED_FRACTION * p.rated_speed_rad_s;
        let h_static = -0.3;
        let linear = |t: f64| threshold * (0.5 + 100.0 * t);
        let speeds = [linear(0.0), linear(0.005), linear(0.01)];
        let reference = fine_mean_flow(&p, &linear, 0.01, h_static);
        assert_relative_eq!(
            p.mean_flow_m3_s(speeds, h_static),
            reference,
            max_relative = 1e-4
        );
    }
}
