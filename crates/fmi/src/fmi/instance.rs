//! One FMU instance: the Co-Simulation and Model Exchange state machines over an [`FmuModel`],
//! in safe Rust, for both standards. The C functions of [`super::abi`], [`super::abi2`] and
//! [`crate::fmi3::abi`] look their handles up in [`super::registry`], check their pointer
//! arguments and call these methods.

use super::logger::{Category, Logger, Number};
use super::mode::{Interface, Mode};
use super::registry;
pub use super::session::{Experiment, Session};
use super::state::FmuState;
use super::status::{Failure, FmiResult, Status};
use super::types::fmi2FMUstate;
use super::{FmuModel, Standard};
use crate::fmi::variables::{
    self, Access, Bounds, Causality, Rejection, Unit, ValueError, VarType, Variable,
};
use std::sync::atomic::{AtomicU64, Ordering};

/// The registry's kind of an instance of model `M` made by `standard`'s functions.
pub fn kind<M: FmuModel>(standard: Standard) -> registry::Kind {
    registry::Kind {
        standard: standard.number(),
        tag: M::tag(),
    }
}

/// When `handle`, refused by a function of FMI `standard`, is a live instance of model `M` of the
/// other standard (an `fmi2Component` given to an fmi3 function or the reverse), logs the
/// refusal through that instance's logger: the one case of a refused handle with a reachable
/// logger. The registry stores the address of the shared [`Instance`] for both standards.
///
/// # Safety
/// Called from an exported function, with no other call on that instance running (as FMI
/// requires of the importer).
pub unsafe fn report_other_standard<M: FmuModel>(
    handle: *const std::ffi::c_void,
    standard: Standard,
    function: &str,
) {
    let other = match standard {
        Standard::Fmi2 => Standard::Fmi3,
        Standard::Fmi3 => Standard::Fmi2,
    };
    let Some(address) = registry::lookup(handle, kind::<M>(other)) else {
        return;
    };
    let inst = &*(address as *const Instance<M>);
    let instantiate = match other {
        Standard::Fmi2 => "fmi2Instantiate",
        Standard::Fmi3 => "an fmi3Instantiate function",
    };
    let message = format!(
        "this is an {} instance of this FMU (made by {instantiate}), not an instance of the \
         {} function called",
        other.name(),
        standard.name()
    );
    inst.report(function, &Failure::error(message));
}

/// Source of FMU-state handles in this library: every handle handed out is new, never reused
/// (a plain atomic, no heap: nothing is left behind at `dlclose`).
static NEXT_STATE: AtomicU64 = AtomicU64::new(1);

/// Bits of a state handle that count states (the others carry the model tag).
const STATE_COUNTER_BITS: u32 = 40;

/// A new FMU-state handle of model `M`: a counter that never repeats in the upper bits of the
/// model's tag. It is an opaque token, never dereferenced: the instance looks it up in its own
/// list, so a stale handle whose state was freed stays invalid even when the memory is reused,
/// and a handle of another instance or of a sibling FMU is not found. (On 32-bit targets only the
/// counter's low bits remain, still unique for 2³² states.)
fn new_state_handle<M: FmuModel>() -> usize {
    let n = NEXT_STATE.fetch_add(1, Ordering::Relaxed) & ((1 << STATE_COUNTER_BITS) - 1);
    let tag = M::tag() >> STATE_COUNTER_BITS << STATE_COUNTER_BITS;
    (tag | n.max(1)) as usize
}

/// Communication points may differ from the instance's time by this fraction of the
/// communication step size (masters compute t + h in floating point), or by
/// [`TIME_TOLERANCE_FLOOR`] when that is larger: a skipped or repeated step is always refused,
/// at any t.
pub const TIME_TOLERANCE: f64 = 1e-6;

/// The absolute floor of the time tolerance (s); it is raised to 8 units in the last place of t
/// where t is so large that its own rounding is coarser.
pub const TIME_TOLERANCE_FLOOR: f64 = 1e-12;

/// Spacing of the f64 values at `t` (one unit in the last place), 0 for non-finite `t`.
pub fn ulp(t: f64) -> f64 {
    let a = t.abs();
    if !a.is_finite() {
        return 0.0;
    }
    f64::from_bits(a.to_bits() + 1) - a
}

/// How far a communication point may be from the FMU's time `now` for a step of `h` (s):
/// max([`TIME_TOLERANCE`]·h, [`TIME_TOLERANCE_FLOOR`], 8 ulp(|t|, |now|)).
pub fn time_tolerance(h: f64, t: f64, now: f64) -> f64 {
    (TIME_TOLERANCE * h)
        .max(TIME_TOLERANCE_FLOOR)
        .max(8.0 * ulp(t.abs().max(now.abs())))
}

/// The tolerance of `fmi2SetupExperiment` (`fmi3EnterInitializationMode`) must be in
/// (0, ∞); refused as a variable's value is ("tolerance = 0: out of range, allowed (0, inf)").
pub fn check_tolerance(tolerance: f64) -> Result<(), ValueError> {
    let bounds = Bounds {
        min: 0.0,
        max: f64::INFINITY,
        min_open: true,
        max_open: true,
    };
    let unit = Unit::One;
    let reason = match tolerance.is_finite() {
        false => Rejection::NotFinite { bounds, unit },
        true if !bounds.contains(tolerance) => Rejection::OutOfRange { bounds, unit },
        true => return Ok(()),
    };
    Err(ValueError {
        name: "tolerance".into(),
        value: tolerance,
        reason,
    })
}

