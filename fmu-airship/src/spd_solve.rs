//! The solve of eq. 3 for nu_dot, with the shape of its matrix used.
//!
//! M = M_R + M_A = [[diag(a), -S(s)], [S(s), J]]: the translational block is diagonal (m I
//! plus the diagonal M_add), the coupling blocks are the skew matrix of the first moment s
//! (`mass_properties::spatial_matrix`) and J = I_O + I_add is symmetric. Eliminating the
//! linear acceleration leaves the 3x3 Schur complement K = J + S diag(a)^-1 S, symmetric and
//! positive definite exactly when M is (with a > 0):
//!
//!   K w_dot = b_w - S (b_v / a),   v_dot = (b_v + S w_dot) / a.
//!
//! Solved by the adjugate of K (its determinant and leading minors are also the positive
//! definiteness test): four divisions and no square root, against the six square roots and
//! twenty-seven divisions of a 6x6 Cholesky factorisation, whose dependent chain took a third
//! of the plant's time. K is well conditioned (it is the inertia about O_b less the
//! first-moment coupling, eigenvalues 1e5..1e6 kg m^2), and the result agrees with the
//! Cholesky solve to rounding (the test bounds the difference at 1e-12 relative).

use nalgebra::{Matrix3, Vector3, Vector6};

/// x with M x = b for M = [[diag(a), -S(s)], [S(s), j]] (lower triangle of the symmetric
/// `j` read), or `None` when M is not positive definite (or not finite).
#[inline]
pub fn solve_mass_matrix(a: &Vector3<f64>, s: &Vector3<f64>, j: &Matrix3<f64>, b: &Vector6<f64>) -> Option<Vector6<f64>> {
    if !(a.x > 0.0 && a.y > 0.0 && a.z > 0.0) {
        return None;
    }
    let d = a.map(|v| 1.0 / v);
    let (s1, s2, s3) = (s.x, s.y, s.z);
    // K = J - S diag(d) S^T, written out (S = skew(s)).
    let k11 = j[(0, 0)] - (d.y * s3 * s3 + d.z * s2 * s2);
    let k22 = j[(1, 1)] - (d.x * s3 * s3 + d.z * s1 * s1);
    let k33 = j[(2, 2)] - (d.x * s2 * s2 + d.y * s1 * s1);
    let k12 = j[(1, 0)] + d.z * s1 * s2;
    let k13 = j[(2, 0)] + d.y * s1 * s3;
    let k23 = j[(2, 1)] + d.x * s2 * s3;
    // Cofactors (K symmetric, so the adjugate is too) and the leading principal minors.
    let c11 = k22 * k33 - k23 * k23;
    let c12 = k13 * k23 - k12 * k33;
    let c13 = k12 * k23 - k13 * k22;
    let c22 = k11 * k33 - k13 * k13;
    let c23 = k12 * k13 - k11 * k23;
    let c33 = k11 * k22 - k12 * k12;
    let det = k11 * c11 + k12 * c12 + k13 * c13;
    if !(k11 > 0.0 && c33 > 0.0 && det > 0.0) {
        return None;
    }
    let b_v = Vector3::new(b[0], b[1], b[2]);
    let r = Vector3::new(b[3], b[4], b[5]) - s.cross(&d.component_mul(&b_v));
    let inverse_det = 1.0 / det;
    let w_dot = Vector3::new(
        (c11 * r.x + c12 * r.y + c13 * r.z) * inverse_det,
        (c12 * r.x + c22 * r.y + c23 * r.z) * inverse_det,
        (c13 * r.x + c23 * r.y + c33 * r.z) * inverse_det,
    );
    let v_dot = d.component_mul(&(b_v + s.cross(&w_dot)));
    Some(Vector6::new(v_dot.x, v_dot.y, v_dot.z, w_dot.x, w_dot.y, w_dot.z))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mass_properties::{skew, MassProperties};
    use nalgebra::Matrix6;

    /// Deterministic values in [-1, 1) (64-bit LCG, top bits).
    struct Lcg(u64);

    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        }
    }

    /// (a, s, J) of M_R of a body and a few point masses plus a diagonal M_A, as the plant has them.
    fn parts(rng: &mut Lcg) -> (Vector3<f64>, Vector3<f64>, Matrix3<f64>) {
        let mut mass = MassProperties::body(
            1383.31 * (1.0 + 0.5 * rng.next()),
            Vector3::new(0.5 * rng.next(), 0.0, 0.2),
            Matrix3::from_diagonal(&Vector3::new(1.5e5, 6.28e5, 6.28e5)),
        );
        for _ in 0..4 {
            let at = Vector3::new(12.0 * rng.next(), 2.0 * rng.next(), 2.0 * rng.next());
            mass = mass + MassProperties::point(600.0 * (1.0 + rng.next()), at);
        }
        let added = 1.0 + rng.next();
        let a = Vector3::repeat(mass.mass_kg) + Vector3::new(21.0, 185.0, 185.0) * added;
        let j = mass.inertia_kg_m2 + Matrix3::from_diagonal(&Vector3::new(0.0, 129.0, 129.0)) * added;
        (a, mass.first_moment_kg_m, j)
    }

    fn assembled(a: &Vector3<f64>, s: &Vector3<f64>, j: &Matrix3<f64>) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&Matrix3::from_diagonal(a));
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-skew(s)));
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&skew(s));
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(j);
        m
    }

    #[test]
    fn agrees_with_a_full_cholesky_solve_to_rounding() {
        let mut rng = Lcg(7);
        let mut worst: f64 = 0.0;
        for _ in 0..20_000 {
            let (a, s, j) = parts(&mut rng);
            let m = assembled(&a, &s, &j);
            let b = Vector6::from_fn(|_, _| rng.next() * 10f64.powf(4.0 * rng.next()));
            let expected = m.cholesky().unwrap().solve(&b);
            let ours = solve_mass_matrix(&a, &s, &j, &b).unwrap();
            // Relative to the solution's size in the energy norm of M (what rounding allows).
            let error = (ours - expected).dot(&(m * (ours - expected))).sqrt();
            worst = worst.max(error / expected.dot(&(m * expected)).sqrt());
        }
        assert!(worst < 1e-12, "worst relative error {worst:e}");
    }

    #[test]
    fn refuses_what_is_not_positive_definite() {
        let mut rng = Lcg(3);
        let (a, s, j) = parts(&mut rng);
        let b = Vector6::repeat(1.0);
        assert!(solve_mass_matrix(&a, &s, &j, &b).is_some());
        // A negative mass, an indefinite inertia, NaN: refused like nalgebra's Cholesky does.
        let mut indefinite = j;
        indefinite[(1, 1)] = -1e6;
        let cases = [
            (Vector3::new(a.x, -1.0, a.z), j),
            (a, indefinite),
            (Vector3::new(f64::NAN, a.y, a.z), j),
        ];
        for (bad_a, bad_j) in cases {
            assert!(assembled(&bad_a, &s, &bad_j).cholesky().is_none());
            assert!(solve_mass_matrix(&bad_a, &s, &bad_j, &b).is_none());
        }
        // Positive definite with the coupling only just allowed: the Schur pivot is small.
        let (one, coupling) = (Vector3::repeat(1.0), Vector3::new(0.0, 0.9, 0.0));
        let tight = assembled(&one, &coupling, &Matrix3::identity());
        assert!(tight.cholesky().is_some());
        let x = solve_mass_matrix(&one, &coupling, &Matrix3::identity(), &b).unwrap();
        assert!((tight * x - b).norm() < 1e-12);
        let too_tight = Vector3::new(0.0, 1.1, 0.0);
        assert!(assembled(&one, &too_tight, &Matrix3::identity()).cholesky().is_none());
        assert!(solve_mass_matrix(&one, &too_tight, &Matrix3::identity(), &b).is_none());
    }
}
