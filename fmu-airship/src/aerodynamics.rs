//! Aerodynamic force and moment about O_b (paper section 2.3, SPEC 5).
//!
//! Static part: from the air-relative velocity v_a = v_b - v_wind,b, the total angle of attack
//! alpha_T = acos(u/V_a) and the cross-flow phase angle phi_aero = atan2(v, w); the table's
//! in-plane coefficients at alpha_T are rotated back through phi_aero:
//!   F = q S_ref [C_Fx, C_Fz sin phi, C_Fz cos phi],  M = q S_ref L_ref C_My [0, cos phi, -sin phi].
//!
//! Damping: the table holds static coefficients only. Pitch and yaw damping come from the
//! fins, whose normal force ([`FinModel`]) is evaluated at their local flow velocity
//! v_a + w x r_fin; the part the table already holds (the same force at v_a) is subtracted,
//! so the increment is zero without rotation and nothing is counted twice. This damps also at
//! zero airspeed (the fins' cross-flow drag), where the ship swings as a pendulum. Roll
//! damping and the hull's own rotary damping are not modelled.

use crate::aero_table::{AeroTable, FinModel};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Below this airspeed the static part is zero (alpha_T undefined).
const MIN_AIRSPEED_M_S: f64 = 1e-9;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Aerodynamics {
    pub table: AeroTable,
    /// S_ref including the study's area scale factor.
    pub reference_area_m2: f64,
    pub reference_length_m: f64,
    /// Fin model for the damping increment (area scaled like S_ref).
    pub fins: FinModel,
}

/// Aerodynamic loads in body axes about O_b, with the flow angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AeroLoads {
    pub force_n: Vector3<f64>,
    pub moment_n_m: Vector3<f64>,
    pub airspeed_m_s: f64,
    pub flow: FlowAngle,
}

/// The total angle of attack alpha_T with its cosine u/V_a and sine |v_c|/V_a.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlowAngle {
    pub alpha_rad: f64,
    pub cos: f64,
    pub sin: f64,
}

/// Largest |sin(alpha_T - alpha_near)| for which [`FlowAngle::new`] uses its series.
const SERIES_RANGE: f64 = 2e-3;

impl FlowAngle {
    /// Axial flow, also the angle taken without airspeed.
    pub const AXIAL: FlowAngle = FlowAngle { alpha_rad: 0.0, cos: 1.0, sin: 0.0 };

    /// alpha_T = acos(cos) with `sin` >= 0. With the angle of a nearby flow `near` (the RK4
    /// stages of one step) it is found without the acos: sin(alpha_T - alpha_near) =
    /// sin cos_near - cos sin_near = z, and for |z| <= 2e-3 (with the difference's cosine
    /// positive) asin z by its series to z^7, whose first term left out, 35/1152 z^9, is
    /// below 2e-26: the same angle to rounding.
    #[inline]
    pub fn new(cos: f64, sin: f64, near: Option<&FlowAngle>) -> Self {
        if let Some(r) = near {
            let z = sin * r.cos - cos * r.sin;
            if z.abs() <= SERIES_RANGE && cos * r.cos + sin * r.sin > 0.0 {
                let z2 = z * z;
                let asin = z * (1.0 + z2 * (1.0 / 6.0 + z2 * (3.0 / 40.0 + z2 * (5.0 / 112.0))));
                return FlowAngle { alpha_rad: r.alpha_rad + asin, cos, sin };
            }
        }
        FlowAngle { alpha_rad: cos.clamp(-1.0, 1.0).acos(), cos, sin }
    }
}

impl Aerodynamics {
    /// `area_scale` multiplies S_ref and the fin area (the dispersion study's "aerodynamic
    /// reference area"), i.e. the whole aerodynamic wrench.
    pub fn new(table: AeroTable, reference_area_m2: f64, reference_length_m: f64, fins: FinModel, area_scale: f64) -> Self {
        let mut fins = fins;
        fins.area_m2 *= area_scale;
        Aerodynamics { table, reference_area_m2: reference_area_m2 * area_scale, reference_length_m, fins }
    }