/// The words of one standard in the shared instance's messages ([`Standard::words`]): each
/// importer reads its own standard's functions, types and states.
#[derive(Debug)]
pub struct Words {
    /// The standard (it names the variable types and states).
    pub standard: Standard,
    /// The function that sets start, stop time and tolerance.
    pub setup_experiment: &'static str,
    /// The function that leaves initialization mode.
    pub exit_initialization: &'static str,
    /// The step function.
    pub do_step: &'static str,
    /// The function that restores an FMU state.
    pub set_state: &'static str,
    /// What tells the importer that retrying a discarded step cannot help.
    pub terminated: &'static str,
    /// The continuous-state array argument, with its brackets.
    pub states: &'static str,
    /// An element of it, without them (the `x` of `x[0]`).
    pub state: &'static str,
    /// The state-derivative array argument, with its brackets.
    pub derivatives: &'static str,
    /// The nominals array argument of `…GetNominalsOfContinuousStates`.
    pub nominals: &'static str,
    /// The event-indicator array argument, with its brackets.
    pub event_indicators: &'static str,
    /// Where the model description gives the number of continuous states.
    pub state_count: &'static str,
    /// Where the model description gives the number of event indicators.
    pub indicator_count: &'static str,
}

impl Standard {
    /// The standard's words in the shared instance's messages.
    pub fn words(self) -> &'static Words {
        match self {
            Standard::Fmi2 => &Words {
                standard: Standard::Fmi2,
                setup_experiment: "fmi2SetupExperiment",
                exit_initialization: "fmi2ExitInitializationMode",
                do_step: "fmi2DoStep",
                set_state: "fmi2SetFMUstate",
                terminated: "fmi2Terminated",
                states: "x[]",
                state: "x",
                derivatives: "derivatives[]",
                nominals: "x_nominal[]",
                event_indicators: "eventIndicators[]",
                state_count: "numberOfContinuousStates: the <Derivatives> of the model description",
                indicator_count: "numberOfEventIndicators",
            },
            Standard::Fmi3 => &Words {
                standard: Standard::Fmi3,
                setup_experiment: "fmi3EnterInitializationMode",
                exit_initialization: "fmi3ExitInitializationMode",
                do_step: "fmi3DoStep",
                set_state: "fmi3SetFMUState",
                terminated: "terminateSimulation",
                states: "continuousStates[]",
                state: "continuousStates",
                derivatives: "derivatives[]",
                nominals: "nominals[]",
                event_indicators: "eventIndicators[]",
                state_count: "the <ContinuousStateDerivative> elements of the model description",
                indicator_count: "the <EventIndicator> elements of the model description",
            },
        }
    }
}

/// A Model Exchange array whose length must be the model's; the standard's [`Words`] name it
/// and where the model description gives its length.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Array {
    /// The continuous states x.
    States,
    /// Their derivatives dx/dt.
    Derivatives,
    /// The states' nominal magnitudes.
    Nominals,
    /// The event indicators z.
    EventIndicators,
}

impl Words {
    /// The argument that passes `array`, with its brackets.
    pub fn array(&self, array: Array) -> &'static str {
        match array {
            Array::States => self.states,
            Array::Derivatives => self.derivatives,
            Array::Nominals => self.nominals,
            Array::EventIndicators => self.event_indicators,
        }
    }

    /// Where the model description gives the length of `array`.
    pub fn length_source(&self, array: Array) -> &'static str {
        match array {
            Array::EventIndicators => self.indicator_count,
            _ => self.state_count,
        }
    }
}

/// An FMU instance. The importer holds a handle of the registry ([`super::registry`]), never its
/// address.
pub struct Instance<M: FmuModel> {
    /// The instance name given to `fmi2Instantiate`.
    pub name: String,
    /// The logger.
    pub logger: Logger,
    interface: Interface,
    session: Session,
    params: M::Params,
    model: Option<M>,
    /// The model built before the last parameter change (before initialization), for
    /// [`FmuModel::rebuild`].
    previous: Option<M>,
    outputs: Option<M::Outputs>,
    /// FMU states handed out: handle and state.
    states: Vec<(usize, Box<FmuState<M>>)>,
    /// The standard's words in messages.
    words: &'static Words,
    /// The value references classified for the partial derivatives (built on first use).
    partials: Option<Box<PartialIndex<M::Outputs>>>,
    /// The value references the importer set before initialization (since instantiation or
    /// reset): the experiment's tolerance does not override them ([`FmuModel::apply_tolerance`]).
    explicitly_set: Vec<u32>,
    /// The model's number of continuous states and of event indicators, counted once from its
    /// variable table (the Model Exchange calls check every array's length against them).
    counts: (usize, usize),
}

type Var<M> = Variable<<M as FmuModel>::Params, <M as FmuModel>::Outputs>;

impl<M: FmuModel> Instance<M> {
    /// A freshly instantiated instance of `interface` with the default parameters.
    pub fn new(name: &str, logger: Logger, interface: Interface) -> Self {
        Self {
            name: name.to_string(),
            logger,
            interface,
            session: Session::default(),
            params: M::Params::default(),
            model: None,
            previous: None,
            outputs: None,
            states: Vec::new(),
            words: Standard::Fmi2.words(),
            partials: None,
            explicitly_set: Vec::new(),
            counts: (
                variables::state_count(M::variables()),
                variables::event_indicator_count(M::variables()),
            ),
        }
    }

    /// The length of `array` for this model: one per continuous state or per event indicator.
    pub fn length(&self, array: Array) -> usize {
        match array {
            Array::EventIndicators => self.counts.1,
            _ => self.counts.0,
        }
    }

    /// Makes the instance speak `standard`'s words in its messages (FMI 2.0's by default).
    pub fn set_standard(&mut self, standard: Standard) {
        self.words = standard.words();
    }

    /// Current state.
    pub fn mode(&self) -> Mode {
        self.session.mode
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.session.time
    }

    /// The interface the instance was instantiated for.
    pub fn interface(&self) -> Interface {
        self.interface
    }

    /// Refuses a function of the other interface (`function` names it in the message).
    pub fn require(&self, interface: Interface) -> FmiResult<()> {
        if self.interface == interface {
            return Ok(());
        }
        Err(Failure::error(format!(
            "a {} function, but this instance was instantiated for {}",
            interface.name(),
            self.interface.name()
        )))
    }

