//! The build script of every FMU crate under `fmus/` (`build = "../install_name.rs"`): on macOS
//! targets it gives the cdylib the install name `@rpath/<modelIdentifier>.dylib`, the file name
//! it has inside the FMU (`binaries/<platform>/<modelIdentifier>.dylib`), instead of the linker's
//! default, the absolute path of the build folder (which would carry the build machine's paths
//! into every FMU and differ from one machine to the next).

fn main() {
    println!("cargo:rerun-if-changed=../install_name.rs");
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    if os == "macos" {
        let name = std::env::var("CARGO_PKG_NAME").expect("cargo sets CARGO_PKG_NAME");
        println!("cargo:rustc-cdylib-link-arg=-Wl,-install_name,@rpath/{name}.dylib");
    }
}
