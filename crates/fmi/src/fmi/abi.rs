//! The bodies of the C functions both standards share, generic over the model and told which
//! standard called (`standard`, `function`: the caller's C name); the tables of
//! `signatures_table.rs` call them from the exports of [`export_fmi2!`](crate::export_fmi2)
//! and [`export_fmi3!`](crate::export_fmi3). The functions of one standard only are in
//! [`super::abi2`] (FMI 2.0) and [`crate::fmi3::abi`] (FMI 3.0).
//!
//! Every function looks the instance handle up in the registry of live instances
//! ([`super::registry`]) before it reads any memory (NULL, freed, forged, wild, an instance of
//! the other standard or of a sibling FMU built by this layer: `Error`, nothing read through
//! the handle), checks the state against the standard's table ([`super::mode`]), NULL arrays
//! with a non-zero length, value references, types and values; refusals are logged as
//! "fmi2Xxx: reason" or "fmi3Xxx: reason". The body runs inside `catch_unwind`: a panic never
//! crosses the C boundary, it puts the instance in state `error` and returns `Error`. Every
//! call runs under the model's floating-point environment and gives the caller's back
//! ([`FpGuard`]).
//!
//! # Safety
//! These functions are meant to be called from C through the exports: pointers must be NULL
//! or valid for the lengths given, as the FMI standard requires of the importer; the instance
//! and FMU-state pointers themselves are checked, never trusted.

#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::args::{guarded, ArgError};
use super::fpenv::FpGuard;
use super::instance::{kind, report_other_standard, Array, Instance};
use super::logger::{Category, Logger};
use super::mode::{self, Interface};
use super::registry;
use super::status::{Failure, FmiResult, Status};
use super::types::size_t;
use super::variables::{Causality, VarType};
use super::{FmuModel, Standard};
use std::ffi::{c_char, c_int, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub use super::abi_state::*;
pub(super) use super::args::{out, slice, slice_mut, string};

const ERROR: c_int = Status::Error as c_int;

/// Runs `body` on the instance behind `c` if it is a live instance of `M` made by `standard`'s
/// functions, in a state of `allowed` (a mask of [`super::mode`]).
pub unsafe fn call<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    allowed: u16,
    body: impl FnOnce(&mut Instance<M>) -> FmiResult,
) -> c_int {
    let _fp = FpGuard::enter();
    let Some(address) = registry::lookup(c, kind::<M>(standard)) else {
        report_other_standard::<M>(c, standard, function);
        return ERROR;
    };
    let check = |inst: &Instance<M>| inst.check_mode(allowed);
    let name: fn(mode::Mode) -> &'static str = match standard {
        Standard::Fmi2 => |m| m.name(),
        Standard::Fmi3 => |m| m.name_in(Standard::Fmi3),
    };
    guarded(address as *mut Instance<M>, function, name, check, body)
}

/// A function this FMU does not provide: refused in every state with `reason` logged.
pub unsafe fn refuse<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    reason: &'static str,
) -> c_int {
    call::<M>(standard, c, function, mode::SET_DEBUG_LOGGING, |_| {
        Err(Failure::error(reason))
    })
}

