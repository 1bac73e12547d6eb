//! The physics uses the pure-Rust `libm` for transcendental functions, never the `f64` methods
//! that call the platform's C math library (glibc's, mingw-w64's and msvcrt's differ in the last
//! bit, and the adaptive solver turns that into different trajectories): the FMUs give the same
//! bits on every platform (`tests/python/test_platforms.py` compares linux64 and win64 under
//! wine). This test fails on any such method call in the modules an FMU runs.

use std::path::Path;

/// Methods of f64 that call the C math library (sqrt, abs, floor, mul_add, powi, ... are exact or
/// Rust's own, and allowed; `f64::log(base)` is left out, its name is the logger's).
const PLATFORM_MATH: [&str; 20] = [
    "sin", "cos", "tan", "exp", "exp2", "ln", "log10", "log2", "powf", "atan", "atan2", "asin",
    "acos", "sinh", "cosh", "tanh", "sin_cos", "exp_m1", "ln_1p", "cbrt",
];

/// The source folders (and files) whose code runs inside an FMU.
const FMU_CODE: [&str; 13] = [
    "src/geometry",
    "src/stiffness",
    "src/surface",
    "src/friction",
    "src/mesh",
    "src/dynamics",
    "src/solver",
    "src/simulation",
    "src/drivetrain",
    "src/params",
    "crates/fmi/src",
    "crates/interface/src",
    "fmus",
];

fn platform_math_calls(code: &str) -> Vec<String> {
    let mut found = Vec::new();
    for (n, line) in code.lines().enumerate() {
        let line = line.split("//").next().unwrap_or("");
        for f in PLATFORM_MATH {
            let call = format!(".{f}(");
            let mut rest = line;
            while let Some(at) = rest.find(&call) {
                // `libm::sin(` is fine: the call must be a method call on a value.
                let before = &rest[..at];
                if !before.ends_with("libm:") {
                    found.push(format!("line {}: .{f}(", n + 1));
                }
                rest = &rest[at + call.len()..];
            }
        }
    }
    found
}

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    if dir.is_file() {
        out.push(dir.to_path_buf());
        return;
    }
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

#[test]
fn fmu_code_calls_no_platform_math() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for dir in FMU_CODE {
        rust_files(&root.join(dir), &mut files);
    }
    assert!(files.len() > 20, "{} files", files.len());
    let mut offenders = Vec::new();
    for file in files {
        let name = file.file_name().unwrap().to_string_lossy();
        // Unit tests compare against references computed any way they like.
        if name == "tests.rs" || name.ends_with("_tests.rs") {
            continue;
        }
        let code = std::fs::read_to_string(&file).unwrap();
        // Code after `#[cfg(test)]` is a test module.
        let code = code.split("#[cfg(test)]").next().unwrap_or("");
        for hit in platform_math_calls(code) {
            offenders.push(format!(
                "{}: {hit}",
                file.strip_prefix(root).unwrap().display()
            ));
        }
    }
    assert!(
        offenders.is_empty(),
        "use libm:: instead of the platform's math:\n{}",
        offenders.join("\n")
    );
}

#[test]
fn the_scan_finds_a_platform_call() {
    assert_eq!(
        platform_math_calls("let y = (a * b).exp() + libm::exp(c);").len(),
        1
    );
    assert!(platform_math_calls("let y = libm::sin(x); // x.sin()").is_empty());
    assert_eq!(platform_math_calls("v.powf(2.0).ln()").len(), 2);
}