    /// Enters the `error` state (after an internal failure).
    pub fn enter_error_mode(&mut self) {
        self.session.mode = Mode::Error;
    }

    /// Refuses the call unless the current state is in `allowed` (a mask of [`super::mode`]).
    pub fn check_mode(&self, allowed: u16) -> FmiResult<()> {
        if allowed & self.session.mode.bit() != 0 {
            return Ok(());
        }
        Err(Failure::error(format!(
            "illegal call sequence: not allowed in state {} (allowed in: {})",
            self.session.mode.name_in(self.words.standard),
            Mode::describe_in(allowed, self.words.standard)
        )))
    }

    /// Logs a failed call, prefixed with the function name.
    pub fn report(&self, function: &str, failure: &Failure) {
        let category = Category::of_status(failure.status);
        self.logger.log(
            failure.status,
            category,
            &format!("{function}: {}", failure.message),
        );
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> FmiResult {
        if !start.is_finite() {
            return Err(Failure::error(format!(
                "startTime = {} must be finite",
                Number(start)
            )));
        }
        if let Some(stop) = stop {
            if !stop.is_finite() || stop < start {
                return Err(Failure::error(format!(
                    "stopTime = {} must be finite and not before startTime = {}",
                    Number(stop),
                    Number(start)
                )));
            }
        }
        if let Some(tol) = tolerance {
            check_tolerance(tol).map_err(Failure::error)?;
            self.apply_tolerance(tol)?;
            self.keep_previous_model();
        }
        self.session.experiment = Experiment {
            start,
            stop,
            tolerance,
        };
        self.session.time = start;
        Ok(Status::Ok)
    }

    /// Applies the experiment's tolerance to the parameters ([`FmuModel::apply_tolerance`]),
    /// leaving those the importer set.
    fn apply_tolerance(&mut self, tol: f64) -> FmiResult<()> {
        let set = &self.explicitly_set;
        let explicit = |name: &str| {
            set.iter().any(|&vr| {
                M::variables()
                    .get(vr as usize)
                    .is_some_and(|v| v.name == name)
            })
        };
        M::apply_tolerance(&mut self.params, tol, &explicit)
            .map_err(|e| Failure::error(format!("tolerance = {tol} rejected: {e}")))
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> FmiResult {
        self.session.mode = Mode::InitializationMode;
        self.session.time = self.session.experiment.start;
        self.logger.event(|| "entered initializationMode".into());
        Ok(Status::Ok)
    }

    /// `fmi2ExitInitializationMode`: builds the model (a parameter error keeps the instance in
    /// initialization mode so that the parameters can be corrected).
    pub fn exit_initialization_mode(&mut self) -> FmiResult {
        let exchange = self.interface == Interface::ModelExchange;
        let model = self.ensure_model()?;
        if exchange {
            model.update_discrete_states();
        }
        self.session.mode = match self.interface {
            Interface::CoSimulation => Mode::StepComplete,
            Interface::ModelExchange => Mode::EventMode,
        };
        self.session.time = self.session.experiment.start;
        self.session.last_successful_time = self.session.time;
        self.logger.event(|| {
            format!(
                "initialized at t = {} s, now in {}",
                Number(self.session.time),
                self.session.mode.name_in(self.words.standard)
            )
        });
        Ok(Status::Ok)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> FmiResult {
        self.session.mode = Mode::Terminated;
        self.logger
            .event(|| format!("terminated at t = {} s", Number(self.session.time)));
        Ok(Status::Ok)
    }

    /// `fmi2Reset`: back to the state after `fmi2Instantiate`, with the default values (the
    /// debug-logging settings and the saved FMU states are kept).
    pub fn reset(&mut self) -> FmiResult {
        self.session.mode = Mode::Instantiated;
        self.params = M::Params::default();
        self.explicitly_set.clear();
        self.model = None;
        self.previous = None;
        self.outputs = None;
        self.session.experiment = Experiment::default();
        self.session.time = 0.0;
        self.session.last_successful_time = 0.0;
        self.session.wants_termination = false;
        self.logger.event(|| "reset to instantiated".into());
        Ok(Status::Ok)
    }

    /// The model, if built: e.g. to inspect it in tests.
    pub fn model(&self) -> Option<&M> {
        self.model.as_ref()
    }

    /// The parameters changed before initialization: the model is out of date, but kept for
    /// [`FmuModel::rebuild`].
    fn keep_previous_model(&mut self) {
        if let Some(model) = self.model.take() {
            self.previous = Some(model);
        }
    }

    fn ensure_model(&mut self) -> FmiResult<&mut M> {
        if self.model.is_none() {
            // Again on the final parameters: what the tolerance sets may depend on parameters
            // set after it (in initialization mode).
            if let Some(tol) = self.session.experiment.tolerance {
                self.apply_tolerance(tol)?;
            }
            let (params, start, stop) = (
                self.params.clone(),
                self.session.experiment.start,
                self.session.experiment.stop,
            );
            let mut model = match self.previous.take() {
                Some(previous) => M::rebuild(previous, params, start, stop),
                None => M::exit_initialization(params, start, stop),
            }
            .map_err(|e| {
                Failure::error(format!("the parameters do not give a valid model: {e}"))
            })?;
            while let Some(warning) = model.take_warning() {
                self.logger
                    .log(Status::Warning, Category::StatusWarning, &warning);
            }
            self.model = Some(model);
            self.outputs = None;
        }
        match self.model.as_mut() {
            Some(m) => Ok(m),
            None => Err(Failure::error("model not built")),
        }
    }

    fn variable(&self, vr: u32, ty: VarType) -> FmiResult<&'static Var<M>> {
        let vars = M::variables();
        let var = vars.get(vr as usize).ok_or_else(|| {
            Failure::error(format!(
                "unknown value reference {vr} (this FMU has 0 to {})",
                vars.len().saturating_sub(1)
            ))
        })?;
        if var.ty != ty {
            return Err(Failure::error(format!(
                "value reference {vr} is {} of type {}, not {}",
                var.name,
                self.words.standard.type_name(var.ty),
                self.words.standard.type_name(ty)
            )));
        }
        Ok(var)
    }

    /// Reads variables of type `ty`; `write(i, value)` receives the i-th value.
    pub fn get(
        &mut self,
        ty: VarType,
        vrs: &[u32],
        mut write: impl FnMut(usize, f64),
    ) -> FmiResult<()> {
        let mut vars = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            vars.push(self.variable(vr, ty)?);
        }
        let computed =
            |v: &&Var<M>| !matches!(v.access, Access::Param { .. } | Access::Calculated { .. });
        if vars.iter().any(computed) && self.model.is_none() {
            match self.session.mode {
                Mode::InitializationMode => {
                    self.ensure_model()?;
                }
                mode => {
                    return Err(Failure::error(format!(
                        "computed variables are not available in state {} before \
                         initialization",
                        mode.name_in(self.words.standard)
                    )))
                }
            }
        }
        let any = |f: fn(&Access<M::Params, M::Outputs>) -> bool| vars.iter().any(|v| f(&v.access));
        let model = self.model.as_ref();
        if self.outputs.is_none() && any(|a| matches!(a, Access::Output { .. })) {
            self.outputs = model.map(|m| m.outputs());
        }
        let mut states = Vec::new();
        let mut derivatives = Vec::new();
        let mut indicators = Vec::new();
        if let Some(m) = model {
            if any(|a| matches!(a, Access::State { .. })) {
                states = vec![0.0; self.length(Array::States)];
                m.continuous_states(&mut states);
            }
            if any(|a| matches!(a, Access::Derivative { .. })) {
                derivatives = vec![0.0; self.length(Array::Derivatives)];
                m.derivatives(&mut derivatives);
            }
            if any(|a| matches!(a, Access::EventIndicator { .. })) {
                indicators = vec![0.0; self.length(Array::EventIndicators)];
                m.event_indicators(&mut indicators);
            }
        }
        let params = model.map_or(&self.params, |m| m.params());
        let missing = || Failure::error("the model has no such value");
        for (i, var) in vars.iter().enumerate() {
            let value = match var.access {
                Access::Param { get, .. } | Access::Calculated { get } => get(params),
                Access::Output { get, .. } => get(self.outputs.as_ref().ok_or_else(missing)?),
                Access::State { index } => *states.get(index).ok_or_else(missing)?,
                Access::Derivative { index, .. } => *derivatives.get(index).ok_or_else(missing)?,
                Access::EventIndicator { index } => *indicators.get(index).ok_or_else(missing)?,
            };
            write(i, value);
        }
        Ok(())
    }

    /// Writes variables of type `ty`: all values are checked first, then all are applied.
    /// Before initialization parameters and inputs can be set; afterwards inputs only.
    pub fn set(&mut self, ty: VarType, vrs: &[u32], values: &[f64]) -> FmiResult<()> {
        let before_init = matches!(
            self.session.mode,
            Mode::Instantiated | Mode::InitializationMode
        );
        let mut writes = Vec::with_capacity(vrs.len());
        for (&vr, &value) in vrs.iter().zip(values) {
            let var = self.variable(vr, ty)?;
            let check = |v: f64| var.check(v).map_err(|e| Failure::error(e.to_string()));
            let Access::Param { set, .. } = var.access else {
                check(value)?;
                return Err(Failure::error(format!("{} cannot be set", var.name)));
            };
            if !before_init && var.causality == Causality::Parameter {
                return Err(Failure::error(format!(
                    "{} = {value}: {} is a fixed parameter, it can be set only before {}",
                    var.name, var.name, self.words.exit_initialization
                )));
            }
            check(value)?;
            writes.push((set, value));
        }
        if writes.is_empty() {
            return Ok(());
        }
        self.outputs = None;
        if before_init {
            for (set, value) in writes {
                set(&mut self.params, value);
            }
            for &vr in vrs {
                if !self.explicitly_set.contains(&vr) {
                    self.explicitly_set.push(vr);
                }
            }
            // What the experiment's tolerance set follows the parameters it depends on, so
            // that a get shows the value the model will use; a refusal is reported when the
            // model is built (`ensure_model` applies it again), not by this set.
            if let Some(tol) = self.session.experiment.tolerance {
                let _ = self.apply_tolerance(tol);
            }
            self.keep_previous_model();
            return Ok(());
        }
        let model = self
            .model
            .as_mut()
            .ok_or_else(|| Failure::error("no model to set inputs on"))?;
        let mut params = model.params().clone();
        for (set, value) in writes {
            set(&mut params, value);
        }
        model.set_inputs(&params).map_err(Failure::error)?;
        while let Some(warning) = model.take_warning() {
            self.logger
                .log(Status::Warning, Category::StatusWarning, &warning);
        }
        Ok(())
    }

    /// `fmi2DoStep`: from `t` (which must be the instance's time) to `t + h`. A solver failure
    /// is `fmi2Discard`: the instance stays at the last good time, in stepFailed, and asks to be
    /// terminated (or rolled back with `fmi2SetFMUstate`).
    pub fn do_step(&mut self, t: f64, h: f64) -> FmiResult {
        if !t.is_finite() {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {t} must be finite"
            )));
        }
        if !(h > 0.0 && h.is_finite()) {
            return Err(Failure::error(format!(
                "communicationStepSize = {h} must be positive and finite"
            )));
        }
        let tol = time_tolerance(h, t, self.session.time);
        if (t - self.session.time).abs() > tol {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {} s differs from the FMU's time {} s by more \
                 than the tolerance {tol:e} s",
                Number(t),
                Number(self.session.time)
            )));
        }
        let mut t_end = (t + h).max(self.session.time);
        if t_end <= self.session.time {
            return Err(self.refuse_step(format!(
                "the step from {} s by communicationStepSize = {h:e} s cannot change the time: \
                 it is below the resolution of t (the spacing of doubles there is {:e} s); \
                 {} is now true: a shorter step cannot advance either (terminate, or roll back \
                 with {} and take a longer step)",
                Number(t),
                ulp(self.session.time),
                self.words.terminated,
                self.words.set_state
            )));
        }
        if let Some(stop) = self.session.experiment.stop {
            if t_end - stop > time_tolerance(h, t_end, stop) {
                return Err(Failure::error(format!(
                    "the step to t = {t_end} s ends after stopTime = {stop} s of {}",
                    self.words.setup_experiment
                )));
            }
            t_end = t_end.min(stop).max(self.session.time);
        }
        let model = self
            .model
            .as_mut()
            .ok_or_else(|| Failure::error("no model to step"))?;
        self.outputs = None;
        match model.do_step(t_end) {
            Ok(()) => {
                self.session.time = t_end;
                self.session.last_successful_time = t_end;
                Ok(Status::Ok)
            }
            Err(e) => {
                self.session.time = model.time();
                self.session.last_successful_time = self.session.time;
                self.session.wants_termination = !e.retryable;
                self.session.mode = Mode::StepFailed;
                let w = self.words;
                let next = match self.session.wants_termination {
                    true => format!(
                        "{} is now true: retrying cannot get past this point (terminate, or \
                         roll back with {})",
                        w.terminated, w.set_state
                    ),
                    false => format!(
                        "{} stays false: roll back with {} and retry with a shorter \
                         communication step",
                        w.terminated, w.set_state
                    ),
                };
                Err(Failure::discard(format!(
                    "the step from {} s to {} s failed at t = {} s: {}; {next}",
                    Number(t),
                    Number(t_end),
                    Number(self.session.time),
                    e.message(w.do_step)
                )))
            }
        }
    }

    /// A step refused before it starts with `fmi2Discard`: the instance stays at its time, in
    /// stepFailed, and asks to be terminated.
    fn refuse_step(&mut self, message: String) -> Failure {
        self.session.last_successful_time = self.session.time;
        self.session.wants_termination = true;
        self.session.mode = Mode::StepFailed;
        Failure::discard(message)
    }

    /// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
    pub fn last_successful_time(&self) -> f64 {
        self.session.last_successful_time
    }

    /// `fmi2GetBooleanStatus`: `fmi2Terminated`.
    pub fn wants_termination(&self) -> bool {
        self.session.wants_termination || self.session.mode == Mode::Terminated
    }

    /// A copy of the whole instance state.
    pub fn save_state(&self) -> FmuState<M> {
        FmuState::new(
            self.session,
            self.params.clone(),
            self.model.as_ref().map(|m| m.snapshot()),
        )
    }

    /// Restores a saved state (all or nothing); a state of the other interface's state machine
    /// (saved by an instance instantiated for the other interface) is refused.
    pub fn restore_state(&mut self, state: &FmuState<M>) -> FmiResult<()> {
        let mode_name = |mode: Mode| mode.name_in(self.words.standard);
        if state.session.mode == Mode::Error {
            return Err(Failure::error(format!(
                "the FMU state was saved in state {} (after an internal error): restored, the \
                 instance could not go on; restore a state saved before the error, or reset",
                mode_name(Mode::Error)
            )));
        }
        if !self.interface.has_mode(state.session.mode) {
            return Err(Failure::error(format!(
                "the FMU state was saved in state {} of {}, this instance is a {} instance",
                mode_name(state.session.mode),
                match self.interface {
                    Interface::CoSimulation => Interface::ModelExchange.name(),
                    Interface::ModelExchange => Interface::CoSimulation.name(),
                },
                self.interface.name()
            )));
        }
        match (&state.model, self.model.as_mut()) {
            (Some(snap), Some(model)) => model.restore(snap).map_err(Failure::error)?,
            (Some(snap), None) => {
                self.model = Some(M::from_snapshot(snap).map_err(Failure::error)?)
            }
            (None, _) => self.model = None,
        }
        self.session = state.session;
        self.params = state.params.clone();
        self.outputs = None;
        self.logger.event(|| {
            format!(
                "FMU state restored: {} at t = {} s",
                mode_name(self.session.mode),
                Number(self.session.time)
            )
        });
        Ok(())
    }

    /// Takes ownership of a state handed out to the importer; returns its new handle.
    pub fn register_state(&mut self, state: FmuState<M>) -> fmi2FMUstate {
        let handle = new_state_handle::<M>();
        self.states.push((handle, Box::new(state)));
        handle as fmi2FMUstate
    }

    /// Where the live state behind `handle` is in the instance's list, or the refusal: it is
    /// no FMU state of this instance (`slot`: the handle was read from `*FMUstate`).
    fn state_at(&self, handle: fmi2FMUstate, slot: bool) -> FmiResult<usize> {
        let h = handle as usize;
        let position = self.states.iter().position(|s| s.0 == h);
        position.ok_or_else(|| {
            Failure::error(match slot {
                true => format!("*FMUstate = {handle:p} is not an FMU state of this instance"),
                false => format!(
                    "FMUstate {handle:p} is not an FMU state of this instance (NULL, foreign or \
                     freed)"
                ),
            })
        })
    }

    /// The live state of this instance behind `handle`.
    pub fn state(&self, handle: fmi2FMUstate) -> FmiResult<&FmuState<M>> {
        Ok(&self.states[self.state_at(handle, false)?].1)
    }

    /// Overwrites the live state behind `*FMUstate` (`handle`) with `state`.
    pub fn replace_state(&mut self, handle: fmi2FMUstate, state: FmuState<M>) -> FmiResult<()> {
        let i = self.state_at(handle, true)?;
        *self.states[i].1 = state;
        Ok(())
    }

    /// Restores the live state behind `handle` ([`Instance::restore_state`]).
    pub fn restore_handle(&mut self, handle: fmi2FMUstate) -> FmiResult<()> {
        let i = self.state_at(handle, false)?;
        let states = std::mem::take(&mut self.states);
        let result = self.restore_state(&states[i].1);
        self.states = states;
        result
    }

    /// Frees the live state behind `*FMUstate` (`handle`).
    pub fn free_state(&mut self, handle: fmi2FMUstate) -> FmiResult<()> {
        let i = self.state_at(handle, true)?;
        self.states.swap_remove(i);
        Ok(())
    }

    /// The built model, for the Model Exchange calls (built at `fmi2ExitInitializationMode`, or
    /// on demand in initialization mode).
    fn exchange_model(&mut self) -> FmiResult<&mut M> {
        self.require(Interface::ModelExchange)?;
        self.ensure_model()
    }

    /// The length `n` given for `array` must be the model's.
    fn check_length(&self, array: Array, n: usize) -> FmiResult<()> {
        let expected = self.length(array);
        if n == expected {
            return Ok(());
        }
        Err(Failure::error(format!(
            "{} has length {n}, this FMU has {expected} ({})",
            self.words.array(array),
            self.words.length_source(array)
        )))
    }

    /// `fmi2EnterEventMode`.
    pub fn enter_event_mode(&mut self) -> FmiResult {
        self.require(Interface::ModelExchange)?;
        self.session.mode = Mode::EventMode;
        self.logger
            .event(|| format!("entered eventMode at t = {} s", Number(self.session.time)));
        Ok(Status::Ok)
    }

    /// `fmi2NewDiscreteStates`: the model re-evaluates its switches
    /// ([`FmuModel::update_discrete_states`]); they depend on the continuous states only and
    /// there are no time events, so the event iteration converges at once (every flag false,
    /// no next event time).
    pub fn new_discrete_states(&mut self) -> FmiResult<EventInfo> {
        self.exchange_model()?.update_discrete_states();
        self.outputs = None;
        Ok(EventInfo::default())
    }

    /// `fmi2EnterContinuousTimeMode`.
    pub fn enter_continuous_time_mode(&mut self) -> FmiResult {
        self.require(Interface::ModelExchange)?;
        self.session.mode = Mode::ContinuousTimeMode;
        Ok(Status::Ok)
    }

    /// `fmi2CompletedIntegratorStep`: no step events, never asks to terminate; the states
    /// must be finite.
    pub fn completed_integrator_step(&mut self) -> FmiResult<EventInfo> {
        self.require(Interface::ModelExchange)?;
        self.session.last_successful_time = self.session.time;
        Ok(EventInfo::default())
    }

    /// `fmi2SetTime`: a finite time, not before the start time. A time after the stop time is
    /// accepted: variable-step solvers (CVode through fmpy) evaluate the right-hand side beyond
    /// the end of the interval and interpolate back.
    pub fn set_time(&mut self, t: f64) -> FmiResult {
        if !t.is_finite() || t < self.session.experiment.start {
            return Err(Failure::error(format!(
                "time = {t} must be finite and not before the start time {} s",
                self.session.experiment.start
            )));
        }
        self.exchange_model()?.set_time(t);
        self.session.time = t;
        self.outputs = None;
        Ok(Status::Ok)
    }

    /// The Model Exchange model, for `array` of `n` values, which must be its length.
    fn exchange_states(&mut self, array: Array, n: usize) -> FmiResult<&mut M> {
        self.check_length(array, n)?;
        self.exchange_model()
    }

    /// `fmi2SetContinuousStates`: `x` must have the model's length and be finite.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> FmiResult {
        self.check_length(Array::States, x.len())?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(Failure::error(format!(
                "{}[{i}] = {} ({}) is not finite",
                self.words.state,
                x[i],
                state_name::<M>(i)
            )));
        }
        self.exchange_model()?
            .set_continuous_states(x)
            .map_err(Failure::error)?;
        self.outputs = None;
        Ok(Status::Ok)
    }

    /// `fmi2GetContinuousStates`.
    pub fn continuous_states(&mut self, x: &mut [f64]) -> FmiResult {
        self.exchange_states(Array::States, x.len())?
            .continuous_states(x);
        Ok(Status::Ok)
    }

    /// `fmi2GetDerivatives`.
    pub fn derivatives(&mut self, dx: &mut [f64]) -> FmiResult {
        self.exchange_states(Array::Derivatives, dx.len())?
            .derivatives(dx);
        if let Some(i) = dx.iter().position(|v| !v.is_finite()) {
            // The states are finite (checked when set): they overflow the model. Discard, as
            // the standards suggest: the importer may retry from a smaller step.
            return Err(Failure::discard(format!(
                "the derivative of {} is {} at t = {} s: the states are outside the model's \
                 range (retry with a smaller step)",
                state_name::<M>(i),
                dx[i],
                Number(self.session.time)
            )));
        }
        Ok(Status::Ok)
    }

    /// `fmi2GetEventIndicators`.
    pub fn event_indicators(&mut self, z: &mut [f64]) -> FmiResult {
        self.check_length(Array::EventIndicators, z.len())?;
        self.exchange_model()?.event_indicators(z);
        Ok(Status::Ok)
    }

    /// `fmi2GetNominalsOfContinuousStates`: the table's nominal values (also the `nominal`
    /// attributes of the model description), in initialization mode and after it.
    pub fn nominals(&mut self, nominals: &mut [f64]) -> FmiResult {
        self.require(Interface::ModelExchange)?;
        self.check_length(Array::Nominals, nominals.len())?;
        let table = variables::state_nominals(M::variables());
        nominals.copy_from_slice(&table);
        Ok(Status::Ok)
    }
}

