//! Error messages name only variables that exist: a message that tells the user to change
//! `pinion.tip_clearance_coefficient` when the variable is `mesh.tip_clearance_coefficient` sends
//! them looking for nothing.
//!
//! - every string literal in `src/` (outside test code) is scanned for dotted names of the
//!   variable groups (`mesh.x`, `pinion.x`, `{name}.x`, ...): each must be a variable of one of the
//!   four FMUs (after [`variable_names`], which the gear's model building applies to geometry
//!   messages), or the prefix of some;
//! - every gear parameter at each end of its range (and just inside an open end) is given to the
//!   model builder: every dotted name in each error message must be a variable.

use beveloid::drivetrain::motor::MotorFmu;
use beveloid::drivetrain::propeller::PropellerFmu;
use beveloid::drivetrain::shaft::ShaftFmu;
use beveloid::params::Params;
use beveloid::simulation::fmu::GearFmu;
use beveloid::simulation::variables::{self};
use beveloid::simulation::{variable_names, Simulation};
use beveloid::variables::Access;
use beveloid_fmi::fmi::FmuModel;
use std::collections::BTreeSet;
use std::path::Path;

fn all_names() -> BTreeSet<String> {
    let mut names = BTreeSet::new();
    names.extend(GearFmu::variables().iter().map(|v| v.name.to_string()));
    names.extend(PropellerFmu::variables().iter().map(|v| v.name.to_string()));
    names.extend(MotorFmu::variables().iter().map(|v| v.name.to_string()));
    names.extend(ShaftFmu::variables().iter().map(|v| v.name.to_string()));
    names
}

/// Whether `token` is a variable or the prefix of one ("mesh.pair1" of
/// "mesh.pair1.friction_coefficient").
fn exists(names: &BTreeSet<String>, token: &str) -> bool {
    names.contains(token) || names.iter().any(|n| n.starts_with(&format!("{token}.")))
}

/// The dotted names in `text` whose first part is a variable group (or a `{placeholder}`):
/// maximal runs `a.b(.c)*` of identifier characters.
fn dotted_names(text: &str, groups: &BTreeSet<String>) -> Vec<String> {
    let is_id = |c: char| c.is_ascii_alphanumeric() || c == '_' || c == '{' || c == '}';
    let mut out = Vec::new();
    for word in text.split(|c: char| !(is_id(c) || c == '.')) {
        let word = word.trim_matches('.');
        let parts: Vec<&str> = word.split('.').collect();
        if parts.len() < 2 || parts.iter().any(|p| p.is_empty()) {
            continue;
        }
        let head = parts[0];
        // `{name}` is the gear's name in the geometry's messages ("pinion" or "gear").
        let placeholder = head == "{name}";
        if !(groups.contains(head) || placeholder) {
            continue;
        }
        // `{name}.{field}`: both parts unknown here (covered by the boundary test).
        if parts[1..].iter().any(|p| p.contains('{')) {
            continue;
        }
        out.push(word.to_string());
    }
    out
}

/// Where the inline test module of a file starts (`#[cfg(test)]` before `mod x {`), if any.
fn inline_tests(src: &str) -> Option<usize> {
    src.match_indices("#[cfg(test)]")
        .map(|(i, _)| i)
        .find(|&i| {
            let rest = src[i + "#[cfg(test)]".len()..].trim_start();
            rest.starts_with("mod ") && rest.lines().next().is_some_and(|l| l.contains('{'))
        })
}

/// The string literals of Rust source (normal, raw and byte strings), without comments, char
/// literals and test code (an inline `#[cfg(test)] mod tests { ... }` to the end of the file;
/// test files are left out by [`rust_files`]).
fn string_literals(src: &str) -> Vec<String> {
    let src = &src[..inline_tests(src).unwrap_or(src.len())];
    let c: Vec<char> = src.chars().collect();
    let (mut i, mut out) = (0, Vec::new());
    while i < c.len() {
        match c[i] {
            '/' if c.get(i + 1) == Some(&'/') => {
                while i < c.len() && c[i] != '\n' {
                    i += 1;
                }
            }
            '/' if c.get(i + 1) == Some(&'*') => {
                i += 2;
                while i + 1 < c.len() && !(c[i] == '*' && c[i + 1] == '/') {
                    i += 1;
                }
                i += 2;
            }
            '\'' => {
                // A char literal ('x', '\n', '\''), else a lifetime.
                if c.get(i + 1) == Some(&'\\') {
                    i += 2;
                    while i < c.len() && c[i] != '\'' {
                        i += 1;
                    }
                    i += 1;
                } else if c.get(i + 2) == Some(&'\'') {
                    i += 3;
                } else {
                    i += 1;
                }
            }
            'r' if (c.get(i + 1) == Some(&'"') || c.get(i + 1) == Some(&'#'))
                && (i == 0 || !(c[i - 1].is_alphanumeric() || c[i - 1] == '_')) =>
            {
                let mut j = i + 1;
                let mut hashes = 0;
                while c.get(j) == Some(&'#') {
                    hashes += 1;
                    j += 1;
                }
                if c.get(j) != Some(&'"') {
                    i += 1;
                    continue;
                }
                let start = j + 1;
                let close: String = std::iter::once('"')
                    .chain("#".repeat(hashes).chars())
                    .collect();
                let rest: String = c[start..].iter().collect();
                let end = rest.find(&close).unwrap_or(rest.len());
                out.push(rest[..end].to_string());
                i = start + rest[..end].chars().count() + close.len();
            }
            '"' => {
                let mut s = String::new();
                i += 1;
                while i < c.len() && c[i] != '"' {
                    if c[i] == '\\' {
                        i += 1;
                        if c.get(i) == Some(&'\n') {
                            // A line continuation: the next line's indentation is skipped.
                            while i + 1 < c.len() && c[i + 1].is_whitespace() {
                                i += 1;
                            }
                            i += 1;
                            continue;
                        }
                    }
                    if let Some(&ch) = c.get(i) {
                        s.push(ch);
                    }
                    i += 1;
                }
                out.push(s);
                i += 1;
            }
            _ => i += 1,
        }
    }
    out
}

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs")
            && !path.to_string_lossy().ends_with("tests.rs")
        {
            out.push(path);
        }
    }
}

