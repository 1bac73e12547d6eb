//! Small reference systems with known motion types, sampled like the gear model so that the
//! analysis tools can be checked on known answers: the Kahraman–Singh backlash oscillator, the
//! Duffing oscillator, the logistic map and a two-frequency (quasi-periodic) signal.

use super::poincare::{extent, PoincareSet};
/// The Kahraman–Singh oscillator, whose numbers also set up the gear model in its limit
/// ([`crate::params::Params::kahraman_singh`]).
pub use crate::params::KahramanSingh;
use std::f64::consts::PI;

/// A periodically forced one-degree-of-freedom oscillator x'' = a(t, x, x').
pub trait ForcedOscillator {
    /// Acceleration a(t, x, v) (system units).
    fn accel(&self, t: f64, x: f64, v: f64) -> f64;
    /// Forcing period T (system time unit).
    fn period(&self) -> f64;
}

/// One classical RK4 step of a forced oscillator from (t, [x, v]) with step h.
pub(crate) fn rk4_step<S: ForcedOscillator>(sys: &S, t: f64, h: f64, y: [f64; 2]) -> [f64; 2] {
    let f = |t: f64, y: [f64; 2]| [y[1], sys.accel(t, y[0], y[1])];
    let k1 = f(t, y);
    let k2 = f(
        t + 0.5 * h,
        [y[0] + 0.5 * h * k1[0], y[1] + 0.5 * h * k1[1]],
    );
    let k3 = f(
        t + 0.5 * h,
        [y[0] + 0.5 * h * k2[0], y[1] + 0.5 * h * k2[1]],
    );
    let k4 = f(t + h, [y[0] + h * k3[0], y[1] + h * k3[1]]);
    [0, 1].map(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}

/// Integrates `sys` from (x₀, v₀) at t = 0 with fixed-step RK4, `steps` per forcing period,
/// discards `transient` periods and returns the section (x, v) at t = kT of the next `periods`,
/// scaled by the extent of the whole sampled orbit, and that orbit (every step).
pub fn strobe<S: ForcedOscillator>(
    sys: &S,
    x0: [f64; 2],
    steps: usize,
    transient: usize,
    periods: usize,
) -> (PoincareSet, Vec<[f64; 2]>) {
    let h = sys.period() / steps as f64;
    let mut y = x0;
    let mut points = Vec::with_capacity(periods);
    let mut orbit = Vec::with_capacity(periods * steps);
    for k in 0..transient + periods {
        if k >= transient {
            points.push(y);
        }
        for s in 0..steps {
            let t = (k as f64 + s as f64 / steps as f64) * sys.period();
            y = rk4_step(sys, t, h, y);
            if k >= transient {
                orbit.push(y);
            }
        }
    }
    let scale = extent(orbit.iter().copied());
    (PoincareSet { points, scale }, orbit)
}

/// The unit backlash function g(x).
pub fn unit_backlash(x: f64) -> f64 {
    if x > 1.0 {
        x - 1.0
    } else if x < -1.0 {
        x + 1.0
    } else {
        0.0
    }
}

impl ForcedOscillator for KahramanSingh {
    fn accel(&self, t: f64, x: f64, v: f64) -> f64 {
        let c = (self.omega * t).cos();
        self.mean_force + self.alt_force * self.omega.powi(2) * c
            - 2.0 * self.zeta * v
            - (1.0 - self.k1 * c) * unit_backlash(x)
    }
    fn period(&self) -> f64 {
        2.0 * PI / self.omega
    }
}

/// Duffing oscillator x'' + δx' + αx + βx³ = γ cos ωt.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Duffing {
    /// Damping δ (-).
    pub delta: f64,
    /// Linear stiffness α (-).
    pub alpha: f64,
    /// Cubic stiffness β (-).
    pub beta: f64,
    /// Forcing amplitude γ (-).
    pub gamma: f64,
    /// Forcing frequency ω (-).
    pub omega: f64,
}

impl ForcedOscillator for Duffing {
    fn accel(&self, t: f64, x: f64, v: f64) -> f64 {
        self.gamma * (self.omega * t).cos()
            - self.delta * v
            - self.alpha * x
            - self.beta * x.powi(3)
    }
    fn period(&self) -> f64 {
        2.0 * PI / self.omega
    }
}

/// Orbit of the logistic map x ↦ r·x(1 − x) from x₀ after `transient` iterations, as section
/// points (x_k, x_{k+1}).
pub fn logistic(r: f64, x0: f64, transient: usize, count: usize) -> PoincareSet {
    let step = |x: f64| r * x * (1.0 - x);
    let mut x = x0;
    for _ in 0..transient {
        x = step(x);
    }
    let points = (0..count)
        .map(|_| {
            let next = step(x);
            let p = [x, next];
            x = next;
            p
        })
        .collect();
    PoincareSet::from_points(points)
}

/// Two-frequency signal x(t) = sin 2πt + a·sin 2πνt sampled at t = k (once per period of the
/// first component): a quasi-periodic section for irrational ν.
pub fn two_frequency(a: f64, nu: f64, count: usize) -> PoincareSet {
    let x = |t: f64| (2.0 * PI * t).sin() + a * (2.0 * PI * nu * t).sin();
    let v = |t: f64| 2.0 * PI * ((2.0 * PI * t).cos() + a * nu * (2.0 * PI * nu * t).cos());
    let points = (0..count).map(|k| [x(k as f64), v(k as f64)]).collect();
    let orbit = (0..count * 32).map(|i| {
        let t = i as f64 / 32.0;
        [x(t), v(t)]
    });
    PoincareSet {
        points,
        scale: extent(orbit),
    }
}
