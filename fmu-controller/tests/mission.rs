//! The nominal 1201 s mission flown closed-loop with the four model structs in-process,
//! wired by ../ssp/SystemStructure.ssd and its .ssv parameter sets, coupled as the product's
//! master couples them: base step 0.01 s (airship, sbs, sensors), controller every second base step
//! with step 0.02 s, Jacobi (at each base instant every connection whose ends are both at a
//! step boundary carries the output its source had at that instant, before anyone steps),
//! sample-and-hold. Asserts
//! the acceptance criteria of SPEC 10 (paper Table 5) and the final ballast for both
//! controller variants. Both missions fly in parallel, in about 1 s (release) or 2 s (the
//! workspace's debug profile, which optimises at level 1).

use std::path::{Path, PathBuf};

use fmi2_export::{BaseType, Context, Model, Variables};
use fmu_airship::fmu::AirshipFmu;
use fmu_controller::fmu::{ControllerFrozen, ControllerVpa};
use fmu_controller::gains;
use fmu_controller::pump_switch::max_starts_per_minute;
use fmu_sbs::fmu::SbsFmu;
use fmu_sensors::SensorsFmu;

const BASE_STEP_S: f64 = 0.01;
const CONTROLLER_STEPS_PER_SAMPLE: usize = 2;
const STOP_S: f64 = 1201.0;
const LOG_EVERY_BASE_STEPS: usize = 10;
/// Index of the controller among the slaves of [`fly`].
const CONTROLLER: usize = 3;

#[derive(Clone, Copy, Debug)]
enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Value {
    fn as_f64(self) -> f64 {
        match self {
            Value::Real(x) => x,
            Value::Integer(i) => i as f64,
            Value::Boolean(b) => f64::from(u8::from(b)),
        }
    }
}

/// One FMU model struct behind value references, as a master sees it.
trait Slave {
    fn reference(&self, name: &str) -> (u32, BaseType);
    fn get(&self, vr: (u32, BaseType)) -> Value;
    fn set(&mut self, vr: (u32, BaseType), value: Value);
    fn init(&mut self, ctx: &Context);
    fn step(&mut self, ctx: &Context, time: f64, step: f64) -> Result<(), String>;
}

impl<M: Model + Variables> Slave for M {
    fn reference(&self, name: &str) -> (u32, BaseType) {
        let v = M::variable_by_name(name)
            .unwrap_or_else(|| panic!("{} has no variable '{name}'", M::MODEL_IDENTIFIER));
        (v.value_reference, v.base_type)
    }
    fn get(&self, (vr, base_type): (u32, BaseType)) -> Value {
        match base_type {
            BaseType::Real => Value::Real(self.get_real(vr).unwrap()),
            BaseType::Integer => Value::Integer(self.get_integer(vr).unwrap()),
            BaseType::Boolean => Value::Boolean(self.get_boolean(vr).unwrap()),
            BaseType::String => panic!("no String connections in this system"),
        }
    }
    fn set(&mut self, (vr, _): (u32, BaseType), value: Value) {
        let accepted = match value {
            Value::Real(x) => self.set_real(vr, x),
            Value::Integer(i) => self.set_integer(vr, i),
            Value::Boolean(b) => self.set_boolean(vr, b),
        };
        assert!(
            accepted,
            "{}: value reference {vr} refused {value:?}",
            M::MODEL_IDENTIFIER
        );
    }
    fn init(&mut self, ctx: &Context) {
        self.initialize(ctx)
            .unwrap_or_else(|e| panic!("{}: {e}", M::MODEL_IDENTIFIER));
    }
    fn step(&mut self, ctx: &Context, time: f64, step: f64) -> Result<(), String> {
        self.do_step(ctx, time, step).map_err(|e| e.to_string())
    }
}

/// The value of attribute `key` in an XML start tag (a scan, enough for our own files).
fn attribute<'a>(tag: &'a str, key: &str) -> Option<&'a str> {
    let pattern = format!("{key}=\"");
    let at = tag
        .match_indices(&pattern)
        .map(|(i, _)| i)
        .find(|&i| i == 0 || tag[..i].ends_with(char::is_whitespace))?;
    let start = at + pattern.len();
    let end = tag[start..].find('"')? + start;
    Some(&tag[start..end])
}

