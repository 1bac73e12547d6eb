//! The FMI 3.0 states of an instance and which functions each allows (FMI 3.0, sections 2.3 and
//! 4.2: the common and the Co-Simulation state machines), over the states of the shared
//! [`Mode`] of the FMI 2.0 layer: one state machine, two sets of names.
//!
//! | FMI 3.0 state | [`Mode`] |
//! |---|---|
//! | Instantiated | `Instantiated` |
//! | Initialization Mode | `InitializationMode` |
//! | Step Mode | `StepComplete` |
//! | Step Mode after a discarded step ("stepDiscarded") | `StepFailed` |
//! | Terminated | `Terminated` |
//! | (after an internal error) | `Error` |
//! | Event Mode (Model Exchange) | `EventMode` |
//! | Continuous-Time Mode (Model Exchange) | `ContinuousTimeMode` |
//!
//! In Co-Simulation the FMU declares `hasEventMode="false"`, and it has no structural
//! parameters, so a Co-Simulation instance never enters Event Mode, and no instance enters
//! Configuration Mode, Reconfiguration Mode or Intermediate Update Mode: the functions that need
//! them are refused in every state. A Model Exchange instance goes from Initialization Mode to
//! Event Mode and between Event Mode and Continuous-Time Mode with the masks of the FMI 2.0
//! Model Exchange table, which FMI 3.0 keeps for these functions. After `fmi3DoStep` returned
//! `fmi3Discard` the instance stays at the time reached (`lastSuccessfulTime`) and, as in FMI
//! 2.0's stepFailed, refuses a further step until it is rolled back with `fmi3SetFMUState`,
//! reset or terminated. A call refused with `fmi3Error` before it changed anything (wrong state,
//! bad argument or value) leaves the state as it was: the standard lets the importer then restore
//! a state or reset, and this FMU also lets it go on.

use crate::fmi::mode::{self as mode2, Mode};

/// The FMI 3.0 name of a state.
pub fn name(mode: Mode) -> &'static str {
    match mode {
        Mode::Instantiated => "Instantiated",
        Mode::InitializationMode => "Initialization Mode",
        Mode::StepComplete => "Step Mode",
        Mode::StepFailed => "Step Mode after a discarded step (stepDiscarded)",
        Mode::Terminated => "Terminated",
        Mode::Error => "error",
        Mode::Fatal => "fatal",
        Mode::EventMode => "Event Mode",
        Mode::ContinuousTimeMode => "Continuous-Time Mode",
        // Never entered by an FMI 3.0 instance (steps are synchronous).
        Mode::StepInProgress | Mode::StepCanceled => mode.name(),
    }
}

/// The FMI 3.0 names of the states in a mask, e.g. "Instantiated, Initialization Mode".
pub fn describe(mask: u16) -> String {
    let names: Vec<&str> = Mode::ALL
        .iter()
        .filter(|m| mask & m.bit() != 0)
        .map(|&m| name(m))
        .collect();
    match names.is_empty() {
        true => "no state of this FMU".into(),
        false => names.join(", "),
    }
}

/// No state: the function needs a feature this FMU does not have (Event Mode, Configuration
/// Mode, Clocks, Scheduled Execution).
pub const NEVER: u16 = 0;
/// `fmi3SetDebugLogging`: every state but fatal.
pub const SET_DEBUG_LOGGING: u16 = mode2::SET_DEBUG_LOGGING;
/// `fmi3Reset` and the FMU-state functions.
pub const FREE_INSTANCE: u16 = mode2::FREE_INSTANCE;
/// `fmi3EnterInitializationMode`.
pub const INSTANTIATED: u16 = mode2::INSTANTIATED;
/// `fmi3ExitInitializationMode`.
pub const INITIALIZATION: u16 = mode2::INITIALIZATION;
/// `fmi3Terminate`.
pub const TERMINATE: u16 = mode2::TERMINATE;
/// `fmi3GetFloat64` and the other getters, `fmi3GetDirectionalDerivative`.
pub const GET: u16 = mode2::GET;
/// `fmi3SetFloat64` and the other setters.
pub const SET: u16 = mode2::SET;
/// `fmi3GetOutputDerivatives`.
pub const GET_OUTPUT_DERIVATIVES: u16 = mode2::GET_OUTPUT_DERIVATIVES;
/// `fmi3DoStep`.
pub const DO_STEP: u16 = mode2::DO_STEP;
/// `fmi3EnterEventMode`, `fmi3SetTime` (Model Exchange).
pub const EVENT_OR_CONTINUOUS: u16 = mode2::EVENT_OR_CONTINUOUS;
/// `fmi3UpdateDiscreteStates`, `fmi3EnterContinuousTimeMode` (Model Exchange).
pub const EVENT: u16 = mode2::EVENT;
/// `fmi3CompletedIntegratorStep`, `fmi3SetContinuousStates`.
pub const CONTINUOUS: u16 = mode2::CONTINUOUS;
/// `fmi3GetEventIndicators`, `fmi3GetContinuousStates`: Initialization Mode, Event Mode,
/// Continuous-Time Mode, Terminated (FMI 3.0.2, section 2.3) and error.
pub const GET_STATES: u16 = mode2::GET_STATES;
/// `fmi3GetContinuousStateDerivatives`: as [`GET_STATES`] (FMI 3.0.2 lists it in Initialization
/// Mode, Event Mode, Continuous-Time Mode and Terminated).
pub const GET_DERIVATIVES: u16 = mode2::GET_DERIVATIVES;
/// `fmi3GetNominalsOfContinuousStates`: as [`GET_STATES`] (FMI 3.0.2: Initialization Mode, the
/// Initialized super state, Terminated; not Instantiated).
pub const GET_NOMINALS: u16 = mode2::GET_NOMINALS;
