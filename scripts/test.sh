#!/usr/bin/env bash
# Runs every test of the project on a fresh machine: formatting and lints, the Rust unit and
# integration tests (physics limits, FMI ABI), then the FMU-level tests (fmpy in a venv, C master).
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy --workspace --all-targets -- -D warnings"
cargo clippy --workspace --all-targets -- -D warnings
echo "== cargo doc --no-deps --workspace (warnings are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --workspace --quiet
echo "== cargo test"
cargo test
if [ -x scripts/test-fmu.sh ]; then
  echo "== FMU tests (fmpy, C master)"
  scripts/test-fmu.sh
fi
