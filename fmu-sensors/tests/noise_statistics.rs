//! The noise each channel adds has the declared mean and spread, and the quantised
//! channels read in steps of the declared resolution.

mod support;

use fmi2_export::{Causality, Variables};
use fmu_sensors::SensorsFmu;
use support::*;

/// Mid-range truth, so that no measuring range limits the noise.
fn steady_inputs(fmu: &mut SensorsFmu) {
    for (name, value) in [
        ("altitude", 100.0),
        ("vertical_speed", 0.5),
        ("roll", 0.01),
        ("pitch", 0.2),
        ("p", 0.001),
        ("q", -0.002),
        ("r", 0.003),
        ("level_front", 0.3),
        ("level_middle", 0.6),
        ("level_rear", 0.2),
        ("cargo_connection_force", 5000.0),
        ("pump_speed", 50.0),
        ("pump_flow", 0.01),
        ("valve_front", 0.5),
        ("valve_middle", 0.25),
        ("valve_rear", 0.75),
    ] {
        set(fmu, name, value);
    }
}

/// Biases and their random walks off, so that the reading minus the truth is the white
/// noise alone.
fn without_bias(fmu: &mut SensorsFmu) {
    for name in names(Causality::Parameter)
        .into_iter()
        .filter(|n| n.contains("bias"))
    {
        set(fmu, name, 0.0);
    }
}

/// (output, the white-noise sigma README.md declares for the defaults, resolution, period).
fn declared_noise() -> Vec<(&'static str, f64, f64, f64)> {
    let deg = std::f64::consts::PI / 180.0;
    // Random-walk coefficients become N / sqrt(T) per sample at the 100 Hz IMU rate.
    let gyro = 0.3 * deg / 60.0 / 0.01f64.sqrt();
    let accel = 1e-3 * (0.02f64 / 0.01).sqrt();
    vec![
        ("baro_altitude", 0.2, 0.0, 0.02),
        ("gnss_altitude", 2.0, 0.0, 0.2),
        ("gnss_climb_rate", 0.08, 0.0, 0.2),
        ("ahrs_roll", 0.1 * deg, 0.0, 0.01),
        ("ahrs_pitch", 0.1 * deg, 0.0, 0.01),
        ("gyro_p", gyro, 0.0, 0.01),
        ("gyro_q", gyro, 0.0, 0.01),
        ("gyro_r", gyro, 0.0, 0.01),
        ("vertical_acceleration", accel, 0.0, 0.01),
        ("tank_level_front", 0.001 * 1.2, 0.0003, 0.1),
        ("tank_level_middle", 0.001 * 1.2, 0.0003, 0.1),
        ("tank_level_rear", 0.001 * 1.2, 0.0003, 0.1),
        ("load_cell_force", 0.0003 * 20000.0, 0.0, 0.02),
        (
            "pump_speed_measured",
            0.1,
            2.0 * std::f64::consts::PI / 600.0,
            0.01,
        ),
        ("intake_flow", 2e-5, 0.0, 0.1),
        ("valve_front_position", 0.002, 1.0 / 1024.0, 0.01),
        ("valve_middle_position", 0.002, 1.0 / 1024.0, 0.01),
        ("valve_rear_position", 0.002, 1.0 / 1024.0, 0.01),
        ("static_pressure", 2.0, 1.0, 0.1),
        ("outside_air_temperature", 0.05, 0.0, 1.0),
        ("lifting_gas_temperature", 0.1, 0.0, 1.0),
    ]
}

/// The steady inputs have zero velocity and acceleration, so the vertical acceleration is 0.
fn truth_of(fmu: &SensorsFmu, output: &str) -> f64 {
    PASS_THROUGH
        .iter()
        .find(|(o, _)| *o == output)
        .map_or(0.0, |(_, input)| get(fmu, input))
}

/// Running mean and variance (Welford), so that a long run need not be stored.
#[derive(Default)]
struct Moments {
    n: f64,
    mean: f64,
    m2: f64,
}

impl Moments {
    fn add(&mut self, x: f64) {
        self.n += 1.0;
        let delta = x - self.mean;
        self.mean += delta / self.n;
        self.m2 += delta * (x - self.mean);
    }

    fn sd(&self) -> f64 {
        (self.m2 / (self.n - 1.0)).sqrt()
    }
}

