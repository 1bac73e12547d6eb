//! Packs an `.fmu` of either standard: `modelDescription.xml` at the root, one shared library per
//! platform under `binaries/<platform>/<modelIdentifier>.<ext>` (FMI 2.0's `linux64`, FMI 3.0's
//! `x86_64-linux`: one [`Platform`] table carries both), `documentation/index.html`. Entry names use
//! forward slashes; timestamps are fixed, so the same inputs give the same archive.

use super::{docs, model_description, FmuModel, Standard};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

/// A platform of the FMUs: its folder under `binaries/` in each standard and how its shared
/// libraries are named. One table for both standards, so an FMI 2.0 and an FMI 3.0 archive of
/// the same libraries agree on what each library is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Platform {
    /// The folder name of the FMI 2.0 standard (`linux64`, `win64`, ...); None where FMI 2.0
    /// names none (64-bit ARM Linux).
    pub folder: Option<&'static str>,
    /// The platform tuple of the FMI 3.0 standard (`x86_64-linux`, ...); None where FMI 3.0
    /// names none (a universal macOS library: FMI 3.0 has one folder per processor).
    pub tuple: Option<&'static str>,
    /// The library extension without the dot (`so`, `dll`, `dylib`).
    pub ext: &'static str,
    /// The prefix cargo gives a cdylib on this platform (`lib` except on Windows).
    pub cargo_prefix: &'static str,
    /// The operating system and processor, as the FMU's documentation names them.
    pub system: &'static str,
    /// `std::env::consts::{OS, ARCH}` of the builds that run on this platform.
    pub os_arch: &'static [(&'static str, &'static str)],
}

impl Platform {
    /// Linux on x86_64.
    pub const LINUX64: Platform = Platform {
        folder: Some("linux64"),
        tuple: Some("x86_64-linux"),
        ext: "so",
        cargo_prefix: "lib",
        system: "Linux, x86_64",
        os_arch: &[("linux", "x86_64")],
    };
    /// Windows on x86_64.
    pub const WIN64: Platform = Platform {
        folder: Some("win64"),
        tuple: Some("x86_64-windows"),
        ext: "dll",
        cargo_prefix: "",
        system: "Windows, x86_64",
        os_arch: &[("windows", "x86_64")],
    };
    /// Linux on 64-bit ARM (FMI 2.0 names no folder for it).
    pub const AARCH64_LINUX: Platform = Platform {
        folder: None,
        tuple: Some("aarch64-linux"),
        ext: "so",
        cargo_prefix: "lib",
        system: "Linux, 64-bit ARM (aarch64)",
        os_arch: &[("linux", "aarch64")],
    };
    /// macOS, FMI 2.0's one folder for both processors: a universal library of x86_64 and
    /// arm64 (scripts/build-fmu.sh joins the two thin ones).
    pub const DARWIN64: Platform = Platform {
        folder: Some("darwin64"),
        tuple: None,
        ext: "dylib",
        cargo_prefix: "lib",
        system: "macOS, x86_64 and arm64 (one universal library)",
        os_arch: &[("macos", "x86_64"), ("macos", "aarch64")],
    };
    /// macOS on x86_64 (FMI 3.0).
    pub const X86_64_DARWIN: Platform = Platform {
        folder: None,
        tuple: Some("x86_64-darwin"),
        ext: "dylib",
        cargo_prefix: "lib",
        system: "macOS, x86_64",
        os_arch: &[("macos", "x86_64")],
    };
    /// macOS on Apple silicon (FMI 3.0).
    pub const AARCH64_DARWIN: Platform = Platform {
        folder: None,
        tuple: Some("aarch64-darwin"),
        ext: "dylib",
        cargo_prefix: "lib",
        system: "macOS, arm64 (Apple silicon)",
        os_arch: &[("macos", "aarch64")],
    };
    /// The platforms this packer knows.
    pub const ALL: [Platform; 6] = [
        Self::LINUX64,
        Self::WIN64,
        Self::AARCH64_LINUX,
        Self::DARWIN64,
        Self::X86_64_DARWIN,
        Self::AARCH64_DARWIN,
    ];

    /// The folder under `binaries/` in `standard`, if it names one.
    pub fn dir(&self, standard: Standard) -> Option<&'static str> {
        match standard {
            Standard::Fmi2 => self.folder,
            Standard::Fmi3 => self.tuple,
        }
    }

    /// The platform named by its FMI 2.0 folder (`linux64`, `win64`, `darwin64`).
    pub fn by_folder(folder: &str) -> Option<Platform> {
        Self::ALL.into_iter().find(|p| p.folder == Some(folder))
    }

    /// The platform named by its FMI 3.0 tuple (`x86_64-linux`, ...).
    pub fn by_tuple(tuple: &str) -> Option<Platform> {
        Self::ALL.into_iter().find(|p| p.tuple == Some(tuple))
    }

    /// The file name cargo gives the cdylib of `model_identifier` on this platform.
    pub fn cargo_library(&self, model_identifier: &str) -> String {
        format!("{}{model_identifier}.{}", self.cargo_prefix, self.ext)
    }
}

