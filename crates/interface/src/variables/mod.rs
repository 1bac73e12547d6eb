//! The types of a model's variable table: names, value references, types, causality, units,
//! bounds and accessors. A model's table (one per FMU, beside the model) is the single source of
//! truth for its FMI value references, the generated `modelDescription.xml`, get/set dispatch,
//! parameter validation and its documented variable list. Generic over the model's parameter set
//! `P` and outputs `O`; nothing here knows a model.

mod error;
mod real_vars;
mod units;

pub use crate::{local_var, real_output, real_param};
pub use error::{Rejection, ValueError};
pub use units::{DisplayUnit, Unit};

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// fmi2Real.
    Real,
    /// fmi2Integer.
    Integer,
    /// fmi2Boolean.
    Boolean,
}

/// FMI causality of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set before initialization, fixed afterwards.
    Parameter,
    /// Set by the master at communication points.
    Input,
    /// Computed by the model.
    Output,
    /// Computed from the parameters (FMI `calculatedParameter`): fixed after initialization,
    /// readable from initialization mode on, e.g. a body mass from the gear geometry.
    CalculatedParameter,
    /// Computed by the model and not meant for connections: the continuous states, their
    /// derivatives and the event indicators (Model Exchange; readable in Co-Simulation too).
    Local,
}

/// Allowed range of a parameter or input value; integer and boolean types also require an
/// integral value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Lower bound.
    pub min: f64,
    /// Upper bound.
    pub max: f64,
    /// The lower bound itself is excluded.
    pub min_open: bool,
    /// The upper bound itself is excluded.
    pub max_open: bool,
}

impl Bounds {
    /// min ≤ v ≤ max.
    pub const fn closed(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            min_open: false,
            max_open: false,
        }
    }
    /// min < v ≤ max.
    pub const fn above(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            min_open: true,
            max_open: false,
        }
    }
    /// min ≤ v < max.
    pub const fn below(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            min_open: false,
            max_open: true,
        }
    }
    /// min < v < max.
    pub const fn open(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            min_open: true,
            max_open: true,
        }
    }
    /// Whether `v` lies inside (NaN never does).
    pub fn contains(&self, v: f64) -> bool {
        let lo = if self.min_open {
            v > self.min
        } else {
            v >= self.min
        };
        let hi = if self.max_open {
            v < self.max
        } else {
            v <= self.max
        };
        lo && hi
    }
    /// The smallest and largest admissible values: the bounds themselves where closed, the
    /// nearest value inside where open (the next integer for an integer variable, else the
    /// neighbouring f64). These are what the model description advertises as `min`/`max`,
    /// whose bounds are inclusive.
    pub fn admissible(&self, integer: bool) -> (f64, f64) {
        let min = match (self.min_open, integer) {
            (false, _) => self.min,
            (true, true) => self.min.floor() + 1.0,
            (true, false) => next_up(self.min),
        };
        let max = match (self.max_open, integer) {
            (false, _) => self.max,
            (true, true) => self.max.ceil() - 1.0,
            (true, false) => -next_up(-self.max),
        };
        (min, max)
    }
    /// The range in interval notation, e.g. "(0, 1e-4]".
    pub fn describe(&self) -> String {
        self.describe_with(|v| v.to_string())
    }
    /// The range in interval notation with each bound written by `value` (e.g. in a display
    /// unit).
    pub fn describe_with(&self, value: impl Fn(f64) -> String) -> String {
        format!(
            "{}{}, {}{}",
            if self.min_open { '(' } else { '[' },
            value(self.min),
            value(self.max),
            if self.max_open { ')' } else { ']' }
        )
    }
}

/// The least f64 above `x` (`f64::next_up`, which needs Rust 1.86).
fn next_up(x: f64) -> f64 {
    if x.is_nan() || x == f64::INFINITY {
        return x;
    }
    if x == 0.0 {
        return f64::from_bits(1);
    }
    let bits = x.to_bits();
    f64::from_bits(if x > 0.0 { bits + 1 } else { bits - 1 })
}