    /// Loads for air of `density_kg_m3`, air-relative body velocity `v_air_b` and body rates
    /// `w_b`; `near` is the flow angle of a nearby state, if known (see [`FlowAngle::new`]).
    #[inline]
    pub fn loads(
        &self,
        density_kg_m3: f64,
        v_air_b: &Vector3<f64>,
        w_b: &Vector3<f64>,
        near: Option<&FlowAngle>,
    ) -> AeroLoads {
        let airspeed = v_air_b.norm();
        let (mut force, mut moment) = (Vector3::zeros(), Vector3::zeros());
        let mut flow = FlowAngle::AXIAL;
        if airspeed > MIN_AIRSPEED_M_S {
            // sin and cos of phi = atan2(v, w) from the cross-flow itself; without cross-flow
            // (axial flow, where C_Fz = C_My = 0) phi = 0.
            let crossflow = (v_air_b.y * v_air_b.y + v_air_b.z * v_air_b.z).sqrt();
            let per_airspeed = 1.0 / airspeed;
            flow = FlowAngle::new(v_air_b.x * per_airspeed, crossflow * per_airspeed, near);
            let (s, c) = if crossflow > 0.0 {
                let per_crossflow = 1.0 / crossflow;
                (v_air_b.y * per_crossflow, v_air_b.z * per_crossflow)
            } else {
                (0.0, 1.0)
            };
            let [cx, cz, cm] = self.table.coefficients(flow.alpha_rad);
            let qs = 0.5 * density_kg_m3 * airspeed * airspeed * self.reference_area_m2;
            force = qs * Vector3::new(cx, cz * s, cz * c);
            moment = qs * self.reference_length_m * cm * Vector3::new(0.0, c, -s);
        }
        // The fins sit on the body axis at x_f: w x r_fin = (0, w_z x_f, -w_y x_f), and the
        // moment of a force F there is (0, -x_f F_z, x_f F_y).
        let x_f = self.fins.position_x_m;
        let v_fin = v_air_b + Vector3::new(0.0, w_b.z * x_f, -w_b.y * x_f);
        let damping = self.fins.normal_force_n(density_kg_m3, &v_fin) - self.fins.normal_force_n(density_kg_m3, v_air_b);
        force += damping;
        moment += Vector3::new(0.0, -x_f * damping.z, x_f * damping.y);
        AeroLoads { force_n: force, moment_n_m: moment, airspeed_m_s: airspeed, flow }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero_table::SemiEmpiricalModel;
    use nalgebra::{Rotation3, Vector3};
    use std::f64::consts::PI;

    fn aero() -> Aerodynamics {
        let m = SemiEmpiricalModel::default();
        Aerodynamics::new(AeroTable::default_table(), 180.0, 34.6, m.fins, 1.0)
    }

    #[test]
    fn pitch_plane_loads_are_the_table_values() {
        let a = aero();
        let alpha = 12f64.to_radians();
        let v = 5.0 * Vector3::new(alpha.cos(), 0.0, alpha.sin());
        let l = a.loads(1.2, &v, &Vector3::zeros(), None);
        let [cx, cz, cm] = a.table.coefficients(alpha);
        let q = 0.5 * 1.2 * 25.0;
        assert!((l.force_n - q * 180.0 * Vector3::new(cx, 0.0, cz)).norm() < 1e-9);
        assert!((l.moment_n_m - q * 180.0 * 34.6 * Vector3::new(0.0, cm, 0.0)).norm() < 1e-9);
        assert!((l.flow.alpha_rad - alpha).abs() < 1e-12);
    }

    #[test]
    fn loads_turn_with_the_flow_about_the_body_axis() {
        // Axisymmetry: rotating the air velocity and rates about x_b rotates force and moment.
        let a = aero();
        let v = Vector3::new(3.0, 0.4, 1.1);
        let w = Vector3::new(0.0, 0.02, -0.01);
        let base = a.loads(1.2, &v, &w, None);
        for deg in [30.0, 90.0, 135.0, 250.0] {
            let r = Rotation3::from_axis_angle(&Vector3::x_axis(), f64::to_radians(deg));
            let l = a.loads(1.2, &(r * v), &(r * w), None);
            assert!((l.force_n - r * base.force_n).norm() < 1e-9 * base.force_n.norm());
            assert!((l.moment_n_m - r * base.moment_n_m).norm() < 1e-9 * base.moment_n_m.norm());
        }
        // pure sideslip to starboard: the side force opposes it
        let side = a.loads(1.2, &Vector3::new(0.0, 2.0, 0.0), &Vector3::zeros(), None);
        assert!(side.force_n.y < 0.0 && side.force_n.z.abs() < 1e-12);
    }

    #[test]
    fn fin_damping_opposes_rotation_even_in_still_air() {
        let a = aero();
        for w in [Vector3::new(0.0, 0.05, 0.0), Vector3::new(0.0, 0.0, -0.08), Vector3::new(0.0, -0.03, 0.02)] {
            for v in [Vector3::zeros(), Vector3::new(4.0, 0.0, 0.3)] {
                let with = a.loads(1.2, &v, &w, None).moment_n_m;
                let without = a.loads(1.2, &v, &Vector3::zeros(), None).moment_n_m;
                assert!((with - without).dot(&w) < 0.0, "no damping for w = {w}, v = {v}");
            }
        }
        assert_eq!(a.loads(1.2, &Vector3::zeros(), &Vector3::zeros(), None).force_n, Vector3::zeros());
    }

    #[test]
    fn the_angle_from_a_nearby_flow_is_the_acos_to_rounding() {
        let exact = |alpha: f64| FlowAngle::new(alpha.cos(), alpha.sin(), None);
        let mut worst: f64 = 0.0;
        for i in 0..=2000 {
            let alpha0 = 0.02 + 3.1 * i as f64 / 2000.0;
            let near = exact(alpha0);
            for delta in [0.0, 1e-9, -2e-6, 3e-4, -1.5e-3, 1.99e-3] {
                let (sin, cos) = (alpha0 + delta).sin_cos();
                let (a, b) = (FlowAngle::new(cos, sin, Some(&near)), exact(alpha0 + delta));
                // acos itself is good to 1 ulp of cos over sin alpha.
                worst = worst.max((a.alpha_rad - b.alpha_rad).abs() * (alpha0 + delta).sin());
            }
        }
        assert!(worst < 1e-15, "{worst:e}");
        // Far, or with the flow reversed (small sine of the difference, negative cosine): acos.
        let near = exact(1e-3);
        for alpha in [0.5, PI - 1e-3] {
            assert_eq!(FlowAngle::new(alpha.cos(), alpha.sin(), Some(&near)), exact(alpha));
        }
    }

    #[test]
    fn area_scale_scales_the_wrench() {
        let m = SemiEmpiricalModel::default();
        let b = Aerodynamics::new(AeroTable::default_table(), 180.0, 34.6, m.fins, 1.05);
        let (v, w) = (Vector3::new(3.0, 0.4, 1.1), Vector3::new(0.0, 0.02, -0.01));
        let (l0, l1) = (aero().loads(1.2, &v, &w, None), b.loads(1.2, &v, &w, None));
        assert!((l1.force_n - 1.05 * l0.force_n).norm() < 1e-9);
        assert!((l1.moment_n_m - 1.05 * l0.moment_n_m).norm() < 1e-8);
    }
}
