//! The workspace's layering (ARCHITECTURE.md), checked on the manifests and the sources:
//! - `crates/interface` depends on no crate of the workspace;
//! - `crates/fmi`, the FMI layer, depends on `crates/interface` alone among them and names no
//!   model (`beveloid::` never appears in it);
//! - the simulation library (this package) has no FMI, command-line or plotting dependency
//!   unless a feature asks for it, and names the FMI layer only in its models' FMU adapters
//!   (`fmu.rs` files, compiled with feature `fmu`);
//! - no physics module names a layer above it (the simulation, the drivetrain models, the
//!   analysis tools, the FMI layer);
//! - an FMU crate (`fmus/<model>`) holds nothing but its model's exports.

use std::path::{Path, PathBuf};

/// The workspace root (this package's folder).
fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Every Rust file under `dir`, recursively.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                out.push(path);
            }
        }
    }
    out.sort();
    out
}

/// Every `<prefix><name>` path a Rust file under `dir` names (outside comments), with the file
/// and line: `prefix` is `crate::` for the modules of the file's own crate, or a crate name
/// followed by `::`.
fn named_paths(dir: &Path, prefix: &str) -> Vec<(PathBuf, usize, String)> {
    let mut out = Vec::new();
    for path in rust_files(dir) {
        let text = std::fs::read_to_string(&path).unwrap();
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            let mut rest = code;
            while let Some(i) = rest.find(prefix) {
                let before = rest[..i].chars().next_back();
                let after = &rest[i + prefix.len()..];
                if !before.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_') {
                    let name: String = after
                        .chars()
                        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                        .collect();
                    out.push((path.clone(), n + 1, name));
                }
                rest = after;
            }
        }
    }
    out
}

/// The `[dependencies]` table of a manifest: each dependency's name and whether it is optional.
fn dependencies(manifest: &Path) -> Vec<(String, bool)> {
    let text = std::fs::read_to_string(manifest).unwrap();
    let mut out = Vec::new();
    let mut inside = false;
    let mut current: Option<(String, String)> = None;
    let flush = |cur: &mut Option<(String, String)>, out: &mut Vec<(String, bool)>| {
        if let Some((name, spec)) = cur.take() {
            out.push((name, spec.contains("optional = true")));
        }
    };
    for line in text.lines() {
        let t = line.trim();
        if t.starts_with('[') && !t.starts_with("[[") && t.ends_with(']') && !t.contains('=') {
            flush(&mut current, &mut out);
            inside = t == "[dependencies]";
            continue;
        }
        if t.starts_with("[[") {
            flush(&mut current, &mut out);
            inside = false;
            continue;
        }
        if !inside || t.starts_with('#') || t.is_empty() {
            continue;
        }
        match t.split_once('=') {
            Some((name, spec)) if !name.trim().starts_with('"') && !line.starts_with(' ') => {
                flush(&mut current, &mut out);
                current = Some((name.trim().to_string(), spec.to_string()));
            }
            _ => {
                if let Some((_, spec)) = current.as_mut() {
                    spec.push_str(t);
                }
            }
        }
    }
    flush(&mut current, &mut out);
    out
}

const WORKSPACE_CRATES: [&str; 4] = [
    "beveloid",
    "beveloid-interface",
    "beveloid-fmi",
    "beveloid-cli",
];

#[test]
fn the_interface_crate_depends_on_no_workspace_crate() {
    let deps = dependencies(&root().join("crates/interface/Cargo.toml"));
    assert!(deps.iter().any(|(d, _)| d == "crc"), "{deps:?}");
    let bad: Vec<_> = deps
        .iter()
        .filter(|(d, _)| WORKSPACE_CRATES.contains(&d.as_str()))
        .collect();
    assert!(bad.is_empty(), "crates/interface depends on {bad:?}");
}

#[test]
fn the_fmi_layer_depends_on_the_interface_alone_and_names_no_model() {
    let deps = dependencies(&root().join("crates/fmi/Cargo.toml"));
    let ours: Vec<_> = deps
        .iter()
        .filter(|(d, _)| WORKSPACE_CRATES.contains(&d.as_str()))
        .map(|(d, _)| d.as_str())
        .collect();
    assert_eq!(ours, ["beveloid-interface"]);
    let models = named_paths(&root().join("crates/fmi/src"), "beveloid::");
    assert!(
        models.is_empty(),
        "crates/fmi names the model library: {models:?}"
    );
}

