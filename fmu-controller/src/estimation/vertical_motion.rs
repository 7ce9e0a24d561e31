//! Altitude and climb rate from the barometer and the vertical accelerometer.
//!
//! The GNSS climb rate is 0.08 m/s (1 sigma) per 5 Hz fix, as much as the speed band in which
//! the hover is declared and a third of the descent's speed near the hover: fed to the
//! descent PD (Kp 0.8) it is 0.06 m/s^2 of noise against the loop's 0.02 m/s^2 bound, and the
//! pump started on noise. A complementary filter of the three states [h, v, b_a] runs on the
//! accelerometer, h' = v, v' = a_meas - b_a, and is pulled towards the barometric altitude y
//! (as read: the estimator removes the baro's bias afterwards, so that its convergence is no
//! climb rate): h' += k1 e, v' += k2 e, b_a' = -k3 e with e = y - h. Its error
//! dynamics s^3 + k1 s^2 + k2 s + k3 = 0 are placed at a triple pole -w:
//! k1 = 3 w, k2 = 3 w^2, k3 = w^3. Below w the climb rate is the baro's derivative, above it
//! the integrated accelerometer; the accelerometer's bias (1 mg turn-on) is the third state.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct VerticalMotionFilter {
    bandwidth_1_s: f64,
    altitude_m: f64,
    climb_rate_m_s: f64,
    accelerometer_bias_m_s2: f64,
}

impl VerticalMotionFilter {
    /// A filter at rest at `altitude_m` and `climb_rate_m_s`, accelerometer bias unknown (0).
    pub fn new(bandwidth_1_s: f64, altitude_m: f64, climb_rate_m_s: f64) -> Self {
        Self { bandwidth_1_s, altitude_m, climb_rate_m_s, accelerometer_bias_m_s2: 0.0 }
    }

    /// One sample of `period_s` with the measured vertical acceleration (up positive,
    /// gravity removed) and the barometric altitude. Returns (h, dh/dt).
    pub fn update(&mut self, acceleration_m_s2: f64, altitude_m: f64, period_s: f64) -> (f64, f64) {
        let w = self.bandwidth_1_s;
        let (k1, k2, k3) = (3.0 * w, 3.0 * w * w, w * w * w);
        let t = period_s;
        let a = acceleration_m_s2 - self.accelerometer_bias_m_s2;
        self.altitude_m += self.climb_rate_m_s * t + 0.5 * a * t * t;
        self.climb_rate_m_s += a * t;
        let e = altitude_m - self.altitude_m;
        self.altitude_m += k1 * t * e;
        self.climb_rate_m_s += k2 * t * e;
        self.accelerometer_bias_m_s2 -= k3 * t * e;
        (self.altitude_m, self.climb_rate_m_s)
    }

    /// The measured vertical acceleration less the learned accelerometer bias (m/s^2).
    pub fn corrected_acceleration_m_s2(&self, acceleration_m_s2: f64) -> f64 {
        acceleration_m_s2 - self.accelerometer_bias_m_s2
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tracks_a_climb_and_learns_the_accelerometer_bias() {
        // a ship climbing at 0.5 m/s from 100 m, accelerometer biased by 1 mg
        let t = 0.02;
        let bias = 9.80665e-3;
        let mut f = VerticalMotionFilter::new(0.3, 100.0, 0.0);
        let mut out = (0.0, 0.0);
        for k in 1..=10_000 {
            let h = 100.0 + 0.5 * k as f64 * t;
            out = f.update(bias, h, t);
        }
        assert!((out.1 - 0.5).abs() < 1e-6, "{out:?}");
        assert!((out.0 - (100.0 + 0.5 * 200.0)).abs() < 1e-6, "{out:?}");
        assert!((f.accelerometer_bias_m_s2 - bias).abs() < 1e-8);
    }

    #[test]
    fn the_climb_rate_averages_the_baro_noise_down() {
        // at rest, baro white noise 0.2 m per 50 Hz sample: the climb rate stays within a
        // few mm/s (the GNSS gives 0.08 m/s per fix)
        let t = 0.02;
        let mut f = VerticalMotionFilter::new(0.3, 0.0, 0.0);
        let mut state = 12345u64;
        let mut gaussian = || {
            // sum of 12 uniforms - 6: unit variance
            (0..12)
                .map(|_| {
                    state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                    (state >> 11) as f64 / (1u64 << 53) as f64
                })
                .sum::<f64>()
                - 6.0
        };
        let (mut sum2, mut n) = (0.0, 0.0);
        for k in 0..200_000 {
            let (_, v) = f.update(0.0, 0.2 * gaussian(), t);
            if k > 5_000 {
                sum2 += v * v;
                n += 1.0;
            }
        }
        let rms = (sum2 / n).sqrt();
        assert!(rms < 0.01, "climb-rate RMS {rms} m/s");
    }
}
