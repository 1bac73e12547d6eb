//! The crate's layering, checked on the source: the FMI layers (`src/fmi/`, FMI 2.0, and
//! `src/fmi3/`, FMI 3.0 over it) are model-free — they import nothing of the crate but
//! themselves, the byte framing and the messages' number format (and FMI 3.0 the FMI 2.0
//! layer, never the other way round) —
//! and no physics module imports an FMI layer, a model's FMU adapter or the analysis tools. The models (`src/stepper/`, the
//! gear pair; `src/drivetrain/*/`) sit on both.

use std::path::{Path, PathBuf};

/// Every `crate::<module>` a Rust file under `dir` names, with the file and line.
fn crate_paths(dir: &Path) -> Vec<(PathBuf, usize, String)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let text = std::fs::read_to_string(&path).unwrap();
                for (n, line) in text.lines().enumerate() {
                    let mut rest = line;
                    while let Some(i) = rest.find("crate::") {
                        let after = &rest[i + "crate::".len()..];
                        let name: String = after
                            .chars()
                            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                            .collect();
                        out.push((path.clone(), n + 1, name));
                        rest = after;
                    }
                }
            }
        }
    }
    out
}

fn src(module: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("src")
        .join(module)
}

#[test]
fn the_fmi_layer_imports_no_model() {
    // Besides itself: the byte framing, the messages' number format, and its own macros
    // (exported at the crate root).
    let allowed = [
        "fmi",
        "framing",
        "text",
        "export_fmi2",
        "fmu_guid",
        "plain_state_snapshots",
    ];
    let bad: Vec<_> = crate_paths(&src("fmi"))
        .into_iter()
        .filter(|(_, _, m)| !allowed.contains(&m.as_str()))
        .collect();
    assert!(bad.is_empty(), "src/fmi names other modules: {bad:?}");
}

#[test]
fn the_fmi3_layer_imports_no_model() {
    // Besides itself: the FMI 2.0 layer it is built on, the byte framing, the macros.
    let allowed = [
        "fmi",
        "fmi3",
        "framing",
        "export_fmi2",
        "export_fmi3",
        "fmu_guid",
        "plain_state_snapshots",
    ];
    let bad: Vec<_> = crate_paths(&src("fmi3"))
        .into_iter()
        .filter(|(_, _, m)| !allowed.contains(&m.as_str()))
        .collect();
    assert!(bad.is_empty(), "src/fmi3 names other modules: {bad:?}");
    // It does use the FMI 2.0 layer (the check reads something).
    assert!(crate_paths(&src("fmi3")).iter().any(|(_, _, m)| m == "fmi"));
}

#[test]
fn no_physics_module_imports_the_fmi_layer_or_a_model() {
    let above = [
        "fmi",
        "fmi3",
        "export_fmi3",
        "stepper",
        "drivetrain",
        "analysis",
        "export_fmi2",
        "fmu_guid",
        "plain_state_snapshots",
    ];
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
        let bad: Vec<_> = crate_paths(&src(physics))
            .into_iter()
            .filter(|(_, _, m)| above.contains(&m.as_str()))
            .collect();
        assert!(
            bad.is_empty(),
            "src/{physics} names a layer above it: {bad:?}"
        );
    }
}

/// The check sees an import when there is one (it cannot pass by reading nothing).
#[test]
fn the_scan_finds_the_models_use_of_the_fmi_layer() {
    let found = crate_paths(&src("drivetrain"));
    assert!(found.iter().any(|(_, _, m)| m == "fmi"), "{found:?}");
}
