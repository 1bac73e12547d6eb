//! Rust function-pointer types of the exported FMI 3.0 functions, one per entry of
//! `signatures_table.rs` (the table `build.rs` checks against the C headers and
//! [`export_fmi3!`](crate::export_fmi3) exports from), written by [`fmi_types!`](crate::fmi_types);
//! an importer written in Rust (the tests) loads the symbols with these types.

#![allow(non_camel_case_types)]

use super::types::*;
use crate::fmi_types;
use std::ffi::c_char;

crate::fmi3_table!(fmi_types);
