//! Drain valves: the orifice law Q = C_d A_v tau sqrt(2 g h), h = V / A_w (paper section 2.5,
//! SPEC section 6), and its inverse the controller uses to turn a flow into a valve opening.

use serde::{Deserialize, Serialize};

/// One tank's drain valve discharging to the atmosphere through the tank floor.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Drain {
    pub discharge_coefficient: f64,
    /// Fully open valve area A_v.
    pub valve_area_m2: f64,
    /// Tank floor area A_w: the level is h = V / A_w.
    pub tank_floor_area_m2: f64,
}

impl Drain {
    /// Water depth above the valve.
    pub fn level_m(&self, volume_m3: f64) -> f64 {
        volume_m3.max(0.0) / self.tank_floor_area_m2
    }

    /// Jet speed relative to the hull, v_rel = sqrt(2 g h) (the velocity term of the orifice law).
    pub fn jet_speed_m_s(&self, volume_m3: f64) -> f64 {
        (2.0 * crate::G * self.level_m(volume_m3)).sqrt()
    }

    /// sqrt(2 g / A_w): the jet speed is this times sqrt(V).
    pub fn jet_speed_per_root_volume(&self) -> f64 {
        (2.0 * crate::G / self.tank_floor_area_m2).sqrt()
    }

    /// Outflow through the valve at opening `tau` in [0, 1].
    pub fn flow_m3_s(&self, opening: f64, volume_m3: f64) -> f64 {
        self.discharge_coefficient * self.valve_area_m2 * opening * self.jet_speed_m_s(volume_m3)
    }

    /// kappa in Q = kappa sqrt(V): C_d A_v tau sqrt(2 g / A_w). With it the tank obeys
    /// dV/dt = q_in - kappa sqrt(V), whose drain-only solution is linear in sqrt(V).
    pub fn torricelli_coefficient(&self, opening: f64) -> f64 {
        self.coefficient(opening, self.jet_speed_per_root_volume())
    }

    /// [`Drain::torricelli_coefficient`] of three openings, the square root taken once.
    pub fn torricelli_coefficients(&self, openings: [f64; 3]) -> [f64; 3] {
        let root = self.jet_speed_per_root_volume();
        openings.map(|opening| self.coefficient(opening, root))
    }

    fn coefficient(&self, opening: f64, root: f64) -> f64 {
        self.discharge_coefficient * self.valve_area_m2 * opening * root
    }

    /// Opening that drains `flow_m3_s` at the present volume: the inverse of
    /// [`Drain::flow_m3_s`], tau = Q / (C_d A_v sqrt(2 g h)).
    ///
    /// Saturating to [0, 1]: a request <= 0 gives 0, a request above the fully open flow
    /// (always the case for an empty tank) gives 1.
    pub fn opening_for_flow(&self, flow_m3_s: f64, volume_m3: f64) -> f64 {
        if flow_m3_s.is_nan() || flow_m3_s <= 0.0 {
            return 0.0;
        }
        let full_open_m3_s = self.flow_m3_s(1.0, volume_m3);
        if flow_m3_s >= full_open_m3_s {
            return 1.0;
        }
        flow_m3_s / full_open_m3_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn table4() -> Drain {
        Drain {
            discharge_coefficient: 0.62,
            valve_area_m2: 0.012,
            tank_floor_area_m2: 0.5,
        }
    }

    #[test]
    fn orifice_law_for_a_full_side_tank() {
        let d = table4();
        // 0.3 m^3 over 0.5 m^2: h = 0.6 m, Q = 0.62 * 0.012 * sqrt(2 g 0.6) = 0.0255225 m^3/s.
        assert_relative_eq!(d.level_m(0.3), 0.6, max_relative = 1e-12);
        let q = d.flow_m3_s(1.0, 0.3);
        assert!((q - 0.0255225).abs() < 1e-7, "{q}");
        assert_relative_eq!(d.flow_m3_s(0.25, 0.3), 0.25 * q, max_relative = 1e-12);
        assert_relative_eq!(
            d.torricelli_coefficient(0.7) * 0.3f64.sqrt(),
            d.flow_m3_s(0.7, 0.3),
            max_relative = 1e-12
        );
        assert_eq!(d.flow_m3_s(1.0, 0.0), 0.0);
    }

    #[test]
    fn opening_for_flow_inverts_the_orifice_law_and_saturates() {
        let d = table4();
        for v in [0.01, 0.15, 0.3, 0.6] {
            for tau in [0.01, 0.3, 0.999] {
                let q = d.flow_m3_s(tau, v);
                assert_relative_eq!(d.opening_for_flow(q, v), tau, max_relative = 1e-12);
            }
        }
        assert_eq!(d.opening_for_flow(0.0, 0.3), 0.0);
        assert_eq!(d.opening_for_flow(-0.01, 0.3), 0.0);
        assert_eq!(d.opening_for_flow(0.1, 0.3), 1.0);
        assert_eq!(d.opening_for_flow(1e-6, 0.0), 1.0);
    }
}
