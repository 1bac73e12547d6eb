"""The Python package `beveloid` (pybeveloid/, installed into .venv by scripts/python-env.sh)
against the `beveloid` command line, run by scripts/test-fmu.sh:

- `import beveloid` works, with dask.distributed and pandas;
- simulate, classify, sweep and sweep2d give the command line's numbers exactly (its CSV/JSON
  files, parsed independently with Python's float());
- a sweep through a LocalCluster of two worker processes gives exactly the serial result, also
  when one worker is killed mid-way (Dask reschedules its tasks);
- a failed point is reported in its row, the others kept; an interrupted sweep resumes from the
  points kept in out/.sweep, from Python or from the command line;
- `python -m beveloid sweep --scheduler ADDRESS` runs on a given scheduler.

Short runs (harmonic mesh stiffness, few mesh periods) keep it fast.
"""

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[2]
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
CLI = Path(os.environ.get("BEVELOID_CLI", TARGET / "release" / "beveloid"))

SETS = ["mesh.stiffness_model=2"]
RUN = dict(transient=10, periods=24)
CLI_RUN = ["--set", "mesh.stiffness_model=2", "--transient", "10", "--periods", "24"]
SWEEP = dict(param="pinion.Ra,gear.Ra", start="0.2um", stop="3um", steps=8)
CLI_SWEEP = ["--param", "pinion.Ra,gear.Ra", "--from", "0.2um", "--to", "3um", "--steps", "8"]

beveloid = pytest.importorskip("beveloid", reason="run scripts/python-env.sh")


def cli(*args):
    if not CLI.exists():
        subprocess.run(["cargo", "build", "--release", "--bin", "beveloid"], cwd=ROOT, check=True)
    return subprocess.run([str(CLI), *map(str, args)], check=True, capture_output=True, text=True)


def read(path):
    """A CSV of the command line, each number parsed by Python's float() (not pandas' C parser)."""
    return pd.read_csv(path, engine="python")


@pytest.fixture(scope="module")
def cli_sweep(tmp_path_factory):
    out = tmp_path_factory.mktemp("cli-sweep")
    cli("sweep", *CLI_SWEEP, *CLI_RUN, "--out", out)
    return out


@pytest.fixture(scope="module")
def cluster():
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as c:
        with Client(c) as client:
            yield client


def same_as_cli(out, cli_out, files=("classification.csv", "bifurcation.csv")):
    for f in files:
        assert (Path(out) / f).read_text() == (Path(cli_out) / f).read_text(), f


def test_import():
    import dask
    import distributed

    assert beveloid.__version__
    assert callable(beveloid.sweep) and callable(beveloid.sweep2d)
    assert dask.__version__ and distributed.__version__


def test_simulate_equals_cli(tmp_path):
    cli("simulate", *CLI_RUN, "--samples-per-period", 64, "--out", tmp_path)
    sim = beveloid.simulate(set=SETS, samples_per_period=64, **RUN)
    for name, df in [("simulate", sim.time_series), ("poincare", sim.poincare), ("spectrum", sim.spectrum)]:
        pd.testing.assert_frame_equal(df, read(tmp_path / f"{name}.csv"), check_exact=True)
    assert sim.mesh_frequency_hz > 0 and sim.description


def test_params_file_and_dict_equal_set(tmp_path):
    f = tmp_path / "p.toml"
    f.write_text('"operating.speed" = "3000rpm"\n[mesh]\nstiffness_model = 2\n')
    a = beveloid.classify(f, **RUN)
    b = beveloid.classify({"operating.speed": "3000rpm", "mesh.stiffness_model": 2}, **RUN)
    c = beveloid.classify(set=["operating.speed=3000rpm", *SETS], **RUN)
    cli("classify", "--params", f, "--transient", 10, "--periods", 24, "--out", tmp_path)
    ref = json.loads((tmp_path / "classify.json").read_text())
    assert a == b == c == ref
    with pytest.raises(ValueError, match="pinion.Raa"):
        beveloid.classify({"pinion.Raa": 1e-6})


def test_sweep_serial_equals_cli(tmp_path, cli_sweep):
    cls, bif = beveloid.sweep(**SWEEP, set=SETS, **RUN, client="serial", out=tmp_path, poincare=True, progress=False)
    same_as_cli(tmp_path, cli_sweep)
    pd.testing.assert_frame_equal(cls, read(cli_sweep / "classification.csv"), check_exact=True)
    pd.testing.assert_frame_equal(bif, read(cli_sweep / "bifurcation.csv"), check_exact=True)
    assert not (tmp_path / ".sweep").exists()
    # values= gives the same points as start/stop/steps
    values = beveloid.linspace("pinion.Ra", "0.2um", "3um", 8)
    again = beveloid.sweep("pinion.Ra,gear.Ra", values, set=SETS, **RUN, client="serial", progress=False)
    pd.testing.assert_frame_equal(again, cls, check_exact=True)


