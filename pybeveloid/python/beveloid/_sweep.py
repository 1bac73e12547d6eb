"""Sweeps and regime maps over a Dask cluster (or in this process).

The points are sent to the workers in chunks; each worker runs the command line's Rust code for
its points (``beveloid._core``) and returns the command line's point records, which are kept in
``out/.sweep`` as they arrive (the command line's layout, so either front end resumes the other's
sweep), and assembled in order into the command line's ``classification.csv`` /
``bifurcation.csv`` or ``regime.csv`` and the DataFrames returned. A chunk whose task fails is
re-run point by point; a point that still fails gets a failed row with the reason, and the others
are kept. Dask reschedules the tasks of a worker that dies.

The default cluster is one of worker threads in the calling process (the Rust model releases the
GIL), so that a script calling a sweep at its top level runs as it is; worker processes
(``processes=True``) re-import the ``__main__`` script, and an unguarded one is refused before
anything starts. An output directory that holds another run's unfinished sweep is refused unless
``resume`` or ``restart`` says what to do with it, as the command line's ``--resume`` and
``--restart``.
"""

from __future__ import annotations

import io
import json
import math
import os
import sys
import uuid
from contextlib import ExitStack
from typing import Any, Callable, Literal, Sequence, Union, overload

import pandas as pd

from . import _core
from ._cluster import ClientLike, check_executor, open_client
from ._output import Output

#: ``True`` (a line on stderr every 5 %), ``False``, or a callable ``(done, total)``.
ProgressLike = Union[bool, Callable[[int, int], None]]

Axis = tuple[list[str], list[float]]


def _compute(kind: str, params_json: str, axes: Any, run: tuple, lyapunov: bool, indices: list[int]) -> list[str]:
    """The records of the points ``indices`` (runs on a worker, one thread)."""
    if kind == "sweep":
        return _core.sweep_points(params_json, axes, indices, run, lyapunov, 1)
    return _core.regime_points(params_json, axes, indices, run, 1)


def _axis(name: str, values: Sequence[float | str] | None, start: Any, stop: Any, steps: int | None) -> Axis:
    from . import _text

    if values is not None:
        if start is not None or stop is not None:
            raise ValueError(f"{name}: give either values or start/stop/steps")
        return _core.axis_of_values(name, [_text(v) for v in values])
    if start is None or stop is None:
        raise ValueError(f"{name}: give values, or start and stop (and steps)")
    return _core.axis(name, _text(start), _text(stop), int(steps if steps is not None else 50))


class _Progress:
    def __init__(self, total: int, done: int, progress: ProgressLike):
        self.total, self.done, self.progress = total, done, progress
        self.every = max(1, math.ceil(total / 20))
        if done and progress is True:
            self._line()

    def _line(self) -> None:
        print(
            f"progress: {self.done}/{self.total} points ({self.done * 100 // max(self.total, 1)}%)",
            file=sys.stderr,
            flush=True,
        )

    def inc(self) -> None:
        self.done += 1
        if callable(self.progress):
            self.progress(self.done, self.total)
        elif self.progress and (self.done % self.every == 0 or self.done == self.total):
            self._line()