/// Why an `fmi2Instantiate` or `fmi3Instantiate...` call is refused (logged as
/// "fmi2Instantiate: reason"; the call returns NULL).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum InstantiateError {
    /// The instance name is NULL, not UTF-8, or empty (FMI 2.0) or blank (FMI 3.0).
    #[error("instanceName is NULL, {} or not UTF-8", match .0 {
        Standard::Fmi2 => "empty",
        Standard::Fmi3 => "blank",
    })]
    InstanceName(Standard),
    /// FMI 2.0's `fmuType` is neither interface.
    #[error(
        "fmuType = {value} is neither fmi2ModelExchange ({me}) nor fmi2CoSimulation ({cs})",
        me = super::types::fmi2ModelExchange,
        cs = super::types::fmi2CoSimulation
    )]
    FmuType {
        /// The `fmuType` given.
        value: c_int,
    },
    /// The instantiation token cannot be read.
    #[error(transparent)]
    Token(#[from] ArgError),
    /// The instantiation token is not the model's GUID.
    #[error("{what} {token} does not match this FMU's {guid}")]
    OtherToken {
        /// The argument (`fmuGUID`, `instantiationToken`).
        what: &'static str,
        /// The token given.
        token: String,
        /// The model's GUID.
        guid: &'static str,
    },
    /// `fmi3InstantiateScheduledExecution`.
    #[error("this FMU has no Scheduled Execution interface: use fmi3InstantiateCoSimulation")]
    ScheduledExecution,
    /// `fmi3InstantiateCoSimulation` with `eventModeUsed`.
    #[error(
        "eventModeUsed = true: this FMU has no Event Mode in Co-Simulation \
         (hasEventMode=\"false\")"
    )]
    EventModeUsed,
    /// `fmi3InstantiateCoSimulation` asking for intermediate variables.
    #[error(
        "nRequiredIntermediateVariables = {n}{}: this FMU provides no intermediate update \
         (providesIntermediateUpdate=\"false\")",
        if *.null { " with requiredIntermediateVariables NULL" } else { "" }
    )]
    IntermediateVariables {
        /// `nRequiredIntermediateVariables`.
        n: usize,
        /// `requiredIntermediateVariables` is NULL.
        null: bool,
    },
}

/// The instantiation both standards share once the arguments are read: `checked` (the
/// standard's own checks) or a new instance of `interface` registered for `standard`; NULL on
/// any error (logged through `logger`).
pub unsafe fn instantiate<M: FmuModel>(
    standard: Standard,
    function: &'static str,
    name: &str,
    logger: Logger,
    checked: impl FnOnce() -> Result<Interface, InstantiateError>,
) -> *mut c_void {
    let _fp = FpGuard::enter();
    let result = catch_unwind(AssertUnwindSafe(|| {
        let interface = match checked() {
            Ok(interface) => interface,
            Err(e) => {
                let message = format!("{function}: {e}");
                logger.log(Status::Error, Category::StatusError, &message);
                return None;
            }
        };
        let standard_name = match standard {
            Standard::Fmi2 => String::new(),
            Standard::Fmi3 => format!("{} ", standard.name()),
        };
        logger.event(|| {
            format!(
                "instantiated {} as \"{name}\" for {standard_name}{}",
                M::info().model_identifier,
                interface.name()
            )
        });
        let mut instance = Instance::<M>::new(name, logger, interface);
        instance.set_standard(standard);
        let address = Box::into_raw(Box::new(instance)) as *mut c_void;
        Some(registry::register(kind::<M>(standard), address))
    }));
    result.ok().flatten().unwrap_or(std::ptr::null_mut())
}

/// The instantiation token (FMI 2.0's `fmuGUID`, FMI 3.0's `instantiationToken`) must be the
/// model's GUID.
pub unsafe fn check_token<M: FmuModel>(
    token: *const c_char,
    what: &'static str,
) -> Result<(), InstantiateError> {
    let token = string(token, what)?;
    match token == M::guid() {
        true => Ok(()),
        false => Err(InstantiateError::OtherToken {
            what,
            token: token.to_string(),
            guid: M::guid(),
        }),
    }
}

/// `fmi2FreeInstance`, `fmi3FreeInstance`: frees the instance and every FMU state it handed out.
pub unsafe fn free_instance<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
) {
    let _fp = FpGuard::enter();
    let Some(address) = registry::remove(c, kind::<M>(standard)) else {
        report_other_standard::<M>(c, standard, function);
        return;
    };
    let ptr = address as *mut Instance<M>;
    let _ = catch_unwind(AssertUnwindSafe(|| {
        (*ptr).logger.trace(|| function.into());
        drop(Box::from_raw(ptr));
    }));
}

/// `fmi2SetDebugLogging`, `fmi3SetDebugLogging`.
pub unsafe fn set_debug_logging<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    logging_on: bool,
    n: size_t,
    categories: *const *const c_char,
) -> c_int {
    call::<M>(standard, c, function, mode::SET_DEBUG_LOGGING, |inst| {
        let names = slice(categories, n, "categories[]")?
            .iter()
            .map(|&p| string(p, "a category"))
            .collect::<Result<Vec<&str>, _>>()?;
        inst.logger
            .set_debug_logging(logging_on, &names)
            .map_err(Failure::error)?;
        Ok(Status::Ok)
    })
}

