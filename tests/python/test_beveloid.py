"""The Python package `beveloid` (pybeveloid/, installed into .venv by scripts/python-env.sh)
against the `beveloid` command line, run by scripts/test-fmu.sh:

- `import beveloid` works, with dask.distributed and pandas;
- simulate, classify, sweep and sweep2d give the command line's numbers exactly (its CSV/JSON
  files, parsed independently with Python's float());
- a sweep through a LocalCluster of two worker processes gives exactly the serial result, also
  when one worker is killed mid-way (Dask reschedules its tasks);
- a failed point is reported in its row, the others kept; an interrupted sweep resumes from the
  points kept in out/.sweep, from Python or from the command line;
- `python -m beveloid sweep --scheduler ADDRESS` runs on a given scheduler;
- `beveloid.parameters()` gives the FMU's variable names (checked against the FMU's model
  description) and values that every function takes back for the same results, bit for bit;
  a bad value gets the FMU's own message (fmpy's logger of the FMU, the same value);
- the DataFrames' columns have the same names and dtypes whatever the parameter and outcome;
- the default executor (worker threads) runs an unguarded script, processes=True in an
  unguarded script is refused before anything starts; a directory holding another run's
  unfinished sweep is refused (its points untouched) unless resume=True or restart=True, and a
  run that fails before any point leaves no .sweep behind.

Short runs (harmonic mesh stiffness, few mesh periods) keep it fast.
"""

import json
import math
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


def as_csv(df):
    """A sweep's DataFrame as the command line's CSV reads (``read``): the SI axis columns dropped,
    ``<axis>_display`` named ``<axis>_<unit>`` again, the dtypes pandas infers from the file."""
    renames = {}
    for axis in ("value", "x", "y"):
        if f"{axis}_display" in df:
            renames[f"{axis}_display"] = df.attrs[f"{axis}_csv_column"]
    out = df.drop(columns=[a for a in ("value", "x", "y") if a in df]).rename(columns=renames)
    return pd.read_csv(__import__("io").StringIO(out.to_csv(index=False)), engine="python")


def equal_to_cli(df, csv):
    pd.testing.assert_frame_equal(as_csv(df), read(csv), check_exact=True)


def test_import():
    import dask
    import distributed

    assert beveloid.__version__
    assert callable(beveloid.sweep) and callable(beveloid.sweep2d)
    assert dask.__version__ and distributed.__version__


def test_limits_are_the_command_lines(tmp_path):
    """The package's limits are the Rust library's (beveloid_gear::analysis::limits), which the
    command line's --help states: the same numbers, refused with the same range messages."""
    lim = beveloid._core.LIMITS
    assert lim["points"] == 100_000 and lim["periods"] == 100_000 and lim["max_period"] == 1000
    help_text = subprocess.run([CLI, "sweep", "--help"], capture_output=True, text=True, check=True).stdout
    assert f"1 to {lim['points']}" in help_text, help_text
    with pytest.raises(ValueError, match=r"periods = 0: out of range, allowed \[1, 100000\]"):
        beveloid.classify(periods=0)
    with pytest.raises(ValueError, match=r"rel_tol = 1: out of range, allowed \(0, 1\)"):
        beveloid.classify(rel_tol=1.0)
    with pytest.raises(ValueError, match=r"d0 = 0.01: out of range, allowed \(0, 0.001\] m"):
        beveloid.classify(d0=1e-2)
    with pytest.raises(ValueError, match="at most 100000 per sweep"):
        beveloid.sweep("pinion.Ra", values=[1e-7] * (lim["points"] + 1), out=tmp_path / "s")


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
    equal_to_cli(cls, cli_sweep / "classification.csv")
    equal_to_cli(bif, cli_sweep / "bifurcation.csv")
    assert not (tmp_path / ".sweep").exists() and not (tmp_path / ".sweep.lock").exists()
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
    equal_to_cli(df, tmp_path / "cli" / "regime.csv")
    assert df["x"].tolist() == [0.5e-6, 2e-6] * 3


