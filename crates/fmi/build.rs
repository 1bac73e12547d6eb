//! Build-time check that the exported FMI functions have the standard's C signatures.
//!
//! How the check closes the loop between the Rust exports and the workspace's `fmi_headers/`:
//! 1. `src/fmi/signatures_table.rs` lists every exported function as
//!    `name: TYPE(param: type, ...) -> return = body;` in terms of the aliases of
//!    `src/fmi/types.rs`, in a macro `fmi2_table!(callback)` that hands the entries to `callback!`.
//! 2. In the library, `src/fmi/signatures.rs` turns each entry into a Rust function-pointer type,
//!    and `export_fmi2!` writes each `#[no_mangle]` export from its entry and coerces it to that
//!    type (`const _: TYPE = fmi2Xxx;`): an export that differs from the table fails to compile.
//! 3. Here the same table (`include!`d, with the callback `entries!`) becomes a generated C
//!    header `fmi2_exports.h` declaring each function; a C file including the standard
//!    `fmi2Functions.h` and then the generated header is compiled with warnings as errors, so a
//!    table entry that differs from the standard's declaration is a "conflicting types" error.
//!    Each function is also assigned to a pointer of the standard's `fmi2XxxTYPE`, and the sizes,
//!    signedness and the callback struct's layout of `src/fmi/types.rs` are checked with
//!    `_Static_assert` against the C typedefs.
//!
//!
//! FMI 3.0 is checked the same way and independently: `src/fmi3/signatures_table.rs` (macro
//! `fmi3_table!`, coerced to by `export_fmi3!`), a generated `fmi3_exports.h`, a C file
//! including `fmi3Functions.h`, and `_Static_assert`s on `src/fmi3/types.rs` (among them that
//! `fmi3Boolean` is C `bool`, one byte).
//!
//! The object files are only compiled, never linked into the crate. Cost: two small C compiles.

#![allow(non_camel_case_types, dead_code)]

use std::fmt::Write as _;
use std::path::PathBuf;

#[path = "src/fmi/types.rs"]
mod types;
#[path = "src/fmi3/types.rs"]
mod types3;

/// One exported function: name, standard type name, parameters (name, Rust type), return type.
struct Entry {
    name: &'static str,
    ty: &'static str,
    params: Vec<(&'static str, &'static str)>,
    ret: &'static str,
}

/// The entries of a signature table: the callback of `fmi2_table!` and `fmi3_table!`.
macro_rules! entries {
    ($($name:ident : $ty:ident ( $($p:ident : $pt:ty),* ) -> $ret:ty = $body:tt $(($reason:ident))? ;)*) => {
        vec![$(Entry {
            name: stringify!($name),
            ty: stringify!($ty),
            params: vec![$((stringify!($p), stringify!($pt))),*],
            ret: stringify!($ret),
        }),*]
    };
}

include!("src/fmi/signatures_table.rs");
include!("src/fmi3/signatures_table.rs");

/// The C spelling of a Rust type of the table: `T`, `*const T` or `*mut T` with `T` an alias of
/// `types.rs` (same name in C), `c_char` (char) or `()` (void).
fn c_type(rust: &str) -> String {
    let t: String = rust.split_whitespace().collect::<Vec<_>>().join(" ");
    let base = |b: &str| match b {
        "c_char" => "char".to_string(),
        "()" => "void".to_string(),
        other => other.to_string(),
    };
    if let Some(rest) = t
        .strip_prefix("*const ")
        .or_else(|| t.strip_prefix("* const "))
    {
        format!("const {}*", base(rest.trim()))
    } else if let Some(rest) = t.strip_prefix("*mut ").or_else(|| t.strip_prefix("* mut ")) {
        format!("{}*", base(rest.trim()))
    } else {
        assert!(
            t.chars()
                .all(|c| c.is_alphanumeric() || c == '_' || c == '(' || c == ')'),
            "unsupported type {t} in signatures_table.rs"
        );
        base(&t)
    }
}

/// Appends `_Static_assert(condition, "message");` to `out`.
fn assert_c(out: &mut String, condition: &str, message: &str) {
    writeln!(out, "_Static_assert({condition}, \"{message}\");").unwrap();
}

/// The checks of C typedefs against the Rust aliases of the same names, one macro per kind:
/// `sizes!` (the size), `ints!` (size and signedness), `floats!` (size, and not an integer),
/// `layout!` (a struct's size, alignment and field offsets), `values!` (an enumerator's value).
macro_rules! sizes {
    ($out:ident: $($t:ident),*) => {$(
        assert_c($out, &format!("sizeof({}) == {}", stringify!($t), size_of::<$t>()), stringify!($t));
    )*};
}
macro_rules! ints {
    ($out:ident: $($t:ident),*) => {$(
        let rel = if $t::MIN != 0 { "<" } else { ">" };
        let name = stringify!($t);
        assert_c($out, &format!("sizeof({name}) == {} && ({name})-1 {rel} 0", size_of::<$t>()), name);
    )*};
}
macro_rules! floats {
    ($out:ident: $($t:ident),*) => {$(
        let name = stringify!($t);
        assert_c($out, &format!("sizeof({name}) == {} && ({name})0.5 != 0", size_of::<$t>()), name);
    )*};
}
macro_rules! layout {
    ($out:ident: $s:ident { $($field:ident),* }) => {
        let s = stringify!($s);
        let (size, align) = (size_of::<$s>(), align_of::<$s>());
        assert_c($out, &format!("sizeof({s}) == {size} && _Alignof({s}) == {align}"), s);
        $(assert_c(
            $out,
            &format!("offsetof({s}, {}) == {}", stringify!($field), offset_of!($s, $field)),
            concat!("offset of ", stringify!($field)),
        );)*
    };
}
macro_rules! values {
    ($out:ident: $($v:ident),*) => {$(
        assert_c($out, &format!("{} == {}", stringify!($v), $v as i64), stringify!($v));
    )*};
}