/// The start tags `<name .../>` or `<name ...>` of an XML text.
fn tags<'a>(xml: &'a str, name: &str) -> Vec<&'a str> {
    let open = format!("<{name} ");
    xml.match_indices(&open)
        .map(|(i, _)| {
            let end = xml[i..].find('>').unwrap() + i;
            &xml[i..=end]
        })
        .collect()
}

struct Connection {
    from: usize,
    output: (u32, BaseType),
    to: usize,
    input: (u32, BaseType),
}

struct Row {
    time_s: f64,
    /// The controller's plant commands: pump speed, valve openings [front, middle, rear].
    pump_speed_rad_s: f64,
    valves: [f64; 3],
    altitude_m: f64,
    pitch_rad: f64,
    phase: i32,
    saturated: bool,
    residual: f64,
    ballast_kg: f64,
    drains_m3_s: [f64; 2],
    finite: bool,
    /// A row of the 10 Hz log the acceptance criteria are computed on.
    ten_hz: bool,
    /// The controller's ballast plan: its status and the water it plans for the end (kg).
    plan_status: i32,
    planned_end_water_kg: f64,
    /// The controller's estimates and the plant's truth, in the order of [`ESTIMATES`].
    estimates: [f64; 6],
    truths: [f64; 6],
}

/// The estimates the controller makes (its output) and the plant truth each stands for.
const ESTIMATES: [(&str, &str, &str); 6] = [
    ("heaviness_estimate", "static_heaviness", "kg"),
    ("mass_estimate", "total_mass", "kg"),
    ("cg_x_estimate", "cg_x", "m"),
    ("cg_z_estimate", "cg_z", "m"),
    ("inertia_yy_estimate", "inertia_yy", "kg.m2"),
    ("inertia_yy_rate_estimate", "inertia_yy_rate", "kg.m2/s"),
];

fn ssp_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../ssp")
}

/// The sensors of the ideal-information configuration (ssp/ideal/sensors.ssv).
const IDEAL_SENSORS: [(&str, Value); 1] = [("ideal", Value::Boolean(true))];

/// Copies every connection whose two ends are `due` (at a step boundary: the master's rule,
/// libcosim's; between the controller's samples the plant holds its last commands), all
/// outputs read before any input is set (Jacobi).
fn transfer(slaves: &mut [Box<dyn Slave>], connections: &[Connection], due: &[bool]) {
    let values: Vec<Value> = connections.iter().map(|c| slaves[c.from].get(c.output)).collect();
    for (c, value) in connections.iter().zip(values) {
        if due[c.to] && due[c.from] {
            slaves[c.to].set(c.input, value);
        }
    }
}

