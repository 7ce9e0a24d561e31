//! The intake head the pump model misses, learned from the flow meter.
//!
//! Near its shut-off head the pump's delivery is steep in the head: at the 2.5 L/s of the
//! descent about 6 L/s per metre. The model's head comes from the altitude estimate, which
//! is metres off until the baro bias has converged, so a pump speed computed from it alone
//! either delivers nothing or a burst. Each sample the measured speed and flow say what the
//! head really is ([`HeadEvidence`]); the correction follows that through a low-pass, and
//! while nothing flows it is raised at once to the shut-off bound the running pump proves.
//! Each start approaches the shut-off head from below, so that the delivery rises from zero:
//! the first from a correction below any likely error of the altitude estimate, a restart
//! from a little below the correction learned while the pump last delivered (the altitude
//! estimate's error, which it mostly is, changes slowly).

use serde::{Deserialize, Serialize};

use crate::inverse::HeadEvidence;
use crate::low_pass::low_pass;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct IntakeHeadObserver {
    correction_m: f64,
    /// Water has flowed since the start: the correction is learned.
    learned: bool,
    stopped: bool,
}

impl IntakeHeadObserver {
    /// Before the first start: `first_start_m` (< 0) below the modelled head.
    pub fn new(first_start_m: f64) -> Self {
        Self { correction_m: first_start_m, learned: false, stopped: true }
    }

    /// One sample of a turning pump with the evidence of its measured operating point;
    /// returns the correction.
    pub fn update(&mut self, evidence: HeadEvidence, time_constant_s: f64, limit_m: f64, period_s: f64) -> f64 {
        self.stopped = false;
        self.correction_m = match evidence {
            HeadEvidence::Equals(x) => {
                self.learned = true;
                low_pass(self.correction_m, x, time_constant_s, period_s)
            }
            HeadEvidence::AtLeast(x) => x.max(self.correction_m),
            HeadEvidence::Unusable => self.correction_m,
        }
        .clamp(-limit_m, limit_m);
        self.correction_m
    }

    /// One sample of a stopped pump: the next start begins `restart_margin_m` below the
    /// learned correction (or where the first start would). Returns the correction.
    pub fn stopped(&mut self, first_start_m: f64, restart_margin_m: f64) -> f64 {
        if !self.stopped {
            self.stopped = true;
            self.correction_m =
                if self.learned { self.correction_m - restart_margin_m } else { first_start_m };
        }
        self.correction_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn follows_the_flowing_evidence_and_each_start_comes_from_below() {
        let mut o = IntakeHeadObserver::new(-3.0);
        // a running pump that delivers nothing raises the correction to its bound at once
        assert_eq!(o.update(HeadEvidence::AtLeast(-1.0), 0.5, 20.0, 0.02), -1.0);
        // ... a lower bound moves nothing
        assert_eq!(o.update(HeadEvidence::AtLeast(-40.0), 0.5, 20.0, 0.02), -1.0);
        // stopped before anything flowed: the next start is a first start again
        assert_eq!(o.stopped(-3.0, 0.5), -3.0);
        for _ in 0..1000 {
            o.update(HeadEvidence::Equals(1.5), 0.5, 20.0, 0.02);
        }
        assert!((o.correction_m - 1.5).abs() < 1e-9);
        // stopped after delivering: a little below what it learned, once
        assert!((o.stopped(-3.0, 0.5) - 1.0).abs() < 1e-9);
        assert!((o.stopped(-3.0, 0.5) - 1.0).abs() < 1e-9);
        // a lagging reading teaches nothing
        let held = o.correction_m;
        assert_eq!(o.update(HeadEvidence::Unusable, 0.5, 20.0, 0.02), held);
        // bounded
        assert_eq!(o.update(HeadEvidence::Equals(1e6), 0.0, 20.0, 0.02), 20.0);
    }
}