def test_dask_two_workers_equals_serial(tmp_path, cluster, cli_sweep):
    seen = []
    df = beveloid.sweep(**SWEEP, set=SETS, **RUN, client=cluster, out=tmp_path, chunk_size=2,
                        progress=lambda done, total: seen.append((done, total)))
    same_as_cli(tmp_path, cli_sweep)
    equal_to_cli(df, cli_sweep / "classification.csv")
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
    kept = sorted((tmp_path / ".sweep" / "points").iterdir())
    before = {p.name: p.read_bytes() for p in kept}
    # Without resume or restart, the directory is refused and its checkpoint untouched.
    with pytest.raises(beveloid.UnfinishedSweepError, match=r"3 of 8 points kept.*resume=True.*restart=True"):
        beveloid.sweep(**SWEEP, set=SETS, **RUN, client="serial", out=tmp_path, progress=False)
    # So is a resume with other settings.
    with pytest.raises(beveloid.UnfinishedSweepError, match="other settings"):
        beveloid.sweep(**SWEEP, set=SETS, transient=11, periods=24, client="serial", out=tmp_path, resume=True)
    assert {p.name: p.read_bytes() for p in sorted((tmp_path / ".sweep" / "points").iterdir())} == before
    assert not (tmp_path / ".sweep.lock").exists()
    beveloid.sweep(**SWEEP, set=SETS, **RUN, client="serial", out=tmp_path, resume=True,
                   progress=lambda d, t: seen.append(d))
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


def test_ensemble_on_dask_equals_cli(tmp_path, cluster):
    """seeds=range(3) on a two-worker Dask cluster gives the command line's --seeds 0..2 files byte
    for byte (classification.csv with its seed column, bifurcation.csv, regime_probability.csv),
    a DataFrame row per realization, and a probability table whose counts are those rows'."""
    cli("sweep", *CLI_SWEEP[:-1], 3, *CLI_RUN, "--seeds", "0..2", "--out", tmp_path / "cli")
    sweep = dict(SWEEP, steps=3)
    cls, prob = beveloid.sweep(**sweep, set=SETS, **RUN, seeds=range(3), client=cluster, chunk_size=2,
                               out=tmp_path / "py", progress=False)
    same_as_cli(tmp_path / "py", tmp_path / "cli", ["classification.csv", "bifurcation.csv", "regime_probability.csv"])
    equal_to_cli(cls, tmp_path / "cli" / "classification.csv")
    equal_to_cli(prob, tmp_path / "cli" / "regime_probability.csv")
    assert cls["seed"].tolist() == [0, 1, 2] * 3 and str(cls["seed"].dtype) == "int64"
    assert cls["value"].tolist() == [v for v in beveloid.linspace("pinion.Ra", "0.2um", "3um", 3) for _ in range(3)]
    classes = {"period-1": "period1", "quasi-periodic": "quasi_periodic", "chaotic": "chaotic",
               "undetermined": "undetermined", "failed": "failed"}
    for (value, group), (_, row) in zip(cls.groupby("value", sort=False), prob.iterrows()):
        assert row["value"] == value and row["realizations"] == len(group) == 3
        counted = group["motion"].map(lambda m: classes.get(m, "period_n")).value_counts()
        for c in ("period1", "period_n", "quasi_periodic", "chaotic", "undetermined", "failed"):
            assert row[f"n_{c}"] == counted.get(c, 0), (value, c)
            assert row[f"p_{c}"] == row[f"n_{c}"] / 3
            assert row[f"p_{c}_lo"] <= row[f"p_{c}"] <= row[f"p_{c}_hi"]
    # The text form of --seeds, serially, gives the same; a seed twice is refused.
    again, prob2 = beveloid.sweep(**sweep, set=SETS, **RUN, seeds="0..2", client="serial", progress=False)
    pd.testing.assert_frame_equal(again, cls, check_exact=True)
    pd.testing.assert_frame_equal(prob2, prob, check_exact=True)
    with pytest.raises(ValueError, match="twice"):
        beveloid.sweep(**sweep, set=SETS, **RUN, seeds=[1, 1], client="serial", progress=False)


