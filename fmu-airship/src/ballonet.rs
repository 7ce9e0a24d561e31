//! Envelope, helium and ballonet (SPEC 5, the paper's "simplified pressure subsystem").
//!
//! Envelope volume V and helium mass are fixed, and so is the helium volume V_he = V - V_b:
//! the ballonet volume V_b = m_air0 / rho_b(h0) is set once at the reference altitude, and the
//! ballonet air mass then follows the altitude, m_air(h) = rho_b(h) V_b, with the ballonet air
//! at ambient temperature and ambient pressure + overpressure. Buoyancy rho(h) V g acts upward
//! at O_b. The only altitude stiffness of the ship is the resulting lift gradient.

use crate::atmosphere::{isa, Air, MAX_ALTITUDE_M, MIN_ALTITUDE_M};
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ballonet {
    pub envelope_volume_m3: f64,
    pub helium_mass_kg: f64,
    pub overpressure_pa: f64,
    /// Fixed ballonet volume V_b.
    pub ballonet_volume_m3: f64,
}

impl Ballonet {
    /// The ballonet holding `reference_air_mass_kg` at `reference_altitude_m`.
    pub fn new(
        envelope_volume_m3: f64,
        helium_mass_kg: f64,
        reference_air_mass_kg: f64,
        reference_altitude_m: f64,
        overpressure_pa: f64,
    ) -> Self {
        let rho_b0 = isa(reference_altitude_m).gas_density(overpressure_pa).0;
        Ballonet {
            envelope_volume_m3,
            helium_mass_kg,
            overpressure_pa,
            ballonet_volume_m3: reference_air_mass_kg / rho_b0,
        }
    }

    pub fn helium_volume_m3(&self) -> f64 {
        self.envelope_volume_m3 - self.ballonet_volume_m3
    }

    /// Ballonet air mass m_air and its altitude derivative (kg, kg/m).
    #[inline]
    pub fn air_mass_kg(&self, air: &Air) -> (f64, f64) {
        let (rho_b, gradient) = air.gas_density(self.overpressure_pa);
        (rho_b * self.ballonet_volume_m3, gradient * self.ballonet_volume_m3)
    }

    /// Helium + ballonet air: the gas lumped at O_b (counts in mass and CG, not in I_O).
    pub fn gas_mass_kg(&self, air: &Air) -> f64 {
        self.helium_mass_kg + self.air_mass_kg(air).0
    }

    /// Mass of the displaced air rho V (kg); the buoyancy is this times g, upward at O_b.
    #[inline]
    pub fn displaced_air_mass_kg(&self, air: &Air) -> f64 {
        air.density_kg_m3 * self.envelope_volume_m3
    }

    /// Static heaviness (kg, positive = heavy) of a ship whose mass other than the gas is
    /// `non_gas_mass_kg`.
    pub fn static_heaviness_kg(&self, non_gas_mass_kg: f64, altitude_m: f64) -> f64 {
        let air = isa(altitude_m);
        non_gas_mass_kg + self.gas_mass_kg(&air) - self.displaced_air_mass_kg(&air)
    }

    /// d(heaviness)/dh (kg/m): the lift gradient with the sign of a stiffness (positive: the
    /// ship gets heavier as it climbs).
    pub fn heaviness_gradient_kg_m(&self, altitude_m: f64) -> f64 {
        let air = isa(altitude_m);
        self.air_mass_kg(&air).1 - air.density_gradient_kg_m4() * self.envelope_volume_m3
    }

    /// Altitude at which a ship of `non_gas_mass_kg` is neutral, if it is within the
    /// troposphere (the heaviness increases monotonically with altitude).
    pub fn neutral_altitude_m(&self, non_gas_mass_kg: f64) -> Option<f64> {
        let f = |h| self.static_heaviness_kg(non_gas_mass_kg, h);
        let (mut lo, mut hi) = (MIN_ALTITUDE_M, MAX_ALTITUDE_M);
        if f(lo) > 0.0 || f(hi) < 0.0 {
            return None;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if f(mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        Some(0.5 * (lo + hi))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// SPEC 5 numbers.
    fn paper() -> Ballonet {
        Ballonet::new(2383.0, 380.0, 145.0, 50.0, 200.0)
    }
    const STRUCTURE_KG: f64 = 1383.31;
    const CARGO_KG: f64 = 996.581;

    #[test]
    fn heaviness_at_50_m_with_cargo_is_minus_0_33_kg() {
        let h = paper().static_heaviness_kg(STRUCTURE_KG + CARGO_KG, 50.0);
        assert!((h + 0.33).abs() < 0.005, "{h}");
        // and the reference air mass is reproduced
        assert!((paper().air_mass_kg(&isa(50.0)).0 - 145.0).abs() < 1e-12);
    }

    #[test]
    fn neutral_water_without_cargo_at_3_m_and_167_m() {
        let water_at = |h: f64| -paper().static_heaviness_kg(STRUCTURE_KG, h);
        assert!((water_at(3.0) - 1009.40).abs() < 0.005, "{}", water_at(3.0));
        assert!((water_at(167.0) - 965.997).abs() < 0.0005, "{}", water_at(167.0));
        // lift gradient about -0.263 kg/m (that is its value at 167 m; -0.266 at 3 m)
        let gradient = |h: f64| -paper().heaviness_gradient_kg_m(h);
        assert!((gradient(167.0) + 0.263).abs() < 5e-4, "{}", gradient(167.0));
        for h in [3.0, 50.0] {
            assert!((gradient(h) + 0.263).abs() < 0.004, "{} at {h}", gradient(h));
        }
        let mean = (water_at(167.0) - water_at(3.0)) / 164.0;
        assert!((mean + 0.263).abs() < 0.003, "{mean}");
    }

    #[test]
    fn neutral_altitude_with_cargo_is_51_23_m() {
        let h = paper().neutral_altitude_m(STRUCTURE_KG + CARGO_KG).unwrap();
        assert!((h - 51.23).abs() < 0.01, "{h}");
        assert!(paper().neutral_altitude_m(1e6).is_none());
    }

    #[test]
    fn helium_volume_is_fixed_and_positive() {
        let b = paper();
        assert!(b.ballonet_volume_m3 > 100.0 && b.ballonet_volume_m3 < 130.0);
        assert!((b.helium_volume_m3() + b.ballonet_volume_m3 - 2383.0).abs() < 1e-9);
    }
}
