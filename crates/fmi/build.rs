//! Build-time check that the exported FMI functions have the standard's C signatures.
//!
//! How the check closes the loop between the Rust exports and the workspace's `fmi_headers/`:
//! 1. `src/fmi/signatures_table.rs` lists every exported function as
//!    `name: TYPE(param: type, ...) -> return = body;` in terms of the aliases of
//!    `src/fmi/types.rs`, in a macro `fmi2_table!(callback)` that hands the entries to `callback!`.
//! 2. In the library, `src/fmi/signatures.rs` turns each entry into a Rust function-pointer type,
//!    and `export_fmi2!` writes each `#[no_mangle]` export from its entry and coerces it to that
//!    type (`const _: TYPE = fmi2Xxx;`): an export that differs from the table fails to compile.
//! 3. Here the same table (`include!`d, with the callback `fmi2_functions!`) becomes a generated C
//!    header `fmi2_exports.h` declaring each function; a C file including the standard
//!    `fmi2Functions.h` and then the generated header is compiled with warnings as errors, so a
//!    table entry that differs from the standard's declaration is a "conflicting types" error.
//!    Each function is also assigned to a pointer of the standard's `fmi2XxxTYPE`, and the sizes,
//!    signedness and the callback struct's layout of `src/fmi/types.rs` are checked with
//!    `_Static_assert` against the C typedefs.
//!
//!
//! FMI 3.0 is checked the same way and independently: `src/fmi3/signatures_table.rs` (macro
//! `fmi3_functions!`, coerced to by `export_fmi3!`), a generated `fmi3_exports.h`, a C file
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

macro_rules! fmi2_functions {
    ($($name:ident : $ty:ident ( $($p:ident : $pt:ty),* ) -> $ret:ty = $body:tt $(($reason:ident))? ;)*) => {
        fn table() -> Vec<Entry> {
            vec![$(Entry {
                name: stringify!($name),
                ty: stringify!($ty),
                params: vec![$((stringify!($p), stringify!($pt))),*],
                ret: stringify!($ret),
            }),*]
        }
    };
}

include!("src/fmi/signatures_table.rs");
fmi2_table!(fmi2_functions);

macro_rules! fmi3_functions {
    ($($name:ident : $ty:ident ( $($p:ident : $pt:ty),* ) -> $ret:ty = $body:tt $(($reason:ident))? ;)*) => {
        fn table3() -> Vec<Entry> {
            vec![$(Entry {
                name: stringify!($name),
                ty: stringify!($ty),
                params: vec![$((stringify!($p), stringify!($pt))),*],
                ret: stringify!($ret),
            }),*]
        }
    };
}

include!("src/fmi3/signatures_table.rs");
fmi3_table!(fmi3_functions);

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