def test_ensemble_regime_map_equals_cli(tmp_path, cluster):
    axes = ["--x", "pinion.Ra", "--x-from", "0.5um", "--x-to", "2um", "--x-steps", 2,
            "--y", "operating.speed", "--y-from", "1500rpm", "--y-to", "3000rpm", "--y-steps", 2]
    cli("sweep2d", *axes, *CLI_RUN, "--seeds", "1,4", "--out", tmp_path / "cli")
    df, prob = beveloid.sweep2d("pinion.Ra", "operating.speed", x_start="0.5um", x_stop="2um", x_steps=2,
                                y_start="1500rpm", y_stop="3000rpm", y_steps=2, set=SETS, **RUN, seeds=[1, 4],
                                client=cluster, out=tmp_path / "py", progress=False)
    same_as_cli(tmp_path / "py", tmp_path / "cli", ["regime.csv", "regime_probability.csv"])
    equal_to_cli(df, tmp_path / "cli" / "regime.csv")
    equal_to_cli(prob, tmp_path / "cli" / "regime_probability.csv")
    assert df["seed"].tolist() == [1, 4] * 4 and df["x"].tolist() == [0.5e-6, 0.5e-6, 2e-6, 2e-6] * 2
    assert prob["realizations"].tolist() == [2] * 4


def test_an_interrupted_ensemble_resumes_from_the_cli(tmp_path):
    """An ensemble stopped in Python is finished by the command line's --resume, to the files of
    an uninterrupted run."""

    class Stop(Exception):
        pass

    def progress(done, total):
        if done >= 2:
            raise Stop

    cli("sweep", *CLI_SWEEP[:-1], 2, *CLI_RUN, "--seeds", "0..1", "--out", tmp_path / "ref")
    with pytest.raises(Stop):
        beveloid.sweep(**dict(SWEEP, steps=2), set=SETS, **RUN, seeds=range(2), client="serial", threads=1,
                       chunk_size=1, out=tmp_path / "run", progress=progress)
    r = cli("sweep", *CLI_SWEEP[:-1], 2, *CLI_RUN, "--seeds", "0..1", "--out", tmp_path / "run", "--resume")
    assert "resuming: 2 of 4 points already finished" in r.stderr
    same_as_cli(tmp_path / "run", tmp_path / "ref", ["classification.csv", "bifurcation.csv", "regime_probability.csv"])


def test_default_is_a_local_cluster(capsys):
    """client=None: a LocalCluster made for the call (here of two worker threads), progress on
    stderr."""
    df = beveloid.sweep("pinion.Ra", ["0.4um", "1.2um"], set=SETS, **RUN, workers=2)
    ref = beveloid.sweep("pinion.Ra", ["0.4um", "1.2um"], set=SETS, **RUN, client="serial", progress=False)
    pd.testing.assert_frame_equal(df, ref, check_exact=True)
    assert df["value_display"].tolist() == [0.4, 1.2]
    assert df["value"].tolist() == [beveloid.linspace("pinion.Ra", v, v, 1)[0] for v in ("0.4um", "1.2um")]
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
    equal_to_cli(df, cli_sweep / "classification.csv")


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


FMU = Path(os.environ.get("BEVELOID_FMU", ROOT / "out" / "beveloid_gear.fmu"))


def fmu_path():
    if not FMU.exists():
        pytest.fail(f"{FMU} is missing: run scripts/build-fmu.sh (or scripts/test-fmu.sh)")
    return str(FMU)


def test_parameters_are_the_fmus_variables_and_round_trip():
    """parameters() names every settable variable of the FMU's model description (parameters
    and inputs, with their start values), and what it returns, given back unchanged, gives the
    same numbers bit for bit; an edited value acts like the same --set."""
    from fmpy import read_model_description

    md = read_model_description(fmu_path())
    settable = {v.name: v for v in md.modelVariables if v.causality in ("parameter", "input")}
    p = beveloid.parameters()
    assert list(p) == [n for n in settable]  # every one, in the table's (value reference) order
    for name, value in p.items():
        v = settable[name]
        want = {"Real": float, "Integer": int, "Enumeration": int, "Boolean": bool}[v.type]
        assert type(value) is want, (name, value)
        start = v.start if v.type != "Boolean" else v.start in (True, "true", "1", 1)
        assert value == want(start) or (v.type == "Boolean" and value == start), (name, value, v.start)
    assert p["pinion.Ra"] == 2e-7 and "pinion.support_stiffness_x" in p and "pinion.ra" not in p
    q = beveloid.parameters(set=SETS)
    assert beveloid.parameters(q) == q == beveloid.parameters(set=q)
    a = beveloid.simulate(q, samples_per_period=16, **RUN)
    b = beveloid.simulate(set=SETS, samples_per_period=16, **RUN)
    pd.testing.assert_frame_equal(a.time_series, b.time_series, check_exact=True)
    s1 = beveloid.sweep("pinion.Ra", ["0.4um", "1.6um"], set=q, **RUN, client="serial", progress=False)
    s2 = beveloid.sweep("pinion.Ra", ["0.4um", "1.6um"], set=SETS, **RUN, client="serial", progress=False)
    pd.testing.assert_frame_equal(s1, s2, check_exact=True)
    edited = dict(q, **{"operating.speed": 100 * math.pi})
    assert beveloid.classify(edited, **RUN) == beveloid.classify(set=[*SETS, f"operating.speed={100 * math.pi!r}"], **RUN)


