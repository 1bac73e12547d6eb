"""Recorded runs: saved and loaded as .npz, steady-state means."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .archives import atomic_output


def save_result(result: dict, path: Path) -> None:
    """Writes ``result`` to the .npz file ``path`` (the name as given: no suffix is added),
    through a temporary file beside it (``archives.atomic_output``)."""
    arrays = {k: v for k, v in result.items() if k != "timing"}
    with atomic_output(path) as tmp, open(tmp, "wb") as f:
        np.savez(f, timing=json.dumps(result.get("timing", {})), **arrays)


def load_result(path: Path) -> dict:
    with np.load(path) as z:
        result = {k: z[k] for k in z.files if k != "timing"}
        result["timing"] = json.loads(str(z["timing"]))
    return result


def steady_means(result: dict, window: float) -> dict:
    """Means over the last ``window`` seconds."""
    t = result["time"]
    sel = t >= t[-1] - window - 1e-12
    return {k: float(np.mean(v[sel])) for k, v in result.items()
            if k not in ("time", "timing") and len(v) == len(t)}
