#!/usr/bin/env bash
# Creates (or brings up to date) the project's Python test environment in
# .venv at the repository root, with the exact versions pinned in
# scripts/requirements-test.txt (fmpy, numpy, scipy, pytest, lxml, libcosimpy, ecospy,
# matplotlib, ...), with python/ (the beveloid_chain package of the co-simulation chain)
# on its path through a .pth file.
#
#   scripts/python-env.sh            # prints the venv's python on stdout
#   PY="$(scripts/python-env.sh)"    # progress goes to stderr
#
# It also builds the Python package `beveloid` (pybeveloid/: PyO3 + maturin, the
# pinned maturin from requirements-test.txt) from the Rust crate and installs its
# wheel into the venv; this needs cargo (offline but for crates.io).
#
# Idempotent: a hash of requirements-test.txt and the interpreter version is
# kept in .venv; when both are unchanged the script only checks that the
# venv still imports, and prints the path.  Likewise a hash of the sources of
# `beveloid` (Cargo.toml, Cargo.lock, src/, crates/interface, crates/fmi, pybeveloid/): the
# package is rebuilt only when they changed or it does not import.  Delete
# .venv to start afresh.
#
# Needs python3 (>= 3.11) with pip.  If "python3 -m venv" is unusable
# because ensurepip is missing (Debian/Ubuntu without python3-venv), the
# script installs pythonX.Y-venv with apt-get when it runs as root (or has
# password-less sudo); otherwise it falls back to virtualenv from PyPI.
#
# Environment: PYTHON (interpreter to build the venv from, default python3);
# CARGO_TARGET_DIR (where cargo builds `beveloid`, default target/).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
req="$root/scripts/requirements-test.txt"
venv="$root/.venv"
vpy="$venv/bin/python"
stamp="$venv/.requirements-test.stamp"
PYTHON="${PYTHON:-python3}"
# pinned fallback tool, used only when the stdlib venv cannot be used
VIRTUALENV_PIN="virtualenv==21.17.4"

log() { printf 'python-env: %s\n' "$*" >&2; }
die() { printf 'python-env: error: %s\n' "$*" >&2; exit 1; }

[ -f "$req" ] || die "missing $req"

# The stamp: hash of the requirements file plus the venv's interpreter version.
stamp_of() { # $1 = python to compute with
    "$1" - "$req" <<'PY'
import hashlib, sys
with open(sys.argv[1], "rb") as f:
    digest = hashlib.sha256(f.read()).hexdigest()
print(f"{digest} python-{sys.version.split()[0]}")
PY
}

check_imports() { # $1 = python; quiet unless it fails
    "$1" -c 'import fmpy, fmpy.validation, numpy, scipy, pytest, lxml.etree, matplotlib, pyssp_standard, pandas, dask, distributed
from libcosimpy._internal import libcosimc; libcosimc()
import ecospy
import beveloid_chain' 2>/dev/null
}

# The project's own Python package, python/beveloid_chain: importable from the source tree
# through a .pth file in the venv's site-packages (nothing to build or download; rewritten on
# every run, so a moved checkout is followed).
link_package() { # $1 = the venv's python
    local site
    site="$("$1" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')" || return 1
    printf '%s\n' "$root/python" >"$site/beveloid_chain.pth"
}

