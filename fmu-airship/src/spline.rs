//! Cubic-spline interpolation of the aerodynamic table in the total angle of attack.
//!
//! The end conditions come from the symmetry of a body of revolution: a coefficient even in
//! the signed incidence (axial force) has zero slope at 0 and 180 deg, one that is odd (normal
//! force, pitching moment) has zero curvature there. With these, the spline on 0..180 deg is
//! the restriction of the periodic spline through the data reflected to the full circle, so
//! forces stay smooth when the flow passes through the body axis.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum EndCondition {
    /// f'' = 0 at both ends (odd coefficient).
    Natural,
    /// f' = 0 at both ends (even coefficient).
    ZeroSlope,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CubicSpline {
    x: Vec<f64>,
    /// Per interval i, [a, b, c, d] of the cubic a + b t + c t^2 + d t^3 in t = x - x_i.
    cubics: Vec<[f64; 4]>,
    /// (n - 1) / (x_last - x_first): where the interval search starts.
    knots_per_unit: f64,
}

impl CubicSpline {
    /// `x` strictly increasing with at least 3 knots (checked by the table reader).
    pub fn new(x: &[f64], y: &[f64], end: EndCondition) -> Self {
        let n = x.len();
        assert!(n >= 3 && y.len() == n, "spline needs >= 3 knots");
        // Tridiagonal system a_i m_{i-1} + b_i m_i + c_i m_{i+1} = d_i (Thomas algorithm).
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let slope: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
        let (mut a, mut b, mut c, mut d) = (vec![0.0; n], vec![1.0; n], vec![0.0; n], vec![0.0; n]);
        for i in 1..n - 1 {
            a[i] = h[i - 1];
            b[i] = 2.0 * (h[i - 1] + h[i]);
            c[i] = h[i];
            d[i] = 6.0 * (slope[i] - slope[i - 1]);
        }
        if end == EndCondition::ZeroSlope {
            b[0] = 2.0 * h[0];
            c[0] = h[0];
            d[0] = 6.0 * slope[0];
            a[n - 1] = h[n - 2];
            b[n - 1] = 2.0 * h[n - 2];
            d[n - 1] = -6.0 * slope[n - 2];
        }
        for i in 1..n {
            let w = a[i] / b[i - 1];
            b[i] -= w * c[i - 1];
            d[i] -= w * d[i - 1];
        }
        let mut m = vec![0.0; n];
        m[n - 1] = d[n - 1] / b[n - 1];
        for i in (0..n - 1).rev() {
            m[i] = (d[i] - c[i] * m[i + 1]) / b[i];
        }
        // The cubic of each interval from its end values and curvatures, in powers of t (an
        // evaluation is then three multiply-adds and no division).
        let cubics = (0..n - 1)
            .map(|i| {
                let (y0, m0, m1) = (y[i], m[i], m[i + 1]);
                [y0, slope[i] - h[i] * (2.0 * m0 + m1) / 6.0, m0 / 2.0, (m1 - m0) / (6.0 * h[i])]
            })
            .collect();
        let knots_per_unit = (n - 1) as f64 / (x[n - 1] - x[0]);
        CubicSpline { x: x.to_vec(), cubics, knots_per_unit }
    }

    /// Value at `x`, clamped to the knot range. No allocation.
    #[inline]
    pub fn eval(&self, x: f64) -> f64 {
        self.eval_at(&self.locate(x))
    }

    /// Where `x` (clamped to the knot range) lies, for [`CubicSpline::eval_at`] of every
    /// spline on these knots: the table's three coefficients share one search.
    #[inline]
    pub fn locate(&self, x: f64) -> KnotPoint {
        let (interval, x) = self.interval(x);
        KnotPoint { interval, t: x - self.x[interval] }
    }

    /// Value at the point found by [`CubicSpline::locate`] of a spline on the same knots.
    #[inline]
    pub fn eval_at(&self, p: &KnotPoint) -> f64 {
        let [a, b, c, d] = self.cubics[p.interval];
        a + p.t * (b + p.t * (c + p.t * d))
    }

    /// `x` clamped to the knot range and the index i of its interval [x_i, x_(i+1)] (the
    /// last one for the last knot). The search starts where a uniform grid would have `x`
    /// and walks to the interval, so it is exact on any grid and a step or two on the
    /// tables' uniform ones.
    #[inline]
    fn interval(&self, x: f64) -> (usize, f64) {
        let last = self.x.len() - 2;
        let x = x.clamp(self.x[0], self.x[last + 1]);
        let mut i = (((x - self.x[0]) * self.knots_per_unit) as usize).min(last);
        while i > 0 && self.x[i] > x {
            i -= 1;
        }
        while i < last && self.x[i + 1] <= x {
            i += 1;
        }
        (i, x)
    }
}

/// A point on a spline's knots: its interval i and t = x - x_i.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KnotPoint {
    interval: usize,
    t: f64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn grid(n: usize) -> Vec<f64> {
        // deliberately non-uniform
        (0..n).map(|i| PI * ((i as f64) / (n - 1) as f64).powf(1.1)).collect()
    }

    #[test]
    fn interpolates_the_knots_and_keeps_its_end_conditions() {
        let x = grid(12);
        let y: Vec<f64> = x.iter().map(|v| v.cos() + 0.3 * v).collect();
        for end in [EndCondition::Natural, EndCondition::ZeroSlope] {
            let s = CubicSpline::new(&x, &y, end);
            for (xi, yi) in x.iter().zip(&y) {
                assert!((s.eval(*xi) - yi).abs() < 1e-12);
            }
            let e = 1e-6;
            let d0 = (s.eval(x[0] + e) - s.eval(x[0])) / e;
            let dd0 = (s.eval(x[0] + 2.0 * e) - 2.0 * s.eval(x[0] + e) + s.eval(x[0])) / (e * e);
            match end {
                EndCondition::ZeroSlope => assert!(d0.abs() < 1e-4, "{d0}"),
                EndCondition::Natural => assert!(dd0.abs() < 1e-2, "{dd0}"),
            }
        }
    }

    #[test]
    fn the_interval_is_the_binary_search_one_on_any_grid() {
        for x in [grid(12), (0..181).map(|d| f64::to_radians(d as f64)).collect()] {
            let s = CubicSpline::new(&x, &vec![0.0; x.len()], EndCondition::Natural);
            let n = x.len();
            let probes = (0..5000).map(|k| -0.1 + 3.5 * k as f64 / 4999.0).chain(x.iter().copied()).chain([f64::NAN]);
            for p in probes {
                let clamped = p.clamp(x[0], x[n - 1]);
                let expected = x.partition_point(|&k| k <= clamped).clamp(1, n - 1) - 1;
                assert_eq!(s.interval(p).0, expected, "x = {p}");
            }
        }
    }

    #[test]
    fn converges_to_fourth_order_on_a_smooth_even_function() {
        let err = |n: usize| {
            let x = grid(n);
            let y: Vec<f64> = x.iter().map(|v| v.cos()).collect();
            let s = CubicSpline::new(&x, &y, EndCondition::ZeroSlope);
            (0..1000).map(|k| PI * k as f64 / 999.0).map(|t| (s.eval(t) - t.cos()).abs()).fold(0.0, f64::max)
        };
        let ratio = err(20) / err(40);
        assert!(ratio > 12.0, "{ratio}");
    }
}
