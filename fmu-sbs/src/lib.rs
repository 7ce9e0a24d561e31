//! Seawater ballast system (`sbs`) of the cargo airship: pump and suction pipe, three tanks,
//! drain valves, actuator servos, reduced line inertance, exchange-momentum wrench and the
//! ballast mass properties (SPEC section 6; paper sections 2.2, 2.5, 3.2.3, Table 4).
//!
//! Plain safe Rust; [`Sbs`] is the model, the modules are its parts. The controller reuses
//! [`pump::Pump::speed_for_flow_rad_s`], [`pump::static_head_m`] and
//! [`drain::Drain::opening_for_flow`]. Body axes FRD from O_b, SI units.

pub mod ballast_mass;
pub mod commands;
mod design_parameters;
pub mod drain;
pub mod exchange_momentum;
pub mod fmu;
pub mod line_inertance;
pub mod params;
pub mod pump;
pub mod sbs;
pub mod servo;
pub mod tanks;
pub mod wrench;

pub use fmu::SbsFmu;
pub use params::{ParamError, SbsParams};
pub use sbs::{Sbs, SbsInputs, SbsOutputs, StepError, StepReport};

/// Standard gravity (SPEC section 4).
pub const G: f64 = 9.80665;