/// `_Static_assert`s that the Rust alias has the C typedef's size and signedness.
fn type_checks(out: &mut String) {
    use std::mem::{align_of, offset_of, size_of};
    use types::*;
    let ints: [(&str, usize, bool); 8] = [
        (
            "fmi2ValueReference",
            size_of::<fmi2ValueReference>(),
            fmi2ValueReference::MIN != 0,
        ),
        (
            "fmi2Integer",
            size_of::<fmi2Integer>(),
            fmi2Integer::MIN != 0,
        ),
        (
            "fmi2Boolean",
            size_of::<fmi2Boolean>(),
            fmi2Boolean::MIN != 0,
        ),
        ("fmi2Status", size_of::<fmi2Status>(), true),
        ("fmi2Type", size_of::<fmi2Type>(), true),
        ("fmi2StatusKind", size_of::<fmi2StatusKind>(), true),
        ("fmi2Char", size_of::<fmi2Char>(), true),
        ("size_t", size_of::<size_t>(), false),
    ];
    for (name, size, signed) in ints {
        writeln!(
            out,
            "_Static_assert(sizeof({name}) == {size}, \"size of {name}\");"
        )
        .unwrap();
        // Enums may be unsigned in C; only the integer typedefs must match in signedness.
        if !matches!(
            name,
            "fmi2Status" | "fmi2Type" | "fmi2StatusKind" | "fmi2Char"
        ) {
            let rel = if signed { "<" } else { ">" };
            writeln!(
                out,
                "_Static_assert(({name})-1 {rel} 0, \"signedness of {name}\");"
            )
            .unwrap();
        }
    }
    writeln!(
        out,
        "_Static_assert(sizeof(fmi2Real) == {} && (fmi2Real)0.5 != 0, \"fmi2Real\");",
        size_of::<fmi2Real>()
    )
    .unwrap();
    for name in [
        "fmi2Component",
        "fmi2ComponentEnvironment",
        "fmi2FMUstate",
        "fmi2String",
    ] {
        writeln!(
            out,
            "_Static_assert(sizeof({name}) == {}, \"size of {name}\");",
            size_of::<fmi2Component>()
        )
        .unwrap();
    }
    let s = "fmi2CallbackFunctions";
    writeln!(
        out,
        "_Static_assert(sizeof({s}) == {} && _Alignof({s}) == {}, \"{s}\");",
        size_of::<fmi2CallbackFunctions>(),
        align_of::<fmi2CallbackFunctions>()
    )
    .unwrap();
    for (field, off) in [
        ("logger", offset_of!(fmi2CallbackFunctions, logger)),
        (
            "allocateMemory",
            offset_of!(fmi2CallbackFunctions, allocateMemory),
        ),
        ("freeMemory", offset_of!(fmi2CallbackFunctions, freeMemory)),
        (
            "stepFinished",
            offset_of!(fmi2CallbackFunctions, stepFinished),
        ),
        (
            "componentEnvironment",
            offset_of!(fmi2CallbackFunctions, componentEnvironment),
        ),
    ] {
        writeln!(
            out,
            "_Static_assert(offsetof({s}, {field}) == {off}, \"offset of {field}\");"
        )
        .unwrap();
    }
    let s = "fmi2EventInfo";
    writeln!(
        out,
        "_Static_assert(sizeof({s}) == {} && _Alignof({s}) == {}, \"{s}\");",
        size_of::<fmi2EventInfo>(),
        align_of::<fmi2EventInfo>()
    )
    .unwrap();
    for (field, off) in [
        (
            "newDiscreteStatesNeeded",
            offset_of!(fmi2EventInfo, newDiscreteStatesNeeded),
        ),
        (
            "terminateSimulation",
            offset_of!(fmi2EventInfo, terminateSimulation),
        ),
        (
            "nominalsOfContinuousStatesChanged",
            offset_of!(fmi2EventInfo, nominalsOfContinuousStatesChanged),
        ),
        (
            "valuesOfContinuousStatesChanged",
            offset_of!(fmi2EventInfo, valuesOfContinuousStatesChanged),
        ),
        (
            "nextEventTimeDefined",
            offset_of!(fmi2EventInfo, nextEventTimeDefined),
        ),
        ("nextEventTime", offset_of!(fmi2EventInfo, nextEventTime)),
    ] {
        writeln!(
            out,
            "_Static_assert(offsetof({s}, {field}) == {off}, \"offset of {field}\");"
        )
        .unwrap();
    }
    let enums = [
        ("fmi2True", fmi2True),
        ("fmi2False", fmi2False),
        ("fmi2ModelExchange", fmi2ModelExchange),
        ("fmi2CoSimulation", fmi2CoSimulation),
        ("fmi2DoStepStatus", fmi2DoStepStatus),
        ("fmi2PendingStatus", fmi2PendingStatus),
        ("fmi2LastSuccessfulTime", fmi2LastSuccessfulTime),
        ("fmi2Terminated", fmi2Terminated),
    ];
    for (name, v) in enums {
        writeln!(out, "_Static_assert({name} == {v}, \"value of {name}\");").unwrap();
    }
}

