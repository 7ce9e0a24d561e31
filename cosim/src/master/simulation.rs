//! An .ssp opened for running through the FMI C API: the package, each component's FMU
//! (opened once per file, shared by its instances), checked against the system. Runs are
//! independent (fresh instances each time), so one `Simulation` can serve parallel runs.

use std::path::{Path, PathBuf};

use crate::fmi::{Fmu, Logging, ModelDescription, Start};
use crate::ssp::{resolve_connections, ParameterValue, ResolvedConnection, SspError, SspPackage, System};

use super::error::MasterError;
use super::plan::{Options, Plan};
use super::record::{csv_bytes_at_most, free_bytes, CsvRecorder, Recorder};
use super::run::{run, RunSummary};

pub struct Simulation {
    package: SspPackage,
    fmus: Vec<Fmu>,
    connections: Vec<ResolvedConnection>,
    /// How the FMU instances log (default: errors and warnings kept, nothing echoed).
    pub logging: Logging,
}

impl Simulation {
    /// Opens the .ssp (zip, folder or .ssd) with the FMU of each component named in
    /// `replacements` (component name, FMU file) used instead of its `source` (a
    /// controller swap), and checks the connections against the FMUs.
    pub fn open(ssp: &Path, replacements: &[(String, PathBuf)]) -> Result<Simulation, MasterError> {
        let package = SspPackage::open(ssp)?;
        let system = &package.system;
        for (name, _) in replacements {
            if system.component(name).is_none() {
                let known: Vec<&str> = system.components.iter().map(|c| c.name.as_str()).collect();
                return Err(MasterError::Plan(format!(
                    "cannot replace the FMU of '{name}': no such component in {} (components: {})",
                    system.file.display(),
                    known.join(", ")
                )));
            }
        }
        let mut opened: Vec<(PathBuf, Fmu)> = Vec::new();
        let mut fmus = Vec::with_capacity(system.components.len());
        for component in &system.components {
            let path = match replacements
                .iter()
                .find(|(name, _)| *name == component.name)
            {
                Some((_, path)) => path.clone(),
                None => package.component_fmu(&component.name)?,
            };
            let fmu = match opened.iter().find(|(p, _)| *p == path) {
                Some((_, fmu)) => fmu.clone(),
                None => {
                    let fmu = Fmu::open(&path).map_err(|source| SspError::Fmu {
                        location: component.location.clone(),
                        component: component.name.clone(),
                        source: Box::new(source),
                    })?;
                    opened.push((path, fmu.clone()));
                    fmu
                }
            };
            fmus.push(fmu);
        }
        let models: Vec<&ModelDescription> = fmus.iter().map(Fmu::model_description).collect();
        let connections = resolve_connections(system, &models)?;
        Ok(Simulation {
            package,
            fmus,
            connections,
            logging: Logging {
                logging_on: false,
                echo: false,
            },
        })
    }

    pub fn system(&self) -> &System {
        &self.package.system
    }

    /// The FMU of each component, in .ssd order (clones share one loaded binary).
    pub fn fmus(&self) -> &[Fmu] {
        &self.fmus
    }

    /// The value the nominal run gives a Real or Integer parameter `component.variable`: its
    /// last .ssv binding in the system, else the start value in the component's FMU.
    pub fn nominal(&self, component: &str, variable: &str) -> Result<f64, MasterError> {
        let system = self.system();
        let Some(index) = system.component_index(component) else {
            return Err(MasterError::Plan(format!("the system has no component '{component}'")));
        };
        let comp = &system.components[index];
        let bound = comp.parameter_bindings.iter().flat_map(|b| &b.set.parameters).rfind(|p| p.name == variable);
        if let Some(p) = bound {
            return match p.value {
                ParameterValue::Real(v) => Ok(v),
                ParameterValue::Integer(v) => Ok(f64::from(v)),
                _ => Err(MasterError::Plan(format!("{component}.{variable} is bound to a non-numeric value"))),
            };
        }
        let found = self.fmus[index]
            .model_description()
            .variable(variable)
            .map_err(|e| MasterError::Plan(e.to_string()))?;
        match found.start {
            Some(Start::Real(v)) => Ok(v),
            Some(Start::Integer(v)) => Ok(f64::from(v)),
            _ => Err(MasterError::Plan(format!("{component}.{variable} has no numeric start value"))),
        }
    }

    /// The resolved run for `options` (for a caller that brings its own slaves).
    pub fn plan(&self, options: &Options) -> Result<Plan, MasterError> {
        let models: Vec<&ModelDescription> = self.fmus.iter().map(Fmu::model_description).collect();
        Plan::new(self.system(), &models, &self.connections, options)
    }

    /// One run with fresh FMU instances (named after their components).
    pub fn run(
        &self,
        options: &Options,
        recorder: &mut dyn Recorder,
    ) -> Result<RunSummary, MasterError> {
        self.run_plan(&self.plan(options)?, recorder)
    }

    /// [`Simulation::run`] streaming the rows to the CSV file `path` (created, with its
    /// folder, only once the options have been checked, and the disk found to have room for
    /// every row).
    pub fn run_to_csv(&self, options: &Options, path: &Path) -> Result<RunSummary, MasterError> {
        let plan = self.plan(options)?;
        let folder = match path.parent() {
            Some(parent) if !parent.as_os_str().is_empty() => parent,
            _ => Path::new("."),
        };
        std::fs::create_dir_all(folder).map_err(|e| {
            std::io::Error::new(e.kind(), format!("cannot create {}: {e}", folder.display()))
        })?;
        let needed = csv_bytes_at_most(plan.rows(), plan.columns.len());
        let free = free_bytes(folder)?;
        if needed > free {
            return Err(MasterError::Plan(format!(
                "{}: the run would write up to {} MB ({} rows of {} columns), more than the {} MB free there; \
                 shorten --stop-time or lengthen --record-interval",
                path.display(),
                needed / 1_000_000,
                plan.rows(),
                plan.columns.len() + 1,
                free / 1_000_000
            )));
        }
        self.run_plan(&plan, &mut CsvRecorder::create(path)?)
    }

    fn run_plan(
        &self,
        plan: &Plan,
        recorder: &mut dyn Recorder,
    ) -> Result<RunSummary, MasterError> {
        let slaves = self
            .fmus
            .iter()
            .zip(&plan.components)
            .map(|(fmu, component)| {
                fmu.instantiate(&component.name, self.logging)
                    .map_err(|source| MasterError::Component {
                        component: component.name.clone(),
                        time: plan.start_time,
                        cause: Box::new(source),
                    })
            })
            .collect::<Result<Vec<_>, _>>()?;
        run(plan, slaves, recorder)
    }
}
