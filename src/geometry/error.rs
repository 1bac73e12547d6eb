//! Why a gear or a pair cannot be built from its data.

use crate::params::RangeError;

/// A gear or pair the geometry refuses.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    /// One value outside its declared range ([`crate::params::ranges`]).
    #[error(transparent)]
    Range(#[from] RangeError),
    /// Values each inside its range that make no gear or pair together: undercut, a pointed
    /// tip, a bore outside the root circle, mismatched base pitches, too small a contact ratio.
    /// The message names every parameter involved (`with`) and what is allowed.
    #[error("{message}")]
    Combination {
        /// The parameter reported, by variable name (`pinion.profile_shift`, ...).
        parameter: String,
        /// Its value (SI units; for a profile shift the local x(z) of the slice).
        value: f64,
        /// The other parameters that, with this one, make no gear or pair.
        with: Vec<String>,
        /// What is wrong, with the values involved, and what is allowed.
        message: String,
    },
}

impl GeometryError {
    /// A [`GeometryError::Combination`] of `parameter` = `value` with the parameters `with`.
    pub(crate) fn combination(parameter: &str, value: f64, with: &[&str], message: String) -> Self {
        Self::Combination {
            parameter: parameter.to_string(),
            value,
            with: with.iter().map(|w| w.to_string()).collect(),
            message,
        }
    }

    /// Every parameter the error names: the one reported, then those `with` it.
    pub fn parameters(&self) -> Vec<String> {
        match self {
            Self::Range(e) => vec![e.name.clone()],
            Self::Combination {
                parameter, with, ..
            } => std::iter::once(parameter.clone())
                .chain(with.iter().cloned())
                .collect(),
        }
    }
}
