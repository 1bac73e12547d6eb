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


def _compute(
    kind: str, params_json: str, axes: Any, run: tuple, lyapunov: bool, seeds: list[int] | None, indices: list[int]
) -> list[str]:
    """The records of the points ``indices`` (runs on a worker, one thread)."""
    if kind == "sweep":
        return _core.sweep_points(params_json, axes, indices, run, lyapunov, 1, seeds)
    return _core.regime_points(params_json, axes, indices, run, 1, seeds)


def _seeds(seeds: Any) -> list[int] | None:
    """The seeds of an ensemble as the command line's ``--seeds`` checks them: an iterable of
    non-negative integers (``range(20)``) or its text (``"0..19"``, ``"0,3,7"``); None: no
    ensemble."""
    if seeds is None:
        return None
    if isinstance(seeds, str):
        return _core.parse_seeds(seeds)
    values = list(seeds)
    if not values:
        raise ValueError("seeds: no seeds given")
    for v in values:
        if isinstance(v, bool) or int(v) != v:
            raise ValueError(f"seeds: {v!r} is not a non-negative integer")
    return _core.parse_seeds(",".join(str(int(v)) for v in values))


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
    params_json, axes, run, lyapunov, seeds = payload
    if kind == "sweep":
        return _core.sweep_points(params_json, axes, indices, run, lyapunov, threads, seeds)
    return _core.regime_points(params_json, axes, indices, run, threads, seeds)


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
    for n in names:
        # Counts: the seed of a realization, the realizations and class counts of an ensemble.
        if n in ("k", "seed", "realizations") or n.startswith("n_"):
            dtypes[n] = "int64"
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
    seeds: Any = None,
) -> pd.DataFrame | tuple[pd.DataFrame, ...]:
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

    ``seeds``: an ensemble over roughness realizations, as ``--seeds``: every value is run once
    for each Weierstrass–Mandelbrot phase seed (``surface.seed``) of ``seeds`` (``range(20)``, a
    list, or the command line's text ``"0..19"``). The rows are then one per (value, seed), by
    value then seed, with a ``seed`` column (int64) after ``value_display``, and a second
    DataFrame is returned after them: the command line's ``regime_probability.csv`` (per value:
    ``realizations``, and for each class — ``period1``, ``period_n``, ``quasi_periodic``,
    ``chaotic``, ``undetermined``, ``failed`` — the count ``n_<class>``, the fraction
    ``p_<class>`` and its 95 % Wilson score interval ``p_<class>_lo``, ``p_<class>_hi``); ``out``
    also gets that file. So ``cls, prob = sweep(..., seeds=range(20))`` (with ``poincare=True``:
    ``cls, bif, prob``).
    """
    from . import _params_json, _run

    pj = _params_json(params, set)
    run = _run(transient, periods, max_period, rel_tol)
    ax = _axis(param, values, start, stop, steps)
    ens = _seeds(seeds)
    per = len(ens) if ens is not None else 1
    if ens is not None and any(name == "surface.seed" for name in ax[0]):
        raise ValueError("seeds sets surface.seed, which is also swept; sweep it or give seeds, not both")
    n = len(ax[1]) * per
    if n > _core.LIMITS["points"]:
        raise ValueError(f"{n} points: at most {_core.LIMITS['points']} per sweep")
    check_executor(client, processes, workers, "sweep")
    manifest = _core.manifest("sweep", pj, [ax], run, bool(lyapunov), ens)
    finals = ["bifurcation.csv", "classification.csv"] + (["regime_probability.csv"] if ens is not None else [])
    with Output(out, finals, manifest, resume, restart) as output:
        records, unkept = _run_points(
            "sweep",
            n,
            (pj, ax, run, bool(lyapunov), ens),
            lambda i, msg: _core.failed_sweep_record(ax, i, msg, ens),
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
        headers = _core.headers([ax], ens is not None)
        cls_rows = [r["classification"] for r in parsed]
        bif_rows = [r["bifurcation"] for r in parsed]
        files = {
            "bifurcation.csv": headers["bifurcation"] + "".join(bif_rows),
            "classification.csv": headers["classification"] + "".join(cls_rows),
        }
        if ens is not None:
            files["regime_probability.csv"] = _core.regime_probability([records[i] for i in range(n)], per, [ax])
        output.finish(files, unkept)
    attrs = _axis_attrs("value", ax)
    si_rows = [ax[1][i // per] for i in range(n)]
    cls = _table(headers["classification"], cls_rows, {"value": si_rows}, attrs)
    result: list[pd.DataFrame] = [cls]
    if poincare:
        per_point = [rows.count("\n") for rows in bif_rows]
        si = [v for v, m in zip(si_rows, per_point) for _ in range(m)]
        result.append(_table(headers["bifurcation"], bif_rows, {"value": si}, attrs))
    if ens is not None:
        text = files["regime_probability.csv"]
        header, *rows = text.splitlines(keepends=True)
        result.append(_table(header, rows, {"value": list(ax[1])}, attrs))
    return result[0] if len(result) == 1 else tuple(result)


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
    seeds: Any = None,
) -> pd.DataFrame | tuple[pd.DataFrame, pd.DataFrame]:
    """Regime map over two parameters, as ``beveloid sweep2d``: every pair of the ``x`` values
    (``x_values``, or ``x_steps`` from ``x_start`` to ``x_stop``; ``--x-steps`` defaults to 20) and
    the ``y`` values, row by row (x fastest). Returns one row per cell, the command line's
    ``regime.csv`` with stable column names and dtypes: ``x``, ``y`` (SI), ``x_display``,
    ``y_display`` (in ``df.attrs["x_unit"]``, ``df.attrs["y_unit"]``), then the outcome
    columns of :func:`sweep`. ``client``, ``workers``, ``processes``, ``out``, ``resume``,
    ``restart``, ``chunk_size``, ``progress`` and ``threads`` as for :func:`sweep` (``out``
    gets ``regime.csv``). ``seeds``: an ensemble as for :func:`sweep` (``--seeds``): one row per
    (cell, seed) with a ``seed`` column after ``y_display``, and the probability table per cell
    (``x``, ``y``, ``x_display``, ``y_display``, then the columns of :func:`sweep`'s) returned
    after it, ``regime_probability.csv`` in ``out``."""
    from . import _params_json, _run

    pj = _params_json(params, set)
    run = _run(transient, periods, max_period, rel_tol)
    ax = _axis(x, x_values, x_start, x_stop, x_steps if x_steps is not None else 20)
    ay = _axis(y, y_values, y_start, y_stop, y_steps if y_steps is not None else 20)
    both = [name for name in ax[0] if name in ay[0]]
    if both:
        raise ValueError(f"{both[0]} is on both axes; a regime map needs two different variables")
    cells = len(ax[1]) * len(ay[1])
    if cells > _core.LIMITS["points"]:
        raise ValueError(
            f"{len(ax[1])} × {len(ay[1])} = {cells} cells: at most {_core.LIMITS['points']} per map"
        )
    ens = _seeds(seeds)
    per = len(ens) if ens is not None else 1
    if ens is not None and any(name == "surface.seed" for name in ax[0] + ay[0]):
        raise ValueError("seeds sets surface.seed, which is also swept; sweep it or give seeds, not both")
    n = cells * per
    if n > _core.LIMITS["points"]:
        raise ValueError(f"{cells} cells × {per} seeds = {n} runs: at most {_core.LIMITS['points']}")
    check_executor(client, processes, workers, "sweep2d")
    manifest = _core.manifest("sweep2d", pj, [ax, ay], run, False, ens)
    axes = (ax, ay)
    finals = ["regime.csv"] + (["regime_probability.csv"] if ens is not None else [])
    with Output(out, finals, manifest, resume, restart) as output:
        records, unkept = _run_points(
            "sweep2d",
            n,
            (pj, axes, run, False, ens),
            lambda i, msg: _core.failed_regime_record(axes, i, msg, ens),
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
        header = _core.headers([ax, ay], ens is not None)["regime"]
        rows = [r["regime"] for r in parsed]
        files = {"regime.csv": header + "".join(rows)}
        if ens is not None:
            files["regime_probability.csv"] = _core.regime_probability([records[i] for i in range(n)], per, [ax, ay])
        output.finish(files, unkept)
    nx = len(ax[1])
    attrs = {**_axis_attrs("x", ax), **_axis_attrs("y", ay)}
    si = {"x": [ax[1][(k // per) % nx] for k in range(n)], "y": [ay[1][(k // per) // nx] for k in range(n)]}
    df = _table(header, rows, si, attrs)
    if ens is None:
        return df
    head, *prob_rows = files["regime_probability.csv"].splitlines(keepends=True)
    si_cells = {"x": [ax[1][c % nx] for c in range(cells)], "y": [ay[1][c // nx] for c in range(cells)]}
    return df, _table(head, prob_rows, si_cells, attrs)