#[test]
fn the_scanner_finds_literals_and_names() {
    let src = r##"
        // "pinion.in_a_comment"
        let a = '"'; let b = '\''; fn f<'a>(x: &'a str) {}
        format!("{name}.teeth = {} and mesh.face_width, see solver.max_step.", 1);
        r#"raw "gear.mass""#; "multi \
             line"
    "##;
    assert_eq!(
        string_literals("\"a\" #[cfg(test)]\nmod tests;\n\"b\""),
        ["a", "b"]
    );
    assert_eq!(
        string_literals("\"a\" #[cfg(test)]\nmod tests {\n\"b\" }"),
        ["a"]
    );
    let lits = string_literals(src);
    assert_eq!(
        lits,
        [
            "{name}.teeth = {} and mesh.face_width, see solver.max_step.",
            "raw \"gear.mass\"",
            "multi line"
        ]
    );
    let groups: BTreeSet<String> = ["mesh", "solver", "gear"].map(String::from).into();
    assert_eq!(
        dotted_names(&lits[0], &groups),
        ["{name}.teeth", "mesh.face_width", "solver.max_step"]
    );
    assert_eq!(dotted_names(&lits[1], &groups), ["gear.mass"]);
}

#[test]
fn message_strings_in_the_sources_name_only_existing_variables() {
    let names = all_names();
    let groups: BTreeSet<String> = names
        .iter()
        .map(|n| n.split('.').next().unwrap().to_string())
        .collect();
    let mut files = Vec::new();
    rust_files(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    let (mut checked, mut missing) = (0, Vec::new());
    for file in &files {
        let src = std::fs::read_to_string(file).unwrap();
        for lit in string_literals(&src) {
            for token in dotted_names(&lit, &groups) {
                checked += 1;
                let ok = match token.split_once('.') {
                    // A gear's field named through a placeholder ("{name}.teeth"): it must be a
                    // variable of both gears, or a shared field that `variable_names` renames.
                    Some(("{name}", field)) => ["pinion", "gear"]
                        .iter()
                        .all(|g| exists(&names, &variable_names(&format!("{g}.{field}")))),
                    _ => exists(&names, &variable_names(&token)),
                };
                if !ok {
                    missing.push(format!("{}: {token}", file.display()));
                }
            }
        }
    }
    assert!(
        checked > 50,
        "only {checked} names found: the scan is broken"
    );
    assert!(
        missing.is_empty(),
        "messages name variables that do not exist: {missing:#?}"
    );
}

/// The dotted names of variable groups in a message, each of which must exist.
fn check_message(names: &BTreeSet<String>, groups: &BTreeSet<String>, what: &str, e: &str) {
    for token in dotted_names(e, groups) {
        assert!(
            exists(names, &token),
            "{what}: the message names {token}, which is no variable: {e}"
        );
    }
}

#[test]
fn parameters_at_their_bounds_give_messages_naming_existing_variables() {
    let names = all_names();
    let groups: BTreeSet<String> = names
        .iter()
        .map(|n| n.split('.').next().unwrap().to_string())
        .collect();
    // A small table keeps each build cheap; roughness and friction on, so every part of the
    // model is built.
    let mut base = Params::default();
    variables::set_by_name(&mut base, "mesh.table_resolution", 16.0).unwrap();
    variables::set_by_name(&mut base, "mesh.slices", 2.0).unwrap();
    let mut refused = 0;
    for var in variables::variables() {
        let Access::Param { bounds, .. } = var.access else {
            continue;
        };
        let step = |v: f64, up: bool| match (v == 0.0, up) {
            (true, true) => f64::MIN_POSITIVE,
            (true, false) => -f64::MIN_POSITIVE,
            _ => v + v.abs() * if up { 1e-12 } else { -1e-12 },
        };
        let candidates = [
            bounds.min,
            bounds.max,
            step(bounds.min, true),
            step(bounds.max, false),
        ];
        for v in candidates {
            if !v.is_finite() || !bounds.contains(v) {
                continue;
            }
            let mut p = base.clone();
            if variables::set_by_name(&mut p, var.name, v).is_err() {
                continue;
            }
            let what = format!("{} = {v}", var.name);
            if let Err(e) = Simulation::new(p.clone()) {
                refused += 1;
                let e = e.to_string();
                check_message(&names, &groups, &what, &e);
            }
            if let Err(e) = GearFmu::exit_initialization(p, 0.0, None) {
                check_message(&names, &groups, &what, &e.to_string());
            }
        }
    }
    assert!(refused > 0, "no bound was refused: nothing was checked");
    // The case of the report: c* = 1 passed the table's [0, 1] and was refused by the geometry's
    // [0, 1); the one declared range now refuses it when set, naming its range.
    let mut p = base;
    let e =
        variables::set_by_name(&mut p, "mesh.tip_clearance_coefficient", 1.0).expect_err("refused");
    assert_eq!(
        e.to_string(),
        "mesh.tip_clearance_coefficient = 1: out of range, allowed [0.1, 0.5]"
    );
}
