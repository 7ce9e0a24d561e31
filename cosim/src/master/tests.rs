//! The master's call order on scripted slaves. (Its runs of real FMUs through the FMI C API,
//! checked against the analytic coupling delay, are tools' tests: tools builds the FMUs.)

use std::cell::RefCell;
use std::path::Path;
use std::rc::Rc;

use super::*;
use super::run::RunSummary;
use crate::fmi::ModelDescription;
use crate::ssp::fixtures::step_size_hint;
use crate::ssp::{resolve_connections, System};

// ---------------------------------------------------------------------------------------
// Scripted slaves: `echo` has input u (vr 0), outputs y = the u it stepped with (vr 1) and
// z = its time after the step (vr 2), parameter gain (vr 3) multiplying y.

const ECHO_XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="echo" guid="{echo}">
  <CoSimulation modelIdentifier="echo"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="z" valueReference="2" causality="output" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="gain" valueReference="3" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

fn echo_ssd(c_annotations: &str) -> String {
    format!(
        r#"<ssd:SystemStructureDescription version="1.0" name="echoes">
  <ssd:System name="s">
    <ssd:Elements>
      <ssd:Component name="P" source="p.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"/>
          <ssd:Connector name="z" kind="output"/>
        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="C" source="c.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"/>
          <ssd:Connector name="y" kind="output"/>
        </ssd:Connectors>{c_annotations}
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="P" startConnector="z" endElement="C" endConnector="u"/>
      <ssd:Connection startElement="C" startConnector="y" endElement="P" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.04">
    <ssd:Annotations><ssc:Annotation type="com.opensimulationplatform">
      <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.01"/></osp:Algorithm>
    </ssc:Annotation></ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>"#
    )
}

#[derive(Debug)]
struct Refused(String);

