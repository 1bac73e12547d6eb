//! Dormand–Prince 5(4) with FSAL, Söderlind's H211PI step-size filter and Shampine's 4th-order
//! dense output (the coefficients of Hairer's DOPRI5).

use super::{axpy, Integrator, OdeSystem, SolverError, Tolerances};

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// ln 1e-4, the floor of the controller's previous error norm.
const LN_ERR_FLOOR: f64 = -9.210340371976182;

/// β₁ = β₂ = 1/(6k) of the H211PI filter, h_{n+1} = h_n (θ/r_n)^β₁ (θ/r_{n−1})^β₂ (Söderlind,
/// "Digital filters in adaptive time-stepping", ACM TOMS 29, 2003), for an effective order
/// k = 10 of the error estimate: with the fractal roughness the estimate grows far more steeply
/// with h than the asymptotic h⁵ (halving the tolerances adds 3 % of the steps, not 15 %), and a
/// controller tuned for k = 5 (Hairer's PI) overshoots into rejected steps (8 % at the defaults).
const FILTER_BETA: f64 = 1.0 / 60.0;

/// ln θ, θ = 0.35 the error norm the filter steers to (dimensionless).
const LN_TARGET_ERROR: f64 = -1.0498221244986778;

/// Settings of the adaptive integrator.
#[derive(Debug, Clone, PartialEq)]
pub struct Dopri5Options<const N: usize> {
    /// Error weights.
    pub tol: Tolerances<N>,
    /// Largest step (s).
    pub max_step: f64,
    /// Most steps (accepted and rejected) one call of `step` may try before giving up.
    pub max_attempts: u32,
    /// Per-component magnitude beyond which the state counts as diverged.
    pub divergence_bound: [f64; N],
    /// Smallest step size allowed (s); a smaller required step is a step-size underflow.
    pub min_step: f64,
}

impl<const N: usize> Dopri5Options<N> {
    /// Uniform tolerances with the given largest step.
    pub fn new(rtol: f64, atol: f64, max_step: f64) -> Self {
        Self {
            tol: Tolerances::uniform(rtol, atol),
            max_step,
            max_attempts: 10_000,
            divergence_bound: [f64::INFINITY; N],
            min_step: 0.0,
        }
    }
}

/// The Dormand–Prince 5(4) integrator and its complete state (plain data, cloneable).
#[derive(Debug, Clone, PartialEq)]
pub struct Dopri5<const N: usize> {
    /// Settings.
    pub opts: Dopri5Options<N>,
    /// Time of the current state (s).
    pub t: f64,
    /// Current state.
    pub y: [f64; N],
    /// f(t, y), reused as the first stage of the next step (FSAL).
    pub f: [f64; N],
    /// Proposed size of the next step (s).
    pub h: f64,
    /// Start of the last accepted step (s).
    pub t_prev: f64,
    /// Dense-output coefficients of the last accepted step.
    pub dense: [[f64; N]; 5],
    /// Previous error norm r_{n−1} of the step-size filter (floored at 1e-4).
    err_old: f64,
    /// ln err_old, kept beside it (set together, [`Dopri5::set_err_old`]) so that the
    /// controller needs one log per step.
    ln_err_old: f64,
    /// Right-hand-side evaluations.
    pub nfev: u64,
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected steps.
    pub rejected: u64,
}

impl<const N: usize> Dopri5<N> {
    /// Starts at (t0, y0) and chooses the first step from the derivatives.
    pub fn new<S: OdeSystem<N>>(sys: &S, t0: f64, y0: [f64; N], opts: Dopri5Options<N>) -> Self {
        let mut s = Self {
            opts,
            t: t0,
            y: y0,
            f: [0.0; N],
            h: 0.0,
            t_prev: t0,
            dense: [[0.0; N]; 5],
            err_old: 1e-4,
            ln_err_old: LN_ERR_FLOOR,
            nfev: 0,
            accepted: 0,
            rejected: 0,
        };
        s.restart(sys, t0, y0);
        s
    }

    /// Previous error norm r_{n−1} of the step-size filter (floored at 1e-4).
    pub fn err_old(&self) -> f64 {
        self.err_old
    }

