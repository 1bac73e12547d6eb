//! The electric drive motor FMU (`drive_motor`): a PI speed controller with anti-windup, the
//! torque–speed limit min(T_rated, P_rated/|ω|) and a first-order torque response.
//!
//! One FMU, one folder: [`physics`] (parameters and controller state), [`fmu`] (the
//! [`FmuModel`](beveloid_fmi::fmi::FmuModel)), [`variables`] (its table); the generated
//! `modelDescription.xml` and `variables.md` sit beside them.

#[cfg(feature = "fmu")]
pub mod fmu;
pub mod physics;
#[cfg(feature = "fmu")]
pub mod variables;

#[cfg(feature = "fmu")]
pub use fmu::{MotorFmu, MotorFmuParams, MotorOutputs, MAX_SUBSTEPS_PER_CALL};
pub use physics::{MotorParams, MotorState};
