//! The states of an FMU instance and which functions each state allows: the Co-Simulation
//! state table of FMI 2.0 (section 4.2.4) and the Model Exchange one (section 3.2.3), as FMI
//! 2.0.4 gives them (the Model Exchange getters of states, derivatives, event indicators and
//! nominals in initializationMode; nominals not in instantiated, a 2.0.3 correction). An instance
//! instantiated for one interface never reaches the other's states, so one set of masks serves
//! both.
//!
//! `fmi2DoStep` always completes synchronously, so `stepInProgress` and `stepCanceled` never
//! occur; they are listed because the table names them (`fmi2CancelStep` is therefore always
//! refused). Whether an `fmi2Error` moves an instance to `error` is up to the FMU: a call refused
//! before it changed anything (wrong state, bad argument, rejected value) leaves the state as it
//! was; only an internal failure (a caught panic) enters `error`.
//!
//! FMI 3.0 (sections 2.3 and 4.2: the common and the Co-Simulation state machines) has the same
//! states under other names ([`Mode::name_in`]) and the same masks: one state machine, two sets
//! of names.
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

use super::Standard;

/// A state of the Co-Simulation state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated = 0,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode = 1,
    /// Ready for `fmi2DoStep`.
    StepComplete = 2,
    /// An asynchronous step is running (never: steps are synchronous).
    StepInProgress = 3,
    /// `fmi2DoStep` returned `fmi2Discard`.
    StepFailed = 4,
    /// An asynchronous step was canceled (never).
    StepCanceled = 5,
    /// After `fmi2Terminate`.
    Terminated = 6,
    /// After an internal error.
    Error = 7,
    /// After a fatal error (never entered: instances share no state).
    Fatal = 8,
    /// Model Exchange: after `fmi2ExitInitializationMode` or `fmi2EnterEventMode`.
    EventMode = 9,
    /// Model Exchange: after `fmi2EnterContinuousTimeMode`, while the importer integrates.
    ContinuousTimeMode = 10,
}

impl Mode {
    /// Every state, in order.
    pub const ALL: [Mode; 11] = [
        Mode::Instantiated,
        Mode::InitializationMode,
        Mode::StepComplete,
        Mode::StepInProgress,
        Mode::StepFailed,
        Mode::StepCanceled,
        Mode::Terminated,
        Mode::Error,
        Mode::Fatal,
        Mode::EventMode,
        Mode::ContinuousTimeMode,
    ];

    /// The state's bit in a mask.
    pub const fn bit(self) -> u16 {
        1 << self as u16
    }

    /// The standard's name of the state.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Instantiated => "instantiated",
            Mode::InitializationMode => "initializationMode",
            Mode::StepComplete => "stepComplete",
            Mode::StepInProgress => "stepInProgress",
            Mode::StepFailed => "stepFailed",
            Mode::StepCanceled => "stepCanceled",
            Mode::Terminated => "terminated",
            Mode::Error => "error",
            Mode::Fatal => "fatal",
            Mode::EventMode => "eventMode",
            Mode::ContinuousTimeMode => "continuousTimeMode",
        }
    }

    /// From its numeric value (serialized FMU states).
    pub fn from_u8(v: u8) -> Option<Mode> {
        Mode::ALL.get(v as usize).copied()
    }

    /// The name of the state in `standard`'s words: FMI 2.0's [`Mode::name`], or FMI 3.0's
    /// (table in the module documentation).
    pub fn name_in(self, standard: Standard) -> &'static str {
        match (standard, self) {
            (Standard::Fmi2, _) => self.name(),
            (_, Mode::Instantiated) => "Instantiated",
            (_, Mode::InitializationMode) => "Initialization Mode",
            (_, Mode::StepComplete) => "Step Mode",
            (_, Mode::StepFailed) => "Step Mode after a discarded step (stepDiscarded)",
            (_, Mode::Terminated) => "Terminated",
            (_, Mode::EventMode) => "Event Mode",
            (_, Mode::ContinuousTimeMode) => "Continuous-Time Mode",
            // The same words, or never entered by an FMI 3.0 instance (steps are synchronous).
            _ => self.name(),
        }
    }

    /// The names of the states in a mask in `standard`'s words, e.g. "instantiated,
    /// initializationMode".
    pub fn describe_in(mask: u16, standard: Standard) -> String {
        let names: Vec<&str> = Mode::ALL
            .iter()
            .filter(|m| mask & m.bit() != 0)
            .map(|m| m.name_in(standard))
            .collect();
        match names.is_empty() {
            true => "no state of this FMU".into(),
            false => names.join(", "),
        }
    }
}