#[test]
fn white_noise_has_zero_mean_and_the_declared_spread() {
    let mut fmu = initialized(|f| {
        without_bias(f);
        steady_inputs(f);
    });
    let channels = declared_noise();
    let truth: Vec<f64> = channels
        .iter()
        .map(|(output, ..)| truth_of(&fmu, output))
        .collect();
    let refs: Vec<u32> = channels.iter().map(|(output, ..)| vr(output)).collect();
    let mut moments: Vec<Moments> = channels.iter().map(|_| Moments::default()).collect();
    let ctx = fmi2_export::Context::detached(None);
    let step = 0.01;
    for i in 0..1_000_000usize {
        fmi2_export::Model::do_step(&mut fmu, &ctx, i as f64 * step, step).unwrap();
        for (c, (output, _, quantum, period)) in channels.iter().enumerate() {
            // One value per sample: the reading at each sample instant (with a constant
            // truth the latency does not matter); the hold repeats it in between.
            let every = (period / step).round() as usize;
            if (i + 1) % every != 0 {
                continue;
            }
            let reading = fmu.get_real(refs[c]).unwrap();
            moments[c].add(reading - truth[c]);
            if *quantum > 0.0 {
                let multiples = reading / quantum;
                assert!(
                    (multiples - multiples.round()).abs() < 1e-6,
                    "{output} = {reading} is not a multiple of {quantum}"
                );
            }
        }
    }
    for ((output, sigma, quantum, _), m) in channels.iter().zip(&moments) {
        // Rounding to the resolution q adds q^2/12 of variance (Sheppard; exact to
        // e^(-2 pi^2 sigma^2/q^2) for q < sigma, true here) and no mean.
        let expected = (sigma * sigma + quantum * quantum / 12.0).sqrt();
        // n independent normal samples: the mean has spread sigma/sqrt(n), the sample standard
        // deviation sigma/sqrt(2(n-1)). 5 of those: a correct model fails with p < 1e-6.
        let mean_bound = 5.0 * expected / m.n.sqrt();
        let sd_bound = 5.0 * expected / (2.0 * (m.n - 1.0)).sqrt();
        assert!(
            m.mean.abs() < mean_bound,
            "{output}: mean {} beyond {mean_bound} (n = {})",
            m.mean,
            m.n
        );
        assert!(
            (m.sd() - expected).abs() < sd_bound,
            "{output}: sd {} vs {expected} +- {sd_bound} (n = {})",
            m.sd(),
            m.n
        );
        eprintln!(
            "{output}: n {} mean {:.3e} (bound {mean_bound:.1e}) sd {:.4e} vs {expected:.4e}",
            m.n,
            m.mean,
            m.sd()
        );
    }
}

#[test]
fn a_slow_ramp_reads_in_steps_of_the_resolution() {
    // Noise off: the tank level climbs 0.1 mm per 0.1 s sample, the reading in 0.3 mm steps.
    let mut fmu = initialized(|f| f.tank_level_noise_fraction = 0.0);
    let run = run(&mut fmu, 0.1, 3000, |f, t| set(f, "level_middle", 1e-3 * t));
    let column = names(Causality::Output)
        .iter()
        .position(|n| *n == "tank_level_middle")
        .unwrap();
    let mut jumps = 0;
    for pair in run.windows(2) {
        let jump = pair[1].1[column] - pair[0].1[column];
        if jump != 0.0 {
            assert!((jump - 0.0003).abs() < 1e-12, "jump {jump}");
            jumps += 1;
        }
    }
    let quanta = |reading: f64| (reading / 0.0003).round() as i32;
    let (first, last) = (run[0].1[column], run[run.len() - 1].1[column]);
    assert!(last > 0.29, "the ramp reached {last}");
    assert_eq!(
        jumps,
        quanta(last) - quanta(first),
        "one jump per resolution step"
    );
}

/// (output, update period, latency) of the defaults.
const SCHEDULE: [(&str, f64, f64); 8] = [
    ("baro_altitude", 0.02, 0.0),
    ("gnss_altitude", 0.2, 0.15),
    ("gnss_climb_rate", 0.2, 0.15),
    ("gyro_q", 0.01, 0.0),
    ("tank_level_rear", 0.1, 0.0),
    ("load_cell_force", 0.02, 0.0),
    ("static_pressure", 0.1, 0.0),
    ("lifting_gas_temperature", 1.0, 0.0),
];

#[test]
fn readings_change_only_at_their_update_instants_plus_latency() {
    let mut fmu = initialized(steady_inputs);
    let run = run(&mut fmu, 0.01, 2000, |_, _| {});
    let outputs = names(Causality::Output);
    for (output, period, latency) in SCHEDULE {
        let column = outputs.iter().position(|n| *n == output).unwrap();
        let mut changes = 0;
        for pair in run.windows(2) {
            if pair[1].1[column] != pair[0].1[column] {
                let t = pair[1].0;
                let k = (t - latency) / period;
                assert!((k - k.round()).abs() < 1e-6, "{output} changed at {t} s");
                changes += 1;
            }
        }
        // Noise makes most samples differ from the previous one (a resolution of half the
        // noise sigma repeats about one reading in seven).
        assert!(
            changes as f64 > 0.7 * (19.99 / period),
            "{output}: {changes} changes"
        );
    }
}

#[test]
fn lags_have_the_analytic_first_order_step_response() {
    // Noise and bias off; the truth steps at the start (set before the first step).
    let mut fmu = initialized(|f| {
        without_bias(f);
        f.baro_noise = 0.0;
        f.outside_air_temperature_noise = 0.0;
    });
    let start = get(&fmu, "outside_air_temperature");
    let run = run(&mut fmu, 0.01, 3000, |f, _| {
        set(f, "altitude", 60.0);
        set(f, "air_temperature", start + 2.0);
    });
    let outputs = names(Causality::Output);
    for (output, from, to, tau, period) in [
        ("baro_altitude", 50.0, 60.0, 0.1, 0.02),
        ("outside_air_temperature", start, start + 2.0, 5.0, 1.0),
    ] {
        let column = outputs.iter().position(|n| *n == output).unwrap();
        for (t, o) in &run {
            // The last sample instant at or before t.
            let sampled = (t / period + 1e-9).floor() * period;
            let exact = to + (from - to) * (-sampled / tau).exp();
            assert!(
                (o[column] - exact).abs() < 1e-9 * to.abs(),
                "{output} at {t}: {} vs {exact}",
                o[column]
            );
        }
    }
}