/// The experiment (`fmi2SetupExperiment`), and with `enter` the change to initialization mode
/// in the same call (`fmi3EnterInitializationMode`; a refused experiment changes nothing).
pub unsafe fn setup_experiment<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    enter: bool,
    tolerance: Option<f64>,
    start: f64,
    stop: Option<f64>,
) -> c_int {
    call::<M>(standard, c, function, mode::INSTANTIATED, |inst| {
        let status = inst.setup_experiment(tolerance, start, stop)?;
        match enter {
            true => inst.enter_initialization_mode(),
            false => Ok(status),
        }
    })
}

/// The functions that only move the state machine (`fmi2EnterInitializationMode`,
/// `fmi2ExitInitializationMode`, `fmi3ExitInitializationMode`, `fmi2Terminate`,
/// `fmi3Terminate`, `fmi2Reset`, `fmi3Reset`, `fmi2EnterContinuousTimeMode`,
/// `fmi3EnterContinuousTimeMode`), by what they do.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Transition {
    /// To initialization mode.
    EnterInitialization,
    /// Builds the model; to step mode (Co-Simulation) or event mode (Model Exchange).
    ExitInitialization,
    /// To terminated.
    Terminate,
    /// Back to instantiated, with the default parameters.
    Reset,
    /// Model Exchange: event mode to continuous-time mode.
    EnterContinuousTime,
}

/// A [`Transition`].
pub unsafe fn transition<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    to: Transition,
) -> c_int {
    let allowed = match to {
        Transition::EnterInitialization => mode::INSTANTIATED,
        Transition::ExitInitialization => mode::INITIALIZATION,
        Transition::Terminate => mode::TERMINATE,
        Transition::Reset => mode::FREE_INSTANCE,
        Transition::EnterContinuousTime => mode::EVENT,
    };
    call::<M>(standard, c, function, allowed, |inst| match to {
        Transition::EnterInitialization => inst.enter_initialization_mode(),
        Transition::ExitInitialization => inst.exit_initialization_mode(),
        Transition::Terminate => inst.terminate(),
        Transition::Reset => inst.reset(),
        Transition::EnterContinuousTime => inst.enter_continuous_time_mode(),
    })
}

/// The names of the value-reference and value arrays in `standard`'s messages.
fn array_names(standard: Standard) -> (&'static str, &'static str) {
    match standard {
        Standard::Fmi2 => ("vr[]", "value[]"),
        Standard::Fmi3 => ("valueReferences[]", "values[]"),
    }
}

/// FMI 3.0's `nValues` must equal `nValueReferences`: every variable of this FMU is a scalar
/// (FMI 2.0 passes one length for both).
pub fn same_length(nvr: usize, n_values: usize) -> FmiResult<()> {
    match nvr == n_values {
        true => Ok(()),
        false => Err(Failure::error(format!(
            "nValues = {n_values} differs from nValueReferences = {nvr} (every variable of \
             this FMU is a scalar)"
        ))),
    }
}

/// The value references of a get or set call, checked (not NULL when `nvr` > 0, `n_values` equal
/// to `nvr`), with the name of the values array in this standard's words.
unsafe fn value_references<'a>(
    standard: Standard,
    vr: *const u32,
    nvr: size_t,
    n_values: size_t,
) -> FmiResult<(&'a [u32], &'static str)> {
    let (vr_name, value_name) = array_names(standard);
    same_length(nvr, n_values)?;
    Ok((slice(vr, nvr, vr_name)?, value_name))
}

/// The value reference of FMI 3.0's independent variable `time`: the one after the variable
/// table's last (FMI 3.0 requires exactly one independent variable; FMI 2.0 has none).
pub fn time_vr<M: FmuModel>() -> u32 {
    M::variables().len() as u32
}

