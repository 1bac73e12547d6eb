//! The FMI 3.0 rendering of the packer ([`crate::fmi::pack`]): the same libraries (one binary
//! exports both function sets) under `binaries/<platform tuple>/` (`x86_64-linux`,
//! `x86_64-windows`, `aarch64-linux`, ...), with the FMI 3.0 model description.

pub use crate::fmi::pack::Platform;
use crate::fmi::pack::{host_in, pack_in};
use crate::fmi::{FmuModel, Standard};
use std::io;
use std::path::{Path, PathBuf};

/// The platform of the build target, if this packer knows it.
pub fn host_platform() -> Option<Platform> {
    host_in(Standard::Fmi3)
}

/// Writes the FMI 3.0 `<out_dir>/<modelIdentifier>.fmu` with one library per platform and
/// returns its path.
pub fn pack_platforms<M: FmuModel>(
    binaries: &[(Platform, PathBuf)],
    out_dir: &Path,
) -> io::Result<PathBuf> {
    pack_in::<M>(Standard::Fmi3, binaries, out_dir)
}
