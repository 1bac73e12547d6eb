//! Upper bounds of the counts the command line and the Python package take (sweep points, mesh
//! periods, samples, threads, ...), in one place: beyond them a run would take days or more
//! memory than a workstation has, so they are refused before any work starts. The command line
//! (`crates/cli/src/main.rs`) and the Python package (`pybeveloid`, which hands them to
//! `beveloid/__init__.py` and `_sweep.py` as `_core.LIMITS`) both read them from here, and both
//! check a run, a sweep and a time series through the functions below.

/// Values per sweep axis, and points of a whole sweep or regime map.
pub const POINTS: u64 = 100_000;
/// Mesh periods recorded (`--periods`) or discarded (`--transient`).
pub const PERIODS: u64 = 100_000;
/// Samples per mesh period of `simulate`.
pub const SAMPLES_PER_PERIOD: u64 = 4096;
/// Samples of one `simulate` time series (periods × samples per period): ~0.5 GB of record.
pub const SAMPLES: usize = 10_000_000;
/// Worker threads of a sweep.
pub const THREADS: u64 = 256;
/// Harmonics listed and marked by `simulate`.
pub const HARMONICS: u64 = 1000;
/// Longest period classified as period-n.
pub const MAX_PERIOD: u64 = 1000;

/// Same-point tolerance of the motion classification, relative to the attractor size.
pub const REL_TOL: Range = Range::open(0.0, 1.0, "");
/// Initial separation d0 of the Lyapunov estimate (m).
pub const D0: Range = Range::above(0.0, 1e-3, "m");

/// Every count limit by the name the Python package uses (`beveloid._core.LIMITS`).
pub const ALL: [(&str, u64); 7] = [
    ("points", POINTS),
    ("periods", PERIODS),
    ("samples_per_period", SAMPLES_PER_PERIOD),
    ("samples", SAMPLES as u64),
    ("threads", THREADS),
    ("harmonics", HARMONICS),
    ("max_period", MAX_PERIOD),
];

use crate::params::{Range, RangeError};

/// A count beyond its limit.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LimitError {
    /// One count outside its allowed range.
    #[error("{name} = {value}: out of range, allowed [{min}, {max}]")]
    Count {
        /// The option, as the caller names it (`periods`, `--periods`).
        name: String,
        /// The value given.
        value: u64,
        /// Smallest allowed.
        min: u64,
        /// Largest allowed.
        max: u64,
    },
    /// Too many points in a sweep or regime map.
    #[error("{what}: at most {POINTS} per {per}")]
    Points {
        /// How many points and how they came about ("200000 points", "300 × 400 = 120000
        /// cells").
        what: String,
        /// Their number.
        points: u64,
        /// "sweep" or "map".
        per: &'static str,
    },
    /// A tolerance or separation outside its range.
    #[error(transparent)]
    Range(#[from] RangeError),
    /// Too many samples in one time series.
    #[error(
        "periods {periods} × samples_per_period {samples_per_period}: at most {SAMPLES} samples \
         in one time series"
    )]
    Samples {
        /// Mesh periods recorded.
        periods: u64,
        /// Samples per mesh period.
        samples_per_period: u64,
    },
}

/// `value` in `min..=max`, else a [`LimitError::Count`] naming `name`.
pub fn count(name: &str, value: u64, min: u64, max: u64) -> Result<(), LimitError> {
    if (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(LimitError::Count {
            name: name.to_string(),
            value,
            min,
            max,
        })
    }
}

/// The run options: `transient` in 0..=[`PERIODS`], `periods` in 1..=[`PERIODS`],
/// `max_period` in 1..=[`MAX_PERIOD`], `rel_tol` in [`REL_TOL`].
pub fn run(transient: u64, periods: u64, max_period: u64, rel_tol: f64) -> Result<(), LimitError> {
    count("transient", transient, 0, PERIODS)?;
    count("periods", periods, 1, PERIODS)?;
    count("max_period", max_period, 1, MAX_PERIOD)?;
    Ok(REL_TOL.check("rel_tol", rel_tol)?)
}

/// At most [`POINTS`] points in a sweep (`per` = "sweep") or a regime map ("map"); `what` says
/// how many and how they came about.
pub fn points(what: impl Into<String>, points: u64, per: &'static str) -> Result<(), LimitError> {
    if points <= POINTS {
        Ok(())
    } else {
        Err(LimitError::Points {
            what: what.into(),
            points,
            per,
        })
    }
}

/// A time series of `periods` × `samples_per_period` samples: each count in range and at most
/// [`SAMPLES`] in all.
pub fn samples(periods: u64, samples_per_period: u64) -> Result<(), LimitError> {
    count(
        "samples_per_period",
        samples_per_period,
        1,
        SAMPLES_PER_PERIOD,
    )?;
    if periods.saturating_mul(samples_per_period) > SAMPLES as u64 {
        return Err(LimitError::Samples {
            periods,
            samples_per_period,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_inside_pass_and_outside_name_the_option_and_its_range() {
        assert!(run(0, 1, 1, 1e-3).is_ok() && run(PERIODS, PERIODS, MAX_PERIOD, 0.5).is_ok());
        assert_eq!(
            run(0, 0, 8, 1e-3).unwrap_err().to_string(),
            "periods = 0: out of range, allowed [1, 100000]"
        );
        assert_eq!(
            run(100_001, 1, 8, 1e-3).unwrap_err().to_string(),
            "transient = 100001: out of range, allowed [0, 100000]"
        );
        assert_eq!(
            run(0, 1, 8, 1.0).unwrap_err().to_string(),
            "rel_tol = 1: out of range, allowed (0, 1)"
        );
        assert!(points("x", POINTS, "sweep").is_ok());
        assert_eq!(
            points("300 × 400 = 120000 cells", 120_000, "map")
                .unwrap_err()
                .to_string(),
            "300 × 400 = 120000 cells: at most 100000 per map"
        );
        assert!(samples(2441, 4096).is_ok() && samples(2442, 4096).is_err());
        assert!(samples(1, 0).is_err() && samples(1, SAMPLES_PER_PERIOD + 1).is_err());
    }
}