# (start values, the fmi2Set* function the FMU names): one bad value each.
BAD_VALUES = [
    ({"drive.torque": math.nan}, "fmi2SetReal"),
    ({"pinion.Ra": math.nan}, "fmi2SetReal"),
    ({"pinion.Ra": 1.6}, "fmi2SetReal"),
    ({"gear.Ra": 0.0}, "fmi2SetReal"),
    ({"mesh.damping_ratio": math.inf}, "fmi2SetReal"),
    ({"pinion.teeth": 3}, "fmi2SetInteger"),
    ({"mesh.stiffness_model": 3}, "fmi2SetInteger"),
]


@pytest.mark.parametrize("start_values,function", BAD_VALUES, ids=[",".join(s) for s, _ in BAD_VALUES])
def test_a_bad_value_gets_the_fmus_message(start_values, function):
    """The FMU's own log line for the value (fmpy, its logger) is the ValueError's message,
    from parameters(), simulate() and sweep(set=...) alike."""
    # In a process of its own: fmpy keeps a custom logger in a global of its logging library
    # (addLoggerProxy), which dangles once that simulate_fmu call is over, and the next FMU
    # that logs anything in this process would call into freed memory.
    script = f"""
import json, math
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
messages = []
def logger(component, instance, status, category, message):
    messages.append(message.decode())
try:
    simulate_fmu({str(fmu_path())!r}, stop_time=1e-4, start_values={start_values!r}, logger=logger)
    raised = False
except FMICallException:
    raised = True
print(json.dumps([raised, messages]))
""".replace("nan", "math.nan").replace("inf", "math.inf")
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True)
    raised, messages = json.loads(out.stdout.strip().splitlines()[-1])
    assert raised, messages
    prefix = f"{function}: "
    fmu_said = [m[len(prefix):] for m in messages if m.startswith(prefix)]
    assert len(fmu_said) == 1, messages
    for call in (lambda: beveloid.parameters(start_values),
                 lambda: beveloid.simulate(start_values, **RUN),
                 lambda: beveloid.sweep("pinion.Ra", [1e-6], set=start_values, client="serial")):
        with pytest.raises(ValueError) as e:
            call()
        assert str(e.value) == fmu_said[0]
    assert "expected value" not in fmu_said[0]


def test_columns_and_dtypes_are_stable(tmp_path):
    """The same column names and dtypes for a sweep of Ra and of the speed, with and without a
    failed point, in a sweep2d's outcome columns too; error and evidence are text when no point
    failed."""
    ok = beveloid.sweep("pinion.Ra", ["0.4um", "1.6um"], set=SETS, **RUN, client="serial", progress=False)
    failed = beveloid.sweep("pinion.Ra", [0.8e-6, -1e-6], set=SETS, **RUN, client="serial", progress=False)
    speed = beveloid.sweep("operating.speed", ["2000rpm", "3000rpm"], set=SETS, **RUN, client="serial", progress=False)
    want = {"value": "float64", "value_display": "float64", "motion": "str", "code": "Int64",
            "clusters": "Int64", "K": "float64", "mismatch": "float64", "error": "str",
            "evidence": "str", "lyapunov_per_s": "float64"}
    for df in (ok, failed, speed):
        assert {c: str(t) for c, t in df.dtypes.items()} == want
    assert ok["error"].isna().all() and failed["error"].notna().tolist() == [False, True]
    assert failed["code"].isna().tolist() == [False, True] and failed["motion"][1] == "failed"
    assert speed.attrs["value_unit"] == "rpm" and ok.attrs["value_unit"] == "µm"
    assert speed["value"].tolist() == beveloid.linspace("operating.speed", "2000rpm", "3000rpm", 2)
    assert speed["value_display"].tolist() == pytest.approx([2000.0, 3000.0], rel=1e-15)
    _, bif = beveloid.sweep("pinion.Ra", ["0.4um"], set=SETS, **RUN, client="serial", progress=False, poincare=True)
    assert list(bif.columns) == ["value", "value_display", "k", "dte_um", "dte_rate_m_per_s"]
    assert str(bif["k"].dtype) == "int64" and set(bif["value"]) == set(beveloid.linspace("pinion.Ra", "0.4um", "0.4um", 1))
    regime = beveloid.sweep2d("pinion.Ra", "operating.speed", ["0.5um", -1e-6], ["2000rpm"], set=SETS, **RUN,
                              client="serial", progress=False)
    assert list(regime.columns)[:4] == ["x", "x_display", "y", "y_display"]
    assert {c: str(regime[c].dtype) for c in list(want)[2:-1]} == {c: want[c] for c in list(want)[2:-1]}


