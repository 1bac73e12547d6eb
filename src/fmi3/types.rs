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

/// Opaque pointer to an FMU instance.
pub type fmi3Instance = *mut c_void;
/// Opaque pointer to the importer's environment.
pub type fmi3InstanceEnvironment = *mut c_void;
/// Opaque pointer to a saved FMU state.
pub type fmi3FMUState = *mut c_void;
/// Handle of a variable (its `valueReference`).
pub type fmi3ValueReference = u32;
/// 32-bit floating point.
pub type fmi3Float32 = f32;
/// 64-bit floating point.
pub type fmi3Float64 = f64;
/// 8-bit signed integer.
pub type fmi3Int8 = i8;
/// 8-bit unsigned integer.
pub type fmi3UInt8 = u8;
/// 16-bit signed integer.
pub type fmi3Int16 = i16;
/// 16-bit unsigned integer.
pub type fmi3UInt16 = u16;
/// 32-bit signed integer.
pub type fmi3Int32 = i32;
/// 32-bit unsigned integer.
pub type fmi3UInt32 = u32;
/// 64-bit signed integer.
pub type fmi3Int64 = i64;
/// 64-bit unsigned integer.
pub type fmi3UInt64 = u64;
/// C `bool`: 1 byte, [`fmi3True`] or [`fmi3False`] (any non-zero byte is read as true).
pub type fmi3Boolean = u8;
/// Character.
pub type fmi3Char = c_char;
/// NUL-terminated UTF-8 string.
pub type fmi3String = *const fmi3Char;
/// Byte of binary data and of a serialized FMU state.
pub type fmi3Byte = u8;
/// Binary data (its length is passed separately).
pub type fmi3Binary = *const fmi3Byte;
/// C `bool`: a Clock's activation (this FMU has no Clocks).
pub type fmi3Clock = u8;
/// C `size_t`.
pub type size_t = usize;
/// C enum `fmi3Status`.
pub type fmi3Status = c_int;
/// C enum `fmi3DependencyKind`.
pub type fmi3DependencyKind = c_int;
/// C enum `fmi3IntervalQualifier`.
pub type fmi3IntervalQualifier = c_int;

/// `fmi3True`.
pub const fmi3True: fmi3Boolean = 1;
/// `fmi3False`.
pub const fmi3False: fmi3Boolean = 0;

/// `fmi3OK`.
pub const fmi3OK: fmi3Status = 0;
/// `fmi3Warning`.
pub const fmi3Warning: fmi3Status = 1;
/// `fmi3Discard`.
pub const fmi3Discard: fmi3Status = 2;
/// `fmi3Error`.
pub const fmi3Error: fmi3Status = 3;
/// `fmi3Fatal`.
pub const fmi3Fatal: fmi3Status = 4;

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
