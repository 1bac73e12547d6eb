#!/usr/bin/env python3
"""Benchmark (not a test) of the Dask sweeps of the Python package `beveloid`: the same sweep
in this process on one thread, then on a LocalCluster of one worker and of two workers (one
thread each; the clusters are started before the clock starts). Prints the speed-up of two
workers over one and Dask's overhead per point (one worker's time less the in-process time,
per point), and, with near-empty points sent one per task, the cost of a task itself. The
workers are threads of this process, as in the cluster `beveloid.sweep` makes when given no
client; `--processes` makes them worker processes (with nannies), as `processes=True` does.

    .venv/bin/python scripts/bench-dask.py                    # 24 points of 100 + 128 mesh periods
    .venv/bin/python scripts/bench-dask.py --points 48 --transient 200 --periods 256 --chunk-size 4

Results on two cores shared with other work vary; docs/python.md has a measured example.
"""

import argparse
import time

import beveloid


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--points", type=int, default=24)
    ap.add_argument("--transient", type=int, default=100)
    ap.add_argument("--periods", type=int, default=128)
    ap.add_argument("--chunk-size", type=int, default=None)
    ap.add_argument("--set", action="append", default=["mesh.stiffness_model=2"])
    ap.add_argument("--processes", action="store_true", help="worker processes, not threads")
    args = ap.parse_args()
    from distributed import Client, LocalCluster

    kw = dict(start="0.2um", stop="3um", steps=args.points, set=args.set, transient=args.transient,
              periods=args.periods, progress=False)

    beveloid.sweep("pinion.Ra", [1e-6], client="serial", threads=1, **{k: v for k, v in kw.items() if k not in ("start", "stop", "steps")})  # warm
    t = time.perf_counter()
    ref = beveloid.sweep("pinion.Ra,gear.Ra", client="serial", threads=1, **kw)
    serial = time.perf_counter() - t
    tiny = dict(kw, transient=0, periods=1)
    t = time.perf_counter()
    tiny_ref = beveloid.sweep("pinion.Ra,gear.Ra", client="serial", threads=1, **tiny)
    tiny_serial = time.perf_counter() - t
    times, tiny_times = {}, {}
    print(f"workers: {'processes' if args.processes else 'threads of this process'}")
    for workers in (1, 2):
        t = time.perf_counter()
        with LocalCluster(n_workers=workers, threads_per_worker=1,
                          processes=args.processes, dashboard_address=":0") as cluster, \
                Client(cluster) as client:
            startup = time.perf_counter() - t
            client.submit(sum, [1]).result()  # warm
            t = time.perf_counter()
            df = beveloid.sweep("pinion.Ra,gear.Ra", client=client, chunk_size=args.chunk_size, **kw)
            times[workers] = time.perf_counter() - t
            if workers == 1:
                t = time.perf_counter()
                tiny_df = beveloid.sweep("pinion.Ra,gear.Ra", client=client, chunk_size=1, **tiny)
                tiny_times[1] = time.perf_counter() - t
                assert tiny_df.equals(tiny_ref)
        assert df.equals(ref), "the Dask sweep differs from the serial one"
        print(f"{workers} worker(s): {times[workers]:.2f} s ({startup:.1f} s to start the cluster)")
    n = args.points
    print(f"in-process, 1 thread: {serial:.2f} s, {serial / n * 1e3:.1f} ms per point")
    print(f"speed-up of 2 workers over 1: {times[1] / times[2]:.2f}x")
    print(f"Dask overhead per point (1 worker less in-process): {(times[1] - serial) / n * 1e3:.1f} ms")
    print(f"Dask overhead per task of one near-empty point (1 mesh period, chunk_size=1): "
          f"{(tiny_times[1] - tiny_serial) / n * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
