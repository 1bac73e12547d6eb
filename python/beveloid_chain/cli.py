"""The marine drivetrain co-simulation chain: drive motor -> beveloid gear pair -> propeller.

Command line (paths relative to the repository root; the FMUs are out/*.fmu, built by
scripts/build-fmu.sh):

    python scripts/chain.py ssp out/drivetrain.ssp [--stages 2]
    python scripts/chain.py libcosim out/drivetrain.ssp --stop 0.5 --out out/chain_libcosim.npz
        # --setpoint-rpm and --full-gear set over the SSP's values; libcosim runs in a child
        # process, so that its crash is reported as an error
    python scripts/chain.py ecos out/drivetrain.ssp --stop 0.5 --out out/chain_ecos.npz
        # the same archive on Ecos (ecospy), its values as written
    python scripts/chain.py fmpy --stop 0.5 --out out/chain_fmpy.npz
    python scripts/chain.py compare --stop 0.5 [--out DIR]   # both engines, the hand calculation
    python scripts/chain.py speed --stop 1 [--full-gear]   # simulated s per wall s, gear share

--stages 2 (every subcommand but speed): the two-stage gearbox, motor -> gear1 -> shaft1 -> gear2 ->
shaft2 -> propeller. Every .ssp and .fmu is checked before an engine sees it (a truncated,
corrupt or foreign archive is an error naming the file, exit status 1), and every file written
to --out goes through a temporary file beside it: an error leaves nothing half-written.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import zipfile
from pathlib import Path

from .archives import ArchiveError, atomic_output, check_ssp
from .chain import Chain, checked_quantities, operating_point
from .fmpy_master import run_fmpy
from .fmus import stem
from .libcosim import EngineError, initial_values, run_child, run_libcosim
from .results import save_result, steady_means
from .speed import speed
from .ssp import write_ssp


def _positive(text: str) -> float:
    """argparse type: a finite number above 0."""
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (math.isfinite(x) and x > 0):
        raise argparse.ArgumentTypeError(f"{text!r}: must be a finite number above 0")
    return x


def _non_negative(text: str) -> float:
    """argparse type: a finite number, 0 or above."""
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (math.isfinite(x) and x >= 0):
        raise argparse.ArgumentTypeError(f"{text!r}: must be a finite number, 0 or above")
    return x


# At most this many communication steps in one run (--stop / --step).
MAX_STEPS = 100_000_000


def main(argv=None, prog=None) -> int:
    """The command line (``argv``: the arguments, default ``sys.argv[1:]``); the exit status."""
    ap = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    parsers = {}
    for name in ("ssp", "libcosim", "libcosim-child", "ecos", "ecos-child", "fmpy", "compare",
                 "speed"):
        p = sub.add_parser(name, help=argparse.SUPPRESS if name.endswith("-child") else None)
        parsers[name] = p
        if name in ("ssp", "libcosim", "libcosim-child", "ecos", "ecos-child"):
            p.add_argument("ssp", type=Path)
        p.add_argument("--step", type=_positive, default=1e-4,
                       help="communication step (s; at least 1 ns)")
        p.add_argument("--stop", type=_positive, default=0.5, help="stop time (s)")
        p.add_argument("--setpoint-rpm", type=_non_negative, default=None,
                       help="motor set-point and initial pinion speed (rpm; default 2500, "
                            "1800 with --stages 2, or for libcosim the SSP's own)")
        p.add_argument("--full-gear", action="store_true",
                       help="the gear's default mesh model (potential-energy stiffness, "
                            "roughness, friction) instead of the cheap harmonic one")
        p.add_argument("--shaft", action="store_true",
                       help="the flexible shaft FMU between the gear and the propeller (one "
                            "stage)")
        p.add_argument("--stages", type=int, choices=[1, 2], default=1,
                       help="gear stages: 1 (default) or 2 (motor -> gear1 -> shaft1 -> gear2 "
                            "-> shaft2 -> propeller; set-point 1800 rpm)")
        p.add_argument("--out", type=Path,
                       help="the output directory for compare (default: a temporary one), "
                            "else the output file")
        if name == "fmpy":
            p.add_argument("--order", choices=["jacobi", "gauss-seidel"], default="jacobi")
    args = ap.parse_args(argv)
    p = parsers[args.cmd]
    if args.step < 1e-9:
        p.error(f"--step {args.step}: at least 1e-9 s (libcosim counts time in nanoseconds)")
    if args.stop < args.step:
        p.error(f"--stop {args.stop}: at least one --step ({args.step})")
    if args.stop / args.step > MAX_STEPS:
        p.error(f"--stop / --step = {args.stop / args.step:.3g} steps: at most {MAX_STEPS}")
    if args.cmd == "speed" and args.stages != 1:
        p.error("speed times the one-stage chain (--stages 1)")
    if args.stages == 2 and args.shaft:
        p.error("--shaft is the one-stage chain's option: --stages 2 has its shafts always")
    if args.cmd in ("ecos", "ecos-child") and (args.setpoint_rpm is not None or args.full_gear):
        p.error("ecos runs the SSP's values as written: write the archive with them "
                "(ssp --setpoint-rpm ... --full-gear)")
    chain = Chain(step=args.step, stop=args.stop, setpoint_rpm=args.setpoint_rpm,
                  cheap_gear=not args.full_gear, shaft=args.shaft, stages=args.stages)
    try:
        return _run(args, chain)
    except (ArchiveError, EngineError, RuntimeError, FileNotFoundError, OSError,
            zipfile.BadZipFile) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except Exception as e:  # noqa: BLE001
        if not args.cmd.endswith("-child"):
            raise
        # libcosimpy reports a bad SSP with a failed assert, ecospy with a bare Exception: one
        # line for the parent.
        print(f"error: {type(e).__name__}: {e}", file=sys.stderr)
        return 1


def _run(args, chain: Chain) -> int:
    if args.cmd == "ssp":
        print(write_ssp(chain, args.ssp))
        return 0
    if args.cmd == "speed":
        report = speed(chain)
        print(json.dumps(report, indent=1))
        if args.out:
            _write_text(args.out, json.dumps(report, indent=1) + "\n")
        return 0
    if args.cmd == "libcosim-child":
        # The child of run_child: libcosim in this process.
        initial = initial_values(chain, args.setpoint_rpm is not None, args.full_gear)
        result = run_libcosim(args.ssp, chain, initial=initial)
    elif args.cmd == "ecos-child":
        from .ecos import run_ecos

        result = run_ecos(args.ssp, chain)
    elif args.cmd in ("libcosim", "ecos"):
        if not args.ssp.is_file():
            raise FileNotFoundError(f"{args.ssp}: no such file")
        # The archive is checked here, before the child (and so the engine) sees it.
        check_ssp(args.ssp, {c: stem(c) for c in chain.components()})
        with tempfile.TemporaryDirectory() as tmp:
            out = args.out or Path(tmp) / "result.npz"
            result = run_child(args.cmd, args.ssp, chain, out,
                               setpoint=args.setpoint_rpm is not None,
                               full_gear=args.full_gear)
        print(json.dumps(result["timing"]))
        return 0
    elif args.cmd == "fmpy":
        result = run_fmpy(chain, order=args.order)
    else:
        return _compare(args, chain)
    if args.out:
        save_result(result, args.out)
    print(json.dumps(result["timing"]))
    return 0


def _compare(args, chain: Chain) -> int:
    """Both engines and the hand calculation; the SSP, both results and compare.json go to
    --out (a directory), or to a temporary directory that is removed afterwards."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(args.out) if args.out else Path(tmp)
        out.mkdir(parents=True, exist_ok=True)
        ssp = write_ssp(chain, out / "drivetrain.ssp")
        result = run_child("libcosim", ssp, chain, out / "chain_libcosim.npz")
        other = run_fmpy(chain)
        save_result(other, out / "chain_fmpy.npz")
        hand = operating_point(chain)
        report = {"hand": hand}
        keys = checked_quantities(chain)
        for label, r in (("libcosim", result), ("fmpy", other)):
            m = steady_means(r, min(0.1, chain.stop / 2))
            report[label] = {k: m[series] for series, k in keys}
            print(f"{label}: " + ", ".join(
                f"{k} {m[series]:.6g} (hand {hand[k]:.6g})" for series, k in keys),
                json.dumps(r["timing"]))
        if args.out:
            _write_text(out / "compare.json", json.dumps(report, indent=1) + "\n")
            print(f"wrote {out}")
    return 0


def _write_text(path: Path, text: str) -> None:
    with atomic_output(path) as tmp:
        tmp.write_text(text)