/// Flies the mission with `controller` and the sensors' parameters of the .ssv replaced by
/// `sensors` (name, value).
fn fly_with(controller: Box<dyn Slave>, sensors: &[(&str, Value)]) -> Vec<Row> {
    let names = ["airship", "sbs", "sensors", "controller"];
    let mut slaves: Vec<Box<dyn Slave>> = vec![
        Box::new(AirshipFmu::default()),
        Box::new(SbsFmu::default()),
        Box::new(SensorsFmu::default()),
        controller,
    ];
    let resources = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fmu-airship/resources");
    let contexts = [
        Context::detached(Some(resources)),
        Context::detached(None),
        Context::detached(None),
        Context::detached(None),
    ];
    let index = |name: &str| {
        names
            .iter()
            .position(|n| *n == name)
            .unwrap_or_else(|| panic!("{name}"))
    };

    let ssd = std::fs::read_to_string(ssp_dir().join("SystemStructure.ssd")).unwrap();
    // parameter sets: every component's <ssd:ParameterBinding source="x.ssv"/>
    for component in ssd.split("<ssd:Component ").skip(1) {
        let name = attribute(component, "name").unwrap();
        let body = &component[..component.find("</ssd:Component>").unwrap()];
        for binding in tags(body, "ssd:ParameterBinding") {
            let ssv =
                std::fs::read_to_string(ssp_dir().join(attribute(binding, "source").unwrap()))
                    .unwrap();
            for parameter in ssv.split("<ssv:Parameter ").skip(1) {
                let name_attr = attribute(parameter, "name").unwrap();
                let slave = &mut slaves[index(name)];
                let vr = slave.reference(name_attr);
                let text = attribute(parameter, "value").unwrap();
                let value = match vr.1 {
                    BaseType::Real => Value::Real(text.parse().unwrap()),
                    BaseType::Integer => Value::Integer(text.parse().unwrap()),
                    BaseType::Boolean => Value::Boolean(text == "true"),
                    BaseType::String => unreachable!(),
                };
                slave.set(vr, value);
            }
        }
    }
    for (name, value) in sensors {
        let vr = slaves[index("sensors")].reference(name);
        slaves[index("sensors")].set(vr, *value);
    }
    let connections: Vec<Connection> = tags(&ssd, "ssd:Connection")
        .into_iter()
        .map(|tag| {
            let a = |k: &str| attribute(tag, k).unwrap();
            let (from, to) = (index(a("startElement")), index(a("endElement")));
            Connection {
                from,
                output: slaves[from].reference(a("startConnector")),
                to,
                input: slaves[to].reference(a("endConnector")),
            }
        })
        .collect();
    assert!(
        connections.len() > 50,
        "only {} connections parsed",
        connections.len()
    );
    // Initialization as the master's: one propagation pass per component, each slave
    // (re)initialized from the inputs it has then (the export layer initializes at the first
    // get in initialization mode, and again after an input is set), then once more. So the
    // sensors take their first sample of the plant's initial state, not of their inputs'
    // start values.
    for _ in 0..names.len() {
        for (slave, ctx) in slaves.iter_mut().zip(&contexts) {
            slave.init(ctx);
        }
        transfer(&mut slaves, &connections, &[true; 4]);
    }
    for (slave, ctx) in slaves.iter_mut().zip(&contexts) {
        slave.init(ctx);
    }

    let r = |i: usize, n: &str| (i, slaves[i].reference(n));
    let logged = [
        r(0, "altitude"),
        r(0, "pitch"),
        r(CONTROLLER, "mission_phase"),
        r(1, "capacity_saturated"),
        r(CONTROLLER, "valve_capacity_saturated"),
        r(CONTROLLER, "allocation_residual"),
        r(1, "ballast_mass"),
        r(CONTROLLER, "drain_front_request"),
        r(CONTROLLER, "drain_rear_request"),
        r(0, "u"),
        r(0, "w"),
        r(0, "q"),
        r(CONTROLLER, "pump_speed_cmd"),
        r(CONTROLLER, "valve_front_cmd"),
        r(CONTROLLER, "valve_middle_cmd"),
        r(CONTROLLER, "valve_rear_cmd"),
        r(CONTROLLER, "ballast_plan_status"),
        r(CONTROLLER, "planned_end_water"),
    ];
    let estimates = ESTIMATES.map(|(estimate, truth, _)| (r(CONTROLLER, estimate), r(0, truth)));
    let base_steps = (STOP_S / BASE_STEP_S).round() as usize;
    let mut log = Vec::new();
    for k in 0..=base_steps {
        let time = k as f64 * BASE_STEP_S;
        // every controller sample (50 Hz), so that the actuator-activity count sees each command
        if k % CONTROLLER_STEPS_PER_SAMPLE == 0 {
            let v: Vec<f64> = logged
                .iter()
                .map(|(i, vr)| slaves[*i].get(*vr).as_f64())
                .collect();
            log.push(Row {
                time_s: time,
                pump_speed_rad_s: v[12],
                valves: [v[13], v[14], v[15]],
                altitude_m: v[0],
                pitch_rad: v[1],
                phase: v[2] as i32,
                saturated: v[3] != 0.0 || v[4] != 0.0,
                residual: v[5],
                ballast_kg: v[6],
                drains_m3_s: [v[7], v[8]],
                plan_status: v[16] as i32,
                planned_end_water_kg: v[17],
                finite: v.iter().all(|x| x.is_finite()),
                ten_hz: k % LOG_EVERY_BASE_STEPS == 0,
                estimates: estimates.map(|((i, vr), _)| slaves[i].get(vr).as_f64()),
                truths: estimates.map(|(_, (i, vr))| slaves[i].get(vr).as_f64()),
            });
        }
        if k == base_steps {
            break;
        }
        let due = [true, true, true, k % CONTROLLER_STEPS_PER_SAMPLE == 0];
        transfer(&mut slaves, &connections, &due);
        for i in (0..names.len()).filter(|&i| due[i]) {
            let step = if i == CONTROLLER {
                BASE_STEP_S * CONTROLLER_STEPS_PER_SAMPLE as f64
            } else {
                BASE_STEP_S
            };
            slaves[i]
                .step(&contexts[i], time, step)
                .unwrap_or_else(|e| panic!("{} failed at t = {time} s: {e}", names[i]));
        }
    }
    log
}

