//! The bodies of the FMI 3.0 C functions, generic over the model; [`export_fmi3!`](crate::export_fmi3)
//! exports them under the standard's names for one model.
//!
//! The layer is thin: every function looks the instance handle up in the registry of live
//! instances (NULL, freed, forged, wild, an FMI 2.0 instance, a sibling FMU's: `fmi3Error`,
//! nothing read through the handle), the state
//! against the FMI 3.0 table ([`super::mode`]), NULL arrays with a non-zero length and the
//! lengths (`nValues` must equal `nValueReferences`: every variable is a scalar), then maps the
//! FMI 3.0 types (Float64, Int32, Boolean) onto the shared [`Instance`], which does the state
//! machine, get/set, validation and FMU states exactly as for FMI 2.0. Refusals are logged as
//! "fmi3Xxx: reason". The body runs inside `catch_unwind`: a panic never crosses the C
//! boundary, it puts the instance in state `error` and returns `fmi3Error`. Every call runs
//! under the model's floating-point environment and gives the caller's back
//! ([`FpGuard`](crate::fmi::fpenv::FpGuard)). Model Exchange
//! functions act on the shared instance's Model Exchange methods (as `fmi2` Model Exchange does)
//! and are refused on a Co-Simulation instance, and the Co-Simulation ones on a Model Exchange
//! instance. Functions of features this FMU does not have (other variable types, Clocks, Event
//! Mode in Co-Simulation, Configuration Mode, intermediate update, Scheduled Execution, partial
//! and output derivatives) exist, log why, and return `fmi3Error`.
//!
//! # Safety
//! These functions are meant to be called from C through [`export_fmi3!`](crate::export_fmi3):
//! pointers must be NULL or valid for the lengths given, as the FMI standard requires of the
//! importer; the instance and FMU-state pointers themselves are checked, never trusted.

#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::instance::{kind, time_vr, Instance3};
use super::mode;
use super::types::*;
use crate::fmi::abi as abi2;
use crate::fmi::args::{guarded, out, slice, slice_mut, string};
use crate::fmi::fpenv::FpGuard;
use crate::fmi::instance::{report_other_standard, Instance, Words};
use crate::fmi::logger::{Category, Logger};
use crate::fmi::mode::Interface as Kind;
use crate::fmi::registry;
use crate::fmi::status::{Failure, FmiResult, Status};
use crate::fmi::variables::{self, Causality, VarType};
use crate::fmi::FmuModel;
use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

const ERROR: fmi3Status = fmi3Error;

/// Runs `body` on the instance behind `c` if it is a live FMI 3.0 instance of `M` in a state
/// of `allowed` (a mask of [`super::mode`]).
pub unsafe fn call<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
    allowed: u16,
    body: impl FnOnce(&mut Instance<M>) -> FmiResult,
) -> fmi3Status {
    let _fp = FpGuard::enter();
    let Some(address) = registry::lookup(c, kind::<M>()) else {
        report_other_standard::<M>(c, 3, function);
        return ERROR;
    };
    let inst = &mut (*(address as *mut Instance3<M>)).inner as *mut Instance<M>;
    let check = |inst: &Instance<M>| check_mode(inst, allowed);
    guarded(inst, function, mode::name, check, body)
}

/// Refuses the call unless the instance's state is in `allowed`, with the FMI 3.0 names.
pub fn check_mode<M: FmuModel>(inst: &Instance<M>, allowed: u16) -> FmiResult<()> {
    if allowed & inst.mode().bit() != 0 {
        return Ok(());
    }
    Err(Failure::error(format!(
        "illegal call sequence: not allowed in state {} (allowed in: {})",
        mode::name(inst.mode()),
        mode::describe(allowed)
    )))
}

/// A function this FMU does not provide: refused in every state with `reason` logged.
pub unsafe fn refuse<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
    reason: &'static str,
) -> fmi3Status {
    call::<M>(c, function, mode::SET_DEBUG_LOGGING, |_| {
        Err(Failure::error(reason))
    })
}

/// `nValues` must equal `nValueReferences`: every variable of this FMU is a scalar.
fn same_length(nvr: usize, n_values: usize) -> FmiResult<()> {
    match nvr == n_values {
        true => Ok(()),
        false => Err(Failure::error(format!(
            "nValues = {n_values} differs from nValueReferences = {nvr} (every variable of \
             this FMU is a scalar)"
        ))),
    }
}

/// The FMI 3.0 type name of a variable type.
pub fn type_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
    }
}

