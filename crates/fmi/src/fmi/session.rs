//! What an instance and a saved FMU state share besides the parameters and the model: the
//! `fmi2SetupExperiment` settings and where the run is (mode, times, termination flag).

use super::mode::Mode;

/// The settings of `fmi2SetupExperiment`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    /// Start time (s).
    pub start: f64,
    /// Stop time (s), if defined: the FMU refuses to step past it.
    pub stop: Option<f64>,
    /// Relative tolerance, if defined.
    pub tolerance: Option<f64>,
}

impl Default for Experiment {
    fn default() -> Self {
        Self {
            start: 0.0,
            stop: None,
            tolerance: None,
        }
    }
}

/// Where an instance is in its run: what both the instance and a saved FMU state hold
/// besides the parameters and the model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Session {
    /// The state-machine state.
    pub mode: Mode,
    /// The `fmi2SetupExperiment` settings.
    pub experiment: Experiment,
    /// Time (s).
    pub time: f64,
    /// `fmi2LastSuccessfulTime` (s).
    pub last_successful_time: f64,
    /// A failed step asked for termination (`fmi2Terminated`).
    pub wants_termination: bool,
}

impl Default for Session {
    fn default() -> Self {
        Self {
            mode: Mode::Instantiated,
            experiment: Experiment::default(),
            time: 0.0,
            last_successful_time: 0.0,
            wants_termination: false,
        }
    }
}
