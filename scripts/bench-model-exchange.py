#!/usr/bin/env python3
"""What Model Exchange costs against Co-Simulation, through fmpy, in one run (issue 23 item 3).

For the cheap model (harmonic stiffness, smooth flanks, no friction) and the full default
model, each over STOP seconds simulated (default 0.05: long enough that set-up is a small
share; shorter runs understate ME's cost), with output every 10 us:
- Co-Simulation: the FMU's own adaptive solver;
- Model Exchange: fmpy's CVode (BDF, finite-difference Jacobian) at rtol 1e-6 and 1e-8;
- the CPU time of each (time.process_time, the best of REPEAT runs) and its ratio to the
  Co-Simulation of the same model, and the largest difference of mesh.dte from a Co-Simulation
  at rtol 1e-10 (abs_tol 1e-14 m), over the range of mesh.dte.
Prints a Markdown table. The ratios are what to quote: the absolute times depend on the machine
(the table names it).

    .venv/bin/python scripts/bench-model-exchange.py [--stop 0.05] [--repeat 3] [--fmu out/beveloid_gear.fmu] \\
        [--models cheap,pe,pe+friction,full]
"""

import argparse
import os
import platform
import time
from pathlib import Path

import numpy as np
from fmpy import simulate_fmu

ROOT = Path(__file__).resolve().parents[1]
CHEAP = {"mesh.stiffness_model": 2, "model.roughness": False, "model.friction": False}
# The models by name: the cheap one (no tooth-pair entries or exits, no friction), the PE
# stiffness on smooth flanks without and with friction (tooth-pair entries and exits, then the
# friction reversal at the pitch point: the kinks that are not event indicators), the full one.
MODELS = {
    "cheap": CHEAP,
    "pe": {"model.roughness": False, "model.friction": False},
    "pe+friction": {"model.roughness": False},
    "full": {},
}


def cpu_time(run, repeat):
    best, result = float("inf"), None
    for _ in range(repeat):
        t0 = time.process_time()
        result = run()
        best = min(best, time.process_time() - t0)
    return best, result


def machine():
    cpu = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{platform.machine()} {cpu}, {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--stop", type=float, default=0.05)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--fmu", default=str(ROOT / "out" / "beveloid_gear.fmu"))
    ap.add_argument("--models", default="cheap,full",
                    help=f"comma-separated, of {', '.join(MODELS)}")
    args = ap.parse_args()
    interval = 1e-5
    out = ["mesh.dte"]
    print(f"Model Exchange against Co-Simulation, {args.stop * 1e3:g} ms simulated, output every "
          f"10 us, best CPU time of {args.repeat}; {machine()}\n")
    print("| model | Co-Simulation | ME, CVode rtol 1e-6 | ME, CVode rtol 1e-8 |")
    print("|---|---|---|---|")
    names = args.models.split(",")
    unknown = [n for n in names if n not in MODELS]
    if unknown:
        ap.error(f"unknown model {', '.join(unknown)}; known: {', '.join(MODELS)}")
    for name in names:
        start = MODELS[name]
        def cs(rtol=None):
            # The reference's absolute tolerance follows its relative one (abs_tol = rtol x
            # 1e-4 m): the angles and rates are held to the absolute tolerance only.
            extra = {} if rtol is None else {"solver.rel_tol": rtol, "solver.abs_tol": rtol * 1e-4}
            return simulate_fmu(args.fmu, fmi_type="CoSimulation", stop_time=args.stop,
                                output_interval=interval, output=out,
                                start_values={**start, **extra})
        reference = cs(1e-10)
        t_cs, r_cs = cpu_time(cs, args.repeat)
        span = np.ptp(reference["mesh.dte"])

        def error(rows):
            # The last row at each output time (after an event there), at the reference's times.
            last = {float(r["time"]): float(r["mesh.dte"]) for r in rows}
            got = np.array([last[float(t)] for t in reference["time"]])
            return np.max(np.abs(got - reference["mesh.dte"])) / span

        cells = [f"{t_cs:.3f} s ({error(r_cs):.1e})"]
        for rtol in (1e-6, 1e-8):
            def me():
                return simulate_fmu(args.fmu, fmi_type="ModelExchange", solver="CVode",
                                    stop_time=args.stop, output_interval=interval, output=out,
                                    start_values=start, relative_tolerance=rtol)
            t_me, r_me = cpu_time(me, args.repeat)
            cells.append(f"{t_me:.3f} s = {t_me / t_cs:.1f}x ({error(r_me):.1e})")
        print(f"| {name}, {args.stop * 1e3:g} ms | " + " | ".join(cells) + " |")
    print("\n(in brackets: the largest difference of mesh.dte from Co-Simulation at rtol 1e-10, "
          "over its range)")


if __name__ == "__main__":
    main()
