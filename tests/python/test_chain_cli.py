"""The command line of scripts/chain.py (run by scripts/test-fmu.sh):

- bad numbers (--step 0, --stop nan, ...) are argparse errors (exit status 2, no traceback);
- ``libcosim`` takes --setpoint-rpm and --full-gear over the SSP's values: the run equals that of
  an SSP written with them;
- ``libcosim`` checks the archive first and runs in a child process: an SSP that is not one
  ends in an error message and exit status 1, not a traceback or a crash;
- ``compare --out DIR`` writes into DIR, ``compare`` alone into a temporary directory; both
  leave out/ alone;
- ``--stages 2``: ``ssp`` writes the two-stage archive, ``libcosim`` and ``ecos`` run it with the
  same states, ``compare`` reports it against the hand calculation; an archive of the other
  chain is refused.
"""

import os
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

import beveloid_chain as ch

ROOT = Path(__file__).resolve().parents[2]

SCRIPT = ROOT / "scripts" / "chain.py"
STOP = 0.01  # s: 100 communication steps of 0.1 ms


def cli(*args, timeout=600):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True,
                          text=True, timeout=timeout, env=dict(os.environ))


@pytest.mark.parametrize("args", [
    ["fmpy", "--step", "0"],
    ["fmpy", "--step", "-1e-4"],
    ["fmpy", "--stop", "nan"],
    ["fmpy", "--stop", "inf"],
    ["compare", "--step", "nan"],
    ["libcosim", "x.ssp", "--stop", "0"],
    ["libcosim", "x.ssp", "--setpoint-rpm", "nan"],
    ["fmpy", "--setpoint-rpm", "-5"],
    ["fmpy", "--step", "1e-12"],
    ["fmpy", "--step", "0.1", "--stop", "0.01"],
    ["fmpy", "--step", "1e-9", "--stop", "1"],
    ["speed", "--step", "abc"],
    ["fmpy", "--stages", "3"],
    ["fmpy", "--stages", "2", "--shaft"],
    ["speed", "--stages", "2"],
    ["ecos", "x.ssp", "--setpoint-rpm", "900"],
    ["ecos", "x.ssp", "--full-gear"],
])
def test_bad_numbers_are_argparse_errors(args):
    proc = cli(*args)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert "Traceback" not in proc.stderr, proc.stderr
    assert "error:" in proc.stderr, proc.stderr


def _equal_runs(a, b):
    keys = [k for k in a if k not in ("time", "timing")]
    assert keys and sorted(keys) == sorted(k for k in b if k not in ("time", "timing"))
    for k in keys:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)


def test_libcosim_takes_the_setpoint_over_the_ssp(tmp_path):
    default = ch.Chain(stop=STOP)
    asked = ch.Chain(stop=STOP, setpoint_rpm=999.0)
    ssp = ch.write_ssp(default, tmp_path / "default.ssp")
    out = tmp_path / "asked.npz"
    proc = cli("libcosim", ssp, "--stop", STOP, "--setpoint-rpm", 999, "--out", out)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    got = ch.load_result(out)
    written = ch.run_libcosim_subprocess(ch.write_ssp(asked, tmp_path / "999.ssp"), asked,
                                         tmp_path / "999.npz")
    _equal_runs(got, written)
    rpm = got["gear.pinion.speed"] / ch.RPM
    assert abs(rpm[0] / 999.0 - 1) < 0.01, rpm[:5]
    # Without the option the SSP's own set-point (2500 rpm) holds.
    proc = cli("libcosim", ssp, "--stop", STOP, "--out", tmp_path / "own.npz")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    own = ch.load_result(tmp_path / "own.npz")["gear.pinion.speed"] / ch.RPM
    assert abs(own[0] / 2500.0 - 1) < 0.01, own[:5]


def test_libcosim_takes_the_full_gear_over_the_ssp(tmp_path):
    stop = 0.002
    cheap = ch.Chain(stop=stop)
    full = ch.Chain(stop=stop, cheap_gear=False)
    ssp = ch.write_ssp(cheap, tmp_path / "cheap.ssp")
    out = tmp_path / "full.npz"
    proc = cli("libcosim", ssp, "--stop", stop, "--full-gear", "--out", out)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    got = ch.load_result(out)
    written = ch.run_libcosim_subprocess(ch.write_ssp(full, tmp_path / "full.ssp"), full,
                                         tmp_path / "written.npz")
    _equal_runs(got, written)
    plain = ch.run_libcosim_subprocess(ssp, cheap, tmp_path / "plain.npz")
    assert not np.array_equal(plain["gear.mesh.dte"], got["gear.mesh.dte"])


