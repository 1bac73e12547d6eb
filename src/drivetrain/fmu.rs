//! What the three drivetrain FMU adapters (motor, propeller, shaft) share: why one refuses a
//! parameter set or a saved state (the three small models fail the same ways), and the items of
//! their `FmuModel` impls that do not depend on the model (`drivetrain_fmu_items!`).

use crate::variables::ValueError;
use beveloid_fmi::fmi::plain_state::PlainStateError;
use beveloid_fmi::fmi::{StepFailure, StepMessage};
use std::fmt;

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
    /// A step that needs more sub-steps than one call may take (the drive motor's sub-steps of
    /// `motor.time_constant`/20): a shorter one can get past it. The message names the step
    /// function ([`StepFailure`]; FMI 2.0's in this `Display`).
    #[error("{}", StepMessage::fmi2(self))]
    SubStepBudget {
        /// The communication step (s).
        h: f64,
        /// The sub-steps it needs.
        n: f64,
        /// The longest sub-step (s).
        sub_step: f64,
        /// The most sub-steps one call takes.
        budget: u64,
    },
    /// A state left the finite numbers (the shaft's twist or speed).
    #[error("the {what} is not finite")]
    NotFinite {
        /// What is not finite ("shaft twist", "shaft state").
        what: &'static str,
    },
}

/// [`DrivetrainFmuError::SubStepBudget`] names the step function.
impl StepFailure for DrivetrainFmuError {
    fn fmt_in(&self, do_step: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::SubStepBudget {
                h,
                n,
                sub_step,
                budget,
            } => write!(
                f,
                "the step of {h} s needs {n:e} sub-steps of motor.time_constant/20 = \
                 {sub_step:e} s, more than the work budget of one {do_step} ({budget} \
                 sub-steps); take shorter communication steps"
            ),
            e => fmt::Display::fmt(e, f),
        }
    }
}

/// The items of an `impl FmuModel` that the three drivetrain adapters write alike, for a model
/// whose FMU state is itself (`plain_state_snapshots!`) with fields `params` and `time`:
/// `drivetrain_fmu_items!(Params, Outputs);` inside the impl gives the associated types
/// (`Snapshot = Self`, `Error = DrivetrainFmuError`), `info` (the module's `INFO`),
/// `variables` (the model's table, `variables::variables()`), the GUID of the
/// `modelDescription.xml` beside the module (`fmu_guid!`), `params`, `time`, `set_time` and
/// the snapshots of `plain_state_snapshots!(MAGIC, FORMAT_VERSION)`.
macro_rules! drivetrain_fmu_items {
    ($params:ty, $outputs:ty) => {
        type Params = $params;
        type Outputs = $outputs;
        type Snapshot = Self;
        type Error = $crate::drivetrain::DrivetrainFmuError;

        fn info() -> &'static beveloid_fmi::fmi::ModelInfo {
            &INFO
        }

        fn variables() -> &'static [$crate::variables::Variable<$params, $outputs>] {
            variables::variables()
        }

        beveloid_fmi::fmu_guid!(include_str!("modelDescription.xml"));

        fn params(&self) -> &$params {
            &self.params
        }

        fn time(&self) -> f64 {
            self.time
        }

        fn set_time(&mut self, t: f64) {
            self.time = t;
        }

        beveloid_fmi::plain_state_snapshots!(MAGIC, FORMAT_VERSION);
    };
}
pub(crate) use drivetrain_fmu_items;