    /// Sets the previous error norm r_{n−1} (e.g. from a restored state) and its logarithm.
    pub fn set_err_old(&mut self, err_old: f64) {
        self.err_old = err_old;
        self.ln_err_old = libm::log(err_old);
    }

    /// Hairer's starting-step heuristic (Solving ODEs I, II.4).
    fn initial_step<S: OdeSystem<N>>(&mut self, sys: &S) -> f64 {
        let tol = &self.opts.tol;
        let sc = |i: usize, y: &[f64; N]| tol.atol[i] + tol.rtol[i] * y[i].abs();
        let (mut d0, mut d1) = (0.0, 0.0);
        for i in 0..N {
            d0 += (self.y[i] / sc(i, &self.y)).powi(2);
            d1 += (self.f[i] / sc(i, &self.y)).powi(2);
        }
        let (d0, d1) = ((d0 / N as f64).sqrt(), (d1 / N as f64).sqrt());
        let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h0 = h0.min(self.opts.max_step);
        let y1 = axpy(&self.y, h0, &[(1.0, &self.f)]);
        let mut f1 = [0.0; N];
        sys.rhs(self.t + h0, &y1, &mut f1);
        self.nfev += 1;
        let mut d2 = 0.0;
        for i in 0..N {
            d2 += ((f1[i] - self.f[i]) / sc(i, &self.y)).powi(2);
        }
        let d2 = (d2 / N as f64).sqrt() / h0;
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            libm::pow(0.01 / d1.max(d2), 0.2)
        };
        let h = (100.0 * h0).min(h1).min(self.opts.max_step);
        if h.is_finite() && h > 0.0 {
            h
        } else {
            self.opts.max_step.min(1e-6)
        }
    }

    fn min_step(&self) -> f64 {
        (16.0 * f64::EPSILON * self.t.abs())
            .max(1e-15)
            .max(self.opts.min_step)
    }
}

impl<const N: usize> Integrator<N> for Dopri5<N> {
    fn time(&self) -> f64 {
        self.t
    }

    fn state(&self) -> &[f64; N] {
        &self.y
    }

    fn previous_time(&self) -> f64 {
        self.t_prev
    }