/// The ballast plan is made on entering BALANCE, finds the nominal transfer feasible, and the
/// mission ends within 5 kg of the water it planned for 167 m (the plan is static: the climb's
/// glide still holds the ship about 1 kg up at 1201 s, and the air data it planned with are
/// the hover's readings: on measurements their biases put the plan 2.0 kg low on seed 1).
/// Returns the plan's end water and the final ballast.
fn assert_plan_held(variant: &str, log: &[Row]) -> (f64, f64) {
    for r in log {
        let expected = if r.phase >= 2 { 1 } else { 0 };
        assert_eq!(r.plan_status, expected, "{variant}: plan status at {} s", r.time_s);
    }
    let last = log.last().unwrap();
    assert!((last.planned_end_water_kg - last.ballast_kg).abs() < 5.0, "{variant}: planned {} kg, ends with {} kg", last.planned_end_water_kg, last.ballast_kg);
    (last.planned_end_water_kg, last.ballast_kg)
}

/// Asserts SPEC 10 / paper Table 5 on a log and returns a summary line.
fn assert_accepted(variant: &str, log: &[Row]) -> String {
    let log: Vec<&Row> = log.iter().filter(|r| r.ten_hz).collect();
    let target_pitch = 12f64.to_radians();
    let last = log.last().unwrap();
    assert!((last.time_s - STOP_S).abs() < 1e-9);
    // phase 4 reached, phases only forward
    assert_eq!(
        log.iter().map(|r| r.phase).max(),
        Some(4),
        "{variant}: phase 4 not reached"
    );
    assert!(
        log.windows(2).all(|w| w[1].phase >= w[0].phase),
        "{variant}: a phase went back"
    );
    // final altitude
    let altitude_error = (last.altitude_m - 167.0).abs();
    assert!(
        altitude_error <= 5.0,
        "{variant}: h(1201 s) = {} m",
        last.altitude_m
    );
    // steady-climb pitch RMS over the last 300 s, [901, 1201] s at 10 Hz
    let window: Vec<f64> = log
        .iter()
        .filter(|r| r.time_s >= 901.0 - 1e-9)
        .map(|r| r.pitch_rad - target_pitch)
        .collect();
    assert_eq!(window.len(), 3001);
    let rms_deg = (window.iter().map(|e| e * e).sum::<f64>() / window.len() as f64)
        .sqrt()
        .to_degrees();
    assert!(rms_deg <= 1.0, "{variant}: pitch RMS {rms_deg} deg");
    // capacity saturation fraction
    let saturation = log.iter().filter(|r| r.saturated).count() as f64 / log.len() as f64;
    assert!(
        saturation <= 0.1,
        "{variant}: saturation fraction {saturation}"
    );
    // finite states, bounds
    assert!(
        log.iter().all(|r| r.finite),
        "{variant}: a non-finite state"
    );
    let max_pitch_deg = log
        .iter()
        .map(|r| r.pitch_rad.abs())
        .fold(0.0, f64::max)
        .to_degrees();
    assert!(
        max_pitch_deg <= 45.0,
        "{variant}: max |theta| {max_pitch_deg} deg"
    );
    let max_altitude = log.iter().map(|r| r.altitude_m.abs()).fold(0.0, f64::max);
    assert!(
        max_altitude <= 1000.0,
        "{variant}: max |h| {max_altitude} m"
    );
    // final ballast water within 2 % of 966 kg (SPEC 5: 965.97 kg neutral at 167 m)
    assert!(
        (last.ballast_kg - 966.0).abs() <= 0.02 * 966.0,
        "{variant}: ballast {} kg",
        last.ballast_kg
    );
    // the allocation never drains negatively
    assert!(
        log.iter().all(|r| r.drains_m3_s.iter().all(|q| *q >= 0.0)),
        "{variant}: negative drain"
    );
    let climb: Vec<f64> = log
        .iter()
        .filter(|r| r.phase == 4)
        .map(|r| r.residual)
        .collect();
    let residual_max = climb.iter().cloned().fold(0.0, f64::max);
    let entered: Vec<f64> = (2..=4)
        .filter_map(|p| log.iter().find(|r| r.phase == p).map(|r| r.time_s))
        .collect();
    format!(
        "{variant}: h error {altitude_error:.3} m, pitch RMS {rms_deg:.4} deg, saturation {saturation:.3}, \
         ballast {:.2} kg, max |theta| {max_pitch_deg:.2} deg, residual max {residual_max:.4}, \
         phases 2, 3, 4 entered at {entered:?} s",
        last.ballast_kg
    )
}

