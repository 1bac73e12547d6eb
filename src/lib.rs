//! Crossed beveloid gear pair: an 8-DOF nonlinear gear-dynamics model (docs/model.md) and its
//! FMI 2.0 Co-Simulation wrapper.
//!
//! The physics is pure Rust: [`params`] (the parameter set), [`geometry`] (direction cosines and
//! beveloid slice geometry), [`mesh`] (the time-varying mesh excitation seen by the dynamics),
//! [`dynamics`] (the equations of motion), [`solver`] (Runge–Kutta integrators) and [`stepper`]
//! (the simulation API the FMI layer wraps). [`surface`] holds the fractal (Weierstrass–Mandelbrot)
//! tooth flanks, their backlash and transmission error; [`friction`] the Xu–Kahraman EHL
//! friction coefficient.
//!
//! [`fmi`] is the model-free FMI 2.0 Co-Simulation layer (C ABI, state machine, variable-table
//! types, model description, packer), generic over [`fmi::FmuModel`]; [`fmi3`] the FMI 3.0 one
//! over the same trait and the same instance state machine. Each FMU is one folder
//! with its variable table, its `FmuModel` and its generated model description: the gear pair in
//! [`stepper`] ([`stepper::fmu`], [`stepper::variables`]), the motor, propeller and shaft that sit
//! around it in co-simulation chains in [`drivetrain`]. [`analysis`] (feature `analysis`) holds
//! the nonlinear-dynamics tools: Poincaré maps, spectra, motion classification and bifurcation
//! sweeps.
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
pub mod fmi;
pub mod fmi3;
pub mod framing;
pub mod friction;
pub mod geometry;
pub mod mesh;
pub mod params;
pub mod solver;
pub mod stepper;
pub mod stiffness;
pub mod surface;
pub mod text;
