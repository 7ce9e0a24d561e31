//! The cargo: a point mass at its attachment point, released on command at a declared rate
//! (SPEC 5). The release is latched: once commanded it runs until the cargo is gone.
//!
//! The released cargo leaves with the velocity of its attachment point (it is set down, not
//! thrown), so it carries its own momentum away: its mass rate adds no thrust, i.e. the cargo
//! does not enter M_R_dot nu (that term would be cancelled exactly by the momentum flux
//! m_c_dot (v + w x r_c)). It enters M_R through the remaining mass only.

use crate::mass_properties::MassProperties;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cargo {
    pub mass_kg: f64,
    pub position_m: [f64; 3],
    pub release_rate_kg_s: f64,
    pub releasing: bool,
}

impl Cargo {
    /// Latches the release command.
    pub fn command(&mut self, release: bool) {
        self.releasing |= release;
    }

    /// Remaining mass `dt` from now.
    #[inline]
    pub fn mass_after(&self, dt: f64) -> f64 {
        if self.releasing {
            (self.mass_kg - self.release_rate_kg_s * dt).max(0.0)
        } else {
            self.mass_kg
        }
    }

    /// dm/dt `dt` from now (kg/s, negative while releasing).
    pub fn mass_rate_after(&self, dt: f64) -> f64 {
        if self.releasing && self.mass_after(dt) > 0.0 {
            -self.release_rate_kg_s
        } else {
            0.0
        }
    }

    pub fn advance(&mut self, dt: f64) {
        self.mass_kg = self.mass_after(dt);
    }

    #[inline]
    pub fn position(&self) -> Vector3<f64> {
        Vector3::from(self.position_m)
    }

    #[inline]
    pub fn mass_properties(&self, mass_kg: f64) -> MassProperties {
        MassProperties::point(mass_kg, self.position())
    }

    /// Load-cell force (N): the force the remaining cargo `mass_kg` exerts on its attachment
    /// along +z_b (positive = tension), m_c (g_b - a_c) . z_b, with the gravity `gravity_b` and
    /// the inertial acceleration `accel_b` of the attachment point, both in body axes.
    pub fn load_cell_force_n(mass_kg: f64, gravity_b: &Vector3<f64>, accel_b: &Vector3<f64>) -> f64 {
        mass_kg * (gravity_b.z - accel_b.z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn release_is_latched_and_runs_at_the_declared_rate() {
        let mut c = Cargo { mass_kg: 100.0, position_m: [0.0, 0.0, 1.0], release_rate_kg_s: 20.0, releasing: false };
        c.advance(1.0);
        assert_eq!(c.mass_kg, 100.0);
        assert_eq!(c.mass_rate_after(0.0), 0.0);
        c.command(true);
        c.command(false);
        assert!(c.releasing);
        c.advance(2.0);
        assert_eq!(c.mass_kg, 60.0);
        assert_eq!(c.mass_rate_after(1.0), -20.0);
        assert_eq!(c.mass_after(10.0), 0.0);
        assert_eq!(c.mass_rate_after(10.0), 0.0);
        let g = Vector3::new(0.0, 0.0, 9.80665);
        assert_eq!(Cargo::load_cell_force_n(60.0, &g, &Vector3::zeros()), 60.0 * 9.80665);
    }
}
