//! SSP 1.0 system descriptions: read `SystemStructure.ssd` and `.ssv` parameter sets (with
//! `file:line` in every error), open a packaged `.ssp` or an unpacked folder, check the
//! system against its FMUs, and write `.ssp` packages.
//!
//! ```text
//! let package = SspPackage::open(Path::new("out/ssp/airship_vpa.ssp"))?;
//! let fmu = package.component_fmu("controller")?;             // resources/..., checked
//! let connections = resolve_connections(&package.system, &model_descriptions)?;
//! let values = binding_assignments(&package.system.components[0], &model_descriptions[0])?;
//! write_ssp(out, Path::new("ssp/SystemStructure.ssd"), SsdVariant::AsWritten, &[PackagedFmu { source, path }], &[ssv])?;
//! ```

mod error;
mod package;
mod ssd;
mod ssv;
mod validate;
mod variant;
mod xml;

pub use error::SspError;
pub use package::{write_ssp, PackagedFmu, SsdVariant, SspPackage};
pub use ssd::System;
pub use ssv::ParameterValue;
pub use validate::{
    assignment_from_text, binding_assignments, resolve_connections, Assignment, ResolvedConnection,
};

#[cfg(any(test, feature = "fixtures"))]
#[doc(hidden)]
pub mod fixtures;
#[cfg(test)]
mod tests;