/// Both controllers flown in parallel with the sensors' parameters replaced by `sensors`.
fn fly_both(sensors: &[(&str, Value)]) -> (Vec<Row>, Vec<Row>) {
    std::thread::scope(|s| {
        let vpa = s.spawn(|| fly_with(Box::new(ControllerVpa::default()), sensors));
        let frozen = s.spawn(|| fly_with(Box::new(ControllerFrozen::default()), sensors));
        (vpa.join().unwrap(), frozen.join().unwrap())
    })
}

/// Asserts on each controller's log, labelled `controller_<variant><configuration>`: Table 5,
/// the actuator duty, the ballast plan, and the estimates within `tolerances` (max, RMS).
fn assert_both_fly(configuration: &str, vpa: &[Row], frozen: &[Row], tolerances: [(f64, f64); 6]) {
    for (variant, log) in [("controller_vpa", vpa), ("controller_frozen", frozen)] {
        let variant = format!("{variant}{configuration}");
        println!("{}", assert_accepted(&variant, log));
        assert_actuators_calm(&variant, log);
        println!("{variant}: planned and final water {:?} kg", assert_plan_held(&variant, log));
        for (((estimate, _, unit), (max, rms)), (max_ok, rms_ok)) in ESTIMATES.iter().zip(estimate_errors(log)).zip(tolerances) {
            println!("{variant}: {estimate}: max error {max:.3e} {unit}, RMS {rms:.3e} {unit}");
            assert!(max <= max_ok && rms <= rms_ok, "{variant}: {estimate} max {max}, RMS {rms}");
        }
    }
}

#[test]
fn nominal_mission_with_ideal_information_passes_with_both_controllers() {
    let (vpa, frozen) = fly_both(&IDEAL_SENSORS);
    // the controllers' default weigh-off is the nominal start's static heaviness
    let weigh_off_kg = ControllerVpa::default().weigh_off_heaviness;
    assert!((vpa[0].truths[0] - weigh_off_kg).abs() < 1e-9, "{} vs {weigh_off_kg}", vpa[0].truths[0]);
    assert_both_fly("", &vpa, &frozen, IDEAL_ESTIMATE_TOLERANCES);
    // the ablation changes only the inverse dynamics' inertia: the missions agree closely
    let (a, b) = (vpa.last().unwrap(), frozen.last().unwrap());
    assert!(
        (a.altitude_m - b.altitude_m).abs() < 0.5
            && (a.pitch_rad - b.pitch_rad).abs() < 0.2f64.to_radians()
    );
}

/// The duty window of the actuator bounds (s): the counts below hold in any 60 s of the
/// mission, across phase boundaries (a per-phase rate over a phase shorter than a minute is
/// no duty measure: 3 reversals in the 30 s TRIM read as 6/min).
const DUTY_WINDOW_S: f64 = 60.0;

/// A drain valve reverses at most 6 times in any [`DUTY_WINDOW_S`]: each reversal of the
/// opening swings the drain flow and with it the line-inertance force on the hull (up to
/// 1.1 kN per move in the old descent), and servo valves are rated for modulating, not
/// chattering.
const MAX_VALVE_REVERSALS_PER_WINDOW: usize = 6;

/// A valve command that moves back by more than this from its last turning point has
/// reversed (opening 0..1, 0.1 % of the stroke): smaller wiggles of a modulated opening are
/// no actuator cycle. (The climb's openings are about 0.01, so the band must be far below.)
const VALVE_REVERSAL_HYSTERESIS: f64 = 0.001;

