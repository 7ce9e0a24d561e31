//! An FMU opened for co-simulation: its files, its model description and its loaded binary,
//! shared by all instances created from it.

use std::path::Path;
use std::sync::Arc;

use super::archive::FmuDirectory;
use super::error::Result;
use super::functions::Fmi2Library;
use super::model_description::ModelDescription;
use super::slave::{Logging, Slave};

/// Platform folder and library suffix of this build's binaries inside an FMU.
const PLATFORM: &str = "linux64";
const LIBRARY_SUFFIX: &str = ".so";

/// What the instances of one FMU share. Field order matters: the library is unloaded before
/// the unpacked files are removed.
pub(super) struct FmuShared {
    pub library: Fmi2Library,
    pub model_description: ModelDescription,
    pub directory: FmuDirectory,
}

/// A `.fmu` archive or unpacked folder, ready to instantiate. Cheap to clone and shareable
/// across threads; the files and the library stay until the last clone and instance are gone.
#[derive(Clone)]
pub struct Fmu {
    shared: Arc<FmuShared>,
}

impl Fmu {
    /// Opens `path` (a `.fmu` zip, unpacked into a temporary directory, or an unpacked folder),
    /// parses modelDescription.xml and loads `binaries/linux64/<modelIdentifier>.so`.
    pub fn open(path: &Path) -> Result<Fmu> {
        let directory = FmuDirectory::open(path)?;
        let model_description =
            ModelDescription::from_file(&directory.path().join("modelDescription.xml"))?;
        let binary = directory
            .path()
            .join("binaries")
            .join(PLATFORM)
            .join(format!(
                "{}{LIBRARY_SUFFIX}",
                model_description.co_simulation.model_identifier
            ));
        let library = Fmi2Library::load(&binary)?;
        Ok(Fmu {
            shared: Arc::new(FmuShared {
                library,
                model_description,
                directory,
            }),
        })
    }

    pub fn model_description(&self) -> &ModelDescription {
        &self.shared.model_description
    }

    /// Where the FMU's files are (the temporary directory for an archive).
    pub fn directory(&self) -> &Path {
        self.shared.directory.path()
    }

    /// A new Co-Simulation instance (fmi2Instantiate with the GUID and the resources URI).
    pub fn instantiate(&self, instance_name: &str, logging: Logging) -> Result<Slave> {
        Slave::instantiate(Arc::clone(&self.shared), instance_name, logging)
    }
}