/// FMI 3.0's words in the shared instance's messages.
pub const FMI3_WORDS: Words = Words {
    type_name,
    mode_name: mode::name,
    setup_experiment: "fmi3EnterInitializationMode",
    exit_initialization: "fmi3ExitInitializationMode",
    do_step: "fmi3DoStep",
    set_state: "fmi3SetFMUState",
    terminated: "terminateSimulation",
};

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
    let _fp = FpGuard::enter();
    let result = catch_unwind(AssertUnwindSafe(|| {
        let name = string(instance_name, "instanceName").unwrap_or("");
        let logger = Logger::new_fmi3(log, env, name, logging_on != 0);
        let function = match interface {
            Interface::ModelExchange => "fmi3InstantiateModelExchange",
            Interface::CoSimulation => "fmi3InstantiateCoSimulation",
            Interface::ScheduledExecution => "fmi3InstantiateScheduledExecution",
        };
        let checked = (|| {
            if name.trim().is_empty() {
                return Err("instanceName is NULL, blank or not UTF-8".to_string());
            }
            match interface {
                Interface::CoSimulation | Interface::ModelExchange => {}
                Interface::ScheduledExecution => {
                    return Err("this FMU has no Scheduled Execution interface: use \
                                fmi3InstantiateCoSimulation"
                        .into())
                }
            }
            let token = string(token, "instantiationToken").map_err(|f| f.message)?;
            if token != M::guid() {
                return Err(format!(
                    "instantiationToken {token} does not match this FMU's {}",
                    M::guid()
                ));
            }
            if let Some(cs) = cs {
                if cs.event_mode_used {
                    return Err("eventModeUsed = true: this FMU has no Event Mode in \
                                Co-Simulation (hasEventMode=\"false\")"
                        .into());
                }
                if cs.n_required_intermediate > 0 {
                    return Err(format!(
                        "nRequiredIntermediateVariables = {}{}: this FMU provides no \
                         intermediate update (providesIntermediateUpdate=\"false\")",
                        cs.n_required_intermediate,
                        match cs.required_intermediate_is_null {
                            true => " with requiredIntermediateVariables NULL",
                            false => "",
                        }
                    ));
                }
            }
            Ok(())
        })();
        if let Err(e) = checked {
            logger.log(
                Status::Error,
                Category::StatusError,
                &format!("{function}: {e}"),
            );
            return None;
        }
        let kind = match interface {
            Interface::ModelExchange => Kind::ModelExchange,
            _ => Kind::CoSimulation,
        };
        logger.event(|| {
            format!(
                "instantiated {} as \"{name}\" for FMI 3.0 {}",
                M::info().model_identifier,
                kind.name()
            )
        });
        let mut inner = Instance::<M>::new(name, logger, kind);
        inner.set_words(&FMI3_WORDS);
        let inst = Instance3::new(inner);
        let address = Box::into_raw(Box::new(inst)) as *mut std::ffi::c_void;
        Some(registry::register(self::kind::<M>(), address))
    }));
    result.ok().flatten().unwrap_or(std::ptr::null_mut())
}

/// `fmi3FreeInstance`: frees the instance and every FMU state it handed out.
pub unsafe fn free_instance<M: FmuModel>(c: fmi3Instance) {
    let _fp = FpGuard::enter();
    let Some(address) = registry::remove(c, kind::<M>()) else {
        report_other_standard::<M>(c, 3, "fmi3FreeInstance");
        return;
    };
    let ptr = address as *mut Instance3<M>;
    let _ = catch_unwind(AssertUnwindSafe(|| {
        (*ptr).inner.logger.trace(|| "fmi3FreeInstance".into());
        drop(Box::from_raw(ptr));
    }));
}

