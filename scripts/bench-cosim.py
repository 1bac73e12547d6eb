#!/usr/bin/env python3
"""The run-up's libcosim loop against the gear FMU's own CPU for the same steps: a benchmark that
prints the ratio (issue 27's goal: within 1.25x).

    PY="$(scripts/python-env.sh)"; FMU_PLATFORMS=host scripts/build-fmu.sh
    "$PY" scripts/bench-cosim.py                 # the whole run-up (6.4 s, 128 000 steps), 3 repeats
    "$PY" scripts/bench-cosim.py --ramp 1 --repeats 5   # shorter (1.4 s simulated)

Each repeat runs, one after the other in this process and on one CPU (as scripts/run-up.py runs;
--all-cpus lets libcosim's threads use every CPU):

1. the run-up of scripts/run-up.py on libcosim (the chain's SSP, the same recorded variables,
   the set-point and ship speed set before every step through the override manipulator): the
   CPU of its loop (the whole process: libcosim's worker threads, the Python of the ramp);
2. the gear FMU alone (fmpy's instance, loggingOn off) stepped through the same communication
   points with the inputs libcosim handed it in run 1 (its `drive.torque` and `load.torque` at
   each step: the motor's and propeller's outputs recorded at the step before, those of the
   initialization for the first): fmi2SetReal of the two inputs and fmi2DoStep per step, called
   through ctypes from a Python loop; its outputs at the end (and, in the first repeat, at every
   step) are checked to be the same bits as libcosim's samples of the gear, so it did exactly
   the gear's work of run 1;
3. the same Python loop with two C no-op calls in place of the FMU's (its overhead, which the
   gear's own CPU does not include: subtracted in the "net" ratio).

--sched both alternates libcosim's scheduling policy (SCHED_BATCH, as scripts/run-up.py sets it,
and the default SCHED_OTHER) from repeat to repeat, to measure it side by side; the context
switches per step (getrusage, the whole libcosim call) are printed with each repeat.

It prints CPU per step of each, the ratio loop / gear (gross: against the replay loop as it is,
net: against the replay less the loop's overhead) per repeat and the spread, and with --json the
figures as JSON. Run it side by side with itself before and after a change (the machine's speed
moves from minute to minute; the ratios of one run are what to compare).
"""

from __future__ import annotations

import argparse
import ctypes
import dataclasses
import importlib.util
import json
import os
import resource
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import beveloid_chain as ch
from beveloid_chain.fmpy_master import Slave

ROOT = Path(__file__).resolve().parents[1]
GEAR_OUTPUTS = ["pinion.speed", "gear.speed", "mesh.dte", "mesh.force", "gear.bearing_force_x",
                "gear.bearing_force_y"]


def load_run_up():
    spec = importlib.util.spec_from_file_location("run_up", ROOT / "scripts" / "run-up.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def initial_gear_inputs(c: ch.Chain) -> tuple[float, float]:
    """The motor torque and propeller torque after the chain's initialization (libcosim's
    exchange, which the fmpy master repeats bit for bit): the gear's inputs of the first step."""
    one = dataclasses.replace(c, stop=c.step)
    r = ch.run_fmpy(one, record=[("motor", "motor.torque"), ("propeller", "shaft.torque")])
    return float(r["motor.motor.torque"][0]), float(r["propeller.shaft.torque"][0])


class GearReplay:
    """The gear FMU alone, initialized as in the chain, stepped with given inputs."""

    def __init__(self, c: ch.Chain, tmp: str, init_inputs):
        self.c = c
        self.s = Slave("gear", tmp, unzipdir=os.path.join(tmp, "gear"))
        f = self.s.fmu
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        self.s.set(c.values("gear"))
        self.s.set({"drive.torque": init_inputs[0], "load.torque": init_inputs[1]})
        f.exitInitializationMode()
        self.inputs = (ctypes.c_uint32 * 2)(*self.s.vrs(["drive.torque", "load.torque"]))
        self.out_vrs = self.s.vrs(GEAR_OUTPUTS)

    def outputs(self):
        return self.s.fmu.getReal(self.out_vrs)

    def run(self, drive, load, check=None) -> float:
        """Steps through every communication point with inputs drive[k], load[k]; returns the
        CPU seconds of the loop. ``check``: {output: samples} compared at every step (untimed
        use only: it reads the outputs each step)."""
        f = self.s.fmu
        dll = f.dll
        do_step = dll.fmi2DoStep
        do_step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
        do_step.restype = ctypes.c_int
        set_real = dll.fmi2SetReal
        set_real.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint32), ctypes.c_size_t,
                             ctypes.POINTER(ctypes.c_double)]
        set_real.restype = ctypes.c_int
        comp = f.component
        vrs = self.inputs
        vals = (ctypes.c_double * 2)()
        h_ns = self.c.step_ns
        n = len(drive)
        times = [(k * h_ns) / 1e9 for k in range(n + 1)]
        drive, load = drive.tolist(), load.tolist()
        bad = 0
        c0 = time.process_time()
        for k in range(n):
            vals[0] = drive[k]
            vals[1] = load[k]
            t = times[k]
            if set_real(comp, vrs, 2, vals) or do_step(comp, t, times[k + 1] - t, 1):
                raise RuntimeError(f"the gear refused step {k}")
            if check is not None:
                got = self.outputs()
                for i, name in enumerate(GEAR_OUTPUTS):
                    if got[i] != check[name][k]:
                        bad += 1
        cpu = time.process_time() - c0
        if bad:
            raise RuntimeError(f"the gear alone differs from libcosim's samples ({bad} values)")
        return cpu

    def free(self):
        self.s.fmu.terminate()
        self.s.fmu.freeInstance()


