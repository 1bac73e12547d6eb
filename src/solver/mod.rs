//! Runge–Kutta integrators: the adaptive Dormand–Prince 5(4) pair with dense output and the
//! classical fixed-step RK4 (with cubic Hermite dense output), behind one [`Integrator`] trait.

mod dopri5;
mod restricted;
mod rk4;

pub use dopri5::{Dopri5, Dopri5Options};
pub use restricted::{Active, Restricted};
pub use rk4::Rk4;

use crate::text::Number;

/// A system of first-order ODEs y' = f(t, y) with N states.
pub trait OdeSystem<const N: usize> {
    /// Writes f(t, y) into `dy`.
    fn rhs(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]);
}

/// Why an integration step could not be completed.
#[derive(Debug, Clone, PartialEq)]
pub enum SolverError {
    /// The step size fell below the smallest step the time resolution allows.
    StepSizeUnderflow {
        /// Time at which the integrator stalled (s).
        t: f64,
        /// Step size that was needed (s).
        h: f64,
    },
    /// The right-hand side or the state became NaN or infinite.
    NonFinite {
        /// Time of the last finite state (s).
        t: f64,
    },
    /// The state left any physically meaningful range.
    Diverged {
        /// Time of the last accepted state (s).
        t: f64,
    },
    /// More steps than allowed for one call.
    TooManySteps {
        /// Time reached (s).
        t: f64,
    },
}

impl std::fmt::Display for SolverError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolverError::StepSizeUnderflow { t, h } => {
                write!(
                    f,
                    "step size underflow at t = {} s (h = {h:e} s)",
                    Number(*t)
                )
            }
            SolverError::NonFinite { t } => {
                write!(
                    f,
                    "non-finite state or derivative after t = {} s",
                    Number(*t)
                )
            }
            SolverError::Diverged { t } => write!(f, "state diverged after t = {} s", Number(*t)),
            SolverError::TooManySteps { t } => write!(
                f,
                "too many solver steps for one call, stopped at t = {} s",
                Number(*t)
            ),
        }
    }
}

impl std::error::Error for SolverError {}

/// How the scaled errors of the components make one error norm.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Norm {
    /// The root mean square over the N components (Hairer's DOPRI5).
    Rms,
    /// The largest scaled component (the max norm).
    Max,
}

/// Error weights: the scaled error of component i is e_i / (atol_i + rtol_i·max(|y_i|, |y_new,i|)),
/// of the state's own components or, with [`Tolerances::coordinates`] T, of z = T·y (e, y and
/// y_new mapped alike), combined by [`Tolerances::norm`].
#[derive(Debug, Clone, PartialEq)]
pub struct Tolerances<const N: usize> {
    /// Relative tolerance per component (-); 0 makes a component absolute-only.
    pub rtol: [f64; N],
    /// Absolute tolerance per component (state units, or those of z = T·y).
    pub atol: [f64; N],
    /// The linear map T (row i: z_i = Σ_j T_ij y_j) to the coordinates the error is measured in;
    /// none: the state's components. E.g. the mesh deflection and the rigid-body rotation of a
    /// gear pair instead of its two absolute angles.
    pub coordinates: Option<Box<[[f64; N]; N]>>,
    /// RMS or max norm of the scaled components.
    pub norm: Norm,
}

impl<const N: usize> Tolerances<N> {
    /// The same relative and absolute tolerance for every component, the RMS norm.
    pub fn uniform(rtol: f64, atol: f64) -> Self {
        Self {
            rtol: [rtol; N],
            atol: [atol; N],
            coordinates: None,
            norm: Norm::Rms,
        }
    }

    /// The norm of the error vector `err` weighted by the tolerances at `y` and `y_new`.
    #[inline]
    pub fn error_norm(&self, err: &[f64; N], y: &[f64; N], y_new: &[f64; N]) -> f64 {
        match &self.coordinates {
            None => self.scaled_norm(err, y, y_new),
            Some(t) => {
                let map = |v: &[f64; N]| -> [f64; N] {
                    std::array::from_fn(|i| {
                        let mut z = 0.0;
                        for j in 0..N {
                            z += t[i][j] * v[j];
                        }
                        z
                    })
                };
                self.scaled_norm(&map(err), &map(y), &map(y_new))
            }
        }
    }

    #[inline]
    fn scaled_norm(&self, err: &[f64; N], y: &[f64; N], y_new: &[f64; N]) -> f64 {
        let scaled = |i: usize| {
            let sc = self.atol[i] + self.rtol[i] * y[i].abs().max(y_new[i].abs());
            err[i] / sc
        };
        match self.norm {
            Norm::Rms => {
                let mut sum = 0.0;
                for i in 0..N {
                    let r = scaled(i);
                    sum += r * r;
                }
                (sum / N as f64).sqrt()
            }
            Norm::Max => {
                let mut max: f64 = 0.0;
                for i in 0..N {
                    // NaN propagates (the step is then rejected as non-finite).
                    let r = scaled(i).abs();
                    max = if r > max || r.is_nan() { r } else { max };
                }
                max
            }
        }
    }
}

/// The integrator interface the stepper uses: step forward from (t, y) and interpolate inside the
/// last step.
pub trait Integrator<const N: usize> {
    /// Time of the current (last accepted) state (s).
    fn time(&self) -> f64;
    /// Current state.
    fn state(&self) -> &[f64; N];
    /// Start of the last accepted step: dense output is valid on [t_prev, t] (s).
    fn previous_time(&self) -> f64;
    /// Takes one accepted step, never beyond `t_limit`.
    fn step<S: OdeSystem<N>>(&mut self, sys: &S, t_limit: f64) -> Result<(), SolverError>;
    /// State at `t` in the last accepted step, by the method's dense output.
    fn interpolate(&self, t: f64) -> [f64; N];
    /// Restarts the method at (t, y), e.g. after an input changed.
    fn restart<S: OdeSystem<N>>(&mut self, sys: &S, t: f64, y: [f64; N]);
    /// Right-hand-side evaluations so far.
    fn evaluations(&self) -> u64;
}

pub(crate) fn axpy<const N: usize>(y: &[f64; N], h: f64, terms: &[(f64, &[f64; N])]) -> [f64; N] {
    let mut out = *y;
    for (c, k) in terms {
        let hc = h * c;
        for i in 0..N {
            out[i] += hc * k[i];
        }
    }
    out
}

#[cfg(test)]
mod tests;
