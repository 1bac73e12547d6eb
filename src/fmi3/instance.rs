//! An FMI 3.0 instance: the shared [`Instance`] of the FMI 2.0 layer (state machine, get/set,
//! validation, FMU states), registered as an FMI 3.0 instance ([`crate::fmi::registry`]), so
//! that neither layer takes the other's instances: an `fmi2Component` passed to an fmi3
//! function (or an `fmi3Instance` to an fmi2 function) is refused like any foreign handle,
//! without a read of its memory.

use crate::fmi::instance::{model_tag, Instance};
use crate::fmi::registry::Kind;
use crate::fmi::FmuModel;

/// An FMI 3.0 instance of model `M`: the shared instance, registered with its own kind
/// ([`kind`]), so that neither layer takes the other's handles. Transparent: its address is the
/// shared instance's, which the FMI 2.0 layer logs through when it is handed one
/// ([`crate::fmi::instance::report_other_standard`]).
#[repr(transparent)]
pub struct Instance3<M: FmuModel> {
    /// The shared instance the FMI 3.0 functions act on.
    pub inner: Instance<M>,
}

impl<M: FmuModel> Instance3<M> {
    /// Wraps a new [`Instance`].
    pub fn new(inner: Instance<M>) -> Self {
        Self { inner }
    }
}

/// The registry's kind of an FMI 3.0 instance of model `M`.
pub fn kind<M: FmuModel>() -> Kind {
    Kind {
        standard: 3,
        tag: model_tag::<M>(),
    }
}

/// The value reference of the independent variable `time` in the FMI 3.0 model description:
/// the one after the variable table's last (FMI 3.0 requires exactly one independent variable;
/// FMI 2.0 has none).
pub fn time_vr<M: FmuModel>() -> u32 {
    M::variables().len() as u32
}
