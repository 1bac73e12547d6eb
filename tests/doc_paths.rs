//! Every file or folder of the repository that README.md, ARCHITECTURE.md or a page of docs/
//! names exists: the backticked paths (`src/params/body.rs`, `scripts/test.sh`) and the relative link targets
//! (issue 25 item 4), so that a renamed or removed file cannot leave a page pointing nowhere.
//! Paths with placeholders (`<model>`, `{a,b}`, `*`) and generated output (`out/...`) are not
//! checked.

use std::path::Path;

/// The top-level folders of the repository a path in the docs may start with.
const ROOTS: [&str; 14] = [
    "src/",
    "crates/",
    "tests/",
    "scripts/",
    "docs/",
    "params/",
    "benches/",
    "examples/",
    "fmus/",
    "pybeveloid/",
    "python/",
    "fuzz/",
    "fmi_headers/",
    ".ci/",
];

/// A path a page names: a backticked one (relative to the repository root) or a link target
/// (relative to the page).
#[derive(Debug, PartialEq)]
enum Named {
    Backticked(String),
    Link(String),
}

/// The paths a page names: the first word of each code span that starts with a known folder
/// (a command line names its script first) and every relative link target.
fn named_paths(text: &str) -> Vec<Named> {
    let clean = |p: &str| {
        p.split("::")
            .next()
            .unwrap_or("")
            .trim_end_matches([',', '.', ':', ';'])
            .to_string()
    };
    let plain = |p: &String| !p.is_empty() && !p.contains(['<', '>', '{', '}', '*', '$', '=']);
    let mut out = Vec::new();
    for (i, span) in text.split('`').enumerate() {
        if let Some(word) = span.split_whitespace().next().filter(|_| i % 2 == 1) {
            let word = clean(word);
            if ROOTS.iter().any(|r| word.starts_with(r)) && plain(&word) {
                out.push(Named::Backticked(word));
            }
        }
    }
    for piece in text.split("](").skip(1) {
        if let Some(end) = piece.find(')') {
            let target = clean(piece[..end].split('#').next().unwrap_or(""));
            if !target.starts_with("http") && plain(&target) {
                out.push(Named::Link(target));
            }
        }
    }
    out
}

#[test]
fn every_path_the_readme_and_the_docs_name_exists() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut pages = vec![root.join("README.md"), root.join("ARCHITECTURE.md")];
    for entry in std::fs::read_dir(root.join("docs")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "md") {
            pages.push(path);
        }
    }
    let mut checked = 0;
    let mut missing = Vec::new();
    for page in &pages {
        let text = std::fs::read_to_string(page).unwrap();
        let dir = page.parent().unwrap();
        for named in named_paths(&text) {
            let (path, p) = match &named {
                Named::Backticked(p) => (root.join(p), p),
                Named::Link(p) => (dir.join(p), p),
            };
            checked += 1;
            if !path.exists() {
                missing.push(format!(
                    "{}: {p}",
                    page.strip_prefix(root).unwrap().display()
                ));
            }
        }
    }
    assert!(
        checked > 100,
        "only {checked} paths found: the scanner is broken"
    );
    assert!(
        missing.is_empty(),
        "named but missing:\n{}",
        missing.join("\n")
    );
}

#[test]
fn the_scanner_finds_backticked_paths_and_links() {
    let text = "see `scripts/test.sh --x` and [the model](model.md#bodies), `out/x` and \
                [web](https://example.org) `src/<model>/x.rs`";
    let want = [
        Named::Backticked("scripts/test.sh".into()),
        Named::Link("model.md".into()),
    ];
    assert_eq!(named_paths(text), want);
}
