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
import warnings
from contextlib import ExitStack
from typing import Any, Callable, Literal, Sequence, Union, overload

import pandas as pd

from . import _core

#: ``None`` (a LocalCluster of worker threads for the call), a ``distributed.Client``, a scheduler
#: address (``"tcp://host:8786"``), or ``"serial"`` (this process, ``threads`` threads).
ClientLike = Union[None, str, Any]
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


def _guarded_lines(code: str) -> set[int]:
    """The lines of a script's source inside ``if __name__ == "__main__":`` blocks."""
    import ast

    def is_guard(test: ast.expr) -> bool:
        if not (isinstance(test, ast.Compare) and len(test.ops) == 1 and isinstance(test.ops[0], ast.Eq)):
            return False
        sides = [test.left, test.comparators[0]]
        names = [x for x in sides if isinstance(x, ast.Name) and x.id == "__name__"]
        mains = [x for x in sides if isinstance(x, ast.Constant) and x.value == "__main__"]
        return len(names) == 1 and len(mains) == 1

    lines: set[int] = set()
    for node in ast.walk(ast.parse(code)):
        if isinstance(node, ast.If) and is_guard(node.test):
            for child in node.body:
                lines.update(range(child.lineno, (child.end_lineno or child.lineno) + 1))
    return lines


def _unguarded_call() -> str | None:
    """``file:line`` of the top-level statement of the ``__main__`` script that led to this call
    when it is outside an ``if __name__ == "__main__":`` block and worker processes would be
    started by spawning (Dask's default, ``distributed.worker.multiprocessing-method``): each
    such process re-imports the script and would run the statement again. ``None`` otherwise
    (guarded, an interactive session or notebook, ``python -c``, or forked workers)."""
    try:
        import dask

        method = dask.config.get("distributed.worker.multiprocessing-method", "spawn")
    except ImportError:  # pragma: no cover - dask is needed for processes anyway
        method = "spawn"
    main = sys.modules.get("__main__")
    path = getattr(main, "__file__", None)
    if method == "fork" or main is None or not path:
        return None
    frame = sys._getframe(1)
    while frame is not None and not (frame.f_globals is vars(main) and frame.f_code.co_name == "<module>"):
        frame = frame.f_back
    if frame is None:
        return None
    try:
        with open(path, encoding="utf-8") as f:
            guarded = _guarded_lines(f.read())
    except (OSError, SyntaxError, ValueError):
        return None
    return None if frame.f_lineno in guarded else f"{path}:{frame.f_lineno}"


def _check_executor(client: ClientLike, processes: bool, workers: int | None, what: str) -> None:
    """Refuses, before anything starts, what cannot work: ``processes``/``workers`` with a
    cluster of the caller's, and worker processes spawned from an unguarded script."""
    if client is not None and processes:
        raise ValueError(f"{what}: processes=True sizes the LocalCluster made for the call; client={client!r} is given")
    if client is not None and workers is not None:
        raise ValueError(f"{what}: workers={workers} sizes the LocalCluster made for the call; client={client!r} is given")
    if workers is not None and (int(workers) != workers or workers < 1):
        raise ValueError(f"{what}: workers {workers}: must be a positive integer")
    if client is None and processes:
        where = _unguarded_call()
        if where is not None:
            raise RuntimeError(
                f"{where}: beveloid.{what}(processes=True) starts Dask worker processes, which "
                "re-import this script and would run this line again. Put the script's body under "
                "`if __name__ == \"__main__\":`, or leave processes=False (the default: worker "
                "threads in this process; the Rust model releases the GIL, so they run in parallel)."
            )


def _open_client(client: ClientLike, stack: ExitStack, workers: int | None, processes: bool) -> Any:
    from distributed import Client, LocalCluster

    if isinstance(client, str):
        return stack.enter_context(Client(client))
    if client is not None:
        return client
    cluster = stack.enter_context(
        LocalCluster(
            n_workers=workers or os.cpu_count() or 1,
            threads_per_worker=1,
            processes=processes,
            dashboard_address=":0",
        )
    )
    return stack.enter_context(Client(cluster))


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
        c = _open_client(client, stack, workers, processes)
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


class UnfinishedSweepError(RuntimeError):
    """The output directory holds another run's unfinished sweep (``out/.sweep``): nothing was
    started and the kept points are untouched; ``resume=True`` finishes that sweep,
    ``restart=True`` discards it and starts afresh (the command line's ``--resume`` and
    ``--restart``)."""


class _DirLock:
    """An exclusive lock on the output directory (``.sweep.lock``, flock: the lock the command
    line takes), held from ``acquire`` to ``release``; another sweep into the same directory,
    from Python or the command line, is refused meanwhile. ``release`` removes the file it
    created (unlinked while still locked, so that a sweep waiting to lock it opens a new one).
    Unix only: elsewhere the file is opened but not locked."""

    def __init__(self, out: str) -> None:
        self.path = os.path.join(out, ".sweep.lock")
        self.file: Any = None

    def acquire(self) -> None:
        try:
            import fcntl
        except ImportError:  # not Unix
            self.file = open(self.path, "a")
            return
        for _ in range(100):
            f = open(self.path, "a")
            try:
                fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                f.close()
                raise RuntimeError(
                    f"{os.path.dirname(self.path)} is in use by another sweep (locked: {self.path}); "
                    "wait for it to end or use another out"
                ) from None
            try:
                same = os.stat(self.path).st_ino == os.fstat(f.fileno()).st_ino
            except FileNotFoundError:
                same = False
            if same:
                self.file = f
                return
            f.close()  # the holder removed it as we opened it: lock the new one
        raise RuntimeError(f"{self.path}: cannot lock (the file keeps being replaced)")

    def release(self) -> None:
        if self.file is None:
            return
        try:
            os.remove(self.path)
        except OSError:
            pass
        self.file.close()
        self.file = None


