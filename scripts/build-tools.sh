#!/usr/bin/env bash
# Installs, when missing, what the cross builds of the FMU binaries need, and prints the folder
# to put first on PATH for them (the build venv's bin, with cargo-zigbuild and zig):
#
#   - the Rust target x86_64-pc-windows-gnu (rustup) and Debian's gcc-mingw-w64-x86-64 (its
#     linker, and the C compiler of build.rs's header check);
#   - a build venv .venv-build with the pinned PyPI packages of scripts/requirements-build.txt:
#     ziglang (zig as the C toolchain and linker against glibc 2.17's symbols) and
#     cargo-zigbuild (drives cargo with it), for linux64 binaries that load on glibc >= 2.17.
#
#   PATH="$(scripts/build-tools.sh):$PATH" cargo zigbuild --target x86_64-unknown-linux-gnu.2.17 ...
#
#   scripts/build-tools.sh --test     # also wine (Debian's wine, wine64), for the win64 tests,
#                                     # qemu-user for aarch64, llvm (llvm-objdump) for macOS and
#                                     # SUNDIALS CVODE (Debian's libsundials-dev) for the CVODE master
#
# apt-get needs root (or password-less sudo); progress goes to stderr. Idempotent and quick
# when everything is there.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
req="$root/scripts/requirements-build.txt"
venv="$root/.venv-build"
log() { printf 'build-tools: %s\n' "$*" >&2; }
die() { printf 'build-tools: error: %s\n' "$*" >&2; exit 1; }

apt_install() { # packages...
    local sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null \
            || die "need root or password-less sudo to apt-get install $*"
        sudo=(sudo -n)
    fi
    command -v apt-get >/dev/null 2>&1 || die "no apt-get: install $* by hand"
    log "apt-get install $*"
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update -qq >&2 || log "apt-get update failed; trying the install anyway"
    "${sudo[@]}" apt-get install -y -qq --no-install-recommends "$@" >&2 || die "apt-get install $* failed"
}

if ! rustup target list --installed 2>/dev/null | grep -qx x86_64-pc-windows-gnu; then
    log "rustup target add x86_64-pc-windows-gnu"
    rustup target add x86_64-pc-windows-gnu >&2 || die "rustup target add x86_64-pc-windows-gnu failed"
fi
if ! command -v x86_64-w64-mingw32-gcc >/dev/null 2>&1 || ! command -v x86_64-w64-mingw32-objdump >/dev/null 2>&1; then
    apt_install gcc-mingw-w64-x86-64 binutils-mingw-w64-x86-64
fi

if [ "${1:-}" = --test ] && ! command -v wine >/dev/null 2>&1; then
    apt_install wine wine64
fi
# llvm-objdump reads the macOS libraries a second way in tests/python/test_macos.py.
if [ "${1:-}" = --test ] && ! command -v llvm-objdump >/dev/null 2>&1; then
    apt_install llvm
fi

# SUNDIALS CVODE (Debian's libsundials-dev, 6.4.1 in Debian 12) for the C master of
# tests/python/test_cvode_jacobian.py (tests/c_master/cvode_master.c).
if [ "${1:-}" = --test ] && ! printf '#include <cvode/cvode.h>\n' | cc -E -x c - >/dev/null 2>&1; then
    apt_install libsundials-dev
fi

# aarch64 Linux, for the FMI 3.0 FMUs (binaries/aarch64-linux; FMI 2.0 names no folder for
# it): the Rust target (linked by cargo zigbuild like linux64), and for the tests qemu-user with
# Debian's aarch64 glibc to run the library (tests/python/test_fmi3.py).
if ! rustup target list --installed 2>/dev/null | grep -qx aarch64-unknown-linux-gnu; then
    log "rustup target add aarch64-unknown-linux-gnu"
    rustup target add aarch64-unknown-linux-gnu >&2 || die "rustup target add aarch64-unknown-linux-gnu failed"
fi
if [ "${1:-}" = --test ] && { ! command -v qemu-aarch64 >/dev/null 2>&1 || [ ! -e /usr/aarch64-linux-gnu/lib/ld-linux-aarch64.so.1 ]; }; then
    apt_install qemu-user libc6-arm64-cross
fi

# macOS (x86_64 and arm64), for the darwin binaries: only the Rust targets; cargo zigbuild links
# them with zig's own libSystem stubs (no Apple SDK).
for t in x86_64-apple-darwin aarch64-apple-darwin; do
    if ! rustup target list --installed 2>/dev/null | grep -qx "$t"; then
        log "rustup target add $t"
        rustup target add "$t" >&2 || die "rustup target add $t failed"
    fi
done

stamp="$venv/.requirements-build.stamp"
want="$(sha256sum "$req" | cut -d' ' -f1)"
if [ ! -x "$venv/bin/cargo-zigbuild" ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
    log "creating $venv (scripts/requirements-build.txt)"
    rm -rf "$venv"
    python3 -m venv "$venv" >&2 || die "python3 -m venv failed (Debian: apt-get install python3-venv)"
    "$venv/bin/python" -m pip install --disable-pip-version-check --no-input -q -r "$req" >&2 \
        || die "pip could not install scripts/requirements-build.txt"
    printf '%s\n' "$want" >"$stamp"
fi
"$venv/bin/python" -m ziglang version >/dev/null || die "zig from the ziglang package does not run"
printf '%s\n' "$venv/bin"
