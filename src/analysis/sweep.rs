//! Bifurcation sweeps: the gear model run independently at each value of one parameter (or of a
//! linked group of parameters set together), in parallel with rayon, results ordered by value and
//! identical for any thread count; and the 2-D sweep that gives a regime map.

use super::classify::{classify, confirm, Classification, ClassifyOptions};
use super::lyapunov::{gear_lyapunov, gear_lyapunov_from};
use super::poincare::{simulate_gear_end, GearRecord, SampleSpec};
use super::values::set_linked;
use crate::params::Params;
use crate::simulation::SimError;
use rayon::prelude::*;
use serde::Serialize;

/// A swept parameter axis: linked variable names set together to each value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Axis {
    /// FMU variable names, all set to the same value (e.g. `pinion.Ra`, `gear.Ra`).
    pub names: Vec<String>,
    /// Values in SI units, in sweep order.
    pub values: Vec<f64>,
}

/// `steps` evenly spaced values from `from` to `to` inclusive (one value `from` if steps ≤ 1).
pub fn linspace(from: f64, to: f64, steps: usize) -> Vec<f64> {
    if steps <= 1 {
        return vec![from];
    }
    (0..steps)
        .map(|i| from + (to - from) * i as f64 / (steps - 1) as f64)
        .collect()
}

/// The outcome at one parameter value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepPoint {
    /// Parameter value (SI).
    pub value: f64,
    /// Poincaré points (δ in m, δ̇ in m/s), one per mesh period after the transient.
    pub poincare: Vec<[f64; 2]>,
    /// Motion type, or the reason the run failed (invalid value, solver failure).
    pub outcome: Result<Classification, String>,
    /// Largest Lyapunov exponent λ₁ (1/s): at every value when requested by
    /// [`SweepOptions::lyapunov_d0`], else where it checked a chaotic verdict
    /// ([`classify_gear`]).
    pub lyapunov: Option<f64>,
}

/// Settings shared by every run of a sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepOptions {
    /// Transient, recorded periods and samples per period of each run.
    pub sample: SampleSpec,
    /// Classifier settings.
    pub classify: ClassifyOptions,
    /// Worker threads (0: rayon's default, one per core).
    pub threads: usize,
    /// Also estimate λ₁ at each value with this initial separation d₀ (m), from the end of each
    /// run at tightened tolerances (see [`crate::analysis::lyapunov::gear_lyapunov_from`]);
    /// without it λ₁ is computed only to check a chaotic verdict.
    pub lyapunov_d0: Option<f64>,
}

impl Default for SweepOptions {
    fn default() -> Self {
        Self {
            sample: SampleSpec {
                transient_periods: 200,
                periods: 300,
                samples_per_period: 8,
            },
            classify: ClassifyOptions::default(),
            threads: 0,
            lyapunov_d0: None,
        }
    }
}

/// Maps `f` over `items` on a pool of `threads` workers, keeping the order of `items`; calls
/// `progress` once after each item.
pub fn par_map<T, R, F>(items: &[T], threads: usize, progress: &(dyn Fn() + Sync), f: F) -> Vec<R>
where
    T: Sync,
    R: Send,
    F: Fn(&T) -> R + Sync,
{
    let run = || {
        items
            .par_iter()
            .map(|x| {
                let r = f(x);
                progress();
                r
            })
            .collect()
    };
    match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(pool) => pool.install(run),
        Err(_) => run(),
    }
}

/// The parameters of the confirming re-run: DOPRI5 tolerances 100× tighter (rel_tol ≥ 1e-12,
/// abs_tol ≥ 1e-16 m), or the RK4 step a quarter (error ÷ 256).
pub fn tightened(params: &Params) -> Params {
    let mut p = params.clone();
    p.solver.rel_tol = (p.solver.rel_tol * 1e-2).max(1e-12);
    p.solver.abs_tol = (p.solver.abs_tol * 1e-2).max(1e-16);
    p.solver.fixed_step *= 0.25;
    p
}

/// Initial separation d₀ (m) of the λ₁ that checks a chaotic verdict.
pub const CHAOS_CHECK_D0: f64 = 1e-9;