def _kept_points(ck: str) -> int:
    try:
        return sum(1 for name in os.listdir(os.path.join(ck, "points")) if name.isdigit())
    except OSError:
        return 0


def _points_of(manifest: str) -> int | None:
    try:
        axes = json.loads(manifest)["axes"]
        return math.prod(len(a["values"]) for a in axes)
    except (ValueError, KeyError, TypeError):
        return None


class _Output:
    """A sweep's output directory (or none), as a context manager: its lock, its checkpoint and
    the points it already holds; ``record`` keeps a finished point, ``finish`` writes the final
    files and drops the checkpoint once every point is kept. A checkpoint of another run is
    refused unless ``resume`` (the same settings: its points are taken) or ``restart`` (it is
    removed), untouched when refused. A checkpoint this run made that holds no point when the
    run fails is removed, and the lock file with it."""

    def __init__(self, out: Any, finals: list[str], manifest: str, resume: bool, restart: bool) -> None:
        if resume and restart:
            raise ValueError("resume=True and restart=True: give one of them")
        self.dir: str | None = None if out is None else os.fspath(out)
        self.finals, self.manifest = finals, manifest
        self.resume, self.restart = bool(resume), bool(restart)
        self.done: dict[int, str] = {}
        self._ck: Any = None
        self._lock: _DirLock | None = None
        self._fresh = False
        self._kept = 0

    def __enter__(self) -> "_Output":
        if self.dir is None:
            return self
        os.makedirs(self.dir, exist_ok=True)
        self._lock = _DirLock(self.dir)
        self._lock.acquire()
        try:
            self._open()
        except BaseException:
            self._lock.release()
            raise
        return self

    def _open(self) -> None:
        assert self.dir is not None
        ck = os.path.join(self.dir, ".sweep")
        manifest_path = os.path.join(ck, "manifest")
        old = None
        if os.path.exists(manifest_path):
            with open(manifest_path, encoding="utf-8") as f:
                old = f.read()
        if old is not None and not self.restart:
            kept, total = _kept_points(ck), _points_of(old)
            held = f"{kept} of {total}" if total is not None else f"{kept}"
            same = old == self.manifest
            if not self.resume:
                raise UnfinishedSweepError(
                    f"{self.dir} holds an unfinished sweep ({held} points kept in {ck}"
                    f"{'' if same else ', with other settings'}); nothing was started: resume=True "
                    "finishes it, restart=True discards it and starts afresh"
                )
            if not same:
                raise UnfinishedSweepError(
                    f"{self.dir} holds an unfinished sweep with other settings (command, axes, parameters "
                    f"or sampling differ; {held} points kept in {ck}); nothing was started: call it with "
                    "its own settings to resume it, or restart=True to discard it and start afresh"
                )
        for f in self.finals:
            path = os.path.join(self.dir, f)
            if os.path.exists(path):
                os.remove(path)
        self._fresh = old is None or self.restart
        self._ck, done = _core.Checkpoint.open(self.dir, self.manifest, old is not None and not self.restart)
        self.done = dict(done)

    def record(self, i: int, text: str) -> None:
        if self._ck is not None:
            self._ck.record(i, text)
            self._kept += 1

    def finish(self, files: dict[str, str], unkept: Any) -> None:
        if self.dir is None:
            return
        for name, text in files.items():
            _core.write_file(os.path.join(self.dir, name), text)
        if not unkept:
            self._ck.remove()
            self._ck = None
        else:
            warnings.warn(
                f"{len(unkept)} point(s) could not be run at all (their rows say why); the others are "
                f"kept in {os.path.join(self.dir, '.sweep')}: call again with resume=True to retry them",
                RuntimeWarning,
                stacklevel=3,
            )

    def __exit__(self, kind: Any, value: Any, tb: Any) -> None:
        try:
            if kind is not None and self._ck is not None and self._fresh and self._kept == 0 and not self.done:
                self._ck.remove()  # nothing kept: leave no checkpoint behind
        finally:
            if self._lock is not None:
                self._lock.release()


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
    _check_executor(client, processes, workers, "sweep")
    manifest = _core.manifest("sweep", pj, [ax], run, bool(lyapunov))
    with _Output(out, ["bifurcation.csv", "classification.csv"], manifest, resume, restart) as output:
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
    _check_executor(client, processes, workers, "sweep2d")
    manifest = _core.manifest("sweep2d", pj, [ax, ay], run, False)
    axes = (ax, ay)
    with _Output(out, ["regime.csv"], manifest, resume, restart) as output:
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
