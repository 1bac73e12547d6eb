//! Build-time check that the exported FMI functions have the standard's C signatures.
//!
//! How the check closes the loop between the Rust exports and `fmi_headers/`:
//! 1. `src/fmi/signatures_table.rs` lists every exported function as
//!    `name: TYPE(param: type, ...) -> return;` in terms of the aliases of `src/fmi/types.rs`.
//! 2. In the library, `src/fmi/signatures.rs` turns each entry into a Rust function-pointer type,
//!    and `export_fmi2!` coerces each `#[no_mangle]` export to it (`const _: TYPE = fmi2Xxx;`):
//!    an export that differs from the table fails to compile.
//! 3. Here the same table (`include!`d with another `fmi2_functions!`) becomes a generated C
//!    header `fmi2_exports.h` declaring each function; a C file including the standard
//!    `fmi2Functions.h` and then the generated header is compiled with warnings as errors, so a
//!    table entry that differs from the standard's declaration is a "conflicting types" error.
//!    Each function is also assigned to a pointer of the standard's `fmi2XxxTYPE`, and the sizes,
//!    signedness and the callback struct's layout of `src/fmi/types.rs` are checked with
//!    `_Static_assert` against the C typedefs.
//!
//! The object file is only compiled, never linked into the crate. Cost: one small C compile.

#![allow(non_camel_case_types, dead_code)]

use std::fmt::Write as _;
use std::path::PathBuf;

#[path = "src/fmi/types.rs"]
mod types;

/// One exported function: name, standard type name, parameters (name, Rust type), return type.
struct Entry {
    name: &'static str,
    ty: &'static str,
    params: Vec<(&'static str, &'static str)>,
    ret: &'static str,
}

macro_rules! fmi2_functions {
    ($($name:ident : $ty:ident ( $($p:ident : $pt:ty),* ) -> $ret:ty ;)*) => {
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

fn main() {
    for f in [
        "build.rs",
        "src/fmi/signatures_table.rs",
        "src/fmi/types.rs",
        "fmi_headers/fmi2Functions.h",
        "fmi_headers/fmi2FunctionTypes.h",
        "fmi_headers/fmi2TypesPlatform.h",
    ] {
        println!("cargo:rerun-if-changed={f}");
    }
    let out_dir = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR"));
    let mut header = String::from(
        "/* Generated by build.rs from src/fmi/signatures_table.rs: the Rust exports. */\n",
    );
    let mut check = String::from(
        "#include <stddef.h>\n#include \"fmi2Functions.h\"\n#include \"fmi2_exports.h\"\n",
    );
    for e in table() {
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
    type_checks(&mut check);
    std::fs::write(out_dir.join("fmi2_exports.h"), header).expect("write fmi2_exports.h");
    let c_file = out_dir.join("fmi2_signature_check.c");
    std::fs::write(&c_file, check).expect("write fmi2_signature_check.c");
    cc::Build::new()
        .file(&c_file)
        .include("fmi_headers")
        .include(&out_dir)
        .std("c11")
        .warnings(true)
        .extra_warnings(true)
        .warnings_into_errors(true)
        .cargo_metadata(false)
        .compile_intermediates();
}
