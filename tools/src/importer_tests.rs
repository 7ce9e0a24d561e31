//! The importer (`airship_cosim::fmi`) against a real FMU: the workspace's moc FMU, built with its `export` feature
//! and bundled into a folder (modelDescription.xml from the export layer's writer +
//! binaries/linux64/moc.so) whose path contains a space, so the resource URI is escaped.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use fmu_moc::{MocParams, MocPipe, ValveFlow};

use airship_cosim::fmi::{BaseType, FmiError, Fmu, Logging, ModelDescription, Slave, Status};

const NO_LOG: Logging = Logging {
    logging_on: false,
    echo: false,
};

/// The moc FMU as `tools build` bundles it, unpacked into a folder whose name has a space.
fn moc_folder() -> &'static Path {
    static FOLDER: OnceLock<PathBuf> = OnceLock::new();
    FOLDER.get_or_init(|| crate::test_fmus::unpacked("moc", "moc fmu"))
}

fn real(fmu: &Fmu, name: &str) -> u32 {
    fmu.model_description()
        .value_reference(name, BaseType::Real)
        .unwrap()
}

fn initialized(fmu: &Fmu, name: &str) -> Slave {
    let mut slave = fmu.instantiate(name, NO_LOG).unwrap();
    slave.setup_experiment(None, 0.0, Some(2.0)).unwrap();
    slave.enter_initialization_mode().unwrap();
    slave.exit_initialization_mode().unwrap();
    slave
}

/// The reaction force at every communication point of the reference closure, 1 ms steps.
fn reaction_force_history(slave: &mut Slave, force: u32, steps: usize) -> Vec<f64> {
    let step = 1e-3;
    let mut history = Vec::with_capacity(steps);
    let mut value = [0.0];
    for k in 0..steps {
        slave.do_step(k as f64 * step, step).unwrap();
        slave.get_real(&[force], &mut value).unwrap();
        history.push(value[0]);
    }
    history
}

#[test]
fn outputs_through_the_c_api_equal_the_direct_model_call() {
    let fmu = Fmu::open(moc_folder()).unwrap();
    assert_eq!(
        fmu.model_description().co_simulation.model_identifier,
        "moc"
    );
    let force = real(&fmu, "reaction_force");
    let mut slave = initialized(&fmu, "moc");
    let through_fmi = reaction_force_history(&mut slave, force, 500);

    let mut direct = MocPipe::new(MocParams::default()).unwrap();
    let expected: Vec<f64> = (0..500)
        .map(|k| {
            direct
                .advance_to(k as f64 * 1e-3 + 1e-3, ValveFlow::Profile)
                .unwrap();
            direct.reaction_force_n()
        })
        .collect();
    assert_eq!(through_fmi, expected);
    // The closure produces the water-hammer surge of the reference case (4.507 kN peak).
    let peak = through_fmi.iter().cloned().fold(f64::MIN, f64::max);
    assert!((4400.0..4600.0).contains(&peak), "peak {peak} N");
    slave.terminate().unwrap();
}

#[test]
fn integer_and_boolean_parameters_round_trip_and_select_the_input_mode() {
    let fmu = Fmu::open(moc_folder()).unwrap();
    let md = fmu.model_description();
    let cells = md.value_reference("cells", BaseType::Integer).unwrap();
    let external = md
        .value_reference("external_valve_flow", BaseType::Boolean)
        .unwrap();
    let flow_in = real(&fmu, "valve_flow_in");
    let flow = real(&fmu, "valve_flow");

    let mut slave = fmu.instantiate("moc", NO_LOG).unwrap();
    slave.setup_experiment(None, 0.0, None).unwrap();
    slave.enter_initialization_mode().unwrap();
    slave.set_integer(&[cells], &[50]).unwrap();
    slave.set_boolean(&[external], &[true]).unwrap();
    slave.set_real(&[flow_in], &[0.01]).unwrap();
    slave.exit_initialization_mode().unwrap();
    let (mut n, mut ext) = ([0], [false]);
    slave.get_integer(&[cells], &mut n).unwrap();
    slave.get_boolean(&[external], &mut ext).unwrap();
    assert_eq!((n, ext), ([50], [true]));

    // Driven by the input: the valve flow follows the held input, not the built-in closure.
    slave.set_real(&[flow_in], &[0.004]).unwrap();
    slave.do_step(0.0, 0.5).unwrap();
    let mut q = [0.0];
    slave.get_real(&[flow], &mut q).unwrap();
    assert_eq!(q, [0.004]);
}

