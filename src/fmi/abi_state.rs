//! The FMU-state functions of the C ABI (`fmi2GetFMUstate` and friends). A state handed out is
//! an opaque handle registered with its instance, never a pointer the FMU dereferences: each
//! handle is new (never reused, even when memory is), so NULL, forged, foreign, freed and stale
//! handles are refused with `fmi2Error`, and `fmi2FreeInstance` frees what the importer did not.
//!
//! # Safety
//! As for [`super::abi`]: called from C through [`export_fmi2!`](crate::export_fmi2), with
//! pointers that are NULL or valid for the lengths given, as the FMI standard requires of the
//! importer; the instance and state pointers themselves are checked, never trusted.

#![allow(clippy::missing_safety_doc)]

use super::abi::{call, out, slice, slice_mut};
use super::instance::Instance;
use super::logger::Number;
use super::mode;
use super::state::FmuState;
use super::status::{Failure, FmiResult, Status};
use super::types::*;
use super::FmuModel;

/// `fmi2GetFMUstate`: a new state, or the importer's earlier one overwritten.
pub unsafe fn get_fmu_state<M: FmuModel>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    call::<M>(c, "fmi2GetFMUstate", mode::FREE_INSTANCE, |inst| {
        get_state_into(inst, state)
    })
}

/// The body of `fmi2GetFMUstate` (and `fmi3GetFMUState`) once the instance is checked: saves
/// the state into `*state` (a new handle when it is NULL, else the importer's earlier state of
/// this instance, overwritten).
pub unsafe fn get_state_into<M: FmuModel>(
    inst: &mut Instance<M>,
    state: *mut fmi2FMUstate,
) -> FmiResult {
    let slot = out(state, "FMUstate")?;
    store_state(inst, slot, inst.save_state())
}

unsafe fn store_state<M: FmuModel>(
    inst: &mut Instance<M>,
    slot: &mut fmi2FMUstate,
    state: FmuState<M>,
) -> FmiResult {
    let existing = *slot;
    if existing.is_null() {
        *slot = inst.register_state(state);
    } else if let Some(old) = inst.state_mut(existing) {
        *old = state;
    } else {
        return Err(Failure::error(format!(
            "*FMUstate = {existing:p} is not an FMU state of this instance"
        )));
    }
    inst.logger
        .event(|| format!("FMU state saved at t = {} s", Number(inst.time())));
    Ok(Status::Ok)
}

fn owned<M: FmuModel>(inst: &Instance<M>, state: fmi2FMUstate) -> FmiResult<&FmuState<M>> {
    inst.state(state).ok_or_else(|| {
        Failure::error(format!(
            "FMUstate {state:p} is not an FMU state of this instance (NULL, foreign or freed)"
        ))
    })
}

/// `fmi2SetFMUstate`.
pub unsafe fn set_fmu_state<M: FmuModel>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    call::<M>(c, "fmi2SetFMUstate", mode::FREE_INSTANCE, |inst| {
        inst.restore_handle(state)?;
        Ok(Status::Ok)
    })
}

/// `fmi2FreeFMUstate` (`*FMUstate == NULL` is a no-op).
pub unsafe fn free_fmu_state<M: FmuModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    call::<M>(c, "fmi2FreeFMUstate", mode::FREE_INSTANCE, |inst| {
        free_state_at(inst, state)
    })
}

/// The body of `fmi2FreeFMUstate` (and `fmi3FreeFMUState`): frees `*state` and sets it to
/// NULL (`*state == NULL` is a no-op).
pub unsafe fn free_state_at<M: FmuModel>(
    inst: &mut Instance<M>,
    state: *mut fmi2FMUstate,
) -> FmiResult {
    let slot = out(state, "FMUstate")?;
    if slot.is_null() {
        return Ok(Status::Ok);
    }
    if !inst.free_state(*slot) {
        return Err(Failure::error(format!(
            "*FMUstate = {:p} is not an FMU state of this instance",
            *slot
        )));
    }
    *slot = std::ptr::null_mut();
    Ok(Status::Ok)
}

/// `fmi2SerializedFMUstateSize`.
pub unsafe fn serialized_size<M: FmuModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut size_t,
) -> fmi2Status {
    call::<M>(
        c,
        "fmi2SerializedFMUstateSize",
        mode::FREE_INSTANCE,
        |inst| serialized_size_of(inst, state, size),
    )
}

/// The body of `fmi2SerializedFMUstateSize` (and `fmi3SerializedFMUStateSize`).
pub unsafe fn serialized_size_of<M: FmuModel>(
    inst: &mut Instance<M>,
    state: fmi2FMUstate,
    size: *mut size_t,
) -> FmiResult {
    let size = out(size, "size")?;
    *size = owned(inst, state)?.to_bytes().len();
    Ok(Status::Ok)
}

/// `fmi2SerializeFMUstate`: `size` must be at least `fmi2SerializedFMUstateSize`.
pub unsafe fn serialize<M: FmuModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    buf: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    call::<M>(c, "fmi2SerializeFMUstate", mode::FREE_INSTANCE, |inst| {
        serialize_into(inst, state, buf as *mut u8, size)
    })
}

/// The body of `fmi2SerializeFMUstate` (and `fmi3SerializeFMUState`): the state's bytes into
/// `buf` (`size` must be at least the serialized size).
pub unsafe fn serialize_into<M: FmuModel>(
    inst: &mut Instance<M>,
    state: fmi2FMUstate,
    buf: *mut u8,
    size: size_t,
) -> FmiResult {
    let bytes = owned(inst, state)?.to_bytes();
    if size < bytes.len() {
        return Err(Failure::error(format!(
            "size = {size} is smaller than the serialized state ({} bytes)",
            bytes.len()
        )));
    }
    let buf = slice_mut(buf, bytes.len(), "serializedState[]")?;
    buf.copy_from_slice(bytes);
    Ok(Status::Ok)
}

/// `fmi2DeSerializeFMUstate`.
pub unsafe fn deserialize<M: FmuModel>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: size_t,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    call::<M>(c, "fmi2DeSerializeFMUstate", mode::FREE_INSTANCE, |inst| {
        deserialize_into(inst, bytes as *const u8, size, state)
    })
}

/// The body of `fmi2DeSerializeFMUstate` (and `fmi3DeserializeFMUState`): parses and checks
/// the bytes, then stores the state into `*state` as [`get_state_into`] does.
pub unsafe fn deserialize_into<M: FmuModel>(
    inst: &mut Instance<M>,
    bytes: *const u8,
    size: size_t,
    state: *mut fmi2FMUstate,
) -> FmiResult {
    let slot = out(state, "FMUstate")?;
    let bytes = slice(bytes, size, "serializedState[]")?;
    let parsed = FmuState::<M>::from_bytes(bytes).map_err(Failure::error)?;
    store_state(inst, slot, parsed)
}
