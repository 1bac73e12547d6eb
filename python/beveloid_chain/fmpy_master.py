"""The chain with fmpy: one FMU instance per component (``Slave``) and a small fixed-step master
loop (``run_fmpy``), Jacobi (libcosim's order) or Gauss-Seidel."""

from __future__ import annotations

import os
import tempfile
import time

import numpy as np

from .chain import Chain
from .fmus import fmu_path, model_description, model_variables, stem


class Slave:
    """One FMU instance through fmpy's FMU2Slave, with name-based access."""

    def __init__(self, comp: str, tmp: str, logger=None, unzipdir: str | None = None):
        from fmpy import extract
        from fmpy.fmi2 import FMU2Slave

        md = model_description(comp)
        self.vars = model_variables(comp)
        unzipdir = unzipdir or os.path.join(tmp, comp)
        if os.path.isdir(unzipdir):
            self.unzip = unzipdir
        else:
            self.unzip = extract(str(fmu_path(comp)), unzipdir=unzipdir)
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=self.unzip,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=comp)
        self.fmu.instantiate(loggingOn=False)

    def set(self, values: dict) -> None:
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(value)])
            elif v.type == "Integer":
                self.fmu.setInteger([v.valueReference], [int(value)])
            else:
                self.fmu.setBoolean([v.valueReference], [bool(value)])

    def vrs(self, names) -> list:
        return [self.vars[n].valueReference for n in names]


def run_fmpy(chain: Chain, order: str = "jacobi", record=None, runup=None,
             time_gear=False, share_libraries=False) -> dict:
    """The chain with fmpy and a fixed-step master loop.

    ``order="jacobi"``: libcosim's scheme: every FMU steps from t_k to t_k+1 with the inputs
    taken from the outputs at t_k, then all outputs are exchanged. ``order="gauss-seidel"``: the
    FMUs step one after the other, motor -> gear (-> shaft) -> propeller, each with the newest
    outputs of the others (the gear sees the motor torque at t_k+1 and the propeller the speed
    at t_k+1; the propeller torque, a direct function of its input, is then consistent with
    that speed). Communication points are k*step computed as in libcosim (integer
    nanoseconds / 1e9). Initialization: as libcosim, as many exchange iterations in
    initialization mode as there are FMUs.

    Every component gets its own extracted copy of its FMU, so its own copy of the library;
    ``share_libraries=True`` extracts each FMU once, so that the components of one FMU (the two
    gear pairs of the two-stage chain) are instances of one loaded library."""
    if order not in ("jacobi", "gauss-seidel"):
        raise ValueError(order)
    record = chain.record() if record is None else record
    names = chain.components()
    with tempfile.TemporaryDirectory() as tmp:
        slaves = {c: Slave(c, tmp, unzipdir=os.path.join(tmp, stem(c)) if share_libraries
                            else None) for c in names}
        for c, s in slaves.items():
            s.fmu.setupExperiment(startTime=0.0)
            s.fmu.enterInitializationMode()
            s.set(chain.values(c))
        # Connection tables: for each end component, [(input vr, start comp, output vr)].
        inputs = {c: [] for c in names}
        for a, out, b, inp in chain.connections():
            inputs[b].append((slaves[b].vars[inp].valueReference, a,
                              slaves[a].vars[out].valueReference))
        out_vrs = {c: sorted({ovr for b in names for (_, a, ovr) in inputs[b] if a == c})
                   for c in names}
        values = {}

        def read(c):
            vrs = out_vrs[c]
            if vrs:
                for vr, x in zip(vrs, slaves[c].fmu.getReal(vrs)):
                    values[(c, vr)] = x

        def feed(c):
            conn = inputs[c]
            if conn:
                slaves[c].fmu.setReal([ivr for ivr, _, _ in conn],
                                      [values[(a, ovr)] for _, a, ovr in conn])

        for _ in names:
            for c in names:
                read(c)
            for c in names:
                feed(c)
        for s in slaves.values():
            s.fmu.exitInitializationMode()
        for c in names:
            read(c)
        rec = [(c, n, slaves[c].vars[n].valueReference) for c, n in record]
        by_comp = {c: ([i for i, r in enumerate(rec) if r[0] == c],
                       [r[2] for r in rec if r[0] == c]) for c in names}
        by_comp = {c: v for c, v in by_comp.items() if v[0]}
        n_steps = chain.steps
        data = np.empty((n_steps + 1, len(rec)))
        setpoint_vr = slaves["motor"].vars["speed.setpoint"].valueReference
        ship_vr = slaves["propeller"].vars["ship.speed"].valueReference

        def sample(k):
            for c, (cols, vrs) in by_comp.items():
                data[k, cols] = slaves[c].fmu.getReal(vrs)

        sample(0)
        gear_time = 0.0

        def step(c, t, h):
            nonlocal gear_time
            if time_gear and c == "gear":
                t_g = time.perf_counter()
                slaves[c].fmu.doStep(t, h)
                gear_time += time.perf_counter() - t_g
            else:
                slaves[c].fmu.doStep(t, h)

        every = max(1, int(round(runup.every / chain.step))) if runup is not None else 0
        h_ns = chain.step_ns
        t_wall = time.perf_counter()
        for k in range(n_steps):
            # libcosim's time arithmetic: integer nanoseconds; the step is the difference of
            # the two communication points in double (cosim::to_double_duration).
            t = (k * h_ns) / 1e9
            h = ((k + 1) * h_ns) / 1e9 - t
            if runup is not None and k % every == 0:
                setpoint, ship = runup(t)
                slaves["motor"].fmu.setReal([setpoint_vr], [setpoint])
                slaves["propeller"].fmu.setReal([ship_vr], [ship])
            if order == "jacobi":
                for c in names:
                    feed(c)
                for c in names:
                    step(c, t, h)
                for c in names:
                    read(c)
            else:
                for c in names:
                    feed(c)
                    step(c, t, h)
                    read(c)
            sample(k + 1)
        wall = time.perf_counter() - t_wall
        for s in slaves.values():
            s.fmu.terminate()
            s.fmu.freeInstance()
    result = {f"{c}.{n}": data[:, i] for i, (c, n, _) in enumerate(rec)}
    result["time"] = np.arange(n_steps + 1) * h_ns / 1e9
    result["timing"] = {"engine": f"fmpy-{order}", "wall_s": wall, "gear_doStep_s": gear_time,
                        "simulated_s": n_steps * h_ns / 1e9, "steps": n_steps}
    return result