/// `fmi3SetDebugLogging`.
pub unsafe fn set_debug_logging<M: FmuModel>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n: size_t,
    categories: *const fmi3String,
) -> fmi3Status {
    call::<M>(c, "fmi3SetDebugLogging", mode::SET_DEBUG_LOGGING, |inst| {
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

/// `fmi3EnterInitializationMode`: the experiment (FMI 2.0's `fmi2SetupExperiment`) and the
/// change to Initialization Mode in one call; a refused experiment changes nothing.
pub unsafe fn enter_initialization_mode<M: FmuModel>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start: fmi3Float64,
    stop_defined: fmi3Boolean,
    stop: fmi3Float64,
) -> fmi3Status {
    call::<M>(
        c,
        "fmi3EnterInitializationMode",
        mode::INSTANTIATED,
        |inst| {
            let tol = (tolerance_defined != 0).then_some(tolerance);
            inst.setup_experiment(tol, start, (stop_defined != 0).then_some(stop))?;
            inst.enter_initialization_mode()
        },
    )
}

/// `fmi3ExitInitializationMode`: builds the model and enters Step Mode.
pub unsafe fn exit_initialization_mode<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    call::<M>(c, "fmi3ExitInitializationMode", mode::INITIALIZATION, |i| {
        i.exit_initialization_mode()
    })
}

/// `fmi3Terminate`.
pub unsafe fn terminate<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    call::<M>(c, "fmi3Terminate", mode::TERMINATE, |i| i.terminate())
}

/// `fmi3Reset`.
pub unsafe fn reset<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    call::<M>(c, "fmi3Reset", mode::FREE_INSTANCE, |i| i.reset())
}