def test_sweep2d_equals_cli(tmp_path, cluster):
    axes = ["--x", "pinion.Ra", "--x-from", "0.5um", "--x-to", "2um", "--x-steps", 2,
            "--y", "operating.speed", "--y-from", "1500rpm", "--y-to", "3000rpm", "--y-steps", 3]
    cli("sweep2d", *axes, *CLI_RUN, "--out", tmp_path / "cli")
    df = beveloid.sweep2d("pinion.Ra", "operating.speed", x_start="0.5um", x_stop="2um", x_steps=2,
                          y_start="1500rpm", y_stop="3000rpm", y_steps=3, set=SETS, **RUN,
                          client=cluster, out=tmp_path / "py", progress=False)
    same_as_cli(tmp_path / "py", tmp_path / "cli", ["regime.csv"])
    pd.testing.assert_frame_equal(df, read(tmp_path / "cli" / "regime.csv"), check_exact=True)


def test_dask_two_workers_equals_serial(tmp_path, cluster, cli_sweep):
    seen = []
    df = beveloid.sweep(**SWEEP, set=SETS, **RUN, client=cluster, out=tmp_path, chunk_size=2,
                        progress=lambda done, total: seen.append((done, total)))
    same_as_cli(tmp_path, cli_sweep)
    pd.testing.assert_frame_equal(df, read(cli_sweep / "classification.csv"), check_exact=True)
    assert seen[-1] == (8, 8) and len(seen) == 8


def test_failed_point_in_its_row(cluster):
    # -1 µm is no roughness: that point fails (invalid value), the others are kept.
    df = beveloid.sweep("pinion.Ra", [0.8e-6, -1e-6, 1.6e-6], set=SETS, **RUN, client=cluster, progress=False)
    assert list(df["motion"] == "failed") == [False, True, False]
    assert "pinion.Ra" in df["error"][1]
    assert df["code"].notna().tolist() == [True, False, True]


def test_resume_from_python_and_from_the_cli(tmp_path, cli_sweep):
    class Stop(Exception):
        pass

    def stop_after(n):
        def progress(done, total):
            if done >= n:
                raise Stop

        return progress

    with pytest.raises(Stop):
        beveloid.sweep(**SWEEP, set=SETS, **RUN, client="serial", threads=1, chunk_size=1,
                       out=tmp_path, progress=stop_after(3))
    assert len(list((tmp_path / ".sweep" / "points").iterdir())) == 3
    seen = []
    beveloid.sweep(**SWEEP, set=SETS, **RUN, client="serial", out=tmp_path, progress=lambda d, t: seen.append(d))
    assert seen == [4, 5, 6, 7, 8]  # only the five points not kept were run
    same_as_cli(tmp_path, cli_sweep)
    # A sweep interrupted in Python is finished by the command line's --resume.
    other = tmp_path / "cli"
    with pytest.raises(Stop):
        beveloid.sweep(**SWEEP, set=SETS, **RUN, client="serial", threads=1, chunk_size=1,
                       out=other, progress=stop_after(2))
    r = cli("sweep", *CLI_SWEEP, *CLI_RUN, "--out", other, "--resume")
    assert "resuming: 2 of 8 points already finished" in r.stderr
    same_as_cli(other, cli_sweep)


def test_python_m_beveloid_on_a_scheduler(tmp_path, cluster, cli_sweep):
    address = cluster.scheduler.address
    r = subprocess.run([sys.executable, "-m", "beveloid", "sweep", "--scheduler", address, *CLI_SWEEP,
                        *CLI_RUN, "--out", tmp_path], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "progress: 8/8 points (100%)" in r.stderr
    same_as_cli(tmp_path, cli_sweep)


def test_default_is_a_local_cluster(capsys):
    """client=None: a LocalCluster made for the call (here of two workers), progress on stderr."""
    df = beveloid.sweep("pinion.Ra", ["0.4um", "1.2um"], set=SETS, **RUN, workers=2)
    ref = beveloid.sweep("pinion.Ra", ["0.4um", "1.2um"], set=SETS, **RUN, client="serial", progress=False)
    pd.testing.assert_frame_equal(df, ref, check_exact=True)
    assert df["value_um"].tolist() == [0.4, 1.2]
    assert "progress: 2/2 points (100%)" in capsys.readouterr().err


def test_worker_killed_midway(tmp_path, cluster, cli_sweep):
    """Runs last on the module's cluster: one of its two workers is killed once two points are
    in; Dask reschedules the lost tasks (the nanny restarts the worker) and the sweep completes
    with the same result."""
    pids = cluster.run(os.getpid)
    assert len(pids) == 2
    victim = sorted(pids.values())[0]
    killed = []

    def progress(done, total):
        if done == 2 and not killed:
            os.kill(victim, signal.SIGKILL)
            killed.append(victim)

    df = beveloid.sweep(**SWEEP, set=SETS, **RUN, client=cluster, out=tmp_path, chunk_size=1, progress=progress)
    assert killed
    same_as_cli(tmp_path, cli_sweep)
    pd.testing.assert_frame_equal(df, read(cli_sweep / "classification.csv"), check_exact=True)


def test_a_locked_output_directory_is_refused(tmp_path):
    """The command line's lock (flock on out/.sweep.lock), held here, keeps a Python sweep out of
    the directory; once released, the sweep runs."""
    import fcntl

    with open(tmp_path / ".sweep.lock", "a") as held:
        fcntl.flock(held.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        with pytest.raises(RuntimeError, match="in use by another sweep"):
            beveloid.sweep(**SWEEP, set=SETS, **RUN, client="serial", out=tmp_path, progress=False)
    df = beveloid.sweep(**SWEEP, set=SETS, **RUN, client="serial", out=tmp_path)
    assert len(df) == SWEEP["steps"]
