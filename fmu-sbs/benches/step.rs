//! Cost of one 10 ms communication step of the ballast system in the situations of the
//! nominal mission (README, "Performance"): servos tracking commands that change at the
//! controller's 50 Hz with the pump running and drains open, the pump running at a settled
//! speed, drains open at settled openings, and the ballast system at rest; in all of them
//! the airship's altitude and pitch change at every step.
//!
//! Each case replays one second (100 steps) from a prepared state; the time per step is the
//! reported time divided by 100 (criterion also prints it as a throughput). For instruction
//! counts: `valgrind --tool=callgrind <bench binary> --bench --profile-time 2 <case>` and
//! divide the inclusive cost of `Sbs::step` by its calls.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use fmu_sbs::{Sbs, SbsInputs, SbsParams};
use std::hint::black_box;

const DT_S: f64 = 0.01;
const STEPS: usize = 100;

/// A state reached by holding `warm_up` for `seconds`, and the inputs of the measured second.
struct Case {
    name: &'static str,
    start: Sbs,
    inputs: Vec<SbsInputs>,
}

fn prepared(volumes_m3: [f64; 3], warm_up: &SbsInputs, seconds: f64) -> Sbs {
    let mut sbs = Sbs::new(SbsParams {
        initial_volumes_m3: volumes_m3,
        ..SbsParams::default()
    })
    .unwrap();
    for _ in 0..(seconds / DT_S).round() as usize {
        sbs.step(warm_up, DT_S).unwrap();
    }
    sbs
}

/// The plant moves in every case: altitude and pitch change at every step. At 12 m the
/// pump's operating points lie below the rated-flow cap, as in most of the nominal mission.
fn flying(k: usize, inputs: SbsInputs) -> SbsInputs {
    let t = k as f64 * DT_S;
    SbsInputs {
        altitude_m: 12.0 + 0.2 * t,
        pitch_rad: 0.02 + 0.01 * (0.5 * t).sin(),
        ..inputs
    }
}

fn cases() -> Vec<Case> {
    let n_rated = SbsParams::default().pump_rated_speed_rad_s;
    let still = SbsInputs::default();
    // Commands as the 50 Hz controller sends them: new values every second 10 ms step.
    let moving = |k: usize| {
        let t = (k / 2) as f64 * 2.0 * DT_S;
        SbsInputs {
            pump_speed_cmd_rad_s: n_rated * (0.40 + 0.08 * (3.0 * t).sin()),
            valve_cmd: [
                0.010 + 0.006 * (5.0 * t).sin(),
                0.0,
                0.004 + 0.003 * (7.0 * t).cos(),
            ],
            fill_split_front: 0.5 + 0.05 * (2.0 * t).sin(),
            ..still
        }
    };
    let pumping = SbsInputs {
        pump_speed_cmd_rad_s: 0.45 * n_rated,
        ..still
    };
    let draining = SbsInputs {
        valve_cmd: [0.01, 0.0, 0.004],
        ..still
    };
    let replay = |command: &dyn Fn(usize) -> SbsInputs| -> Vec<SbsInputs> {
        (0..STEPS).map(|k| flying(k, command(k))).collect()
    };
    vec![
        Case {
            name: "servos_moving",
            start: prepared([0.19, 0.3, 0.19], &flying(0, moving(0)), 2.0),
            inputs: replay(&moving),
        },
        Case {
            name: "pump_running",
            start: prepared([0.0, 0.1, 0.0], &flying(0, pumping), 3.0),
            inputs: replay(&|_| pumping),
        },
        Case {
            name: "drains_open",
            start: prepared([0.19, 0.6, 0.19], &flying(0, draining), 3.0),
            inputs: replay(&|_| draining),
        },
        Case {
            name: "at_rest",
            start: prepared([0.19, 0.6, 0.19], &flying(0, still), 1.0),
            inputs: replay(&|_| still),
        },
    ]
}

fn step(c: &mut Criterion) {
    let mut group = c.benchmark_group("sbs_step");
    group.throughput(Throughput::Elements(STEPS as u64));
    for case in cases() {
        group.bench_function(case.name, |b| {
            b.iter_batched_ref(
                || case.start.clone(),
                |sbs| {
                    for inputs in &case.inputs {
                        sbs.step(black_box(inputs), DT_S).unwrap();
                    }
                },
                BatchSize::SmallInput,
            )
        });
    }
    group.finish();
}

criterion_group!(benches, step);
criterion_main!(benches);
