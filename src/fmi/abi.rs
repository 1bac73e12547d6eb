//! The bodies of the FMI 2.0 C functions, generic over the model; [`export_fmi2!`](crate::export_fmi2) exports them
//! under the standard's names for one model.
//!
//! Every function looks the instance handle up in the registry of live instances
//! ([`super::registry`]) before it reads any memory (NULL, freed, forged, wild, an FMI 3.0
//! instance or an instance of a sibling FMU built by this layer: `fmi2Error`, nothing read
//! through the handle), the state
//! against the standard's table ([`super::mode`]), NULL arrays with a non-zero length, value
//! references, types and values; refusals are logged as "fmi2Xxx: reason". The body runs inside `catch_unwind`: a panic never
//! crosses the C boundary, it puts the instance in state `error` and returns `fmi2Error`. Every
//! call runs under the model's floating-point environment and gives the caller's back
//! ([`FpGuard`]).
//!
//! # Safety
//! These functions are meant to be called from C through [`export_fmi2!`](crate::export_fmi2): pointers must be NULL
//! or valid for the lengths given, as the FMI standard requires of the importer.

#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::args::guarded;
use super::fpenv::FpGuard;
use super::instance::{kind, report_other_standard, Instance};
use super::logger::{Category, Logger};
use super::mode::{self, Interface, Mode};
use super::registry;
use super::status::{Failure, FmiResult, Status};
use super::types::*;
use super::FmuModel;
use crate::fmi::variables::{Causality, VarType};
use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

pub use super::abi_state::*;

const ERROR: fmi2Status = Status::Error as fmi2Status;

pub(super) use super::args::{out, slice, slice_mut, string};

