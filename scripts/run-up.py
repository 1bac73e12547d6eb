#!/usr/bin/env python3
"""Run-up of the marine drivetrain chain on libcosim: the motor's speed set-point ramps from 500
to 3500 rpm (pinion) and the gear pair's vibration is shown against speed, with the mesh orders
k N_p n/60 marked, in out/run_up.png (spectrogram of the dynamic transmission error, and the
amplitude of each mesh order against speed: its peaks are the resonances the orders pass).

    PY="$(scripts/python-env.sh)"; scripts/build-fmu.sh
    "$PY" scripts/run-up.py                      # about 6 s of simulated time
    "$PY" scripts/run-up.py --ramp 2 --fmpy      # shorter; the fmpy master instead of libcosim
    "$PY" scripts/run-up.py --stages 2           # the two-stage gearbox: out/run_up_stages.png

The gear FMU runs its full default model (potential-energy mesh stiffness, fractal roughness,
EHL friction) in the drivetrain mode. The propeller follows the propeller law: its diameter is
0.5 m and the ship speed is set with the set-point so that the advance ratio stays at 0.6,
so the load grows as n^2 up to the gear's design torque (about 820 N.m on the pinion) at
3500 rpm; the motor's rated power is raised to 350 kW to deliver it. The chain starts in its
steady state at 500 rpm (motor.initial_torque from the hand calculation).

With --stages 2 the two-stage gearbox (beveloid_chain.Chain(stages=2): 31/73 and 23/53, a
1.3 m propeller) runs up 300 -> 1800 rpm at the motor in 4 s, the ship speed set along so that
the propeller's advance ratio stays at that of the 1800 rpm / 5 m/s design point; the figure
(out/run_up_stages.png) has a spectrogram and the order cuts for each mesh, the orders
k N_p1 n/60 of stage 1 and k N_p2 r1 n/60 of stage 2 against the motor speed n. Every file is
written through a temporary file beside it (nothing half-written on an error).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from pathlib import Path

import numpy as np

import beveloid_chain as ch

J_DESIGN = 0.6


class RunUp:
    """Set-point and ship speed against time: hold, linear ramp, hold."""

    def __init__(self, c: ch.Chain, rpm0: float, rpm1: float, hold0: float, ramp: float,
                 every: float | None = None, j_design: float = J_DESIGN):
        self.c, self.rpm0, self.rpm1, self.hold0, self.ramp = c, rpm0, rpm1, hold0, ramp
        # How often the master sets the set-point and ship speed: every communication step by
        # default (a coarser staircase would show up as a line at 1/every in the spectrum).
        self.every = every if every is not None else c.step
        g = lambda n: ch.start_value("propeller", n, c)  # noqa: E731
        self.ratio = 1.0
        for gear in c.gears():
            self.ratio *= ch.start_value(gear, "pinion.teeth", c) / ch.start_value(
                gear, "gear.teeth", c)
        self.k_ship = j_design * g("propeller.diameter") / (1 - g("propeller.wake_fraction"))

    def rpm(self, t: float) -> float:
        x = min(max((t - self.hold0) / self.ramp, 0.0), 1.0)
        return self.rpm0 + (self.rpm1 - self.rpm0) * x

    def ship_speed(self, rpm: float) -> float:
        n_gear = rpm / 60.0 * self.ratio
        return self.k_ship * n_gear

    def __call__(self, t: float):
        rpm = self.rpm(t)
        return rpm * ch.RPM, self.ship_speed(rpm)


def make_chain(args) -> tuple[ch.Chain, RunUp]:
    if args.stages == 2:
        return make_two_stage_chain(args)
    c = ch.Chain(step=args.step, stop=args.hold0 + args.ramp + args.hold1,
                 setpoint_rpm=args.rpm0, cheap_gear=False,
                 propeller_params={"propeller.diameter": 0.5},
                 motor_params={"motor.rated_power": 350e3})
    runup = RunUp(c, args.rpm0, args.rpm1, args.hold0, args.ramp)
    c.ship_speed = runup.ship_speed(args.rpm0)
    c.motor_params["motor.initial_torque"] = ch.operating_point(c)["motor.torque"]
    return c, runup


def make_two_stage_chain(args) -> tuple[ch.Chain, RunUp]:
    """The two-stage gearbox with its full gear models, starting in its steady state at rpm0
    (the motor's torque and the shafts' twists from the hand calculation)."""
    design = ch.Chain(stages=2)
    hand = ch.operating_point(design)
    g = lambda n: ch.start_value("propeller", n, design)  # noqa: E731
    n_prop = hand["propeller.speed"] / (2 * math.pi)
    j_design = design.ship_speed * (1 - g("propeller.wake_fraction")) / (
        n_prop * g("propeller.diameter"))
    c = ch.Chain(stages=2, step=args.step, stop=args.hold0 + args.ramp + args.hold1,
                 setpoint_rpm=args.rpm0, cheap_gear=False)
    runup = RunUp(c, args.rpm0, args.rpm1, args.hold0, args.ramp, j_design=j_design)
    c.ship_speed = runup.ship_speed(args.rpm0)
    start = ch.operating_point(c)
    c.motor_params["motor.initial_torque"] = start["motor.torque"]
    c.params["shaft1"] = {"shaft.initial_torque": start["shaft1.torque"]}
    c.params["shaft2"] = {"shaft.initial_torque": start["shaft2.torque"]}
    return c, runup


def order_amplitude(t, x, speed_rpm, n_p, orders, seg):
    """Amplitude of each mesh order k (frequency k N_p n/60) per segment of ``seg`` samples:
    the peak of a Hann-windowed FFT near the order's frequency."""
    dt = t[1] - t[0]
    win = np.hanning(seg)
    freqs = np.fft.rfftfreq(seg, dt)
    rows = []
    for i0 in range(0, len(x) - seg + 1, seg // 2):
        xs = x[i0:i0 + seg]
        spec = np.abs(np.fft.rfft((xs - xs.mean()) * win)) * 2 / win.sum()
        n = float(np.mean(speed_rpm[i0:i0 + seg]))
        amps = []
        for k in orders:
            f = k * n_p * n / 60.0
            band = np.abs(freqs - f) <= max(2.5 / (seg * dt), 0.02 * f)
            amps.append(float(spec[band].max()) if band.any() else np.nan)
        rows.append([n] + amps)
    return np.array(rows)


SIGNALS = {
    "gear.gear.bearing_force_y": ("gear bearing force F_y", "N", 1.0),
    "gear.gear.bearing_force_x": ("gear bearing force F_x", "N", 1.0),
    "gear.mesh.dte": ("dynamic transmission error", "um", 1e6),
    "gear.mesh.force": ("mesh force", "N", 1.0),
}


def resonances(cuts, n_p, orders, min_ratio=3.0, tol=0.06):
    """Resonance frequencies from the order cuts: local maxima that stand out by a factor
    ``min_ratio`` over their surroundings (scipy's prominence, on log amplitudes), converted to
    frequency k N_p n/60 and grouped when within ``tol``; returns [(frequency, [(order, rpm)])]
    found by at least two orders or standing out by 10x."""
    from scipy.signal import find_peaks

    found = []
    for i, k in enumerate(orders):
        a = cuts[:, i + 1]
        ok = np.isfinite(a) & (a > 0)
        if ok.sum() < 5:
            continue
        la = np.log10(a[ok])
        peaks, props = find_peaks(la, prominence=np.log10(min_ratio))
        for p, prom in zip(peaks, props["prominences"]):
            rpm = cuts[ok, 0][p]
            found.append((k * n_p * rpm / 60.0, k, rpm, prom))
    found.sort()
    groups = []
    for f, k, rpm, prom in found:
        if groups and abs(f - groups[-1]["f"][-1]) <= tol * f:
            g = groups[-1]
        else:
            g = {"f": [], "hits": [], "prom": 0.0}
            groups.append(g)
        g["f"].append(f)
        g["hits"].append((k, rpm))
        g["prom"] = max(g["prom"], prom)
    return [(float(np.mean(g["f"])), g["hits"]) for g in groups
            if len({k for k, _ in g["hits"]}) >= 2 or g["prom"] >= 1.0]


def plot(result, runup: RunUp, c: ch.Chain, path: Path, signal="gear.gear.bearing_force_y"):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm
    from scipy.signal import spectrogram

    t = result["time"]
    x = result[signal]
    speed = result["gear.pinion.speed"] / ch.RPM
    # The ramp only, with the measured speed made monotonic for the axis.
    sel = (t >= runup.hold0) & (t <= runup.hold0 + runup.ramp)
    t, x, speed = t[sel], x[sel], np.maximum.accumulate(speed[sel])
    fs = 1.0 / (t[1] - t[0])
    nper = 2048 if len(x) > 16384 else 512
    f, tt, sxx = spectrogram(x, fs=fs, window="hann", nperseg=nper, noverlap=nper * 3 // 4,
                             detrend="linear", scaling="spectrum")
    n_of_t = np.interp(tt + t[0], t, speed)
    n_p = ch.start_value("gear", "pinion.teeth", c)
    label, unit, scale = SIGNALS[signal]
    amp = np.sqrt(2 * sxx) * scale  # amplitude of a sine
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(10, 10), height_ratios=[3, 2],
                                  constrained_layout=True)
    top = amp.max()
    pcm = ax.pcolormesh(n_of_t, f / 1e3, amp, shading="nearest",
                        norm=LogNorm(vmin=top * 1e-5, vmax=top), cmap="viridis")
    fig.colorbar(pcm, ax=ax, label=f"amplitude ({unit}), 5 decades")
    orders = [1, 2, 3, 4, 5]
    nn = np.linspace(runup.rpm0, runup.rpm1, 50)
    fmax = f.max() / 1e3
    for k in orders:
        fk = k * n_p * nn / 60.0 / 1e3
        ax.plot(nn, fk, "w--", lw=0.8)
        inside = fk <= fmax
        j = np.nonzero(inside)[0][-1]
        ax.text(nn[j], fk[j], f"{k}x mesh ", color="w", fontsize=8, va="bottom", ha="right")
    cuts = order_amplitude(t, x, speed, n_p, orders, nper)
    res = resonances(cuts, n_p, orders)
    for fr, hits in res:
        ax.axhline(fr / 1e3, color="tab:red", lw=0.8, ls=":")
        ax.text(runup.rpm0 + 20, fr / 1e3, f"resonance {fr / 1e3:.2f} kHz (orders "
                + ", ".join(sorted({str(k) for k, _ in hits})) + ")",
                color="tab:red", fontsize=8, va="bottom")
        for k, rpm in hits:
            ax.plot(rpm, k * n_p * rpm / 60.0 / 1e3, "o", mfc="none", mec="tab:red", ms=9)
    ax.set_ylim(0, fmax)
    ax.set_xlim(runup.rpm0, runup.rpm1)
    ax.set_xlabel("pinion speed n (rpm)")
    ax.set_ylabel("frequency (kHz)")
    ax.set_title(f"Run-up {runup.rpm0:.0f} -> {runup.rpm1:.0f} rpm in {runup.ramp:g} s "
                 f"({result.get('engine', 'libcosim')}): spectrogram of the {label}; dashed: "
                 f"mesh orders k N_p n/60 (N_p = {n_p:.0f})", fontsize=10)
    for i, k in enumerate(orders):
        ok = np.isfinite(cuts[:, i + 1])
        ax2.semilogy(cuts[ok, 0], cuts[ok, i + 1] * scale,
                     label=f"order {k} (k N_p = {k * n_p:.0f}/rev)")
    for fr, hits in res:
        for k, rpm in hits:
            i = orders.index(k)
            j = int(np.argmin(np.abs(cuts[:, 0] - rpm)))
            ax2.annotate(f"{fr / 1e3:.2f} kHz", (rpm, cuts[j, i + 1] * scale),
                         textcoords="offset points", xytext=(0, 6), ha="center", fontsize=7,
                         color="tab:red")
    ax2.set_xlabel("pinion speed n (rpm)")
    ax2.set_ylabel(f"order amplitude ({unit})")
    ax2.set_title("Order cuts: the peaks are the resonances each order passes "
                  "(red: frequency k N_p n/60 at the peak)", fontsize=10)
    ax2.grid(True, which="both", alpha=0.3)
    ax2.legend(fontsize=8)
    ax2.set_xlim(runup.rpm0, runup.rpm1)
    with ch.atomic_output(path) as tmp:
        fig.savefig(tmp, dpi=110, format=path.suffix.lstrip(".") or "png")
    plt.close(fig)
    return res


