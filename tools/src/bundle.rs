//! `tools build`: compile the FMU crates in release mode with their `export` feature and
//! bundle each as a .fmu (modelDescription.xml, binaries/linux64/<id>.so, resources/).

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context as _, Result};
use zip::write::SimpleFileOptions;

use crate::fmus::{self, FmuSpec};
use airship_cosim::ssp::SsdVariant;

/// Separate from the workspace's own target folder: the `export` feature changes the crates.
fn fmu_target_dir() -> PathBuf {
    fmus::workspace_root().join("target").join("fmu")
}

/// One cargo invocation per FMU: a model crate may depend on another (the controller uses the
/// ballast laws of fmu-sbs), and that dependency must not carry its own `export` symbols.
/// The library is bundled right after its build, before another build can replace it.
fn cargo_build(spec: &FmuSpec) -> Result<()> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let mut features = vec![format!("{}/export", spec.package)];
    features.extend(spec.features.iter().map(|f| format!("{}/{f}", spec.package)));
    let status = Command::new(&cargo)
        .current_dir(fmus::workspace_root())
        .args(["build", "--release", "--lib", "--target-dir"])
        .arg(fmu_target_dir())
        .args(["-p", spec.package, "--features", &features.join(",")])
        .status()
        .with_context(|| format!("cannot run {cargo}"))?;
    if !status.success() {
        bail!("cargo build of {} failed ({status})", spec.package);
    }
    Ok(())
}

fn shared_library(spec: &FmuSpec) -> PathBuf {
    fmu_target_dir().join("release").join(format!("lib{}.so", spec.package.replace('-', "_")))
}

fn add_file(zip: &mut zip::ZipWriter<File>, name: &str, bytes: &[u8]) -> Result<()> {
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    zip.start_file(name, options)?;
    zip.write_all(bytes)?;
    Ok(())
}

fn add_folder(zip: &mut zip::ZipWriter<File>, folder: &Path, prefix: &str) -> Result<()> {
    let mut entries: Vec<_> = std::fs::read_dir(folder)
        .with_context(|| format!("cannot read {}", folder.display()))?
        .collect::<Result<_, _>>()?;
    entries.sort_by_key(|e| e.file_name());
    for entry in entries {
        let name = format!("{prefix}/{}", entry.file_name().to_string_lossy());
        if entry.file_type()?.is_dir() {
            add_folder(zip, &entry.path(), &name)?;
        } else {
            let bytes = std::fs::read(entry.path()).with_context(|| format!("cannot read {}", entry.path().display()))?;
            add_file(zip, &name, &bytes)?;
        }
    }
    Ok(())
}

/// Write `<out>/<id>.fmu` from the built library.
fn bundle(spec: &FmuSpec, xml: &str, out: &Path) -> Result<PathBuf> {
    let library = shared_library(spec);
    let binary = std::fs::read(&library).with_context(|| format!("cannot read {}", library.display()))?;
    let path = out.join(format!("{}.fmu", spec.model_identifier));
    let file = File::create(&path).with_context(|| format!("cannot create {}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    add_file(&mut zip, "modelDescription.xml", xml.as_bytes())?;
    add_file(&mut zip, &format!("binaries/linux64/{}.so", spec.model_identifier), &binary)?;
    if let Some(resources) = spec.resources {
        add_folder(&mut zip, &fmus::workspace_root().join(resources), "resources")?;
    }
    zip.finish()?;
    Ok(path)
}

/// The packaged systems: (file stem, controller FMU) for each of our controllers.
pub const SYSTEMS: [(&str, &str); 2] = [("cargo_airship_vpa", "controller_vpa"), ("cargo_airship_frozen", "controller_frozen")];

/// The sensors a packaged system flies with: the sensors FMU's defaults (noise, bias, lag;
/// `ssp/sensors.ssv`), or ideal sensors that pass the truth through (`ssp/ideal/sensors.ssv`:
/// the ideal-information configuration, comparable with the paper).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Sensors {
    Measured,
    Ideal,
}

impl Sensors {
    pub const ALL: [Sensors; 2] = [Sensors::Measured, Sensors::Ideal];

    /// What the file stem of a system adds for this configuration.
    pub fn suffix(self) -> &'static str {
        match self {
            Sensors::Measured => "",
            Sensors::Ideal => "_ideal",
        }
    }

    /// `name` (a system's stem or a controller's) in this configuration.
    pub fn named(self, name: &str) -> String {
        format!("{name}{}", self.suffix())
    }

    pub fn label(self) -> &'static str {
        match self {
            Sensors::Measured => "measured",
            Sensors::Ideal => "ideal",
        }
    }

    /// What a reader of results needs to know about this configuration.
    pub fn description(self) -> &'static str {
        match self {
            Sensors::Measured => {
                "the controllers read the sensors FMU's outputs with their noise, bias, lag and \
                 resolution (sensor seed 1; the noise study draws its own seeds)"
            }
            Sensors::Ideal => {
                "ideal information: every sensor reading is its truth, as the paper's controller \
                 used the simulation's own values"
            }
        }
    }

    /// The folder of this configuration's sensors.ssv.
    fn ssv_dir(self, ssp: &Path) -> PathBuf {
        match self {
            Sensors::Measured => ssp.to_owned(),
            Sensors::Ideal => ssp.join("ideal"),
        }
    }
}