/// Times (s) at which one command signal reverses with hysteresis: a turning point counts,
/// at the sample where the signal has come back from it by more than `hysteresis`.
fn reversal_times(signal: impl IntoIterator<Item = (f64, f64)>, hysteresis: f64) -> Vec<f64> {
    let mut signal = signal.into_iter();
    let Some((_, first)) = signal.next() else { return Vec::new() };
    // direction: +1 rising, -1 falling, 0 before the first move beyond the hysteresis
    let (mut times, mut extreme, mut direction) = (Vec::new(), first, 0.0_f64);
    for (t, x) in signal {
        let d = x - extreme;
        if direction * d > 0.0 {
            extreme = x;
        } else if d.abs() > hysteresis {
            if direction != 0.0 {
                times.push(t);
            }
            direction = d.signum();
            extreme = x;
        }
    }
    times
}

/// Most events of the ascending `times` (s) in any half-open window [t, t + `window_s`).
fn max_in_window(times: &[f64], window_s: f64) -> usize {
    times
        .iter()
        .enumerate()
        .map(|(i, &t)| times[i..].partition_point(|&u| u < t + window_s))
        .max()
        .unwrap_or(0)
}

/// Actuator activity of a 50 Hz log: the most pump starts and valve reversals [front,
/// middle, rear] in any [`DUTY_WINDOW_S`].
#[derive(Debug)]
struct Activity {
    pump_starts: usize,
    valve_reversals: [usize; 3],
}

fn activity(log: &[Row]) -> Activity {
    let starts: Vec<f64> = log
        .windows(2)
        .filter(|w| w[0].pump_speed_rad_s == 0.0 && w[1].pump_speed_rad_s > 0.0)
        .map(|w| w[1].time_s)
        .collect();
    let valve_reversals = [0, 1, 2].map(|v| {
        let times = reversal_times(log.iter().map(|r| (r.time_s, r.valves[v])), VALVE_REVERSAL_HYSTERESIS);
        max_in_window(&times, DUTY_WINDOW_S)
    });
    Activity { pump_starts: max_in_window(&starts, DUTY_WINDOW_S), valve_reversals }
}

/// Asserts the actuator-duty bounds over the whole mission (every phase) and the descent's
/// shut drains, and prints the counts. Bounds in any 60 s: the pump's
/// `pump_switch::max_starts_per_minute` of the controller's minimum on and off times (3),
/// [`MAX_VALVE_REVERSALS_PER_WINDOW`] per valve.
fn assert_actuators_calm(variant: &str, log: &[Row]) {
    let max_starts = max_starts_per_minute(&gains::PUMP_SWITCH);
    for phase in 1..=4 {
        assert!(log.iter().any(|r| r.phase == phase), "{variant}: phase {phase} not flown");
    }
    let a = activity(log);
    println!(
        "{variant}: in any {DUTY_WINDOW_S} s at most {} pump starts, valve reversals {:?}",
        a.pump_starts, a.valve_reversals
    );
    assert!(a.pump_starts as f64 <= max_starts, "{variant}: {a:?}");
    assert!(a.valve_reversals.iter().all(|&n| n <= MAX_VALVE_REVERSALS_PER_WINDOW), "{variant}: {a:?}");
    // Algorithm 1: the descent takes water in only
    let descent: Vec<&Row> = log.iter().filter(|r| r.phase == 1).collect();
    let max_opening = descent.iter().flat_map(|r| r.valves).fold(0.0, f64::max);
    assert_eq!(max_opening, 0.0, "{variant}: a drain opened in the descent");
    assert!(
        descent.windows(2).any(|w| w[0].pump_speed_rad_s == 0.0 && w[1].pump_speed_rad_s > 0.0),
        "{variant}: the descent took no water in"
    );
}

#[test]
fn reversal_count_ignores_wiggles_within_the_hysteresis() {
    let h = 0.02;
    let timed = |x: Vec<f64>| x.into_iter().enumerate().map(|(k, x)| (k as f64, x)).collect::<Vec<_>>();
    assert_eq!(reversal_times(timed(vec![0.0, 0.3, 0.0, 0.3, 0.0]), h), vec![2.0, 3.0, 4.0]);
    assert!(reversal_times(timed(vec![0.0, 0.01, 0.0, 0.01, 0.0]), h).is_empty());
    // a ramp with small noise is one move, its return a reversal
    let ramp: Vec<f64> = (0..100).map(|k| 0.01 * k as f64 + 0.005 * (k % 2) as f64).collect();
    let there_and_back = ramp.iter().chain(ramp.iter().rev()).copied().collect();
    assert_eq!(reversal_times(timed(there_and_back), h).len(), 1);
}

