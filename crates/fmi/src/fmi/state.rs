//! FMU states (`fmi2GetFMUstate` and friends): the instance's own fields plus the model's
//! snapshot, and their byte form for `fmi2SerializeFMUstate`.
//!
//! Byte form (little-endian): a [`frame`] with magic `FMI2STAT` around FNV-1a-64 of the model's
//! GUID (u64, so that a state of another FMU or interface version is refused) and the body.
//! Body: mode (u8), start time, stop time and
//! tolerance (flag u8 + f64 each), time, last successful time (f64), terminate flag (u8), the
//! parameter values in value-reference order (u32 count + f64 each), the model snapshot (u8 flag
//! + u64 length + [`FmuModel::snapshot_to_bytes`], itself versioned and checksummed).

use super::instance::time_tolerance;
use super::mode::{self, Mode};
use super::session::{Experiment, Session};
use super::FmuModel;
use crate::fmi::variables::{Access, ValueError};
use crate::framing::{fnv1a, frame, unframe, FrameError};
use std::cell::OnceCell;

const MAGIC: &[u8; 8] = b"FMI2STAT";
/// Version of the byte form (2: the shared [`frame`]; 3: its CRC-64 checksum).
pub const FORMAT_VERSION: u32 = 3;

/// A saved instance state.
pub struct FmuState<M: FmuModel> {
    /// Where the instance was in its run (mode, experiment, times, termination flag).
    pub session: Session,
    /// The parameter set before initialization (the model carries its own afterwards).
    pub params: M::Params,
    /// The model, if it was built.
    pub model: Option<M::Snapshot>,
    bytes: OnceCell<Vec<u8>>,
}

impl<M: FmuModel> FmuState<M> {
    /// Assembles a state.
    pub fn new(session: Session, params: M::Params, model: Option<M::Snapshot>) -> Self {
        Self {
            session,
            params,
            model,
            bytes: OnceCell::new(),
        }
    }

    /// The byte form (computed once).
    pub fn to_bytes(&self) -> &[u8] {
        self.bytes.get_or_init(|| self.encode())
    }

    fn encode(&self) -> Vec<u8> {
        let mut body = Vec::new();
        let session = &self.session;
        body.push(session.mode as u8);
        put_f64(&mut body, session.experiment.start);
        put_opt(&mut body, session.experiment.stop);
        put_opt(&mut body, session.experiment.tolerance);
        put_f64(&mut body, session.time);
        put_f64(&mut body, session.last_successful_time);
        body.push(session.wants_termination as u8);
        let values: Vec<f64> = M::variables()
            .iter()
            .filter_map(|v| match v.access {
                Access::Param { get, .. } => Some(get(&self.params)),
                _ => None,
            })
            .collect();
        body.extend_from_slice(&(values.len() as u32).to_le_bytes());
        for v in values {
            put_f64(&mut body, v);
        }
        match &self.model {
            Some(snap) => {
                let bytes = M::snapshot_to_bytes(snap);
                body.push(1);
                body.extend_from_slice(&(bytes.len() as u64).to_le_bytes());
                body.extend_from_slice(&bytes);
            }
            None => body.push(0),
        }
        let mut payload = fnv1a(M::guid().as_bytes()).to_le_bytes().to_vec();
        payload.extend_from_slice(&body);
        frame(MAGIC, FORMAT_VERSION, &payload)
    }

    /// Parses the byte form; truncated, corrupted or foreign bytes are an error.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, StateError<M::Error>> {
        let payload = unframe(MAGIC, FORMAT_VERSION, bytes).map_err(|e| match e {
            FrameError::BadMagic => StateError::NotAState,
            FrameError::Truncated => StateError::BadLength { len: bytes.len() },
            FrameError::Version { found, expected } => StateError::Version { found, expected },
            FrameError::Checksum => StateError::Checksum,
        })?;
        let mut r = Reader {
            bytes: payload,
            pos: 0,
        };
        if r.u64()? != fnv1a(M::guid().as_bytes()) {
            return Err(StateError::OtherFmu);
        }
        let body_end = payload.len();
        let mode = Mode::from_u8(r.u8()?).ok_or(StateError::InvalidMode)?;
        let experiment = Experiment {
            start: r.f64()?,
            stop: r.opt()?,
            tolerance: r.opt()?,
        };
        let (time, last_successful_time) = (r.f64()?, r.f64()?);
        let wants_termination = r.u8()? != 0;
        let mut params = M::Params::default();
        let settable: Vec<_> = M::variables()
            .iter()
            .filter(|v| matches!(v.access, Access::Param { .. }))
            .collect();
        if r.u32()? as usize != settable.len() {
            return Err(StateError::ParameterCount);
        }
        for var in settable {
            let value = r.f64()?;
            var.check(value)?;
            if let Access::Param { set, .. } = var.access {
                set(&mut params, value);
            }
        }
        let model = match r.u8()? {
            0 => None,
            _ => {
                let n = usize::try_from(r.u64()?).map_err(|_| StateError::SnapshotTooLarge)?;
                Some(M::snapshot_from_bytes(r.take(n)?).map_err(StateError::Model)?)
            }
        };
        if r.pos != body_end {
            return Err(StateError::UnreadBytes);
        }
        check_consistent(
            mode,
            &experiment,
            time,
            last_successful_time,
            model.is_some(),
        )?;
        let session = Session {
            mode,
            experiment,
            time,
            last_successful_time,
            wants_termination,
        };
        Ok(Self::new(session, params, model))
    }
}

