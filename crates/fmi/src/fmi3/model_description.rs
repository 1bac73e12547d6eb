//! The FMI 3.0 rendering of the model description ([`crate::fmi::model_description`], one writer
//! for both standards), from the same variable table, with the same number formatting, units,
//! start values, bounds and dependency graph:
//!
//! - `fmiVersion="3.0"`, `instantiationToken` = the model's GUID (the FMI 2.0 `guid`: both
//!   documents describe the same variable table);
//! - `Float64`/`Int32`/`Boolean` elements with their attributes in place of FMI 2.0's
//!   `ScalarVariable` + type child; `time` as the independent variable (FMI 3.0 requires one),
//!   value reference [`time_vr`](super::abi::time_vr);
//! - units, display units and nominals in the Reference-FMUs' form: `<UnitDefinitions>`, then
//!   `<TypeDefinitions>` with one `<Float64Type name unit displayUnit nominal>` per combination
//!   the table uses ([`Float64Type`](crate::fmi::model_description::Float64Type), e.g.
//!   `rad/s_rpm`), each `Float64` naming its type in `declaredType` (no `unit`, `displayUnit` or
//!   `nominal` on a variable: strict importers such as rust-fmi's `fmi-sim` reject them);
//! - the Model Exchange entries of the table (continuous states, their derivatives with
//!   `derivative` = the state's value reference, nominals, event indicators) as local variables;
//! - `<ModelStructure>` with `<Output>`, `<ContinuousStateDerivative>`, `<InitialUnknown>` and
//!   `<EventIndicator>` by value reference (FMI 3.0 does not use indices);
//! - `<ModelExchange>` and `<CoSimulation>` (`hasEventMode="false"`, no intermediate update),
//!   FMU states in both.

use crate::fmi::model_description as md;
use crate::fmi::{FmuModel, Standard};

/// The FMI 3.0 model description as committed beside the model (without
/// `generationDateAndTime`, so that it changes only with the interface).
pub fn model_description<M: FmuModel>() -> String {
    md::model_description_in::<M>(Standard::Fmi3)
}

/// [`model_description`] with the token the variable table hashes to now
/// ([`guid_of`](crate::fmi::model_description::guid_of)): what `UPDATE_MODEL_DESCRIPTION=1`
/// commits after an interface change (the build then compiles that token in).
pub fn regenerated_model_description<M: FmuModel>() -> String {
    md::regenerated_model_description_in::<M>(Standard::Fmi3)
}

/// The FMI 3.0 model description as packed into the `.fmu`: [`model_description`] with
/// `generationDateAndTime` from `SOURCE_DATE_EPOCH`, as for FMI 2.0.
pub fn packed_model_description<M: FmuModel>() -> String {
    md::packed_model_description_in::<M>(Standard::Fmi3)
}
