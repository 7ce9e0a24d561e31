//! Newton-Euler balance about the fixed body origin O_b (paper eq. 3, SPEC 5) and attitude
//! kinematics.
//!
//!   (M_R + M_A) nu_dot + C_R(nu) nu + M_R_dot nu = W
//!
//! with nu = [v_b; w_b] and W every wrench on the right-hand side (external, exchange and the
//! added-mass wrench W_A,c). The attitude is a unit quaternion body -> NED,
//! A_bg = Rz(psi) Ry(theta) Rx(phi) (SPEC 4); Euler angles are derived for output only.

use nalgebra::{Matrix3, Matrix6, Quaternion, Rotation3, UnitQuaternion, Vector3, Vector6};

use crate::added_mass::AddedMass;
use crate::mass_properties::MassProperties;
use crate::spd_solve::solve_mass_matrix;

/// Rigid-body Coriolis/centripetal matrix for a body-fixed origin that is not the CG
/// (Fossen 2021, Thm 3.2): C = [[0, -S(M11 v + M12 w)], [-S(M11 v + M12 w), -S(M21 v + M22 w)]].
/// The plant uses its product with nu, [`coriolis_wrench`]; the matrix states the theorem for
/// the tests.
#[cfg(test)]
pub fn coriolis_matrix(m_r: &Matrix6<f64>, nu: &Vector6<f64>) -> Matrix6<f64> {
    use crate::mass_properties::skew;
    let impulse = m_r * nu;
    let p = skew(&impulse.fixed_rows::<3>(0).into_owned());
    let h = skew(&impulse.fixed_rows::<3>(3).into_owned());
    let mut c = Matrix6::zeros();
    c.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-p));
    c.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-p));
    c.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-h));
    c
}

/// C_R(nu) nu without forming C: with the impulse [p; h] = M_R nu it is
/// (w x p, v x p + w x h), the rate of the impulse seen in the rotating body frame.
#[inline]
pub fn coriolis_wrench(
    p: &Vector3<f64>,
    h: &Vector3<f64>,
    v: &Vector3<f64>,
    w: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    (w.cross(p), v.cross(p) + w.cross(h))
}

/// nu_dot from eq. 3 with M_R and M_R_dot given by the mass properties they are made of
/// (`mass`, and `rate` the same linear map of the rates) and the diagonal added mass, or
/// `None` when M_R + M_A is not positive definite. No 6x6 matrix is formed.
#[inline]
pub fn acceleration_of(
    mass: &MassProperties,
    added: &AddedMass,
    rate: &MassProperties,
    nu: &Vector6<f64>,
    wrench: &Vector6<f64>,
) -> Option<Vector6<f64>> {
    let (v, w) = (nu.fixed_rows::<3>(0).into_owned(), nu.fixed_rows::<3>(3).into_owned());
    let (p, h) = mass.times(&v, &w);
    let (coriolis_force, coriolis_moment) = coriolis_wrench(&p, &h, &v, &w);
    let (rate_force, rate_moment) = rate.times(&v, &w);
    let force = wrench.fixed_rows::<3>(0) - coriolis_force - rate_force;
    let moment = wrench.fixed_rows::<3>(3) - coriolis_moment - rate_moment;
    let [t1, t2, t3] = added.translation_kg;
    let a = Vector3::new(mass.mass_kg + t1, mass.mass_kg + t2, mass.mass_kg + t3);
    let mut j = mass.inertia_kg_m2;
    for (k, i_add) in added.rotation_kg_m2.into_iter().enumerate() {
        j[(k, k)] += i_add;
    }
    let rhs = Vector6::new(force.x, force.y, force.z, moment.x, moment.y, moment.z);
    solve_mass_matrix(&a, &mass.first_moment_kg_m, &j, &rhs)
}

/// [`acceleration_of`] with M_R and M_R_dot as spatial matrices
/// (`MassProperties::spatial_matrix`) and M_A as a diagonal matrix.
pub fn acceleration(
    m_r: &Matrix6<f64>,
    m_a: &Matrix6<f64>,
    m_r_dot: &Matrix6<f64>,
    nu: &Vector6<f64>,
    wrench: &Vector6<f64>,
) -> Option<Vector6<f64>> {
    let added = AddedMass {
        translation_kg: [m_a[(0, 0)], m_a[(1, 1)], m_a[(2, 2)]],
        rotation_kg_m2: [m_a[(3, 3)], m_a[(4, 4)], m_a[(5, 5)]],
    };
    let (mass, rate) = (MassProperties::from_spatial_matrix(m_r), MassProperties::from_spatial_matrix(m_r_dot));
    acceleration_of(&mass, &added, &rate, nu, wrench)
}

/// q_dot = 1/2 q (x) (0, w_b) for the body -> NED quaternion.
#[inline]
pub fn quaternion_rate(q: &Quaternion<f64>, w_b: &Vector3<f64>) -> Quaternion<f64> {
    // The product with the pure quaternion (0, w): (-q_v . w, q_w w + q_v x w).
    let q_v = q.imag();
    Quaternion::from_parts(-0.5 * q_v.dot(w_b), 0.5 * (q.w * w_b + q_v.cross(w_b)))
}