def _run_points(
    kind: str,
    n: int,
    payload: tuple,
    failed: Callable[[int, str], str],
    keep: Callable[[int, str], None],
    done: dict[int, str],
    client: ClientLike,
    chunk_size: int | None,
    progress: ProgressLike,
    threads: int,
    workers: int | None,
    processes: bool,
) -> tuple[dict[int, str], set[int]]:
    """Runs the points not in ``done``; returns every record by index, and the indices of the
    points that failed to run at all (their records are not kept: a resumed sweep retries them)."""
    records = dict(done)
    unkept: set[int] = set()
    pending = [i for i in range(n) if i not in records]
    bar = _Progress(n, len(records), progress)

    def finish(i: int, text: str, persist: bool = True) -> None:
        records[i] = text
        if persist:
            keep(i, text)
        else:
            unkept.add(i)
        bar.inc()

    if not pending:
        return records, unkept
    if isinstance(client, str) and client == "serial":
        nthreads = threads or os.cpu_count() or 1
        size = chunk_size or nthreads
        for c in range(0, len(pending), size):
            chunk = pending[c : c + size]
            try:
                out = _compute_threads(kind, payload, chunk, nthreads)
            except Exception:  # noqa: BLE001 - re-run point by point below
                out = None
            if out is not None:
                for i, text in zip(chunk, out):
                    finish(i, text)
                continue
            for i in chunk:
                try:
                    finish(i, _compute_threads(kind, payload, [i], 1)[0])
                except Exception as e:  # noqa: BLE001 - the point's row reports it
                    finish(i, failed(i, f"{type(e).__name__}: {e}"), persist=False)
        return records, unkept

    from distributed import as_completed

    with ExitStack() as stack:
        c = open_client(client, stack, workers, processes)
        nworkers = max(1, len(c.scheduler_info().get("workers", {})))
        size = chunk_size or max(1, min(64, math.ceil(len(pending) / (4 * nworkers))))
        tag = uuid.uuid4().hex[:8]
        chunks: dict[Any, list[int]] = {}
        for k in range(0, len(pending), size):
            chunk = pending[k : k + size]
            f = c.submit(_compute, kind, *payload, chunk, key=f"beveloid-{kind}-{tag}-{chunk[0]}", pure=False)
            chunks[f] = chunk
        queue = as_completed(list(chunks))
        for f in queue:
            chunk = chunks.pop(f)
            if f.status == "finished":
                for i, text in zip(chunk, f.result()):
                    finish(i, text)
                continue
            error = f.exception()
            if len(chunk) > 1:
                # Re-run the chunk point by point: only the failing point(s) fail.
                for i in chunk:
                    g = c.submit(_compute, kind, *payload, [i], key=f"beveloid-{kind}-{tag}-{i}-single", pure=False)
                    chunks[g] = [i]
                    queue.add(g)
            else:
                finish(chunk[0], failed(chunk[0], f"{type(error).__name__}: {error}"), persist=False)
            f.release()
    return records, unkept


def _compute_threads(kind: str, payload: tuple, indices: list[int], threads: int) -> list[str]:
    params_json, axes, run, lyapunov = payload
    if kind == "sweep":
        return _core.sweep_points(params_json, axes, indices, run, lyapunov, threads)
    return _core.regime_points(params_json, axes, indices, run, threads)


#: The dtypes of the outcome columns, whatever the outcome: ``motion``, ``error`` and
#: ``evidence`` text (missing: NaN), ``code`` and ``clusters`` nullable integers (missing for a
#: failed point), ``K``, ``mismatch`` and ``lyapunov_per_s`` floats.
OUTCOME_DTYPES: dict[str, str] = {
    "motion": "str",
    "code": "Int64",
    "clusters": "Int64",
    "K": "float64",
    "mismatch": "float64",
    "error": "str",
    "evidence": "str",
    "lyapunov_per_s": "float64",
}


def _table(
    header: str, rows: list[str], si: dict[str, list[float]], attrs: dict[str, Any]
) -> pd.DataFrame:
    """The command line's CSV lines (``header`` and ``rows``) as a DataFrame of stable column names
    and dtypes: each axis column ``<axis>_<unit>`` becomes ``<axis>_display`` (the CSV's number,
    in ``attrs["<axis>_unit"]``) after an ``<axis>`` column of the values in SI units (``si``);
    the outcome columns get :data:`OUTCOME_DTYPES`; ``k``, ``dte_um``, ``dte_rate_m_per_s`` keep
    theirs (int64, float64)."""
    names = header.strip().split(",")
    dtypes: dict[str, str] = {n: OUTCOME_DTYPES.get(n, "float64") for n in names}
    if "k" in dtypes:
        dtypes["k"] = "int64"
    df = pd.read_csv(
        io.StringIO(header + "".join(rows)), dtype=dtypes, keep_default_na=False, na_values=[""]
    )
    for axis, values in si.items():
        col = next(n for n in names if n.startswith(f"{axis}_"))
        df = df.rename(columns={col: f"{axis}_display"})
        df.insert(list(df.columns).index(f"{axis}_display"), axis, pd.Series(values, dtype="float64"))
    df.attrs.update(attrs)
    return df


def _axis_attrs(axis: str, ax: Axis) -> dict[str, Any]:
    label, unit, csv_unit, factor = _core.axis_label(ax)
    return {f"{axis}_param": ",".join(ax[0]), f"{axis}_unit": unit, f"{axis}_csv_column": f"{axis}_{csv_unit}"}


