//! Mission controller of the cargo airship with seawater ballast (SPEC 7, paper section 3).
//!
//! Plain safe Rust building blocks, one job each: [`phase`] (mission phase machine), [`pid`]
//! (discrete PID), [`ballast_plan`] (the water a cargo transfer needs and where it goes), [`pump_switch`] (pump start/stop with minimum times), [`law`] (the control laws of Algorithm 1), [`allocation`] (bounded
//! front/rear drain allocation), [`inverse`] (flows to pump and valve commands through the
//! ballast system's own laws), [`gains`] (every tuning value), [`low_pass`] (the first-order filter they share), [`valve_positioner`] (the middle drain's
//! deadband). [`fmu`] wraps them as the
//! FMUs [`fmu::ControllerVpa`] and [`fmu::ControllerFrozen`].

pub mod allocation;
pub mod ballast_plan;
pub mod design;
pub mod estimation;
pub mod fmu;
pub mod gains;
pub mod inverse;
pub mod law;
pub mod low_pass;
pub mod phase;
pub mod physics;
pub mod pid;
pub mod pump_switch;
pub mod valve_positioner;