def plot_stages(result, runup: RunUp, c: ch.Chain, path: Path, quantity="gear.bearing_force_y"):
    """The two-stage figure: for each mesh (columns) the spectrogram of its gear's ``quantity``
    against the motor speed with its mesh orders dashed, and below it the order cuts; the
    resonances the orders pass marked as in ``plot``. Returns {gear: resonances}."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm
    from scipy.signal import spectrogram

    t_all = result["time"]
    sel = (t_all >= runup.hold0) & (t_all <= runup.hold0 + runup.ramp)
    t = t_all[sel]
    speed = np.maximum.accumulate(result["gear1.pinion.speed"][sel] / ch.RPM)
    fs = 1.0 / (t[1] - t[0])
    nper = 2048 if len(t) > 16384 else 512
    label, unit, scale = SIGNALS[f"gear.{quantity}"]
    orders = [1, 2, 3, 4, 5]
    fig, axes = plt.subplots(2, 2, figsize=(15, 10), height_ratios=[3, 2],
                             constrained_layout=True)
    found = {}
    r1 = ch.start_value("gear1", "pinion.teeth", c) / ch.start_value("gear1", "gear.teeth", c)
    for col, gear in enumerate(c.gears()):
        ax, ax2 = axes[0, col], axes[1, col]
        x = result[f"{gear}.{quantity}"][sel]
        n_p = ch.start_value(gear, "pinion.teeth", c)
        # Mesh orders against the motor speed n: stage 1's pinion turns at n, stage 2's at n r1.
        per_rev = n_p * (1.0 if gear == "gear1" else r1)
        f, tt, sxx = spectrogram(x, fs=fs, window="hann", nperseg=nper,
                                 noverlap=nper * 3 // 4, detrend="linear", scaling="spectrum")
        n_of_t = np.interp(tt + t[0], t, speed)
        amp = np.sqrt(2 * sxx) * scale
        fmax = min(f.max(), 1.15 * orders[-1] * per_rev * runup.rpm1 / 60.0) / 1e3
        keep = f / 1e3 <= fmax
        top = amp[keep].max()
        pcm = ax.pcolormesh(n_of_t, f[keep] / 1e3, amp[keep], shading="nearest",
                            norm=LogNorm(vmin=top * 1e-5, vmax=top), cmap="viridis")
        fig.colorbar(pcm, ax=ax, label=f"amplitude ({unit}), 5 decades")
        nn = np.linspace(runup.rpm0, runup.rpm1, 50)
        for k in orders:
            fk = k * per_rev * nn / 60.0 / 1e3
            ax.plot(nn, fk, "w--", lw=0.8)
            j = np.nonzero(fk <= fmax)[0][-1]
            ax.text(nn[j], fk[j], f"{k}x mesh ", color="w", fontsize=8, va="bottom",
                    ha="right")
        # The other stage's mesh orders, which reach this gear through the shafts.
        other = ch.start_value("gear2", "pinion.teeth", c) * r1 if gear == "gear1" else \
            ch.start_value("gear1", "pinion.teeth", c)
        for k in orders:
            fk = k * other * nn / 60.0 / 1e3
            ax.plot(nn, fk, color="0.85", ls=":", lw=0.8)
        ax.plot([], [], color="0.85", ls=":", lw=0.8,
                label=f"the other stage's mesh orders (k {other:.2f} n/60)")
        ax.legend(fontsize=8, loc="upper left", framealpha=0.6)
        cuts = order_amplitude(t, x, speed, per_rev, orders, nper)
        res = resonances(cuts, per_rev, orders)
        found[gear] = res
        for fr, hits in res:
            ax.axhline(fr / 1e3, color="tab:red", lw=0.8, ls=":")
            ax.text(runup.rpm0 + 20, fr / 1e3, f"resonance {fr / 1e3:.2f} kHz (orders "
                    + ", ".join(sorted({str(k) for k, _ in hits})) + ")",
                    color="tab:red", fontsize=8, va="bottom")
            for k, rpm in hits:
                ax.plot(rpm, k * per_rev * rpm / 60.0 / 1e3, "o", mfc="none", mec="tab:red",
                        ms=9)
        ax.set_ylim(0, fmax)
        ax.set_xlim(runup.rpm0, runup.rpm1)
        ax.set_xlabel("motor (stage-1 pinion) speed n (rpm)")
        ax.set_ylabel("frequency (kHz)")
        stage = 1 if gear == "gear1" else 2
        teeth = f"{n_p:.0f}/{ch.start_value(gear, 'gear.teeth', c):.0f}"
        ax.set_title(f"Stage {stage} ({teeth}): {label} of its gear; dashed: mesh orders "
                     f"k {per_rev:.2f} n/60", fontsize=10)
        for i, k in enumerate(orders):
            ok = np.isfinite(cuts[:, i + 1])
            ax2.semilogy(cuts[ok, 0], cuts[ok, i + 1] * scale, label=f"order {k}")
        for fr, hits in res:
            for k, rpm in hits:
                i = orders.index(k)
                j = int(np.argmin(np.abs(cuts[:, 0] - rpm)))
                ax2.annotate(f"{fr / 1e3:.2f} kHz", (rpm, cuts[j, i + 1] * scale),
                             textcoords="offset points", xytext=(0, 6), ha="center",
                             fontsize=7, color="tab:red")
        ax2.set_xlabel("motor (stage-1 pinion) speed n (rpm)")
        ax2.set_ylabel(f"order amplitude ({unit})")
        ax2.set_title(f"Stage {stage}: order cuts (peaks: resonances the orders pass)",
                      fontsize=10)
        ax2.grid(True, which="both", alpha=0.3)
        ax2.legend(fontsize=8)
        ax2.set_xlim(runup.rpm0, runup.rpm1)
    fig.suptitle(f"Two-stage gearbox run-up {runup.rpm0:.0f} -> {runup.rpm1:.0f} rpm in "
                 f"{runup.ramp:g} s ({result.get('engine', 'libcosim')})", fontsize=11)
    with ch.atomic_output(path) as tmp:
        fig.savefig(tmp, dpi=100, format=path.suffix.lstrip(".") or "png")
    plt.close(fig)
    return found


def one_cpu() -> None:
    """Keeps this process and the threads it starts from now on (libcosim's workers) on one
    CPU, where the operating system allows it. libcosim hands every 50 us step of the four
    FMUs to its worker threads: on an otherwise idle machine, waking a thread on the other CPU
    each time costs more than the step (measured: 28 000 steps in 3.0 s of wall on two CPUs,
    1.4 s on one). They also run under SCHED_BATCH (Linux; inherited by the threads started
    later), which keeps a woken thread from preempting the one that woke it: libcosim's main
    thread, woken as each FMU's step finishes, took the CPU from the worker thread still
    stepping the next one, 4.7 context switches per step instead of 2.0 (scripts/bench-cosim.py
    measures what it costs). The numbers are the same bits either way (the fixed-step algorithm
    synchronizes every step)."""
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    if hasattr(os, "SCHED_BATCH"):
        try:
            os.sched_setscheduler(0, os.SCHED_BATCH, os.sched_param(0))
        except OSError:
            pass


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--stages", type=int, choices=[1, 2], default=1,
                    help="gear stages: 1 (default) or 2 (the two-stage gearbox)")
    ap.add_argument("--rpm0", type=float, default=None,
                    help="start speed (rpm; default 500, with --stages 2: 300)")
    ap.add_argument("--rpm1", type=float, default=None,
                    help="end speed (rpm; default 3500, with --stages 2: 1800)")
    ap.add_argument("--hold0", type=float, default=0.2, help="s at rpm0 before the ramp")
    ap.add_argument("--ramp", type=float, default=None,
                    help="ramp duration (s; default 6, with --stages 2: 4)")
    ap.add_argument("--hold1", type=float, default=0.2, help="s at rpm1 after the ramp")
    ap.add_argument("--step", type=float, default=5e-5,
                    help="communication step (s); also the sampling of the vibration")
    ap.add_argument("--fmpy", action="store_true", help="fmpy master loop instead of libcosim")
    ap.add_argument("--out", type=Path, default=None,
                    help="the figure (default out/run_up.png, with --stages 2 "
                         "out/run_up_stages.png); the run's .npz and .ssp beside it")
    ap.add_argument("--signal", choices=sorted(SIGNALS), default="gear.gear.bearing_force_y",
                    help="the quantity shown (with --stages 2: of each stage's gear pair)")
    ap.add_argument("--replot", action="store_true",
                    help="only redraw the figure from the .npz of the last run")
    ap.add_argument("--all-cpus", action="store_true",
                    help="let libcosim's worker threads run on every CPU, under the default "
                         "scheduling policy (default: one CPU, SCHED_BATCH)")
    args = ap.parse_args(argv)
    two = args.stages == 2
    for name, one, other in (("rpm0", 500.0, 300.0), ("rpm1", 3500.0, 1800.0),
                             ("ramp", 6.0, 4.0)):
        if getattr(args, name) is None:
            setattr(args, name, other if two else one)
    if args.out is None:
        args.out = ch.OUT / ("run_up_stages.png" if two else "run_up.png")
    if not args.all_cpus:
        one_cpu()
    c, runup = make_chain(args)
    quantity = args.signal.removeprefix("gear.")

    def draw(result):
        if two:
            found = plot_stages(result, runup, c, args.out, quantity)
            return {g: [round(f, 1) for f, _ in res] for g, res in found.items()}
        return [round(f, 1) for f, _ in plot(result, runup, c, args.out, args.signal)]

    if args.replot:
        with np.load(args.out.with_suffix(".npz")) as z:
            result = {k: z[k] for k in z.files}
        print(json.dumps({"resonances_hz": draw(result)}))
        return 0
    extra = [(g, quantity) for g in c.gears()]
    record = c.record() + [x for x in extra if x not in c.record()] + [
        ("motor", "speed.setpoint"), ("propeller", "ship.speed")]
    t0 = time.perf_counter()
    if args.fmpy:
        result = ch.run_fmpy(c, record=record, runup=runup)
    else:
        ssp = ch.write_ssp(c, args.out.with_suffix(".ssp"))
        result = ch.run_libcosim(ssp, c, record=record, runup=runup)
    wall = time.perf_counter() - t0
    with ch.atomic_output(args.out.with_suffix(".npz")) as tmp, open(tmp, "wb") as f:
        np.savez_compressed(f, **{k: v for k, v in result.items() if k != "timing"})
    res = draw(result)
    pinion = "gear1.pinion.speed" if two else "gear.pinion.speed"
    summary = {"png": str(args.out), "simulated_s": c.stop, "wall_s": wall,
               "resonances_hz": res, "timing": result["timing"],
               "final_pinion_rpm": float(np.mean(result[pinion][-200:]) / ch.RPM)}
    print(json.dumps(summary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
