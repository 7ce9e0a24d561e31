//! With `ideal = true` every output is its input, bit for bit, whatever the step.

mod support;

use fmi2_export::{Causality, Context, Model};
use fmu_sensors::kinematics::{heading_frame_velocity_m_s, vertical_acceleration_m_s2, BodyMotion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use support::*;

/// The outputs computed from several inputs (the body motion and the attitude), by name.
fn expected_kinematic_outputs(fmu: &fmu_sensors::SensorsFmu) -> [(&'static str, f64); 3] {
    let motion = BodyMotion {
        velocity_m_s: [get(fmu, "u"), get(fmu, "v"), get(fmu, "w")],
        rate_rad_s: [get(fmu, "p"), get(fmu, "q"), get(fmu, "r")],
        velocity_rate_m_s2: [get(fmu, "u_dot"), get(fmu, "v_dot"), get(fmu, "w_dot")],
    };
    let (roll, pitch) = (get(fmu, "roll"), get(fmu, "pitch"));
    let [forward, right] = heading_frame_velocity_m_s(&motion, roll, pitch);
    [
        ("vertical_acceleration", vertical_acceleration_m_s2(&motion, roll, pitch)),
        ("gnss_velocity_forward", forward),
        ("gnss_velocity_right", right),
    ]
}

#[test]
fn ideal_sensors_output_exactly_their_inputs_for_any_step() {
    let inputs = names(Causality::Input);
    assert_eq!(inputs.len(), 25);
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    for step in [0.01, 0.02, 0.005, 0.1, 0.0137] {
        let mut fmu = initialized(|f| f.ideal = true);
        let ctx = Context::detached(None);
        let mut t = 0.0;
        for _ in 0..300 {
            // Values across and beyond every range (the ideal path clamps nothing).
            for name in &inputs {
                let value = rng.gen_range(-2.0..2.0) * 10f64.powi(rng.gen_range(-6..6));
                set(&mut fmu, name, value);
            }
            fmu.do_step(&ctx, t, step).unwrap();
            t += step;
            for (output, input) in PASS_THROUGH {
                assert_eq!(
                    get(&fmu, output).to_bits(),
                    get(&fmu, input).to_bits(),
                    "{output} at step {step}"
                );
            }
            for (output, expected) in expected_kinematic_outputs(&fmu) {
                assert_eq!(get(&fmu, output).to_bits(), expected.to_bits(), "{output}");
            }
        }
    }
}

#[test]
fn pass_through_table_covers_every_output() {
    let outputs = names(Causality::Output);
    assert_eq!(outputs.len(), PASS_THROUGH.len() + 3);
    for (output, input) in PASS_THROUGH {
        assert!(
            outputs.contains(&output) && names(Causality::Input).contains(&input),
            "{output} <- {input}"
        );
    }
}