/// How a variable's value is read and written. `P` is the parameter set and `O` the outputs of
/// the model the variable belongs to.
pub enum Access<P, O> {
    /// A parameter or input stored in the parameter set.
    Param {
        /// Reads the value (integers and booleans as exact f64).
        get: fn(&P) -> f64,
        /// Writes the value (already validated).
        set: fn(&mut P, f64),
        /// Allowed range.
        bounds: Bounds,
    },
    /// A calculated parameter: a function of the parameter set.
    Calculated {
        /// Computes the value from the parameters.
        get: fn(&P) -> f64,
    },
    /// An output computed into the outputs.
    Output {
        /// Reads the value.
        get: fn(&O) -> f64,
        /// The inputs the value depends on directly (`<ModelStructure>`'s dependencies).
        feedthrough: Feedthrough,
    },
    /// Continuous state `x[index]` of the model's ODE (local), read from the model's state vector.
    State {
        /// Position in the state vector.
        index: usize,
    },
    /// The derivative `dx[index]/dt` of a continuous state (local): `derivative=` in the XML and
    /// an `<Unknown>` of `<Derivatives>`. The table lists the derivatives in state order.
    Derivative {
        /// Position of the state in the state vector.
        index: usize,
        /// The state's variable (an [`Access::State`] entry or an output equal to it).
        of: &'static str,
        /// The state's nominal magnitude (`nominal=` of the state's variable and
        /// `fmi2GetNominalsOfContinuousStates`): the scale the importer's error control uses.
        nominal: f64,
        /// The knowns the derivative depends on.
        depends: Depends,
    },
    /// Event indicator `z[index]` (local): a state event occurs where it changes sign.
    EventIndicator {
        /// Position in the vector of event indicators.
        index: usize,
    },
}

/// The knowns a state derivative depends on (`dependencies` of its `<Unknown>`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Depends {
    /// Every continuous state and the inputs named.
    StatesAnd(&'static [&'static str]),
    /// Exactly the variables named (states or inputs), e.g. the rate of a position.
    Only(&'static [&'static str]),
}

/// How an unknown (an output or a state derivative) depends on one known (a continuous state or
/// an input): FMI's `dependenciesKind`, the nature of the partial derivative ∂v/∂z.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DependencyKind {
    /// ∂v/∂z varies with the knowns (no particular structure).
    Dependent,
    /// ∂v/∂z is a constant (e.g. 1: the output is the state).
    Constant,
    /// ∂v/∂z depends on fixed parameters only (e.g. a stiffness or an inverse mass).
    Fixed,
    /// ∂v/∂z depends on tunable parameters.
    Tunable,
    /// ∂v/∂z changes only at events (depends on discrete-time variables).
    Discrete,
}

impl DependencyKind {
    /// The value of the `dependenciesKind` attribute.
    pub fn name(self) -> &'static str {
        match self {
            Self::Dependent => "dependent",
            Self::Constant => "constant",
            Self::Fixed => "fixed",
            Self::Tunable => "tunable",
            Self::Discrete => "discrete",
        }
    }
}

/// Which inputs an output depends on directly, by name: the `dependencies` of its
/// `<Unknown>` in `<ModelStructure>`. An output that is a function of the model's state only
/// (a displacement, a speed) depends on no input at a communication point; one computed with an
/// input (the propeller's torque from its speed input) does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Feedthrough {
    /// Inputs whose change at a communication point changes the output at once, before any
    /// step (`<Outputs>`).
    pub step: &'static [&'static str],
    /// Inputs the output's value in initialization mode depends on (`<InitialUnknowns>`, where
    /// the parameters are knowns too and are listed as well).
    pub initial: &'static [&'static str],
    /// The output depends on the continuous states (it is listed as depending on every state,
    /// the knowns of `<Outputs>` being the inputs and the states).
    pub states: bool,
}

impl Feedthrough {
    /// A function of the state alone, whose initial value depends on no input either.
    pub const NONE: Feedthrough = Feedthrough {
        step: &[],
        initial: &[],
        states: true,
    };

    /// A function of the state and of these inputs, at communication points and in
    /// initialization mode.
    pub const fn on(inputs: &'static [&'static str]) -> Feedthrough {
        Feedthrough {
            step: inputs,
            initial: inputs,
            states: true,
        }
    }

    /// A function of these inputs alone (and of the parameters), not of the state.
    pub const fn inputs_only(inputs: &'static [&'static str]) -> Feedthrough {
        Feedthrough {
            step: inputs,
            initial: inputs,
            states: false,
        }
    }
}

impl<P, O> Clone for Access<P, O> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<P, O> Copy for Access<P, O> {}

/// One model variable.
pub struct Variable<P, O> {
    /// Structured FMI name, e.g. `pinion.teeth`.
    pub name: &'static str,
    /// One-line description with the physics symbol.
    pub description: &'static str,
    /// FMI base type.
    pub ty: VarType,
    /// FMI causality.
    pub causality: Causality,
    /// SI unit.
    pub unit: Unit,
    /// Preferred display unit, if any (must be one of the unit's display units).
    pub display_unit: Option<&'static str>,
    /// Accessors.
    pub access: Access<P, O>,
}

impl<P, O> Clone for Variable<P, O> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<P, O> Copy for Variable<P, O> {}

