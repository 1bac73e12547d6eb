#!/usr/bin/env bash
# Builds the release libraries and packs every FMU of the project into out/ (relative to the
# repository root), each with modelDescription.xml, documentation/index.html and one binary
# per platform:
#
#   binaries/linux64/<id>.so   x86_64 Linux, glibc >= 2.17 (cargo zigbuild, target
#                              x86_64-unknown-linux-gnu.2.17: the manylinux2014 baseline)
#   binaries/win64/<id>.dll    x86_64 Windows (target x86_64-pc-windows-gnu, mingw-w64; the DLL
#                              needs only Windows system DLLs)
#   binaries/darwin64/<id>.dylib  macOS >= 11.0, one universal library of x86_64 and arm64
#                              (cargo zigbuild with zig's own libSystem stubs, no SDK; the two
#                              thin libraries joined by scripts/macho.py; arm64 signed ad hoc
#                              by zig's linker). Build-checked here, never run (no macOS).
#
#   out/beveloid_gear.fmu      the gear pair (fmus/beveloid_gear)
#   out/marine_propeller.fmu   the propeller load (fmus/marine_propeller)
#   out/drive_motor.fmu        the drive motor (fmus/drive_motor)
#   out/flexible_shaft.fmu     a flexible shaft (fmus/flexible_shaft)
#
# and the same four as FMI 3.0 FMUs in out/fmi3/ (out/fmi3/beveloid_gear.fmu, ...): the same
# libraries (each exports the fmi2* and the fmi3* functions; nothing is compiled twice), packed a
# second time with the FMI 3.0 modelDescription.xml, under the FMI 3.0 platform tuples
# binaries/x86_64-linux/, binaries/x86_64-windows/, binaries/x86_64-darwin/ and
# binaries/aarch64-darwin/ (the thin macOS libraries), and with binaries/aarch64-linux/ (64-bit
# ARM Linux, glibc >= 2.17, cargo zigbuild; FMI 2.0 names no folder for it, so only the FMI 3.0
# FMUs carry it). FMU3_EXTRA_PLATFORMS="" leaves aarch64 out (default "aarch64").
#
#   scripts/build-fmu.sh          # prints the path of each .fmu, the gear pair's first (FMI 2.0,
#                                 # then FMI 3.0)
#
# It also builds the host's release libraries (target/release), which the Rust-side tests and
# the leak check use. The cross tools (Rust target, mingw-w64, zig) are installed by
# scripts/build-tools.sh when missing. FMU_PLATFORMS="linux64" (or "win64") packs only those;
# FMU_PLATFORMS=host packs the host build alone (quick local iterations; not a release, and
# scripts/test-fmu.sh, which checks both platforms, needs the default).
# The four FMU crates (fmus/*) are built in one cargo call: each cdylib exports its own model's
# functions only, and the simulation library gets only its `fmu` feature (no analysis or
# command-line code in an FMU binary). The packer is the command-line crate's pack_fmu. generationDateAndTime is the last commit's
# time (SOURCE_DATE_EPOCH, when not set already), so a rebuild gives the same FMUs.
# Honours CARGO_TARGET_DIR.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
target="${CARGO_TARGET_DIR:-target}"
platforms="${FMU_PLATFORMS:-linux64 win64 darwin}"
# The oldest macOS the macOS libraries load on (LC_BUILD_VERSION minos; tests/python/test_macos.py
# checks it): 11.0, the first release on Apple silicon.
macos_min=11.0
extra3="${FMU3_EXTRA_PLATFORMS-aarch64}"
if [ -z "${SOURCE_DATE_EPOCH:-}" ]; then
    SOURCE_DATE_EPOCH="$(git log -1 --format=%ct 2>/dev/null || echo 0)"
fi
export SOURCE_DATE_EPOCH
fmus=(-p beveloid_gear -p marine_propeller -p drive_motor -p flexible_shaft)

cargo build --release -p beveloid-cli --bin pack_fmu >&2
cargo build --release "${fmus[@]}" >&2
if [ "$platforms" = host ]; then
    "$target/release/pack_fmu" --all "$target/release" out
    exec "$target/release/pack_fmu" --fmi3 --all "$target/release" out/fmi3
fi

PATH="$(scripts/build-tools.sh):$PATH"
binaries=()
binaries3=()
for platform in $platforms; do
    case "$platform" in
        linux64)
            triple=x86_64-unknown-linux-gnu
            tuple=x86_64-linux
            echo "build-fmu: linux64 (glibc 2.17) with cargo zigbuild" >&2
            cargo zigbuild --release --target "$triple.2.17" "${fmus[@]}" >&2
            ;;
        win64)
            triple=x86_64-pc-windows-gnu
            tuple=x86_64-windows
            echo "build-fmu: win64 with mingw-w64" >&2
            cargo build --release --target "$triple" "${fmus[@]}" >&2
            ;;
        darwin)
            echo "build-fmu: darwin64 (x86_64 + arm64, macOS >= $macos_min) with cargo zigbuild" >&2
            # zig links against its own libSystem stubs; cargo-zigbuild's warning that xcrun
            # finds no SDK is expected here.
            for triple in x86_64-apple-darwin aarch64-apple-darwin; do
                MACOSX_DEPLOYMENT_TARGET="$macos_min" \
                    cargo zigbuild --release --target "$triple" "${fmus[@]}" >&2
            done
            universal="$target/universal-apple-darwin/release"
            mkdir -p "$universal"
            for id in beveloid_gear marine_propeller drive_motor flexible_shaft; do
                python3 scripts/macho.py fat "$universal/lib$id.dylib" \
                    "$target/x86_64-apple-darwin/release/lib$id.dylib" \
                    "$target/aarch64-apple-darwin/release/lib$id.dylib"
            done
            binaries+=(--binaries "darwin64=$universal")
            binaries3+=(--binaries "x86_64-darwin=$target/x86_64-apple-darwin/release")
            binaries3+=(--binaries "aarch64-darwin=$target/aarch64-apple-darwin/release")
            continue
            ;;
        *) echo "build-fmu: unknown platform $platform (linux64, win64, darwin, host)" >&2; exit 2 ;;
    esac
    binaries+=(--binaries "$platform=$target/$triple/release")
    binaries3+=(--binaries "$tuple=$target/$triple/release")
done
for platform in $extra3; do
    case "$platform" in
        aarch64)
            triple=aarch64-unknown-linux-gnu
            echo "build-fmu: aarch64-linux (glibc 2.17) with cargo zigbuild, for FMI 3.0" >&2
            cargo zigbuild --release --target "$triple.2.17" "${fmus[@]}" >&2
            binaries3+=(--binaries "aarch64-linux=$target/$triple/release")
            ;;
        *) echo "build-fmu: unknown FMI 3.0 platform $platform (aarch64)" >&2; exit 2 ;;
    esac
done
"$target/release/pack_fmu" --all "${binaries[@]}" out
"$target/release/pack_fmu" --fmi3 --all "${binaries3[@]}" out/fmi3
