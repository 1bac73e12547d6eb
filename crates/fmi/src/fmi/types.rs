//! The FMI 2.0 C types (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`) as Rust aliases with the
//! same names, so the exported signatures read like the standard's.
//!
//! The C enumerations (`fmi2Status`, `fmi2Type`, `fmi2StatusKind`) are `int`-sized values here:
//! a value received from C is then never an invalid Rust enum. `build.rs` includes this file and
//! checks sizes, signedness and the callback struct's layout against the C headers.

#![allow(non_camel_case_types, non_upper_case_globals)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// Opaque pointer to an FMU instance.
pub type fmi2Component = *mut c_void;
/// Opaque pointer to the importer's environment.
pub type fmi2ComponentEnvironment = *mut c_void;
/// Opaque pointer to a saved FMU state.
pub type fmi2FMUstate = *mut c_void;
/// Handle of a variable (its `valueReference`).
pub type fmi2ValueReference = c_uint;
/// Real value.
pub type fmi2Real = f64;
/// Integer value.
pub type fmi2Integer = c_int;
/// Boolean value (`fmi2True`, `fmi2False`).
pub type fmi2Boolean = c_int;
/// Character.
pub type fmi2Char = c_char;
/// NUL-terminated UTF-8 string.
pub type fmi2String = *const fmi2Char;
/// Byte of a serialized FMU state.
pub type fmi2Byte = c_char;
/// C `size_t`.
pub type size_t = usize;
/// C enum `fmi2Status`.
pub type fmi2Status = c_int;
/// C enum `fmi2Type`.
pub type fmi2Type = c_int;
/// C enum `fmi2StatusKind`.
pub type fmi2StatusKind = c_int;

/// `fmi2True`.
pub const fmi2True: fmi2Boolean = 1;
/// `fmi2False`.
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2ModelExchange`.
pub const fmi2ModelExchange: fmi2Type = 0;
/// `fmi2CoSimulation`.
pub const fmi2CoSimulation: fmi2Type = 1;

/// `fmi2DoStepStatus`.
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
/// `fmi2PendingStatus`.
pub const fmi2PendingStatus: fmi2StatusKind = 1;
/// `fmi2LastSuccessfulTime`.
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const fmi2Terminated: fmi2StatusKind = 3;

/// The logger callback. It is variadic in C; this FMU always calls it with the message already
/// formatted, passing `"%s"` as the format and the message as its one argument.
pub type fmi2CallbackLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);
/// `calloc`-like allocator callback.
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(size_t, size_t) -> *mut c_void;
/// `free`-like callback.
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
/// Callback for asynchronous steps (never called: steps are synchronous).
pub type fmi2StepFinished = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status);

/// The callbacks passed to `fmi2Instantiate` (null function pointers are `None`).
#[repr(C)]
#[allow(non_snake_case)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Message logger.
    pub logger: Option<fmi2CallbackLogger>,
    /// Allocator (unused: `canNotUseMemoryManagementFunctions="true"`).
    pub allocateMemory: Option<fmi2CallbackAllocateMemory>,
    /// Deallocator (unused).
    pub freeMemory: Option<fmi2CallbackFreeMemory>,
    /// Asynchronous-step notification (unused).
    pub stepFinished: Option<fmi2StepFinished>,
    /// Passed back to the logger.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2EventInfo`, filled by `fmi2NewDiscreteStates`.
#[repr(C)]
#[allow(non_snake_case)]
#[derive(Debug, Clone, Copy, Default)]
pub struct fmi2EventInfo {
    /// Another event iteration is needed.
    pub newDiscreteStatesNeeded: fmi2Boolean,
    /// The FMU asks to terminate.
    pub terminateSimulation: fmi2Boolean,
    /// The nominals of the continuous states changed.
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    /// The values of the continuous states changed.
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    /// `nextEventTime` is defined.
    pub nextEventTimeDefined: fmi2Boolean,
    /// The next time event (s).
    pub nextEventTime: fmi2Real,
}
