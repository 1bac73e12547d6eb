//! [`export_fmi2!`] and [`export_fmi3!`]: the `#[no_mangle]` C functions of one model's FMU, both
//! generated from the standards' signature tables (`signatures_table.rs` of each layer) by one
//! macro, [`fmi_export!`](crate::fmi_export).

/// Exports the FMI 2.0 common, Co-Simulation and Model Exchange functions for the model type
/// given (a path that resolves at the invocation site), in a module `fmi2_exports`: one function
/// per entry of `src/fmi/signatures_table.rs`, coerced to its type in [`crate::fmi::signatures`]
/// (`const _: fmi2DoStepTYPE = fmi2DoStep;`), so a signature that differs from the table (and
/// so, by `build.rs`, from the standard's header) does not compile. One library exports one model.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        $crate::fmi_export!(@module fmi2_exports, fmi, Fmi2, fmi2_table, "FMI 2.0", $model);
    };
}

/// Exports every FMI 3.0 function of `fmi3Functions.h` for the model type given, in a module
/// `fmi3_exports`, beside the FMI 2.0 functions of [`export_fmi2!`](crate::export_fmi2) (one
/// library exports both sets): one function per entry of `src/fmi3/signatures_table.rs`, coerced
/// to its type in [`crate::fmi3::signatures`]. Functions of features the FMU does not have refuse
/// every call with `fmi3Error` and a log message ([`crate::fmi3::abi::reasons`]).
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        $crate::fmi_export!(@module fmi3_exports, fmi3, Fmi3, fmi3_table, "FMI 3.0", $model);
    };
}

/// The callback of `fmi2_table!`/`fmi3_table!` that writes the exports: for each entry a
/// `#[no_mangle] extern "C"` function running the entry's body (or refusing the call with the
/// entry's reason, through `abi::refuse` with the function's first argument), and a constant
/// that coerces it to the entry's type. A body names the model `M`, the calling standard
/// `STANDARD` and its own C name `FUNCTION`. Used by [`export_fmi2!`](crate::export_fmi2) and
/// [`export_fmi3!`](crate::export_fmi3) (the `@module` arm: a module that names `M`, `abi` and the types).
#[doc(hidden)]
#[macro_export]
macro_rules! fmi_export {
    (@module $module:ident, $layer:ident, $std:ident, $table:ident, $standard:literal, $model:ty) => {
        #[doc = concat!("The exported ", $standard, " functions (see the ", $standard, " standard for each).")]
        #[allow(
            non_snake_case,
            clippy::missing_safety_doc,
            clippy::unused_unit,
            unused_imports,
            unused_variables
        )]
        pub mod $module {
            use super::*;
            use ::std::ffi::c_char;
            use $crate::fmi::{abi, abi2, instance::Derivative, variables::VarType};
            use $crate::fmi3::abi as abi3;
            use $crate::$layer::{signatures::*, types::*};
            use $crate::fmi_export;
            type M = $model;
            /// The standard these exports speak.
            const STANDARD: $crate::fmi::Standard = $crate::fmi::Standard::$std;
            $crate::$table!(fmi_export);
        }
    };
    (@body $name:ident [$p0:ident $($p:ident)*] refuse($reason:ident)) => {
        abi::refuse::<M>(STANDARD, $p0, FUNCTION, abi3::reasons::$reason)
    };
    (@body $name:ident [$($p:ident)*] $body:block) => {
        $body
    };
    ($($name:ident : $ty:ident ( $($p:ident : $pt:ty),* ) -> $ret:ty = $body:tt $(($reason:ident))? ;)*) => {
        $(
            #[doc = concat!("`", stringify!($name), "`.")]
            #[no_mangle]
            pub unsafe extern "C" fn $name($($p: $pt),*) -> $ret {
                /// The function's name, for its messages.
                #[allow(dead_code)]
                const FUNCTION: &str = stringify!($name);
                $crate::fmi_export!(@body $name [$($p)*] $body $(($reason))?)
            }
            const _: $ty = $name;
        )*
    };
}

/// The callback of `fmi2_table!`/`fmi3_table!` that writes the Rust function-pointer type of
/// every entry (`fmi2DoStepTYPE`, ...) and `FUNCTIONS`, the names in the table's order.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi_types {
    ($($name:ident : $ty:ident ( $($p:ident : $pt:ty),* ) -> $ret:ty = $body:tt $(($reason:ident))? ;)*) => {
        $(
            #[doc = concat!("Type of `", stringify!($name), "`.")]
            pub type $ty = unsafe extern "C" fn($($pt),*) -> $ret;
        )*
        /// Names of every exported function, in the table's order.
        pub const FUNCTIONS: &[&str] = &[$(stringify!($name)),*];
    };
}
