//! Mass properties about the fixed body origin O_b and the spatial mass matrix M_R (paper
//! section 2.2, SPEC 5).
//!
//! One type serves both for values (m, first moment s = m r_G, inertia I_O about O_b) and for
//! their time derivatives: M_R and its derivative are the same linear map of (m, s, I_O), so
//! [`MassProperties::spatial_matrix`] of the rates is M_R_dot, including the derivative of the
//! m S(r_G) blocks. For a lumped mass at a fixed point r, `point(mdot, r)` is the rate
//! mdot [[I, -S(r)], [S(r), -S(r)^2]] of SPEC 5.

use nalgebra::{Matrix3, Matrix6, Vector3};
use std::ops::Add;

/// Skew-symmetric cross-product matrix: `skew(r) * x == r.cross(&x)`.
pub fn skew(r: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -r.z, r.y, r.z, 0.0, -r.x, -r.y, r.x, 0.0)
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    pub mass_kg: f64,
    /// s = m r_G (kg m), body axes.
    pub first_moment_kg_m: Vector3<f64>,
    /// Inertia tensor about O_b (kg m^2), body axes.
    pub inertia_kg_m2: Matrix3<f64>,
}

impl MassProperties {
    /// A point mass at `position_m`: inertia m (|r|^2 I - r r^T) = -m S(r)^2 (written in the
    /// first form, which is exactly symmetric in floating point).
    #[inline]
    pub fn point(mass_kg: f64, position_m: Vector3<f64>) -> Self {
        let r = position_m;
        MassProperties {
            mass_kg,
            first_moment_kg_m: mass_kg * r,
            inertia_kg_m2: mass_kg * (Matrix3::identity() * r.norm_squared() - r * r.transpose()),
        }
    }

    /// A rigid body with its own inertia about its CG, moved to O_b (parallel-axis theorem).
    pub fn body(mass_kg: f64, cg_m: Vector3<f64>, inertia_about_cg_kg_m2: Matrix3<f64>) -> Self {
        let mut p = Self::point(mass_kg, cg_m);
        p.inertia_kg_m2 += inertia_about_cg_kg_m2;
        p
    }

    /// r_G = s / m.
    #[inline]
    pub fn cg_m(&self) -> Vector3<f64> {
        self.first_moment_kg_m / self.mass_kg
    }

    /// Values `dt` later when these are the values and `rate` their derivative.
    #[inline]
    pub fn advanced(&self, rate: &MassProperties, dt: f64) -> Self {
        MassProperties {
            mass_kg: self.mass_kg + dt * rate.mass_kg,
            first_moment_kg_m: self.first_moment_kg_m + dt * rate.first_moment_kg_m,
            inertia_kg_m2: self.inertia_kg_m2 + dt * rate.inertia_kg_m2,
        }
    }

    /// The properties of `factor` times the mass (for a point mass: the same point).
    #[inline]
    pub fn scaled(&self, factor: f64) -> Self {
        MassProperties {
            mass_kg: factor * self.mass_kg,
            first_moment_kg_m: factor * self.first_moment_kg_m,
            inertia_kg_m2: factor * self.inertia_kg_m2,
        }
    }

    /// M_R [v; w] = [m v - s x w; s x v + I_O w]: [`MassProperties::spatial_matrix`] applied
    /// without forming it (for the rates, M_R_dot [v; w]).
    #[inline]
    pub fn times(&self, v: &Vector3<f64>, w: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let s = &self.first_moment_kg_m;
        (self.mass_kg * v - s.cross(w), s.cross(v) + self.inertia_kg_m2 * w)
    }

    /// The mass properties whose spatial matrix is `m` (the inverse of
    /// [`MassProperties::spatial_matrix`]: its first element, the first moment from the skew
    /// lower-left block, the lower-right block).
    pub fn from_spatial_matrix(m: &Matrix6<f64>) -> Self {
        MassProperties {
            mass_kg: m[(0, 0)],
            first_moment_kg_m: Vector3::new(m[(5, 1)], m[(3, 2)], m[(4, 0)]),
            inertia_kg_m2: m.fixed_view::<3, 3>(3, 3).into_owned(),
        }
    }

    /// M_R = [[m I, -m S(r_G)], [m S(r_G), I_O]] (paper eq. 3).
    pub fn spatial_matrix(&self) -> Matrix6<f64> {
        let s = skew(&self.first_moment_kg_m);
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() * self.mass_kg));
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-s));
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&s);
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.inertia_kg_m2);
        m
    }
}

