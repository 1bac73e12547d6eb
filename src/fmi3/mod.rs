//! The FMI 3.0 Co-Simulation layer: as model-free as [`crate::fmi`] (it names no model and no
//! physics, `tests/layering.rs` keeps it so), generic over the same [`FmuModel`] trait, and thin:
//! the state machine, get/set, validation and FMU states are those of the shared
//! [`Instance`](crate::fmi::instance::Instance) of the FMI 2.0 layer, so an FMU behaves the
//! same through both interfaces.
//!
//! - [`types`], [`signatures`]: the C types and the exported functions' types (checked against
//!   `fmi_headers/fmi3*.h` by `build.rs`);
//! - [`abi`]: the generic bodies of the C functions and [`export_fmi3!`](crate::export_fmi3),
//!   which exports them for one model, beside its FMI 2.0 functions;
//! - [`instance`], [`mode`]: the FMI 3.0 instance (a header of its own around the shared
//!   instance) and the FMI 3.0 names and table of allowed calls over the shared states;
//! - [`model_description`], [`pack`]: the FMI 3.0 `modelDescription.xml` from the same variable
//!   table, and the `.fmu` with the FMI 3.0 platform tuples (`x86_64-linux`, `x86_64-windows`,
//!   `aarch64-linux`).
//!
//! [`FmuModel`]: crate::fmi::FmuModel

pub mod abi;
mod export_macro;
pub mod instance;
pub mod mode;
pub mod model_description;
pub mod pack;
pub mod signatures;
pub mod types;
