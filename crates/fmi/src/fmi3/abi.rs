//! The bodies of the C functions only FMI 3.0 has, generic over the model; those both
//! standards share are [`crate::fmi::abi`]'s (with the checks described there: live instance,
//! state table of [`crate::fmi::mode`] with FMI 3.0's state names, NULL arrays, `nValues` equal
//! to `nValueReferences`, values). [`export_fmi3!`](crate::export_fmi3) exports both under the
//! standard's names for one model, from `signatures_table.rs`. Refusals are logged as
//! "fmi3Xxx: reason". Functions of features this FMU does not have (Clocks, Event Mode in
//! Co-Simulation, Configuration Mode, intermediate update, Scheduled Execution, per-element
//! dependencies) exist, log why ([`reasons`]), and return `fmi3Error`; those of the variable
//! types it has none of are [`crate::fmi::abi::other_type`].
//!
//! # Safety
//! These functions are meant to be called from C through [`export_fmi3!`](crate::export_fmi3):
//! pointers must be NULL or valid for the lengths given, as the FMI standard requires of the
//! importer; the instance and FMU-state pointers themselves are checked, never trusted.

#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::types::*;
pub use crate::fmi::abi::time_vr;
use crate::fmi::abi::{self, check_token, InstantiateError};
use crate::fmi::args::{out, string};
use crate::fmi::instance::{Array, Instance};
use crate::fmi::logger::Logger;
use crate::fmi::mode::{self, Interface as Kind};
use crate::fmi::status::{Failure, FmiResult, Status};
use crate::fmi::{FmuModel, Standard};
use std::ffi::c_char;

/// The standard of these functions.
const STANDARD: Standard = Standard::Fmi3;

/// `fmi3GetVersion`.
pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// Which interface an `fmi3Instantiate...` asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    /// `fmi3InstantiateModelExchange`.
    ModelExchange,
    /// `fmi3InstantiateCoSimulation`.
    CoSimulation,
    /// `fmi3InstantiateScheduledExecution`.
    ScheduledExecution,
}

/// The arguments of `fmi3InstantiateCoSimulation` beyond the common ones.
#[derive(Debug, Clone, Copy)]
pub struct CoSimulationOptions {
    /// `eventModeUsed` (must be false: `hasEventMode="false"`).
    pub event_mode_used: bool,
    /// `earlyReturnAllowed` (accepted; the FMU never returns early).
    pub early_return_allowed: bool,
    /// `nRequiredIntermediateVariables` (must be 0: `providesIntermediateUpdate="false"`).
    pub n_required_intermediate: usize,
    /// `requiredIntermediateVariables` is NULL.
    pub required_intermediate_is_null: bool,
}

/// `fmi3InstantiateModelExchange`, `fmi3InstantiateCoSimulation` and
/// `fmi3InstantiateScheduledExecution`: NULL on any error (logged when a logger was given).
pub unsafe fn instantiate<M: FmuModel>(
    interface: Interface,
    instance_name: fmi3String,
    token: fmi3String,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    cs: Option<CoSimulationOptions>,
) -> fmi3Instance {
    let name = string(instance_name, "instanceName").unwrap_or("");
    let logger = Logger::new_fmi3(log, env, name, logging_on != 0);
    let function = match interface {
        Interface::ModelExchange => "fmi3InstantiateModelExchange",
        Interface::CoSimulation => "fmi3InstantiateCoSimulation",
        Interface::ScheduledExecution => "fmi3InstantiateScheduledExecution",
    };
    abi::instantiate::<M>(Standard::Fmi3, function, name, logger, || {
        if name.trim().is_empty() {
            return Err(InstantiateError::InstanceName(STANDARD));
        }
        if interface == Interface::ScheduledExecution {
            return Err(InstantiateError::ScheduledExecution);
        }
        check_token::<M>(token, "instantiationToken")?;
        if let Some(cs) = cs {
            if cs.event_mode_used {
                return Err(InstantiateError::EventModeUsed);
            }
            if cs.n_required_intermediate > 0 {
                return Err(InstantiateError::IntermediateVariables {
                    n: cs.n_required_intermediate,
                    null: cs.required_intermediate_is_null,
                });
            }
        }
        Ok(match interface {
            Interface::ModelExchange => Kind::ModelExchange,
            _ => Kind::CoSimulation,
        })
    })
}

/// `fmi3DoStep`: as `fmi2DoStep` (the same [`Instance::do_step`](crate::fmi::instance::Instance::do_step)); `eventHandlingNeeded` and
/// `earlyReturn` are always false, `terminateSimulation` is FMI 2.0's `fmi2Terminated`, and
/// `lastSuccessfulTime` the time reached (also after `fmi3Discard`).
pub unsafe fn do_step<M: FmuModel>(
    c: fmi3Instance,
    t: fmi3Float64,
    h: fmi3Float64,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    abi::call::<M>(STANDARD, c, "fmi3DoStep", mode::DO_STEP, |inst| {
        inst.require(Kind::CoSimulation)?;
        let event = out(event_handling_needed, "eventHandlingNeeded")?;
        let terminate = out(terminate_simulation, "terminateSimulation")?;
        let early = out(early_return, "earlyReturn")?;
        let last = out(last_successful_time, "lastSuccessfulTime")?;
        let result = inst.do_step(t, h);
        *event = fmi3False;
        *early = fmi3False;
        *terminate = inst.wants_termination() as fmi3Boolean;
        *last = inst.last_successful_time();
        result
    })
}

