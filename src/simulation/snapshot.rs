//! Snapshots of a simulation as plain data, and their byte form: a [`frame`] (magic, format
//! version, length, checksum) around JSON with exactly round-tripping floats.

use super::{Method, SimError};
use crate::dynamics::{State, NSTATE};
use crate::framing::{frame, unframe, FrameError};
use crate::params::Params;
use crate::solver::{Dopri5, Rk4};
use serde::{Deserialize, Serialize};

const MAGIC: &[u8; 8] = b"BVGEARS\0";
/// Version of the byte format; bumped whenever the layout changes (2: the CRC-64 frame checksum).
pub const FORMAT_VERSION: u32 = 2;

/// Why bytes could not be turned back into a snapshot, or a snapshot into a simulation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SnapshotError {
    /// The frame is wrong: truncated, another kind of state, another format version, or altered
    /// bytes.
    #[error(transparent)]
    Frame(#[from] FrameError),
    /// The payload does not decode into a consistent snapshot.
    #[error("serialized state is inconsistent: {0}")]
    Payload(#[from] PayloadError),
}

/// What is inconsistent in a snapshot's payload ([`SnapshotError::Payload`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PayloadError {
    /// The payload is not a snapshot's JSON: the parser's message (its error is neither
    /// `Clone` nor `PartialEq`).
    #[error("{0}")]
    Json(String),
    /// The state vector is not [`NSTATE`] long.
    #[error("state vector has the wrong length")]
    StateLength {
        /// Its length.
        found: usize,
    },
    /// An integrator vector of the wrong length.
    #[error("vector of length {found} instead of {expected}")]
    VectorLength {
        /// Its length.
        found: usize,
        /// The integrator's.
        expected: usize,
    },
    /// The saved integrator is not the one `solver.method` selects.
    #[error("integrator state does not match the solver.method parameter")]
    MethodMismatch,
    /// An RK4 state saved with another step than `solver.fixed_step`.
    #[error("RK4 step {saved} s differs from solver.fixed_step = {fixed} s")]
    Rk4Step {
        /// The saved step (s).
        saved: f64,
        /// `solver.fixed_step` (s).
        fixed: f64,
    },
    /// A time or state value that is not finite.
    #[error("non-finite time or state")]
    NonFiniteState,
    /// An integrator value that is not finite.
    #[error("non-finite integrator state")]
    NonFiniteIntegrator,
    /// Integrator scalars of another integrator kind (or no error memory for DOPRI5).
    #[error("integrator scalars do not match the integrator kind")]
    KindMismatch,
    /// A non-positive step, or the snapshot time outside the last step.
    #[error("integrator step or times are inconsistent with the snapshot time")]
    StepTimes,
}

/// The integrator's state as plain numbers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IntegratorState {
    /// 1 DOPRI5, 2 RK4.
    pub kind: u8,
    /// Scalars (times, step sizes, controller memory).
    pub scalars: Vec<f64>,
    /// Counters (evaluations, steps).
    pub counters: Vec<u64>,
    /// State-sized vectors (state, derivatives, dense-output coefficients).
    pub vectors: Vec<Vec<f64>>,
}

/// Everything needed to continue a simulation exactly where it was.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    /// Parameters and current inputs.
    pub params: Params,
    /// Current time (s).
    pub time: f64,
    /// State at the current time.
    pub state: Vec<f64>,
    /// Integration time limit (s); infinity is stored as a very large number by JSON rules.
    pub t_limit: f64,
    /// The integrator.
    pub integrator: IntegratorState,
}

fn vec_of<const N: usize>(a: &[f64; N]) -> Vec<f64> {
    a.to_vec()
}

fn arr_of<const N: usize>(v: &[f64]) -> Result<[f64; N], SnapshotError> {
    v.try_into().map_err(|_| {
        SnapshotError::from(PayloadError::VectorLength {
            found: v.len(),
            expected: N,
        })
    })
}

/// DOPRI5's state: kind 1, its vectors as long as the states it integrates (16, or 4 for the
/// torsional-only model).
fn dopri5_state<const N: usize>(d: &Dopri5<N>) -> IntegratorState {
    IntegratorState {
        kind: 1,
        scalars: vec![d.t, d.h, d.t_prev, d.err_old()],
        counters: vec![d.nfev, d.accepted, d.rejected],
        vectors: [&d.y, &d.f]
            .into_iter()
            .chain(d.dense.iter())
            .map(vec_of)
            .collect(),
    }
}

/// RK4's state: kind 2.
fn rk4_state<const N: usize>(r: &Rk4<N>) -> IntegratorState {
    IntegratorState {
        kind: 2,
        scalars: vec![r.h, r.t, r.t_prev],
        counters: vec![r.nfev],
        vectors: [&r.y, &r.f, &r.y_prev, &r.f_prev]
            .into_iter()
            .map(vec_of)
            .collect(),
    }
}

fn mismatch() -> SnapshotError {
    PayloadError::MethodMismatch.into()
}