const fn mask(modes: &[Mode]) -> u16 {
    let mut m = 0;
    let mut i = 0;
    while i < modes.len() {
        m |= modes[i].bit();
        i += 1;
    }
    m
}

/// Every state but `modes`.
const fn all_but(modes: &[Mode]) -> u16 {
    mask(&Mode::ALL) & !mask(modes)
}

use Mode::*;

/// No state: the function needs a feature this FMU does not have (FMI 3.0's Event Mode in
/// Co-Simulation, Configuration Mode, Clocks, Scheduled Execution).
pub const NEVER: u16 = 0;

/// `fmi2SetDebugLogging`: every state but fatal.
pub const SET_DEBUG_LOGGING: u16 = all_but(&[Fatal]);
/// `fmi2FreeInstance`, `fmi2Reset` and the FMU-state functions.
pub const FREE_INSTANCE: u16 = all_but(&[StepInProgress, Fatal]);
/// `fmi2SetupExperiment`, `fmi2EnterInitializationMode`.
pub const INSTANTIATED: u16 = mask(&[Instantiated]);
/// `fmi2ExitInitializationMode`.
pub const INITIALIZATION: u16 = mask(&[InitializationMode]);
/// `fmi2Terminate`.
pub const TERMINATE: u16 = mask(&[EventMode, ContinuousTimeMode, StepComplete, StepFailed]);
/// `fmi2GetReal/Integer/Boolean/String`, `fmi2GetDirectionalDerivative`.
pub const GET: u16 = all_but(&[Instantiated, StepInProgress, Fatal]);
/// `fmi2SetReal/Integer/Boolean/String`, `fmi2SetRealInputDerivatives`.
pub const SET: u16 = mask(&[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
]);
/// `fmi2GetRealOutputDerivatives`.
pub const GET_OUTPUT_DERIVATIVES: u16 =
    mask(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]);
/// `fmi2DoStep`.
pub const DO_STEP: u16 = mask(&[StepComplete]);
/// `fmi2CancelStep`.
pub const CANCEL_STEP: u16 = mask(&[StepInProgress]);
/// `fmi2GetStatus` and the typed status getters.
pub const GET_STATUS: u16 = mask(&[StepComplete, StepInProgress, StepFailed, Terminated]);
/// `fmi2EnterEventMode`, `fmi2SetTime`.
pub const EVENT_OR_CONTINUOUS: u16 = mask(&[EventMode, ContinuousTimeMode]);
/// `fmi2NewDiscreteStates`, `fmi2EnterContinuousTimeMode`.
pub const EVENT: u16 = mask(&[EventMode]);
/// `fmi2CompletedIntegratorStep`, `fmi2SetContinuousStates`.
pub const CONTINUOUS: u16 = mask(&[ContinuousTimeMode]);
/// `fmi2GetEventIndicators`, `fmi2GetContinuousStates` (initializationMode, eventMode,
/// continuousTimeMode, terminated, error).
pub const GET_STATES: u16 = mask(&[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
]);
/// `fmi2GetDerivatives`: allowed in initializationMode by every FMI 2.0 version (the table of
/// section 3.2.3; 2.0.4 keeps it), as in FMI 3.0 (`fmi3GetContinuousStateDerivatives`).
pub const GET_DERIVATIVES: u16 = GET_STATES;
/// `fmi2GetNominalsOfContinuousStates`: FMI 2.0.4's table (since 2.0.3: allowed in
/// initializationMode, no longer in instantiated, as FMI 3.0's
/// `fmi3GetNominalsOfContinuousStates`).
pub const GET_NOMINALS: u16 = GET_STATES;

/// The interface an instance was instantiated for (`fmuType` of `fmi2Instantiate`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    /// Co-Simulation: the FMU integrates itself (`fmi2DoStep`).
    CoSimulation,
    /// Model Exchange: the importer integrates the continuous states.
    ModelExchange,
}

impl Interface {
    /// The standard's name.
    pub fn name(self) -> &'static str {
        match self {
            Interface::CoSimulation => "Co-Simulation",
            Interface::ModelExchange => "Model Exchange",
        }
    }

    /// Whether an instance of this interface can be in `mode` (the states of the other
    /// interface's state machine are not).
    pub fn has_mode(self, mode: Mode) -> bool {
        let cs_only = mask(&[StepComplete, StepInProgress, StepFailed, StepCanceled]);
        let me_only = mask(&[EventMode, ContinuousTimeMode]);
        let foreign = match self {
            Interface::CoSimulation => me_only,
            Interface::ModelExchange => cs_only,
        };
        mode.bit() & foreign == 0
    }
}