/// Runs `body` on the instance behind `c` if it is valid and in a state of `allowed`.
pub(super) unsafe fn call<M: FmuModel>(
    c: fmi2Component,
    function: &'static str,
    allowed: u16,
    body: impl FnOnce(&mut Instance<M>) -> FmiResult,
) -> fmi2Status {
    let _fp = FpGuard::enter();
    let Some(inst) = registry::lookup(c, kind::<M>()) else {
        report_other_standard::<M>(c, 2, function);
        return ERROR;
    };
    let check = |inst: &Instance<M>| inst.check_mode(allowed);
    guarded(inst as *mut Instance<M>, function, Mode::name, check, body)
}

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: NULL on any error (logged when a logger was given).
pub unsafe fn instantiate<M: FmuModel>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    _resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let _fp = FpGuard::enter();
    let result = catch_unwind(AssertUnwindSafe(|| {
        let functions = functions.as_ref()?;
        let name = string(instance_name, "instanceName").unwrap_or("");
        let logger = Logger::new(
            functions.logger,
            functions.componentEnvironment,
            name,
            logging_on != 0,
        );
        let checked = (|| {
            if name.is_empty() {
                return Err("instanceName is NULL, empty or not UTF-8".to_string());
            }
            let interface = if fmu_type == fmi2CoSimulation {
                Interface::CoSimulation
            } else if fmu_type == fmi2ModelExchange {
                Interface::ModelExchange
            } else {
                return Err(format!(
                    "fmuType = {fmu_type} is neither fmi2ModelExchange ({fmi2ModelExchange}) \
                     nor fmi2CoSimulation ({fmi2CoSimulation})"
                ));
            };
            let guid = string(guid, "fmuGUID").map_err(|f| f.message)?;
            if guid != M::guid() {
                return Err(format!(
                    "fmuGUID {guid} does not match this FMU's {}",
                    M::guid()
                ));
            }
            Ok(interface)
        })();
        let interface = match checked {
            Ok(interface) => interface,
            Err(e) => {
                logger.log(
                    Status::Error,
                    Category::StatusError,
                    &format!("fmi2Instantiate: {e}"),
                );
                return None;
            }
        };
        logger.event(|| {
            format!(
                "instantiated {} as \"{name}\" for {}",
                M::info().model_identifier,
                interface.name()
            )
        });
        let instance = Instance::<M>::new(name, logger, interface);
        let address = Box::into_raw(Box::new(instance)) as *mut std::ffi::c_void;
        Some(registry::register(kind::<M>(), address))
    }));
    result.ok().flatten().unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`: frees the instance and every FMU state it handed out.
pub unsafe fn free_instance<M: FmuModel>(c: fmi2Component) {
    let _fp = FpGuard::enter();
    let Some(address) = registry::remove(c, kind::<M>()) else {
        report_other_standard::<M>(c, 2, "fmi2FreeInstance");
        return;
    };
    let ptr = address as *mut Instance<M>;
    let _ = catch_unwind(AssertUnwindSafe(|| {
        (*ptr).logger.trace(|| "fmi2FreeInstance".into());
        drop(Box::from_raw(ptr));
    }));
}

/// `fmi2SetDebugLogging`.
pub unsafe fn set_debug_logging<M: FmuModel>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: size_t,
    categories: *const fmi2String,
) -> fmi2Status {
    call::<M>(c, "fmi2SetDebugLogging", mode::SET_DEBUG_LOGGING, |inst| {
        let names = slice(categories, n, "categories[]")?
            .iter()
            .map(|&p| string(p, "a category"))
            .collect::<FmiResult<Vec<&str>>>()?;
        inst.logger
            .set_debug_logging(logging_on != 0, &names)
            .map_err(Failure::error)?;
        Ok(Status::Ok)
    })
}

/// `fmi2SetupExperiment`.
pub unsafe fn setup_experiment<M: FmuModel>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    call::<M>(c, "fmi2SetupExperiment", mode::INSTANTIATED, |inst| {
        let tol = (tolerance_defined != 0).then_some(tolerance);
        inst.setup_experiment(tol, start, (stop_defined != 0).then_some(stop))
    })
}

/// `fmi2EnterInitializationMode`.
pub unsafe fn enter_initialization_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2EnterInitializationMode", mode::INSTANTIATED, |i| {
        i.enter_initialization_mode()
    })
}

/// `fmi2ExitInitializationMode`.
pub unsafe fn exit_initialization_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2ExitInitializationMode", mode::INITIALIZATION, |i| {
        i.exit_initialization_mode()
    })
}

/// `fmi2Terminate`.
pub unsafe fn terminate<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2Terminate", mode::TERMINATE, |i| i.terminate())
}

/// `fmi2Reset`.
pub unsafe fn reset<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2Reset", mode::FREE_INSTANCE, |i| i.reset())
}

/// `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean`: `conv` turns the f64 into the C value.
pub unsafe fn get<M: FmuModel, T>(
    c: fmi2Component,
    function: &'static str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut T,
    conv: fn(f64) -> T,
) -> fmi2Status {
    call::<M>(c, function, mode::GET, |inst| {
        let vrs = slice(vr, nvr, "vr[]")?;
        let values = slice_mut(value, nvr, "value[]")?;
        inst.get(ty, vrs, |i, v| values[i] = conv(v))?;
        Ok(Status::Ok)
    })
}

/// `fmi2SetReal`, `fmi2SetInteger`, `fmi2SetBoolean`: `conv` turns the C value into an f64.
pub unsafe fn set<M: FmuModel, T: Copy>(
    c: fmi2Component,
    function: &'static str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const T,
    conv: fn(T) -> f64,
) -> fmi2Status {
    call::<M>(c, function, mode::SET, |inst| {
        let vrs = slice(vr, nvr, "vr[]")?;
        let values: Vec<f64> = slice(value, nvr, "value[]")?
            .iter()
            .map(|&v| conv(v))
            .collect();
        inst.set(ty, vrs, &values)?;
        Ok(Status::Ok)
    })
}

/// `fmi2GetString` and `fmi2SetString` (`set` selects the state mask): the model has no String
/// variables, so any value reference is refused.
pub unsafe fn strings<M: FmuModel>(
    c: fmi2Component,
    set: bool,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value_is_null: bool,
) -> fmi2Status {
    let (function, allowed) = match set {
        true => ("fmi2SetString", mode::SET),
        false => ("fmi2GetString", mode::GET),
    };
    call::<M>(c, function, allowed, |inst| {
        let vrs = slice(vr, nvr, "vr[]")?;
        if nvr > 0 && value_is_null {
            return Err(Failure::error(format!(
                "value[] is NULL although its length is {nvr}"
            )));
        }
        inst.no_strings(vrs)?;
        Ok(Status::Ok)
    })
}

/// `fmi2GetDirectionalDerivative`: not provided.
pub unsafe fn get_directional_derivative<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2GetDirectionalDerivative", mode::GET, |_| {
        Err(Failure::error(
            "directional derivatives are not provided (providesDirectionalDerivative=\"false\")",
        ))
    })
}

/// `fmi2SetRealInputDerivatives` / `fmi2GetRealOutputDerivatives`: arguments are checked (Real
/// inputs/outputs, order ≥ 1); with `canInterpolateInputs="false"` and
/// `maxOutputDerivativeOrder="0"` any non-empty request is then `fmi2Error`.
pub unsafe fn derivatives<M: FmuModel>(
    c: fmi2Component,
    outputs: bool,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    order: *const fmi2Integer,
    value_is_null: bool,
) -> fmi2Status {
    let (function, allowed, causality) = match outputs {
        true => (
            "fmi2GetRealOutputDerivatives",
            mode::GET_OUTPUT_DERIVATIVES,
            Causality::Output,
        ),
        false => ("fmi2SetRealInputDerivatives", mode::SET, Causality::Input),
    };
    call::<M>(c, function, allowed, |inst| {
        inst.require(Interface::CoSimulation)?;
        let vrs = slice(vr, nvr, "vr[]")?;
        let orders = slice(order, nvr, "order[]")?;
        if nvr > 0 && value_is_null {
            return Err(Failure::error(format!(
                "value[] is NULL although its length is {nvr}"
            )));
        }
        for (&vr, &k) in vrs.iter().zip(orders) {
            let var = M::variables()
                .get(vr as usize)
                .ok_or_else(|| Failure::error(format!("unknown value reference {vr}")))?;
            if var.ty != VarType::Real || var.causality != causality {
                return Err(Failure::error(format!(
                    "{} (vr {vr}) is not a Real {causality:?}",
                    var.name
                )));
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

/// `fmi2DoStep`.
pub unsafe fn do_step<M: FmuModel>(c: fmi2Component, t: fmi2Real, h: fmi2Real) -> fmi2Status {
    call::<M>(c, "fmi2DoStep", mode::DO_STEP, |inst| inst.do_step(t, h))
}

/// `fmi2CancelStep`: always refused, steps are synchronous (the instance is never in
/// `stepInProgress`, the only state that allows the call), with a message saying so.
pub unsafe fn cancel_step<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2CancelStep", mode::SET_DEBUG_LOGGING, |inst| {
        Err(Failure::error(format!(
            "illegal call sequence in state {}: steps are synchronous (fmi2DoStep never returns \
             fmi2Pending), so there is no step to cancel (allowed in: {})",
            inst.mode().name(),
            Mode::describe(mode::CANCEL_STEP)
        )))
    })
}

/// The `fmi2GetXxxStatus` functions. `kind` must be a valid `fmi2StatusKind`; kinds this FMU has
/// no value for give `fmi2Discard` (as the standard says for unavailable status information).
pub unsafe fn get_status<M: FmuModel, T>(
    c: fmi2Component,
    function: &'static str,
    kind: fmi2StatusKind,
    value: *mut T,
    read: fn(&Instance<M>, fmi2StatusKind) -> Option<T>,
) -> fmi2Status {
    call::<M>(c, function, mode::GET_STATUS, |inst| {
        inst.require(Interface::CoSimulation)?;
        if !(fmi2DoStepStatus..=fmi2Terminated).contains(&kind) {
            return Err(Failure::error(format!("invalid fmi2StatusKind {kind}")));
        }
        let value = out(value, "value")?;
        match read(inst, kind) {
            Some(v) => {
                *value = v;
                Ok(Status::Ok)
            }
            None => Err(Failure::discard(format!(
                "status kind {kind} is not available from {function} (no asynchronous steps)"
            ))),
        }
    })
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
pub fn real_status<M: FmuModel>(inst: &Instance<M>, kind: fmi2StatusKind) -> Option<fmi2Real> {
    (kind == fmi2LastSuccessfulTime).then(|| inst.last_successful_time())
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated`.
pub fn boolean_status<M: FmuModel>(
    inst: &Instance<M>,
    kind: fmi2StatusKind,
) -> Option<fmi2Boolean> {
    (kind == fmi2Terminated).then(|| inst.wants_termination() as fmi2Boolean)
}

/// `fmi2GetStatus`, `fmi2GetIntegerStatus`, `fmi2GetStringStatus`: no value for any kind.
pub fn no_status<M: FmuModel, T>(_: &Instance<M>, _: fmi2StatusKind) -> Option<T> {
    None
}
