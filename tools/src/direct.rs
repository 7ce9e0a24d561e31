//! The monolithic baseline: the models of an .ssp linked into this program and called as
//! Rust, through the same FMI state machine (`fmi2_export::instance::Instance`) the FMUs
//! export, so the master algorithm, the checks and the models are the very same code and
//! only the C boundary (dlopen'ed function pointers, `catch_unwind`, the importer's status
//! and log handling) is left out. `tools bench` runs `master::run` on these slaves with the
//! plan of the FMU run to measure what that boundary costs.

use std::fmt;
use std::path::Path;

use fmi2_export::abi::{fmi2Boolean, fmi2False, fmi2True};
use fmi2_export::instance::{CallError, Instance};
use fmi2_export::{Context, Model};
use fmu_airship::fmu::AirshipFmu;
use fmu_controller::fmu::{ControllerFrozen, ControllerVpa};
use fmu_moc::MocFmu;
use fmu_sbs::SbsFmu;
use fmu_sensors::SensorsFmu;

use airship_cosim::fmi::Fmu;
use airship_cosim::master::{CosimSlave, Plan, Simulation};

/// A refused or failed call of a linked model (the message the FMU would have logged).
#[derive(Debug, Clone, PartialEq)]
pub struct DirectError(String);

impl fmt::Display for DirectError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for DirectError {}

fn checked(result: Result<(), CallError>) -> Result<(), DirectError> {
    result.map_err(|error| match error {
        CallError::Rejected(m) | CallError::Failed(m) | CallError::Discard(m) => DirectError(m),
    })
}

/// One linked model instance; Booleans cross as `fmi2Boolean` like through the C API.
pub struct Direct<M: Model> {
    instance: Instance<M>,
    booleans: Vec<fmi2Boolean>,
}

impl<M: Model> Direct<M> {
    /// A fresh instance seeing `resources` as its unpacked resources folder.
    fn new(resources: &Path) -> Direct<M> {
        Direct {
            instance: Instance::new(Context::detached(Some(resources.to_owned()))),
            booleans: Vec::new(),
        }
    }
}

impl<M: Model> CosimSlave for Direct<M> {
    type Error = DirectError;

    fn setup_experiment(&mut self, start_time: f64, stop_time: f64) -> Result<(), DirectError> {
        checked(self.instance.setup_experiment(start_time, Some(stop_time)))
    }
    fn enter_initialization_mode(&mut self) -> Result<(), DirectError> {
        checked(self.instance.enter_initialization_mode())
    }
    fn exit_initialization_mode(&mut self) -> Result<(), DirectError> {
        checked(self.instance.exit_initialization_mode())
    }
    fn do_step(&mut self, time: f64, step: f64) -> Result<(), DirectError> {
        checked(self.instance.do_step(time, step))
    }
    fn terminate(&mut self) -> Result<(), DirectError> {
        checked(self.instance.terminate())
    }
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), DirectError> {
        checked(self.instance.get_real(vrs, values))
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), DirectError> {
        checked(self.instance.set_real(vrs, values))
    }
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), DirectError> {
        checked(self.instance.get_integer(vrs, values))
    }
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), DirectError> {
        checked(self.instance.set_integer(vrs, values))
    }
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), DirectError> {
        checked(self.instance.get_boolean(vrs, values))
    }
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), DirectError> {
        self.booleans.clear();
        self.booleans.extend(values.iter().map(|&v| if v { fmi2True } else { fmi2False }));
        checked(self.instance.set_boolean(vrs, &self.booleans))
    }
    fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), DirectError> {
        checked(self.instance.set_string(vrs, values))
    }
}

/// Any of the workspace's models, chosen by model identifier; boxed like an FMU's instance.
pub enum DirectSlave {
    Airship(Box<Direct<AirshipFmu>>),
    Sbs(Box<Direct<SbsFmu>>),
    Sensors(Box<Direct<SensorsFmu>>),
    ControllerVpa(Box<Direct<ControllerVpa>>),
    ControllerFrozen(Box<Direct<ControllerFrozen>>),
    Moc(Box<Direct<MocFmu>>),
}

