//! A plain C master (`tests/c_master/master.c`, compiled here with the system C compiler, `$CC`
//! or `cc`) loads the shared library of an unpacked `.fmu` with dlopen and runs it.

use beveloid::simulation::fmu::GearFmu;
use beveloid::simulation::variables::by_name;
use beveloid_fmi::fmi::{pack, FmuModel};
use std::path::{Path, PathBuf};
use std::process::Command;

fn cdylib() -> PathBuf {
    let name = format!(
        "{}beveloid_gear{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    );
    let deps = std::env::current_exe()
        .unwrap()
        .parent()
        .unwrap()
        .to_path_buf();
    [deps.join(&name), deps.parent().unwrap().join(&name)]
        .into_iter()
        .find(|p| p.exists())
        .expect("the cdylib beside the test executable")
}

/// Packs the FMU and unpacks it again, returning the folder.
fn unpacked_fmu(dir: &Path) -> PathBuf {
    let fmu = pack::pack::<GearFmu>(&cdylib(), dir).unwrap();
    let unpacked = dir.join("unpacked");
    let _ = std::fs::remove_dir_all(&unpacked);
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    zip.extract(&unpacked).unwrap();
    unpacked
}

#[test]
#[cfg(target_os = "linux")]
fn c_master_runs_the_unpacked_fmu() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("c_master");
    std::fs::create_dir_all(&dir).unwrap();
    let unpacked = unpacked_fmu(&dir);
    let (folder, ext) = pack::platform().unwrap();
    let so = unpacked.join(format!("binaries/{folder}/beveloid_gear.{ext}"));
    assert!(so.exists());
    let root = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    let exe = dir.join("master");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let build = Command::new(cc)
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-o"])
        .arg(&exe)
        .arg(root.join("tests/c_master/master.c"))
        .arg("-I")
        .arg(root.join("fmi_headers"))
        .arg("-ldl")
        .status()
        .expect("a C compiler (cc or $CC)");
    assert!(build.success(), "compiling master.c failed");
    let vr = |n: &str| by_name(n).unwrap().0.to_string();
    let out = Command::new(&exe)
        .arg(&so)
        .arg(GearFmu::guid())
        .args([vr("mesh.backlash0"), "20e-6".into()])
        .args(["mesh.force", "pinion.speed", "mesh.backlash"].map(vr))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "master failed: {stderr}");
    assert!(
        stderr.contains("fmi2DoStep: currentCommunicationPoint"),
        "{stderr}"
    );
    let v: Vec<f64> = String::from_utf8(out.stdout)
        .unwrap()
        .split_whitespace()
        .map(|s| s.parse().unwrap())
        .collect();
    let (t, force, speed, backlash) = (v[0], v[1], v[2], v[3]);
    assert!((t - 2e-3).abs() < 1e-12, "{t}");
    // 800 N.m on a base radius of about 6 cm: a mesh force of order 10 kN; 2500 rpm.
    assert!(force > 2e3 && force < 5e4, "mesh force {force}");
    assert!(
        (speed - 2500.0 * std::f64::consts::PI / 30.0).abs() < 30.0,
        "speed {speed}"
    );
    // b(t) = b0 + the fractal roughness's share (a few um): the master's b0 = 20 um is in
    // effect (the default b0 is 50 um).
    assert!((20e-6..30e-6).contains(&backlash), "backlash {backlash}");
}