/// What the file of the OMSimulator variant of a system adds to its stem.
const OMSIMULATOR_SUFFIX: &str = "_omsimulator";

/// Package `ssp/SystemStructure.ssd` (or its `variant`) with its .ssv files (the sensors' of
/// `sensors`), the plant FMUs from `fmu_dir` and `controller` as its controller into `out`.
pub fn package_system(out: &Path, variant: SsdVariant, sensors: Sensors, fmu_dir: &Path, controller: &Path) -> Result<()> {
    let ssp = fmus::workspace_root().join("ssp");
    let airship = fmu_dir.join("airship.fmu");
    let sbs = fmu_dir.join("sbs.fmu");
    let sensors_fmu = fmu_dir.join("sensors.fmu");
    let packaged = [
        airship_cosim::ssp::PackagedFmu { source: "resources/airship.fmu", path: &airship },
        airship_cosim::ssp::PackagedFmu { source: "resources/sbs.fmu", path: &sbs },
        airship_cosim::ssp::PackagedFmu { source: "resources/sensors.fmu", path: &sensors_fmu },
        airship_cosim::ssp::PackagedFmu { source: "resources/controller.fmu", path: controller },
    ];
    let ssv = [ssp.join("airship.ssv"), ssp.join("sbs.ssv"), sensors.ssv_dir(&ssp).join("sensors.ssv")];
    let ssv: Vec<&Path> = ssv.iter().map(PathBuf::as_path).collect();
    airship_cosim::ssp::write_ssp(out, &ssp.join("SystemStructure.ssd"), variant, &packaged, &ssv)
        .with_context(|| format!("packaging {}", out.display()))?;
    eprintln!("wrote {}", out.display());
    Ok(())
}

/// Package each system of ours (`SYSTEMS`) in each sensor configuration into `out` from the
/// FMUs in `fmu_dir`: the .ssd as written (`<stem><suffix>.ssp`) and its OMSimulator variant
/// (`<stem><suffix>_omsimulator.ssp`). Returns the paths of the former.
pub fn package_systems(out: &Path, fmu_dir: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let mut paths = Vec::new();
    for (stem, controller) in SYSTEMS {
        let controller = fmu_dir.join(format!("{controller}.fmu"));
        for sensors in Sensors::ALL {
            let stem = sensors.named(stem);
            let path = out.join(format!("{stem}.ssp"));
            package_system(&path, SsdVariant::AsWritten, sensors, fmu_dir, &controller)?;
            let omsimulator = out.join(format!("{stem}{OMSIMULATOR_SUFFIX}.ssp"));
            package_system(&omsimulator, SsdVariant::OmSimulator, sensors, fmu_dir, &controller)?;
            paths.push(path);
        }
    }
    Ok(paths)
}

/// Build and bundle the FMUs (all, or those named in `only`) into `out`, and refresh the
/// checked-in modelDescription/ files. Returns the paths of the .fmu files.
pub fn build(out: &Path, only: &[String]) -> Result<Vec<PathBuf>> {
    let specs = fmus::all();
    for name in only {
        if !specs.iter().any(|s| s.model_identifier == name) {
            let known: Vec<&str> = specs.iter().map(|s| s.model_identifier).collect();
            bail!("unknown FMU '{name}'; known: {}", known.join(", "));
        }
    }
    let selected: Vec<&FmuSpec> =
        specs.iter().filter(|s| only.is_empty() || only.iter().any(|n| n == s.model_identifier)).collect();
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;

    let mut written = Vec::new();
    for spec in selected {
        cargo_build(spec)?;
        let xml = (spec.model_description)();
        let contract = fmus::checked_in_model_description(spec.model_identifier);
        std::fs::create_dir_all(contract.parent().unwrap())?;
        if std::fs::read_to_string(&contract).ok().as_deref() != Some(xml.as_str()) {
            std::fs::write(&contract, &xml).with_context(|| format!("cannot write {}", contract.display()))?;
            eprintln!("updated {}", contract.display());
        }
        let path = bundle(spec, &xml, out)?;
        eprintln!("wrote {}", path.display());
        written.push(path);
    }
    Ok(written)
}
