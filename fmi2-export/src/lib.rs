//! FMI 2.0 Co-Simulation export layer shared by every FMU crate of the workspace.
//!
//! A model is a struct whose FMI variables are declared with `#[derive(Fmi2Model)]` and which
//! implements [`Model`]; `export_fmu!(Type)` then emits the complete FMI 2.0 CS function set.
//! Everything FMI lives here: the C ABI ([`abi`]), the instance state machine checked on every
//! call ([`instance`]), pointer and panic handling at the C boundary ([`ffi`]), FMU state
//! save/restore/serialization, logging through `"%s"`, and the modelDescription.xml writer.
//! See README.md for the rules a model can rely on.

pub mod abi;
mod context;
pub mod dependencies;
pub mod ffi;
pub mod instance;
pub mod model_description;
pub mod units;
pub mod variables;
mod work;

#[doc(hidden)]
pub mod export;

pub use context::Context;
pub use work::{internal_steps, StepWork, MAX_INTERNAL_STEPS_PER_DO_STEP, STEP_ROUNDING};
pub use fmi2_export_derive::Fmi2Model;
pub use model_description::model_description_xml;
pub use variables::{BaseType, Causality, Initial, Start, Variability, VariableInfo, Variables};

/// Re-exported for the derive macro's generated code.
#[doc(hidden)]
pub use serde;

/// A failure of the model, reported to the importer as `fmi2Error` with this message logged.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelError(pub String);

impl ModelError {
    pub fn new(message: impl Into<String>) -> Self {
        ModelError(message.into())
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ModelError {}

impl From<String> for ModelError {
    fn from(message: String) -> Self {
        ModelError(message)
    }
}

impl From<&str> for ModelError {
    fn from(message: &str) -> Self {
        ModelError(message.to_owned())
    }
}

/// The behaviour of a co-simulation model. The variables themselves are plain struct fields
/// declared with `#[derive(Fmi2Model)]`; the export layer reads and writes them directly.
pub trait Model:
    Variables + Default + Clone + serde::Serialize + serde::de::DeserializeOwned + Send + 'static
{
    /// Called when initialization ends (and when outputs are read during initialization):
    /// validate the parameters beyond their declared min/max, build the internal state and
    /// compute the outputs at the start time.
    fn initialize(&mut self, ctx: &Context) -> Result<(), ModelError>;

    /// Advance from `time` by `step` (> 0, possibly tiny). Outputs must be valid at `time + step`.
    fn do_step(&mut self, ctx: &Context, time: f64, step: f64) -> Result<(), ModelError>;

    /// The work a DoStep of `step` seconds would take, for a model whose work grows with the
    /// step (internal steps, cell updates). The layer refuses a step over the model's limit
    /// before calling [`Model::do_step`], with a message naming the amount. `None`: the work
    /// per DoStep does not depend on its size. It must depend on `step` and the parameters
    /// alone and not decrease as `step` grows: the layer checks again only a step longer than
    /// the longest one accepted since a parameter was last set.
    fn step_work(&self, _step: f64) -> Option<StepWork> {
        None
    }

    /// Recompute outputs that depend directly on inputs (declared with `depends_on`), called
    /// before outputs are read after inputs were set.
    fn update_outputs(&mut self) {}
}
