//! [`export_fmi2!`]: the `#[no_mangle]` C functions of one model's FMU.

/// Exports the FMI 2.0 common, Co-Simulation and Model Exchange functions for the model type given (a path that
/// resolves at the invocation site), in a module `fmi2_exports`. Each export is coerced to its
/// type in [`crate::fmi::signatures`] (`const _: fmi2DoStepTYPE = fmi2DoStep;`), so a signature
/// that differs from the table (and so, by `build.rs`, from the standard's header) does not
/// compile. One library exports one model.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        /// The exported FMI 2.0 functions (see the FMI 2.0 standard for each).
        #[allow(
            non_snake_case,
            clippy::missing_safety_doc,
            unused_imports,
            unused_variables
        )]
        pub mod fmi2_exports {
            use super::*;
            use ::std::ffi::c_char;
            use $crate::fmi::abi;
            use $crate::fmi::abi_me;
            use $crate::fmi::signatures::*;
            use $crate::fmi::types::*;
            use $crate::fmi::variables::VarType;
            type M = $model;

            /// `fmi2GetTypesPlatform`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                abi::get_types_platform()
            }
            const _: fmi2GetTypesPlatformTYPE = fmi2GetTypesPlatform;

            /// `fmi2GetVersion`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
                abi::get_version()
            }
            const _: fmi2GetVersionTYPE = fmi2GetVersion;

            /// `fmi2SetDebugLogging`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                loggingOn: fmi2Boolean,
                nCategories: size_t,
                categories: *const fmi2String,
            ) -> fmi2Status {
                abi::set_debug_logging::<M>(c, loggingOn, nCategories, categories)
            }
            const _: fmi2SetDebugLoggingTYPE = fmi2SetDebugLogging;

            /// `fmi2Instantiate`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                instanceName: fmi2String,
                fmuType: fmi2Type,
                fmuGUID: fmi2String,
                fmuResourceLocation: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                loggingOn: fmi2Boolean,
            ) -> fmi2Component {
                abi::instantiate::<M>(
                    instanceName,
                    fmuType,
                    fmuGUID,
                    fmuResourceLocation,
                    functions,
                    visible,
                    loggingOn,
                )
            }
            const _: fmi2InstantiateTYPE = fmi2Instantiate;

            /// `fmi2FreeInstance`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                abi::free_instance::<M>(c)
            }
            const _: fmi2FreeInstanceTYPE = fmi2FreeInstance;

            /// `fmi2SetupExperiment`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                toleranceDefined: fmi2Boolean,
                tolerance: fmi2Real,
                startTime: fmi2Real,
                stopTimeDefined: fmi2Boolean,
                stopTime: fmi2Real,
            ) -> fmi2Status {
                abi::setup_experiment::<M>(
                    c,
                    toleranceDefined,
                    tolerance,
                    startTime,
                    stopTimeDefined,
                    stopTime,
                )
            }
            const _: fmi2SetupExperimentTYPE = fmi2SetupExperiment;

            /// `fmi2EnterInitializationMode`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                abi::enter_initialization_mode::<M>(c)
            }
            const _: fmi2EnterInitializationModeTYPE = fmi2EnterInitializationMode;

            /// `fmi2ExitInitializationMode`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                abi::exit_initialization_mode::<M>(c)
            }
            const _: fmi2ExitInitializationModeTYPE = fmi2ExitInitializationMode;

            /// `fmi2Terminate`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                abi::terminate::<M>(c)
            }
            const _: fmi2TerminateTYPE = fmi2Terminate;

            /// `fmi2Reset`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                abi::reset::<M>(c)
            }
            const _: fmi2ResetTYPE = fmi2Reset;

            /// `fmi2GetReal`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: size_t,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                abi::get::<M, fmi2Real>(c, "fmi2GetReal", VarType::Real, vr, nvr, value, |v| v)
            }
            const _: fmi2GetRealTYPE = fmi2GetReal;

            /// `fmi2GetInteger`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: size_t,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                abi::get::<M, fmi2Integer>(
                    c,
                    "fmi2GetInteger",
                    VarType::Integer,
                    vr,
                    nvr,
                    value,
                    |v| v as fmi2Integer,
                )
            }
            const _: fmi2GetIntegerTYPE = fmi2GetInteger;

            /// `fmi2GetBoolean`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: size_t,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                abi::get::<M, fmi2Boolean>(
                    c,
                    "fmi2GetBoolean",
                    VarType::Boolean,
                    vr,
                    nvr,
                    value,
                    |v| (v != 0.0) as fmi2Boolean,
                )
            }
            const _: fmi2GetBooleanTYPE = fmi2GetBoolean;

            /// `fmi2GetString`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: size_t,
                value: *mut fmi2String,
            ) -> fmi2Status {
                abi::strings::<M>(c, false, vr, nvr, value.is_null())
            }
            const _: fmi2GetStringTYPE = fmi2GetString;

            /// `fmi2SetReal`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: size_t,
                value: *const fmi2Real,
            ) -> fmi2Status {
                abi::set::<M, fmi2Real>(c, "fmi2SetReal", VarType::Real, vr, nvr, value, |v| v)
            }
            const _: fmi2SetRealTYPE = fmi2SetReal;

            /// `fmi2SetInteger`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: size_t,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                abi::set::<M, fmi2Integer>(
                    c,
                    "fmi2SetInteger",
                    VarType::Integer,
                    vr,
                    nvr,
                    value,
                    |v| v as f64,
                )
            }
            const _: fmi2SetIntegerTYPE = fmi2SetInteger;

            /// `fmi2SetBoolean` (any non-zero value is true).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: size_t,
                value: *const fmi2Boolean,
            ) -> fmi2Status {
                abi::set::<M, fmi2Boolean>(
                    c,
                    "fmi2SetBoolean",
                    VarType::Boolean,
                    vr,
                    nvr,
                    value,
                    |v| (v != 0) as u8 as f64,
                )
            }
            const _: fmi2SetBooleanTYPE = fmi2SetBoolean;

            /// `fmi2SetString`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: size_t,
                value: *const fmi2String,
            ) -> fmi2Status {
                abi::strings::<M>(c, true, vr, nvr, value.is_null())
            }
            const _: fmi2SetStringTYPE = fmi2SetString;

            /// `fmi2GetFMUstate`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                FMUstate: *mut fmi2FMUstate,
            ) -> fmi2Status {
                abi::get_fmu_state::<M>(c, FMUstate)
            }
            const _: fmi2GetFMUstateTYPE = fmi2GetFMUstate;

            /// `fmi2SetFMUstate`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                FMUstate: fmi2FMUstate,
            ) -> fmi2Status {
                abi::set_fmu_state::<M>(c, FMUstate)
            }
            const _: fmi2SetFMUstateTYPE = fmi2SetFMUstate;

            /// `fmi2FreeFMUstate`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                FMUstate: *mut fmi2FMUstate,
            ) -> fmi2Status {
                abi::free_fmu_state::<M>(c, FMUstate)
            }
            const _: fmi2FreeFMUstateTYPE = fmi2FreeFMUstate;

            /// `fmi2SerializedFMUstateSize`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                FMUstate: fmi2FMUstate,
                size: *mut size_t,
            ) -> fmi2Status {
                abi::serialized_size::<M>(c, FMUstate, size)
            }
            const _: fmi2SerializedFMUstateSizeTYPE = fmi2SerializedFMUstateSize;

            /// `fmi2SerializeFMUstate`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                FMUstate: fmi2FMUstate,
                serializedState: *mut fmi2Byte,
                size: size_t,
            ) -> fmi2Status {
                abi::serialize::<M>(c, FMUstate, serializedState, size)
            }
            const _: fmi2SerializeFMUstateTYPE = fmi2SerializeFMUstate;

            /// `fmi2DeSerializeFMUstate`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                serializedState: *const fmi2Byte,
                size: size_t,
                FMUstate: *mut fmi2FMUstate,
            ) -> fmi2Status {
                abi::deserialize::<M>(c, serializedState, size, FMUstate)
            }
            const _: fmi2DeSerializeFMUstateTYPE = fmi2DeSerializeFMUstate;

            /// `fmi2GetDirectionalDerivative` (not provided: `fmi2Error`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                vUnknown_ref: *const fmi2ValueReference,
                nUnknown: size_t,
                vKnown_ref: *const fmi2ValueReference,
                nKnown: size_t,
                dvKnown: *const fmi2Real,
                dvUnknown: *mut fmi2Real,
            ) -> fmi2Status {
                abi::get_directional_derivative::<M>(c)
            }
            const _: fmi2GetDirectionalDerivativeTYPE = fmi2GetDirectionalDerivative;

            /// `fmi2SetRealInputDerivatives` (inputs cannot be interpolated: `fmi2Error`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: size_t,
                order: *const fmi2Integer,
                value: *const fmi2Real,
            ) -> fmi2Status {
                abi::derivatives::<M>(c, false, vr, nvr, order, value.is_null())
            }
            const _: fmi2SetRealInputDerivativesTYPE = fmi2SetRealInputDerivatives;

            /// `fmi2GetRealOutputDerivatives` (order 0 only: `fmi2Error`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: size_t,
                order: *const fmi2Integer,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                abi::derivatives::<M>(c, true, vr, nvr, order, value.is_null())
            }
            const _: fmi2GetRealOutputDerivativesTYPE = fmi2GetRealOutputDerivatives;

            /// `fmi2DoStep`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                currentCommunicationPoint: fmi2Real,
                communicationStepSize: fmi2Real,
                noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
            ) -> fmi2Status {
                abi::do_step::<M>(c, currentCommunicationPoint, communicationStepSize)
            }
            const _: fmi2DoStepTYPE = fmi2DoStep;

            /// `fmi2CancelStep` (steps are synchronous: `fmi2Error`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                abi::cancel_step::<M>(c)
            }
            const _: fmi2CancelStepTYPE = fmi2CancelStep;

            /// `fmi2GetStatus`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Status,
            ) -> fmi2Status {
                abi::get_status::<M, fmi2Status>(c, "fmi2GetStatus", s, value, abi::no_status)
            }
            const _: fmi2GetStatusTYPE = fmi2GetStatus;

            /// `fmi2GetRealStatus`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                abi::get_status::<M, fmi2Real>(c, "fmi2GetRealStatus", s, value, abi::real_status)
            }
            const _: fmi2GetRealStatusTYPE = fmi2GetRealStatus;

            /// `fmi2GetIntegerStatus`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                abi::get_status::<M, fmi2Integer>(
                    c,
                    "fmi2GetIntegerStatus",
                    s,
                    value,
                    abi::no_status,
                )
            }
            const _: fmi2GetIntegerStatusTYPE = fmi2GetIntegerStatus;

            /// `fmi2GetBooleanStatus`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                abi::get_status::<M, fmi2Boolean>(
                    c,
                    "fmi2GetBooleanStatus",
                    s,
                    value,
                    abi::boolean_status,
                )
            }
            const _: fmi2GetBooleanStatusTYPE = fmi2GetBooleanStatus;

            /// `fmi2GetStringStatus`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2String,
            ) -> fmi2Status {
                abi::get_status::<M, fmi2String>(c, "fmi2GetStringStatus", s, value, abi::no_status)
            }
            const _: fmi2GetStringStatusTYPE = fmi2GetStringStatus;

            /// `fmi2EnterEventMode` (Model Exchange).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                abi_me::enter_event_mode::<M>(c)
            }
            const _: fmi2EnterEventModeTYPE = fmi2EnterEventMode;

            /// `fmi2NewDiscreteStates` (Model Exchange).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                fmi2eventInfo: *mut fmi2EventInfo,
            ) -> fmi2Status {
                abi_me::new_discrete_states::<M>(c, fmi2eventInfo)
            }
            const _: fmi2NewDiscreteStatesTYPE = fmi2NewDiscreteStates;

            /// `fmi2EnterContinuousTimeMode` (Model Exchange).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                abi_me::enter_continuous_time_mode::<M>(c)
            }
            const _: fmi2EnterContinuousTimeModeTYPE = fmi2EnterContinuousTimeMode;

            /// `fmi2CompletedIntegratorStep` (Model Exchange).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
                enterEventMode: *mut fmi2Boolean,
                terminateSimulation: *mut fmi2Boolean,
            ) -> fmi2Status {
                abi_me::completed_integrator_step::<M>(c, enterEventMode, terminateSimulation)
            }
            const _: fmi2CompletedIntegratorStepTYPE = fmi2CompletedIntegratorStep;

            /// `fmi2SetTime` (Model Exchange).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
                abi_me::set_time::<M>(c, time)
            }
            const _: fmi2SetTimeTYPE = fmi2SetTime;

            /// `fmi2SetContinuousStates` (Model Exchange).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                x: *const fmi2Real,
                nx: size_t,
            ) -> fmi2Status {
                abi_me::set_continuous_states::<M>(c, x, nx)
            }
            const _: fmi2SetContinuousStatesTYPE = fmi2SetContinuousStates;

            /// `fmi2GetDerivatives` (Model Exchange).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                derivatives: *mut fmi2Real,
                nx: size_t,
            ) -> fmi2Status {
                abi_me::get_vector::<M>(c, abi_me::Vector::Derivatives, derivatives, nx)
            }
            const _: fmi2GetDerivativesTYPE = fmi2GetDerivatives;

            /// `fmi2GetEventIndicators` (Model Exchange).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                eventIndicators: *mut fmi2Real,
                ni: size_t,
            ) -> fmi2Status {
                abi_me::get_vector::<M>(c, abi_me::Vector::EventIndicators, eventIndicators, ni)
            }
            const _: fmi2GetEventIndicatorsTYPE = fmi2GetEventIndicators;

            /// `fmi2GetContinuousStates` (Model Exchange).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                x: *mut fmi2Real,
                nx: size_t,
            ) -> fmi2Status {
                abi_me::get_vector::<M>(c, abi_me::Vector::States, x, nx)
            }
            const _: fmi2GetContinuousStatesTYPE = fmi2GetContinuousStates;

            /// `fmi2GetNominalsOfContinuousStates` (Model Exchange).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                x_nominal: *mut fmi2Real,
                nx: size_t,
            ) -> fmi2Status {
                abi_me::get_vector::<M>(c, abi_me::Vector::Nominals, x_nominal, nx)
            }
            const _: fmi2GetNominalsOfContinuousStatesTYPE = fmi2GetNominalsOfContinuousStates;
        }
    };
}
