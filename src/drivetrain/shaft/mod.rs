//! A torsionally flexible shaft: a spring–damper (stiffness k, damping c)
//! from the driving flange `a` to a lumped inertia J at the driven end `b` (propeller, entrained
//! water, coupling and shaft mass lumped there).
//!
//! Causality: **speed in, torque out** at flange `a` (it sits after an inertia-type component
//! such as the gear pair, whose outputs are speeds), **torque in, speed out** at flange `b`
//! (before a load such as the propeller). The two inertias of the shaft line are the gear's
//! (at `a`) and J (at `b`): a shaft with both inertias inside would have the gear's causality
//! (torques in, speeds out) and could not be connected to it.
//!
//! With φ = θ_a − θ_b the twist and ω_b the far-end speed:
//!
//! ```text
//! φ' = ω_a − ω_b,   J ω_b' = T_s − T_b,   T_s = k φ + c (ω_a − ω_b)
//! ```
//!
//! Inputs are held over a communication step, so the system is linear with constant forcing and
//! each step is integrated exactly (2×2 matrix exponential about the equilibrium
//! φ = T_b/k, ω_b = ω_a): the result does not depend on how the step is divided. The flange
//! torque T_s depends directly on the input ω_a (damping term: direct feedthrough).

//!
//! One FMU, one folder: [`physics`] (the propagator), [`fmu`] (parameters, outputs, the
//! [`FmuModel`](beveloid_fmi::fmi::FmuModel)), [`variables`] (its table); the generated
//! `modelDescription.xml` and `variables.md` sit beside them.

#[cfg(feature = "fmu")]
pub mod fmu;
pub mod physics;
#[cfg(feature = "fmu")]
pub mod variables;

#[cfg(feature = "fmu")]
pub use fmu::{ShaftFmu, ShaftFmuParams, ShaftOutputs};