/// `_Static_assert`s that the FMI 3.0 aliases of `src/fmi3/types.rs` have the C typedefs' sizes
/// and signedness, that `fmi3Boolean` (and `fmi3Clock`) is C `bool`, and the enumerators' values.
fn type_checks3(out: &mut String) {
    use std::mem::size_of;
    use types3::*;
    // (name, size, signed) of the integer typedefs.
    let ints: [(&str, usize, bool); 11] = [
        ("fmi3ValueReference", size_of::<fmi3ValueReference>(), false),
        ("fmi3Int8", size_of::<fmi3Int8>(), true),
        ("fmi3UInt8", size_of::<fmi3UInt8>(), false),
        ("fmi3Int16", size_of::<fmi3Int16>(), true),
        ("fmi3UInt16", size_of::<fmi3UInt16>(), false),
        ("fmi3Int32", size_of::<fmi3Int32>(), true),
        ("fmi3UInt32", size_of::<fmi3UInt32>(), false),
        ("fmi3Int64", size_of::<fmi3Int64>(), true),
        ("fmi3UInt64", size_of::<fmi3UInt64>(), false),
        ("fmi3Byte", size_of::<fmi3Byte>(), false),
        ("size_t", size_of::<size_t>(), false),
    ];
    for (name, size, signed) in ints {
        let rel = if signed { "<" } else { ">" };
        writeln!(
            out,
            "_Static_assert(sizeof({name}) == {size} && ({name})-1 {rel} 0, \"{name}\");"
        )
        .unwrap();
    }
    for (name, size) in [
        ("fmi3Float32", size_of::<fmi3Float32>()),
        ("fmi3Float64", size_of::<fmi3Float64>()),
    ] {
        writeln!(
            out,
            "_Static_assert(sizeof({name}) == {size} && ({name})0.5 != 0, \"{name}\");"
        )
        .unwrap();
    }
    for (name, size) in [
        ("fmi3Boolean", size_of::<fmi3Boolean>()),
        ("fmi3Clock", size_of::<fmi3Clock>()),
    ] {
        writeln!(
            out,
            "_Static_assert(sizeof({name}) == {size} && _Generic(({name})0, bool: 1, default: 0), \
             \"{name} is a one-byte C bool\");"
        )
        .unwrap();
    }
    for (name, size) in [
        ("fmi3Status", size_of::<fmi3Status>()),
        ("fmi3DependencyKind", size_of::<fmi3DependencyKind>()),
        ("fmi3IntervalQualifier", size_of::<fmi3IntervalQualifier>()),
        ("fmi3Char", size_of::<fmi3Char>()),
    ] {
        writeln!(
            out,
            "_Static_assert(sizeof({name}) == {size}, \"size of {name}\");"
        )
        .unwrap();
    }
    for name in [
        "fmi3Instance",
        "fmi3InstanceEnvironment",
        "fmi3FMUState",
        "fmi3String",
        "fmi3Binary",
        "fmi3LogMessageCallback",
        "fmi3ClockUpdateCallback",
        "fmi3IntermediateUpdateCallback",
        "fmi3LockPreemptionCallback",
        "fmi3UnlockPreemptionCallback",
    ] {
        writeln!(
            out,
            "_Static_assert(sizeof({name}) == {}, \"size of {name}\");",
            size_of::<fmi3Instance>()
        )
        .unwrap();
    }
    for (name, v) in [
        ("fmi3True", fmi3True as i32),
        ("fmi3False", fmi3False as i32),
        ("fmi3OK", fmi3OK),
        ("fmi3Warning", fmi3Warning),
        ("fmi3Discard", fmi3Discard),
        ("fmi3Error", fmi3Error),
        ("fmi3Fatal", fmi3Fatal),
    ] {
        writeln!(out, "_Static_assert({name} == {v}, \"value of {name}\");").unwrap();
    }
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
        table(),
        type_checks,
    );
    check_signatures(
        &out_dir,
        ("src/fmi3", "fmi3"),
        "fmi3Functions.h",
        table3(),
        type_checks3,
    );
}
