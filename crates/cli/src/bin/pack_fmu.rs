//! Packs the project's FMUs (see `scripts/build-fmu.sh`):
//!
//! - `pack_fmu <built cdylib> <output folder>` writes `<output folder>/beveloid_gear.fmu`;
//! - `pack_fmu --model <modelIdentifier> <built cdylib> <output folder>` packs that FMU;
//! - `pack_fmu --all <cargo profile folder> <output folder>` packs every FMU from
//!   `lib<modelIdentifier>.so` in the profile folder (e.g. `target/release`);
//! - `pack_fmu --all --binaries <platform>=<cargo profile folder>... <output folder>` packs
//!   every FMU with one library per platform (`linux64`, `win64`, `darwin64`), e.g.
//!   `--binaries linux64=target/x86_64-unknown-linux-gnu/release
//!    --binaries win64=target/x86_64-pc-windows-gnu/release out`.
//!
//! - `pack_fmu --fmi3 --all --binaries <platform tuple>=<cargo profile folder>... <output
//!   folder>` packs every FMU as FMI 3.0 from the same libraries (`x86_64-linux`,
//!   `x86_64-windows`, `aarch64-linux`, `x86_64-darwin`, `aarch64-darwin`), e.g.
//!   `--binaries x86_64-linux=target/release out/fmi3`;
//!   `pack_fmu --fmi3 --all <cargo profile folder> <output folder>` with the host's library.
//!
//! The packed model description carries `generationDateAndTime` from `SOURCE_DATE_EPOCH`.
//! Prints the path of each `.fmu` written.

use beveloid::drivetrain::motor::MotorFmu;
use beveloid::drivetrain::propeller::PropellerFmu;
use beveloid::drivetrain::shaft::ShaftFmu;
use beveloid::simulation::fmu::GearFmu;
use beveloid_fmi::fmi::pack::{self, Platform};
use beveloid_fmi::fmi::FmuModel;
use beveloid_fmi::fmi3::pack as pack3;
use std::io;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Every FMU of the project: modelIdentifier and its packer.
type Packer = fn(&[(Platform, PathBuf)], &Path) -> io::Result<PathBuf>;
const FMUS: [(&str, Packer); 4] = [
    ("beveloid_gear", pack::pack_platforms::<GearFmu>),
    ("marine_propeller", pack::pack_platforms::<PropellerFmu>),
    ("drive_motor", pack::pack_platforms::<MotorFmu>),
    ("flexible_shaft", pack::pack_platforms::<ShaftFmu>),
];

/// Every FMU of the project as FMI 3.0: modelIdentifier and its packer.
type Packer3 = fn(&[(pack3::Platform, PathBuf)], &Path) -> io::Result<PathBuf>;
const FMUS3: [(&str, Packer3); 4] = [
    ("beveloid_gear", pack3::pack_platforms::<GearFmu>),
    ("marine_propeller", pack3::pack_platforms::<PropellerFmu>),
    ("drive_motor", pack3::pack_platforms::<MotorFmu>),
    ("flexible_shaft", pack3::pack_platforms::<ShaftFmu>),
];