/// The platform of the build target, if this packer knows it and `standard` names it.
pub fn host_in(standard: Standard) -> Option<Platform> {
    let host = (std::env::consts::OS, std::env::consts::ARCH);
    Platform::ALL
        .into_iter()
        .find(|p| p.os_arch.contains(&host) && p.dir(standard).is_some())
}

/// The platform of the build target, if FMI 2.0 names it.
pub fn host_platform() -> Option<Platform> {
    host_in(Standard::Fmi2)
}

/// The FMI 2.0 platform folder and library extension of the build target, if FMI 2.0 names one.
pub fn platform() -> Option<(&'static str, &'static str)> {
    host_platform().and_then(|p| Some((p.folder?, p.ext)))
}

/// Writes `<out_dir>/<modelIdentifier>.fmu` (FMI 2.0) with the host platform's library and
/// returns its path.
pub fn pack<M: FmuModel>(library: &Path, out_dir: &Path) -> io::Result<PathBuf> {
    let platform = host_platform().ok_or_else(|| {
        io::Error::new(
            io::ErrorKind::Unsupported,
            "FMI 2.0 names no platform folder for this target",
        )
    })?;
    pack_platforms::<M>(&[(platform, library.to_path_buf())], out_dir)
}

/// Writes the FMI 2.0 `<out_dir>/<modelIdentifier>.fmu` with one library per platform and
/// returns its path.
pub fn pack_platforms<M: FmuModel>(
    binaries: &[(Platform, PathBuf)],
    out_dir: &Path,
) -> io::Result<PathBuf> {
    pack_in::<M>(Standard::Fmi2, binaries, out_dir)
}

/// Writes `<out_dir>/<modelIdentifier>.fmu` of `standard` with one library per platform, under
/// `binaries/<the standard's folder>/`, and returns its path.
pub fn pack_in<M: FmuModel>(
    standard: Standard,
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
    let mut libraries = Vec::with_capacity(binaries.len());
    for (platform, library) in binaries {
        let dir = platform.dir(standard).ok_or_else(|| {
            io::Error::new(
                io::ErrorKind::InvalidInput,
                format!(
                    "{} names no folder for {}",
                    standard.name(),
                    platform.system
                ),
            )
        })?;
        let data = std::fs::read(library)
            .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", library.display())))?;
        let name = format!("binaries/{dir}/{id}.{}", platform.ext);
        if libraries.iter().any(|(n, _)| *n == name) {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("two binaries for {dir}"),
            ));
        }
        libraries.push((name, data));
    }
    let xml = model_description::packed_model_description_in::<M>(standard);
    let systems = binaries.iter().map(|(p, _)| p.system);
    let packing = docs::Packing::of(standard, &xml, &libraries, systems);
    let html = docs::index_html::<M>(&packing);
    write_archive(out_dir, id, &xml, &html, &libraries)
}

/// Writes `<out_dir>/<id>.fmu` (through a temporary file, renamed when complete): the model
/// description, `documentation/index.html` and the libraries (archive path, bytes), in that
/// order, with fixed timestamps.
pub fn write_archive(
    out_dir: &Path,
    id: &str,
    xml: &str,
    html: &str,
    libraries: &[(String, Vec<u8>)],
) -> io::Result<PathBuf> {
    std::fs::create_dir_all(out_dir)?;
    let path = out_dir.join(format!("{id}.fmu"));
    // Written under a temporary name and renamed: an interrupted pack leaves no half FMU.
    let partial = out_dir.join(format!(".{id}.fmu.partial"));
    let mut zip = ZipWriter::new(std::fs::File::create(&partial)?);
    let opts = SimpleFileOptions::default().compression_method(CompressionMethod::Deflated);
    let mut entries: Vec<(String, &[u8], u32)> = vec![
        ("modelDescription.xml".into(), xml.as_bytes(), 0o644),
        ("documentation/index.html".into(), html.as_bytes(), 0o644),
    ];
    for (name, data) in libraries {
        entries.push((name.clone(), data, 0o755));
    }
    for (name, data, mode) in entries {
        zip.start_file(name, opts.unix_permissions(mode))?;
        zip.write_all(data)?;
    }
    zip.finish()?.sync_all()?;
    std::fs::rename(&partial, &path)?;
    Ok(path)
}
