//! The variable table as Markdown (committed as `variables.md` beside each model, and in docs/fmu.md) and HTML (the
//! FMU's `documentation/index.html`), from the same table as the model description.

use super::model_description::{causality, format_value, start_value, variability};
use super::{FmuModel, Standard};
use crate::fmi::variables::{Access, VarType};

/// Header and rows: vr, name, type, causality, variability, unit (display unit), start,
/// allowed range, description; types named as `standard` names them (FMI 2.0's `Real` or
/// FMI 3.0's `Float64`).
pub fn rows<M: FmuModel>(standard: Standard) -> (Vec<&'static str>, Vec<Vec<String>>) {
    let header = vec![
        "vr",
        "name",
        "type",
        "causality",
        "variability",
        "unit",
        "start",
        "range",
        "description",
    ];
    let rows = M::variables()
        .iter()
        .enumerate()
        .map(|(vr, v)| {
            let unit = match (v.unit.name(), v.display_unit) {
                ("1", _) => String::new(),
                (u, Some(d)) => format!("{u} ({d})"),
                (u, None) => u.to_string(),
            };
            let range = match v.access {
                Access::Param { bounds, .. } if v.ty != VarType::Boolean => {
                    bounds.describe_with(|x| format_value(v, x))
                }
                _ => String::new(),
            };
            vec![
                vr.to_string(),
                v.name.to_string(),
                standard.type_name(v.ty).to_string(),
                causality(v).to_string(),
                variability(v).to_string(),
                unit,
                start_value::<M>(v).unwrap_or_default(),
                range,
                v.description.to_string(),
            ]
        })
        .collect();
    (header, rows)
}

/// The Markdown table (committed as `variables.md` beside the model, e.g. `src/stepper/`).
pub fn variables_markdown<M: FmuModel>() -> String {
    let (header, rows) = rows::<M>(Standard::Fmi2);
    let esc = |s: &str| s.replace('|', "\\|");
    let mut md = format!(
        "# Variables of the {} FMU\n\nGenerated from the FMU's variable table (the file `variables.rs` or the \
         folder `variables/` in the model's folder); value reference = vr. Values in SI units; start values are the defaults.\n\n",
        M::info().model_identifier
    );
    md += &format!("| {} |\n", header.join(" | "));
    md += &format!("|{}\n", "---|".repeat(header.len()));
    for r in rows {
        let cells: Vec<String> = r.iter().map(|c| esc(c)).collect();
        md += &format!("| {} |\n", cells.join(" | "));
    }
    md
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// What one archive holds, for its `documentation/index.html`.
pub struct Packing<'a> {
    /// The standard of the archive.
    pub standard: Standard,
    /// The model description packed beside it (the interfaces are read from it).
    pub model_description: &'a str,
    /// One entry per packed library: its archive path, the system it is for (e.g. "Linux,
    /// x86_64") and its bytes (for the C-library requirement they state).
    pub binaries: Vec<(&'a str, &'a str, &'a [u8])>,
}

impl<'a> Packing<'a> {
    /// The packing of `libraries` (archive path, bytes), the i-th built for `systems[i]`.
    pub fn of(
        standard: Standard,
        model_description: &'a str,
        libraries: &'a [(String, Vec<u8>)],
        systems: impl IntoIterator<Item = &'a str>,
    ) -> Self {
        Self {
            standard,
            model_description,
            binaries: libraries
                .iter()
                .zip(systems)
                .map(|((name, data), system)| (name.as_str(), system, data.as_slice()))
                .collect(),
        }
    }
}

/// The interfaces a model description declares, in the standard's words.
pub fn interfaces(model_description: &str) -> Vec<&'static str> {
    [
        ("<CoSimulation", "Co-Simulation"),
        ("<ModelExchange", "Model Exchange"),
    ]
    .into_iter()
    .filter(|(element, _)| model_description.contains(element))
    .map(|(_, name)| name)
    .collect()
}

/// The newest glibc symbol version an ELF library references (`GLIBC_2.17` gives "2.17"), read
/// from its version strings: the oldest glibc it runs on. None for a library that names none
/// and for a file that is not ELF.
pub fn glibc_requirement(library: &[u8]) -> Option<String> {
    const TAG: &[u8] = b"GLIBC_2.";
    if !library.starts_with(b"\x7fELF") {
        return None; // a Windows DLL or a Mach-O library needs no glibc
    }
    let mut newest: Option<Vec<u32>> = None;
    let starts =
        (0..library.len().saturating_sub(TAG.len())).filter(|&i| library[i..].starts_with(TAG));
    for start in starts {
        let rest = &library[start + TAG.len() - 2..];
        let end = rest
            .iter()
            .position(|b| !(b.is_ascii_digit() || *b == b'.'))
            .unwrap_or(rest.len());
        let version: Option<Vec<u32>> = std::str::from_utf8(&rest[..end])
            .ok()
            .and_then(|v| v.split('.').map(|n| n.parse().ok()).collect());
        if let Some(v) = version.filter(|v| v.len() >= 2) {
            if newest.as_ref().map_or(true, |n| v > *n) {
                newest = Some(v);
            }
        }
    }
    newest.map(|v| v.iter().map(u32::to_string).collect::<Vec<_>>().join("."))
}

