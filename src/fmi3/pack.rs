//! Packs an FMI 3.0 `.fmu`: the FMI 3.0 `modelDescription.xml`, one shared library per platform
//! under `binaries/<platform tuple>/<modelIdentifier>.<ext>` (FMI 3.0's `x86_64-linux`,
//! `x86_64-windows`, `aarch64-linux`, ...), and `documentation/index.html`; the same libraries
//! as the FMI 2.0 FMU (one binary exports both function sets), the same archive writer
//! ([`crate::fmi::pack::write_archive`]).

use super::model_description;
use crate::fmi::{docs, pack::write_documented, FmuModel};
use std::io;
use std::path::{Path, PathBuf};

/// An FMI 3.0 platform: its tuple (the folder under `binaries/`) and how its libraries are named.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Platform {
    /// The platform tuple of the FMI 3.0 standard (`x86_64-linux`, ...).
    pub tuple: &'static str,
    /// The library extension without the dot.
    pub ext: &'static str,
    /// The prefix cargo gives a cdylib on this platform (`lib` except on Windows).
    pub cargo_prefix: &'static str,
    /// The operating system and processor, as the FMU's documentation names them.
    pub system: &'static str,
}

impl Platform {
    /// Linux on x86_64.
    pub const X86_64_LINUX: Platform = Platform {
        tuple: "x86_64-linux",
        ext: "so",
        cargo_prefix: "lib",
        system: "Linux, x86_64",
    };
    /// Windows on x86_64.
    pub const X86_64_WINDOWS: Platform = Platform {
        tuple: "x86_64-windows",
        ext: "dll",
        cargo_prefix: "",
        system: "Windows, x86_64",
    };
    /// Linux on 64-bit ARM (FMI 2.0 names no folder for it).
    pub const AARCH64_LINUX: Platform = Platform {
        tuple: "aarch64-linux",
        ext: "so",
        cargo_prefix: "lib",
        system: "Linux, 64-bit ARM (aarch64)",
    };
    /// macOS on x86_64 (not built by this project).
    pub const X86_64_DARWIN: Platform = Platform {
        tuple: "x86_64-darwin",
        ext: "dylib",
        cargo_prefix: "lib",
        system: "macOS, x86_64",
    };
    /// The platforms this packer knows.
    pub const ALL: [Platform; 4] = [
        Self::X86_64_LINUX,
        Self::X86_64_WINDOWS,
        Self::AARCH64_LINUX,
        Self::X86_64_DARWIN,
    ];

    /// The platform named by its tuple.
    pub fn by_tuple(tuple: &str) -> Option<Platform> {
        Self::ALL.into_iter().find(|p| p.tuple == tuple)
    }

    /// The file name cargo gives the cdylib of `model_identifier` on this platform.
    pub fn cargo_library(&self, model_identifier: &str) -> String {
        format!("{}{model_identifier}.{}", self.cargo_prefix, self.ext)
    }
}

/// The platform of the build target, if this packer knows it.
pub fn host_platform() -> Option<Platform> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => Some(Platform::X86_64_LINUX),
        ("linux", "aarch64") => Some(Platform::AARCH64_LINUX),
        ("windows", "x86_64") => Some(Platform::X86_64_WINDOWS),
        ("macos", "x86_64") => Some(Platform::X86_64_DARWIN),
        _ => None,
    }
}

/// Writes the FMI 3.0 `<out_dir>/<modelIdentifier>.fmu` with one library per platform and
/// returns its path.
pub fn pack_platforms<M: FmuModel>(
    binaries: &[(Platform, PathBuf)],
    out_dir: &Path,
) -> io::Result<PathBuf> {
    if binaries.is_empty() {
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            "an FMU needs at least one binary",
        ));
    }
    let id = M::info().model_identifier;
    let mut libraries: Vec<(String, Vec<u8>)> = Vec::with_capacity(binaries.len());
    for (platform, library) in binaries {
        let data = std::fs::read(library)
            .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", library.display())))?;
        let name = format!("binaries/{}/{id}.{}", platform.tuple, platform.ext);
        if libraries.iter().any(|(n, _)| *n == name) {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("two binaries for {}", platform.tuple),
            ));
        }
        libraries.push((name, data));
    }
    let xml = model_description::packed_model_description::<M>();
    let systems = binaries.iter().map(|(p, _)| p.system);
    let packing = docs::Packing::of(
        "FMI 3.0",
        &xml,
        model_description::element_name,
        &libraries,
        systems,
    );
    write_documented::<M>(out_dir, &packing, &libraries)
}
