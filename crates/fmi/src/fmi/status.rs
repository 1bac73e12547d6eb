//! Status codes and the error type of the FMI layer.

use super::types::fmi2Status;

/// `fmi2Status` as a Rust enum.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// `fmi2OK`.
    Ok = 0,
    /// `fmi2Warning`.
    Warning = 1,
    /// `fmi2Discard`.
    Discard = 2,
    /// `fmi2Error`.
    Error = 3,
    /// `fmi2Fatal`.
    Fatal = 4,
    /// `fmi2Pending` (never returned: steps are synchronous).
    Pending = 5,
}

impl Status {
    /// The C value.
    pub fn code(self) -> fmi2Status {
        self as fmi2Status
    }
}

/// A call that did not succeed: the status to return and the message to log.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// `Discard`, `Error` or `Fatal`.
    pub status: Status,
    /// What went wrong (the function name is prefixed when it is logged).
    pub message: String,
}

impl Failure {
    /// An `fmi2Error` with this message (a text or an error, by its `Display`).
    pub fn error(message: impl std::fmt::Display) -> Self {
        Self {
            status: Status::Error,
            message: message.to_string(),
        }
    }

    /// An `fmi2Discard` with this message (a text or an error, by its `Display`).
    pub fn discard(message: impl std::fmt::Display) -> Self {
        Self {
            status: Status::Discard,
            message: message.to_string(),
        }
    }
}

/// Result of an FMI operation.
pub type FmiResult<T = Status> = Result<T, Failure>;
