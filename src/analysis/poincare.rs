//! Stroboscopic (Poincaré) sampling: of the gear model once per mesh period after a transient,
//! and of any system that yields (displacement, velocity) points.

use crate::params::Params;
use crate::simulation::{SimError, Simulation};

/// Points of a Poincaré section with the size of the attractor they belong to.
#[derive(Debug, Clone, PartialEq)]
pub struct PoincareSet {
    /// Section points (x, ẋ) in the system's units, in time order.
    pub points: Vec<[f64; 2]>,
    /// Extent (max − min) of each coordinate over the whole sampled orbit, not only the section;
    /// the reference for "same point" tolerances (system units).
    pub scale: [f64; 2],
}

impl PoincareSet {
    /// A set whose attractor size is the extent of the points themselves (for maps).
    pub fn from_points(points: Vec<[f64; 2]>) -> Self {
        let scale = extent(points.iter().copied());
        Self { points, scale }
    }
}

/// Extent (max − min) of each coordinate of a point stream.
pub fn extent(points: impl Iterator<Item = [f64; 2]>) -> [f64; 2] {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for p in points {
        for i in 0..2 {
            lo[i] = lo[i].min(p[i]);
            hi[i] = hi[i].max(p[i]);
        }
    }
    [0, 1].map(|i| if hi[i] >= lo[i] { hi[i] - lo[i] } else { 0.0 })
}

/// How a gear simulation is sampled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampleSpec {
    /// Mesh periods discarded as transient (-).
    pub transient_periods: usize,
    /// Mesh periods recorded after the transient (-); one Poincaré point each.
    pub periods: usize,
    /// Samples per mesh period of the recorded time series (-); the attractor size that the
    /// classifier's tolerance refers to comes from these samples, so use at least 8.
    pub samples_per_period: usize,
}

impl Default for SampleSpec {
    fn default() -> Self {
        Self {
            transient_periods: 200,
            periods: 256,
            samples_per_period: 32,
        }
    }
}

/// Mesh period T_m = 2π/(N_p·ω_p) (s) at the nominal pinion speed ω_p = `operating.speed`.
pub fn mesh_period(params: &Params) -> f64 {
    2.0 * std::f64::consts::PI / (params.pinion.teeth as f64 * params.operating.speed)
}

/// The sampled steady-state response of the gear pair.
#[derive(Debug, Clone, PartialEq)]
pub struct GearRecord {
    /// Mesh period T_m (s).
    pub mesh_period: f64,
    /// Samples per mesh period (-).
    pub samples_per_period: usize,
    /// Sample times t (s), starting at the end of the transient.
    pub time: Vec<f64>,
    /// Dynamic transmission error δ (m).
    pub dte: Vec<f64>,
    /// Its rate δ̇ (m/s).
    pub dte_rate: Vec<f64>,
    /// Normal mesh force F_m (N).
    pub force: Vec<f64>,
    /// Mesh stiffness k (N/m).
    pub stiffness: Vec<f64>,
    /// Contact state: 1 drive flank, 0 separated, −1 coast flank.
    pub contact: Vec<i32>,
}

impl GearRecord {
    /// Mesh frequency f_m = 1/T_m (Hz).
    pub fn mesh_frequency(&self) -> f64 {
        1.0 / self.mesh_period
    }

    /// Sample rate f_s (Hz).
    pub fn sample_rate(&self) -> f64 {
        self.samples_per_period as f64 / self.mesh_period
    }

    /// The Poincaré section (δ, δ̇) once per mesh period, scaled by the orbit's extent.
    pub fn poincare(&self) -> PoincareSet {
        let spp = self.samples_per_period.max(1);
        let points = (0..self.dte.len())
            .step_by(spp)
            .map(|i| [self.dte[i], self.dte_rate[i]])
            .collect();
        let scale = extent(self.dte.iter().zip(&self.dte_rate).map(|(&a, &b)| [a, b]));
        PoincareSet { points, scale }
    }

    /// Number of samples with the teeth separated or in coast-flank contact (impacts).
    pub fn loss_of_contact(&self) -> usize {
        self.contact.iter().filter(|&&c| c != 1).count()
    }
}

/// Simulates the gear pair from its static equilibrium and records `spec.periods` mesh periods
/// after `spec.transient_periods`, sampling at t = t₀ + (k + j/spp)·T_m.
pub fn simulate_gear(params: &Params, spec: &SampleSpec) -> Result<GearRecord, SimError> {
    Ok(simulate_gear_end(params, spec)?.0)
}

/// [`simulate_gear`], also returning the simulation where the record ends (for a computation
/// that continues from the attractor, e.g. [`crate::analysis::lyapunov::gear_lyapunov_from`]).
pub fn simulate_gear_end(
    params: &Params,
    spec: &SampleSpec,
) -> Result<(GearRecord, Simulation), SimError> {
    let tm = mesh_period(params);
    let spp = spec.samples_per_period.max(1);
    let mut sim = Simulation::new(params.clone())?;
    for k in 1..=spec.transient_periods {
        sim.advance_to(k as f64 * tm)?;
    }
    let n = spec.periods * spp;
    let mut rec = GearRecord {
        mesh_period: tm,
        samples_per_period: spp,
        time: Vec::with_capacity(n),
        dte: Vec::with_capacity(n),
        dte_rate: Vec::with_capacity(n),
        force: Vec::with_capacity(n),
        stiffness: Vec::with_capacity(n),
        contact: Vec::with_capacity(n),
    };
    let t0 = spec.transient_periods as f64 * tm;
    for i in 0..n {
        let (k, j) = (i / spp, i % spp);
        let t = t0 + (k as f64 + j as f64 / spp as f64) * tm;
        sim.advance_to(t)?;
        let o = sim.outputs();
        rec.time.push(t);
        rec.dte.push(o.mesh.dte);
        rec.dte_rate.push(o.mesh.dte_rate);
        rec.force.push(o.mesh.force);
        rec.stiffness.push(o.mesh.stiffness);
        rec.contact.push(o.mesh.contact);
    }
    Ok((rec, sim))
}