fn apply_dopri5<const N: usize>(
    s: &IntegratorState,
    d: &mut Dopri5<N>,
) -> Result<(), SnapshotError> {
    if s.kind != 1 || s.scalars.len() != 4 || s.counters.len() != 3 || s.vectors.len() != 7 {
        return Err(mismatch());
    }
    (d.t, d.h, d.t_prev) = (s.scalars[0], s.scalars[1], s.scalars[2]);
    d.set_err_old(s.scalars[3]);
    (d.nfev, d.accepted, d.rejected) = (s.counters[0], s.counters[1], s.counters[2]);
    d.y = arr_of(&s.vectors[0])?;
    d.f = arr_of(&s.vectors[1])?;
    for k in 0..5 {
        d.dense[k] = arr_of(&s.vectors[2 + k])?;
    }
    Ok(())
}

fn apply_rk4<const N: usize>(s: &IntegratorState, r: &mut Rk4<N>) -> Result<(), SnapshotError> {
    if s.kind != 2 || s.scalars.len() != 3 || s.counters.len() != 1 || s.vectors.len() != 4 {
        return Err(mismatch());
    }
    if s.scalars[0] != r.h {
        return Err(PayloadError::Rk4Step {
            saved: s.scalars[0],
            fixed: r.h,
        }
        .into());
    }
    (r.h, r.t, r.t_prev) = (s.scalars[0], s.scalars[1], s.scalars[2]);
    r.nfev = s.counters[0];
    r.y = arr_of(&s.vectors[0])?;
    r.f = arr_of(&s.vectors[1])?;
    r.y_prev = arr_of(&s.vectors[2])?;
    r.f_prev = arr_of(&s.vectors[3])?;
    Ok(())
}

impl Snapshot {
    pub(super) fn capture(
        params: &Params,
        time: f64,
        y: &State,
        t_limit: f64,
        method: &Method,
    ) -> Self {
        let integrator = match method {
            Method::Dopri5(d) => dopri5_state(d),
            Method::Rk4(r) => rk4_state(r),
            Method::TorsionalDopri5(d) => dopri5_state(&d.inner),
            Method::TorsionalRk4(r) => rk4_state(&r.inner),
        };
        Self {
            params: params.clone(),
            time,
            state: y.to_vec(),
            t_limit: if t_limit.is_finite() {
                t_limit
            } else {
                f64::MAX
            },
            integrator,
        }
    }

    /// The state vector at the snapshot's time.
    pub fn y(&self) -> Result<State, SimError> {
        Ok(arr_of(&self.state)?)
    }

    /// Writes the integrator state into a freshly built integrator of the same kind (for the
    /// torsional-only model, of the torsional states, the translations at the snapshot's).
    pub(super) fn apply_to(&self, method: &mut Method) -> Result<(), SnapshotError> {
        let s = &self.integrator;
        self.check_consistent()?;
        let frozen: State = arr_of(&self.state)?;
        match method {
            Method::Dopri5(d) => apply_dopri5(s, d)?,
            Method::Rk4(r) => apply_rk4(s, r)?,
            Method::TorsionalDopri5(d) => {
                apply_dopri5(s, &mut d.inner)?;
                d.full = frozen;
                d.full = d.expand(&d.inner.y);
            }
            Method::TorsionalRk4(r) => {
                apply_rk4(s, &mut r.inner)?;
                r.full = frozen;
                r.full = r.expand(&r.inner.y);
            }
        }
        Ok(())
    }

    /// Checks what the integrator relies on: finite numbers, a positive step (and error memory
    /// for DOPRI5), and the current time inside the last step [t_prev, t] of the dense output.
    fn check_consistent(&self) -> Result<(), SnapshotError> {
        let s = &self.integrator;
        let bad = |what: PayloadError| Err(what.into());
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !finite(&[self.time, self.t_limit]) || !finite(&self.state) {
            return bad(PayloadError::NonFiniteState);
        }
        if !finite(&s.scalars) || !s.vectors.iter().all(|v| finite(v)) {
            return bad(PayloadError::NonFiniteIntegrator);
        }
        // DOPRI5 scalars: t, h, t_prev, err_old; RK4: h, t, t_prev.
        let (t, h, t_prev) = match (s.kind, s.scalars.as_slice()) {
            (1, &[t, h, t_prev, err_old]) if err_old > 0.0 => (t, h, t_prev),
            (2, &[h, t, t_prev]) => (t, h, t_prev),
            _ => return bad(PayloadError::KindMismatch),
        };
        if !(h > 0.0 && t_prev <= self.time && self.time <= t) {
            return bad(PayloadError::StepTimes);
        }
        Ok(())
    }

    /// The byte form ([`frame`]d JSON with exactly round-tripping floats).
    pub fn to_bytes(&self) -> Vec<u8> {
        frame(
            MAGIC,
            FORMAT_VERSION,
            &serde_json::to_vec(self).unwrap_or_default(),
        )
    }

    /// Parses the byte form, checking magic, version, length and checksum.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, SnapshotError> {
        let payload = unframe(MAGIC, FORMAT_VERSION, bytes)?;
        let snap: Snapshot =
            serde_json::from_slice(payload).map_err(|e| PayloadError::Json(e.to_string()))?;
        if snap.state.len() != NSTATE {
            return Err(PayloadError::StateLength {
                found: snap.state.len(),
            }
            .into());
        }
        Ok(snap)
    }
}
