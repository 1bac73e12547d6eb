// The FMI 2.0 functions this FMU exports (common, Co-Simulation and Model Exchange: one library
// serves both interfaces), one entry each: `name: TYPE(parameter: type, ...) -> return type =
// body;` with the types of `types.rs`, where the body is the Rust block the export runs, or
// `refuse(REASON)`: the call fails with fmi2Error and logs `abi::reasons::REASON`.
//
// The table is the one source of the exports and their types: `fmi2_table!(callback)` hands
// every entry to `callback!`, which is `fmi_export!` in `export_fmi2!` (the `#[no_mangle]`
// functions, each coerced to its type), `fmi_types!` in `signatures.rs` (the Rust function
// pointer types `fmi2XxxTYPE`), a C declaration writer in `build.rs` (compiled against
// `fmi_headers/fmi2Functions.h`) and the symbol loader of the tests' harness.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi2_table {
    ($callback:ident) => { $callback! {
    fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE() -> *const c_char = { abi2::get_types_platform() };
    fmi2GetVersion: fmi2GetVersionTYPE() -> *const c_char = { abi2::get_version() };
    fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE(c: fmi2Component, loggingOn: fmi2Boolean, nCategories: size_t, categories: *const fmi2String) -> fmi2Status = { abi::set_debug_logging::<M>(STANDARD, c, FUNCTION, loggingOn != 0, nCategories, categories) };
    fmi2Instantiate: fmi2InstantiateTYPE(instanceName: fmi2String, fmuType: fmi2Type, fmuGUID: fmi2String, fmuResourceLocation: fmi2String, functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, loggingOn: fmi2Boolean) -> fmi2Component = { abi2::instantiate::<M>(instanceName, fmuType, fmuGUID, functions, loggingOn) };
    fmi2FreeInstance: fmi2FreeInstanceTYPE(c: fmi2Component) -> () = { abi::free_instance::<M>(STANDARD, c, FUNCTION) };
    fmi2SetupExperiment: fmi2SetupExperimentTYPE(c: fmi2Component, toleranceDefined: fmi2Boolean, tolerance: fmi2Real, startTime: fmi2Real, stopTimeDefined: fmi2Boolean, stopTime: fmi2Real) -> fmi2Status = { abi::setup_experiment::<M>(STANDARD, c, FUNCTION, false, (toleranceDefined != 0).then_some(tolerance), startTime, (stopTimeDefined != 0).then_some(stopTime)) };
    fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE(c: fmi2Component) -> fmi2Status = { abi::transition::<M>(STANDARD, c, FUNCTION, abi::Transition::EnterInitialization) };
    fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE(c: fmi2Component) -> fmi2Status = { abi::transition::<M>(STANDARD, c, FUNCTION, abi::Transition::ExitInitialization) };
    fmi2Terminate: fmi2TerminateTYPE(c: fmi2Component) -> fmi2Status = { abi::transition::<M>(STANDARD, c, FUNCTION, abi::Transition::Terminate) };
    fmi2Reset: fmi2ResetTYPE(c: fmi2Component) -> fmi2Status = { abi::transition::<M>(STANDARD, c, FUNCTION, abi::Transition::Reset) };
    fmi2GetReal: fmi2GetRealTYPE(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *mut fmi2Real) -> fmi2Status = { abi::get::<M, fmi2Real>(STANDARD, c, FUNCTION, VarType::Real, vr, nvr, value, nvr, |v| v) };
    fmi2GetInteger: fmi2GetIntegerTYPE(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *mut fmi2Integer) -> fmi2Status = { abi::get::<M, fmi2Integer>(STANDARD, c, FUNCTION, VarType::Integer, vr, nvr, value, nvr, |v| v as fmi2Integer) };
    fmi2GetBoolean: fmi2GetBooleanTYPE(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *mut fmi2Boolean) -> fmi2Status = { abi::get::<M, fmi2Boolean>(STANDARD, c, FUNCTION, VarType::Boolean, vr, nvr, value, nvr, |v| (v != 0.0) as fmi2Boolean) };
    fmi2GetString: fmi2GetStringTYPE(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *mut fmi2String) -> fmi2Status = { abi::other_type::<M>(STANDARD, c, FUNCTION, false, "String", vr, nvr, value.is_null()) };
    fmi2SetReal: fmi2SetRealTYPE(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2Real) -> fmi2Status = { abi::set::<M, fmi2Real>(STANDARD, c, FUNCTION, VarType::Real, vr, nvr, value, nvr, |v| v) };
    fmi2SetInteger: fmi2SetIntegerTYPE(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2Integer) -> fmi2Status = { abi::set::<M, fmi2Integer>(STANDARD, c, FUNCTION, VarType::Integer, vr, nvr, value, nvr, |v| v as f64) };
    fmi2SetBoolean: fmi2SetBooleanTYPE(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2Boolean) -> fmi2Status = { abi::set::<M, fmi2Boolean>(STANDARD, c, FUNCTION, VarType::Boolean, vr, nvr, value, nvr, |v| (v != 0) as u8 as f64) };
    fmi2SetString: fmi2SetStringTYPE(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, value: *const fmi2String) -> fmi2Status = { abi::other_type::<M>(STANDARD, c, FUNCTION, true, "String", vr, nvr, value.is_null()) };
    fmi2GetFMUstate: fmi2GetFMUstateTYPE(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status = { abi::fmu_state::<M>(STANDARD, c, FUNCTION, abi::StateCall::Get, FMUstate) };
    fmi2SetFMUstate: fmi2SetFMUstateTYPE(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status = { abi::set_fmu_state::<M>(STANDARD, c, FUNCTION, FMUstate) };
    fmi2FreeFMUstate: fmi2FreeFMUstateTYPE(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status = { abi::fmu_state::<M>(STANDARD, c, FUNCTION, abi::StateCall::Free, FMUstate) };
    fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut size_t) -> fmi2Status = { abi::serialized_size::<M>(STANDARD, c, FUNCTION, FMUstate, size) };
    fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE(c: fmi2Component, FMUstate: fmi2FMUstate, serializedState: *mut fmi2Byte, size: size_t) -> fmi2Status = { abi::serialize::<M>(STANDARD, c, FUNCTION, FMUstate, serializedState.cast(), size) };
    fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE(c: fmi2Component, serializedState: *const fmi2Byte, size: size_t, FMUstate: *mut fmi2FMUstate) -> fmi2Status = { abi::deserialize::<M>(STANDARD, c, FUNCTION, serializedState.cast(), size, FMUstate) };
    fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE(c: fmi2Component, vUnknown_ref: *const fmi2ValueReference, nUnknown: size_t, vKnown_ref: *const fmi2ValueReference, nKnown: size_t, dvKnown: *const fmi2Real, dvUnknown: *mut fmi2Real) -> fmi2Status = { abi::partial_derivatives::<M>(STANDARD, c, FUNCTION, Derivative::Directional, abi::DerivativeArrays { unknowns: (vUnknown_ref, nUnknown), knowns: (vKnown_ref, nKnown), seed: (dvKnown, None), sensitivity: (dvUnknown, None) }) };
    fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, order: *const fmi2Integer, value: *const fmi2Real) -> fmi2Status = { abi::derivatives::<M>(STANDARD, c, FUNCTION, false, vr, nvr, order, value.is_null(), nvr) };
    fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE(c: fmi2Component, vr: *const fmi2ValueReference, nvr: size_t, order: *const fmi2Integer, value: *mut fmi2Real) -> fmi2Status = { abi::derivatives::<M>(STANDARD, c, FUNCTION, true, vr, nvr, order, value.is_null(), nvr) };
    fmi2DoStep: fmi2DoStepTYPE(c: fmi2Component, currentCommunicationPoint: fmi2Real, communicationStepSize: fmi2Real, noSetFMUStatePriorToCurrentPoint: fmi2Boolean) -> fmi2Status = { abi2::do_step::<M>(c, currentCommunicationPoint, communicationStepSize) };
    fmi2CancelStep: fmi2CancelStepTYPE(c: fmi2Component) -> fmi2Status = { abi2::cancel_step::<M>(c) };
    fmi2GetStatus: fmi2GetStatusTYPE(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status = { abi2::get_status::<M, fmi2Status>(c, FUNCTION, s, value, abi2::no_status) };
    fmi2GetRealStatus: fmi2GetRealStatusTYPE(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status = { abi2::get_status::<M, fmi2Real>(c, FUNCTION, s, value, abi2::real_status) };
    fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer) -> fmi2Status = { abi2::get_status::<M, fmi2Integer>(c, FUNCTION, s, value, abi2::no_status) };
    fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status = { abi2::get_status::<M, fmi2Boolean>(c, FUNCTION, s, value, abi2::boolean_status) };
    fmi2GetStringStatus: fmi2GetStringStatusTYPE(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status = { abi2::get_status::<M, fmi2String>(c, FUNCTION, s, value, abi2::no_status) };
    fmi2EnterEventMode: fmi2EnterEventModeTYPE(c: fmi2Component) -> fmi2Status = { abi2::enter_event_mode::<M>(c) };
    fmi2NewDiscreteStates: fmi2NewDiscreteStatesTYPE(c: fmi2Component, fmi2eventInfo: *mut fmi2EventInfo) -> fmi2Status = { abi2::new_discrete_states::<M>(c, fmi2eventInfo) };
    fmi2EnterContinuousTimeMode: fmi2EnterContinuousTimeModeTYPE(c: fmi2Component) -> fmi2Status = { abi::transition::<M>(STANDARD, c, FUNCTION, abi::Transition::EnterContinuousTime) };
    fmi2CompletedIntegratorStep: fmi2CompletedIntegratorStepTYPE(c: fmi2Component, noSetFMUStatePriorToCurrentPoint: fmi2Boolean, enterEventMode: *mut fmi2Boolean, terminateSimulation: *mut fmi2Boolean) -> fmi2Status = { abi::completed_integrator_step::<M, fmi2Boolean>(STANDARD, c, FUNCTION, enterEventMode, terminateSimulation) };
    fmi2SetTime: fmi2SetTimeTYPE(c: fmi2Component, time: fmi2Real) -> fmi2Status = { abi::set_time::<M>(STANDARD, c, FUNCTION, time) };
    fmi2SetContinuousStates: fmi2SetContinuousStatesTYPE(c: fmi2Component, x: *const fmi2Real, nx: size_t) -> fmi2Status = { abi::vector::<M>(STANDARD, c, FUNCTION, abi::Vector::SetStates, x.cast_mut(), nx) };
    fmi2GetDerivatives: fmi2GetDerivativesTYPE(c: fmi2Component, derivatives: *mut fmi2Real, nx: size_t) -> fmi2Status = { abi::vector::<M>(STANDARD, c, FUNCTION, abi::Vector::Derivatives, derivatives, nx) };
    fmi2GetEventIndicators: fmi2GetEventIndicatorsTYPE(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: size_t) -> fmi2Status = { abi::vector::<M>(STANDARD, c, FUNCTION, abi::Vector::EventIndicators, eventIndicators, ni) };
    fmi2GetContinuousStates: fmi2GetContinuousStatesTYPE(c: fmi2Component, x: *mut fmi2Real, nx: size_t) -> fmi2Status = { abi::vector::<M>(STANDARD, c, FUNCTION, abi::Vector::States, x, nx) };
    fmi2GetNominalsOfContinuousStates: fmi2GetNominalsOfContinuousStatesTYPE(c: fmi2Component, x_nominal: *mut fmi2Real, nx: size_t) -> fmi2Status = { abi::vector::<M>(STANDARD, c, FUNCTION, abi::Vector::Nominals, x_nominal, nx) };
    } };
}
