//! The FMUs that sit around the gear pair in a marine drivetrain co-simulation chain, one
//! folder each: an electric drive motor with a speed controller ([`motor`], `drive_motor`), a
//! propeller load ([`propeller`], `marine_propeller`) and a flexible shaft ([`shaft`],
//! `flexible_shaft`). Each cdylib under `fmus/` exports one of them with
//! [`export_fmi2!`](beveloid_fmi::export_fmi2).

#[cfg(feature = "fmu")]
pub mod fmu;
pub mod motor;
pub mod propeller;
pub mod shaft;

#[cfg(feature = "fmu")]
pub use fmu::DrivetrainFmuError;