/// Whether `fmu` was built from the linked model `M`: None if it is another model, an error
/// if it is `M` built from another interface (GUID).
pub fn same_interface<M: Model>(fmu: &Fmu) -> Option<Result<(), DirectError>> {
    let md = fmu.model_description();
    if md.co_simulation.model_identifier != M::MODEL_IDENTIFIER {
        return None;
    }
    Some(if md.guid == M::GUID {
        Ok(())
    } else {
        Err(DirectError(format!(
            "FMU '{}' has GUID {}, the linked model {}: rebuild the FMUs (tools build)",
            M::MODEL_IDENTIFIER,
            md.guid,
            M::GUID
        )))
    })
}

/// The linked model of `fmu`, refused if the FMU was built from another interface (GUID).
fn linked<M: Model>(fmu: &Fmu, wrap: fn(Box<Direct<M>>) -> DirectSlave) -> Option<Result<DirectSlave, DirectError>> {
    same_interface::<M>(fmu).map(|same| same.map(|()| wrap(Box::new(Direct::new(&fmu.directory().join("resources"))))))
}

impl DirectSlave {
    /// A fresh instance of the model linked into this program that `fmu` was built from.
    pub fn for_fmu(fmu: &Fmu) -> Result<DirectSlave, DirectError> {
        linked::<AirshipFmu>(fmu, DirectSlave::Airship)
            .or_else(|| linked::<SbsFmu>(fmu, DirectSlave::Sbs))
            .or_else(|| linked::<SensorsFmu>(fmu, DirectSlave::Sensors))
            .or_else(|| linked::<ControllerVpa>(fmu, DirectSlave::ControllerVpa))
            .or_else(|| linked::<ControllerFrozen>(fmu, DirectSlave::ControllerFrozen))
            .or_else(|| linked::<MocFmu>(fmu, DirectSlave::Moc))
            .unwrap_or_else(|| {
                Err(DirectError(format!(
                    "no model with identifier '{}' is linked into tools",
                    fmu.model_description().co_simulation.model_identifier
                )))
            })
    }
}

/// Fresh direct slaves for every component of `simulation`, in the order of `plan`.
pub fn slaves(simulation: &Simulation, plan: &Plan) -> Result<Vec<DirectSlave>, DirectError> {
    assert_eq!(simulation.fmus().len(), plan.components.len(), "one FMU per component");
    simulation.fmus().iter().map(DirectSlave::for_fmu).collect()
}

/// Forwards a call to the model inside.
macro_rules! each {
    ($slave:expr, $s:ident => $call:expr) => {
        match $slave {
            DirectSlave::Airship($s) => $call,
            DirectSlave::Sbs($s) => $call,
            DirectSlave::Sensors($s) => $call,
            DirectSlave::ControllerVpa($s) => $call,
            DirectSlave::ControllerFrozen($s) => $call,
            DirectSlave::Moc($s) => $call,
        }
    };
}

impl CosimSlave for DirectSlave {
    type Error = DirectError;

    fn setup_experiment(&mut self, start_time: f64, stop_time: f64) -> Result<(), DirectError> {
        each!(self, s => s.setup_experiment(start_time, stop_time))
    }
    fn enter_initialization_mode(&mut self) -> Result<(), DirectError> {
        each!(self, s => s.enter_initialization_mode())
    }
    fn exit_initialization_mode(&mut self) -> Result<(), DirectError> {
        each!(self, s => s.exit_initialization_mode())
    }
    fn do_step(&mut self, time: f64, step: f64) -> Result<(), DirectError> {
        each!(self, s => s.do_step(time, step))
    }
    fn terminate(&mut self) -> Result<(), DirectError> {
        each!(self, s => s.terminate())
    }
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), DirectError> {
        each!(self, s => s.get_real(vrs, values))
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), DirectError> {
        each!(self, s => s.set_real(vrs, values))
    }
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), DirectError> {
        each!(self, s => s.get_integer(vrs, values))
    }
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), DirectError> {
        each!(self, s => s.set_integer(vrs, values))
    }
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), DirectError> {
        each!(self, s => s.get_boolean(vrs, values))
    }
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), DirectError> {
        each!(self, s => s.set_boolean(vrs, values))
    }
    fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), DirectError> {
        each!(self, s => s.set_string(vrs, values))
    }
}