@overload
def sweep(
    param: str,
    values: Sequence[float | str] | None = ...,
    *,
    poincare: Literal[False] = ...,
    **kwargs: Any,
) -> pd.DataFrame: ...
@overload
def sweep(
    param: str,
    values: Sequence[float | str] | None = ...,
    *,
    poincare: Literal[True],
    **kwargs: Any,
) -> tuple[pd.DataFrame, pd.DataFrame]: ...


def sweep(
    param: str,
    values: Sequence[float | str] | None = None,
    *,
    start: float | str | None = None,
    stop: float | str | None = None,
    steps: int | None = None,
    params: Any = None,
    set: Any = None,
    transient: int = 200,
    periods: int = 256,
    max_period: int = 8,
    rel_tol: float = 1e-3,
    lyapunov: bool = False,
    client: ClientLike = None,
    workers: int | None = None,
    processes: bool = False,
    out: str | os.PathLike[str] | None = None,
    resume: bool = False,
    restart: bool = False,
    chunk_size: int | None = None,
    progress: ProgressLike = True,
    threads: int = 0,
    poincare: bool = False,
) -> pd.DataFrame | tuple[pd.DataFrame, pd.DataFrame]:
    """Bifurcation sweep of ``param`` (linked names set together: ``"pinion.Ra,gear.Ra"``), as
    ``beveloid sweep``: over ``values`` (SI, or strings with a unit), or ``steps`` values from
    ``start`` to ``stop`` (``--from``/``--to``/``--steps``).

    Returns one row per value, the command line's ``classification.csv`` with stable column
    names and dtypes whatever the parameter or the outcome: ``value`` (the value set, SI units),
    ``value_display`` (the CSV's number, in the display unit ``df.attrs["value_unit"]``),
    ``motion`` (str), ``code``, ``clusters`` (Int64: missing for a failed point), ``K``,
    ``mismatch`` (float64), ``error``, ``evidence`` (str: NaN when empty), ``lyapunov_per_s``
    (float64); with ``poincare=True`` also the long-form ``bifurcation.csv`` (``value``,
    ``value_display``, ``k``, ``dte_um``, ``dte_rate_m_per_s``). A point that fails has
    ``motion == "failed"`` and the reason in ``error``.

    ``client``: ``None`` runs on a ``LocalCluster`` made for the call, of ``workers`` workers
    (default: one per core) of one thread each, threads of this process unless
    ``processes=True`` (worker processes: those re-import the ``__main__`` script, so a script
    that asks for them must keep its body under ``if __name__ == "__main__":``, else a
    ``RuntimeError`` says so before anything starts); a ``distributed.Client`` or a scheduler
    address runs on that cluster; ``"serial"`` runs in this process on ``threads`` threads (0:
    one per core). ``out``: a directory where every finished point is kept (``out/.sweep``)
    and, at the end, ``classification.csv`` and ``bifurcation.csv`` are written, the command
    line's files. A directory that holds another run's unfinished sweep is refused
    (:class:`UnfinishedSweepError`, its points untouched) unless ``resume=True`` (the same
    settings: only the points not kept are run) or ``restart=True`` (discarded, started
    afresh), as the command line's ``--resume``/``--restart``. ``chunk_size``: points per task
    (default: about four tasks per worker, at most 64 points). ``progress``: a line on stderr
    every 5 %, or a callable ``(done, total)``.
    """
    from . import _params_json, _run

    pj = _params_json(params, set)
    run = _run(transient, periods, max_period, rel_tol)
    ax = _axis(param, values, start, stop, steps)
    n = len(ax[1])
    if n > 100_000:
        raise ValueError(f"{n} points: at most 100000 per sweep")
    check_executor(client, processes, workers, "sweep")
    manifest = _core.manifest("sweep", pj, [ax], run, bool(lyapunov))
    with Output(out, ["bifurcation.csv", "classification.csv"], manifest, resume, restart) as output:
        records, unkept = _run_points(
            "sweep",
            n,
            (pj, ax, run, bool(lyapunov)),
            lambda i, msg: _core.failed_sweep_record(ax, i, msg),
            output.record,
            output.done,
            client,
            chunk_size,
            progress,
            threads,
            workers,
            processes,
        )
        parsed = [json.loads(records[i]) for i in range(n)]
        headers = _core.headers([ax])
        cls_rows = [r["classification"] for r in parsed]
        bif_rows = [r["bifurcation"] for r in parsed]
        output.finish(
            {
                "bifurcation.csv": headers["bifurcation"] + "".join(bif_rows),
                "classification.csv": headers["classification"] + "".join(cls_rows),
            },
            unkept,
        )
    attrs = _axis_attrs("value", ax)
    cls = _table(headers["classification"], cls_rows, {"value": list(ax[1])}, attrs)
    if poincare:
        per_point = [rows.count("\n") for rows in bif_rows]
        si = [v for v, m in zip(ax[1], per_point) for _ in range(m)]
        return cls, _table(headers["bifurcation"], bif_rows, {"value": si}, attrs)
    return cls


