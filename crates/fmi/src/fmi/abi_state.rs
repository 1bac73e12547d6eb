//! The FMU-state functions of the C ABI of both standards (`fmi2GetFMUstate`, `fmi3GetFMUState`
//! and friends). A state handed out is an opaque handle registered with its instance, never a
//! pointer the FMU dereferences: each handle is new (never reused, even when memory is), so
//! NULL, forged, foreign, freed and stale handles are refused with `Error`, and
//! `fmi2FreeInstance`/`fmi3FreeInstance` free what the importer did not.
//!
//! # Safety
//! As for [`super::abi`]: called from C through the exports, with pointers that are NULL or
//! valid for the lengths given, as the FMI standard requires of the importer; the instance and
//! state pointers themselves are checked, never trusted.

#![allow(clippy::missing_safety_doc)]

use super::abi::{call, out, slice, slice_mut};
use super::instance::Instance;
use super::logger::Number;
use super::mode;
use super::state::FmuState;
use super::status::{Failure, FmiResult, Status};
use super::types::size_t;
use super::{FmuModel, Standard};
use std::ffi::{c_int, c_void};

/// An FMU-state handle (`Handle`, `fmi3FMUState`).
type Handle = *mut c_void;

/// What an FMU-state function does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StateCall {
    /// `fmi2GetFMUstate`, `fmi3GetFMUState`: a new state into `*FMUstate`, or the importer's
    /// earlier one of this instance overwritten.
    Get,
    /// `fmi2FreeFMUstate`, `fmi3FreeFMUState` (`*FMUstate == NULL` is a no-op).
    Free,
}

/// `fmi2GetFMUstate`, `fmi3GetFMUState`, `fmi2FreeFMUstate`, `fmi3FreeFMUState`.
pub unsafe fn fmu_state<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    what: StateCall,
    state: *mut Handle,
) -> c_int {
    call::<M>(
        standard,
        c,
        function,
        mode::FREE_INSTANCE,
        |inst| match what {
            StateCall::Get => {
                let slot = out(state, "FMUstate")?;
                store_state(inst, slot, inst.save_state())
            }
            StateCall::Free => free_state_at(inst, state),
        },
    )
}

unsafe fn store_state<M: FmuModel>(
    inst: &mut Instance<M>,
    slot: &mut Handle,
    state: FmuState<M>,
) -> FmiResult {
    match *slot {
        existing if existing.is_null() => *slot = inst.register_state(state),
        existing => inst.replace_state(existing, state)?,
    }
    inst.logger
        .event(|| format!("FMU state saved at t = {} s", Number(inst.time())));
    Ok(Status::Ok)
}

/// `fmi2SetFMUstate`, `fmi3SetFMUState`.
pub unsafe fn set_fmu_state<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    state: Handle,
) -> c_int {
    call::<M>(standard, c, function, mode::FREE_INSTANCE, |inst| {
        inst.restore_handle(state)?;
        Ok(Status::Ok)
    })
}

/// Frees `*state` and sets it to NULL (`*state == NULL` is a no-op).
unsafe fn free_state_at<M: FmuModel>(inst: &mut Instance<M>, state: *mut Handle) -> FmiResult {
    let slot = out(state, "FMUstate")?;
    if slot.is_null() {
        return Ok(Status::Ok);
    }
    inst.free_state(*slot)?;
    *slot = std::ptr::null_mut();
    Ok(Status::Ok)
}

/// `fmi2SerializedFMUstateSize`, `fmi3SerializedFMUStateSize`.
pub unsafe fn serialized_size<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    state: Handle,
    size: *mut size_t,
) -> c_int {
    call::<M>(standard, c, function, mode::FREE_INSTANCE, |inst| {
        let size = out(size, "size")?;
        *size = inst.state(state)?.to_bytes().len();
        Ok(Status::Ok)
    })
}

/// `fmi2SerializeFMUstate`, `fmi3SerializeFMUState`: the state's bytes into `buf` (`size` must
/// be at least the serialized size).
pub unsafe fn serialize<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    state: Handle,
    buf: *mut u8,
    size: size_t,
) -> c_int {
    call::<M>(standard, c, function, mode::FREE_INSTANCE, |inst| {
        let bytes = inst.state(state)?.to_bytes();
        if size < bytes.len() {
            return Err(Failure::error(format!(
                "size = {size} is smaller than the serialized state ({} bytes)",
                bytes.len()
            )));
        }
        let buf = slice_mut(buf, bytes.len(), "serializedState[]")?;
        buf.copy_from_slice(bytes);
        Ok(Status::Ok)
    })
}

/// `fmi2DeSerializeFMUstate`, `fmi3DeserializeFMUState`: parses and checks the bytes, then
/// stores the state into `*state` as [`StateCall::Get`] does.
pub unsafe fn deserialize<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    bytes: *const u8,
    size: size_t,
    state: *mut Handle,
) -> c_int {
    call::<M>(standard, c, function, mode::FREE_INSTANCE, |inst| {
        let slot = out(state, "FMUstate")?;
        let bytes = slice(bytes, size, "serializedState[]")?;
        let parsed = FmuState::<M>::from_bytes(bytes).map_err(Failure::error)?;
        store_state(inst, slot, parsed)
    })
}
