//! An FMI 3.0 instance: the shared [`Instance`] of the FMI 2.0 layer (state machine, get/set,
//! validation, FMU states) behind an FMI 3.0 header of its own, so that neither layer takes the
//! other's instances: an `fmi2Component` passed to an fmi3 function (or an `fmi3Instance` to an
//! fmi2 function) is refused like any foreign pointer, reading only the first 16 bytes.

use crate::fmi::instance::{model_tag, Instance};
use crate::fmi::FmuModel;

const MAGIC: u64 = 0x464d_4933_494e_5354; // "FMI3INST"

/// The first 16 bytes of every FMI 3.0 instance: the FMI 3.0 magic and the model's tag.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Header {
    magic: u64,
    tag: u64,
}

/// An FMI 3.0 instance of model `M`. `#[repr(C)]` keeps the header first.
#[repr(C)]
pub struct Instance3<M: FmuModel> {
    header: Header,
    /// The shared instance the FMI 3.0 functions act on.
    pub inner: Instance<M>,
}

impl<M: FmuModel> Instance3<M> {
    /// Wraps a new [`Instance`].
    pub fn new(inner: Instance<M>) -> Self {
        Self {
            header: Header {
                magic: MAGIC,
                tag: model_tag::<M>(),
            },
            inner,
        }
    }

    /// Marks the instance dead before it is freed: [`is_live`] is false for it from now on.
    pub fn invalidate(&mut self) {
        self.header = Header { magic: 0, tag: 0 };
        self.inner.invalidate();
    }
}

/// Whether `ptr` points at a live FMI 3.0 instance of model `M`: non-NULL, aligned, and its
/// first 16 bytes carry the FMI 3.0 magic and `M`'s tag. Only those bytes are read.
///
/// # Safety
/// `ptr` must be NULL or point at 16 readable bytes (as the standard requires of an
/// `fmi3Instance` the importer passes: one returned by some `fmi3Instantiate...`).
pub unsafe fn is_live<M: FmuModel>(ptr: *const std::ffi::c_void) -> bool {
    if ptr.is_null() || (ptr as usize) % std::mem::align_of::<Header>() != 0 {
        return false;
    }
    let header = std::ptr::read(ptr as *const Header);
    header.magic == MAGIC && header.tag == model_tag::<M>()
}

/// The value reference of the independent variable `time` in the FMI 3.0 model description:
/// the one after the variable table's last (FMI 3.0 requires exactly one independent variable;
/// FMI 2.0 has none).
pub fn time_vr<M: FmuModel>() -> u32 {
    M::variables().len() as u32
}