# --- the Python package `beveloid`, built from the Rust crate ------------------
pkg_stamp="$venv/.beveloid.stamp"
pkg_hash() { # hash of every source file of the extension and its package
    "$vpy" - "$root" <<'PY'
import hashlib, os, sys
root = sys.argv[1]
h = hashlib.sha256()
paths = ["Cargo.toml", "Cargo.lock"]
for top in ("src", "crates/interface", "crates/fmi", "pybeveloid"):
    for d, dirs, files in os.walk(os.path.join(root, top)):
        dirs[:] = sorted(x for x in dirs if x not in ("target", "__pycache__"))
        paths += sorted(os.path.relpath(os.path.join(d, f), root) for f in files)
for p in paths:
    h.update(p.encode() + b"\0")
    with open(os.path.join(root, p), "rb") as f:
        h.update(hashlib.sha256(f.read()).digest())
print(h.hexdigest())
PY
}
install_beveloid() {
    local want
    want="$(pkg_hash)"
    if [ -f "$pkg_stamp" ] && [ "$want" = "$(cat "$pkg_stamp")" ] \
            && "$vpy" -c 'import beveloid' 2>/dev/null; then
        return 0
    fi
    command -v cargo >/dev/null 2>&1 || die "cargo not found: the Python package beveloid is built from the Rust crate"
    rm -f "$pkg_stamp"
    log "building the Python package beveloid (maturin build --release -m pybeveloid/Cargo.toml)"
    local wheels
    wheels="$(mktemp -d)"
    # maturin builds the extension's own package.
    "$venv/bin/maturin" build --release --quiet --interpreter "$vpy" -m "$root/pybeveloid/Cargo.toml" -o "$wheels" >&2 \
        || { rm -rf "$wheels"; die "maturin could not build pybeveloid (see above)"; }
    "$vpy" -m pip install --disable-pip-version-check --no-input -q --no-deps --force-reinstall \
        "$wheels"/beveloid-*.whl >&2 || { rm -rf "$wheels"; die "pip could not install the beveloid wheel"; }
    rm -rf "$wheels"
    "$vpy" -c 'import beveloid, dask, distributed, pandas' >&2 || die "the venv cannot import beveloid"
    log "beveloid $("$vpy" -c 'import beveloid; print(beveloid.__version__)') installed"
    printf '%s\n' "$want" >"$pkg_stamp"
}

# --- fast path: nothing to do ------------------------------------------------
if [ -x "$vpy" ] && [ -f "$stamp" ] && want="$(stamp_of "$vpy" 2>/dev/null)" \
        && [ "$want" = "$(cat "$stamp")" ] && link_package "$vpy" && check_imports "$vpy"; then
    install_beveloid
    log "up to date ($venv)"
    printf '%s\n' "$vpy"
    exit 0
fi

# --- the base interpreter ----------------------------------------------------
command -v "$PYTHON" >/dev/null 2>&1 \
    || die "'$PYTHON' not found: install Python >= 3.11 (Debian: apt-get install python3 python3-venv python3-pip)"
"$PYTHON" -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else 1)' \
    || die "$("$PYTHON" -V 2>&1) is too old: the pinned numpy/scipy need Python >= 3.11 (set PYTHON=...)"
pyver="$("$PYTHON" -c 'import sys; print("%d.%d" % sys.version_info[:2])')"

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

try_stdlib_venv() {
    rm -rf "$venv"
    if "$PYTHON" -m venv "$venv" >"$tmp/venv.log" 2>&1 && [ -x "$vpy" ] && "$vpy" -m pip --version >/dev/null 2>&1; then
        return 0
    fi
    rm -rf "$venv"
    return 1
}

install_debian_venv() { # python3 -m venv on Debian/Ubuntu needs pythonX.Y-venv
    command -v apt-get >/dev/null 2>&1 || return 1
    local sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
            sudo=(sudo -n)
        else
            log "not root and no password-less sudo: cannot apt-get install python${pyver}-venv"
            return 1
        fi
    fi
    log "ensurepip is missing: installing python${pyver}-venv with apt-get"
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update -qq >"$tmp/apt.log" 2>&1 \
        || log "apt-get update failed; trying the install anyway"
    if "${sudo[@]}" apt-get install -y -qq --no-install-recommends "python${pyver}-venv" >>"$tmp/apt.log" 2>&1 \
        || "${sudo[@]}" apt-get install -y -qq --no-install-recommends python3-venv >>"$tmp/apt.log" 2>&1; then
        return 0
    fi
    tail -n 20 "$tmp/apt.log" | sed 's/^/  apt-get: /' >&2
    log "apt-get could not install python${pyver}-venv or python3-venv"
    return 1
}

try_virtualenv() { # fallback: virtualenv from PyPI, installed into a temporary folder
    "$PYTHON" -m pip --version >/dev/null 2>&1 || { log "'$PYTHON -m pip' is not available either"; return 1; }
    log "falling back to $VIRTUALENV_PIN from PyPI"
    PIP_ROOT_USER_ACTION=ignore "$PYTHON" -m pip install --disable-pip-version-check --no-input -q \
        --target "$tmp/virtualenv" "$VIRTUALENV_PIN" >&2 || return 1
    rm -rf "$venv"
    PYTHONPATH="$tmp/virtualenv" "$PYTHON" -m virtualenv -q "$venv" >&2 && [ -x "$vpy" ]
}

