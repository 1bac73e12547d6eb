"""A sweep's output directory: its lock (``.sweep.lock``, the command line's), its checkpoint
(``.sweep``, the command line's layout) and what to do with another run's checkpoint found there
(refused unless ``resume`` or ``restart``, as the command line's ``--resume``/``--restart``).
"""

from __future__ import annotations

import json
import math
import os
import warnings
from typing import Any

from . import _core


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
        m = json.loads(manifest)
        # An ensemble runs every grid point once per seed.
        return math.prod(len(a["values"]) for a in m["axes"]) * len(m.get("seeds") or [0])
    except (ValueError, KeyError, TypeError):
        return None


class Output:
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

    def __enter__(self) -> "Output":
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
        kept = old is not None
        self._ck, done = _core.Checkpoint.open(
            self.dir, self.manifest, resume=kept and not self.restart, restart=kept and self.restart
        )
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
