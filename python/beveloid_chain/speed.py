"""How fast the chain runs (``python scripts/chain.py speed``): simulated seconds per wall second
on libcosim, and the share of the gear FMU."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from .chain import Chain, operating_point
from .fmpy_master import Slave, run_fmpy
from .libcosim import run_libcosim_subprocess
from .ssp import write_ssp


def speed(chain: Chain, repeats: int = 3) -> dict:
    """Simulated seconds per wall second of the chain on libcosim (best of ``repeats`` runs in
    child processes) and the time spent inside the gear FMU: its fmi2DoStep calls timed in the
    fmpy Jacobi run, which does exactly the work of the libcosim run (same inputs, same
    communication points: the two give the same numbers), and in a gear-only run of the same
    length and step with the inputs held at the operating point (so its integrator is never
    restarted by an input change)."""
    with tempfile.TemporaryDirectory() as tmp:
        ssp = write_ssp(chain, Path(tmp) / "chain.ssp")
        walls = [run_libcosim_subprocess(ssp, chain, Path(tmp) / f"r{i}.npz")["timing"]["wall_s"]
                 for i in range(repeats)]
        fm = run_fmpy(chain, time_gear=True)["timing"]
        gear = Slave("gear", tmp)
        hand = operating_point(chain)
        gear.fmu.setupExperiment(startTime=0.0)
        gear.fmu.enterInitializationMode()
        gear.set({**chain.values("gear"), "drive.torque": hand["motor.torque"],
                  "load.torque": hand["shaft.torque"]})
        gear.fmu.exitInitializationMode()
        h_ns = chain.step_ns
        t0 = time.perf_counter()
        for k in range(chain.steps):
            t = (k * h_ns) / 1e9
            gear.fmu.doStep(t, ((k + 1) * h_ns) / 1e9 - t)
        gear_only = time.perf_counter() - t0
        gear.fmu.terminate()
        gear.fmu.freeInstance()
    best = min(walls)
    return {
        "gear_model": "harmonic, no roughness, no friction" if chain.cheap_gear
        else "default (potential-energy stiffness, roughness, friction)",
        "step_s": chain.step, "simulated_s": chain.stop,
        "libcosim_wall_s": walls, "libcosim_sim_s_per_wall_s": chain.stop / best,
        "gear_doStep_s": fm["gear_doStep_s"],
        "gear_share_of_libcosim_wall": fm["gear_doStep_s"] / best,
        "gear_sim_s_per_s_in_chain": chain.stop / fm["gear_doStep_s"],
        "gear_only_constant_inputs_s": gear_only,
        "gear_only_sim_s_per_s": chain.stop / gear_only,
        "fmpy_wall_s": fm["wall_s"], "fmpy_sim_s_per_wall_s": chain.stop / fm["wall_s"],
    }