/// `pack_fmu --fmi3 --all ...`: every FMU as FMI 3.0.
fn main3(args: &[String]) -> ExitCode {
    let Some(host) = pack3::host_platform() else {
        eprintln!("pack_fmu: FMI 3.0 names no platform tuple known here for this host");
        return ExitCode::FAILURE;
    };
    let folders: Vec<(pack3::Platform, PathBuf)> = match args {
        [flag, dir, _] if flag == "--all" && !dir.starts_with("--") => {
            vec![(host, PathBuf::from(dir))]
        }
        [flag, rest @ .., _] if flag == "--all" && !rest.is_empty() => {
            let mut folders = Vec::new();
            for pair in rest.chunks(2) {
                let [opt, spec] = pair else { return usage() };
                let Some((tuple, dir)) = spec.split_once('=') else {
                    return usage();
                };
                let Some(platform) = pack3::Platform::by_tuple(tuple) else {
                    eprintln!("pack_fmu: unknown FMI 3.0 platform {tuple}");
                    return usage();
                };
                if opt != "--binaries" {
                    return usage();
                }
                folders.push((platform, PathBuf::from(dir)));
            }
            folders
        }
        _ => return usage(),
    };
    let out_dir = Path::new(args.last().map(String::as_str).unwrap_or("out/fmi3"));
    for (id, pack) in FMUS3 {
        let binaries: Vec<_> = folders
            .iter()
            .map(|(p, dir)| (*p, dir.join(p.cargo_library(id))))
            .collect();
        match pack(&binaries, out_dir) {
            Ok(path) => println!("{}", path.display()),
            Err(e) => {
                eprintln!("pack_fmu: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    ExitCode::SUCCESS
}

fn packer(id: &str) -> Option<Packer> {
    FMUS.iter().find(|(name, _)| *name == id).map(|(_, p)| *p)
}

fn usage() -> ExitCode {
    let ids: Vec<&str> = FMUS.iter().map(|(id, _)| *id).collect();
    let folders: Vec<&str> = Platform::ALL.iter().filter_map(|p| p.folder).collect();
    let tuples: Vec<&str> = Platform::ALL.iter().filter_map(|p| p.tuple).collect();
    eprintln!(
        "usage: pack_fmu [--model <id>] <lib<id>.so> <output folder>\n       \
         pack_fmu --all <cargo profile folder> <output folder>\n       \
         pack_fmu --all --binaries <platform>=<cargo profile folder>... <output folder>\n       \
         pack_fmu --fmi3 --all [--binaries <platform tuple>=]<cargo profile folder>... <output folder>\n\
         (ids: {}; platforms: {}; FMI 3.0 tuples: {})",
        ids.join(", "),
        folders.join(", "),
        tuples.join(", ")
    );
    ExitCode::from(2)
}

fn main() -> ExitCode {
    debug_assert!(FMUS
        .iter()
        .zip([
            GearFmu::info().model_identifier,
            PropellerFmu::info().model_identifier,
            MotorFmu::info().model_identifier,
            ShaftFmu::info().model_identifier,
        ])
        .all(|((id, _), info_id)| *id == info_id));
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().is_some_and(|a| a == "--fmi3") {
        return main3(&args[1..]);
    }
    let Some(host) = pack::host_platform() else {
        eprintln!("pack_fmu: FMI 2.0 names no platform folder for this host");
        return ExitCode::FAILURE;
    };
    let host_binary = |library: &str| vec![(host, PathBuf::from(library))];
    let jobs: Vec<(Packer, Vec<(Platform, PathBuf)>)> = match args.as_slice() {
        [library, _] if !library.starts_with("--") => {
            vec![(FMUS[0].1, host_binary(library))]
        }
        [flag, id, library, _] if flag == "--model" => match packer(id) {
            Some(p) => vec![(p, host_binary(library))],
            None => return usage(),
        },
        [flag, dir, _] if flag == "--all" && !dir.starts_with("--") => FMUS
            .iter()
            .map(|(id, p)| {
                (
                    *p,
                    vec![(host, Path::new(dir).join(host.cargo_library(id)))],
                )
            })
            .collect(),
        [flag, rest @ .., _] if flag == "--all" && !rest.is_empty() => {
            let mut folders = Vec::new();
            for pair in rest.chunks(2) {
                let [opt, spec] = pair else { return usage() };
                let Some((folder, dir)) = spec.split_once('=') else {
                    return usage();
                };
                let Some(platform) = Platform::by_folder(folder) else {
                    eprintln!("pack_fmu: unknown platform {folder}");
                    return usage();
                };
                if opt != "--binaries" {
                    return usage();
                }
                folders.push((platform, PathBuf::from(dir)));
            }
            FMUS.iter()
                .map(|(id, p)| {
                    let binaries = folders
                        .iter()
                        .map(|(platform, dir)| (*platform, dir.join(platform.cargo_library(id))))
                        .collect();
                    (*p, binaries)
                })
                .collect()
        }
        _ => return usage(),
    };
    let out_dir = Path::new(args.last().map(String::as_str).unwrap_or("out"));
    for (pack, binaries) in jobs {
        match pack(&binaries, out_dir) {
            Ok(path) => println!("{}", path.display()),
            Err(e) => {
                eprintln!("pack_fmu: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    ExitCode::SUCCESS
}
