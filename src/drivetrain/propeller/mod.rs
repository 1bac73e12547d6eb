//! The marine propeller load FMU (`marine_propeller`): the open-water map
//! Q = K_Q(J)·ρ·n²·D⁵ from shaft speed and ship speed to shaft torque.
//!
//! One FMU, one folder: [`physics`] (parameters and the map), [`fmu`] (the
//! [`FmuModel`](beveloid_fmi::fmi::FmuModel)), [`variables`] (its table); the generated
//! `modelDescription.xml` and `variables.md` sit beside them.

#[cfg(feature = "fmu")]
pub mod fmu;
pub mod physics;
#[cfg(feature = "fmu")]
pub mod variables;

#[cfg(feature = "fmu")]
pub use fmu::{PropellerFmu, PropellerFmuParams, PropellerOutputs};
pub use physics::PropellerParams;
