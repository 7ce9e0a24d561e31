//! Added mass and inertia of the air moved with the hull (paper eqs. 6, 7, 23, 24; SPEC 5).
//!
//! M_A = diag(M_add, I_add), M_add = rho_A V diag(k1, k2, k2), I_add = rho_A V diag(0, l2, l2).
//! The acceleration part M_A nu_dot is on the left-hand side of eq. 3 once; the remaining
//! convective and wind-acceleration wrench W_A,c (eq. 7) is on the right. Together they are
//! Kirchhoff's equations for a body in an ideal fluid, so the fluid impulse M_A nu is exchanged
//! with the body without loss (see the conservation test of the airship).

use nalgebra::{Matrix6, Vector3, Vector6};
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AddedMass {
    /// Diagonal of M_add (kg).
    pub translation_kg: [f64; 3],
    /// Diagonal of I_add (kg m^2).
    pub rotation_kg_m2: [f64; 3],
}

impl AddedMass {
    pub fn from_coefficients(density_kg_m3: f64, volume_m3: f64, k1: f64, k2: f64, l2_m2: f64) -> Self {
        let m = density_kg_m3 * volume_m3;
        AddedMass { translation_kg: [m * k1, m * k2, m * k2], rotation_kg_m2: [0.0, m * l2_m2, m * l2_m2] }
    }

    /// M_A (6x6, block diagonal).
    pub fn matrix(&self) -> Matrix6<f64> {
        let t = self.translation_kg;
        let r = self.rotation_kg_m2;
        Matrix6::from_diagonal(&Vector6::new(t[0], t[1], t[2], r[0], r[1], r[2]))
    }

    /// W_A,c of eq. 7 with the body-frame wind `wind_b` (constant in the earth frame, so its
    /// body-frame derivative is -w x v_w):
    ///   F = -w x (M_add v_r) + M_add dv_w/dt,   M = -v_r x (M_add v_r) - w x (I_add w),
    /// with v_r = v - v_w. Eq. 7 writes the Munk term with v_b; with wind we use the
    /// air-relative velocity (Fossen's C_A(nu_r)), which is what makes the force part of eq. 7
    /// Galilean invariant too. Without wind both are the same.
    #[inline]
    pub fn convective_wrench(&self, v_b: &Vector3<f64>, w_b: &Vector3<f64>, wind_b: &Vector3<f64>) -> Vector6<f64> {
        let m = Vector3::from(self.translation_kg);
        let i = Vector3::from(self.rotation_kg_m2);
        let v_r = v_b - wind_b;
        let mut force = -w_b.cross(&m.component_mul(&v_r));
        if *wind_b != Vector3::zeros() {
            let wind_rate = -w_b.cross(wind_b);
            force += m.component_mul(&wind_rate);
        }
        let moment = -v_r.cross(&m.component_mul(&v_r)) - w_b.cross(&i.component_mul(w_b));
        Vector6::new(force.x, force.y, force.z, moment.x, moment.y, moment.z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper() -> AddedMass {
        AddedMass::from_coefficients(0.089, 2383.0, 0.10, 0.87, 0.61)
    }

    #[test]
    fn paper_values() {
        let a = paper();
        assert!((a.translation_kg[0] - 21.2087).abs() < 1e-4);
        assert!((a.translation_kg[2] - 184.5157).abs() < 1e-4);
        assert!((a.rotation_kg_m2[1] - 129.3731).abs() < 1e-4);
        assert_eq!(a.rotation_kg_m2[0], 0.0);
    }

    #[test]
    fn convective_wrench_does_no_work_in_still_air() {
        // Kirchhoff: nu . W_A,c = 0, the fluid kinetic energy 1/2 nu^T M_A nu is conserved
        // by the convective terms.
        let a = paper();
        for k in 0..50 {
            let f = |j: i32| ((k * 31 + j * 17) % 23) as f64 / 7.0 - 1.5;
            let v = Vector3::new(f(1), f(2), f(3));
            let w = Vector3::new(f(4), f(5), f(6)) * 0.1;
            let wr = a.convective_wrench(&v, &w, &Vector3::zeros());
            let nu = Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z);
            assert!(nu.dot(&wr).abs() < 1e-12 * (1.0 + wr.norm()));
        }
    }

    #[test]
    fn drifting_with_the_wind_gives_no_wrench() {
        let wind = Vector3::new(3.0, -2.0, 0.5);
        let wr = paper().convective_wrench(&wind, &Vector3::zeros(), &wind);
        assert_eq!(wr, Vector6::zeros());
    }
}
