//! The version-neutral FMI layer (Co-Simulation and Model Exchange), with its FMI 2.0 rendering:
//! a thin, model-free wrapper that turns any [`FmuModel`] into an FMU of either standard
//! ([`Standard`]; the FMI 3.0 rendering is [`crate::fmi3`]). It owns no physics and imports no
//! model; the models implement [`FmuModel`] beside their physics (the gear pair in
//! `simulation::fmu`, the drivetrain FMUs in `drivetrain::*`). The instance, state machine,
//! variables, FMU states, logging, model description (with its `ModelStructure` graph), the
//! platform table and the packer exist once and are told which standard they speak.
//!
//! - [`types`], [`signatures`]: the FMI 2.0 C types and the exported functions' types (checked
//!   against `fmi_headers/` by `build.rs`); `signatures_table.rs` holds each export's body;
//! - [`abi`], [`abi2`]: the generic bodies of the C functions both standards share (told which
//!   standard called: [`Standard`]) and those of FMI 2.0 only, exported for one model by
//!   [`export_fmi2!`](crate::export_fmi2) and [`export_fmi3!`](crate::export_fmi3) from the
//!   signature tables;
//! - [`args`]: the checked pointer arguments and the guarded call body that the FMI 2.0 and
//!   FMI 3.0 layers share; [`fpenv`]: the floating-point environment every call runs under;
//! - [`registry`]: the live instances, looked up before any memory behind a handle is read;
//! - [`instance`], [`mode`], [`session`], [`state`]: the instance state machine, the standards'
//!   table of allowed calls (with each standard's state names), what an instance and a saved
//!   state share, and FMU states with their byte form;
//! - [`logger`], [`status`]: the logger callback with its categories, status codes;
//! - [`variables`]: the types of a model's variable table (the single source of its value
//!   references, XML, get/set and validation);
//! - [`model_description`], [`docs`], [`pack`]: `modelDescription.xml` of either standard, the
//!   variable table as Markdown/HTML, and the `.fmu` packer with the platform table;
//! - [`plain_state`]: the FMU-state byte form of models whose state is plain serde data.

pub mod abi;
pub mod abi2;
mod abi_state;
pub mod args;
pub mod docs;
mod export_macro;
pub mod fpenv;
pub mod instance;
pub mod logger;
pub mod mode;
pub mod model_description;
pub mod pack;
pub mod plain_state;
pub mod registry;
pub mod session;
pub mod signatures;
mod signatures_table;
pub mod state;
pub mod status;
pub mod types;
pub use beveloid_interface::variables;

use variables::{DependencyKind, VarType, Variable};

/// The standard one rendering of the shared layer speaks: what it calls its types, what its
/// model description and archive look like.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Standard {
    /// FMI 2.0 (`src/fmi`'s exports, `modelDescription.xml` version 2.0, `binaries/linux64`).
    Fmi2,
    /// FMI 3.0 (`src/fmi3`'s exports, version 3.0, `binaries/x86_64-linux`).
    Fmi3,
}

impl Standard {
    /// "FMI 2.0" or "FMI 3.0".
    pub fn name(self) -> &'static str {
        match self {
            Self::Fmi2 => "FMI 2.0",
            Self::Fmi3 => "FMI 3.0",
        }
    }

    /// 2 or 3 (the registry's kind of an instance).
    pub fn number(self) -> u8 {
        match self {
            Self::Fmi2 => 2,
            Self::Fmi3 => 3,
        }
    }

    /// The prefix of the standard's C names: "fmi2" or "fmi3".
    pub fn prefix(self) -> &'static str {
        match self {
            Self::Fmi2 => "fmi2",
            Self::Fmi3 => "fmi3",
        }
    }

    /// The standard's name of a variable type (FMI 2.0's `Real`, FMI 3.0's `Float64`, ...): the
    /// element of the model description and the word of the messages.
    pub fn type_name(self, ty: VarType) -> &'static str {
        match (self, ty) {
            (Self::Fmi2, VarType::Real) => "Real",
            (Self::Fmi2, VarType::Integer) => "Integer",
            (Self::Fmi3, VarType::Real) => "Float64",
            (Self::Fmi3, VarType::Integer) => "Int32",
            (_, VarType::Boolean) => "Boolean",
        }
    }
}