/// What a state saved by this layer always satisfies: a state `fmi2GetFMUstate` can be called
/// in, finite times inside the experiment (from the start time; not after the stop time but in
/// Model Exchange), and a model from initialization on.
fn check_consistent(
    mode: Mode,
    experiment: &Experiment,
    time: f64,
    last_successful_time: f64,
    has_model: bool,
) -> Result<(), Inconsistency> {
    if mode.bit() & mode::FREE_INSTANCE == 0 || mode == Mode::StepCanceled {
        return Err(Inconsistency::Unsaveable { mode: mode.name() });
    }
    let Experiment {
        start,
        stop,
        tolerance,
    } = *experiment;
    let stop_ok = stop.map_or(true, |s| s.is_finite() && s >= start);
    let tol_ok = tolerance.map_or(true, |t| t.is_finite() && t > 0.0);
    if !start.is_finite() || !stop_ok || !tol_ok {
        return Err(Inconsistency::Experiment);
    }
    if !time.is_finite() || !last_successful_time.is_finite() || time < start {
        return Err(Inconsistency::Time);
    }
    // Co-Simulation never passes the stop time (a step ending within the tolerance after it
    // ends on it), nor does an instance before initialization. (Model Exchange may: the
    // importer's solver sets times beyond it and interpolates back.)
    let before_the_end = matches!(
        mode,
        Mode::Instantiated | Mode::InitializationMode | Mode::StepComplete | Mode::StepFailed
    );
    let after_stop = |t: f64| stop.is_some_and(|s| t - s > time_tolerance(0.0, t, s));
    if before_the_end && (after_stop(time) || after_stop(last_successful_time)) {
        return Err(Inconsistency::AfterStop);
    }
    let initialized = !matches!(mode, Mode::Instantiated | Mode::InitializationMode);
    if initialized && !has_model {
        return Err(Inconsistency::NoModel { mode: mode.name() });
    }
    Ok(())
}

/// The body ends before a field it must hold.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("serialized FMU state is truncated")]
pub struct Truncated;

/// Why a serialized FMU state is refused ([`FmuState::from_bytes`]); `E` is the model's
/// [`FmuModel::Error`], which a refused model snapshot carries.
#[derive(Debug, thiserror::Error)]
pub enum StateError<E> {
    /// The magic is not `FMI2STAT`.
    #[error("the bytes are not a serialized FMU state")]
    NotAState,
    /// The frame's length field disagrees with the number of bytes.
    #[error("serialized FMU state is truncated or has trailing bytes ({len} bytes)")]
    BadLength {
        /// The number of bytes given.
        len: usize,
    },
    /// A state of another format version.
    #[error("serialized FMU state has format version {found}, this FMU reads {expected}")]
    Version {
        /// The version in the bytes.
        found: u32,
        /// The version this FMU writes and reads.
        expected: u32,
    },
    /// The checksum does not match the bytes.
    #[error("serialized FMU state is corrupted (checksum mismatch)")]
    Checksum,
    /// The state was saved by another FMU (its GUID hash differs).
    #[error("serialized FMU state belongs to another FMU (GUID differs)")]
    OtherFmu,
    /// The body ends early.
    #[error(transparent)]
    Truncated(#[from] Truncated),
    /// The mode byte names no state of the state machine.
    #[error("serialized FMU state has an invalid mode")]
    InvalidMode,
    /// The count of parameter values is not this model's.
    #[error("serialized FMU state has a different number of parameters")]
    ParameterCount,
    /// A parameter value its variable refuses.
    #[error(transparent)]
    Parameter(#[from] ValueError),
    /// The model snapshot's length does not fit in memory.
    #[error("model snapshot too large")]
    SnapshotTooLarge,
    /// The model refused its snapshot.
    #[error(transparent)]
    Model(E),
    /// Bytes are left after the model snapshot.
    #[error("serialized FMU state has unread bytes")]
    UnreadBytes,
    /// The fields parse but no instance of this layer could have saved them.
    #[error("serialized FMU state is inconsistent: {0}")]
    Inconsistent(#[from] Inconsistency),
}

/// What is inconsistent in a parsed FMU state ([`StateError::Inconsistent`]).
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum Inconsistency {
    /// A state `fmi2GetFMUstate` cannot be called in.
    #[error("state {mode} cannot be saved")]
    Unsaveable {
        /// The state's name.
        mode: &'static str,
    },
    /// Start time, stop time or tolerance not finite or out of order.
    #[error("invalid experiment settings (start time, stop time, tolerance)")]
    Experiment,
    /// The time is not finite or before the start time.
    #[error("time is not finite or before the start time")]
    Time,
    /// A Co-Simulation time after the stop time.
    #[error("time after the stop time")]
    AfterStop,
    /// An initialized state without a model.
    #[error("state {mode} without a model")]
    NoModel {
        /// The state's name.
        mode: &'static str,
    },
}

fn put_f64(out: &mut Vec<u8>, v: f64) {
    out.extend_from_slice(&v.to_le_bytes());
}

fn put_opt(out: &mut Vec<u8>, v: Option<f64>) {
    out.push(v.is_some() as u8);
    put_f64(out, v.unwrap_or(0.0));
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], Truncated> {
        let end = self.pos.checked_add(n).filter(|&e| e <= self.bytes.len());
        let end = end.ok_or(Truncated)?;
        let s = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], Truncated> {
        self.take(N)?.try_into().map_err(|_| Truncated)
    }
    fn u8(&mut self) -> Result<u8, Truncated> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, Truncated> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    fn u64(&mut self) -> Result<u64, Truncated> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    fn f64(&mut self) -> Result<f64, Truncated> {
        Ok(f64::from_bits(self.u64()?))
    }
    fn opt(&mut self) -> Result<Option<f64>, Truncated> {
        let flag = self.u8()?;
        let v = self.f64()?;
        Ok((flag != 0).then_some(v))
    }
}
