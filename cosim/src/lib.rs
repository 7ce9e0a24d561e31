#![doc = include_str!("../README.md")]

pub mod dispersion;
pub mod flight;
pub mod fmi;
pub mod interrupt;
pub mod master;
pub mod metrics;
pub mod ssp;
pub mod stats;
mod unpack;

pub use flight::{fly, judge, judge_equilibrium, Columns, Flight, ACCEPTANCE_COLUMNS};
pub use master::{MasterError, Options, Recorder, RunSummary, Simulation};
pub use metrics::{Acceptance, Equilibrium};

/// A `component.variable=value` override for [`Options::parameters`]; `{}` prints the
/// shortest text that reads back to the same f64, so the override reproduces the value
/// exactly.
pub fn parameter(name: &str, value: impl std::fmt::Display) -> String {
    format!("{name}={value}")
}