/// `fmi3GetFloat64`, `fmi3GetInt32`, `fmi3GetBoolean`: `conv` turns the f64 into the C value.
/// `fmi3GetFloat64` also reads the independent variable `time` ([`time_vr`]).
pub unsafe fn get<M: FmuModel, T>(
    c: fmi3Instance,
    function: &'static str,
    ty: VarType,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    value: *mut T,
    n_values: size_t,
    conv: fn(f64) -> T,
) -> fmi3Status {
    call::<M>(c, function, mode::GET, |inst| {
        same_length(nvr, n_values)?;
        let vrs = slice(vr, nvr, "valueReferences[]")?;
        let values = slice_mut(value, nvr, "values[]")?;
        let time = time_vr::<M>();
        if ty != VarType::Real || !vrs.contains(&time) {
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

/// `fmi3SetFloat64`, `fmi3SetInt32`, `fmi3SetBoolean`: `conv` turns the C value into an f64.
pub unsafe fn set<M: FmuModel, T: Copy>(
    c: fmi3Instance,
    function: &'static str,
    ty: VarType,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    value: *const T,
    n_values: size_t,
    conv: fn(T) -> f64,
) -> fmi3Status {
    call::<M>(c, function, mode::SET, |inst| {
        same_length(nvr, n_values)?;
        let vrs = slice(vr, nvr, "valueReferences[]")?;
        if ty == VarType::Real && vrs.contains(&time_vr::<M>()) {
            return Err(Failure::error(format!(
                "value reference {} is time, the independent variable: it cannot be set (the \
                 time is startTime of fmi3EnterInitializationMode, then advanced by fmi3DoStep)",
                time_vr::<M>()
            )));
        }
        let values: Vec<f64> = slice(value, nvr, "values[]")?
            .iter()
            .map(|&v| conv(v))
            .collect();
        inst.set(ty, vrs, &values)?;
        Ok(Status::Ok)
    })
}

/// The getters and setters of the types this FMU has no variables of (Float32, the 8-, 16- and
/// 64-bit and unsigned integers, String, Binary): arguments checked, then any value reference
/// is refused naming the variable's real type; an empty request is `fmi3OK`.
pub unsafe fn other_type<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
    set: bool,
    type_name_3: &'static str,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    value_is_null: bool,
) -> fmi3Status {
    let allowed = if set { mode::SET } else { mode::GET };
    call::<M>(c, function, allowed, |_| {
        let vrs = slice(vr, nvr, "valueReferences[]")?;
        if nvr > 0 && value_is_null {
            return Err(Failure::error(format!(
                "values[] is NULL although nValueReferences is {nvr}"
            )));
        }
        let Some(&vr) = vrs.first() else {
            return Ok(Status::Ok);
        };
        let vars = M::variables();
        Err(Failure::error(match vars.get(vr as usize) {
            Some(var) => format!(
                "value reference {vr} is {} of type {}, not {type_name_3} (this FMU has no \
                 {type_name_3} variables)",
                var.name,
                type_name(var.ty)
            ),
            None if vr == time_vr::<M>() => format!(
                "value reference {vr} is time of type Float64, not {type_name_3} (this FMU has \
                 no {type_name_3} variables)"
            ),
            None => {
                format!("unknown value reference {vr} (this FMU has no {type_name_3} variables)")
            }
        }))
    })
}

/// `fmi3GetDirectionalDerivative`, `fmi3GetAdjointDerivative`: not provided.
pub unsafe fn partial_derivative<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
) -> fmi3Status {
    call::<M>(c, function, mode::GET, |_| {
        Err(Failure::error(
            "partial derivatives are not provided (providesDirectionalDerivatives=\"false\", \
             providesAdjointDerivatives=\"false\")",
        ))
    })
}

/// `fmi3GetOutputDerivatives`: arguments checked (Float64 outputs, order ≥ 1, lengths); with
/// `maxOutputDerivativeOrder="0"` any non-empty request is then `fmi3Error`.
pub unsafe fn get_output_derivatives<M: FmuModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    order: *const fmi3Int32,
    value_is_null: bool,
    n_values: size_t,
) -> fmi3Status {
    call::<M>(
        c,
        "fmi3GetOutputDerivatives",
        mode::GET_OUTPUT_DERIVATIVES,
        |inst| {
            inst.require(Kind::CoSimulation)?;
            same_length(nvr, n_values)?;
            let vrs = slice(vr, nvr, "valueReferences[]")?;
            let orders = slice(order, nvr, "orders[]")?;
            if nvr > 0 && value_is_null {
                return Err(Failure::error(format!(
                    "values[] is NULL although its length is {nvr}"
                )));
            }
            for (&vr, &k) in vrs.iter().zip(orders) {
                let var = M::variables()
                    .get(vr as usize)
                    .ok_or_else(|| Failure::error(format!("unknown value reference {vr}")))?;
                if var.ty != VarType::Real || var.causality != Causality::Output {
                    return Err(Failure::error(format!(
                        "{} (vr {vr}) is not a Float64 output",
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
            match nvr {
                0 => Ok(Status::Ok),
                _ => Err(Failure::error(
                    "output derivatives are not provided (maxOutputDerivativeOrder=\"0\")",
                )),
            }
        },
    )
}

/// `fmi3DoStep`: as `fmi2DoStep` (the same [`Instance::do_step`]); `eventHandlingNeeded` and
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
    call::<M>(c, "fmi3DoStep", mode::DO_STEP, |inst| {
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

/// `fmi3GetFMUState`.
pub unsafe fn get_fmu_state<M: FmuModel>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    call::<M>(c, "fmi3GetFMUState", mode::FREE_INSTANCE, |inst| {
        abi2::get_state_into(inst, state)
    })
}

/// `fmi3SetFMUState`.
pub unsafe fn set_fmu_state<M: FmuModel>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    call::<M>(c, "fmi3SetFMUState", mode::FREE_INSTANCE, |inst| {
        inst.restore_handle(state)?;
        Ok(Status::Ok)
    })
}

/// `fmi3FreeFMUState` (`*FMUState == NULL` is a no-op).
pub unsafe fn free_fmu_state<M: FmuModel>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    call::<M>(c, "fmi3FreeFMUState", mode::FREE_INSTANCE, |inst| {
        abi2::free_state_at(inst, state)
    })
}

/// `fmi3SerializedFMUStateSize`.
pub unsafe fn serialized_size<M: FmuModel>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut size_t,
) -> fmi3Status {
    call::<M>(
        c,
        "fmi3SerializedFMUStateSize",
        mode::FREE_INSTANCE,
        |inst| abi2::serialized_size_of(inst, state, size),
    )
}

/// `fmi3SerializeFMUState`: `size` must be at least `fmi3SerializedFMUStateSize`.
pub unsafe fn serialize<M: FmuModel>(
    c: fmi3Instance,
    state: fmi3FMUState,
    buf: *mut fmi3Byte,
    size: size_t,
) -> fmi3Status {
    call::<M>(c, "fmi3SerializeFMUState", mode::FREE_INSTANCE, |inst| {
        abi2::serialize_into(inst, state, buf, size)
    })
}

/// `fmi3DeserializeFMUState`.
pub unsafe fn deserialize<M: FmuModel>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: size_t,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    call::<M>(c, "fmi3DeserializeFMUState", mode::FREE_INSTANCE, |inst| {
        abi2::deserialize_into(inst, bytes, size, state)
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

/// `fmi3EnterEventMode`: Model Exchange (from Event or Continuous-Time Mode); a
/// Co-Simulation instance has no Event Mode (`hasEventMode="false"`).
pub unsafe fn enter_event_mode<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    call::<M>(c, "fmi3EnterEventMode", mode::SET_DEBUG_LOGGING, |inst| {
        if inst.interface() == Kind::CoSimulation {
            return Err(Failure::error(reasons::EVENT_MODE));
        }
        check_mode(inst, mode::EVENT_OR_CONTINUOUS)?;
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
    call::<M>(
        c,
        "fmi3UpdateDiscreteStates",
        mode::SET_DEBUG_LOGGING,
        |inst| {
            if inst.interface() == Kind::CoSimulation {
                return Err(Failure::error(reasons::EVENT_MODE));
            }
            check_mode(inst, mode::EVENT)?;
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
        },
    )
}

/// `fmi3EnterContinuousTimeMode`.
pub unsafe fn enter_continuous_time_mode<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    call::<M>(c, "fmi3EnterContinuousTimeMode", mode::EVENT, |inst| {
        inst.enter_continuous_time_mode()
    })
}

/// `fmi3CompletedIntegratorStep`: no step events, never asks to terminate.
pub unsafe fn completed_integrator_step<M: FmuModel>(
    c: fmi3Instance,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    call::<M>(c, "fmi3CompletedIntegratorStep", mode::CONTINUOUS, |inst| {
        let enter = out(enter_event_mode, "enterEventMode")?;
        let terminate = out(terminate_simulation, "terminateSimulation")?;
        let e = inst.completed_integrator_step()?;
        *enter = e.new_discrete_states_needed as fmi3Boolean;
        *terminate = e.terminate_simulation as fmi3Boolean;
        Ok(Status::Ok)
    })
}

/// `fmi3SetTime`.
pub unsafe fn set_time<M: FmuModel>(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    call::<M>(c, "fmi3SetTime", mode::EVENT_OR_CONTINUOUS, |inst| {
        inst.set_time(time)
    })
}

/// `fmi3SetContinuousStates`.
pub unsafe fn set_continuous_states<M: FmuModel>(
    c: fmi3Instance,
    x: *const fmi3Float64,
    nx: size_t,
) -> fmi3Status {
    call::<M>(c, "fmi3SetContinuousStates", mode::CONTINUOUS, |inst| {
        inst.set_continuous_states(slice(x, nx, "continuousStates[]")?)
    })
}

/// Which array getter of Model Exchange.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Vector {
    /// `fmi3GetContinuousStateDerivatives`.
    Derivatives,
    /// `fmi3GetEventIndicators`.
    EventIndicators,
    /// `fmi3GetContinuousStates`.
    States,
    /// `fmi3GetNominalsOfContinuousStates`.
    Nominals,
}

/// The Model Exchange array getters (lengths must be the model's).
pub unsafe fn get_vector<M: FmuModel>(
    c: fmi3Instance,
    which: Vector,
    values: *mut fmi3Float64,
    n: size_t,
) -> fmi3Status {
    let (function, allowed, what) = match which {
        Vector::Derivatives => (
            "fmi3GetContinuousStateDerivatives",
            mode::GET_DERIVATIVES,
            "derivatives[]",
        ),
        Vector::EventIndicators => (
            "fmi3GetEventIndicators",
            mode::GET_STATES,
            "eventIndicators[]",
        ),
        Vector::States => (
            "fmi3GetContinuousStates",
            mode::GET_STATES,
            "continuousStates[]",
        ),
        Vector::Nominals => (
            "fmi3GetNominalsOfContinuousStates",
            mode::GET_NOMINALS,
            "nominals[]",
        ),
    };
    call::<M>(c, function, allowed, |inst| {
        let values = slice_mut(values, n, what)?;
        match which {
            Vector::Derivatives => inst.derivatives(values),
            Vector::EventIndicators => inst.event_indicators(values),
            Vector::States => inst.continuous_states(values),
            Vector::Nominals => inst.nominals(values),
        }
    })
}

/// `fmi3GetNumberOfContinuousStates` (`states`) and `fmi3GetNumberOfEventIndicators`: the
/// numbers of the variable table (and of the model description), for Model Exchange instances.
pub unsafe fn get_number<M: FmuModel>(c: fmi3Instance, states: bool, n: *mut size_t) -> fmi3Status {
    let function = match states {
        true => "fmi3GetNumberOfContinuousStates",
        false => "fmi3GetNumberOfEventIndicators",
    };
    call::<M>(c, function, mode::SET_DEBUG_LOGGING, |inst| {
        inst.require(Kind::ModelExchange)?;
        let n = out(n, "the count")?;
        *n = match states {
            true => variables::state_count(M::variables()),
            false => variables::event_indicator_count(M::variables()),
        };
        Ok(Status::Ok)
    })
}