def run_script(tmp_path, text, timeout=300):
    script = tmp_path / "script.py"
    script.write_text(text)
    return subprocess.run([sys.executable, script.name], cwd=tmp_path, capture_output=True, text=True,
                          timeout=timeout)


def test_an_unguarded_script_runs_on_the_default_cluster(tmp_path):
    """A script calling sweep at its top level (no __main__ guard) runs on the default cluster of
    worker threads, with the serial result, and leaves only the final files."""
    r = run_script(tmp_path, f"""
import beveloid
df = beveloid.sweep("pinion.Ra", ["0.4um", "1.2um"], set={SETS!r}, transient=10, periods=24, out="o", workers=2)
ref = beveloid.sweep("pinion.Ra", ["0.4um", "1.2um"], set={SETS!r}, transient=10, periods=24, client="serial")
assert df.equals(ref), (df, ref)
print("rows", len(df))
""")
    assert r.returncode == 0, r.stderr
    assert "rows 2" in r.stdout and "Traceback" not in r.stderr
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == ["bifurcation.csv", "classification.csv"]


def test_processes_in_an_unguarded_script_are_refused_before_anything_starts(tmp_path):
    r = run_script(tmp_path, f"""
import beveloid
beveloid.sweep("pinion.Ra", ["0.4um"], set={SETS!r}, transient=10, periods=24, out="o", processes=True)
""")
    assert r.returncode == 1
    assert "script.py:3: beveloid.sweep(processes=True) starts Dask worker processes" in r.stderr
    assert 'if __name__ == "__main__":' in r.stderr and "Nanny" not in r.stderr
    assert not (tmp_path / "o").exists()
    guarded = run_script(tmp_path, f"""
import beveloid
if __name__ == "__main__":
    df = beveloid.sweep("pinion.Ra", ["0.4um"], set={SETS!r}, transient=10, periods=24, processes=True, workers=1)
    print(df["motion"][0])
""")
    assert guarded.returncode == 0, guarded.stderr
    with pytest.raises(ValueError, match="processes=True"):
        beveloid.sweep("pinion.Ra", ["0.4um"], client="serial", processes=True)


def test_restart_discards_and_a_failed_start_leaves_nothing(tmp_path):
    """restart=True discards another run's checkpoint and starts afresh; a run that fails before
    any point is kept leaves no .sweep (nor lock) behind, so the next call is not refused."""
    class Stop(Exception):
        pass

    def stop(done, total):
        raise Stop

    with pytest.raises(Stop):
        beveloid.sweep(**SWEEP, set=SETS, **RUN, client="serial", threads=1, chunk_size=1, out=tmp_path, progress=stop)
    assert len(list((tmp_path / ".sweep" / "points").iterdir())) == 1
    seen = []
    beveloid.sweep(**SWEEP, set=SETS, **RUN, client="serial", out=tmp_path, restart=True,
                   progress=lambda d, t: seen.append(d))
    assert seen == list(range(1, 9)) and not (tmp_path / ".sweep").exists()
    other = tmp_path / "other"
    import dask

    with dask.config.set({"distributed.comm.timeouts.connect": "2s"}), pytest.raises(OSError):
        # An unreachable scheduler: fails before any point is run.
        beveloid.sweep(**SWEEP, set=SETS, **RUN, client="tcp://127.0.0.1:9", out=other, progress=False)
    assert sorted(p.name for p in other.iterdir()) == []
    with pytest.raises(ValueError, match="one of them"):
        beveloid.sweep(**SWEEP, set=SETS, **RUN, client="serial", out=other, resume=True, restart=True)