/// Attitude from yaw-pitch-roll: Rz(psi) Ry(theta) Rx(phi).
pub fn attitude_from_euler(roll_rad: f64, pitch_rad: f64, yaw_rad: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(roll_rad, pitch_rad, yaw_rad)
}

/// (roll, pitch, yaw) of an attitude. From A_bg = Rz Ry Rx: pitch = -asin(a_31),
/// roll = atan2(a_32, a_33), yaw = atan2(a_21, a_11) (the pairs are cos(pitch) times the
/// sine and cosine, and cos(pitch) > 0 drops out of atan2: nalgebra's angles without its
/// cos and four divisions). At pitch = +-90 deg, where roll and yaw are one angle, nalgebra's
/// (yaw = 0).
pub fn euler_angles(q: &UnitQuaternion<f64>) -> (f64, f64, f64) {
    let a = q.to_rotation_matrix().into_inner();
    if a[(2, 0)].abs() < 1.0 {
        (a[(2, 1)].atan2(a[(2, 2)]), -a[(2, 0)].asin(), a[(1, 0)].atan2(a[(0, 0)]))
    } else {
        q.euler_angles()
    }
}

/// Body-axis components of the NED unit vector "down" for the body -> NED `rotation`: its
/// third row.
#[inline]
pub fn down_in_body(rotation: &Rotation3<f64>) -> Vector3<f64> {
    let r = rotation.matrix();
    Vector3::new(r[(2, 0)], r[(2, 1)], r[(2, 2)])
}

/// Inertia tensor from its six independent components [xx, yy, zz, xy, xz, yz].
pub fn inertia_from_components(c: &[f64; 6]) -> Matrix3<f64> {
    Matrix3::new(c[0], c[3], c[4], c[3], c[1], c[5], c[4], c[5], c[2])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mass_properties::MassProperties;

    fn offset_body() -> Matrix6<f64> {
        (MassProperties::body(1000.0, Vector3::new(0.3, -0.1, 0.5), Matrix3::from_diagonal(&Vector3::new(1e4, 3e4, 2e4))))
            .spatial_matrix()
    }

    #[test]
    fn coriolis_matrix_is_skew_symmetric_and_does_no_work() {
        let m = offset_body();
        let nu = Vector6::new(1.0, -2.0, 0.5, 0.1, 0.3, -0.2);
        let c = coriolis_matrix(&m, &nu);
        assert!((c + c.transpose()).norm() < 1e-9);
        assert!(nu.dot(&(c * nu)).abs() < 1e-9);
    }

    #[test]
    fn coriolis_wrench_is_the_matrix_of_fossens_theorem_times_nu() {
        let m = offset_body();
        for nu in [Vector6::new(1.0, -2.0, 0.5, 0.1, 0.3, -0.2), Vector6::new(-3.0, 0.2, 1.5, -0.4, 0.05, 0.6)] {
            let from_matrix = coriolis_matrix(&m, &nu) * nu;
            let impulse = m * nu;
            let (v, w) = (nu.fixed_rows::<3>(0).into_owned(), nu.fixed_rows::<3>(3).into_owned());
            let (p, h) = (impulse.fixed_rows::<3>(0).into_owned(), impulse.fixed_rows::<3>(3).into_owned());
            let (force, moment) = coriolis_wrench(&p, &h, &v, &w);
            let wrench = Vector6::new(force.x, force.y, force.z, moment.x, moment.y, moment.z);
            assert!((wrench - from_matrix).norm() < 1e-12 * from_matrix.norm());
        }
    }

    #[test]
    fn euler_convention_pitch_up_points_the_nose_up() {
        let q = attitude_from_euler(0.0, 0.2, 0.0);
        let nose_ned = q.transform_vector(&Vector3::x());
        assert!(nose_ned.z < 0.0, "nose must point up (negative down) for theta > 0");
        let (r, p, y) = euler_angles(&attitude_from_euler(0.1, -0.3, 2.0));
        assert!((r - 0.1).abs() < 1e-12 && (p + 0.3).abs() < 1e-12 && (y - 2.0).abs() < 1e-12);
        // A_bg = Rz Ry Rx
        let a = attitude_from_euler(0.1, -0.3, 2.0).to_rotation_matrix().into_inner();
        let rz = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), 2.0).into_inner();
        let ry = nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), -0.3).into_inner();
        let rx = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), 0.1).into_inner();
        assert!((a - rz * ry * rx).norm() < 1e-12);
    }

    #[test]
    fn quaternion_rate_matches_a_finite_rotation() {
        let q = attitude_from_euler(0.3, 0.2, -1.0);
        let w = Vector3::new(0.2, -0.1, 0.4);
        let dt = 1e-6;
        let later = q * UnitQuaternion::from_scaled_axis(w * dt);
        let fd = (later.into_inner() - q.into_inner()) / dt;
        assert!((fd - quaternion_rate(q.quaternion(), &w)).norm() < 1e-6);
    }
}