/// Fresh direct slaves of the nominal system's four models, `wrap` choosing the controller.
#[cfg(test)]
pub fn nominal<C: Model>(resources: &Path, wrap: fn(Box<Direct<C>>) -> DirectSlave) -> Vec<DirectSlave> {
    vec![
        DirectSlave::Airship(Box::new(Direct::new(resources))),
        DirectSlave::Sbs(Box::new(Direct::new(resources))),
        DirectSlave::Sensors(Box::new(Direct::new(resources))),
        wrap(Box::new(Direct::new(resources))),
    ]
}

#[cfg(test)]
mod tests {
    use std::alloc::{GlobalAlloc, Layout, System as SystemAllocator};
    use std::cell::Cell;
    use std::io;

    use super::*;
    use crate::nominal_sources;
    use airship_cosim::master::{run, Options, Recorder};

    thread_local! {
        static COUNTING: Cell<bool> = const { Cell::new(false) };
        static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
    }

    /// The system allocator, counting the allocations of the thread that asked for it.
    struct Counting;

    // SAFETY: forwards to the system allocator; the thread-locals are const-initialised
    // Cells, so touching them does not allocate.
    unsafe impl GlobalAlloc for Counting {
        unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
            if COUNTING.with(Cell::get) {
                ALLOCATIONS.with(|n| n.set(n.get() + 1));
            }
            SystemAllocator.alloc(layout)
        }
        unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
            SystemAllocator.dealloc(ptr, layout)
        }
        unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
            if COUNTING.with(Cell::get) {
                ALLOCATIONS.with(|n| n.set(n.get() + 1));
            }
            SystemAllocator.realloc(ptr, layout, new_size)
        }
    }

    #[global_allocator]
    static ALLOCATOR: Counting = Counting;

    /// Counts the allocations between two recorded rows (one row per base step).
    struct Window {
        rows: u64,
        from_row: u64,
        to_row: u64,
        counted: Option<u64>,
    }

    impl Recorder for Window {
        fn header(&mut self, _: &[String]) -> io::Result<()> {
            Ok(())
        }
        fn row(&mut self, _: f64, _: &[f64]) -> io::Result<()> {
            self.rows += 1;
            if self.rows == self.from_row {
                ALLOCATIONS.with(|n| n.set(0));
                COUNTING.with(|c| c.set(true));
            } else if self.rows == self.to_row {
                COUNTING.with(|c| c.set(false));
                self.counted = Some(ALLOCATIONS.with(Cell::get));
            }
            Ok(())
        }
    }

    #[test]
    fn a_thousand_master_steps_of_the_mission_allocate_nothing() {
        // The mission system from its sources, every output recorded at every base step.
        let options = Options { stop_time: Some(12.0), record_interval: 0.01, ..Options::default() };
        let plan = nominal_sources::plan::<ControllerVpa>(&options);
        let slaves = nominal::<ControllerVpa>(&nominal_sources::resources(), DirectSlave::ControllerVpa);
        // Warm-up: the first second (buffers reach their size, lazily built state is built).
        let mut window = Window { rows: 0, from_row: 101, to_row: 1101, counted: None };
        let summary = run(&plan, slaves, &mut window).unwrap();
        assert_eq!(summary.steps, 1200);
        assert_eq!(window.counted, Some(0), "allocations in 1000 base steps after the first second");
    }
}