impl Add for MassProperties {
    type Output = MassProperties;
    #[inline]
    fn add(self, o: MassProperties) -> MassProperties {
        MassProperties {
            mass_kg: self.mass_kg + o.mass_kg,
            first_moment_kg_m: self.first_moment_kg_m + o.first_moment_kg_m,
            inertia_kg_m2: self.inertia_kg_m2 + o.inertia_kg_m2,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector6;

    const WATER_KG_M3: f64 = 1025.0;
    fn structure() -> MassProperties {
        MassProperties::body(
            1383.31,
            Vector3::new(0.0, 0.0, 0.2),
            Matrix3::from_diagonal(&Vector3::new(1.5e5, 6.28e5, 6.28e5)),
        )
    }
    /// Helium 380 kg + ballonet air, lumped at O_b.
    fn gas(air_kg: f64) -> MassProperties {
        MassProperties::point(380.0 + air_kg, Vector3::zeros())
    }

    #[test]
    fn final_ballast_state_reproduces_the_papers_inertia_and_cg_changes() {
        use crate::{atmosphere::isa, ballonet::Ballonet};
        let ballonet = Ballonet::new(2383.0, 380.0, 145.0, 50.0, 200.0);
        let air = |h: f64| ballonet.air_mass_kg(&isa(h)).0;
        let initial = structure()
            + MassProperties::point(996.581, Vector3::new(0.0, 0.0, 1.0))
            + gas(air(50.0));
        // 965.97 kg of water: middle tank full, the rest split between front and rear.
        let middle = 0.6 * WATER_KG_M3;
        let side = 0.5 * (965.97 - middle);
        let last = structure()
            + MassProperties::point(side, Vector3::new(10.0, 0.0, 0.2))
            + MassProperties::point(middle, Vector3::new(0.0, 0.0, 0.4))
            + MassProperties::point(side, Vector3::new(-10.0, 0.0, 0.2))
            + gas(air(167.0));
        let change = |i: usize| 100.0 * (last.inertia_kg_m2[(i, i)] / initial.inertia_kg_m2[(i, i)] - 1.0);
        assert!((change(0) + 0.59).abs() < 0.005, "Ixx {}", change(0));
        assert!((change(1) - 5.44).abs() < 0.005, "Iyy {}", change(1));
        assert!((change(2) - 5.59).abs() < 0.005, "Izz {}", change(2));
        let dz_mm = 1000.0 * (last.cg_m().z - initial.cg_m().z);
        assert!((dz_mm + 232.0).abs() < 1.0, "z_cg change {dz_mm} mm");
    }

    #[test]
    fn spatial_matrix_is_symmetric_positive_definite() {
        // A deterministic spread of ballast states, including empty and full tanks.
        for k in 0..200 {
            let f = |a: u32| ((k * 7919 + a as usize * 104729) % 1000) as f64 / 1000.0;
            let m = structure()
                + gas(140.0)
                + MassProperties::point(0.3 * WATER_KG_M3 * f(1), Vector3::new(10.0, 0.0, 0.2))
                + MassProperties::point(0.6 * WATER_KG_M3 * f(2), Vector3::new(0.0, 0.0, 0.4))
                + MassProperties::point(0.3 * WATER_KG_M3 * f(3), Vector3::new(-10.0, 0.0, 0.2))
                + MassProperties::point(996.581 * f(4), Vector3::new(0.0, 0.0, 1.0));
            let mr = m.spatial_matrix();
            assert_eq!(mr, mr.transpose());
            let eig = mr.symmetric_eigenvalues();
            assert!(eig.min() > 0.0, "{eig}");
        }
    }

    #[test]
    fn point_rate_is_the_derivative_of_the_spatial_matrix() {
        // d/dt M_R of a point mass growing at a fixed place and of one moving along a path.
        let r = Vector3::new(10.0, -0.5, 0.2);
        let (m0, mdot, dt) = (100.0, 3.0, 1e-6);
        let fd = (MassProperties::point(m0 + mdot * dt, r).spatial_matrix()
            - MassProperties::point(m0 - mdot * dt, r).spatial_matrix())
            / (2.0 * dt);
        let rate = MassProperties::point(mdot, r).spatial_matrix();
        assert!((fd - rate).norm() < 1e-6 * rate.norm());
        let s = skew(&r);
        let expected_lower_right = -mdot * s * s;
        assert!((rate.fixed_view::<3, 3>(3, 3) - expected_lower_right).norm() < 1e-9);
        assert!((rate.fixed_view::<3, 3>(3, 0) - mdot * s).norm() < 1e-12);
    }

    #[test]
    fn times_is_the_spatial_matrix_product_and_the_matrix_gives_back_the_properties() {
        let m = structure() + MassProperties::point(600.0, Vector3::new(-10.0, 0.3, 0.2));
        let (v, w) = (Vector3::new(1.0, -2.0, 0.5), Vector3::new(0.1, 0.3, -0.2));
        let product = m.spatial_matrix() * Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z);
        let (linear, angular) = m.times(&v, &w);
        assert!((linear - product.fixed_rows::<3>(0)).norm() < 1e-12 * product.norm());
        assert!((angular - product.fixed_rows::<3>(3)).norm() < 1e-12 * product.norm());
        assert_eq!(MassProperties::from_spatial_matrix(&m.spatial_matrix()), m);
    }

    #[test]
    fn parallel_axis_theorem() {
        let b = structure();
        assert!((b.inertia_kg_m2[(1, 1)] - (6.28e5 + 1383.31 * 0.04)).abs() < 1e-6);
        assert!((b.inertia_kg_m2[(2, 2)] - 6.28e5).abs() < 1e-9);
        assert!((b.cg_m() - Vector3::new(0.0, 0.0, 0.2)).norm() < 1e-15);
    }
}
