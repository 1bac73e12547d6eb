//! Crossed beveloid gear pair: an 8-DOF nonlinear gear-dynamics model (docs/model.md), the
//! drivetrain models around it, and the simulation API the FMUs, the command line and the
//! Python package all run.
//!
//! The physics is pure Rust: [`params`] (the parameter set), [`geometry`] (direction cosines and
//! beveloid slice geometry), [`mesh`] (the time-varying mesh excitation seen by the dynamics),
//! [`dynamics`] (the equations of motion), [`solver`] (Runge–Kutta integrators) and
//! [`simulation`] (the gear pair's simulation: state, stepping, saved states, its variable
//! table). [`surface`] holds the fractal (Weierstrass–Mandelbrot) tooth flanks, their backlash
//! and transmission error; [`friction`] the Xu–Kahraman EHL friction coefficient; [`drivetrain`]
//! the motor, propeller and shaft that sit around the pair in co-simulation chains.
//!
//! Features (none by default, so the library alone pulls in no FMI, command-line or plotting
//! crate): `fmu` adds each model's `FmuModel` adapter for the model-free FMI layer of
//! `beveloid-fmi` ([`simulation::fmu`], `drivetrain::*::fmu`), which the FMU crates under
//! `fmus/` export; `analysis` adds [`analysis`], the nonlinear-dynamics tools (Poincaré maps,
//! spectra, motion classification, bifurcation sweeps), which run the gear through its adapter.
//! The variable-table types, the state framing and the message number text are
//! `beveloid-interface`'s, re-exported as [`variables`], [`framing`] and [`text`].
//!
//! The physics calls the pure-Rust [`libm`] crate for every transcendental function (exp, log,
//! pow, sin, cos, ...), never the platform's C math library, so that an FMU gives the same bits
//! on Linux and Windows (`tests/portable_math.rs` keeps it so).

// Index loops over fixed-size state arrays read like the equations they implement.
#![allow(clippy::needless_range_loop)]

#[cfg(feature = "analysis")]
pub mod analysis;
pub mod drivetrain;
pub mod dynamics;
pub mod friction;
pub mod geometry;
pub mod mesh;
pub mod params;
pub mod simulation;
pub mod solver;
pub mod stiffness;
pub mod surface;

pub use beveloid_interface::{framing, text, variables};