/// Why each function of a feature this FMU does not have is refused.
pub mod reasons {
    /// Clocks and their intervals and shifts.
    pub const CLOCKS: &str = "this FMU has no Clocks";
    /// Event Mode in Co-Simulation.
    pub const EVENT_MODE: &str = "this FMU has no Event Mode in Co-Simulation \
        (hasEventMode=\"false\"; it is instantiated with eventModeUsed = false)";
    /// Step Mode is entered by fmi3ExitInitializationMode.
    pub const ENTER_STEP_MODE: &str = "fmi3EnterStepMode leaves Event Mode, which this FMU \
        does not have (hasEventMode=\"false\"): fmi3ExitInitializationMode enters Step Mode";
    /// Configuration Mode.
    pub const CONFIGURATION: &str = "this FMU has no structural parameters, so no \
        Configuration or Reconfiguration Mode";
    /// Per-element dependencies.
    pub const DEPENDENCIES: &str = "per-element dependencies are not provided \
        (providesPerElementDependencies=\"false\"; the dependencies are in <ModelStructure>)";
    /// fmi3EvaluateDiscreteStates.
    pub const EVALUATE_DISCRETE_STATES: &str = "this FMU has no discrete states to evaluate \
        (providesEvaluateDiscreteStates=\"false\")";
    /// Scheduled Execution.
    pub const SCHEDULED_EXECUTION: &str = "this FMU has no Scheduled Execution interface";
}

/// A function of Event Mode, which only a Model Exchange instance has (`hasEventMode="false"`
/// in Co-Simulation): refused for a Co-Simulation instance, then `body` in a state of
/// `allowed`.
unsafe fn event_mode<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
    allowed: u16,
    body: impl FnOnce(&mut Instance<M>) -> FmiResult,
) -> fmi3Status {
    abi::call::<M>(STANDARD, c, function, mode::SET_DEBUG_LOGGING, |inst| {
        if inst.interface() == Kind::CoSimulation {
            return Err(Failure::error(reasons::EVENT_MODE));
        }
        inst.check_mode(allowed)?;
        body(inst)
    })
}

/// `fmi3EnterEventMode`: Model Exchange, from Event or Continuous-Time Mode.
pub unsafe fn enter_event_mode<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    event_mode::<M>(c, "fmi3EnterEventMode", mode::EVENT_OR_CONTINUOUS, |inst| {
        inst.enter_event_mode()
    })
}

/// `fmi3UpdateDiscreteStates`: Model Exchange in Event Mode; the model has no discrete states
/// and no time events, so every flag is false.
pub unsafe fn update_discrete_states<M: FmuModel>(
    c: fmi3Instance,
    need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_time_defined: *mut fmi3Boolean,
    next_time: *mut fmi3Float64,
) -> fmi3Status {
    event_mode::<M>(c, "fmi3UpdateDiscreteStates", mode::EVENT, |inst| {
        let flags = [
            out(need_update, "discreteStatesNeedUpdate")?,
            out(terminate_simulation, "terminateSimulation")?,
            out(nominals_changed, "nominalsOfContinuousStatesChanged")?,
            out(values_changed, "valuesOfContinuousStatesChanged")?,
            out(next_time_defined, "nextEventTimeDefined")?,
        ];
        let next_time = out(next_time, "nextEventTime")?;
        let e = inst.new_discrete_states()?;
        let values = [
            e.new_discrete_states_needed,
            e.terminate_simulation,
            e.nominals_changed,
            e.values_changed,
            e.next_event_time.is_some(),
        ];
        for (flag, v) in flags.into_iter().zip(values) {
            *flag = v as fmi3Boolean;
        }
        *next_time = e.next_event_time.unwrap_or(0.0);
        Ok(Status::Ok)
    })
}

/// `fmi3GetNumberOfContinuousStates` (`states`) and `fmi3GetNumberOfEventIndicators`: the
/// numbers of the variable table (and of the model description), for Model Exchange instances.
pub unsafe fn get_number<M: FmuModel>(c: fmi3Instance, states: bool, n: *mut size_t) -> fmi3Status {
    let function = match states {
        true => "fmi3GetNumberOfContinuousStates",
        false => "fmi3GetNumberOfEventIndicators",
    };
    abi::call::<M>(STANDARD, c, function, mode::SET_DEBUG_LOGGING, |inst| {
        inst.require(Kind::ModelExchange)?;
        let n = out(n, "the count")?;
        *n = inst.length(match states {
            true => Array::States,
            false => Array::EventIndicators,
        });
        Ok(Status::Ok)
    })
}