    fn step<S: OdeSystem<N>>(&mut self, sys: &S, t_limit: f64) -> Result<(), SolverError> {
        let mut non_finite = 0;
        for _ in 0..self.opts.max_attempts {
            let mut h = self.h.min(self.opts.max_step);
            let mut last = false;
            if self.t + h >= t_limit {
                h = t_limit - self.t;
                last = true;
            }
            if h < self.min_step() && !last {
                return Err(SolverError::StepSizeUnderflow { t: self.t, h });
            }
            let (t, y, k1) = (self.t, &self.y, &self.f);
            let mut k2 = [0.0; N];
            let mut k3 = [0.0; N];
            let mut k4 = [0.0; N];
            let mut k5 = [0.0; N];
            let mut k6 = [0.0; N];
            let mut k7 = [0.0; N];
            sys.rhs(t + C2 * h, &axpy(y, h, &[(A21, k1)]), &mut k2);
            sys.rhs(t + C3 * h, &axpy(y, h, &[(A31, k1), (A32, &k2)]), &mut k3);
            sys.rhs(
                t + C4 * h,
                &axpy(y, h, &[(A41, k1), (A42, &k2), (A43, &k3)]),
                &mut k4,
            );
            sys.rhs(
                t + C5 * h,
                &axpy(y, h, &[(A51, k1), (A52, &k2), (A53, &k3), (A54, &k4)]),
                &mut k5,
            );
            let y6 = axpy(
                y,
                h,
                &[(A61, k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)],
            );
            let t_new = if last { t_limit } else { t + h };
            sys.rhs(t_new, &y6, &mut k6);
            let y_new = axpy(
                y,
                h,
                &[(A71, k1), (A73, &k3), (A74, &k4), (A75, &k5), (A76, &k6)],
            );
            sys.rhs(t_new, &y_new, &mut k7);
            self.nfev += 6;
            let err_vec = axpy(
                &[0.0; N],
                h,
                &[
                    (E1, k1),
                    (E3, &k3),
                    (E4, &k4),
                    (E5, &k5),
                    (E6, &k6),
                    (E7, &k7),
                ],
            );
            let err = self.opts.tol.error_norm(&err_vec, y, &y_new);
            if !err.is_finite() || y_new.iter().chain(k7.iter()).any(|v| !v.is_finite()) {
                non_finite += 1;
                self.rejected += 1;
                if non_finite > 30 {
                    return Err(SolverError::NonFinite { t: self.t });
                }
                self.h = 0.1 * h;
                continue;
            }
            // Step-size control on accepted steps: Söderlind's H211PI digital filter
            // ([`FILTER_BETA`]), the powers as one exp of the logs (ln err_old kept from the step
            // that set it).
            if err <= 1.0 {
                let ln_err = libm::log(err.max(1e-10));
                let fac =
                    libm::exp(FILTER_BETA * (ln_err + self.ln_err_old - 2.0 * LN_TARGET_ERROR));
                let h_next = h / fac.clamp(0.1, 5.0);
                let ydiff: [f64; N] = std::array::from_fn(|i| y_new[i] - y[i]);
                let bspl: [f64; N] = std::array::from_fn(|i| h * k1[i] - ydiff[i]);
                self.dense[0] = *y;
                self.dense[1] = ydiff;
                self.dense[2] = bspl;
                self.dense[3] = std::array::from_fn(|i| ydiff[i] - h * k7[i] - bspl[i]);
                self.dense[4] = axpy(
                    &[0.0; N],
                    h,
                    &[
                        (D1, k1),
                        (D3, &k3),
                        (D4, &k4),
                        (D5, &k5),
                        (D6, &k6),
                        (D7, &k7),
                    ],
                );
                self.err_old = err.max(1e-4);
                // ln is monotonic, so ln max(err, 1e-4) = max(ln max(err, 1e-10), ln 1e-4).
                self.ln_err_old = ln_err.max(LN_ERR_FLOOR);
                self.t_prev = t;
                self.t = t_new;
                self.y = y_new;
                self.f = k7;
                self.accepted += 1;
                if !last {
                    self.h = h_next;
                }
                let bounds = &self.opts.divergence_bound;
                if self.y.iter().zip(bounds).any(|(v, b)| v.abs() > *b) {
                    return Err(SolverError::Diverged { t: self.t });
                }
                return Ok(());
            }
            // Hairer's DOPRI5 rule for a rejected step: err^0.17 with a safety factor 0.9.
            let fac = libm::exp(0.17 * libm::log(err)) / 0.9;
            self.h = h / fac.min(10.0);
            self.rejected += 1;
        }
        Err(SolverError::TooManySteps { t: self.t })
    }

    fn interpolate(&self, t: f64) -> [f64; N] {
        let h = self.t - self.t_prev;
        if h <= 0.0 {
            return self.y;
        }
        let th = (t - self.t_prev) / h;
        let th1 = 1.0 - th;
        let d = &self.dense;
        std::array::from_fn(|i| {
            d[0][i] + th * (d[1][i] + th1 * (d[2][i] + th * (d[3][i] + th1 * d[4][i])))
        })
    }

    /// Restarts at (t, y). The first start chooses its step by Hairer's heuristic; a restart
    /// after accepted steps (an input changed, e.g. at every communication point of a
    /// co-simulation) continues with the step size the controller had reached, whose error
    /// control rejects and shrinks it if the new start needs less (the heuristic's cautious
    /// first step and the steps to grow it back cost ~40 % more evaluations per restart).
    fn restart<S: OdeSystem<N>>(&mut self, sys: &S, t: f64, y: [f64; N]) {
        self.t = t;
        self.t_prev = t;
        self.y = y;
        sys.rhs(t, &y, &mut self.f);
        self.nfev += 1;
        self.set_err_old(1e-4);
        if !(self.accepted > 0 && self.h > 0.0 && self.h.is_finite()) {
            self.h = self.initial_step(sys);
        }
    }

    fn evaluations(&self) -> u64 {
        self.nfev
    }
}

#[cfg(test)]
mod controller_tests {
    #[test]
    fn ln_err_floor_is_libm_ln_of_the_floor() {
        assert_eq!(super::LN_ERR_FLOOR, libm::log(1e-4));
    }

    #[test]
    fn ln_target_error_is_libm_ln_of_the_target() {
        assert_eq!(super::LN_TARGET_ERROR, libm::log(0.35));
    }
}
