//! The bodies of the C functions only FMI 2.0 has, generic over the model, with the checks of
//! [`super::abi`] (the functions both standards share): `fmi2Instantiate`, the status,
//! input/output-derivative and Model Exchange event functions, `fmi2DoStep`, `fmi2CancelStep`.
//!
//! # Safety
//! As for [`super::abi`]: called from C through [`export_fmi2!`](crate::export_fmi2).

#![allow(clippy::missing_safety_doc)]

use super::abi::{self, check_token, out, string, InstantiateError};
use super::logger::Logger;
use super::mode::{self, Interface, Mode};
use super::status::{Failure, Status};
use super::types::*;

use super::{instance::Instance, FmuModel, Standard};

/// The standard of these functions.
const STANDARD: Standard = Standard::Fmi2;

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> *const std::ffi::c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version() -> *const std::ffi::c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: NULL on any error (logged when a logger was given).
pub unsafe fn instantiate<M: FmuModel>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let Some(functions) = functions.as_ref() else {
        return std::ptr::null_mut();
    };
    let name = string(instance_name, "instanceName").unwrap_or("");
    let env = functions.componentEnvironment;
    let logger = Logger::new(functions.logger, env, name, logging_on != 0);
    abi::instantiate::<M>(Standard::Fmi2, "fmi2Instantiate", name, logger, || {
        if name.is_empty() {
            return Err(InstantiateError::InstanceName(STANDARD));
        }
        let interface = match fmu_type {
            t if t == fmi2CoSimulation => Interface::CoSimulation,
            t if t == fmi2ModelExchange => Interface::ModelExchange,
            _ => return Err(InstantiateError::FmuType { value: fmu_type }),
        };
        check_token::<M>(guid, "fmuGUID")?;
        Ok(interface)
    })
}

/// `fmi2DoStep`.
pub unsafe fn do_step<M: FmuModel>(c: fmi2Component, t: fmi2Real, h: fmi2Real) -> fmi2Status {
    abi::call::<M>(STANDARD, c, "fmi2DoStep", mode::DO_STEP, |inst| {
        inst.do_step(t, h)
    })
}

/// `fmi2CancelStep`: always refused, steps are synchronous (the instance is never in
/// `stepInProgress`, the only state that allows the call), with a message saying so.
pub unsafe fn cancel_step<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    abi::call::<M>(
        STANDARD,
        c,
        "fmi2CancelStep",
        mode::SET_DEBUG_LOGGING,
        |inst| {
            Err(Failure::error(format!(
            "illegal call sequence in state {}: steps are synchronous (fmi2DoStep never returns \
             fmi2Pending), so there is no step to cancel (allowed in: {})",
            inst.mode().name(),
            Mode::describe_in(mode::CANCEL_STEP, STANDARD)
        )))
        },
    )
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
    abi::call::<M>(STANDARD, c, function, mode::GET_STATUS, |inst| {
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
/// `fmi2EnterEventMode`.
pub unsafe fn enter_event_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    abi::call::<M>(
        STANDARD,
        c,
        "fmi2EnterEventMode",
        mode::EVENT_OR_CONTINUOUS,
        |i| i.enter_event_mode(),
    )
}

/// `fmi2NewDiscreteStates`.
pub unsafe fn new_discrete_states<M: FmuModel>(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    abi::call::<M>(STANDARD, c, "fmi2NewDiscreteStates", mode::EVENT, |i| {
        let info = out(info, "fmi2eventInfo")?;
        let e = i.new_discrete_states()?;
        *info = fmi2EventInfo {
            newDiscreteStatesNeeded: e.new_discrete_states_needed as fmi2Boolean,
            terminateSimulation: e.terminate_simulation as fmi2Boolean,
            nominalsOfContinuousStatesChanged: e.nominals_changed as fmi2Boolean,
            valuesOfContinuousStatesChanged: e.values_changed as fmi2Boolean,
            nextEventTimeDefined: e.next_event_time.is_some() as fmi2Boolean,
            nextEventTime: e.next_event_time.unwrap_or(0.0),
        };
        Ok(Status::Ok)
    })
}
