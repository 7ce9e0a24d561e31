//! The cargo-airship plant (SPEC 5; paper section 2): six-degree-of-freedom variable-property
//! dynamics about the fixed body origin O_b, ISA atmosphere, fixed-helium-volume ballonet,
//! added mass, full-range aerodynamics from a coefficient table, and cargo release.
//!
//! Modules, each with one job:
//! - [`atmosphere`]: ISA troposphere.
//! - [`ballonet`]: envelope, helium and ballonet air; buoyancy and static heaviness.
//! - [`mass_properties`]: mass, first moment and inertia about O_b; M_R and M_R_dot.
//! - [`added_mass`]: M_A and the convective wrench W_A,c (paper eq. 7).
//! - [`rigid_body`]: eq. 3 with the Coriolis matrix of Fossen Thm 3.2; attitude kinematics.
//! - [`spd_solve`]: the solve of eq. 3 through the 3x3 Schur complement of its mass matrix.
//! - [`rk4`]: the integrator.
//! - [`spline`], [`aero_table`]: the coefficient table, its generator and CSV format.
//! - [`aerodynamics`]: aerodynamic wrench with fin damping.
//! - [`cargo`]: cargo release and load-cell force.
//! - [`params`], [`airship`]: the plant as a whole.
//! - [`fmu`]: the FMI 2.0 CS wrapper (`airship`).
//!
//! See README.md for the modelling decisions.

pub mod added_mass;
pub mod aero_table;
pub mod aerodynamics;
pub mod airship;
pub mod atmosphere;
pub mod ballonet;
pub mod cargo;
pub mod fmu;
pub mod mass_properties;
pub mod params;
#[cfg(test)]
mod recorded_trajectory;
pub mod rigid_body;
pub mod rk4;
pub mod spd_solve;
pub mod spline;

pub use airship::{Airship, AirshipError, AirshipInputs, AirshipOutputs};
pub use params::{AirshipParams, InitialState, ParamError};

/// Standard gravity (SPEC 4).
pub const GRAVITY_M_S2: f64 = 9.80665;
