#!/usr/bin/env bash
# Leak check of the FMU library: tests/c_master/leak_master.c runs INSTANCES instances (default
# 1000; each steps STEPS times, default 20, saves/serializes/deserializes/restores FMU states and
# makes refused calls) under valgrind's memcheck. Fails on any memcheck error and on
# "definitely lost" or "indirectly lost" bytes > 0.
#
#   scripts/leak-check.sh [library.so]   # default: the release library scripts/build-fmu.sh builds
#
# valgrind is installed with apt-get when it is missing (as root or with password-less sudo);
# only when that is impossible the check is skipped, with a message saying so.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
target="${CARGO_TARGET_DIR:-target}"
INSTANCES="${INSTANCES:-1000}"
STEPS="${STEPS:-20}"
log() { printf 'leak-check: %s\n' "$*" >&2; }

if ! command -v valgrind >/dev/null 2>&1; then
    sudo=()
    if [ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
        sudo=(sudo -n)
    fi
    if command -v apt-get >/dev/null 2>&1 && { [ "$(id -u)" -eq 0 ] || [ ${#sudo[@]} -gt 0 ]; }; then
        log "installing valgrind with apt-get"
        export DEBIAN_FRONTEND=noninteractive
        "${sudo[@]}" apt-get update -qq >&2 || log "apt-get update failed; trying the install anyway"
        "${sudo[@]}" apt-get install -y -qq valgrind >&2 || true
    fi
    if ! command -v valgrind >/dev/null 2>&1; then
        log "SKIPPED: valgrind is missing and could not be installed (needs apt-get as root)"
        exit 0
    fi
fi

lib="${1:-}"
if [ -z "$lib" ]; then
    scripts/build-fmu.sh >/dev/null
    lib="$target/release/libbeveloid_gear.so"
fi
[ -f "$lib" ] || { log "no library $lib"; exit 1; }

xml=src/simulation/modelDescription.xml
guid="$(sed -n 's/.*<fmiModelDescription[^>]* guid="\([^"]*\)".*/\1/p' "$xml")"
vr() { sed -n "s/.*<ScalarVariable name=\"$1\" valueReference=\"\([0-9]*\)\".*/\1/p" "$xml"; }

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"${CC:-cc}" -std=c99 -Wall -Wextra -Werror -g -o "$tmp/leak_master" tests/c_master/leak_master.c \
    -I fmi_headers -ldl
args=("$lib" "$guid" "$INSTANCES" "$STEPS" "$(vr mesh.stiffness_model)" "$(vr model.roughness)"
      "$(vr model.friction)" "$(vr mesh.force)")
memcheck() { # $1 = log file, then the master's arguments
    local out="$1"; shift
    valgrind --leak-check=full --show-leak-kinds=definite,indirect \
        --errors-for-leak-kinds=definite,indirect --error-exitcode=99 \
        --log-file="$out" "$tmp/leak_master" "$@"
}
# Self-test: an instance the master forgets to free must be reported as lost.
if memcheck "$tmp/self-test.log" "${args[@]:0:2}" 2 1 "${args[@]:4}" forget >/dev/null \
        || ! grep -q 'definitely lost: [1-9]' "$tmp/self-test.log"; then
    cat "$tmp/self-test.log" >&2
    log "FAILED: the self-test's forgotten instance was not reported as lost"
    exit 1
fi
log "self-test: a forgotten instance is reported ($(sed -n 's/.*definitely lost: \(.*\)/\1/p' "$tmp/self-test.log"))"
log "valgrind: $INSTANCES instances, $STEPS steps each"
status=0
memcheck "$tmp/valgrind.log" "${args[@]}" || status=$?
sed -n '/HEAP SUMMARY/,$p' "$tmp/valgrind.log" | sed 's/^==[0-9]*== //' >&2
bytes() { sed -n "s/.*$1: \([0-9,]*\) bytes.*/\1/p" "$tmp/valgrind.log" | tr -d , | tail -n 1; }
definite="$(bytes 'definitely lost')"
indirect="$(bytes 'indirectly lost')"
if [ "$status" -ne 0 ] || [ "${definite:-0}" != 0 ] || [ "${indirect:-0}" != 0 ]; then
    grep -q 'ERROR SUMMARY' "$tmp/valgrind.log" || cat "$tmp/valgrind.log" >&2
    log "FAILED: exit status $status, definitely lost ${definite:-0} B, indirectly lost ${indirect:-0} B"
    exit 1
fi
log "passed: definitely lost ${definite:-0} B, indirectly lost ${indirect:-0} B"
