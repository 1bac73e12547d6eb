"""Where a sweep runs: the ``LocalCluster`` made for a call (worker threads of this process by
default, worker processes on request) or the caller's cluster, and the checks made before any of
it starts: worker processes are spawned and re-import the ``__main__`` script, so a script that
asks for them from outside an ``if __name__ == "__main__":`` block is refused, naming the line.
"""

from __future__ import annotations

import logging
import os
import sys
from contextlib import ExitStack
from typing import Any, Union

#: ``None`` (a LocalCluster of worker threads for the call), a ``distributed.Client``, a scheduler
#: address (``"tcp://host:8786"``), or ``"serial"`` (this process, ``threads`` threads).
ClientLike = Union[None, str, Any]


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


def check_executor(client: ClientLike, processes: bool, workers: int | None, what: str) -> None:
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


def open_client(client: ClientLike, stack: ExitStack, workers: int | None, processes: bool) -> Any:
    from distributed import Client, LocalCluster

    if isinstance(client, str):
        return stack.enter_context(Client(client))
    if client is not None:
        return client
    # Closing the cluster made for the call, its workers' batched streams can find the comm
    # already closed and distributed logs that (CommClosedError with a traceback) although the
    # results are complete: shutdown noise that would read as a failure. Its loggers are quiet
    # only while this cluster closes (the callbacks run last-in, first-out).
    levels = {name: logging.getLogger(name).level for name in _TEARDOWN_LOGGERS}
    stack.callback(lambda: [logging.getLogger(n).setLevel(v) for n, v in levels.items()])
    cluster = stack.enter_context(
        LocalCluster(
            n_workers=workers or os.cpu_count() or 1,
            threads_per_worker=1,
            processes=processes,
            dashboard_address=":0",
        )
    )
    client = stack.enter_context(Client(cluster))
    stack.callback(lambda: [logging.getLogger(n).setLevel(logging.CRITICAL) for n in levels])
    return client


#: The loggers of distributed that report a closed comm while a cluster shuts down.
_TEARDOWN_LOGGERS = ("distributed.batched", "distributed.comm", "distributed.core", "distributed.worker")
