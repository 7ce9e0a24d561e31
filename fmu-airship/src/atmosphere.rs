//! ISA troposphere (SPEC 4 and 5): the atmosphere the buoyancy and aerodynamics see.

use crate::GRAVITY_M_S2;

/// Specific gas constant of dry air (SPEC 4).
pub const R_AIR_J_KG_K: f64 = 287.05;
pub const SEA_LEVEL_TEMPERATURE_K: f64 = 288.15;
pub const SEA_LEVEL_PRESSURE_PA: f64 = 101_325.0;
/// Temperature lapse rate of the troposphere.
pub const LAPSE_RATE_K_M: f64 = 0.0065;
/// The model is the troposphere only: altitudes outside this band are an error of the plant.
pub const MIN_ALTITUDE_M: f64 = -1_000.0;
pub const MAX_ALTITUDE_M: f64 = 11_000.0;

/// Ambient air at one altitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Air {
    pub temperature_k: f64,
    pub pressure_pa: f64,
    pub density_kg_m3: f64,
    /// dT/dh (K/m).
    pub temperature_gradient_k_m: f64,
    /// dp/dh = -rho g (hydrostatic), Pa/m.
    pub pressure_gradient_pa_m: f64,
}

impl Air {
    /// Density of a gas at the ambient temperature and pressure + `overpressure_pa`, and its
    /// altitude derivative (the ballonet air of SPEC 5 uses +200 Pa).
    #[inline]
    pub fn gas_density(&self, overpressure_pa: f64) -> (f64, f64) {
        let per_rt = 1.0 / (R_AIR_J_KG_K * self.temperature_k);
        let density = (self.pressure_pa + overpressure_pa) * per_rt;
        let gradient = (self.pressure_gradient_pa_m - density * R_AIR_J_KG_K * self.temperature_gradient_k_m) * per_rt;
        (density, gradient)
    }

    /// d rho / dh of the ambient air (kg/m^4).
    pub fn density_gradient_kg_m4(&self) -> f64 {
        self.gas_density(0.0).1
    }
}

/// g / (R L): the exponent of the troposphere's pressure law, p2 / p1 = (T2 / T1)^n.
pub const PRESSURE_EXPONENT: f64 = GRAVITY_M_S2 / (R_AIR_J_KG_K * LAPSE_RATE_K_M);

/// ISA troposphere: T = 288.15 - 0.0065 h, p = 101325 (T/288.15)^(g/(R 0.0065)), rho = p/(R T).
pub fn isa(altitude_m: f64) -> Air {
    let temperature_k = temperature_at(altitude_m);
    let pressure_pa = SEA_LEVEL_PRESSURE_PA * (temperature_k / SEA_LEVEL_TEMPERATURE_K).powf(PRESSURE_EXPONENT);
    air_at(temperature_k, pressure_pa)
}

/// Largest |T/T_ref - 1| for which [`isa_near`] uses its series: 4.4 m of altitude.
const SERIES_RANGE: f64 = 1e-4;

/// [`isa`] at `altitude_m` from the air `reference` of a nearby altitude, without the power
/// function: p = p_ref (1 + d)^n with d = T/T_ref - 1 and the binomial series to d^4. Within
/// |d| <= 1e-4 the first term left out, C(n, 5) d^5 = 1.7 d^5, is below 2e-20, so this is
/// `isa` to rounding (the RK4 stages of one internal step are centimetres apart); farther
/// away it is `isa` itself.
#[inline]
pub fn isa_near(reference: &Air, altitude_m: f64) -> Air {
    const N: f64 = PRESSURE_EXPONENT;
    const C2: f64 = (N - 1.0) / 2.0;
    const C3: f64 = (N - 2.0) / 3.0;
    const C4: f64 = (N - 3.0) / 4.0;
    let temperature_k = temperature_at(altitude_m);
    let d = (temperature_k - reference.temperature_k) / reference.temperature_k;
    if d.abs() > SERIES_RANGE {
        return isa(altitude_m);
    }
    let power = 1.0 + N * d * (1.0 + C2 * d * (1.0 + C3 * d * (1.0 + C4 * d)));
    air_at(temperature_k, reference.pressure_pa * power)
}

#[inline]
fn temperature_at(altitude_m: f64) -> f64 {
    SEA_LEVEL_TEMPERATURE_K - LAPSE_RATE_K_M * altitude_m
}

/// The ISA air of temperature and pressure: density from the gas law, hydrostatic pressure gradient.
#[inline]
fn air_at(temperature_k: f64, pressure_pa: f64) -> Air {
    let density_kg_m3 = pressure_pa / (R_AIR_J_KG_K * temperature_k);
    Air {
        temperature_k,
        pressure_pa,
        density_kg_m3,
        temperature_gradient_k_m: -LAPSE_RATE_K_M,
        pressure_gradient_pa_m: -density_kg_m3 * GRAVITY_M_S2,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sea_level_is_the_standard_atmosphere() {
        let air = isa(0.0);
        assert!((air.density_kg_m3 - 1.2250).abs() < 1e-4, "{}", air.density_kg_m3);
        assert_eq!(air.pressure_pa, SEA_LEVEL_PRESSURE_PA);
    }

    #[test]
    fn analytic_gradients_match_finite_differences() {
        for h in [0.0, 3.0, 50.0, 167.0, 5000.0] {
            let d = 1e-3;
            let (a, b) = (isa(h - d), isa(h + d));
            let air = isa(h);
            let dp = (b.pressure_pa - a.pressure_pa) / (2.0 * d);
            assert!((dp - air.pressure_gradient_pa_m).abs() < 1e-6 * dp.abs());
            let drho = (b.density_kg_m3 - a.density_kg_m3) / (2.0 * d);
            assert!((drho - air.density_gradient_kg_m4()).abs() < 1e-6 * drho.abs());
            let rb = |x: &Air| x.gas_density(200.0).0;
            let drb = (rb(&b) - rb(&a)) / (2.0 * d);
            assert!((drb - air.gas_density(200.0).1).abs() < 1e-6 * drb.abs());
        }
    }

    #[test]
    fn near_a_reference_it_is_the_isa_to_rounding() {
        let relative = |a: f64, b: f64| ((a - b) / b).abs();
        for h0 in [-900.0, 0.0, 50.0, 167.0, 5000.0, 10_900.0] {
            let reference = isa(h0);
            // From micrometres to the edge of the series range (4.4 m) and beyond it.
            for dh in [0.0, 1e-6, -3e-4, 0.02, -0.05, 1.0, -4.3, 4.5, 100.0, -250.0] {
                let (near, exact) = (isa_near(&reference, h0 + dh), isa(h0 + dh));
                assert_eq!(near.temperature_k, exact.temperature_k);
                assert!(relative(near.pressure_pa, exact.pressure_pa) < 2e-15, "p at {h0} + {dh}");
                assert!(relative(near.density_kg_m3, exact.density_kg_m3) < 2e-15, "rho at {h0} + {dh}");
            }
        }
    }
}
