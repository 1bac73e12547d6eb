"""`beveloid simulate --stop-time T --output-interval H --output-file F.csv` against fmpy's
`simulate_fmu` on out/beveloid_gear.fmu (run by scripts/test-fmu.sh): the same experiment, the
same rows, every output equal bit for bit, so the command line's results compare with fmpy's
directly (crates/cli/tests/cli_record.rs compares it with the FMU's C ABI on the Rust side)."""

import csv
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

ROOT = Path(__file__).resolve().parents[2]
FMU = Path(os.environ.get("BEVELOID_FMU", ROOT / "out" / "beveloid_gear.fmu"))
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
CLI = Path(os.environ.get("BEVELOID_CLI", TARGET / "release" / "beveloid"))


def record(tmp_path, stop, interval, sets):
    """The command line's CSV: the header names and the rows, each number read by float()."""
    if not CLI.exists():
        subprocess.run(["cargo", "build", "--release", "--bin", "beveloid"], cwd=ROOT, check=True)
    path = tmp_path / "record.csv"
    args = [str(CLI), "simulate", "--stop-time", repr(stop), "--output-interval", repr(interval),
            "--output-file", str(path)]
    for name, value in sets.items():
        args += ["--set", f"{name}={value}"]
    subprocess.run(args, check=True, capture_output=True, text=True)
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


@pytest.mark.parametrize("stop,interval", [(0.02, 1e-4), (2.05e-3, 1e-4)],
                         ids=["on-grid", "stop-off-grid"])
def test_the_recording_is_fmpys_result_bit_for_bit(tmp_path, stop, interval):
    if not FMU.exists():
        pytest.fail(f"{FMU} is missing: run scripts/build-fmu.sh (or scripts/test-fmu.sh)")
    header, data = record(tmp_path, stop, interval,
                          {"pinion.Ra": "0.8um", "gear.Ra": "0.8um", "operating.speed": "3000rpm"})
    assert header[0] == "time"
    names = header[1:]
    result = simulate_fmu(str(FMU), stop_time=stop, output_interval=interval, output=names,
                          start_values={"pinion.Ra": 0.8e-6, "gear.Ra": 0.8e-6,
                                        "operating.speed": 100 * np.pi})
    assert len(result) == len(data)
    assert np.array_equal(result["time"], data[:, 0])
    assert data[-1, 0] == stop
    for i, name in enumerate(names):
        fmpy_values = result[name].astype(float)
        assert np.array_equal(fmpy_values, data[:, i + 1]), name
