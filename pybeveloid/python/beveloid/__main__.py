"""``python -m beveloid sweep|sweep2d ...``: the command line's sweeps on a Dask cluster.

    python -m beveloid sweep --param pinion.Ra,gear.Ra --from 0.1um --to 3um --steps 146 \\
        --out out/fig09                               # a LocalCluster, one worker per core
    python -m beveloid sweep --scheduler tcp://host:8786 --param operating.speed \\
        --from 500rpm --to 4500rpm --steps 400 --out out/speed
    python -m beveloid sweep2d --x pinion.Ra,gear.Ra --x-from 0.1um --x-to 3um --x-steps 30 \\
        --y operating.speed --y-from 500rpm --y-to 4500rpm --y-steps 41 --out out/regime

The options are those of ``beveloid sweep``/``sweep2d`` (``--params``, ``--set``,
``--transient``, ``--periods``, ``--max-period``, ``--rel-tol``, ``--resume``, ``--restart``),
plus where to run:
``--scheduler ADDRESS`` (a running ``dask scheduler``), ``--workers N`` (the LocalCluster's
size), ``--processes`` (worker processes instead of threads), ``--serial`` (this process)
and ``--chunk-size``. An output directory that holds another run's unfinished sweep is refused
unless ``--resume`` (finish it) or ``--restart`` (discard it) is given. The output files are the command line's
CSVs (not its figures); the kept points are the command line's too, so either resumes the other.
"""

from __future__ import annotations

import argparse
import sys

from . import _sweep
from ._output import UnfinishedSweepError


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--params", help="parameter file (TOML or JSON), as beveloid --params")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="override a parameter (repeatable)")
    p.add_argument("--out", default="out", help="output directory (default: out)")
    p.add_argument("--transient", type=int, default=200)
    p.add_argument("--periods", type=int, default=256)
    p.add_argument("--max-period", type=int, default=8)
    p.add_argument("--rel-tol", type=float, default=1e-3)
    keep = p.add_mutually_exclusive_group()
    keep.add_argument("--resume", action="store_true", help="finish the unfinished sweep kept in --out (the same settings)")
    keep.add_argument("--restart", action="store_true", help="discard an unfinished sweep kept in --out and start afresh")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a Dask scheduler, e.g. tcp://host:8786")
    where.add_argument("--serial", action="store_true", help="run in this process (no Dask)")
    p.add_argument("--workers", type=int, help="workers of the LocalCluster (default: one per core)")
    p.add_argument("--processes", action="store_true", help="worker processes in the LocalCluster (default: threads)")
    p.add_argument("--chunk-size", type=int, help="points per Dask task")
    p.add_argument("--threads", type=int, default=0, help="threads with --serial (0: one per core)")
    p.add_argument("--seeds", help="an ensemble over W-M seeds (surface.seed): A..B or a list 0,3,7, as beveloid --seeds")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m beveloid", description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("sweep", help="bifurcation sweep of one parameter (or linked parameters)")
    _common(s)
    s.add_argument("--param", required=True)
    s.add_argument("--from", dest="start", required=True)
    s.add_argument("--to", dest="stop", required=True)
    s.add_argument("--steps", type=int, default=50)
    s.add_argument("--lyapunov", action="store_true")
    m = sub.add_parser("sweep2d", help="regime map over two parameters")
    _common(m)
    for a in ("x", "y"):
        m.add_argument(f"--{a}", required=True)
        m.add_argument(f"--{a}-from", required=True)
        m.add_argument(f"--{a}-to", required=True)
        m.add_argument(f"--{a}-steps", type=int, default=20)
    args = ap.parse_args(argv)
    client = "serial" if args.serial else args.scheduler
    common = dict(
        params=args.params,
        set=args.set,
        transient=args.transient,
        periods=args.periods,
        max_period=args.max_period,
        rel_tol=args.rel_tol,
        client=client,
        workers=args.workers,
        out=args.out,
        processes=args.processes,
        resume=args.resume,
        restart=args.restart,
        chunk_size=args.chunk_size,
        threads=args.threads,
        seeds=args.seeds,
    )
    try:
        if args.command == "sweep":
            df = _sweep.sweep(
                args.param, start=args.start, stop=args.stop, steps=args.steps, lyapunov=args.lyapunov, **common
            )
            files = ["bifurcation.csv", "classification.csv"]
        else:
            df = _sweep.sweep2d(
                args.x,
                args.y,
                x_start=args.x_from,
                x_stop=args.x_to,
                x_steps=args.x_steps,
                y_start=args.y_from,
                y_stop=args.y_to,
                y_steps=args.y_steps,
                **common,
            )
            files = ["regime.csv"]
        if args.seeds is not None:
            df = df[0]
            files.append("regime_probability.csv")
    except UnfinishedSweepError as e:
        text = str(e).replace("resume=True", "--resume").replace("restart=True", "--restart")
        print(f"error: {text}", file=sys.stderr)
        return 1
    except (ValueError, RuntimeError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"interrupted: the finished points are kept in {args.out}/.sweep; run the same command with --resume", file=sys.stderr)
        return 130
    counts = df["motion"].value_counts().to_dict()
    print(", ".join(f"{k}: {v}" for k, v in counts.items()))
    for f in files:
        print(f"wrote {args.out}/{f}")
    failed = int((df["motion"] == "failed").sum())
    return 1 if failed == len(df) else 0


if __name__ == "__main__":
    sys.exit(main())