def test_python_m_beveloid_refuses_an_unfinished_sweep(tmp_path):
    (tmp_path / ".sweep" / "points").mkdir(parents=True)
    (tmp_path / ".sweep" / "manifest").write_text("{}")
    args = [sys.executable, "-m", "beveloid", "sweep", *CLI_SWEEP, *CLI_RUN, "--serial", "--out", tmp_path]
    r = subprocess.run(args, capture_output=True, text=True, timeout=300)
    assert r.returncode == 1 and "unfinished sweep" in r.stderr and "--restart" in r.stderr, r.stderr
    assert (tmp_path / ".sweep" / "manifest").read_text() == "{}"
    r = subprocess.run([*args, "--restart"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert not (tmp_path / ".sweep").exists() and (tmp_path / "classification.csv").exists()


def test_the_rust_core_releases_the_gil():
    """While a thread is inside a simulation in the Rust core, this thread keeps running Python:
    it sees the other thread's frame on the line of the call hundreds of times, yielding the GIL
    after each look (time.sleep(0)). A core that held the GIL would let it look once or twice,
    just before the call and after it. What the default cluster's worker threads rely on."""
    import threading
    import time

    from beveloid import _core

    pj = beveloid._params_json(set=SETS)
    run = (10, 400, 8, 1e-3)
    done = threading.Event()

    def work():
        _core.simulate(pj, run, 64)  # CALL_LINE
        done.set()

    line = work.__code__.co_firstlineno + 1
    t = threading.Thread(target=work)
    seen = 0
    t.start()
    while not done.is_set():
        frame = sys._current_frames().get(t.ident)
        if frame is not None and frame.f_code is work.__code__ and frame.f_lineno == line:
            seen += 1
        time.sleep(0)
    t.join()
    assert seen > 100, seen  # about 8000 here; 1 with a call that holds the GIL (sum(range(10**8)))


def test_calculated_parameters_are_the_fmus_bodies_and_follow_the_geometry(tmp_path):
    """The bodies in use, as the FMU reads them out after initialization (fmpy), for the
    default pair and a 25/60 pair; a body given explicitly is used as given."""
    from fmpy import extract, instantiate_fmu, read_model_description

    names = ["pinion.body_mass", "pinion.body_inertia", "gear.body_mass", "gear.body_inertia"]
    md = read_model_description(str(FMU))
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(str(FMU), unzipdir=str(tmp_path / "fmu"))
    for start in [{}, {"pinion.teeth": 25, "gear.teeth": 60, "load.torque": 1920.0}]:
        calculated = beveloid.calculated_parameters(start)
        assert list(calculated) == names
        fmu = instantiate_fmu(unzipped, md, fmi_type="CoSimulation")
        try:
            fmu.setupExperiment(startTime=0.0)
            fmu.enterInitializationMode()
            for name, value in start.items():
                setter = fmu.setInteger if isinstance(value, int) else fmu.setReal
                setter([vrs[name]], [value])
            fmu.exitInitializationMode()
            assert fmu.getReal([vrs[n] for n in names]) == [calculated[n] for n in names]
        finally:
            fmu.terminate()
            fmu.freeInstance()
    default, small = beveloid.calculated_parameters(), beveloid.calculated_parameters({"pinion.teeth": 25})
    assert small["pinion.body_mass"] < 0.7 * default["pinion.body_mass"]
    assert small["gear.body_mass"] == default["gear.body_mass"]
    given = beveloid.calculated_parameters({"pinion.mass": 3.5})
    assert given["pinion.body_mass"] == 3.5
    assert given["pinion.body_inertia"] == default["pinion.body_inertia"]


def test_unbalanced_loads_warn_as_the_fmu_does():
    """drive.torque = 300 N·m on the 25/60 pair with load.torque left at 1250 N·m: a UserWarning
    naming the balanced 720 N·m (the FMU's initialization warning); balanced loads: none."""
    import warnings

    unbalanced = {"pinion.teeth": 25, "gear.teeth": 60, "drive.torque": 300.0, **dict(s.split("=") for s in SETS)}
    with pytest.warns(UserWarning, match=r"balanced load is 720 N\.m"):
        beveloid.classify(unbalanced, **RUN)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        beveloid.classify({**unbalanced, "load.torque": 720.0}, **RUN)
