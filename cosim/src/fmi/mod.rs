//! FMI 2.0 Co-Simulation importer: the Rust master and `fit-leff` load FMUs through it.
//!
//! ```text
//! let fmu = Fmu::open(Path::new("out/moc.fmu"))?;           // zip or unpacked folder
//! let flow = fmu.model_description().value_reference("valve_flow", BaseType::Real)?;
//! let mut slave = fmu.instantiate("moc", Logging { logging_on: false, echo: false })?;
//! slave.setup_experiment(None, 0.0, Some(2.0))?;
//! slave.enter_initialization_mode()?;
//! slave.exit_initialization_mode()?;
//! slave.do_step(0.0, 1e-3)?;
//! let mut q = [0.0];
//! slave.get_real(&[flow], &mut q)?;
//! ```
//!
//! The C ABI types are `fmi2_export::abi` (shared with the export layer); the function-pointer
//! table is [`functions`]. The variadic logger callback is C (`csrc/fmi2_logger.c`, built by
//! build.rs), forwarding to [`logger`]. Decision: fmi2Warning counts as success (its message
//! is printed to stderr with the instance name and kept in the instance log); fmi2Discard, fmi2Error, fmi2Fatal and fmi2Pending are errors.

mod archive;
mod error;
mod fmu;
mod functions;
mod logger;
mod model_description;
mod slave;

pub use error::{FmiError, Status};
pub use fmu::Fmu;
pub(crate) use model_description::line_of;
pub use model_description::{
    BaseType, Causality, ModelDescription, ScalarVariable, Start, Variability,
};
pub use slave::{Logging, Slave};

