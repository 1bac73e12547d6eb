//! The FMI 3.0 rendering of the version-neutral FMI layer [`crate::fmi`]: as model-free (it
//! names no model and no physics, `tests/layering.rs` keeps it so), generic over the same
//! [`FmuModel`] trait, and thin: the instance, state machine (with FMI 3.0's state names,
//! [`Mode::name_in`](crate::fmi::mode::Mode::name_in)), get/set, validation, FMU states,
//! logging, model description, platform table and packer are the shared ones, told
//! [`Standard::Fmi3`](crate::fmi::Standard::Fmi3), so an FMU behaves the same through both
//! interfaces.
//!
//! - [`types`], [`signatures`]: the C types and the exported functions' types (checked against
//!   `fmi_headers/fmi3*.h` by `build.rs`); `signatures_table.rs` holds each export's body;
//! - [`abi`]: the bodies of the C functions only FMI 3.0 has (the others are
//!   [`crate::fmi::abi`]'s), exported with [`export_fmi3!`](crate::export_fmi3) beside the FMI
//!   2.0 functions;
//! - [`model_description`], [`pack`]: the FMI 3.0 renderings of the model description and the
//!   packer (platform tuples `x86_64-linux`, `x86_64-windows`, `aarch64-linux`).
//!
//! [`FmuModel`]: crate::fmi::FmuModel

pub mod abi;
pub mod model_description;
pub mod pack;
pub mod signatures;
mod signatures_table;
pub mod types;
