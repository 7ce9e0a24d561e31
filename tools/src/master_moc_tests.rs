//! The master's runs of the two-moc system through the FMI C API (the moc FMU as `tools
//! build` bundles it), checked against the analytic coupling delay.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use airship_cosim::master::{MasterError, Options, Simulation};
use airship_cosim::ssp::fixtures::{step_size_hint, two_moc_ssd, write_system, B_SSV};

/// The moc FMU as `tools build` bundles it, unpacked.
fn moc_fmu() -> &'static Path {
    static FOLDER: OnceLock<PathBuf> = OnceLock::new();
    FOLDER.get_or_init(|| crate::test_fmus::unpacked("moc", "moc"))
}

/// An unpacked two-moc package (B's annotations and b.ssv given) with the moc FMU copied in
/// (a link would lead outside the package, which opening refuses).
fn two_moc_package(b_annotations: &str, ssv: &str) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    write_system(dir.path(), &two_moc_ssd(b_annotations), ssv);
    std::fs::create_dir(dir.path().join("resources")).unwrap();
    std::fs::copy(crate::test_fmus::path("moc"), dir.path().join("resources").join("moc.fmu")).unwrap();
    dir
}

/// The built-in closure of the moc defaults: Q(t) = Q0 (1 + cos(pi t / t_v)) / 2.
fn closure_flow_m3_s(t: f64) -> f64 {
    let (q0, t_v) = (0.01, 0.25);
    if t <= 0.0 {
        q0
    } else if t >= t_v {
        0.0
    } else {
        0.5 * q0 * (1.0 + (std::f64::consts::PI * t / t_v).cos())
    }
}