/// The newest minimum macOS version among the slices of a Mach-O library (thin or universal),
/// read from each slice's `LC_BUILD_VERSION` (or `LC_VERSION_MIN_MACOSX`) load command: "11.0"
/// for a library built for macOS 11.0 and later. None for a file that is not Mach-O.
pub fn macos_requirement(library: &[u8]) -> Option<String> {
    let be = |at: usize| -> Option<u32> {
        Some(u32::from_be_bytes(
            library.get(at..at + 4)?.try_into().ok()?,
        ))
    };
    let slices: Vec<usize> = match be(0)? {
        0xCAFE_BABE => (0..be(4)? as usize)
            .map(|k| be(8 + 20 * k + 8).map(|o| o as usize))
            .collect::<Option<_>>()?,
        _ => vec![0],
    };
    let mut newest: Option<u32> = None;
    for base in slices {
        let le = |at: usize| -> Option<u32> {
            Some(u32::from_le_bytes(
                library.get(base + at..base + at + 4)?.try_into().ok()?,
            ))
        };
        if le(0)? != 0xFEED_FACF {
            return None; // not a 64-bit little-endian Mach-O slice
        }
        let mut at = 32;
        for _ in 0..le(16)? {
            let (cmd, size) = (le(at)?, le(at + 4)? as usize);
            let minos = match cmd {
                0x32 if le(at + 8)? == 1 => le(at + 12), // LC_BUILD_VERSION, platform macOS
                0x24 => le(at + 8),                      // LC_VERSION_MIN_MACOSX
                _ => None,
            };
            if let Some(v) = minos {
                newest = Some(newest.map_or(v, |n| n.max(v)));
            }
            at += size.max(8);
        }
    }
    newest.map(|v| {
        let (major, minor, patch) = (v >> 16, (v >> 8) & 0xFF, v & 0xFF);
        match patch {
            0 => format!("{major}.{minor}"),
            _ => format!("{major}.{minor}.{patch}"),
        }
    })
}

/// `documentation/index.html` of one archive: the description, the standard and interfaces
/// the packed model description declares, the binaries actually packed, the model's user guide
/// (drive modes, connections, communication step, ...) and the variable table, all generated
/// from the tables the model description comes from.
pub fn index_html<M: FmuModel>(packing: &Packing) -> String {
    let info = M::info();
    let (header, rows) = rows::<M>(packing.standard);
    let mut h = format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{id}</title></head><body>\n\
         <h1>{name} ({id})</h1>\n<p>{desc}</p>\n<p>{standard}: {interfaces}; model version \
         {version}. Values in SI units.</p>\n",
        id = html_escape(info.model_identifier),
        name = html_escape(info.model_name),
        desc = html_escape(info.description),
        standard = packing.standard.name(),
        interfaces = interfaces(packing.model_description).join(" and "),
        version = super::model_description::VERSION,
    );
    h += "<h2>Binaries in this FMU</h2>\n<ul>\n";
    for (path, system, bytes) in &packing.binaries {
        let libc = match (glibc_requirement(bytes), macos_requirement(bytes)) {
            (Some(v), _) => format!(", needs glibc {v} or later"),
            (None, Some(v)) => format!(
                ", needs macOS {v} or later (built and checked here, never run: no macOS \
                 machine tests it)"
            ),
            (None, None) => String::new(),
        };
        h += &format!(
            "<li><code>{}</code>: {}{libc}</li>\n",
            html_escape(path),
            html_escape(system)
        );
    }
    h += "</ul>\n<p>Every binary is built from the same Rust sources with the same pure-Rust \
          math library; the Linux and Windows ones are tested to give the same numbers.</p>\n";
    for (heading, paragraphs) in info.user_guide {
        h += &format!("<h2>{}</h2>\n", html_escape(heading));
        for p in paragraphs.iter() {
            h += &format!("<p>{}</p>\n", html_escape(p));
        }
    }
    h += "<h2>Variables</h2>\n<table border=\"1\">\n<tr>";
    for c in header {
        h += &format!("<th>{c}</th>");
    }
    h += "</tr>\n";
    for r in rows {
        h += "<tr>";
        for c in r {
            h += &format!("<td>{}</td>", html_escape(&c));
        }
        h += "</tr>\n";
    }
    h += "</table>\n</body></html>\n";
    h
}
