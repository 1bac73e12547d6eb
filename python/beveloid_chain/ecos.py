"""The chain's SSP archive on a second SSP engine: Ecos (NTNU; ``ecospy`` on PyPI, pinned in
scripts/requirements-test.txt), in this process (``run_ecos``) or in a child process
(``run_ecos_subprocess``, ``python -m beveloid_chain ecos-child``).

Ecos reads the archive itself (its own SSP 1.0 parser: components, connectors, connections,
the parameter bindings) and applies **one named parameter set** at initialization:
``init(parameter_set=PARAMETER_SET)``, the name that every component's set has in the archives
written here (``ssp.PARAMETER_SET``). Its fixed-step algorithm is a Jacobi scheme like
libcosim's (every FMU steps from t_k with the inputs exchanged at t_k), but it counts time as a
sum of doubles (t_k+1 = t_k + h) where libcosim counts integer nanoseconds, and applies the
parameters in initialization mode where libcosim sets them before it: the runs agree to
rounding, not bit for bit (tests/python/test_chain_stages.py measures how far).

Given an ``.ssp`` file, Ecos unpacks it into the system's temporary folder (``ecos_ssp_<uuid>``,
the archive's FMUs: about 13 MB for the one-stage chain) and leaves it there after the run and
after the process ends (ecospy 0.7.2); given a folder, it reads it in place. ``run_ecos``
unpacks the archive itself (``unpacked_ssp``) and removes the folder after the run.
"""

from __future__ import annotations

import tempfile
import time
import zipfile
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from .archives import check_ssp
from .chain import Chain
from .fmus import stem
from .libcosim import run_child
from .ssp import PARAMETER_SET


@contextmanager
def unpacked_ssp(ssp: Path):
    """The archive ``ssp`` unpacked into a new temporary folder, for ``EcosSimulation``'s
    ``ssp_path``; the folder is removed on leaving the context."""
    with tempfile.TemporaryDirectory(prefix="beveloid_ecos_") as folder:
        with zipfile.ZipFile(ssp) as archive:
            archive.extractall(folder)
        yield folder


def run_ecos(ssp: Path, chain: Chain, record=None, parameter_set: str = PARAMETER_SET) -> dict:
    """Runs the .ssp on Ecos's fixed-step master with step ``chain.step`` for ``chain.steps``
    steps, applying the parameter set ``parameter_set``. Returns the recorded series (key
    "component.variable", one sample after each step, as ``run_libcosim``; "time": Ecos's own
    clock) and timing."""
    from ecospy import EcosLib, EcosSimulation

    record = chain.record() if record is None else record
    check_ssp(ssp, {c: stem(c) for c in chain.components()})
    EcosLib.set_log_level("warn")
    t0 = time.perf_counter()
    n = chain.steps
    data = np.empty((n, len(record)))
    times = np.empty(n)
    with unpacked_ssp(ssp) as folder:
        sim = EcosSimulation(step_size=chain.step, ssp_path=folder)
        try:
            if not sim.init(parameter_set=parameter_set):
                raise RuntimeError(f"Ecos could not initialize {ssp}: {EcosLib.get_last_error()}")
            t_setup = time.perf_counter() - t0
            ids = [f"{c}::{name}" for c, name in record]
            get, step = sim.get_real, sim.step
            t1, c1 = time.perf_counter(), time.process_time()
            for k in range(n):
                times[k] = step(1)
                data[k] = [get(i) for i in ids]
            wall, cpu = time.perf_counter() - t1, time.process_time() - c1
            sim.terminate()
        finally:
            sim.free()
    result = {f"{c}.{name}": data[:, i] for i, (c, name) in enumerate(record)}
    result["time"] = times
    result["timing"] = {"engine": "ecos", "wall_s": wall, "cpu_s": cpu, "setup_s": t_setup,
                        "simulated_s": float(times[-1]), "steps": n,
                        "parameter_set": parameter_set}
    return result


def run_ecos_subprocess(ssp: Path, chain: Chain, out: Path, timeout=600) -> dict:
    """``run_ecos`` in a child Python process (a crash of the native library is raised as
    ``EngineError``); the SSP's values are used as written."""
    return run_child("ecos", ssp, chain, out, timeout=timeout)
