#!/usr/bin/env bash
# The FMUs' end-to-end tests: builds out/*.fmu (scripts/build-fmu.sh) and the Rust reference
# run, creates the pinned Python venv (scripts/python-env.sh) and runs pytest on tests/python:
# the gear pair with fmpy (test_fmu.py, test_robustness.py), the drivetrain FMUs and the
# motor -> gear -> propeller chain on libcosim and fmpy (test_chain.py), the two-stage gearbox
# chain on libcosim, fmpy and Ecos with its hand calculation and run-up figure
# (test_chain_stages.py), the archive checks and atomic outputs (test_archives.py) and the
# command line of scripts/chain.py (test_chain_cli.py), Model Exchange under fmpy's CVode against
# Co-Simulation, with and without impacts (test_model_exchange.py), the platforms
# (test_platforms.py: glibc 2.17 and DLL import checks, every FMU's win64 DLL under wine against
# its linux64 library, every advertised bound accepted), the Python package `beveloid` against
# the `beveloid` command line, locally and on Dask (test_beveloid.py), and the fmpy parameter
# variation on Dask (test_fmpy_dask.py), the code blocks of README.md and docs/*.md run as
# written (test_doc_examples.py), the FMI 3.0 FMUs out/fmi3/*.fmu (test_fmi3.py: fmpy
# CS and ME against FMI 2.0, aarch64-linux under qemu-user), SUNDIALS CVODE from a C master
# with the FMU's Jacobian and with its own differences (test_cvode_jacobian.py); then the valgrind leak
# check of the gear library (scripts/leak-check.sh). Extra arguments go to pytest. Exit status:
# pytest's (where "no tests collected", 5, is a failure too), else the leak check's.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
target="${CARGO_TARGET_DIR:-target}"
fmus="$(scripts/build-fmu.sh)"
# objdump for the import tables, mingw-w64 for the Windows test master, wine to run it,
# qemu-user and the aarch64 glibc for the FMI 3.0 aarch64-linux binaries, libsundials-dev for
# the CVODE master.
PATH="$(scripts/build-tools.sh --test):$PATH"
fmu="$(printf '%s\n' "$fmus" | grep -v '/fmi3/' | grep '/beveloid_gear\.fmu$')"
cargo build --release --example reference_run --bin beveloid >&2
py="$(scripts/python-env.sh)"
export BEVELOID_FMU="$fmu"
# The drivetrain FMUs (marine_propeller, drive_motor) next to it, for the chain tests.
export BEVELOID_FMU_DIR="$(dirname "$fmu")"
# The FMI 3.0 FMUs (the same libraries packed with the FMI 3.0 model description).
export BEVELOID_FMU3_DIR="$BEVELOID_FMU_DIR/fmi3"
export BEVELOID_REFERENCE_RUN="$target/release/examples/reference_run"
export BEVELOID_CLI="$target/release/beveloid"
# rust-fmi's fmi-sim 0.7.0 for test_fmi_sim.py, installed pinned on the first run (minutes).
# (An install that fails stops the tests here: `export VAR="$(...)"` would hide the failure and
# the tests would be skipped.)
fmi_sim="$(scripts/fmi-sim.sh)"
export BEVELOID_FMI_SIM="$fmi_sim"
status=0
# pytest keeps the temporary folders of its last three runs (several GB here: FMUs, sweeps,
# run-up records); only a failed test's folder is kept, for looking into.
"$py" -m pytest tests/python -q -o tmp_path_retention_policy=failed "$@" || status=$?
case "$status" in
    0) ;;
    5) echo "test-fmu: pytest collected no tests" >&2; exit 1 ;;
    *) echo "test-fmu: pytest failed (exit status $status)" >&2 ;;
esac
# The shipped linux64 library when it was built (the host build otherwise).
lib="$target/x86_64-unknown-linux-gnu/release/libbeveloid_gear.so"
[ -f "$lib" ] && [ "${FMU_PLATFORMS:-linux64}" != host ] || lib="$target/release/libbeveloid_gear.so"
scripts/leak-check.sh "$lib" || {
    echo "test-fmu: the leak check failed" >&2
    [ "$status" -ne 0 ] || status=1
}
exit "$status"
