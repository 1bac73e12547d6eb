//! Packs an `.fmu`: `modelDescription.xml` at the root, one shared library per platform under
//! `binaries/<platform>/<modelIdentifier>.<ext>`, `documentation/index.html`. Entry names use
//! forward slashes; timestamps are fixed, so the same inputs give the same archive.

use super::{docs, model_description, FmuModel};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

/// An FMI 2.0 platform: its folder under `binaries/` and how its shared libraries are named.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Platform {
    /// The folder name of the FMI 2.0 standard (`linux64`, `win64`, ...).
    pub folder: &'static str,
    /// The library extension without the dot (`so`, `dll`, `dylib`).
    pub ext: &'static str,
    /// The prefix cargo gives a cdylib on this platform (`lib` except on Windows).
    pub cargo_prefix: &'static str,
    /// The operating system and processor, as the FMU's documentation names them.
    pub system: &'static str,
}

impl Platform {
    /// Linux on x86_64.
    pub const LINUX64: Platform = Platform {
        folder: "linux64",
        ext: "so",
        cargo_prefix: "lib",
        system: "Linux, x86_64",
    };
    /// Windows on x86_64.
    pub const WIN64: Platform = Platform {
        folder: "win64",
        ext: "dll",
        cargo_prefix: "",
        system: "Windows, x86_64",
    };
    /// macOS on x86_64 (not built by this project: no SDK on its build machines).
    pub const DARWIN64: Platform = Platform {
        folder: "darwin64",
        ext: "dylib",
        cargo_prefix: "lib",
        system: "macOS, x86_64",
    };
    /// The platforms this packer knows, by folder name.
    pub const ALL: [Platform; 3] = [Self::LINUX64, Self::WIN64, Self::DARWIN64];

    /// The platform named by its FMI folder (`linux64`, `win64`, `darwin64`).
    pub fn by_folder(folder: &str) -> Option<Platform> {
        Self::ALL.into_iter().find(|p| p.folder == folder)
    }

    /// The file name cargo gives the cdylib of `model_identifier` on this platform.
    pub fn cargo_library(&self, model_identifier: &str) -> String {
        format!("{}{model_identifier}.{}", self.cargo_prefix, self.ext)
    }
}

/// The platform of the build target, if this packer knows it.
pub fn host_platform() -> Option<Platform> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => Some(Platform::LINUX64),
        ("macos", "x86_64") => Some(Platform::DARWIN64),
        ("windows", "x86_64") => Some(Platform::WIN64),
        _ => None,
    }
}

/// The FMI platform folder and library extension of the build target, if FMI 2.0 names one.
pub fn platform() -> Option<(&'static str, &'static str)> {
    host_platform().map(|p| (p.folder, p.ext))
}

/// Writes `<out_dir>/<modelIdentifier>.fmu` with the host platform's library and returns its
/// path.
pub fn pack<M: FmuModel>(library: &Path, out_dir: &Path) -> io::Result<PathBuf> {
    let platform = host_platform().ok_or_else(|| {
        io::Error::new(
            io::ErrorKind::Unsupported,
            "FMI 2.0 names no platform folder for this target",
        )
    })?;
    pack_platforms::<M>(&[(platform, library.to_path_buf())], out_dir)
}

/// Writes `<out_dir>/<modelIdentifier>.fmu` with one library per platform and returns its path.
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
    let mut libraries = Vec::with_capacity(binaries.len());
    for (platform, library) in binaries {
        let data = std::fs::read(library)
            .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", library.display())))?;
        let name = format!("binaries/{}/{id}.{}", platform.folder, platform.ext);
        if libraries.iter().any(|(n, _)| *n == name) {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("two binaries for {}", platform.folder),
            ));
        }
        libraries.push((name, data));
    }
    let xml = model_description::packed_model_description::<M>();
    let systems = binaries.iter().map(|(p, _)| p.system);
    let packing = docs::Packing::of(
        "FMI 2.0",
        &xml,
        super::instance::type_name,
        &libraries,
        systems,
    );
    write_documented::<M>(out_dir, &packing, &libraries)
}

/// [`write_archive`] with the model description and the `documentation/index.html` of
/// `packing` ([`docs::index_html`]). Shared by the FMI 2.0 and FMI 3.0 packers.
pub fn write_documented<M: FmuModel>(
    out_dir: &Path,
    packing: &docs::Packing,
    libraries: &[(String, Vec<u8>)],
) -> io::Result<PathBuf> {
    let (id, html) = (M::info().model_identifier, docs::index_html::<M>(packing));
    write_archive(out_dir, id, packing.model_description, &html, libraries)
}

/// Writes `<out_dir>/<id>.fmu` (through a temporary file, renamed when complete): the model
/// description, `documentation/index.html` and the libraries (archive path, bytes), in that
/// order, with fixed timestamps. Shared by the FMI 2.0 and FMI 3.0 packers.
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
