//! Nonlinear-dynamics analysis of the gear pair (or of any sampled system): Poincaré sections once
//! per mesh period ([`poincare`]), amplitude spectra ([`spectrum`]), motion classification as
//! period-n, quasi-periodic or chaotic ([`mod@classify`], with the 0–1 test of [`zero_one`] and the
//! largest Lyapunov exponent of [`lyapunov`] as a cross-check), parallel bifurcation sweeps and
//! regime maps ([`mod@sweep`]), their ensembles over roughness realizations as probabilities of
//! each motion type ([`ensemble`]), the paper's figures ([`plot`]), CSV output ([`export`]), the FMU's
//! own experiment recorded as fmpy and fmusim do ([`fmu_run`]), sweeps kept point by point on disk
//! and resumable ([`checkpoint`]), parameter values by variable name ([`values`]) with display
//! units read exactly ([`units`]), and the command line's studies as library functions shared with
//! the Python package ([`study`]). [`systems`] holds small reference systems with known answers.

pub mod checkpoint;
pub mod classify;
pub mod ensemble;
pub mod export;
pub mod fmu_run;
pub mod limits;
pub mod lyapunov;
pub mod plot;
pub mod poincare;
pub mod spectrum;
pub mod study;
pub mod sweep;
pub mod systems;
pub mod units;
pub mod values;
pub mod zero_one;

pub use classify::{classify, Classification, ClassifyOptions, Motion};
pub use poincare::{mesh_period, simulate_gear, GearRecord, PoincareSet, SampleSpec};
pub use spectrum::{amplitude_spectrum, Spectrum};
pub use sweep::{linspace, sweep, sweep2d, Axis, RegimeMap, SweepOptions, SweepPoint};

#[cfg(test)]
mod tests;