/// Which partial derivatives `fmi2GetDirectionalDerivative`, `fmi3GetDirectionalDerivative`
/// and `fmi3GetAdjointDerivative` compute: J·seed over the knowns, or seedᵀ·J over the
/// unknowns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Derivative {
    /// Forward: `sensitivity[i] = Σ_j ∂unknown_i/∂known_j · seed[j]`.
    Directional,
    /// Reverse: `sensitivity[j] = Σ_i seed[i] · ∂unknown_i/∂known_j`.
    Adjoint,
}

/// One unknown of a partial derivative: a state derivative (by state index) or a Real output.
enum Unknown<O> {
    Derivative(usize),
    Output(fn(&O) -> f64),
}

impl<O> Clone for Unknown<O> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<O> Copy for Unknown<O> {}

/// Every value reference of a model classified for the partial derivatives of one interface,
/// with the numbers of states and Real inputs: the per-call lookups are then indexing.
struct PartialIndex<O> {
    /// By value reference: the unknown it is, if any.
    unknowns: Vec<Option<Unknown<O>>>,
    /// By value reference: the known it is, if any.
    knowns: Vec<Option<Known>>,
    n_states: usize,
    n_inputs: usize,
    /// Work buffers of one call, kept for the next: its unknowns and knowns, the seeds of the
    /// states and inputs, the state derivatives' derivatives, the unknowns' derivatives.
    rows: Vec<Unknown<O>>,
    columns: Vec<Known>,
    dx: Vec<f64>,
    du: Vec<f64>,
    d_derivatives: Vec<f64>,
    column: Vec<f64>,
}

