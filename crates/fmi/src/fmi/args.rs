//! What the FMI 2.0 and the FMI 3.0 C layers share: checked views of the importer's pointer
//! arguments (NULL with a non-zero length, NULL outputs and strings, non-UTF-8 strings are
//! refused as `Error`, never dereferenced) and [`guarded`], which runs a call's body on an
//! instance inside `catch_unwind` and turns its result, or a panic, into the status code and
//! the log line. Both standards' codes are the same `int`s (ok 0 … fatal 4).

use super::instance::Instance;
use super::mode::Mode;
use super::status::{Failure, FmiResult, Status};
use super::FmuModel;
use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// A pointer argument the importer passed that cannot be read: the argument's name (as the
/// standard names it, e.g. `vr[]`, `instanceName`) and what is wrong with it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum ArgError {
    /// An array pointer is NULL although its length is not 0.
    #[error("{what} is NULL although its length is {n}")]
    NullArray {
        /// The argument.
        what: &'static str,
        /// Its length.
        n: usize,
    },
    /// An output or string pointer is NULL.
    #[error("{what} is NULL")]
    Null {
        /// The argument.
        what: &'static str,
    },
    /// A string that is not UTF-8.
    #[error("{what} is not UTF-8")]
    NotUtf8 {
        /// The argument.
        what: &'static str,
    },
}

impl From<ArgError> for Failure {
    fn from(e: ArgError) -> Self {
        Failure::error(e)
    }
}

/// The array behind `ptr` (`n` elements; NULL allowed only when `n` is 0).
///
/// # Safety
/// `ptr` must be NULL or valid for `n` reads.
pub unsafe fn slice<'a, T>(
    ptr: *const T,
    n: usize,
    what: &'static str,
) -> Result<&'a [T], ArgError> {
    match (n, ptr.is_null()) {
        (0, _) => Ok(&[]),
        (_, true) => Err(ArgError::NullArray { what, n }),
        _ => Ok(std::slice::from_raw_parts(ptr, n)),
    }
}

/// As [`slice()`], writable.
///
/// # Safety
/// `ptr` must be NULL or valid for `n` writes.
pub unsafe fn slice_mut<'a, T>(
    ptr: *mut T,
    n: usize,
    what: &'static str,
) -> Result<&'a mut [T], ArgError> {
    match (n, ptr.is_null()) {
        (0, _) => Ok(&mut []),
        (_, true) => Err(ArgError::NullArray { what, n }),
        _ => Ok(std::slice::from_raw_parts_mut(ptr, n)),
    }
}

/// A non-NULL output pointer.
///
/// # Safety
/// `ptr` must be NULL or valid for a write.
pub unsafe fn out<'a, T>(ptr: *mut T, what: &'static str) -> Result<&'a mut T, ArgError> {
    ptr.as_mut().ok_or(ArgError::Null { what })
}

/// A non-NULL, NUL-terminated UTF-8 string.
///
/// # Safety
/// `ptr` must be NULL or point at a NUL-terminated string.
pub unsafe fn string<'a>(ptr: *const c_char, what: &'static str) -> Result<&'a str, ArgError> {
    if ptr.is_null() {
        return Err(ArgError::Null { what });
    }
    CStr::from_ptr(ptr)
        .to_str()
        .map_err(|_| ArgError::NotUtf8 { what })
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs one C call on a live instance: the call trace (with the state named by
/// `state_name`, the standard's names), `check` (the state machine), then `body`, all inside
/// `catch_unwind`. A refusal is logged as "`function`: reason" and returns its status; a panic
/// puts the instance in state `error`, is logged, and returns `Error`.
///
/// # Safety
/// `inst` must point at a live instance (the caller has checked the pointer).
pub unsafe fn guarded<M: FmuModel>(
    inst: *mut Instance<M>,
    function: &'static str,
    state_name: fn(Mode) -> &'static str,
    check: impl FnOnce(&Instance<M>) -> FmiResult<()>,
    body: impl FnOnce(&mut Instance<M>) -> FmiResult,
) -> c_int {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let inst = &mut *inst;
        inst.logger.trace_call(function, state_name(inst.mode()));
        check(inst)?;
        body(inst)
    }));
    let inst = &mut *inst;
    match result {
        Ok(Ok(status)) => status.code(),
        Ok(Err(failure)) => {
            inst.report(function, &failure);
            failure.status.code()
        }
        Err(payload) => {
            inst.enter_error_mode();
            let message = format!(
                "internal error ({}); instance now in state error",
                panic_message(&*payload)
            );
            inst.report(function, &Failure::error(message));
            Status::Error.code()
        }
    }
}