/// The experiment an importer runs by default (`<DefaultExperiment>`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    /// Start time (s).
    pub start_time: f64,
    /// Stop time (s).
    pub stop_time: f64,
    /// Relative tolerance.
    pub tolerance: f64,
    /// Communication step size (s).
    pub step_size: f64,
}

/// Static facts about a model for its model description.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelInfo {
    /// `modelName`.
    pub model_name: &'static str,
    /// `modelIdentifier`: the shared library's file stem.
    pub model_identifier: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// `generationTool`.
    pub generation_tool: &'static str,
    /// `<DefaultExperiment>`.
    pub default_experiment: DefaultExperiment,
    /// How to wire and use the model, for `documentation/index.html`: (heading, paragraphs)
    /// in plain text.
    pub user_guide: &'static [(&'static str, &'static [&'static str])],
}

/// A model's error from [`FmuModel::do_step`]: its message may name the step function, whose
/// name the caller supplies (the layer its standard's, [`Words::do_step`](instance::Words)),
/// so that no message is rewritten.
pub trait StepFailure: std::error::Error + Send + Sync + 'static {
    /// Writes the message, naming the step function `do_step` where it names one.
    fn fmt_in(&self, do_step: &str, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result;
}

/// A [`StepFailure`]'s message naming the step function `do_step` (its `Display`).
#[derive(Debug, Clone, Copy)]
pub struct StepMessage<'a, E: ?Sized> {
    /// The error.
    pub error: &'a E,
    /// The step function's name.
    pub do_step: &'a str,
}

impl<'a, E: StepFailure + ?Sized> StepMessage<'a, E> {
    /// `error`'s message in FMI 2.0's words (`fmi2DoStep`): the `Display` of the errors whose
    /// message names the step function, outside an importer.
    pub fn fmi2(error: &'a E) -> Self {
        Self {
            error,
            do_step: Standard::Fmi2.words().do_step,
        }
    }
}

impl<E: StepFailure + ?Sized> std::fmt::Display for StepMessage<'_, E> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.error.fmt_in(self.do_step, f)
    }
}

/// Why [`FmuModel::do_step`] failed: the model's typed error (its message,
/// [`StepError::message`], is what the layer logs after the step's context) and whether
/// retrying can get past it.
#[derive(Debug)]
pub struct StepError {
    /// The model's error.
    pub error: Box<dyn std::error::Error + Send + Sync + 'static>,
    /// The step, rolled back with `fmi2SetFMUstate` and retried with a shorter communication
    /// step, can succeed (a work budget of one call was reached): `fmi2Terminated` stays false.
    /// Otherwise the failure is final (divergence, non-finite values, step-size underflow) and
    /// `fmi2Terminated` becomes true.
    pub retryable: bool,
    /// The [`StepFailure::fmt_in`] of `error`'s type.
    fmt_in: FmtIn,
}

type FmtIn = fn(
    &(dyn std::error::Error + Send + Sync + 'static),
    &str,
    &mut std::fmt::Formatter<'_>,
) -> std::fmt::Result;

/// `E`'s [`StepFailure::fmt_in`] of `error` (the `Display` of an error of another type: one put
/// into the public field after construction).
fn fmt_in<E: StepFailure>(
    error: &(dyn std::error::Error + Send + Sync + 'static),
    do_step: &str,
    f: &mut std::fmt::Formatter<'_>,
) -> std::fmt::Result {
    match error.downcast_ref::<E>() {
        Some(e) => e.fmt_in(do_step, f),
        None => std::fmt::Display::fmt(error, f),
    }
}

impl StepError {
    /// A failure that retrying cannot get past.
    pub fn fatal<E: StepFailure>(error: E) -> Self {
        Self {
            error: Box::new(error),
            retryable: false,
            fmt_in: fmt_in::<E>,
        }
    }

    /// A failure a shorter step can get past.
    pub fn retryable<E: StepFailure>(error: E) -> Self {
        Self {
            retryable: true,
            ..Self::fatal(error)
        }
    }

    /// The model's message, naming the step function `do_step`.
    pub fn message<'a>(&'a self, do_step: &'a str) -> impl std::fmt::Display + 'a {
        struct Message<'a>(&'a StepError, &'a str);
        impl std::fmt::Display for Message<'_> {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                (self.0.fmt_in)(&*self.0.error, self.1, f)
            }
        }
        Message(self, do_step)
    }
}

/// The model's message in FMI 2.0's words ([`StepError::message`] of `fmi2DoStep`): outside an
/// importer, where the model runs the way the FMI 2.0 FMU runs it.
impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.message(Standard::Fmi2.words().do_step).fmt(f)
    }
}

