//! Classical fourth-order Runge-Kutta step (SPEC 5: RK4 at the communication step).

use nalgebra::SVector;

/// One RK4 step of x' = f(tau, x) from tau = 0 to tau = h; `f` may fail (the error is passed on).
pub fn step<const N: usize, E>(
    x: &SVector<f64, N>,
    h: f64,
    mut f: impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
) -> Result<SVector<f64, N>, E> {
    let k1 = f(0.0, x)?;
    step_from(x, &k1, h, f)
}

/// [`step`] with its first stage k1 = f(0, x) already evaluated (the plant evaluates it with
/// the state-dependent part kept from the previous step's output evaluation).
pub fn step_from<const N: usize, E>(
    x: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    h: f64,
    mut f: impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
) -> Result<SVector<f64, N>, E> {
    let k2 = f(0.5 * h, &(x + k1 * (0.5 * h)))?;
    let k3 = f(0.5 * h, &(x + k2 * (0.5 * h)))?;
    let k4 = f(h, &(x + k3 * h))?;
    Ok(x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    #[test]
    fn fourth_order_on_the_harmonic_oscillator() {
        let err = |n: usize| {
            let h = 1.0 / n as f64;
            let mut x = Vector2::new(1.0, 0.0);
            for _ in 0..n {
                x = step::<2, ()>(&x, h, |_, x| Ok(Vector2::new(x[1], -x[0]))).unwrap();
            }
            (x - Vector2::new(1f64.cos(), -1f64.sin())).norm()
        };
        let ratio = err(20) / err(40);
        assert!((ratio - 16.0).abs() < 1.0, "{ratio}");
    }
}
