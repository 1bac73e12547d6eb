"""The documented fmpy parameter variation on Dask (examples/python/fmpy_dask.py, docs/python.md):
one FMU instance per worker, reset between runs. Runs of the same start values give the same
numbers whichever worker and whichever earlier run, equal to a fresh instance's; different
values differ; every worker ran on its one instance."""

import importlib.util
import os
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
FMU = Path(os.environ.get("BEVELOID_FMU", ROOT / "out" / "beveloid_gear.fmu"))


def example():
    spec = importlib.util.spec_from_file_location("fmpy_dask", ROOT / "examples" / "python" / "fmpy_dask.py")
    mod = importlib.util.module_from_spec(spec)
    import sys

    sys.modules["fmpy_dask"] = mod
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("processes", [True, False], ids=["processes", "threads"])
def test_fmpy_variation_on_dask(processes):
    if not FMU.exists():
        pytest.fail(f"{FMU} is missing: run scripts/build-fmu.sh (or scripts/test-fmu.sh)")
    from distributed import Client, LocalCluster

    ex = example()
    a = {"pinion.Ra": 0.4e-6, "gear.Ra": 0.4e-6, "mesh.stiffness_model": 2}
    b = {"pinion.Ra": 1.6e-6, "gear.Ra": 1.6e-6, "mesh.stiffness_model": 2}
    runs = [a, b, a, b, b, a]
    kw = dict(stop_time=0.004, step=1e-5, outputs=("mesh.dte", "mesh.force"))
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=processes, dashboard_address=":0") as cluster, \
            Client(cluster) as client:
        results = ex.variation(client, str(FMU), runs, **kw)
        per_worker = client.run(lambda dask_worker: dask_worker.plugins[ex.PLUGIN].runs)
    assert sorted(per_worker) and sum(per_worker.values()) == len(runs)
    assert len(per_worker) == 2
    fresh = ex.FMUInstance(str(FMU))
    fresh.setup(None)
    try:
        want_a = fresh.run(a, kw["stop_time"], kw["step"], kw["outputs"])
    finally:
        fresh.teardown(None)
    assert results[0].shape == (401, 3)
    for r, v in zip(results, runs):
        assert np.array_equal(r, results[runs.index(v)])  # reset: the same run, the same bits
    assert np.array_equal(results[0], want_a)
    assert not np.array_equal(results[0][:, 1], results[1][:, 1])