impl std::fmt::Display for Refused {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Refused {}

type Trace = Rc<RefCell<Vec<String>>>;

struct Echo {
    name: &'static str,
    trace: Trace,
    u: f64,
    y: f64,
    z: f64,
    gain: f64,
    fail_from: f64,
}

impl Echo {
    fn log(&self, call: String) {
        self.trace
            .borrow_mut()
            .push(format!("{}.{call}", self.name));
    }
}

impl CosimSlave for Echo {
    type Error = Refused;
    fn setup_experiment(&mut self, start: f64, stop: f64) -> Result<(), Refused> {
        self.log(format!("setup({start},{stop})"));
        Ok(())
    }
    fn enter_initialization_mode(&mut self) -> Result<(), Refused> {
        self.log("enter".into());
        Ok(())
    }
    fn exit_initialization_mode(&mut self) -> Result<(), Refused> {
        self.log("exit".into());
        Ok(())
    }
    fn do_step(&mut self, time: f64, step: f64) -> Result<(), Refused> {
        self.log(format!("step({time},{step})"));
        if time >= self.fail_from {
            return Err(Refused(format!("{} refuses to step at {time}", self.name)));
        }
        self.y = self.gain * self.u;
        self.z = time + step;
        Ok(())
    }
    fn terminate(&mut self) -> Result<(), Refused> {
        self.log("terminate".into());
        Ok(())
    }
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Refused> {
        for (vr, value) in vrs.iter().zip(values.iter_mut()) {
            *value = match vr {
                1 => self.y,
                2 => self.z,
                _ => return Err(Refused(format!("get {vr}"))),
            };
        }
        self.log(format!("get({vrs:?})={values:?}"));
        Ok(())
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Refused> {
        self.log(format!("set({vrs:?})={values:?}"));
        for (vr, &value) in vrs.iter().zip(values) {
            match vr {
                0 => self.u = value,
                3 => self.gain = value,
                _ => return Err(Refused(format!("set {vr}"))),
            }
        }
        Ok(())
    }
    fn get_integer(&mut self, _: &[u32], _: &mut [i32]) -> Result<(), Refused> {
        unreachable!("echo has no Integer variables")
    }
    fn set_integer(&mut self, _: &[u32], _: &[i32]) -> Result<(), Refused> {
        unreachable!("echo has no Integer variables")
    }
    fn get_boolean(&mut self, _: &[u32], _: &mut [bool]) -> Result<(), Refused> {
        unreachable!("echo has no Boolean variables")
    }
    fn set_boolean(&mut self, _: &[u32], _: &[bool]) -> Result<(), Refused> {
        unreachable!("echo has no Boolean variables")
    }
    fn set_string(&mut self, _: &[u32], _: &[&str]) -> Result<(), Refused> {
        unreachable!("echo has no String variables")
    }
}

/// Rows kept in memory.
#[derive(Default)]
struct Rows {
    header: Vec<String>,
    rows: Vec<(f64, Vec<f64>)>,
}

impl Recorder for Rows {
    fn header(&mut self, columns: &[String]) -> std::io::Result<()> {
        self.header = columns.to_vec();
        Ok(())
    }
    fn row(&mut self, time: f64, values: &[f64]) -> std::io::Result<()> {
        self.rows.push((time, values.to_vec()));
        Ok(())
    }
}

fn echo_plan(c_annotations: &str, options: &Options) -> Result<Plan, MasterError> {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.ssd");
    std::fs::write(&path, echo_ssd(c_annotations)).unwrap();
    let system = System::from_file(&path).unwrap();
    let echo = ModelDescription::parse(ECHO_XML, Path::new("echo.xml")).unwrap();
    let connections = resolve_connections(&system, &[&echo, &echo]).unwrap();
    Plan::new(&system, &[&echo, &echo], &connections, options)
}

fn echoes(trace: &Trace, fail_from: f64) -> Vec<Echo> {
    ["P", "C"]
        .into_iter()
        .map(|name| Echo {
            name,
            trace: Rc::clone(trace),
            u: 0.0,
            y: 0.0,
            z: 0.0,
            gain: 1.0,
            fail_from: if name == "C" {
                fail_from
            } else {
                f64::INFINITY
            },
        })
        .collect()
}

#[test]
fn the_call_order_is_libcosims_jacobi_with_sample_and_hold() {
    let options = Options {
        record_interval: 0.01,
        outputs: Some(vec!["C.z".into(), "P.z".into()]),
        parameters: vec!["C.gain=2".into()],
        ..Options::default()
    };
    let plan = echo_plan(&step_size_hint("0.02"), &options).unwrap();
    assert_eq!((plan.steps, plan.components[1].multiplier), (4, 2));
    let trace = Trace::default();
    let mut rows = Rows::default();
    let summary = run(&plan, echoes(&trace, f64::INFINITY), &mut rows).unwrap();
    assert_eq!(
        summary,
        RunSummary {
            steps: 4,
            end_time: 0.04,
            rows: 5
        }
    );

    let t = |k| plan.clock.time(k);
    let step = |name: &str, k: u64, m: u64| format!("{name}.step({},{})", t(k), t(k + m) - t(k));
    let mut expected: Vec<String> = [
        // setup, parameters, initialization mode, N = 2 propagation passes
        "P.setup(0,0.04)",
        "C.setup(0,0.04)",
        "C.set([3])=[2.0]",
        "P.enter",
        "C.enter",
        "P.get([2])=[0.0]",
        "C.get([1, 2])=[0.0, 0.0]",
        "P.set([0])=[0.0]",
        "C.set([0])=[0.0]",
        "P.get([2])=[0.0]",
        "C.get([1, 2])=[0.0, 0.0]",
        "P.set([0])=[0.0]",
        "C.set([0])=[0.0]",
        "P.exit",
        "C.exit",
        "P.get([2])=[0.0]",
        "C.get([1, 2])=[0.0, 0.0]",
    ]
    .map(String::from)
    .to_vec();
    expected.extend([
        // k = 0: both step from the initial transfer; only P's step ends at k = 1, and the
        // transfers wait for k to be a multiple of lcm(1, 2) = 2.
        "P.set([0])=[0.0]".to_owned(),
        step("P", 0, 1),
        "C.set([0])=[0.0]".to_owned(),
        step("C", 0, 2),
        format!("P.get([2])=[{:?}]", t(1)),
        // k = 1: P alone; its input did not change, so it is not set again.
        step("P", 1, 1),
        format!("P.get([2])=[{:?}]", t(2)),
        format!("C.get([1, 2])=[0.0, {:?}]", t(2)),
        // k = 2: both, each from the other's output at t_2 (C's y = 2 u = 0 from its first step).
        "P.set([0])=[0.0]".to_owned(),
        step("P", 2, 1),
        format!("C.set([0])=[{:?}]", t(2)),
        step("C", 2, 2),
        format!("P.get([2])=[{:?}]", t(2) + (t(3) - t(2))),
        step("P", 3, 1),
        format!("P.get([2])=[{:?}]", t(3) + (t(4) - t(3))),
        format!("C.get([1, 2])=[{:?}, {:?}]", 2.0 * t(2), t(4)),
        "P.terminate".to_owned(),
        "C.terminate".to_owned(),
    ]);
    assert_eq!(*trace.borrow(), expected);

    assert_eq!(rows.header, ["C.z", "P.z"]);
    // C's outputs are held between its steps: at t_1 the row still shows C's z from t_0.
    let c_z: Vec<(f64, f64)> = rows.rows.iter().map(|(time, v)| (*time, v[0])).collect();
    assert_eq!(
        c_z,
        [
            (t(0), 0.0),
            (t(1), 0.0),
            (t(2), t(2)),
            (t(3), t(2)),
            (t(4), t(4))
        ]
    );
}

#[test]
fn a_failing_step_stops_the_run_and_keeps_the_rows_until_then() {
    let options = Options {
        record_interval: 0.01,
        ..Options::default()
    };
    let plan = echo_plan("", &options).unwrap();
    let trace = Trace::default();
    let mut rows = Rows::default();
    let error = run(&plan, echoes(&trace, 0.02), &mut rows).err().unwrap();
    assert_eq!(
        error.to_string(),
        "component 'C' failed at t = 0.02 s: C refuses to step at 0.02"
    );
    let times: Vec<f64> = rows.rows.iter().map(|(t, _)| *t).collect();
    assert_eq!(times, [0.0, 0.01, 0.02]);
    let t = |k| plan.clock.time(k);
    assert_eq!(
        *trace.borrow().last().unwrap(),
        format!("C.step({},{})", t(2), t(3) - t(2))
    );
    assert!(!trace
        .borrow()
        .iter()
        .any(|call| call.ends_with("terminate")));
}

#[test]
fn a_non_finite_connected_output_is_blamed_on_the_component_that_produced_it() {
    let options = Options {
        record_interval: 0.01,
        ..Options::default()
    };
    let plan = echo_plan("", &options).unwrap();
    let trace = Trace::default();
    let mut slaves = echoes(&trace, f64::INFINITY);
    slaves[1].gain = f64::NAN; // C's y = gain u is NaN after its first step
    let mut rows = Rows::default();
    let error = run(&plan, slaves, &mut rows).err().unwrap();
    assert_eq!(
        error.to_string(),
        "component 'C' failed at t = 0.01 s: output 'y' is NaN, which the connection to P.u would carry"
    );
    // P never received it: its last input set is the initial 0.
    let sets: Vec<String> = trace.borrow().iter().filter(|c| c.starts_with("P.set(")).cloned().collect();
    assert!(sets.iter().all(|call| call == "P.set([0])=[0.0]"), "{sets:?}");
    assert_eq!(rows.rows.len(), 1);
}

#[test]
fn absurd_stop_times_are_refused_naming_the_option() {
    let stop = |stop_time: f64| {
        let options = Options {
            stop_time: Some(stop_time),
            ..Options::default()
        };
        echo_plan("", &options).err().map(|e| e.to_string())
    };
    assert_eq!(stop(f64::INFINITY).unwrap(), "--stop-time inf: not a finite time");
    assert_eq!(stop(f64::NAN).unwrap(), "--stop-time NaN: not a finite time");
    for (absurd, shown) in [(1e300, "1e300"), (1e19, "1e19"), (1e7 + 1.0, "10000001")] {
        assert_eq!(
            stop(absurd).unwrap(),
            format!("--stop-time {shown}: the run would last more than 1e7 s")
        );
    }
    assert_eq!(stop(-1.0).unwrap(), "--stop-time -1: not after the start time 0 s");
    assert_eq!(stop(1e7), None);
}

#[test]
fn plans_refuse_bad_options_naming_them() {
    let plan = |annotations: &str, options: Options| {
        echo_plan(annotations, &options).err().unwrap().to_string()
    };
    let error = plan(&step_size_hint("0.015"), Options::default());
    let line = 1 + echo_ssd(&step_size_hint("0.015"))
        .lines()
        .position(|l| l.contains("StepSizeHint"))
        .unwrap();
    assert!(
        error.ends_with(&format!(
            "s.ssd:{line}: component 'C': step size hint 0.015 s is not an integer multiple of the base step 0.01 s"
        )),
        "{error}"
    );
    let overrides = |text: &str| Options {
        parameters: vec![text.into()],
        ..Options::default()
    };
    assert_eq!(
        plan("", overrides("X.gain=2")),
        "parameter override 'X.gain=2': no component 'X' (components: P, C)"
    );
    assert_eq!(
        plan("", overrides("C.gian=2")),
        "parameter override 'C.gian=2': no variable of that name in FMU 'echo'"
    );
    assert_eq!(
        plan("", overrides("C.gain")),
        "parameter override 'C.gain': expected component.variable=value"
    );
    assert_eq!(
        plan("", overrides("C.y=2")),
        "parameter override 'C.y=2': variable of causality output cannot be set (only parameters and inputs)"
    );
    let outputs = Options {
        outputs: Some(vec!["C.w".into()]),
        ..Options::default()
    };
    assert_eq!(
        plan("", outputs),
        "recorded variable 'C.w': no variable of that name in FMU 'echo'"
    );
    let record = Options {
        record_interval: 0.015,
        ..Options::default()
    };
    assert_eq!(
        plan("", record),
        "record interval 0.015 s is not an integer multiple of the base step 0.01 s"
    );
}

#[test]
fn the_grid_is_integer_nanoseconds_like_libcosim() {
    let plan = echo_plan(
        "",
        &Options {
            stop_time: Some(0.3),
            ..Options::default()
        },
    )
    .unwrap();
    // 0.1 + 0.2 accumulated in f64 would give 0.30000000000000004.
    assert_eq!(plan.clock.time(30), 0.3);
    assert_eq!(plan.steps, 30);
    // A stop time off the grid by less than 1 % of a step ends on the step before it.
    let plan = echo_plan(
        "",
        &Options {
            stop_time: Some(0.30005),
            ..Options::default()
        },
    )
    .unwrap();
    assert_eq!(plan.steps, 30);
    let plan = echo_plan(
        "",
        &Options {
            stop_time: Some(0.3002),
            ..Options::default()
        },
    )
    .unwrap();
    assert_eq!(plan.steps, 31);
}
