//! Rust function-pointer types of the exported FMI 3.0 functions, one per entry of
//! `signatures_table.rs` (the same table `build.rs` checks against `fmi_headers/fmi3Functions.h`).
//!
//! [`export_fmi3!`](crate::export_fmi3) coerces every export to its type here
//! (`const _: fmi3DoStepTYPE = fmi3DoStep;`), so an export whose signature drifts from the table
//! does not compile; an importer written in Rust (the tests) loads the symbols with these types.

#![allow(non_camel_case_types)]

use super::types::*;
use std::ffi::c_char;

macro_rules! fmi3_functions {
    ($($name:ident : $ty:ident ( $($p:ident : $pt:ty),* ) -> $ret:ty ;)*) => {
        $(
            #[doc = concat!("Type of `", stringify!($name), "`.")]
            pub type $ty = unsafe extern "C" fn($($pt),*) -> $ret;
        )*
        /// Names of every exported function, in the table's order.
        pub const FUNCTIONS: &[&str] = &[$(stringify!($name)),*];
    };
}

include!("signatures_table.rs");
