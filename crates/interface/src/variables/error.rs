//! Why a value is refused for a variable: the variable, the value and the reason, which for a
//! value outside its bounds carries the bounds and the unit.

use super::{Bounds, Causality, Unit};

/// A rejected value: which variable, what value, and why (with the allowed range).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{name} = {value}: {reason}")]
pub struct ValueError {
    /// Variable name.
    pub name: String,
    /// Rejected value.
    pub value: f64,
    /// Why it is rejected.
    pub reason: Rejection,
}

/// Why a value is refused for its variable.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Rejection {
    /// The variable is computed by the model (an output, a local or a calculated parameter).
    #[error("{} and cannot be set", computed(*.0))]
    NotSettable(Causality),
    /// NaN or an infinity.
    #[error("must be finite, allowed {}", range(.bounds, *.unit))]
    NotFinite {
        /// The variable's bounds.
        bounds: Bounds,
        /// Its unit.
        unit: Unit,
    },
    /// A fraction for an Integer or Boolean variable.
    #[error("must be a whole number")]
    NotWhole,
    /// Outside the variable's bounds.
    #[error("out of range, allowed {}", range(.bounds, *.unit))]
    OutOfRange {
        /// The variable's bounds.
        bounds: Bounds,
        /// Its unit.
        unit: Unit,
    },
    /// The table has no variable of this name.
    #[error("no such variable")]
    NoSuchVariable,
    /// A value admissible alone that the model refuses with its other parameters: the model's
    /// explanation, naming them and what is allowed.
    #[error("{0}")]
    Combination(String),
}

/// What a variable that cannot be set is.
fn computed(causality: Causality) -> &'static str {
    match causality {
        Causality::Local => "is computed by the model (a local variable)",
        Causality::CalculatedParameter => {
            "is calculated from the parameters (a calculated parameter)"
        }
        _ => "is an output",
    }
}

/// The range with its unit, as the physics' range errors write it (the models'
/// `params::RangeError`): "[5, 500]", "(0, 0.00005] m".
fn range(bounds: &Bounds, unit: Unit) -> String {
    match unit {
        Unit::One => bounds.describe(),
        u => format!("{} {}", bounds.describe(), u.name()),
    }
}