/// `fmi2GetReal`/`Integer`/`Boolean`, `fmi3GetFloat64`/`Int32`/`Boolean`: `conv` turns the f64
/// into the C value. FMI 3.0's `fmi3GetFloat64` also reads `time` ([`time_vr`]).
pub unsafe fn get<M: FmuModel, T>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    ty: VarType,
    vr: *const u32,
    nvr: size_t,
    value: *mut T,
    n_values: size_t,
    conv: fn(f64) -> T,
) -> c_int {
    call::<M>(standard, c, function, mode::GET, |inst| {
        let (vrs, value_name) = value_references(standard, vr, nvr, n_values)?;
        let values = slice_mut(value, nvr, value_name)?;
        let time = time_vr::<M>();
        if standard == Standard::Fmi2 || ty != VarType::Real || !vrs.contains(&time) {
            inst.get(ty, vrs, |i, v| values[i] = conv(v))?;
            return Ok(Status::Ok);
        }
        let (at, others): (Vec<usize>, Vec<u32>) = vrs
            .iter()
            .enumerate()
            .filter(|(_, &v)| v != time)
            .map(|(i, &v)| (i, v))
            .unzip();
        inst.get(ty, &others, |i, v| values[at[i]] = conv(v))?;
        let now = inst.time();
        for (i, &v) in vrs.iter().enumerate() {
            if v == time {
                values[i] = conv(now);
            }
        }
        Ok(Status::Ok)
    })
}

/// `fmi2SetReal`/`Integer`/`Boolean`, `fmi3SetFloat64`/`Int32`/`Boolean`: `conv` turns the C
/// value into an f64. FMI 3.0's `time` cannot be set.
pub unsafe fn set<M: FmuModel, T: Copy>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    ty: VarType,
    vr: *const u32,
    nvr: size_t,
    value: *const T,
    n_values: size_t,
    conv: fn(T) -> f64,
) -> c_int {
    call::<M>(standard, c, function, mode::SET, |inst| {
        let (vrs, value_name) = value_references(standard, vr, nvr, n_values)?;
        let time = time_vr::<M>();
        if standard == Standard::Fmi3 && ty == VarType::Real && vrs.contains(&time) {
            return Err(Failure::error(format!(
                "value reference {time} is time, the independent variable: it cannot be set (the \
                 time is startTime of fmi3EnterInitializationMode, then advanced by fmi3DoStep)"
            )));
        }
        let values: Vec<f64> = slice(value, nvr, value_name)?
            .iter()
            .map(|&v| conv(v))
            .collect();
        inst.set(ty, vrs, &values)?;
        Ok(Status::Ok)
    })
}

/// The getters and setters of the types this FMU has no variables of (FMI 2.0's String; FMI
/// 3.0's Float32, the 8-, 16- and 64-bit and unsigned integers, String, Binary): arguments
/// checked, then any value reference is refused naming the variable's real type; an empty
/// request is OK.
pub unsafe fn other_type<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    set: bool,
    type_name: &'static str,
    vr: *const u32,
    nvr: size_t,
    value_is_null: bool,
) -> c_int {
    let allowed = if set { mode::SET } else { mode::GET };
    call::<M>(standard, c, function, allowed, |_| {
        let (vr_name, value_name) = array_names(standard);
        let vrs = slice(vr, nvr, vr_name)?;
        if nvr > 0 && value_is_null {
            return Err(Failure::error(match standard {
                Standard::Fmi2 => format!("{value_name} is NULL although its length is {nvr}"),
                Standard::Fmi3 => {
                    format!("{value_name} is NULL although nValueReferences is {nvr}")
                }
            }));
        }
        let Some(&vr) = vrs.first() else {
            return Ok(Status::Ok);
        };
        let none = format!("(this FMU has no {type_name} variables)");
        Err(Failure::error(match M::variables().get(vr as usize) {
            Some(var) => format!(
                "value reference {vr} is {} of type {}, not {type_name} {none}",
                var.name,
                standard.type_name(var.ty)
            ),
            None if standard == Standard::Fmi3 && vr == time_vr::<M>() => {
                format!("value reference {vr} is time of type Float64, not {type_name} {none}")
            }
            None => format!("unknown value reference {vr} {none}"),
        }))
    })
}

