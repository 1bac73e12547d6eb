// The C signatures of every FMI 3.0 function this FMU exports (all of fmi3Functions.h: the
// common, Model Exchange, Co-Simulation and Scheduled Execution functions; those of features the
// FMU does not provide refuse every call with fmi3Error and a log message).
//
// Like `src/fmi/signatures_table.rs` for FMI 2.0, this file is a single macro invocation,
// `include!`d twice with two definitions of `fmi3_functions!`: by `src/fmi3/signatures.rs`, which
// turns each entry into the Rust function pointer type `fmi3XxxTYPE` that the exports are coerced
// to at compile time, and by `build.rs`, which turns each entry into a C declaration compiled
// against `fmi_headers/fmi3Functions.h`. Entry: `name: TYPE(parameter: type, ...) -> return
// type;` with the types of `src/fmi3/types.rs`.
fmi3_functions! {
    fmi3GetVersion: fmi3GetVersionTYPE() -> *const c_char;
    fmi3SetDebugLogging: fmi3SetDebugLoggingTYPE(instance: fmi3Instance, loggingOn: fmi3Boolean, nCategories: size_t, categories: *const fmi3String) -> fmi3Status;
    fmi3InstantiateModelExchange: fmi3InstantiateModelExchangeTYPE(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean, instanceEnvironment: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback) -> fmi3Instance;
    fmi3InstantiateCoSimulation: fmi3InstantiateCoSimulationTYPE(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean, eventModeUsed: fmi3Boolean, earlyReturnAllowed: fmi3Boolean, requiredIntermediateVariables: *const fmi3ValueReference, nRequiredIntermediateVariables: size_t, instanceEnvironment: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback, intermediateUpdate: fmi3IntermediateUpdateCallback) -> fmi3Instance;
    fmi3InstantiateScheduledExecution: fmi3InstantiateScheduledExecutionTYPE(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean, instanceEnvironment: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback, clockUpdate: fmi3ClockUpdateCallback, lockPreemption: fmi3LockPreemptionCallback, unlockPreemption: fmi3UnlockPreemptionCallback) -> fmi3Instance;
    fmi3FreeInstance: fmi3FreeInstanceTYPE(instance: fmi3Instance) -> ();
    fmi3EnterInitializationMode: fmi3EnterInitializationModeTYPE(instance: fmi3Instance, toleranceDefined: fmi3Boolean, tolerance: fmi3Float64, startTime: fmi3Float64, stopTimeDefined: fmi3Boolean, stopTime: fmi3Float64) -> fmi3Status;
    fmi3ExitInitializationMode: fmi3ExitInitializationModeTYPE(instance: fmi3Instance) -> fmi3Status;
    fmi3EnterEventMode: fmi3EnterEventModeTYPE(instance: fmi3Instance) -> fmi3Status;
    fmi3Terminate: fmi3TerminateTYPE(instance: fmi3Instance) -> fmi3Status;
    fmi3Reset: fmi3ResetTYPE(instance: fmi3Instance) -> fmi3Status;
    fmi3GetFloat32: fmi3GetFloat32TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *mut fmi3Float32, nValues: size_t) -> fmi3Status;
    fmi3GetFloat64: fmi3GetFloat64TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *mut fmi3Float64, nValues: size_t) -> fmi3Status;
    fmi3GetInt8: fmi3GetInt8TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *mut fmi3Int8, nValues: size_t) -> fmi3Status;
    fmi3GetUInt8: fmi3GetUInt8TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *mut fmi3UInt8, nValues: size_t) -> fmi3Status;
    fmi3GetInt16: fmi3GetInt16TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *mut fmi3Int16, nValues: size_t) -> fmi3Status;
    fmi3GetUInt16: fmi3GetUInt16TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *mut fmi3UInt16, nValues: size_t) -> fmi3Status;
    fmi3GetInt32: fmi3GetInt32TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *mut fmi3Int32, nValues: size_t) -> fmi3Status;
    fmi3GetUInt32: fmi3GetUInt32TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *mut fmi3UInt32, nValues: size_t) -> fmi3Status;
    fmi3GetInt64: fmi3GetInt64TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *mut fmi3Int64, nValues: size_t) -> fmi3Status;
    fmi3GetUInt64: fmi3GetUInt64TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *mut fmi3UInt64, nValues: size_t) -> fmi3Status;
    fmi3GetBoolean: fmi3GetBooleanTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *mut fmi3Boolean, nValues: size_t) -> fmi3Status;
    fmi3GetString: fmi3GetStringTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *mut fmi3String, nValues: size_t) -> fmi3Status;
    fmi3SetFloat32: fmi3SetFloat32TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *const fmi3Float32, nValues: size_t) -> fmi3Status;
    fmi3SetFloat64: fmi3SetFloat64TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *const fmi3Float64, nValues: size_t) -> fmi3Status;
    fmi3SetInt8: fmi3SetInt8TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *const fmi3Int8, nValues: size_t) -> fmi3Status;
    fmi3SetUInt8: fmi3SetUInt8TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *const fmi3UInt8, nValues: size_t) -> fmi3Status;
    fmi3SetInt16: fmi3SetInt16TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *const fmi3Int16, nValues: size_t) -> fmi3Status;
    fmi3SetUInt16: fmi3SetUInt16TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *const fmi3UInt16, nValues: size_t) -> fmi3Status;
    fmi3SetInt32: fmi3SetInt32TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *const fmi3Int32, nValues: size_t) -> fmi3Status;
    fmi3SetUInt32: fmi3SetUInt32TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *const fmi3UInt32, nValues: size_t) -> fmi3Status;
    fmi3SetInt64: fmi3SetInt64TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *const fmi3Int64, nValues: size_t) -> fmi3Status;
    fmi3SetUInt64: fmi3SetUInt64TYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *const fmi3UInt64, nValues: size_t) -> fmi3Status;
    fmi3SetBoolean: fmi3SetBooleanTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *const fmi3Boolean, nValues: size_t) -> fmi3Status;
    fmi3SetString: fmi3SetStringTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *const fmi3String, nValues: size_t) -> fmi3Status;
    fmi3GetBinary: fmi3GetBinaryTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, valueSizes: *mut size_t, values: *mut fmi3Binary, nValues: size_t) -> fmi3Status;
    fmi3SetBinary: fmi3SetBinaryTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, valueSizes: *const size_t, values: *const fmi3Binary, nValues: size_t) -> fmi3Status;
    fmi3GetClock: fmi3GetClockTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *mut fmi3Clock) -> fmi3Status;
    fmi3SetClock: fmi3SetClockTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, values: *const fmi3Clock) -> fmi3Status;
    fmi3GetNumberOfVariableDependencies: fmi3GetNumberOfVariableDependenciesTYPE(instance: fmi3Instance, valueReference: fmi3ValueReference, nDependencies: *mut size_t) -> fmi3Status;
    fmi3GetVariableDependencies: fmi3GetVariableDependenciesTYPE(instance: fmi3Instance, dependent: fmi3ValueReference, elementIndicesOfDependent: *mut size_t, independents: *mut fmi3ValueReference, elementIndicesOfIndependents: *mut size_t, dependencyKinds: *mut fmi3DependencyKind, nDependencies: size_t) -> fmi3Status;
    fmi3GetFMUState: fmi3GetFMUStateTYPE(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
    fmi3SetFMUState: fmi3SetFMUStateTYPE(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status;
    fmi3FreeFMUState: fmi3FreeFMUStateTYPE(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
    fmi3SerializedFMUStateSize: fmi3SerializedFMUStateSizeTYPE(instance: fmi3Instance, FMUState: fmi3FMUState, size: *mut size_t) -> fmi3Status;
    fmi3SerializeFMUState: fmi3SerializeFMUStateTYPE(instance: fmi3Instance, FMUState: fmi3FMUState, serializedState: *mut fmi3Byte, size: size_t) -> fmi3Status;
    fmi3DeserializeFMUState: fmi3DeserializeFMUStateTYPE(instance: fmi3Instance, serializedState: *const fmi3Byte, size: size_t, FMUState: *mut fmi3FMUState) -> fmi3Status;
    fmi3GetDirectionalDerivative: fmi3GetDirectionalDerivativeTYPE(instance: fmi3Instance, unknowns: *const fmi3ValueReference, nUnknowns: size_t, knowns: *const fmi3ValueReference, nKnowns: size_t, seed: *const fmi3Float64, nSeed: size_t, sensitivity: *mut fmi3Float64, nSensitivity: size_t) -> fmi3Status;
    fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE(instance: fmi3Instance, unknowns: *const fmi3ValueReference, nUnknowns: size_t, knowns: *const fmi3ValueReference, nKnowns: size_t, seed: *const fmi3Float64, nSeed: size_t, sensitivity: *mut fmi3Float64, nSensitivity: size_t) -> fmi3Status;
    fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE(instance: fmi3Instance) -> fmi3Status;
    fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE(instance: fmi3Instance) -> fmi3Status;
    fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier) -> fmi3Status;
    fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier) -> fmi3Status;
    fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, shifts: *mut fmi3Float64) -> fmi3Status;
    fmi3GetShiftFraction: fmi3GetShiftFractionTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64) -> fmi3Status;
    fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, intervals: *const fmi3Float64) -> fmi3Status;
    fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) -> fmi3Status;
    fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, shifts: *const fmi3Float64) -> fmi3Status;
    fmi3SetShiftFraction: fmi3SetShiftFractionTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) -> fmi3Status;
    fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE(instance: fmi3Instance) -> fmi3Status;
    fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE(instance: fmi3Instance, discreteStatesNeedUpdate: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean, nominalsOfContinuousStatesChanged: *mut fmi3Boolean, valuesOfContinuousStatesChanged: *mut fmi3Boolean, nextEventTimeDefined: *mut fmi3Boolean, nextEventTime: *mut fmi3Float64) -> fmi3Status;
    fmi3EnterContinuousTimeMode: fmi3EnterContinuousTimeModeTYPE(instance: fmi3Instance) -> fmi3Status;
    fmi3CompletedIntegratorStep: fmi3CompletedIntegratorStepTYPE(instance: fmi3Instance, noSetFMUStatePriorToCurrentPoint: fmi3Boolean, enterEventMode: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean) -> fmi3Status;
    fmi3SetTime: fmi3SetTimeTYPE(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status;
    fmi3SetContinuousStates: fmi3SetContinuousStatesTYPE(instance: fmi3Instance, continuousStates: *const fmi3Float64, nContinuousStates: size_t) -> fmi3Status;
    fmi3GetContinuousStateDerivatives: fmi3GetContinuousStateDerivativesTYPE(instance: fmi3Instance, derivatives: *mut fmi3Float64, nContinuousStates: size_t) -> fmi3Status;
    fmi3GetEventIndicators: fmi3GetEventIndicatorsTYPE(instance: fmi3Instance, eventIndicators: *mut fmi3Float64, nEventIndicators: size_t) -> fmi3Status;
    fmi3GetContinuousStates: fmi3GetContinuousStatesTYPE(instance: fmi3Instance, continuousStates: *mut fmi3Float64, nContinuousStates: size_t) -> fmi3Status;
    fmi3GetNominalsOfContinuousStates: fmi3GetNominalsOfContinuousStatesTYPE(instance: fmi3Instance, nominals: *mut fmi3Float64, nContinuousStates: size_t) -> fmi3Status;
    fmi3GetNumberOfEventIndicators: fmi3GetNumberOfEventIndicatorsTYPE(instance: fmi3Instance, nEventIndicators: *mut size_t) -> fmi3Status;
    fmi3GetNumberOfContinuousStates: fmi3GetNumberOfContinuousStatesTYPE(instance: fmi3Instance, nContinuousStates: *mut size_t) -> fmi3Status;
    fmi3EnterStepMode: fmi3EnterStepModeTYPE(instance: fmi3Instance) -> fmi3Status;
    fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: size_t, orders: *const fmi3Int32, values: *mut fmi3Float64, nValues: size_t) -> fmi3Status;
    fmi3DoStep: fmi3DoStepTYPE(instance: fmi3Instance, currentCommunicationPoint: fmi3Float64, communicationStepSize: fmi3Float64, noSetFMUStatePriorToCurrentPoint: fmi3Boolean, eventHandlingNeeded: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean, earlyReturn: *mut fmi3Boolean, lastSuccessfulTime: *mut fmi3Float64) -> fmi3Status;
    fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE(instance: fmi3Instance, clockReference: fmi3ValueReference, activationTime: fmi3Float64) -> fmi3Status;
}
