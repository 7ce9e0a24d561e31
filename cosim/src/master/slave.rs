//! What the master needs of a co-simulation slave: the FMI 2.0 CS calls it makes, by value
//! reference. Implemented for the FMI importer's [`Slave`] (an FMU through its C API); a
//! model linked directly into the program can implement it too (the monolithic baseline),
//! so that both run through the same algorithm.

use crate::fmi::{FmiError, Slave};

pub trait CosimSlave {
    type Error: std::error::Error + Send + Sync + 'static;

    /// fmi2SetupExperiment without a tolerance.
    fn setup_experiment(&mut self, start_time: f64, stop_time: f64) -> Result<(), Self::Error>;
    fn enter_initialization_mode(&mut self) -> Result<(), Self::Error>;
    fn exit_initialization_mode(&mut self) -> Result<(), Self::Error>;
    /// Advances from `time` by `step`; outputs are valid at `time + step` afterwards.
    fn do_step(&mut self, time: f64, step: f64) -> Result<(), Self::Error>;
    fn terminate(&mut self) -> Result<(), Self::Error>;

    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Self::Error>;
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Self::Error>;
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Self::Error>;
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Self::Error>;
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), Self::Error>;
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), Self::Error>;
    /// Only for String parameters before initialization.
    fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), Self::Error>;
}

impl CosimSlave for Slave {
    type Error = FmiError;

    fn setup_experiment(&mut self, start_time: f64, stop_time: f64) -> Result<(), FmiError> {
        Slave::setup_experiment(self, None, start_time, Some(stop_time))
    }
    fn enter_initialization_mode(&mut self) -> Result<(), FmiError> {
        Slave::enter_initialization_mode(self)
    }
    fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        Slave::exit_initialization_mode(self)
    }
    fn do_step(&mut self, time: f64, step: f64) -> Result<(), FmiError> {
        Slave::do_step(self, time, step)
    }
    fn terminate(&mut self) -> Result<(), FmiError> {
        Slave::terminate(self)
    }
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), FmiError> {
        Slave::get_real(self, vrs, values)
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmiError> {
        Slave::set_real(self, vrs, values)
    }
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), FmiError> {
        Slave::get_integer(self, vrs, values)
    }
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmiError> {
        Slave::set_integer(self, vrs, values)
    }
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), FmiError> {
        Slave::get_boolean(self, vrs, values)
    }
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmiError> {
        Slave::set_boolean(self, vrs, values)
    }
    fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), FmiError> {
        Slave::set_string(self, vrs, values)
    }
}
