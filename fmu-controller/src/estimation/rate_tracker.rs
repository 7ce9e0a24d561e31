//! A value tracked with its rate: the critically damped alpha-beta filter (gains 2 w T and
//! w^2 T, a double pole at -w), which follows a ramp without lag while it averages the
//! measurement's noise.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RateTracker {
    value: f64,
    rate: f64,
}

impl RateTracker {
    /// At `value`, not moving.
    pub fn new(value: f64) -> Self {
        Self { value, rate: 0.0 }
    }

    /// One sample of `period_s` with the measured value; returns the tracked value.
    pub fn update(&mut self, measured: f64, bandwidth_1_s: f64, period_s: f64) -> f64 {
        let w = bandwidth_1_s;
        self.value += self.rate * period_s;
        let innovation = measured - self.value;
        self.value += 2.0 * w * period_s * innovation;
        self.rate += w * w * period_s * innovation;
        self.value
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn follows_a_ramp_without_lag() {
        // the 15 kg/s release as the load cell sees it: 147 N/s
        let (t, rate) = (0.02, 147.0);
        let mut tracker = RateTracker::new(9773.0);
        let mut value = 0.0;
        for k in 1..=1000 {
            value = tracker.update(9773.0 - rate * t * k as f64, 3.0, t);
        }
        assert!((value - (9773.0 - rate * 20.0)).abs() < 1e-6, "{value}");
        assert!((tracker.rate + rate).abs() < 1e-6);
    }
}
