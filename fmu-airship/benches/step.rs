//! Cost of the plant's communication step (issue 8): a ship climbing with forward speed,
//! pitch and yaw rates and ballast being pumped out, stepped at the 10 ms communication step
//! with new inputs every step, as the co-simulation drives it.
//!
//! `cargo bench -p fmu-airship`; instructions per step with
//! `valgrind --tool=callgrind --toggle-collect='*Airship*step*' <bench binary> --bench --profile-time 2`.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use fmu_airship::{Airship, AirshipInputs, AirshipParams, InitialState};

const STEP_S: f64 = 0.01;
const STEPS: usize = 100;

/// Climbing at 4 m/s, pitched up 12 deg, with pitch and yaw rates; 400 kg of cargo, so that
/// with the ballast below it is about neutral.
fn climbing_ship() -> Airship {
    let params = AirshipParams {
        initial: InitialState {
            north_m: 0.0,
            east_m: 0.0,
            altitude_m: 80.0,
            roll_rad: 0.01,
            pitch_rad: 0.21,
            yaw_rad: 0.3,
            velocity_m_s: [3.9, 0.2, -0.6],
            rates_rad_s: [0.001, 0.012, -0.004],
        },
        cargo_mass_kg: 400.0,
        ..AirshipParams::default()
    };
    Airship::new(params).expect("valid parameters")
}

/// Water pumped out of a front and a rear tank at different rates (first moment and inertia
/// change with the mass), with the exchange wrench of the outflow.
fn pumping_out(t: f64) -> AirshipInputs {
    let tanks = [(10.0, 0.2, 300.0, -12.0), (-10.0, 0.2, 280.0, -8.0)];
    let mut inputs = AirshipInputs { cargo_release: false, ..AirshipInputs::default() };
    for (x, z, mass0, rate) in tanks {
        let mass = mass0 + rate * t;
        let r2 = x * x + z * z;
        inputs.ballast_mass_kg += mass;
        inputs.ballast_mass_rate_kg_s += rate;
        for (k, c) in [x, 0.0, z].into_iter().enumerate() {
            inputs.ballast_first_moment_kg_m[k] += mass * c;
            inputs.ballast_first_moment_rate_kg_m_s[k] += rate * c;
        }
        // [xx, yy, zz, xy, xz, yz] of a point mass at (x, 0, z).
        let unit = [z * z, r2, x * x, 0.0, -x * z, 0.0];
        for (k, u) in unit.into_iter().enumerate() {
            inputs.ballast_inertia_kg_m2[k] += mass * u;
            inputs.ballast_inertia_rate_kg_m2_s[k] += rate * u;
        }
    }
    inputs.exchange_force_n = [-35.0, 0.0, 60.0];
    inputs.exchange_moment_n_m = [0.0, -120.0, 0.0];
    inputs
}

fn communication_steps(c: &mut Criterion) {
    let mut ship = climbing_ship();
    // Settle the first-step effects away: the measured steps start mid-flight.
    for k in 0..10 {
        ship.set_inputs(&pumping_out(k as f64 * STEP_S)).unwrap();
        ship.step(STEP_S).unwrap();
    }
    let mut group = c.benchmark_group("airship");
    group.throughput(Throughput::Elements(STEPS as u64));
    group.bench_function("climb_100_steps", |b| {
        b.iter_batched_ref(
            || ship.clone(),
            |s| {
                for k in 0..STEPS {
                    s.set_inputs(&pumping_out(0.1 + k as f64 * STEP_S)).unwrap();
                    s.step(STEP_S).unwrap();
                }
            },
            BatchSize::SmallInput,
        )
    });
    group.finish();
}

criterion_group!(benches, communication_steps);
criterion_main!(benches);