/// One known of a partial derivative: a continuous state or a Real input (by state or input
/// index).
#[derive(Debug, Clone, Copy)]
enum Known {
    State(usize),
    Input(usize),
}

impl<M: FmuModel> Instance<M> {
    /// The variable behind value reference `vr` of the partial derivatives' `role` ("unknowns"
    /// or "knowns"), or an error naming the valid range. FMI 3.0's `time` (one past the table)
    /// is a variable, listed among the dependencies where the unknowns depend on it, but the
    /// model's derivatives are along the states and inputs only.
    fn partial_variable(&self, vr: u32, role: &str) -> FmiResult<&'static Var<M>> {
        let vars = M::variables();
        if self.words.standard == Standard::Fmi3 && vr as usize == vars.len() {
            return Err(Failure::error(format!(
                "value reference {vr} is time, the independent variable: the partial derivatives \
                 are not provided with respect to it, nor of it"
            )));
        }
        vars.get(vr as usize).ok_or_else(|| {
            Failure::error(format!(
                "unknown value reference {vr} among the {role} (this FMU has 0 to {})",
                vars.len().saturating_sub(1)
            ))
        })
    }

    /// The unknown behind value reference `vr`: a state derivative (Model Exchange) or a Real
    /// output.
    fn unknown(&self, vr: u32) -> FmiResult<Unknown<M::Outputs>> {
        let var = self.partial_variable(vr, "unknowns")?;
        let exchange = self.interface == Interface::ModelExchange;
        match var.access {
            Access::Output { get, .. } if var.ty == VarType::Real => Ok(Unknown::Output(get)),
            Access::Derivative { index, .. } if exchange => Ok(Unknown::Derivative(index)),
            _ => Err(self.not_partial(vr, var, "an unknown", "outputs", "state derivatives")),
        }
    }

    /// The refusal of `var` as `role` of the partial derivatives, which are the Real `of` (and
    /// in Model Exchange the `states`).
    fn not_partial(&self, vr: u32, var: &Var<M>, role: &str, of: &str, states: &str) -> Failure {
        let exchange = self.interface == Interface::ModelExchange;
        Failure::error(format!(
            "value reference {vr} ({}) is not {role} of the partial derivatives: those are the \
             {} {of}{}",
            var.name,
            self.words.standard.type_name(VarType::Real),
            match exchange {
                true => format!(" and the {states}"),
                false => " (in Co-Simulation)".into(),
            }
        ))
    }

    /// The known behind value reference `vr`: a continuous state (Model Exchange) or a Real
    /// input.
    fn known(&self, vr: u32) -> FmiResult<Known> {
        let vars = M::variables();
        let var = self.partial_variable(vr, "knowns")?;
        let exchange = self.interface == Interface::ModelExchange;
        let state = vars.iter().find_map(|v| match v.access {
            Access::Derivative { index, of, .. } if of == var.name => Some(index),
            _ => None,
        });
        if let (Some(index), true) = (state, exchange) {
            return Ok(Known::State(index));
        }
        if var.causality == Causality::Input && var.ty == VarType::Real {
            let index = vars[..vr as usize]
                .iter()
                .filter(|v| v.causality == Causality::Input && v.ty == VarType::Real)
                .count();
            return Ok(Known::Input(index));
        }
        Err(self.not_partial(vr, var, "a known", "inputs", "continuous states"))
    }

    /// `fmi2GetDirectionalDerivative`, `fmi3GetDirectionalDerivative` and
    /// `fmi3GetAdjointDerivative` at the current point, from the model's exact directional
    /// derivatives ([`FmuModel::directional_derivative`]): the unknowns are the Real outputs
    /// (and in Model Exchange the state derivatives), the knowns the Real inputs (and in Model
    /// Exchange the continuous states). `seed` and `sensitivity` must have the lengths of the
    /// knowns and unknowns ([`Derivative::Directional`]) or the reverse
    /// ([`Derivative::Adjoint`]). The adjoint takes one directional derivative per known.
    pub fn partial_derivatives(
        &mut self,
        which: Derivative,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> FmiResult {
        if !M::PROVIDES_DERIVATIVES {
            return Err(Failure::error(match self.words.standard {
                Standard::Fmi2 => {
                    "directional derivatives are not provided (providesDirectionalDerivative=\"false\")"
                }
                Standard::Fmi3 => {
                    "partial derivatives are not provided (providesDirectionalDerivatives=\"false\", \
                     providesAdjointDerivatives=\"false\")"
                }
            }));
        }
        let mut index = match self.partials.take() {
            Some(index) => index,
            None => Box::new(self.partial_index()),
        };
        let result =
            self.partial_derivatives_with(&mut index, which, unknowns, knowns, seed, sensitivity);
        self.partials = Some(index);
        result
    }

    /// The classification of every value reference ([`Instance::unknown`],
    /// [`Instance::known`]) with empty work buffers.
    fn partial_index(&self) -> PartialIndex<M::Outputs> {
        let vars = M::variables();
        let n = vars.len() as u32;
        PartialIndex {
            unknowns: (0..n).map(|vr| self.unknown(vr).ok()).collect(),
            knowns: (0..n).map(|vr| self.known(vr).ok()).collect(),
            n_states: self.length(Array::States),
            n_inputs: vars
                .iter()
                .filter(|v| v.causality == Causality::Input && v.ty == VarType::Real)
                .count(),
            rows: Vec::new(),
            columns: Vec::new(),
            dx: Vec::new(),
            du: Vec::new(),
            d_derivatives: Vec::new(),
            column: Vec::new(),
        }
    }

    /// [`Instance::partial_derivatives`] with the classification and buffers of `index`.
    fn partial_derivatives_with(
        &self,
        index: &mut PartialIndex<M::Outputs>,
        which: Derivative,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> FmiResult {
        let (n_seed, n_sensitivity) = match which {
            Derivative::Directional => (knowns.len(), unknowns.len()),
            Derivative::Adjoint => (unknowns.len(), knowns.len()),
        };
        if seed.len() != n_seed || sensitivity.len() != n_sensitivity {
            return Err(Failure::error(format!(
                "seed[] has {} and sensitivity[] {} elements, {n_seed} and {n_sensitivity} \
                 expected",
                seed.len(),
                sensitivity.len()
            )));
        }
        let unclassified = || Failure::error("a value reference the index does not classify");
        index.rows.clear();
        for &vr in unknowns {
            match index.unknowns.get(vr as usize).copied().flatten() {
                Some(u) => index.rows.push(u),
                // The classification again, for its message.
                None => return Err(self.unknown(vr).err().unwrap_or_else(unclassified)),
            }
        }
        index.columns.clear();
        for &vr in knowns {
            match index.knowns.get(vr as usize).copied().flatten() {
                Some(k) => index.columns.push(k),
                None => return Err(self.known(vr).err().unwrap_or_else(unclassified)),
            }
        }
        if let Some(i) = seed.iter().position(|v| !v.is_finite()) {
            return Err(Failure::error(format!(
                "seed[{i}] = {} is not finite",
                seed[i]
            )));
        }
        if unknowns.is_empty() || knowns.is_empty() {
            sensitivity.fill(0.0);
            return Ok(Status::Ok);
        }
        if self.session.mode == Mode::InitializationMode {
            return Err(Failure::error(
                "partial derivatives are provided after initialization (in initialization mode \
                 the unknowns depend on the parameters, whose derivatives are not provided)",
            ));
        }
        let model = self
            .model
            .as_ref()
            .ok_or_else(|| Failure::error("no model to differentiate"))?;
        match which {
            Derivative::Directional => {
                index.along(model, None, seed)?;
                sensitivity.copy_from_slice(&index.column);
            }
            Derivative::Adjoint => {
                for (j, out) in sensitivity.iter_mut().enumerate() {
                    index.along(model, Some(j), &[])?;
                    *out = index.column.iter().zip(seed).map(|(c, s)| c * s).sum();
                }
            }
        }
        if let Some(i) = sensitivity.iter().position(|v| !v.is_finite()) {
            return Err(Failure::error(format!(
                "the partial derivative sensitivity[{i}] is {} at t = {} s: the point is \
                 outside the model's range",
                sensitivity[i],
                Number(self.session.time)
            )));
        }
        Ok(Status::Ok)
    }
}

impl<O: 'static> PartialIndex<O> {
    /// J·v into `column` (one value per row): v is `seed` over the columns, or (with `unit`)
    /// the unit vector of column `unit`.
    fn along<M: FmuModel<Outputs = O>>(
        &mut self,
        model: &M,
        unit: Option<usize>,
        seed: &[f64],
    ) -> FmiResult<()> {
        self.dx.clear();
        self.dx.resize(self.n_states, 0.0);
        self.du.clear();
        self.du.resize(self.n_inputs, 0.0);
        let mut add = |known: Known, w: f64| match known {
            Known::State(i) => self.dx[i] += w,
            Known::Input(i) => self.du[i] += w,
        };
        match unit {
            Some(j) => add(self.columns[j], 1.0),
            None => {
                for (&known, &w) in self.columns.iter().zip(seed) {
                    add(known, w);
                }
            }
        }
        self.d_derivatives.clear();
        self.d_derivatives.resize(self.n_states, 0.0);
        let d_outputs = model
            .directional_derivative(&self.dx, &self.du, &mut self.d_derivatives)
            .ok_or_else(|| Failure::error("partial derivatives are not provided"))?;
        self.column.clear();
        for row in &self.rows {
            self.column.push(match *row {
                Unknown::Derivative(i) => self.d_derivatives[i],
                Unknown::Output(get) => get(&d_outputs),
            });
        }
        Ok(())
    }
}

/// The name of the variable of continuous state `i` (for messages).
fn state_name<M: FmuModel>(i: usize) -> &'static str {
    M::variables()
        .iter()
        .find_map(|v| match v.access {
            Access::Derivative { index, of, .. } if index == i => Some(of),
            _ => None,
        })
        .unwrap_or("a state")
}

/// What `fmi2NewDiscreteStates` and `fmi2CompletedIntegratorStep` report (`fmi2EventInfo`
/// and the flags of `fmi2CompletedIntegratorStep`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EventInfo {
    /// Another event iteration is needed (`newDiscreteStatesNeeded`; `enterEventMode` after
    /// an integrator step).
    pub new_discrete_states_needed: bool,
    /// The model asks to terminate (`terminateSimulation`).
    pub terminate_simulation: bool,
    /// The nominals changed (`nominalsOfContinuousStatesChanged`).
    pub nominals_changed: bool,
    /// The states were changed by the event (`valuesOfContinuousStatesChanged`).
    pub values_changed: bool,
    /// The next time event (`nextEventTime`, if `nextEventTimeDefined`).
    pub next_event_time: Option<f64>,
}