#[test]
fn the_library_pulls_in_fmi_cli_and_plotting_only_through_features() {
    let deps = dependencies(&root().join("Cargo.toml"));
    for heavy in [
        "beveloid-fmi",
        "clap",
        "plotters",
        "rayon",
        "rustfft",
        "indicatif",
        "toml",
    ] {
        if let Some((_, optional)) = deps.iter().find(|(d, _)| d == heavy) {
            assert!(*optional, "{heavy} is a required dependency of the library");
        }
    }
    assert!(
        deps.iter().any(|(d, o)| d == "beveloid-fmi" && *o),
        "{deps:?}"
    );
    assert!(
        !deps.iter().any(|(d, _)| d == "clap"),
        "the CLI's parser in the library"
    );
}

#[test]
fn the_library_names_the_fmi_layer_only_in_its_fmu_adapters() {
    let uses = named_paths(&root().join("src"), "beveloid_fmi::");
    assert!(
        !uses.is_empty(),
        "the scan finds the adapters' use of the FMI layer"
    );
    let bad: Vec<_> = uses
        .iter()
        .filter(|(f, _, _)| {
            let in_adapter = f.file_name().is_some_and(|n| n == "fmu.rs");
            let in_analysis = f.starts_with(root().join("src/analysis"));
            !(in_adapter || in_analysis)
        })
        .collect();
    assert!(
        bad.is_empty(),
        "beveloid_fmi outside the FMU adapters: {bad:?}"
    );
    // Each adapter module is compiled with feature `fmu` only.
    for parent in ["src/simulation/mod.rs", "src/drivetrain/motor/mod.rs"] {
        let text = std::fs::read_to_string(root().join(parent)).unwrap();
        assert!(
            text.contains("#[cfg(feature = \"fmu\")]\npub mod fmu;"),
            "{parent} compiles its adapter without the fmu feature"
        );
    }
}

#[test]
fn no_physics_module_names_a_layer_above_it() {
    // The variable-table types (`crate::variables`, from crates/interface) sit below the physics.
    let above = ["simulation", "drivetrain", "analysis"];
    for physics in [
        "geometry",
        "stiffness",
        "surface",
        "friction",
        "mesh",
        "dynamics",
        "solver",
        "params",
    ] {
        let dir = root().join("src").join(physics);
        let mut bad: Vec<_> = named_paths(&dir, "crate::")
            .into_iter()
            .filter(|(_, _, m)| above.contains(&m.as_str()))
            .collect();
        bad.extend(named_paths(&dir, "beveloid_fmi::"));
        assert!(
            bad.is_empty(),
            "src/{physics} names a layer above it: {bad:?}"
        );
    }
}

#[test]
fn an_fmu_crate_holds_only_its_exports() {
    for fmu in [
        "beveloid_gear",
        "drive_motor",
        "flexible_shaft",
        "marine_propeller",
    ] {
        let lib = root().join("fmus").join(fmu).join("src/lib.rs");
        let text = std::fs::read_to_string(&lib).unwrap();
        let code: Vec<_> = text
            .lines()
            .filter(|l| !l.trim().is_empty() && !l.trim_start().starts_with("//"))
            .collect();
        assert_eq!(code.len(), 2, "{}: {code:?}", lib.display());
        assert!(
            code[0].starts_with("beveloid_fmi::export_fmi2!("),
            "{code:?}"
        );
        assert!(
            code[1].starts_with("beveloid_fmi::export_fmi3!("),
            "{code:?}"
        );
        assert_eq!(
            rust_files(&root().join("fmus").join(fmu).join("src")).len(),
            1
        );
    }
}

/// The scans see what is there (they cannot pass by reading nothing).
#[test]
fn the_scans_find_what_is_there() {
    let found = named_paths(&root().join("src/drivetrain"), "beveloid_fmi::");
    assert!(found.iter().any(|(_, _, m)| m == "fmi"), "{found:?}");
    let inner = named_paths(&root().join("src/dynamics"), "crate::");
    assert!(inner.iter().any(|(_, _, m)| m == "params"), "{inner:?}");
    let deps = dependencies(&root().join("crates/cli/Cargo.toml"));
    assert!(deps.iter().any(|(d, o)| d == "clap" && !o), "{deps:?}");
}