impl std::error::Error for StepError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.error.source()
    }
}

/// A model the FMI layer can export as a Co-Simulation and Model Exchange FMU.
///
/// The layer keeps the parameter set until `fmi2ExitInitializationMode`, reads and writes
/// parameters and inputs through the accessors of [`FmuModel::variables`] (value reference =
/// index in that table), builds the model with [`FmuModel::exit_initialization`], then steps it, reads
/// its outputs, passes input changes to [`FmuModel::set_inputs`], and saves/restores it through
/// [`FmuModel::Snapshot`]. Reset is handled by the layer (it drops the model and returns to
/// `Params::default()`).
///
/// For Model Exchange the importer owns the time and the continuous states: the layer passes
/// them in with [`FmuModel::set_time`] and [`FmuModel::set_continuous_states`] and reads
/// [`FmuModel::derivatives`] and [`FmuModel::event_indicators`] at that point;
/// [`FmuModel::do_step`] is never called. The states are those of the table's
/// [`Access::Derivative`](variables::Access::Derivative) entries, in their `index` order.
pub trait FmuModel: Sized + 'static {
    /// The parameter set (parameters and current inputs); its default gives the start values.
    type Params: Clone + Default;
    /// Every output at one instant.
    type Outputs: Clone;
    /// The whole model state as plain data.
    type Snapshot: Clone;
    /// Why the model refuses a parameter set, an input, a snapshot or states; its `Display`
    /// is the message the layer logs (after its own context, e.g. "the parameters do not give
    /// a valid model: ").
    type Error: std::error::Error + 'static;

    /// Name, identifier, description, default experiment.
    fn info() -> &'static ModelInfo;
    /// The variable table, in value-reference order.
    fn variables() -> &'static [Variable<Self::Params, Self::Outputs>];
    /// The model description's GUID: a constant read at compile time from the committed
    /// `modelDescription.xml` ([`model_description::guid_in`]; it equals
    /// [`model_description::guid_of`] while that file is current, which `tests/model_description.rs`
    /// checks); [`fmu_guid!`](crate::fmu_guid) writes this method.
    fn guid() -> &'static str;
    /// The tag of this model's instances and FMU states, checked on every FMI call:
    /// FNV-1a-64 of [`FmuModel::guid`], never 0. [`fmu_guid!`](crate::fmu_guid) makes it a
    /// constant beside the GUID (hashing the GUID on every call cost ~40 ns per `fmi2DoStep`);
    /// this default computes it.
    fn tag() -> u64 {
        model_description::tag_of::<Self>()
    }
    /// Applies the tolerance of `fmi2SetupExperiment` (FMI 3.0: `fmi3EnterInitializationMode`)
    /// to the parameters, leaving those the importer has set (`explicit(name)` is true for a
    /// variable set before initialization; in FMI 3.0 start values are set before the
    /// tolerance arrives, and they win in either order). Called when the tolerance arrives and
    /// again on the final parameters when the model is built, so that what it sets may depend
    /// on parameters set after it; it must give the same result when applied twice. Default:
    /// ignored.
    fn apply_tolerance(
        _params: &mut Self::Params,
        _tolerance: f64,
        _explicit: &dyn Fn(&str) -> bool,
    ) -> Result<(), Self::Error> {
        Ok(())
    }
    /// Validates the parameters and builds the model at `start_time`; it must not integrate
    /// past `stop_time` when given. Runs in `fmi2ExitInitializationMode` (or earlier, when an
    /// importer reads outputs in initialization mode).
    fn exit_initialization(
        params: Self::Params,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<Self, Self::Error>;
    /// Builds the model for `params` at `start_time` after a parameter change before
    /// initialization, from the model built before the change: expensive parts whose parameters
    /// did not change may be reused, the result must equal that of
    /// [`FmuModel::exit_initialization`]. Default: [`FmuModel::exit_initialization`].
    fn rebuild(
        previous: Self,
        params: Self::Params,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<Self, Self::Error> {
        drop(previous);
        Self::exit_initialization(params, start_time, stop_time)
    }
    /// The parameter set in use, with the current inputs.
    fn params(&self) -> &Self::Params;
    /// Takes the input values of `params` (which differs from [`FmuModel::params`] only there).
    fn set_inputs(&mut self, params: &Self::Params) -> Result<(), Self::Error>;
    /// A warning the model has for the importer after it was built (an inconsistent but
    /// admissible parameter set) or after [`FmuModel::set_inputs`] (logged with status
    /// `fmi2Warning`, category `logStatusWarning`); the layer takes them until none is left,
    /// each once. Default: none.
    fn take_warning(&mut self) -> Option<String> {
        None
    }
    /// The outputs at the current time.
    fn outputs(&self) -> Self::Outputs;
    /// Current time (s).
    fn time(&self) -> f64;
    /// Advances to `t_end`; on failure the model stays at its last good time ([`FmuModel::time`])
    /// and the error says whether a shorter step can succeed.
    fn do_step(&mut self, t_end: f64) -> Result<(), StepError>;
    /// A snapshot of the model.
    fn snapshot(&self) -> Self::Snapshot;
    /// Restores a snapshot into this model.
    fn restore(&mut self, snapshot: &Self::Snapshot) -> Result<(), Self::Error>;
    /// Builds a model from a snapshot.
    fn from_snapshot(snapshot: &Self::Snapshot) -> Result<Self, Self::Error>;
    /// The snapshot's byte form (versioned and checksummed).
    fn snapshot_to_bytes(snapshot: &Self::Snapshot) -> Vec<u8>;
    /// Parses [`FmuModel::snapshot_to_bytes`]; any corruption is an error.
    fn snapshot_from_bytes(bytes: &[u8]) -> Result<Self::Snapshot, Self::Error>;

    /// Model Exchange: moves the model to time `t` (s, finite) without integrating; the
    /// outputs, derivatives and event indicators are then those at `t`.
    fn set_time(&mut self, t: f64);
    /// Model Exchange: the continuous states x at the current point (length: the table's
    /// number of states, [`variables::state_count`]).
    fn continuous_states(&self, x: &mut [f64]);
    /// Model Exchange: replaces the continuous states (finite values of the right length,
    /// checked by the layer); the model may refuse values it cannot evaluate.
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), Self::Error>;
    /// Model Exchange: the derivatives dx/dt at the current time, states and inputs.
    fn derivatives(&self, dx: &mut [f64]);
    /// Model Exchange: the event indicators z at the current point (length: the table's
    /// number of [`Access::EventIndicator`](variables::Access::EventIndicator) entries); the
    /// right-hand side is smooth while none changes sign. Default: none.
    fn event_indicators(&self, _z: &mut [f64]) {}
    /// Model Exchange, event mode (`fmi2ExitInitializationMode`, `fmi2NewDiscreteStates`):
    /// re-evaluates the relations the event indicators guard. In continuous-time mode they
    /// stay frozen, so the right-hand side is smooth between events and a switch is taken once,
    /// at its event, instead of chattering. Default: nothing to update.
    fn update_discrete_states(&mut self) {}

    /// The model gives exact partial derivatives ([`FmuModel::directional_derivative`]): the
    /// model description says `providesDirectionalDerivative(s)` and
    /// `providesAdjointDerivatives`. Default: false.
    const PROVIDES_DERIVATIVES: bool = false;
    /// The directional derivative at the current point (time, states, inputs), exact to
    /// rounding (analytic or automatic differentiation, never finite differences): along the
    /// seed `dx` of the continuous states (state order) and `du` of the Real inputs (in table
    /// order), the derivative of the state derivatives is written into `d_derivatives` (state
    /// order) and that of the outputs is returned, each output's accessor reading its own
    /// derivative from it (Integer and Boolean outputs read 0). Switches (contact, sign,
    /// saturation) stay on their current branch. Default: None, not provided.
    fn directional_derivative(
        &self,
        _dx: &[f64],
        _du: &[f64],
        _d_derivatives: &mut [f64],
    ) -> Option<Self::Outputs> {
        None
    }
    /// The knowns (continuous states, inputs and `"time"`, by name) the output or state
    /// derivative called `unknown` truly depends on, with the kind of each dependency: the
    /// `dependencies` and `dependenciesKind` of `<ModelStructure>`, over every parameter set (a
    /// known whose partial derivative is zero for every parameter set is left out; `time` is
    /// listed in FMI 3.0 only, FMI 2.0 has no index for it). Default: None, the
    /// table's declaration ([`variables::Feedthrough`], [`variables::Depends`]), every kind
    /// `dependent`.
    fn dependencies(_unknown: &str) -> Option<Vec<(&'static str, DependencyKind)>> {
        None
    }
}