/// `_Static_assert`s that the aliases of `src/fmi/types.rs` have the C typedefs' sizes and
/// signedness (the enums' signedness is the compiler's), the callback struct's and the event
/// info's layout, and the enumerators' values.
fn type_checks(out: &mut String) {
    use std::mem::{align_of, offset_of, size_of};
    use types::*;
    ints!(out: fmi2ValueReference, fmi2Integer, fmi2Boolean, size_t);
    floats!(out: fmi2Real);
    sizes!(out: fmi2Status, fmi2Type, fmi2StatusKind, fmi2Char);
    sizes!(out: fmi2Component, fmi2ComponentEnvironment, fmi2FMUstate, fmi2String);
    layout!(out: fmi2CallbackFunctions {
        logger, allocateMemory, freeMemory, stepFinished, componentEnvironment
    });
    layout!(out: fmi2EventInfo {
        newDiscreteStatesNeeded,
        terminateSimulation,
        nominalsOfContinuousStatesChanged,
        valuesOfContinuousStatesChanged,
        nextEventTimeDefined,
        nextEventTime
    });
    values!(out: fmi2True, fmi2False, fmi2ModelExchange, fmi2CoSimulation);
    values!(out: fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated);
}

/// `_Static_assert`s that the FMI 3.0 aliases of `src/fmi3/types.rs` have the C typedefs' sizes
/// and signedness, that `fmi3Boolean` (and `fmi3Clock`) is C `bool`, and the enumerators' values.
fn type_checks3(out: &mut String) {
    use std::mem::size_of;
    use types3::*;
    ints!(out: fmi3ValueReference, fmi3Int8, fmi3UInt8, fmi3Int16, fmi3UInt16, fmi3Int32);
    ints!(out: fmi3UInt32, fmi3Int64, fmi3UInt64, fmi3Byte, size_t);
    floats!(out: fmi3Float32, fmi3Float64);
    for (name, size) in [
        ("fmi3Boolean", size_of::<fmi3Boolean>()),
        ("fmi3Clock", size_of::<fmi3Clock>()),
    ] {
        let condition =
            format!("sizeof({name}) == {size} && _Generic(({name})0, bool: 1, default: 0)");
        assert_c(out, &condition, &format!("{name} is a one-byte C bool"));
    }
    sizes!(out: fmi3Status, fmi3DependencyKind, fmi3IntervalQualifier, fmi3Char);
    sizes!(out: fmi3Instance, fmi3InstanceEnvironment, fmi3FMUState, fmi3String, fmi3Binary);
    sizes!(out: fmi3LogMessageCallback, fmi3ClockUpdateCallback, fmi3IntermediateUpdateCallback);
    sizes!(out: fmi3LockPreemptionCallback, fmi3UnlockPreemptionCallback);
    values!(out: fmi3True, fmi3False, fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal);
}

/// Writes `<prefix>_exports.h` declaring every entry of `table` and a C file including the
/// standard's `functions_h`, the generated header and the type checks, and compiles it with
/// warnings as errors.
fn check_signatures(
    out_dir: &std::path::Path,
    (source, prefix): (&str, &str),
    functions_h: &str,
    table: Vec<Entry>,
    types: fn(&mut String),
) {
    let mut header = format!(
        "/* Generated by build.rs from {source}/signatures_table.rs: the Rust exports. */\n"
    );
    let mut check = format!(
        "#include <stddef.h>\n#include <stdbool.h>\n#include \"{functions_h}\"\n#include \"{prefix}_exports.h\"\n"
    );
    for e in table {
        let params: Vec<String> = e
            .params
            .iter()
            .map(|(n, t)| format!("{} {n}", c_type(t)))
            .collect();
        let params = if params.is_empty() {
            "void".to_string()
        } else {
            params.join(", ")
        };
        writeln!(header, "{} {}({params});", c_type(e.ret), e.name).unwrap();
        writeln!(check, "{}* const check_{} = &{};", e.ty, e.name, e.name).unwrap();
    }
    types(&mut check);
    std::fs::write(out_dir.join(format!("{prefix}_exports.h")), header).expect("write exports.h");
    let c_file = out_dir.join(format!("{prefix}_signature_check.c"));
    std::fs::write(&c_file, check).expect("write signature_check.c");
    cc::Build::new()
        .file(&c_file)
        .include("../../fmi_headers")
        .include(out_dir)
        .std("c11")
        .warnings(true)
        .extra_warnings(true)
        .warnings_into_errors(true)
        .cargo_metadata(false)
        .compile_intermediates();
}

fn main() {
    for f in [
        "build.rs",
        "src/fmi/signatures_table.rs",
        "src/fmi/types.rs",
        "../../fmi_headers/fmi2Functions.h",
        "../../fmi_headers/fmi2FunctionTypes.h",
        "../../fmi_headers/fmi2TypesPlatform.h",
        "src/fmi3/signatures_table.rs",
        "src/fmi3/types.rs",
        "../../fmi_headers/fmi3Functions.h",
        "../../fmi_headers/fmi3FunctionTypes.h",
        "../../fmi_headers/fmi3PlatformTypes.h",
    ] {
        println!("cargo:rerun-if-changed={f}");
    }
    let out_dir = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR"));
    check_signatures(
        &out_dir,
        ("src/fmi", "fmi2"),
        "fmi2Functions.h",
        fmi2_table!(entries),
        type_checks,
    );
    check_signatures(
        &out_dir,
        ("src/fmi3", "fmi3"),
        "fmi3Functions.h",
        fmi3_table!(entries),
        type_checks3,
    );
}