/// `fmi2SetRealInputDerivatives` (`outputs` false), `fmi2GetRealOutputDerivatives`,
/// `fmi3GetOutputDerivatives`: the arguments are checked (Real inputs or outputs, orders at
/// least 1, lengths); with `canInterpolateInputs="false"` and `maxOutputDerivativeOrder="0"` any
/// non-empty request is then an error.
pub unsafe fn derivatives<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    outputs: bool,
    vr: *const u32,
    nvr: size_t,
    order: *const i32,
    value_is_null: bool,
    n_values: size_t,
) -> c_int {
    let (allowed, causality) = match outputs {
        true => (mode::GET_OUTPUT_DERIVATIVES, Causality::Output),
        false => (mode::SET, Causality::Input),
    };
    call::<M>(standard, c, function, allowed, |inst| {
        inst.require(Interface::CoSimulation)?;
        let (vrs, value_name) = value_references(standard, vr, nvr, n_values)?;
        let orders = match standard {
            Standard::Fmi2 => "order[]",
            Standard::Fmi3 => "orders[]",
        };
        let orders = slice(order, nvr, orders)?;
        if nvr > 0 && value_is_null {
            return Err(Failure::error(format!(
                "{value_name} is NULL although its length is {nvr}"
            )));
        }
        for (&vr, &k) in vrs.iter().zip(orders) {
            let var = M::variables()
                .get(vr as usize)
                .ok_or_else(|| Failure::error(format!("unknown value reference {vr}")))?;
            if var.ty != VarType::Real || var.causality != causality {
                let real = standard.type_name(VarType::Real);
                return Err(Failure::error(match standard {
                    Standard::Fmi2 => {
                        format!("{} (vr {vr}) is not a {real} {causality:?}", var.name)
                    }
                    Standard::Fmi3 => format!("{} (vr {vr}) is not a {real} output", var.name),
                }));
            }
            if k < 1 {
                return Err(Failure::error(format!(
                    "order = {k} for {}: must be at least 1",
                    var.name
                )));
            }
        }
        match (nvr, outputs) {
            (0, _) => Ok(Status::Ok),
            (_, true) => Err(Failure::error(
                "output derivatives are not provided (maxOutputDerivativeOrder=\"0\")",
            )),
            (_, false) => Err(Failure::error(
                "input derivatives cannot be used (canInterpolateInputs=\"false\")",
            )),
        }
    })
}

/// `fmi2SetTime`, `fmi3SetTime`.
pub unsafe fn set_time<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    time: f64,
) -> c_int {
    call::<M>(standard, c, function, mode::EVENT_OR_CONTINUOUS, |i| {
        i.set_time(time)
    })
}

/// `fmi2CompletedIntegratorStep`, `fmi3CompletedIntegratorStep`: no step events, never asks to
/// terminate.
pub unsafe fn completed_integrator_step<M: FmuModel, B: From<bool>>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    enter_event_mode: *mut B,
    terminate_simulation: *mut B,
) -> c_int {
    call::<M>(standard, c, function, mode::CONTINUOUS, |i| {
        let enter = out(enter_event_mode, "enterEventMode")?;
        let terminate = out(terminate_simulation, "terminateSimulation")?;
        let e = i.completed_integrator_step()?;
        *enter = e.new_discrete_states_needed.into();
        *terminate = e.terminate_simulation.into();
        Ok(Status::Ok)
    })
}

/// Which array of Model Exchange.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Vector {
    /// dx/dt: `fmi2GetDerivatives`, `fmi3GetContinuousStateDerivatives`.
    Derivatives,
    /// z: `fmi2GetEventIndicators`, `fmi3GetEventIndicators`.
    EventIndicators,
    /// x: `fmi2GetContinuousStates`, `fmi3GetContinuousStates`.
    States,
    /// The nominal magnitudes of x: `fmi2GetNominalsOfContinuousStates`,
    /// `fmi3GetNominalsOfContinuousStates`.
    Nominals,
    /// x, set: `fmi2SetContinuousStates`, `fmi3SetContinuousStates`.
    SetStates,
}

