//! [`export_fmi3!`]: the `#[no_mangle]` FMI 3.0 C functions of one model's FMU.

/// Exports every FMI 3.0 function of `fmi3Functions.h` for the model type given (a path that
/// resolves at the invocation site), in a module `fmi3_exports`, beside the FMI 2.0 functions of
/// [`export_fmi2!`](crate::export_fmi2) (one library exports both sets). Each export is coerced
/// to its type in [`crate::fmi3::signatures`] (`const _: fmi3DoStepTYPE = fmi3DoStep;`), so a
/// signature that differs from the table (and so, by `build.rs`, from the standard's header)
/// does not compile. Functions of features the FMU does not have refuse every call with
/// `fmi3Error` and a log message ([`crate::fmi3::abi`]).
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        /// The exported FMI 3.0 functions (see the FMI 3.0 standard for each).
        #[allow(
            non_snake_case,
            clippy::missing_safety_doc,
            unused_imports,
            unused_variables
        )]
        pub mod fmi3_exports {
            use super::*;
            use ::std::ffi::c_char;
            use $crate::fmi::variables::VarType;
            use $crate::fmi3::abi;
            use $crate::fmi3::signatures::*;
            use $crate::fmi3::types::*;
            type M = $model;

            /// `fmi3GetVersion`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVersion() -> *const c_char {
                abi::get_version()
            }
            const _: fmi3GetVersionTYPE = fmi3GetVersion;

            /// `fmi3SetDebugLogging`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                instance: fmi3Instance,
                loggingOn: fmi3Boolean,
                nCategories: size_t,
                categories: *const fmi3String,
            ) -> fmi3Status {
                abi::set_debug_logging::<M>(instance, loggingOn, nCategories, categories)
            }
            const _: fmi3SetDebugLoggingTYPE = fmi3SetDebugLogging;

            /// `fmi3InstantiateModelExchange`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                resourcePath: fmi3String,
                visible: fmi3Boolean,
                loggingOn: fmi3Boolean,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                abi::instantiate::<M>(
                    abi::Interface::ModelExchange,
                    instanceName,
                    instantiationToken,
                    loggingOn,
                    instanceEnvironment,
                    logMessage,
                    None,
                )
            }
            const _: fmi3InstantiateModelExchangeTYPE = fmi3InstantiateModelExchange;

            /// `fmi3InstantiateCoSimulation`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                resourcePath: fmi3String,
                visible: fmi3Boolean,
                loggingOn: fmi3Boolean,
                eventModeUsed: fmi3Boolean,
                earlyReturnAllowed: fmi3Boolean,
                requiredIntermediateVariables: *const fmi3ValueReference,
                nRequiredIntermediateVariables: size_t,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback,
                intermediateUpdate: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                abi::instantiate::<M>(
                    abi::Interface::CoSimulation,
                    instanceName,
                    instantiationToken,
                    loggingOn,
                    instanceEnvironment,
                    logMessage,
                    Some(abi::CoSimulationOptions {
                        event_mode_used: eventModeUsed != 0,
                        early_return_allowed: earlyReturnAllowed != 0,
                        n_required_intermediate: nRequiredIntermediateVariables,
                        required_intermediate_is_null: requiredIntermediateVariables.is_null(),
                    }),
                )
            }
            const _: fmi3InstantiateCoSimulationTYPE = fmi3InstantiateCoSimulation;

            /// `fmi3InstantiateScheduledExecution` (no Scheduled Execution: NULL).
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                resourcePath: fmi3String,
                visible: fmi3Boolean,
                loggingOn: fmi3Boolean,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback,
                clockUpdate: fmi3ClockUpdateCallback,
                lockPreemption: fmi3LockPreemptionCallback,
                unlockPreemption: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                abi::instantiate::<M>(
                    abi::Interface::ScheduledExecution,
                    instanceName,
                    instantiationToken,
                    loggingOn,
                    instanceEnvironment,
                    logMessage,
                    None,
                )
            }
            const _: fmi3InstantiateScheduledExecutionTYPE = fmi3InstantiateScheduledExecution;

            /// `fmi3FreeInstance`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
                abi::free_instance::<M>(instance)
            }
            const _: fmi3FreeInstanceTYPE = fmi3FreeInstance;

            /// `fmi3EnterInitializationMode`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                instance: fmi3Instance,
                toleranceDefined: fmi3Boolean,
                tolerance: fmi3Float64,
                startTime: fmi3Float64,
                stopTimeDefined: fmi3Boolean,
                stopTime: fmi3Float64,
            ) -> fmi3Status {
                abi::enter_initialization_mode::<M>(
                    instance,
                    toleranceDefined,
                    tolerance,
                    startTime,
                    stopTimeDefined,
                    stopTime,
                )
            }
            const _: fmi3EnterInitializationModeTYPE = fmi3EnterInitializationMode;

            /// `fmi3ExitInitializationMode`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                abi::exit_initialization_mode::<M>(instance)
            }
            const _: fmi3ExitInitializationModeTYPE = fmi3ExitInitializationMode;

            /// `fmi3EnterEventMode` (Model Exchange; no Event Mode in Co-Simulation).
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
                abi::enter_event_mode::<M>(instance)
            }
            const _: fmi3EnterEventModeTYPE = fmi3EnterEventMode;

            /// `fmi3Terminate`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
                abi::terminate::<M>(instance)
            }
            const _: fmi3TerminateTYPE = fmi3Terminate;

            /// `fmi3Reset`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
                abi::reset::<M>(instance)
            }
            const _: fmi3ResetTYPE = fmi3Reset;

            /// `fmi3GetFloat32`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat32(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *mut fmi3Float32,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3GetFloat32",
                    false,
                    "Float32",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3GetFloat32TYPE = fmi3GetFloat32;

            /// `fmi3GetFloat64`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *mut fmi3Float64,
                nValues: size_t,
            ) -> fmi3Status {
                abi::get::<M, fmi3Float64>(
                    instance,
                    "fmi3GetFloat64",
                    VarType::Real,
                    valueReferences,
                    nValueReferences,
                    values,
                    nValues,
                    |v| v,
                )
            }
            const _: fmi3GetFloat64TYPE = fmi3GetFloat64;

            /// `fmi3GetInt8`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt8(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *mut fmi3Int8,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3GetInt8",
                    false,
                    "Int8",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3GetInt8TYPE = fmi3GetInt8;

            /// `fmi3GetUInt8`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt8(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *mut fmi3UInt8,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3GetUInt8",
                    false,
                    "UInt8",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3GetUInt8TYPE = fmi3GetUInt8;

            /// `fmi3GetInt16`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt16(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *mut fmi3Int16,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3GetInt16",
                    false,
                    "Int16",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3GetInt16TYPE = fmi3GetInt16;

            /// `fmi3GetUInt16`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt16(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *mut fmi3UInt16,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3GetUInt16",
                    false,
                    "UInt16",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3GetUInt16TYPE = fmi3GetUInt16;

            /// `fmi3GetInt32`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *mut fmi3Int32,
                nValues: size_t,
            ) -> fmi3Status {
                abi::get::<M, fmi3Int32>(
                    instance,
                    "fmi3GetInt32",
                    VarType::Integer,
                    valueReferences,
                    nValueReferences,
                    values,
                    nValues,
                    |v| v as fmi3Int32,
                )
            }
            const _: fmi3GetInt32TYPE = fmi3GetInt32;

            /// `fmi3GetUInt32`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt32(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *mut fmi3UInt32,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3GetUInt32",
                    false,
                    "UInt32",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3GetUInt32TYPE = fmi3GetUInt32;

            /// `fmi3GetInt64`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt64(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *mut fmi3Int64,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3GetInt64",
                    false,
                    "Int64",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3GetInt64TYPE = fmi3GetInt64;

            /// `fmi3GetUInt64`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt64(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *mut fmi3UInt64,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3GetUInt64",
                    false,
                    "UInt64",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3GetUInt64TYPE = fmi3GetUInt64;

            /// `fmi3GetBoolean`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *mut fmi3Boolean,
                nValues: size_t,
            ) -> fmi3Status {
                abi::get::<M, fmi3Boolean>(
                    instance,
                    "fmi3GetBoolean",
                    VarType::Boolean,
                    valueReferences,
                    nValueReferences,
                    values,
                    nValues,
                    |v| (v != 0.0) as fmi3Boolean,
                )
            }
            const _: fmi3GetBooleanTYPE = fmi3GetBoolean;

            /// `fmi3GetString`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *mut fmi3String,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3GetString",
                    false,
                    "String",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3GetStringTYPE = fmi3GetString;

            /// `fmi3SetFloat32`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat32(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *const fmi3Float32,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3SetFloat32",
                    true,
                    "Float32",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3SetFloat32TYPE = fmi3SetFloat32;

            /// `fmi3SetFloat64`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *const fmi3Float64,
                nValues: size_t,
            ) -> fmi3Status {
                abi::set::<M, fmi3Float64>(
                    instance,
                    "fmi3SetFloat64",
                    VarType::Real,
                    valueReferences,
                    nValueReferences,
                    values,
                    nValues,
                    |v| v,
                )
            }
            const _: fmi3SetFloat64TYPE = fmi3SetFloat64;

            /// `fmi3SetInt8`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt8(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *const fmi3Int8,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3SetInt8",
                    true,
                    "Int8",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3SetInt8TYPE = fmi3SetInt8;

            /// `fmi3SetUInt8`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt8(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *const fmi3UInt8,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3SetUInt8",
                    true,
                    "UInt8",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3SetUInt8TYPE = fmi3SetUInt8;

            /// `fmi3SetInt16`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt16(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *const fmi3Int16,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3SetInt16",
                    true,
                    "Int16",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3SetInt16TYPE = fmi3SetInt16;

            /// `fmi3SetUInt16`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt16(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *const fmi3UInt16,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3SetUInt16",
                    true,
                    "UInt16",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3SetUInt16TYPE = fmi3SetUInt16;

            /// `fmi3SetInt32`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *const fmi3Int32,
                nValues: size_t,
            ) -> fmi3Status {
                abi::set::<M, fmi3Int32>(
                    instance,
                    "fmi3SetInt32",
                    VarType::Integer,
                    valueReferences,
                    nValueReferences,
                    values,
                    nValues,
                    |v| v as f64,
                )
            }
            const _: fmi3SetInt32TYPE = fmi3SetInt32;

            /// `fmi3SetUInt32`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt32(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *const fmi3UInt32,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3SetUInt32",
                    true,
                    "UInt32",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3SetUInt32TYPE = fmi3SetUInt32;

            /// `fmi3SetInt64`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt64(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *const fmi3Int64,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3SetInt64",
                    true,
                    "Int64",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3SetInt64TYPE = fmi3SetInt64;

            /// `fmi3SetUInt64`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt64(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *const fmi3UInt64,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3SetUInt64",
                    true,
                    "UInt64",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3SetUInt64TYPE = fmi3SetUInt64;

            /// `fmi3SetBoolean`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *const fmi3Boolean,
                nValues: size_t,
            ) -> fmi3Status {
                abi::set::<M, fmi3Boolean>(
                    instance,
                    "fmi3SetBoolean",
                    VarType::Boolean,
                    valueReferences,
                    nValueReferences,
                    values,
                    nValues,
                    |v| (v != 0) as u8 as f64,
                )
            }
            const _: fmi3SetBooleanTYPE = fmi3SetBoolean;

            /// `fmi3SetString`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *const fmi3String,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3SetString",
                    true,
                    "String",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3SetStringTYPE = fmi3SetString;

            /// `fmi3GetBinary`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                valueSizes: *mut size_t,
                values: *mut fmi3Binary,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3GetBinary",
                    false,
                    "Binary",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3GetBinaryTYPE = fmi3GetBinary;

            /// `fmi3SetBinary`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                valueSizes: *const size_t,
                values: *const fmi3Binary,
                nValues: size_t,
            ) -> fmi3Status {
                abi::other_type::<M>(
                    instance,
                    "fmi3SetBinary",
                    true,
                    "Binary",
                    valueReferences,
                    nValueReferences,
                    values.is_null(),
                )
            }
            const _: fmi3SetBinaryTYPE = fmi3SetBinary;

            /// `fmi3GetClock`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *mut fmi3Clock,
            ) -> fmi3Status {
                abi::refuse::<M>(instance, "fmi3GetClock", abi::reasons::CLOCKS)
            }
            const _: fmi3GetClockTYPE = fmi3GetClock;

            /// `fmi3SetClock`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                values: *const fmi3Clock,
            ) -> fmi3Status {
                abi::refuse::<M>(instance, "fmi3SetClock", abi::reasons::CLOCKS)
            }
            const _: fmi3SetClockTYPE = fmi3SetClock;

            /// `fmi3GetNumberOfVariableDependencies`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                instance: fmi3Instance,
                valueReference: fmi3ValueReference,
                nDependencies: *mut size_t,
            ) -> fmi3Status {
                abi::refuse::<M>(
                    instance,
                    "fmi3GetNumberOfVariableDependencies",
                    abi::reasons::DEPENDENCIES,
                )
            }
            const _: fmi3GetNumberOfVariableDependenciesTYPE = fmi3GetNumberOfVariableDependencies;

            /// `fmi3GetVariableDependencies`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                instance: fmi3Instance,
                dependent: fmi3ValueReference,
                elementIndicesOfDependent: *mut size_t,
                independents: *mut fmi3ValueReference,
                elementIndicesOfIndependents: *mut size_t,
                dependencyKinds: *mut fmi3DependencyKind,
                nDependencies: size_t,
            ) -> fmi3Status {
                abi::refuse::<M>(
                    instance,
                    "fmi3GetVariableDependencies",
                    abi::reasons::DEPENDENCIES,
                )
            }
            const _: fmi3GetVariableDependenciesTYPE = fmi3GetVariableDependencies;

            /// `fmi3GetFMUState`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(
                instance: fmi3Instance,
                FMUState: *mut fmi3FMUState,
            ) -> fmi3Status {
                abi::get_fmu_state::<M>(instance, FMUState)
            }
            const _: fmi3GetFMUStateTYPE = fmi3GetFMUState;

            /// `fmi3SetFMUState`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(
                instance: fmi3Instance,
                FMUState: fmi3FMUState,
            ) -> fmi3Status {
                abi::set_fmu_state::<M>(instance, FMUState)
            }
            const _: fmi3SetFMUStateTYPE = fmi3SetFMUState;

            /// `fmi3FreeFMUState`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                instance: fmi3Instance,
                FMUState: *mut fmi3FMUState,
            ) -> fmi3Status {
                abi::free_fmu_state::<M>(instance, FMUState)
            }
            const _: fmi3FreeFMUStateTYPE = fmi3FreeFMUState;

            /// `fmi3SerializedFMUStateSize`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                instance: fmi3Instance,
                FMUState: fmi3FMUState,
                size: *mut size_t,
            ) -> fmi3Status {
                abi::serialized_size::<M>(instance, FMUState, size)
            }
            const _: fmi3SerializedFMUStateSizeTYPE = fmi3SerializedFMUStateSize;

            /// `fmi3SerializeFMUState`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                instance: fmi3Instance,
                FMUState: fmi3FMUState,
                serializedState: *mut fmi3Byte,
                size: size_t,
            ) -> fmi3Status {
                abi::serialize::<M>(instance, FMUState, serializedState, size)
            }
            const _: fmi3SerializeFMUStateTYPE = fmi3SerializeFMUState;

            /// `fmi3DeserializeFMUState`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                instance: fmi3Instance,
                serializedState: *const fmi3Byte,
                size: size_t,
                FMUState: *mut fmi3FMUState,
            ) -> fmi3Status {
                abi::deserialize::<M>(instance, serializedState, size, FMUState)
            }
            const _: fmi3DeserializeFMUStateTYPE = fmi3DeserializeFMUState;

            /// `fmi3GetDirectionalDerivative` (not provided: `fmi3Error`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                instance: fmi3Instance,
                unknowns: *const fmi3ValueReference,
                nUnknowns: size_t,
                knowns: *const fmi3ValueReference,
                nKnowns: size_t,
                seed: *const fmi3Float64,
                nSeed: size_t,
                sensitivity: *mut fmi3Float64,
                nSensitivity: size_t,
            ) -> fmi3Status {
                abi::partial_derivative::<M>(instance, "fmi3GetDirectionalDerivative")
            }
            const _: fmi3GetDirectionalDerivativeTYPE = fmi3GetDirectionalDerivative;

            /// `fmi3GetAdjointDerivative` (not provided: `fmi3Error`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                instance: fmi3Instance,
                unknowns: *const fmi3ValueReference,
                nUnknowns: size_t,
                knowns: *const fmi3ValueReference,
                nKnowns: size_t,
                seed: *const fmi3Float64,
                nSeed: size_t,
                sensitivity: *mut fmi3Float64,
                nSensitivity: size_t,
            ) -> fmi3Status {
                abi::partial_derivative::<M>(instance, "fmi3GetAdjointDerivative")
            }
            const _: fmi3GetAdjointDerivativeTYPE = fmi3GetAdjointDerivative;

            /// `fmi3EnterConfigurationMode`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                abi::refuse::<M>(
                    instance,
                    "fmi3EnterConfigurationMode",
                    abi::reasons::CONFIGURATION,
                )
            }
            const _: fmi3EnterConfigurationModeTYPE = fmi3EnterConfigurationMode;

            /// `fmi3ExitConfigurationMode`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                abi::refuse::<M>(
                    instance,
                    "fmi3ExitConfigurationMode",
                    abi::reasons::CONFIGURATION,
                )
            }
            const _: fmi3ExitConfigurationModeTYPE = fmi3ExitConfigurationMode;

            /// `fmi3GetIntervalDecimal`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                intervals: *mut fmi3Float64,
                qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                abi::refuse::<M>(instance, "fmi3GetIntervalDecimal", abi::reasons::CLOCKS)
            }
            const _: fmi3GetIntervalDecimalTYPE = fmi3GetIntervalDecimal;

            /// `fmi3GetIntervalFraction`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                counters: *mut fmi3UInt64,
                resolutions: *mut fmi3UInt64,
                qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                abi::refuse::<M>(instance, "fmi3GetIntervalFraction", abi::reasons::CLOCKS)
            }
            const _: fmi3GetIntervalFractionTYPE = fmi3GetIntervalFraction;

            /// `fmi3GetShiftDecimal`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                shifts: *mut fmi3Float64,
            ) -> fmi3Status {
                abi::refuse::<M>(instance, "fmi3GetShiftDecimal", abi::reasons::CLOCKS)
            }
            const _: fmi3GetShiftDecimalTYPE = fmi3GetShiftDecimal;

            /// `fmi3GetShiftFraction`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                counters: *mut fmi3UInt64,
                resolutions: *mut fmi3UInt64,
            ) -> fmi3Status {
                abi::refuse::<M>(instance, "fmi3GetShiftFraction", abi::reasons::CLOCKS)
            }
            const _: fmi3GetShiftFractionTYPE = fmi3GetShiftFraction;

            /// `fmi3SetIntervalDecimal`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                intervals: *const fmi3Float64,
            ) -> fmi3Status {
                abi::refuse::<M>(instance, "fmi3SetIntervalDecimal", abi::reasons::CLOCKS)
            }
            const _: fmi3SetIntervalDecimalTYPE = fmi3SetIntervalDecimal;

            /// `fmi3SetIntervalFraction`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                counters: *const fmi3UInt64,
                resolutions: *const fmi3UInt64,
            ) -> fmi3Status {
                abi::refuse::<M>(instance, "fmi3SetIntervalFraction", abi::reasons::CLOCKS)
            }
            const _: fmi3SetIntervalFractionTYPE = fmi3SetIntervalFraction;

            /// `fmi3SetShiftDecimal`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                shifts: *const fmi3Float64,
            ) -> fmi3Status {
                abi::refuse::<M>(instance, "fmi3SetShiftDecimal", abi::reasons::CLOCKS)
            }
            const _: fmi3SetShiftDecimalTYPE = fmi3SetShiftDecimal;

            /// `fmi3SetShiftFraction`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                counters: *const fmi3UInt64,
                resolutions: *const fmi3UInt64,
            ) -> fmi3Status {
                abi::refuse::<M>(instance, "fmi3SetShiftFraction", abi::reasons::CLOCKS)
            }
            const _: fmi3SetShiftFractionTYPE = fmi3SetShiftFraction;

            /// `fmi3EvaluateDiscreteStates`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(
                instance: fmi3Instance,
            ) -> fmi3Status {
                abi::refuse::<M>(
                    instance,
                    "fmi3EvaluateDiscreteStates",
                    abi::reasons::EVALUATE_DISCRETE_STATES,
                )
            }
            const _: fmi3EvaluateDiscreteStatesTYPE = fmi3EvaluateDiscreteStates;

            /// `fmi3UpdateDiscreteStates`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                instance: fmi3Instance,
                discreteStatesNeedUpdate: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean,
                nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
                valuesOfContinuousStatesChanged: *mut fmi3Boolean,
                nextEventTimeDefined: *mut fmi3Boolean,
                nextEventTime: *mut fmi3Float64,
            ) -> fmi3Status {
                abi::update_discrete_states::<M>(
                    instance,
                    discreteStatesNeedUpdate,
                    terminateSimulation,
                    nominalsOfContinuousStatesChanged,
                    valuesOfContinuousStatesChanged,
                    nextEventTimeDefined,
                    nextEventTime,
                )
            }
            const _: fmi3UpdateDiscreteStatesTYPE = fmi3UpdateDiscreteStates;

            /// `fmi3EnterContinuousTimeMode`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                abi::enter_continuous_time_mode::<M>(instance)
            }
            const _: fmi3EnterContinuousTimeModeTYPE = fmi3EnterContinuousTimeMode;

            /// `fmi3CompletedIntegratorStep`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                instance: fmi3Instance,
                noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
                enterEventMode: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean,
            ) -> fmi3Status {
                abi::completed_integrator_step::<M>(instance, enterEventMode, terminateSimulation)
            }
            const _: fmi3CompletedIntegratorStepTYPE = fmi3CompletedIntegratorStep;

            /// `fmi3SetTime`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(
                instance: fmi3Instance,
                time: fmi3Float64,
            ) -> fmi3Status {
                abi::set_time::<M>(instance, time)
            }
            const _: fmi3SetTimeTYPE = fmi3SetTime;

            /// `fmi3SetContinuousStates`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                instance: fmi3Instance,
                continuousStates: *const fmi3Float64,
                nContinuousStates: size_t,
            ) -> fmi3Status {
                abi::set_continuous_states::<M>(instance, continuousStates, nContinuousStates)
            }
            const _: fmi3SetContinuousStatesTYPE = fmi3SetContinuousStates;

            /// `fmi3GetContinuousStateDerivatives`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                instance: fmi3Instance,
                derivatives: *mut fmi3Float64,
                nContinuousStates: size_t,
            ) -> fmi3Status {
                abi::get_vector::<M>(
                    instance,
                    abi::Vector::Derivatives,
                    derivatives,
                    nContinuousStates,
                )
            }
            const _: fmi3GetContinuousStateDerivativesTYPE = fmi3GetContinuousStateDerivatives;

            /// `fmi3GetEventIndicators`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                instance: fmi3Instance,
                eventIndicators: *mut fmi3Float64,
                nEventIndicators: size_t,
            ) -> fmi3Status {
                abi::get_vector::<M>(
                    instance,
                    abi::Vector::EventIndicators,
                    eventIndicators,
                    nEventIndicators,
                )
            }
            const _: fmi3GetEventIndicatorsTYPE = fmi3GetEventIndicators;

            /// `fmi3GetContinuousStates`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                instance: fmi3Instance,
                continuousStates: *mut fmi3Float64,
                nContinuousStates: size_t,
            ) -> fmi3Status {
                abi::get_vector::<M>(
                    instance,
                    abi::Vector::States,
                    continuousStates,
                    nContinuousStates,
                )
            }
            const _: fmi3GetContinuousStatesTYPE = fmi3GetContinuousStates;

            /// `fmi3GetNominalsOfContinuousStates`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                instance: fmi3Instance,
                nominals: *mut fmi3Float64,
                nContinuousStates: size_t,
            ) -> fmi3Status {
                abi::get_vector::<M>(instance, abi::Vector::Nominals, nominals, nContinuousStates)
            }
            const _: fmi3GetNominalsOfContinuousStatesTYPE = fmi3GetNominalsOfContinuousStates;

            /// `fmi3GetNumberOfEventIndicators`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                instance: fmi3Instance,
                nEventIndicators: *mut size_t,
            ) -> fmi3Status {
                abi::get_number::<M>(instance, false, nEventIndicators)
            }
            const _: fmi3GetNumberOfEventIndicatorsTYPE = fmi3GetNumberOfEventIndicators;

            /// `fmi3GetNumberOfContinuousStates`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                instance: fmi3Instance,
                nContinuousStates: *mut size_t,
            ) -> fmi3Status {
                abi::get_number::<M>(instance, true, nContinuousStates)
            }
            const _: fmi3GetNumberOfContinuousStatesTYPE = fmi3GetNumberOfContinuousStates;

            /// `fmi3EnterStepMode` (no Event Mode: `fmi3Error`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
                abi::refuse::<M>(instance, "fmi3EnterStepMode", abi::reasons::ENTER_STEP_MODE)
            }
            const _: fmi3EnterStepModeTYPE = fmi3EnterStepMode;

            /// `fmi3GetOutputDerivatives` (order 0 only: `fmi3Error`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: size_t,
                orders: *const fmi3Int32,
                values: *mut fmi3Float64,
                nValues: size_t,
            ) -> fmi3Status {
                abi::get_output_derivatives::<M>(
                    instance,
                    valueReferences,
                    nValueReferences,
                    orders,
                    values.is_null(),
                    nValues,
                )
            }
            const _: fmi3GetOutputDerivativesTYPE = fmi3GetOutputDerivatives;

            /// `fmi3DoStep`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                instance: fmi3Instance,
                currentCommunicationPoint: fmi3Float64,
                communicationStepSize: fmi3Float64,
                noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
                eventHandlingNeeded: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean,
                earlyReturn: *mut fmi3Boolean,
                lastSuccessfulTime: *mut fmi3Float64,
            ) -> fmi3Status {
                abi::do_step::<M>(
                    instance,
                    currentCommunicationPoint,
                    communicationStepSize,
                    eventHandlingNeeded,
                    terminateSimulation,
                    earlyReturn,
                    lastSuccessfulTime,
                )
            }
            const _: fmi3DoStepTYPE = fmi3DoStep;

            /// `fmi3ActivateModelPartition`.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                instance: fmi3Instance,
                clockReference: fmi3ValueReference,
                activationTime: fmi3Float64,
            ) -> fmi3Status {
                abi::refuse::<M>(
                    instance,
                    "fmi3ActivateModelPartition",
                    abi::reasons::SCHEDULED_EXECUTION,
                )
            }
            const _: fmi3ActivateModelPartitionTYPE = fmi3ActivateModelPartition;
        }
    };
}
