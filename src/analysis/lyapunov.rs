//! Largest Lyapunov exponent λ₁ by Benettin's two-trajectory method: a companion trajectory
//! starts a distance d₀ away, is pulled back to d₀ along the current separation once per forcing
//! (mesh) period, and λ₁ = Σ ln(d_k/d₀) / (N·T). λ₁ > 0 marks chaos, λ₁ ≈ 0 quasi-periodic
//! motion, λ₁ < 0 a stable periodic orbit. A cross-check of the 0–1 test that needs the equations
//! (and doubles the integration), so it is optional in the tools.

use super::poincare::{mesh_period, SampleSpec};
use super::systems::{rk4_step, ForcedOscillator};
use crate::dynamics::{NDOF, NSTATE, THETA_G, THETA_P};
use crate::params::Params;
use crate::simulation::{SimError, Simulation};

/// λ₁ of a forced oscillator (per unit time), from (x₀, v₀) with fixed-step RK4 (`steps` per
/// period), after `transient` periods, averaged over `periods` periods; d₀ = 1e-8.
pub fn oscillator_lyapunov<S: ForcedOscillator>(
    sys: &S,
    x0: [f64; 2],
    steps: usize,
    transient: usize,
    periods: usize,
) -> f64 {
    let period = sys.period();
    let h = period / steps as f64;
    let mut y = x0;
    let run = |y: &mut [f64; 2], k: usize| {
        for s in 0..steps {
            *y = rk4_step(sys, (k as f64 + s as f64 / steps as f64) * period, h, *y);
        }
    };
    for k in 0..transient {
        run(&mut y, k);
    }
    let d0 = 1e-8;
    let mut z = [y[0] + d0, y[1]];
    let mut sum = 0.0;
    for k in transient..transient + periods {
        run(&mut y, k);
        run(&mut z, k);
        let d = (z[0] - y[0]).hypot(z[1] - y[1]).max(1e-300);
        sum += (d / d0).ln();
        z = [y[0] + (z[0] - y[0]) * d0 / d, y[1] + (z[1] - y[1]) * d0 / d];
    }
    sum / (periods as f64 * period)
}

/// Tolerances the gear exponent is computed with (at most these): at the backlash kinks the
/// default tolerances leave a separation noise of ~1e-10 m per mesh period, which would read as
/// a positive exponent for d₀ below ~1e-8 m.
pub const LYAPUNOV_TOLERANCES: (f64, f64) = (1e-10, 1e-14);

/// λ₁ of the gear model (1/s) over `spec.periods` mesh periods after `spec.transient_periods`.
/// Separations are measured in a norm with displacements in m (rotations times their arm on the
/// mesh normal) and rates divided by the mesh angular frequency; d₀ = `d0` (m), e.g. 1e-9. The
/// solver tolerances are tightened to [`LYAPUNOV_TOLERANCES`]; both trajectories restart at
/// every renormalisation so that they are integrated alike.
pub fn gear_lyapunov(params: &Params, spec: &SampleSpec, d0: f64) -> Result<f64, SimError> {
    let tm = mesh_period(params);
    let mut p = params.clone();
    p.solver.rel_tol = p.solver.rel_tol.min(LYAPUNOV_TOLERANCES.0);
    p.solver.abs_tol = p.solver.abs_tol.min(LYAPUNOV_TOLERANCES.1);
    let mut a = Simulation::new(p)?;
    for k in 1..=spec.transient_periods {
        a.advance_to(k as f64 * tm)?;
    }
    benettin(a, spec.transient_periods as f64 * tm, spec.periods, d0)
}

/// λ₁ of the gear model (1/s) over `periods` mesh periods from where `sim` is (its time and
/// state, e.g. the end of a recorded run: a point on the attractor, so no transient is run
/// again and the mesh excitation is reused): the solver tolerances tightened to
/// [`LYAPUNOV_TOLERANCES`] (the same as [`gear_lyapunov`]), d₀ = `d0` (m).
pub fn gear_lyapunov_from(mut sim: Simulation, periods: usize, d0: f64) -> Result<f64, SimError> {
    let mut p = sim.params().clone();
    p.solver.rel_tol = p.solver.rel_tol.min(LYAPUNOV_TOLERANCES.0);
    p.solver.abs_tol = p.solver.abs_tol.min(LYAPUNOV_TOLERANCES.1);
    let (t0, y) = (sim.time(), *sim.state());
    sim.rebuild(p, t0)?;
    sim.set_state(y)?;
    benettin(sim, t0, periods, d0)
}

/// Benettin's method from `a` at its time `t0` over `periods` mesh periods.
fn benettin(mut a: Simulation, t0: f64, periods: usize, d0: f64) -> Result<f64, SimError> {
    let tm = mesh_period(a.params());
    let omega = 2.0 * std::f64::consts::PI / tm;
    let normal = *a.system().normal();
    let mut w = [1.0; NSTATE];
    for i in [THETA_P, THETA_G] {
        let arm = normal[i].abs().max(1e-6);
        w[i] = arm;
        w[NDOF + i] = arm;
    }
    for i in 0..NDOF {
        w[NDOF + i] /= omega;
    }
    let dist = |p: &[f64; NSTATE], q: &[f64; NSTATE]| -> f64 {
        (0..NSTATE)
            .map(|i| (w[i] * (p[i] - q[i])).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    // Initial separation along the mesh normal's displacement direction.
    let mut dir = [0.0; NSTATE];
    dir[..NDOF].copy_from_slice(&normal);
    let norm = dist(&dir, &[0.0; NSTATE]);
    let mut b = a.clone();
    let ya = *a.state();
    let mut yb = ya;
    for i in 0..NSTATE {
        yb[i] += d0 * dir[i] / norm;
    }
    a.set_state(ya)?;
    b.set_state(yb)?;
    let mut sum = 0.0;
    for k in 1..=periods {
        let t = t0 + k as f64 * tm;
        // Land on t exactly (no dense-output interpolation across an impact).
        a.set_time_limit(t);
        b.set_time_limit(t);
        a.advance_to(t)?;
        b.advance_to(t)?;
        let (ya, yb) = (*a.state(), *b.state());
        let d = dist(&ya, &yb).max(1e-300);
        sum += (d / d0).ln();
        let mut y = ya;
        for i in 0..NSTATE {
            y[i] += (yb[i] - ya[i]) * d0 / d;
        }
        // Both restart from their (dense-output) states, so that the interpolation and the
        // step-size start-up treat the two trajectories alike and do not enter as a separation.
        a.set_state(ya)?;
        b.set_state(y)?;
    }
    Ok(sum / (periods as f64 * tm))
}