/// The Model Exchange arrays (lengths must be the model's).
pub unsafe fn vector<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    which: Vector,
    values: *mut f64,
    n: size_t,
) -> c_int {
    let (allowed, array) = match which {
        Vector::Derivatives => (mode::GET_DERIVATIVES, Array::Derivatives),
        Vector::EventIndicators => (mode::GET_STATES, Array::EventIndicators),
        Vector::States => (mode::GET_STATES, Array::States),
        Vector::Nominals => (mode::GET_NOMINALS, Array::Nominals),
        Vector::SetStates => (mode::CONTINUOUS, Array::States),
    };
    let what = standard.words().array(array);
    call::<M>(standard, c, function, allowed, |i| {
        if which == Vector::SetStates {
            return i.set_continuous_states(slice(values, n, what)?);
        }
        let values = slice_mut(values, n, what)?;
        match which {
            Vector::Derivatives => i.derivatives(values),
            Vector::EventIndicators => i.event_indicators(values),
            Vector::States => i.continuous_states(values),
            _ => i.nominals(values),
        }
    })
}

/// The arrays of a partial-derivative call: each pointer with its length (FMI 3.0 passes the
/// lengths of `seed` and `sensitivity`, FMI 2.0 implies them: None).
pub struct DerivativeArrays {
    /// The unknowns' value references and their number.
    pub unknowns: (*const u32, size_t),
    /// The knowns' value references and their number.
    pub knowns: (*const u32, size_t),
    /// The seed and its length (FMI 3.0).
    pub seed: (*const f64, Option<size_t>),
    /// The sensitivity and its length (FMI 3.0).
    pub sensitivity: (*mut f64, Option<size_t>),
}

/// `fmi2GetDirectionalDerivative`, `fmi3GetDirectionalDerivative`, `fmi3GetAdjointDerivative`:
/// the arrays are checked (NULL with a non-zero length, FMI 3.0's lengths against the numbers of
/// knowns and unknowns), then [`Instance::partial_derivatives`] checks the value references and
/// computes.
pub unsafe fn partial_derivatives<M: FmuModel>(
    standard: Standard,
    c: *mut c_void,
    function: &'static str,
    which: super::instance::Derivative,
    arrays: DerivativeArrays,
) -> c_int {
    use super::instance::Derivative;
    call::<M>(standard, c, function, mode::GET, |inst| {
        let names = match standard {
            Standard::Fmi2 => ["vUnknown_ref[]", "vKnown_ref[]", "dvKnown[]", "dvUnknown[]"],
            Standard::Fmi3 => ["unknowns[]", "knowns[]", "seed[]", "sensitivity[]"],
        };
        let (n_unknowns, n_knowns) = (arrays.unknowns.1, arrays.knowns.1);
        let (n_seed, n_sensitivity) = match which {
            Derivative::Directional => (n_knowns, n_unknowns),
            Derivative::Adjoint => (n_unknowns, n_knowns),
        };
        for ((given, expected), (name, of)) in [arrays.seed.1, arrays.sensitivity.1]
            .into_iter()
            .zip([n_seed, n_sensitivity])
            .zip([("nSeed", names[2]), ("nSensitivity", names[3])])
        {
            if let Some(n) = given {
                if n != expected {
                    return Err(Failure::error(format!(
                        "{name} = {n}, but {of} must have {expected} elements (one per {}: \
                         every variable of this FMU is a scalar)",
                        match (name, which) {
                            ("nSeed", Derivative::Directional)
                            | ("nSensitivity", Derivative::Adjoint) => "known",
                            _ => "unknown",
                        }
                    )));
                }
            }
        }
        let unknowns = slice(arrays.unknowns.0, n_unknowns, names[0])?.to_vec();
        let knowns = slice(arrays.knowns.0, n_knowns, names[1])?.to_vec();
        let seed = slice(arrays.seed.0, n_seed, names[2])?.to_vec();
        let sensitivity = slice_mut(arrays.sensitivity.0, n_sensitivity, names[3])?;
        inst.partial_derivatives(which, &unknowns, &knowns, &seed, sensitivity)
    })
}