/// (time, A.valve_flow, B.valve_flow) of every row of a CSV written by the master.
fn flows(csv: &Path) -> Vec<(f64, f64, f64)> {
    let text = std::fs::read_to_string(csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (a, b) = (column("A.valve_flow"), column("B.valve_flow"));
    lines
        .map(|line| {
            let values: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
            (values[0], values[a], values[b])
        })
        .collect()
}

fn run_two_moc(
    b_annotations: &str,
    options: &Options,
) -> (Vec<(f64, f64, f64)>, tempfile::TempDir) {
    let package = two_moc_package(b_annotations, B_SSV);
    let simulation = Simulation::open(package.path(), &[]).unwrap();
    let csv = package.path().join("out.csv");
    let summary = simulation.run_to_csv(options, &csv).unwrap();
    assert_eq!(summary.steps, 100);
    (flows(&csv), package)
}

#[test]
fn b_sees_as_valve_flow_one_macro_step_late() {
    let options = Options {
        record_interval: 0.005,
        ..Options::default()
    };
    let (rows, _package) = run_two_moc("", &options);
    assert_eq!(rows.len(), 101);
    for (k, &(t, a, b)) in rows.iter().enumerate() {
        assert_eq!(t, (k as f64 * 5e6) / 1e9);
        assert!(
            (a - closure_flow_m3_s(t)).abs() < 1e-15,
            "A at t = {t}: {a}"
        );
        // B's valve flow over step k-1 is the input held from A's output at t_{k-1}.
        let expected = if k == 0 { 0.01 } else { rows[k - 1].1 };
        assert_eq!(b, expected, "B at t = {t}");
    }
    // The delay is visible: mid-closure the two differ by about h dQ/dt.
    let (_, a, b) = rows[25];
    assert!(b - a > 1e-4, "A {a}, B {b}");
}

#[test]
fn b_at_twice_the_base_step_holds_and_lags_by_its_own_macro_step() {
    let options = Options {
        record_interval: 0.005,
        ..Options::default()
    };
    let (rows, _package) = run_two_moc(&step_size_hint("0.01"), &options);
    for (k, &(t, _, b)) in rows.iter().enumerate() {
        // B steps at even k from A's output at that time, transferred when k is even; its
        // latest completed step (ending at the even k' <= k) started at k' - 2.
        let started = (k / 2 * 2).checked_sub(2);
        let expected = started.map_or(0.01, |s| rows[s].1);
        assert_eq!(b, expected, "B at t = {t}");
    }
}

#[test]
fn parameters_from_ssv_and_overrides_reach_the_fmus() {
    // Without the binding B runs its own closure and equals A; an override can set it back.
    let options = Options {
        record_interval: 0.05,
        parameters: vec!["B.external_valve_flow=false".into()],
        ..Options::default()
    };
    let (rows, _package) = run_two_moc("", &options);
    assert!(rows.iter().all(|&(_, a, b)| a == b));
    let options = Options {
        parameters: vec!["A.closure_duration=0.1".into(), "A.unknown=1".into()],
        ..Options::default()
    };
    let package = two_moc_package("", B_SSV);
    let error = Simulation::open(package.path(), &[])
        .unwrap()
        .plan(&options)
        .err()
        .unwrap()
        .to_string();
    assert_eq!(
        error,
        "parameter override 'A.unknown=1': no variable of that name in FMU 'moc'"
    );
}

#[test]
fn a_failing_fmu_stops_the_run_and_the_csv_is_complete_up_to_the_failure() {
    // Explicit quasi-steady friction is unstable when R |Q| > B: with the declared largest
    // friction factor (1) a 13.5 mm pipe is past that at Q0 = 0.01 m3/s (14 mm stays stable
    // to 0.5 s, as in tests/test_master_python.py): once B's valve moves the state grows
    // until it overflows, and the FMU's step fails.
    let ssv = B_SSV.replace(
        "</ssv:Parameters>",
        r#"  <ssv:Parameter name="friction_factor"><ssv:Real value="1.0"/></ssv:Parameter>
  <ssv:Parameter name="pipe_diameter"><ssv:Real value="0.0135"/></ssv:Parameter>
  </ssv:Parameters>"#,
    );
    let package = two_moc_package("", &ssv);
    let simulation = Simulation::open(package.path(), &[]).unwrap();
    let csv = package.path().join("out.csv");
    let options = Options {
        record_interval: 0.01,
        ..Options::default()
    };
    let error = simulation.run_to_csv(&options, &csv).err().unwrap();
    let MasterError::Component {
        component, time, ..
    } = &error
    else {
        panic!("{error}")
    };
    assert_eq!(component, "B");
    let message = error.to_string();
    assert!(
        message.contains("fmi2DoStep returned fmi2Error"),
        "{message}"
    );
    assert!(message.contains("non-finite"), "{message}");
    let rows = flows(&csv);
    // Every row up to the failed step's start is there, each complete, and none after.
    let last = rows.last().unwrap().0;
    assert!(*time > 0.02 && *time < 0.5, "failed at {time}");
    assert!(
        last <= *time && *time - last < 0.01,
        "last row {last}, failure at {time}"
    );
    assert_eq!(rows.len(), (last / 0.01).round() as usize + 1);
}

#[test]
fn runs_in_parallel_threads_are_independent_and_deterministic() {
    let package = two_moc_package(&step_size_hint("0.01"), B_SSV);
    let simulation = Simulation::open(package.path(), &[]).unwrap();
    let options = |duration: &str| Options {
        record_interval: 0.005,
        parameters: vec![format!("A.closure_duration={duration}")],
        ..Options::default()
    };
    let csv = |name: &str| package.path().join(name);
    simulation
        .run_to_csv(&options("0.25"), &csv("alone.csv"))
        .unwrap();
    std::thread::scope(|scope| {
        for (duration, name) in [("0.25", "a.csv"), ("0.1", "b.csv"), ("0.25", "c.csv")] {
            let (simulation, options, path) = (&simulation, options(duration), csv(name));
            scope.spawn(move || simulation.run_to_csv(&options, &path).unwrap());
        }
    });
    let alone = std::fs::read(csv("alone.csv")).unwrap();
    assert_eq!(std::fs::read(csv("a.csv")).unwrap(), alone);
    assert_eq!(std::fs::read(csv("c.csv")).unwrap(), alone);
    assert_ne!(std::fs::read(csv("b.csv")).unwrap(), alone);
}

#[test]
fn a_replaced_fmu_is_used_and_checked() {
    let package = two_moc_package("", B_SSV);
    std::fs::remove_file(package.path().join("resources").join("moc.fmu")).unwrap();
    let error = Simulation::open(package.path(), &[])
        .err()
        .unwrap()
        .to_string();
    assert!(
        error.ends_with("component 'A': FMU 'resources/moc.fmu' is missing from the package"),
        "{error}"
    );

    let both = [
        ("A".to_owned(), moc_fmu().to_owned()),
        ("B".to_owned(), moc_fmu().to_owned()),
    ];
    let simulation = Simulation::open(package.path(), &both).unwrap();
    let csv = package.path().join("out.csv");
    simulation.run_to_csv(&Options::default(), &csv).unwrap();
    assert_eq!(flows(&csv).len(), 6);

    let error = Simulation::open(package.path(), &[("X".to_owned(), moc_fmu().to_owned())])
        .err()
        .unwrap();
    assert!(
        error
            .to_string()
            .starts_with("cannot replace the FMU of 'X': no such component"),
        "{error}"
    );
    let not_an_fmu = package.path().join("b.ssv");
    let error = Simulation::open(
        package.path(),
        &[("A".into(), not_an_fmu), ("B".into(), moc_fmu().to_owned())],
    )
    .err()
    .unwrap()
    .to_string();
    assert!(
        error.contains("component 'A': ") && error.contains("b.ssv: not a readable zip archive"),
        "{error}"
    );
}