# --- create the venv if it is missing or broken ------------------------------
if [ -x "$vpy" ] && "$vpy" -m pip --version >/dev/null 2>&1; then
    log "updating the existing venv ($venv)"
else
    log "creating $venv from $("$PYTHON" -V 2>&1)"
    if ! try_stdlib_venv; then
        if ! "$PYTHON" -c 'import ensurepip, venv' 2>/dev/null && install_debian_venv && try_stdlib_venv; then
            :
        elif try_virtualenv; then
            :
        else
            [ -s "$tmp/venv.log" ] && sed 's/^/  venv: /' "$tmp/venv.log" >&2
            die "could not create a virtual environment at $venv (Debian/Ubuntu: apt-get install python${pyver}-venv)"
        fi
    fi
fi

# --- install the pinned requirements ----------------------------------------
rm -f "$stamp"
log "installing scripts/requirements-test.txt"
"$vpy" -m pip install --disable-pip-version-check --no-input --prefer-binary -q -r "$req" >&2 \
    || die "pip could not install scripts/requirements-test.txt (see above)"
"$vpy" -m pip check >&2 || die "inconsistent packages in $venv (pip check)"
link_package "$vpy" || die "could not put $root/python on the venv's path"

# libcosimpy's bundled libcosimc.so links the system's libstdc++ and libatomic: install them
# (Debian/Ubuntu, as root or with password-less sudo) when the library does not load.
load_libcosimc() { "$vpy" -c 'from libcosimpy._internal import libcosimc; libcosimc()' 2>"$tmp/libcosimc.log"; }
if ! load_libcosimc; then
    sed 's/^/  libcosimc: /' "$tmp/libcosimc.log" >&2
    if command -v apt-get >/dev/null 2>&1; then
        sudo=()
        if [ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
            sudo=(sudo -n)
        fi
        log "libcosimc.so does not load: installing libstdc++6 libatomic1 with apt-get"
        export DEBIAN_FRONTEND=noninteractive
        "${sudo[@]}" apt-get update -qq >"$tmp/apt.log" 2>&1 || true
        "${sudo[@]}" apt-get install -y -qq --no-install-recommends libstdc++6 libatomic1 >>"$tmp/apt.log" 2>&1 \
            || tail -n 20 "$tmp/apt.log" | sed 's/^/  apt-get: /' >&2
    fi
    load_libcosimc || die "libcosimpy's libcosimc.so does not load (needs libstdc++6 and libatomic1)"
fi
# ecospy's bundled libecosc.so links the system's libtbb (Debian: libtbb12): install it the same
# way when ecospy does not import.
load_ecos() { "$vpy" -c 'import ecospy' 2>"$tmp/ecos.log"; }
if ! load_ecos; then
    sed 's/^/  ecospy: /' "$tmp/ecos.log" >&2
    if command -v apt-get >/dev/null 2>&1; then
        sudo=()
        if [ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
            sudo=(sudo -n)
        fi
        log "ecospy's libecosc.so does not load: installing libtbb12 with apt-get"
        export DEBIAN_FRONTEND=noninteractive
        "${sudo[@]}" apt-get update -qq >"$tmp/apt.log" 2>&1 || true
        "${sudo[@]}" apt-get install -y -qq --no-install-recommends libtbb12 >>"$tmp/apt.log" 2>&1 \
            || tail -n 20 "$tmp/apt.log" | sed 's/^/  apt-get: /' >&2
    fi
    load_ecos || die "ecospy's libecosc.so does not load (needs libtbb.so.12: Debian libtbb12)"
fi
check_imports "$vpy" || { "$vpy" -c 'import fmpy, fmpy.validation, numpy, scipy, pytest, lxml.etree, matplotlib, pyssp_standard, libcosimpy, beveloid_chain' >&2 || true; die "the venv cannot import the test packages"; }
log "$("$vpy" -c 'import fmpy, numpy, scipy, pytest, lxml.etree as e, matplotlib, importlib.metadata as m; print("fmpy", fmpy.__version__, "numpy", numpy.__version__, "scipy", scipy.__version__, "pytest", pytest.__version__, "lxml", ".".join(map(str, e.LXML_VERSION[:3])), "libcosimpy", m.version("libcosimpy"), "ecospy", m.version("ecospy"), "matplotlib", matplotlib.__version__)')"
stamp_of "$vpy" >"$stamp"
install_beveloid
printf '%s\n' "$vpy"