/// Simulates and classifies the gear model with the evidence chaos needs
/// ([`crate::analysis::classify::confirm`]): a chaotic or doubtful verdict is re-run at the
/// [`tightened`] tolerance, and a verdict still chaotic needs λ₁ > 0, computed over the record's
/// length from the end of the tighter re-run (on the attractor: no second transient, the mesh
/// excitation reused) with d₀ = [`CHAOS_CHECK_D0`]; else it is quasi-periodic (uncertain).
/// With `lyapunov_d0` λ₁ is computed for every run instead (from the end of the run at the
/// given tolerance, with that d₀) and also serves the check. Returns the record of the run at
/// the given tolerance, the classification and λ₁ when computed.
pub fn classify_gear(
    params: &Params,
    spec: &SampleSpec,
    opts: &ClassifyOptions,
    lyapunov_d0: Option<f64>,
) -> Result<(GearRecord, Classification, Option<f64>), SimError> {
    let (rec, end) = simulate_gear_end(params, spec)?;
    let loose = classify(&rec.poincare(), opts);
    let every = match lyapunov_d0 {
        Some(d0) => Some(gear_lyapunov_from(end, spec.periods, d0)?),
        None => None,
    };
    let tight_end = std::cell::RefCell::new(None);
    let tight = || -> Result<Classification, SimError> {
        let (r, e) = simulate_gear_end(&tightened(params), spec)?;
        *tight_end.borrow_mut() = Some(e);
        Ok(classify(&r.poincare(), opts))
    };
    let check = || -> Result<f64, SimError> {
        match (every, tight_end.borrow_mut().take()) {
            (Some(l), _) => Ok(l),
            (None, Some(e)) => gear_lyapunov_from(e, spec.periods, CHAOS_CHECK_D0),
            (None, None) => gear_lyapunov(params, spec, CHAOS_CHECK_D0),
        }
    };
    let (c, checked) = confirm(loose, tight, check)?;
    Ok((rec, c, every.or(checked)))
}

/// Runs the gear model at one setting of the given parameter groups and classifies it; the
/// returned point's `value` is that of the first group.
pub fn run_point(base: &Params, settings: &[(&[String], f64)], opts: &SweepOptions) -> SweepPoint {
    let value = settings.first().map_or(f64::NAN, |s| s.1);
    let failed = |e: String| SweepPoint {
        value,
        poincare: Vec::new(),
        outcome: Err(e),
        lyapunov: None,
    };
    let mut p = base.clone();
    for (names, value) in settings {
        if let Err(e) = set_linked(&mut p, names, *value) {
            return failed(e.to_string());
        }
    }
    let (rec, c, lyapunov) = match classify_gear(&p, &opts.sample, &opts.classify, opts.lyapunov_d0)
    {
        Ok(r) => r,
        Err(e) => return failed(e.to_string()),
    };
    SweepPoint {
        value,
        poincare: rec.poincare().points,
        outcome: Ok(c),
        lyapunov,
    }
}

/// 1-D bifurcation sweep of `axis` from the base parameters.
pub fn sweep(
    base: &Params,
    axis: &Axis,
    opts: &SweepOptions,
    progress: &(dyn Fn() + Sync),
) -> Vec<SweepPoint> {
    par_map(&axis.values, opts.threads, progress, |&value| {
        run_point(base, &[(&axis.names, value)], opts)
    })
}

/// A regime map: the motion at every (x, y) pair of two axes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RegimeMap {
    /// Horizontal axis.
    pub x: Axis,
    /// Vertical axis.
    pub y: Axis,
    /// Outcomes row by row: `cells[j * x.values.len() + i]` is at (x_i, y_j).
    pub cells: Vec<Result<Classification, String>>,
}

impl RegimeMap {
    /// The outcome at (x_i, y_j).
    pub fn at(&self, i: usize, j: usize) -> &Result<Classification, String> {
        &self.cells[j * self.x.values.len() + i]
    }
}

/// 2-D sweep over every pair of values of `x` and `y`.
pub fn sweep2d(
    base: &Params,
    x: &Axis,
    y: &Axis,
    opts: &SweepOptions,
    progress: &(dyn Fn() + Sync),
) -> RegimeMap {
    let pairs: Vec<(f64, f64)> = y
        .values
        .iter()
        .flat_map(|&vy| x.values.iter().map(move |&vx| (vx, vy)))
        .collect();
    let cells = par_map(&pairs, opts.threads, progress, |&(vx, vy)| {
        run_point(base, &[(&x.names, vx), (&y.names, vy)], opts).outcome
    });
    RegimeMap {
        x: x.clone(),
        y: y.clone(),
        cells,
    }
}