def loop_overhead(n: int, step_ns: int) -> float:
    """CPU of the replay's Python loop (the same arguments, converted by ctypes as there) with a
    C function that does nothing with them (libc's labs) in place of the FMU's two."""
    libc = ctypes.CDLL(None)
    set_real = libc["labs"]
    set_real.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint32), ctypes.c_size_t,
                         ctypes.POINTER(ctypes.c_double)]
    set_real.restype = ctypes.c_int
    do_step = libc["labs"]
    do_step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
    do_step.restype = ctypes.c_int
    comp = None
    vrs = (ctypes.c_uint32 * 2)()
    vals = (ctypes.c_double * 2)()
    drive = [0.0] * n
    load = [0.0] * n
    times = [(k * step_ns) / 1e9 for k in range(n + 1)]
    c0 = time.process_time()
    for k in range(n):
        vals[0] = drive[k]
        vals[1] = load[k]
        t = times[k]
        if set_real(comp, vrs, 0, vals) or do_step(comp, t, times[k + 1] - t, 0):
            raise RuntimeError("labs(0) is 0")
    return time.process_time() - c0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ramp", type=float, default=6.0, help="ramp duration (s; default 6)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--all-cpus", action="store_true",
                    help="let libcosim's worker threads run on every CPU (default: one CPU)")
    ap.add_argument("--sched", choices=["batch", "other", "both"], default="batch",
                    help="the scheduling policy of libcosim's threads: SCHED_BATCH (as "
                         "scripts/run-up.py sets it), SCHED_OTHER, or both in turn, repeat by "
                         "repeat (with --repeats 2n: n each, side by side)")
    ap.add_argument("--breakdown", action="store_true",
                    help="also run, in each repeat, the loop without recorded variables (the "
                         "time-series observer idle) and with the set-point and ship speed set "
                         "every 1000 steps only (libcosim stepped 1000 steps a call): what the "
                         "observer and the per-step overrides cost (other work than the run-up's, "
                         "for the breakdown only)")
    ap.add_argument("--json", type=Path, default=None, help="write the figures here as JSON")
    args = ap.parse_args(argv)
    run_up = load_run_up()
    if not args.all_cpus:
        run_up.one_cpu()
    ns = argparse.Namespace(stages=1, rpm0=500.0, rpm1=3500.0, hold0=0.2, ramp=args.ramp,
                            hold1=0.2, step=5e-5)
    c, runup = run_up.make_chain(ns)
    record = c.record() + [("gear", "gear.bearing_force_y"), ("motor", "speed.setpoint"),
                           ("propeller", "ship.speed")]
    init = initial_gear_inputs(c)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        ssp = ch.write_ssp(c, Path(tmp) / "run_up.ssp")
        for rep in range(args.repeats):
            policy = args.sched if args.sched != "both" else ("batch", "other")[rep % 2]
            # Inherited by the worker threads libcosim starts for the execution.
            os.sched_setscheduler(0, os.SCHED_BATCH if policy == "batch" else os.SCHED_OTHER,
                                  os.sched_param(0))
            u0 = resource.getrusage(resource.RUSAGE_SELF)
            r = ch.run_libcosim(ssp, c, record=record, runup=runup)
            u1 = resource.getrusage(resource.RUSAGE_SELF)
            switches = (u1.ru_nvcsw - u0.ru_nvcsw) + (u1.ru_nivcsw - u0.ru_nivcsw)
            n = r["timing"]["steps"]
            drive = np.concatenate([[init[0]], r["motor.motor.torque"][:-1]])
            load = np.concatenate([[init[1]], r["propeller.shaft.torque"][:-1]])
            check = {name: r[f"gear.{name}"] for name in GEAR_OUTPUTS}
            if rep == 0:
                g = GearReplay(c, tmp, init)
                g.run(drive, load, check=check)
                g.free()
            g = GearReplay(c, tmp, init)
            gear_cpu = g.run(drive, load)
            end = g.outputs()
            g.free()
            if any(end[i] != check[name][-1] for i, name in enumerate(GEAR_OUTPUTS)):
                raise RuntimeError("the gear alone ended elsewhere than in libcosim")
            over = loop_overhead(n, c.step_ns)
            lib = r["timing"]["cpu_s"]
            extra = {}
            if args.breakdown:
                quiet = ch.run_libcosim(ssp, c, record=[], runup=runup)["timing"]["cpu_s"]
                stairs = run_up.RunUp(c, ns.rpm0, ns.rpm1, ns.hold0, ns.ramp, every=1000 * c.step)
                stair = ch.run_libcosim(ssp, c, record=record, runup=stairs)["timing"]["cpu_s"]
                extra = {"no_observer_cpu_us_per_step": quiet / n * 1e6,
                         "overrides_every_1000_steps_cpu_us_per_step": stair / n * 1e6}
            row = {"steps": n, "sched": policy, "libcosim_cpu_us_per_step": lib / n * 1e6,
                   "context_switches_per_step": switches / n,
                   "gear_replay_cpu_us_per_step": gear_cpu / n * 1e6,
                   "replay_loop_overhead_us_per_step": over / n * 1e6,
                   "ratio_gross": lib / gear_cpu, "ratio_net": lib / (gear_cpu - over),
                   "libcosim_wall_s": r["timing"]["wall_s"], **extra}
            rows.append(row)
            print(f"repeat {rep + 1} ({policy}): libcosim "
                  f"{row['libcosim_cpu_us_per_step']:.2f} us/step "
                  f"({row['context_switches_per_step']:.2f} context switches), "
                  f"gear alone {row['gear_replay_cpu_us_per_step']:.2f} (loop overhead "
                  f"{row['replay_loop_overhead_us_per_step']:.2f}), ratio "
                  f"{row['ratio_gross']:.3f} gross, {row['ratio_net']:.3f} net", flush=True)
            if extra:
                print(f"  without recorded variables {extra['no_observer_cpu_us_per_step']:.2f} "
                      f"us/step, overrides every 1000 steps "
                      f"{extra['overrides_every_1000_steps_cpu_us_per_step']:.2f}", flush=True)
    summary = {"steps": rows[0]["steps"], "repeats": rows, "one_cpu": not args.all_cpus,
               "load_average": list(os.getloadavg())}
    for policy in sorted({r["sched"] for r in rows}):
        gross = [r["ratio_gross"] for r in rows if r["sched"] == policy]
        net = [r["ratio_net"] for r in rows if r["sched"] == policy]
        summary[policy] = {"ratio_gross": [min(gross), float(np.median(gross)), max(gross)],
                           "ratio_net": [min(net), float(np.median(net)), max(net)]}
        print(f"{policy}: libcosim loop / gear FMU alone, CPU per step: gross "
              f"{min(gross):.3f}-{max(gross):.3f} (median {np.median(gross):.3f}), net "
              f"{min(net):.3f}-{max(net):.3f} (median {np.median(net):.3f}); goal 1.25; "
              f"{rows[0]['steps']} steps, load average {os.getloadavg()[0]:.2f}")
    if args.json:
        with ch.atomic_output(args.json) as tmp, open(tmp, "w") as f:
            json.dump(summary, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
