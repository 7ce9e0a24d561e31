//! The seeded parameter dispersion (paper Figure 16, section 4.2.5): case k draws three
//! independent factors 1 + u, u ~ U[-0.05, +0.05], from a ChaCha8 generator seeded with the
//! study seed on stream k, and scales the nominal structural mass, structural pitch inertia
//! and aerodynamic reference area with them. `tools study dispersion` and the Python
//! bindings draw their cases here, so a case is the same wherever it is flown, and both sum
//! their ensembles up with [`Running`].

use rand::distributions::{Distribution as _, Uniform};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::master::{MasterError, Simulation};
use crate::stats::{wilson_interval, Welford, Z_95};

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

/// Ensemble statistics of the terminal state and the pass rate over the first n runs, pushed
/// in case order (the dispersion study's running summary).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Running {
    pub n: u64,
    pub passes: u64,
    /// Over the runs that reached the end with finite states.
    pub terminal_altitude_m: Welford,
    pub terminal_pitch_deg: Welford,
}

impl Running {
    /// The next case: whether it passed, whether it flew to its stop time (no component
    /// stopped it), its terminal altitude [m] and pitch [deg].
    pub fn push(&mut self, pass: bool, finished: bool, terminal_altitude_m: f64, terminal_pitch_deg: f64) {
        self.n += 1;
        self.passes += u64::from(pass);
        if finished && terminal_altitude_m.is_finite() && terminal_pitch_deg.is_finite() {
            self.terminal_altitude_m.push(terminal_altitude_m);
            self.terminal_pitch_deg.push(terminal_pitch_deg);
        }
    }

    pub fn pass_rate(&self) -> f64 {
        self.passes as f64 / self.n as f64
    }

    /// The Wilson 95 % interval of the pass rate.
    pub fn wilson(&self) -> (f64, f64) {
        wilson_interval(self.passes, self.n, Z_95)
    }
}
