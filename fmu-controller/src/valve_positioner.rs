//! A valve positioner's deadband: the opening it is sent moves only when the request has
//! left the band around it, so that noise on a modulated request does not cycle the valve.

use serde::{Deserialize, Serialize};

/// The opening sent to one valve (0..1), held while the requested opening stays within
/// `deadband` of it and dragged along at the band's edge beyond that (a backlash, or play,
/// operator). A request to shut shuts it. The opening reverses only after the request has
/// reversed by more than twice the band.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ValvePositioner {
    deadband: f64,
    opening: f64,
}

impl ValvePositioner {
    /// A shut valve whose positioner ignores request changes within `deadband` (of the stroke).
    pub fn new(deadband: f64) -> Self {
        Self { deadband, opening: 0.0 }
    }

    /// The opening to send for the `requested` one.
    pub fn command(&mut self, requested: f64) -> f64 {
        self.opening = if requested <= 0.0 {
            0.0
        } else {
            self.opening.clamp(requested - self.deadband, requested + self.deadband)
        };
        self.opening
    }

    /// Shuts the valve.
    pub fn shut(&mut self) {
        self.opening = 0.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn holds_within_the_band_follows_beyond_it_and_shuts_on_request() {
        let mut v = ValvePositioner::new(0.005);
        assert_eq!(v.command(0.02), 0.015);
        // wiggles of the request within the band leave the opening where it is
        for requested in [0.019, 0.011, 0.02, 0.016] {
            assert_eq!(v.command(requested), 0.015);
        }
        // beyond it, the opening is dragged at the band's edge
        assert!((v.command(0.03) - 0.025).abs() < 1e-15);
        assert!((v.command(0.01) - 0.015).abs() < 1e-15);
        assert_eq!(v.command(0.0), 0.0);
        assert_eq!(v.command(0.004), 0.0);
        v.command(0.5);
        v.shut();
        assert_eq!(v.command(0.004), 0.0);
    }

    #[test]
    fn a_noisy_ramp_moves_one_way() {
        // a request rising from 0.01 at 1e-4 per sample with +-3e-3 of alternating noise: the opening
        // never moves back
        let mut v = ValvePositioner::new(0.005);
        let mut previous = 0.0;
        for k in 0..1000 {
            let requested = 0.01 + 1e-4 * k as f64 + if k % 2 == 0 { 3e-3 } else { -3e-3 };
            let opening = v.command(requested);
            assert!(opening >= previous, "sample {k}: {opening} < {previous}");
            previous = opening;
        }
        assert!(previous > 0.09);
    }
}