impl<P, O> std::fmt::Debug for Variable<P, O> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Variable")
            .field("name", &self.name)
            .field("ty", &self.ty)
            .field("causality", &self.causality)
            .finish()
    }
}

impl<P, O> Variable<P, O> {
    /// Checks a candidate value for this parameter or input against its type and bounds.
    pub fn check(&self, value: f64) -> Result<(), ValueError> {
        let Access::Param { bounds, .. } = self.access else {
            return Err(self.reject(value, Rejection::NotSettable(self.causality)));
        };
        let unit = self.unit;
        if !value.is_finite() {
            return Err(self.reject(value, Rejection::NotFinite { bounds, unit }));
        }
        if self.ty != VarType::Real && value.fract() != 0.0 {
            return Err(self.reject(value, Rejection::NotWhole));
        }
        if !bounds.contains(value) {
            return Err(self.reject(value, Rejection::OutOfRange { bounds, unit }));
        }
        Ok(())
    }

    fn reject(&self, value: f64, reason: Rejection) -> ValueError {
        ValueError {
            name: self.name.to_string(),
            value,
            reason,
        }
    }
}

/// Looks a variable up by its structured name in `table`: its value reference and entry.
pub fn by_name<'a, P, O>(
    table: &'a [Variable<P, O>],
    name: &str,
) -> Option<(usize, &'a Variable<P, O>)> {
    table.iter().enumerate().find(|(_, v)| v.name == name)
}

/// Sets a parameter or input of `params` by name after checking it against `table`.
pub fn set_by_name<P, O>(
    table: &[Variable<P, O>],
    params: &mut P,
    name: &str,
    value: f64,
) -> Result<(), ValueError> {
    let Some((_, var)) = by_name(table, name) else {
        return Err(ValueError {
            name: name.to_string(),
            value,
            reason: Rejection::NoSuchVariable,
        });
    };
    var.check(value)?;
    if let Access::Param { set, .. } = var.access {
        set(params, value);
    }
    Ok(())
}

/// Checks every parameter and input of `params` against its entry in `table` (type and
/// bounds): the one validation of single values, for whatever way the values arrived (set
/// through the FMI functions, a parameter file, a restored FMU state).
pub fn check_all<P, O>(table: &[Variable<P, O>], params: &P) -> Result<(), ValueError> {
    for var in table {
        if let Access::Param { get, .. } = var.access {
            var.check(get(params))?;
        }
    }
    Ok(())
}

/// Number of continuous states of a table: its [`Access::Derivative`] entries.
pub fn state_count<P, O>(table: &[Variable<P, O>]) -> usize {
    table
        .iter()
        .filter(|v| matches!(v.access, Access::Derivative { .. }))
        .count()
}

/// Number of event indicators of a table: its [`Access::EventIndicator`] entries.
pub fn event_indicator_count<P, O>(table: &[Variable<P, O>]) -> usize {
    table
        .iter()
        .filter(|v| matches!(v.access, Access::EventIndicator { .. }))
        .count()
}

/// The nominal magnitudes of the continuous states, in state order (from the
/// [`Access::Derivative`] entries).
pub fn state_nominals<P, O>(table: &[Variable<P, O>]) -> Vec<f64> {
    let mut nominals = vec![1.0; state_count(table)];
    for var in table {
        if let Access::Derivative { index, nominal, .. } = var.access {
            if let Some(n) = nominals.get_mut(index) {
                *n = nominal;
            }
        }
    }
    nominals
}

/// Most variables a model's table can hold inline ([`InlineTable`]).
pub const CAPACITY: usize = 192;

/// Keeps a model's variable table inline in static memory instead of on the heap, so that
/// unloading the FMU library (`dlclose`, as fmpy does after every run) leaves no allocation
/// behind: `static TABLE: InlineTable<P, O> = OnceLock::new(); inline_table(&TABLE, build)`.
pub type InlineTable<P, O> = std::sync::OnceLock<([Variable<P, O>; CAPACITY], usize)>;

/// The table in `cell`, built by `build` on first use (at most `CAPACITY` variables).
pub fn inline_table<P, O>(
    cell: &'static InlineTable<P, O>,
    build: impl FnOnce() -> Vec<Variable<P, O>>,
) -> &'static [Variable<P, O>] {
    let (table, len) = cell.get_or_init(|| {
        let v = build();
        assert!(
            !v.is_empty() && v.len() <= CAPACITY,
            "raise variables::CAPACITY"
        );
        let mut table = [v[0]; CAPACITY];
        table[..v.len()].copy_from_slice(&v);
        (table, v.len())
    });
    &table[..*len]
}