#[test]
fn a_rejected_call_is_an_error_with_function_status_and_the_logged_reason() {
    let fmu = Fmu::open(moc_folder()).unwrap();
    let duration = real(&fmu, "closure_duration");
    let mut slave = fmu.instantiate("pipe 1", NO_LOG).unwrap();
    slave.setup_experiment(None, 0.0, None).unwrap();
    slave.enter_initialization_mode().unwrap();
    slave.set_real(&[duration], &[0.0]).unwrap();
    let Err(FmiError::Call {
        instance,
        function,
        status,
        messages,
    }) = slave.exit_initialization_mode()
    else {
        panic!("a zero closure duration must be refused");
    };
    assert_eq!(instance, "pipe 1");
    assert_eq!(function, "fmi2ExitInitializationMode");
    assert_eq!(status, Status::Error);
    assert!(
        messages
            .iter()
            .any(|m| m.status == Status::Error && m.message.contains("closure_duration")),
        "{messages:?}"
    );

    // Unknown value reference: the FMU refuses it, and the error text carries its reason.
    let mut value = [0.0];
    let error = slave
        .get_real(&[999_999], &mut value)
        .unwrap_err()
        .to_string();
    assert!(
        error.starts_with("pipe 1: fmi2GetReal returned fmi2Error\n  [pipe 1] fmi2Error"),
        "{error}"
    );
}

#[test]
fn a_wrong_guid_is_refused_at_instantiation() {
    let folder = tempfile::Builder::new()
        .prefix("moc wrong guid")
        .tempdir()
        .unwrap();
    let xml = std::fs::read_to_string(moc_folder().join("modelDescription.xml")).unwrap();
    let guid = ModelDescription::parse(&xml, Path::new("modelDescription.xml"))
        .unwrap()
        .guid;
    std::fs::write(
        folder.path().join("modelDescription.xml"),
        xml.replace(&guid, "{00000000-0000-0000-0000-000000000000}"),
    )
    .unwrap();
    let binaries = folder.path().join("binaries/linux64");
    std::fs::create_dir_all(&binaries).unwrap();
    std::fs::copy(
        moc_folder().join("binaries/linux64/moc.so"),
        binaries.join("moc.so"),
    )
    .unwrap();

    let fmu = Fmu::open(folder.path()).unwrap();
    let Err(FmiError::Instantiate { messages, .. }) = fmu.instantiate("moc", NO_LOG) else {
        panic!("a GUID mismatch must be refused");
    };
    assert!(
        messages.iter().any(|m| m.message.contains("GUID")),
        "{messages:?}"
    );
}

#[test]
fn a_zipped_fmu_is_unpacked_and_removed_after_the_last_instance() {
    use std::io::Write;
    let scratch = tempfile::tempdir().unwrap();
    let archive = scratch.path().join("moc.fmu");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&archive).unwrap());
    for name in ["modelDescription.xml", "binaries/linux64/moc.so"] {
        zip.start_file(name, zip::write::SimpleFileOptions::default())
            .unwrap();
        zip.write_all(&std::fs::read(moc_folder().join(name)).unwrap())
            .unwrap();
    }
    zip.finish().unwrap();

    let fmu = Fmu::open(&archive).unwrap();
    let unpacked = fmu.directory().to_owned();
    let mut slave = initialized(&fmu, "zipped");
    drop(fmu);
    // The instance keeps the files and the library alive.
    assert!(unpacked.join("binaries/linux64/moc.so").exists());
    slave.do_step(0.0, 1e-3).unwrap();
    drop(slave);
    assert!(!unpacked.exists());
}

#[test]
fn instances_in_four_threads_give_the_results_of_one() {
    let fmu = Fmu::open(moc_folder()).unwrap();
    let force = real(&fmu, "reaction_force");
    let single = reaction_force_history(&mut initialized(&fmu, "single"), force, 300);
    let threads: Vec<_> = (0..4)
        .map(|i| {
            let mut slave = initialized(&fmu, &format!("thread {i}"));
            std::thread::spawn(move || reaction_force_history(&mut slave, force, 300))
        })
        .collect();
    for thread in threads {
        assert_eq!(thread.join().unwrap(), single);
    }
}
