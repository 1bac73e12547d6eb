#!/usr/bin/env bash
# Installs, when missing, rust-fmi's simulator `fmi-sim`, pinned to 0.7.0 from crates.io with
# its own Cargo.lock (`cargo install --locked`), into .tools/fmi-sim/ of the repository, and
# prints the path of the binary. It needs libclang (bindgen, through fmi-sys): Debian's
# libclang-dev is installed with apt-get when no libclang is found (root or password-less sudo).
# Quick when the binary is there; the first install builds ~400 crates: 9.4 minutes measured on
# a 2-core VM shared with other builds (once per machine: the binary is kept).
#
#   "$(scripts/fmi-sim.sh)" --model out/beveloid_gear.fmu co-simulation
#   scripts/fmi-sim.sh --installed   # prints the path only if it is installed, else nothing
#
# tests/python/test_fmi_sim.py runs it on every FMU: scripts/test-fmu.sh installs it (this
# script) and passes the binary as BEVELOID_FMI_SIM; a pytest run without that variable skips
# those tests, with the reason.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
version=0.7.0
prefix="$root/.tools/fmi-sim"
bin="$prefix/bin/fmi-sim"
log() { printf 'fmi-sim.sh: %s\n' "$*" >&2; }
die() { printf 'fmi-sim.sh: error: %s\n' "$*" >&2; exit 1; }

# fmi-sim 0.7.0 prints its version on stderr ("Error: fmi-sim 0.7.0") with a failure status.
installed="$( [ -x "$bin" ] && "$bin" --version 2>&1 || true)"
case "$installed" in
    "fmi-sim $version" | "Error: fmi-sim $version"*) printf '%s\n' "$bin"; exit 0 ;;
esac
[ "${1:-}" != --installed ] || exit 0

# bindgen loads libclang.so, libclang-<version>.so or libclang.so.<version>; libclang-cpp
# (which Debian's llvm pulls in) is another library and does not count.
has_libclang() {
    local f
    for f in /usr/lib/llvm-*/lib/libclang.so* /usr/lib/llvm-*/lib/libclang-[0-9]*.so* \
        /usr/lib/*/libclang.so* /usr/lib/*/libclang-[0-9]*.so* /usr/lib/libclang.so*; do
        [ -e "$f" ] && return 0
    done
    return 1
}
if ! has_libclang; then
    sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null \
            || die "need root or password-less sudo to apt-get install libclang-dev"
        sudo=(sudo -n)
    fi
    command -v apt-get >/dev/null 2>&1 || die "no apt-get: install libclang by hand"
    log "apt-get install libclang-dev"
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update -qq >&2 || log "apt-get update failed; trying the install anyway"
    "${sudo[@]}" apt-get install -y -qq --no-install-recommends libclang-dev >&2 \
        || die "apt-get install libclang-dev failed"
fi

log "cargo install fmi-sim $version (first time only; takes minutes)"
# Its own target folder (cargo install's temporary one), not the workspace's.
env -u CARGO_TARGET_DIR cargo install --quiet --root "$prefix" fmi-sim --version "$version" \
    --locked >&2 || die "cargo install fmi-sim $version failed"
[ -x "$bin" ] || die "no $bin after the install"
printf '%s\n' "$bin"
