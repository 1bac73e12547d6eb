//! What the three drivetrain FMU adapters (motor, propeller, shaft) share: why one refuses a
//! parameter set or a saved state (the three small models fail the same ways).

use crate::variables::ValueError;
use beveloid_fmi::fmi::plain_state::PlainStateError;

/// The [`FmuModel::Error`](beveloid_fmi::fmi::FmuModel::Error) of the motor, propeller and
/// shaft FMUs; the FMI layer logs its message.
#[derive(Debug, thiserror::Error)]
pub enum DrivetrainFmuError {
    /// A parameter or input value its variable refuses.
    #[error(transparent)]
    Value(#[from] ValueError),
    /// Serialized state bytes that are not a state of this model.
    #[error(transparent)]
    State(#[from] PlainStateError),
}