#[test]
fn duty_window_counts_the_busiest_minute_across_any_boundary() {
    // starts 20 s apart: three in any half-open minute, not four at 0, 20, 40, 60
    assert_eq!(max_in_window(&[0.0, 20.0, 40.0, 60.0], 60.0), 3);
    // two bursts of three straddling t = 60 fall in one window
    assert_eq!(max_in_window(&[0.0, 50.0, 55.0, 58.0, 62.0, 65.0, 70.0, 200.0], 60.0), 6);
    assert_eq!(max_in_window(&[], 60.0), 0);
}

/// With every input the plant's truth (ideal sensors: ideal information) and
/// design data that match the plant, the estimates equal the truth within (max, RMS), in the
/// order of [`ESTIMATES`]:
/// - heaviness and mass: the load-cell tracker's transient where the 15 kg/s release starts
///   and ends (about rate / w e^-1 = 18 N, 1.8 kg), and the intake the flow meter reports
///   0.25 s late (its damping and 10 Hz updates: 5 kg/s at the 20 kg/s intake); the levels
///   pull the tanks back within 10 s. The heaviness observer adds its own transient (the
///   drag model and the glide's lift);
/// - CG: 1 mm (a 1 mm error in x_G moves the rest attitude by 0.27 deg);
/// - I_yy: 1e-4 of it; dI_yy/dt: its RMS within 10 kg m^2/s (the rate steps with every pump
///   start and valve move, so the sample-end flows differ from the plant's step means there).
const IDEAL_ESTIMATE_TOLERANCES: [(f64, f64); 6] =
    [(3.0, 0.5), (3.0, 0.5), (1e-3, 1e-4), (1e-3, 1e-4), (63.0, 5.0), (1e3, 10.0)];

/// Largest and RMS error of each estimate against the truth it stands for, over the mission
/// after its first second. The controller's output at t is its sample at t - 0.02 s, made
/// from the plant's outputs of that instant, so each estimate is set against the truth one
/// controller sample earlier.
fn estimate_errors(log: &[Row]) -> [(f64, f64); 6] {
    let pairs: Vec<(&Row, &Row)> = log
        .windows(2)
        .filter(|w| w[1].time_s >= 1.0)
        .map(|w| (&w[0], &w[1]))
        .collect();
    [0, 1, 2, 3, 4, 5].map(|k| {
        let errors: Vec<f64> = pairs.iter().map(|(before, now)| now.estimates[k] - before.truths[k]).collect();
        let max = errors.iter().fold(0.0_f64, |m, e| m.max(e.abs()));
        let rms = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt();
        (max, rms)
    })
}

/// On measurements (the .ssv's sensors: noise, bias, lag, latency, resolution; seed 1)
/// the estimates stay within (max, RMS) of the truth, in the order of [`ESTIMATES`]:
/// - heaviness and mass: 1 kg RMS, the final-altitude criterion's 5 m being 1.3 kg of lift;
///   the levels' 1.2 mm noise is 0.6 kg per tank per sample, pulled in over 10 s, the full
///   middle tank reads at the level sensor's full scale (its noise clipped on one side), and
///   the release's start and end are the load-cell tracker's transient: 5 kg at most;
/// - CG: 0.5 mm RMS (0.13 deg of rest attitude), 2 mm at most;
/// - I_yy: the same levels on the tanks' 10 m lever arms, 1.5e-4 of I_yy RMS; its rate
///   steps with every pump start and valve move.
const MEASURED_ESTIMATE_TOLERANCES: [(f64, f64); 6] =
    [(5.0, 1.0), (5.0, 1.0), (2e-3, 5e-4), (2e-3, 5e-4), (500.0, 100.0), (5e3, 100.0)];

#[test]
fn mission_on_measurements_passes_with_both_controllers() {
    // the sensors of the .ssv: measurements
    let (vpa, frozen) = fly_both(&[]);
    assert_both_fly(" (measured)", &vpa, &frozen, MEASURED_ESTIMATE_TOLERANCES);
}