@pytest.mark.parametrize("content", [b"not a zip archive",
                                     "zip with a broken SystemStructure.ssd"])
def test_a_bad_ssp_is_an_error_message(tmp_path, content):
    ssp = tmp_path / "bad.ssp"
    if isinstance(content, bytes):
        ssp.write_bytes(content)
    else:
        with zipfile.ZipFile(ssp, "w") as z:
            z.writestr("SystemStructure.ssd", "<ssd:SystemStructureDescription version=")
    proc = cli("libcosim", ssp, "--stop", STOP)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert "Traceback" not in proc.stderr and 'File "' not in proc.stderr, proc.stderr
    # Refused by the archive check before libcosim sees it (tests/python/test_archives.py has
    # every kind of damage, and libcosim's own errors on an archive that passes the check).
    reason = "not a ZIP archive" if isinstance(content, bytes) else "not well-formed XML"
    assert proc.stderr.startswith(f"error: {ssp}: "), proc.stderr
    assert reason in proc.stderr, proc.stderr


def test_a_missing_ssp_is_an_error_message(tmp_path):
    proc = cli("libcosim", tmp_path / "none.ssp", "--stop", STOP)
    assert proc.returncode == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert "none.ssp: no such file" in proc.stderr, proc.stderr


def test_compare_writes_into_out_and_leaves_out_alone(tmp_path):
    def state():
        out = ROOT / "out"
        return {p.name: p.stat().st_mtime_ns for p in out.iterdir()} if out.is_dir() else {}

    before = state()
    target = tmp_path / "cmp"
    proc = cli("compare", "--stop", STOP, "--out", target)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    for name in ("drivetrain.ssp", "chain_libcosim.npz", "chain_fmpy.npz", "compare.json"):
        assert (target / name).stat().st_size > 0, name
    assert state() == before
    # Without --out nothing is written anywhere but a temporary directory.
    proc = cli("compare", "--stop", STOP)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert state() == before


def test_two_stages_on_the_command_line(tmp_path):
    ssp = tmp_path / "gearbox.ssp"
    proc = cli("ssp", ssp, "--stages", 2)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert ch.check_ssp(ssp)["gear2"] == "resources/gear2/beveloid_gear.fmu"
    runs = {}
    for engine in ("libcosim", "ecos"):
        out = tmp_path / f"{engine}.npz"
        proc = cli(engine, ssp, "--stages", 2, "--stop", STOP, "--out", out)
        assert proc.returncode == 0, proc.stdout + proc.stderr
        runs[engine] = ch.load_result(out)
    a, b = runs["libcosim"], runs["ecos"]
    assert len(a["time"]) == len(b["time"]) == 100
    for key in ("gear1.pinion.speed", "gear2.pinion.speed", "shaft1.shaft.twist"):
        np.testing.assert_allclose(b[key], a[key], rtol=1e-9, err_msg=key)
    # An archive of the other chain is refused by the check, with what it lacks.
    one = ch.write_ssp(ch.Chain(stop=STOP), tmp_path / "one.ssp")
    proc = cli("libcosim", one, "--stages", 2, "--stop", STOP)
    assert proc.returncode == 1 and "no component 'gear1'" in proc.stderr, proc.stderr
    # compare: the hand calculation's quantities of the two-stage chain.
    proc = cli("compare", "--stages", 2, "--stop", STOP, "--out", tmp_path / "cmp")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    import json

    report = json.loads((tmp_path / "cmp" / "compare.json").read_text())
    assert report["hand"]["motor.torque"] == pytest.approx(595.2446, rel=1e-6)
    assert set(report["libcosim"]) == {k for _, k in ch.checked_quantities(ch.Chain(stages=2))}


def test_libcosim_takes_the_setpoint_over_a_two_stage_ssp(tmp_path):
    """--setpoint-rpm over a two-stage archive: the motor's set-point and every initial speed
    down both ratios, as in an archive written with that set-point."""
    ssp = ch.write_ssp(ch.Chain(stages=2, stop=STOP), tmp_path / "default.ssp")
    out = tmp_path / "asked.npz"
    proc = cli("libcosim", ssp, "--stages", 2, "--stop", STOP, "--setpoint-rpm", 1500,
               "--out", out)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    asked = ch.Chain(stages=2, stop=STOP, setpoint_rpm=1500.0)
    written = ch.run_libcosim_subprocess(ch.write_ssp(asked, tmp_path / "1500.ssp"), asked,
                                         tmp_path / "1500.npz")
    got = ch.load_result(out)
    _equal_runs(got, written)
    hand = ch.operating_point(asked)
    assert abs(got["gear2.gear.speed"][0] / hand["gear2.gear.speed"] - 1) < 0.01
