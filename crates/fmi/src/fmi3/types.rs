//! The FMI 3.0 C types (`fmi3PlatformTypes.h`, `fmi3FunctionTypes.h`) as Rust aliases with the
//! same names, so the exported signatures read like the standard's.
//!
//! `fmi3Boolean` is C `bool` (1 byte); it is a `u8` here, read as "non-zero is true", so a byte
//! other than 0 or 1 from a careless importer is never an invalid Rust `bool`. The C enumerations
//! (`fmi3Status`, `fmi3DependencyKind`, `fmi3IntervalQualifier`) are `int`-sized values for the
//! same reason. `build.rs` includes this file and checks sizes and signedness against the C
//! headers with `_Static_assert`.

#![allow(non_camel_case_types, non_upper_case_globals)]

use std::ffi::{c_char, c_int, c_void};

/// Declares the aliases of the C types: `name = Rust type, "doc";`.
macro_rules! c_types {
    ($($name:ident = $ty:ty, $doc:literal;)*) => { $(#[doc = $doc] pub type $name = $ty;)* };
}

c_types! {
    fmi3Instance = *mut c_void, "Opaque pointer to an FMU instance.";
    fmi3InstanceEnvironment = *mut c_void, "Opaque pointer to the importer's environment.";
    fmi3FMUState = *mut c_void, "Opaque pointer to a saved FMU state.";
    fmi3ValueReference = u32, "Handle of a variable (its `valueReference`).";
    fmi3Float32 = f32, "32-bit floating point.";
    fmi3Float64 = f64, "64-bit floating point.";
    fmi3Int8 = i8, "8-bit signed integer.";
    fmi3UInt8 = u8, "8-bit unsigned integer.";
    fmi3Int16 = i16, "16-bit signed integer.";
    fmi3UInt16 = u16, "16-bit unsigned integer.";
    fmi3Int32 = i32, "32-bit signed integer.";
    fmi3UInt32 = u32, "32-bit unsigned integer.";
    fmi3Int64 = i64, "64-bit signed integer.";
    fmi3UInt64 = u64, "64-bit unsigned integer.";
    fmi3Boolean = u8, "C `bool`: 1 byte, [`fmi3True`] or [`fmi3False`] (any non-zero byte is read as true).";
    fmi3Char = c_char, "Character.";
    fmi3String = *const fmi3Char, "NUL-terminated UTF-8 string.";
    fmi3Byte = u8, "Byte of binary data and of a serialized FMU state.";
    fmi3Binary = *const fmi3Byte, "Binary data (its length is passed separately).";
    fmi3Clock = u8, "C `bool`: a Clock's activation (this FMU has no Clocks).";
    size_t = usize, "C `size_t`.";
    fmi3Status = c_int, "C enum `fmi3Status`.";
    fmi3DependencyKind = c_int, "C enum `fmi3DependencyKind`.";
    fmi3IntervalQualifier = c_int, "C enum `fmi3IntervalQualifier`.";
}

/// Declares the C constants of one type: `name = value,` (each documented by its name).
macro_rules! c_constants {
    ($ty:ty: $($name:ident = $v:literal),*) => { $(#[doc = concat!("`", stringify!($name), "`.")] pub const $name: $ty = $v;)* };
}

c_constants!(fmi3Boolean: fmi3True = 1, fmi3False = 0);
c_constants!(fmi3Status: fmi3OK = 0, fmi3Warning = 1, fmi3Discard = 2, fmi3Error = 3, fmi3Fatal = 4);

/// The logger callback: unlike FMI 2.0's it takes the finished message (no format, no
/// varargs) and no instance name. NULL is `None`.
pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String)>;
/// Clock-update callback of Scheduled Execution (never called: not supported).
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>;
/// Intermediate-update callback of Co-Simulation (never called:
/// `providesIntermediateUpdate="false"`).
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;
/// Preemption-lock callback of Scheduled Execution (never called).
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
/// Preemption-unlock callback of Scheduled Execution (never called).
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;
