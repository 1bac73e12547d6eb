"""A parameter variation of the gear-pair FMU with fmpy on Dask: one FMU instance per worker
(a Dask worker plugin instantiates it when the worker starts), reset between runs.

    .venv/bin/python examples/python/fmpy_dask.py out/beveloid_gear.fmu

runs five surface roughnesses on a LocalCluster of two workers and prints the RMS of the
dynamic transmission error of each. For a real cluster pass a `Client` of it to `variation`
(the workers need fmpy and the FMU file at the same path, e.g. on a shared file system).
`beveloid.sweep` is the faster path for the gear pair alone (no FMI layer, chunked, kept on
disk); this is the path for an FMU as it is shipped, or a chain of FMUs.
"""

from __future__ import annotations

import sys
import threading
from typing import Any, Sequence

import numpy as np
from distributed import Client, LocalCluster, WorkerPlugin, get_worker

PLUGIN = "beveloid-fmu"


class FMUInstance(WorkerPlugin):
    """Keeps one instantiated FMU on each worker (setup: on the worker's start)."""

    name = PLUGIN

    def __init__(self, fmu_path: str):
        self.fmu_path = fmu_path

    def setup(self, worker: Any) -> None:
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        self.md = read_model_description(self.fmu_path)
        self.unzipdir = extract(self.fmu_path)
        self.slave = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName="dask-worker",
        )
        self.slave.instantiate()
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.used = False
        self.runs = 0
        self.lock = threading.Lock()  # one run at a time, whatever the worker's thread count

    def teardown(self, worker: Any) -> None:
        self.slave.freeInstance()

    def run(self, start_values: dict[str, float], stop_time: float, step: float, outputs: Sequence[str]) -> np.ndarray:
        """One run from t = 0 to stop_time in steps of `step`: rows (t, outputs...)."""
        s = self.slave
        with self.lock:
            if self.used:
                s.reset()  # back to the instantiated state: parameters settable again
            self.used = True
            self.runs += 1
            for name, value in start_values.items():
                v = self.vars[name]
                if v.type == "Real":
                    s.setReal([v.valueReference], [float(value)])
                elif v.type in ("Integer", "Enumeration"):
                    s.setInteger([v.valueReference], [int(value)])
                else:
                    s.setBoolean([v.valueReference], [bool(value)])
            s.setupExperiment(startTime=0.0)
            s.enterInitializationMode()
            s.exitInitializationMode()
            vrs = [self.vars[n].valueReference for n in outputs]
            n = int(round(stop_time / step))
            rows = np.empty((n + 1, len(outputs) + 1))
            rows[0] = [0.0, *s.getReal(vrs)]
            for k in range(n):
                s.doStep(k * step, step)
                rows[k + 1] = [(k + 1) * step, *s.getReal(vrs)]
            s.terminate()
            return rows


def run_on_worker(start_values: dict[str, float], stop_time: float, step: float, outputs: Sequence[str]) -> np.ndarray:
    """The task: one run on this worker's FMU instance."""
    return get_worker().plugins[PLUGIN].run(start_values, stop_time, step, outputs)


def variation(
    client: Client,
    fmu_path: str,
    variations: Sequence[dict[str, float]],
    stop_time: float = 0.01,
    step: float = 1e-5,
    outputs: Sequence[str] = ("mesh.dte", "mesh.force"),
) -> list[np.ndarray]:
    """Runs the FMU once per dict of start values, on the cluster of `client`; results in the
    order of `variations`."""
    if __name__ != "__main__":
        # Imported (e.g. by the test): the workers import this module too, so send it to them
        # (also to workers that join later); run as a script, its code travels by value.
        client.upload_file(__file__)
    client.register_plugin(FMUInstance(fmu_path))
    futures = [
        client.submit(run_on_worker, dict(v), stop_time, step, list(outputs), pure=False) for v in variations
    ]
    return client.gather(futures)


def main(fmu_path: str) -> None:
    ras = [0.4e-6, 0.8e-6, 1.2e-6, 1.6e-6, 2.0e-6]
    runs = [{"pinion.Ra": ra, "gear.Ra": ra, "mesh.stiffness_model": 2} for ra in ras]
    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=":0") as cluster, Client(cluster) as client:
        results = variation(client, fmu_path, runs, stop_time=0.01, step=1e-5)
    for ra, r in zip(ras, results):
        dte = r[r[:, 0] > 0.005, 1]
        print(f"Ra = {ra * 1e6:.1f} um: RMS(dte - mean) = {np.std(dte) * 1e6:.4f} um")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/beveloid_gear.fmu")