def sweep2d(
    x: str,
    y: str,
    x_values: Sequence[float | str] | None = None,
    y_values: Sequence[float | str] | None = None,
    *,
    x_start: float | str | None = None,
    x_stop: float | str | None = None,
    x_steps: int | None = None,
    y_start: float | str | None = None,
    y_stop: float | str | None = None,
    y_steps: int | None = None,
    params: Any = None,
    set: Any = None,
    transient: int = 200,
    periods: int = 256,
    max_period: int = 8,
    rel_tol: float = 1e-3,
    client: ClientLike = None,
    workers: int | None = None,
    processes: bool = False,
    out: str | os.PathLike[str] | None = None,
    resume: bool = False,
    restart: bool = False,
    chunk_size: int | None = None,
    progress: ProgressLike = True,
    threads: int = 0,
) -> pd.DataFrame:
    """Regime map over two parameters, as ``beveloid sweep2d``: every pair of the ``x`` values
    (``x_values``, or ``x_steps`` from ``x_start`` to ``x_stop``; ``--x-steps`` defaults to 20) and
    the ``y`` values, row by row (x fastest). Returns one row per cell, the command line's
    ``regime.csv`` with stable column names and dtypes: ``x``, ``y`` (SI), ``x_display``,
    ``y_display`` (in ``df.attrs["x_unit"]``, ``df.attrs["y_unit"]``), then the outcome
    columns of :func:`sweep`. ``client``, ``workers``, ``processes``, ``out``, ``resume``,
    ``restart``, ``chunk_size``, ``progress`` and ``threads`` as for :func:`sweep` (``out``
    gets ``regime.csv``)."""
    from . import _params_json, _run

    pj = _params_json(params, set)
    run = _run(transient, periods, max_period, rel_tol)
    ax = _axis(x, x_values, x_start, x_stop, x_steps if x_steps is not None else 20)
    ay = _axis(y, y_values, y_start, y_stop, y_steps if y_steps is not None else 20)
    both = [name for name in ax[0] if name in ay[0]]
    if both:
        raise ValueError(f"{both[0]} is on both axes; a regime map needs two different variables")
    n = len(ax[1]) * len(ay[1])
    if n > 100_000:
        raise ValueError(f"{len(ax[1])} × {len(ay[1])} = {n} cells: at most 100000 per map")
    check_executor(client, processes, workers, "sweep2d")
    manifest = _core.manifest("sweep2d", pj, [ax, ay], run, False)
    axes = (ax, ay)
    with Output(out, ["regime.csv"], manifest, resume, restart) as output:
        records, unkept = _run_points(
            "sweep2d",
            n,
            (pj, axes, run, False),
            lambda i, msg: _core.failed_regime_record(axes, i, msg),
            output.record,
            output.done,
            client,
            chunk_size,
            progress,
            threads,
            workers,
            processes,
        )
        parsed = [json.loads(records[i]) for i in range(n)]
        header = _core.headers([ax, ay])["regime"]
        rows = [r["regime"] for r in parsed]
        output.finish({"regime.csv": header + "".join(rows)}, unkept)
    nx = len(ax[1])
    si = {"x": [ax[1][k % nx] for k in range(n)], "y": [ay[1][k // nx] for k in range(n)]}
    return _table(header, rows, si, {**_axis_attrs("x", ax), **_axis_attrs("y", ay)})
