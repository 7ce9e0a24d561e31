//! The seeded parameter dispersion (paper Figure 16, section 4.2.5): case k draws three
//! independent factors 1 + u, u ~ U[-0.05, +0.05], from a ChaCha8 generator seeded with the
//! study seed on stream k, and scales the nominal structural mass, structural pitch inertia
//! and aerodynamic reference area with them. `tools study dispersion` and the Python
//! bindings draw their cases here, so a case is the same wherever it is flown.

use rand::distributions::{Distribution as _, Uniform};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::master::{MasterError, Simulation};

/// Drones 2026, 10, 704.
pub const DEFAULT_SEED: u64 = 20_260_704;

/// Half-width of the uniform dispersion (+-5 %).
pub const HALF_WIDTH: f64 = 0.05;

/// The dispersed parameters and their factors (1 + u).
pub const DISPERSED: [&str; 3] = ["airship.structural_mass", "airship.pitch_inertia_scale", "airship.aero_area_scale"];

/// The three factors of case `stream`.
pub fn draw(seed: u64, stream: u64) -> [f64; 3] {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(stream);
    let u = Uniform::new_inclusive(-HALF_WIDTH, HALF_WIDTH);
    [1.0 + u.sample(&mut rng), 1.0 + u.sample(&mut rng), 1.0 + u.sample(&mut rng)]
}

/// The overrides of case `k` as drawn: the nominal values of [`DISPERSED`] times its factors.
pub fn parameters(k: u64, seed: u64, nominal: &[f64; 3]) -> Vec<String> {
    let factors = draw(seed, k);
    (0..3).map(|i| crate::parameter(DISPERSED[i], nominal[i] * factors[i])).collect()
}

/// The nominal values of [`DISPERSED`] in `simulation`'s system.
pub fn nominal(simulation: &Simulation) -> Result<[f64; 3], MasterError> {
    let of = |name: &str| {
        let (component, variable) = name.split_once('.').expect("component.variable");
        simulation.nominal(component, variable)
    };
    Ok([of(DISPERSED[0])?, of(DISPERSED[1])?, of(DISPERSED[2])?])
}
