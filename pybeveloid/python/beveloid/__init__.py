"""The crossed beveloid gear pair from Python: the Rust model and analyses of the ``beveloid``
command line (the same code, the same numbers bit for bit), with pandas DataFrames and
bifurcation sweeps and regime maps spread over a Dask cluster.

    import beveloid
    sim = beveloid.simulate({"pinion.Ra": 1.6e-6, "gear.Ra": 1.6e-6})
    sim.time_series, sim.poincare, sim.spectrum        # DataFrames, the CLI's CSV columns
    beveloid.classify(set=["operating.speed=3000rpm"])  # the keys of classify.json
    df = beveloid.sweep("pinion.Ra,gear.Ra", start="0.1um", stop="3um", steps=30, out="out/ra")

Parameters are the FMU's variable names (``pinion.Ra``, ``operating.speed``, ...), given as a
dict (numbers in SI units, or strings with a display unit: ``"0.8um"``, ``"2500rpm"``), as the
path of a ``--params`` file (TOML or JSON), and/or as ``name=value`` overrides (``set=``), applied
in that order, exactly as the command line applies ``--params`` and ``--set``. The sampling
options are the command line's: ``transient`` and ``periods`` (mesh periods), ``max_period``,
``rel_tol``.

Sweeps (:func:`sweep`, :func:`sweep2d`) run on a ``dask.distributed`` cluster: by default a
``LocalCluster`` of worker threads in this process (the Rust model releases the GIL; worker
processes with ``processes=True``), or any ``Client`` (or scheduler address) given as
``client=``; ``client="serial"`` runs them in this process without Dask. See
``docs/python.md``.
"""

from __future__ import annotations

import json
import os
import warnings
from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence, Union

import pandas as pd

from . import _core
from ._output import UnfinishedSweepError
from ._sweep import sweep, sweep2d

__version__: str = _core.__version__

__all__ = [
    "Simulation",
    "UnfinishedSweepError",
    "calculated_parameters",
    "classify",
    "linspace",
    "parameters",
    "simulate",
    "sweep",
    "sweep2d",
]

#: A parameter set: a dict of variable names to values, or the path of a parameter file.
Params = Union[Mapping[str, Any], str, "os.PathLike[str]", None]
#: Overrides: ``"name=value"`` strings, or a dict of variable names to values.
Overrides = Union[Sequence[str], Mapping[str, Any], None]


def _given(name: str, v: Any) -> float | str:
    """A value as the Rust half takes it: a number (SI; checked as the FMU checks a value set
    through fmi2SetReal or fmi2SetInteger, with its message) or a text (a number with a unit,
    ``true``/``false``, read as ``--set`` reads it)."""
    if isinstance(v, (bool, str)):
        return str(v).lower() if isinstance(v, bool) else v
    try:
        import numpy as np

        if isinstance(v, np.bool_):
            return "true" if v else "false"
    except ImportError:  # pragma: no cover
        pass
    if isinstance(v, int) and abs(v) > 2**53:
        raise ValueError(f"{name} = {v}: not exactly representable as a number of the model")
    try:
        return float(v)
    except (TypeError, ValueError):
        raise ValueError(
            f"{name}: expected a number, a boolean or a string with a unit, found {v!r}"
        ) from None


def _entries(table: Mapping[str, Any], prefix: str = "") -> list[tuple[str, float | str]]:
    """``(name, value)`` of a dict of variable names (dotted, or nested as in a TOML table)."""
    out: list[tuple[str, float | str]] = []
    for k, v in table.items():
        name = f"{prefix}.{k}" if prefix else str(k)
        if isinstance(v, Mapping):
            out.extend(_entries(v, name))
        else:
            out.append((name, _given(name, v)))
    return out


def _params_json(params: Params = None, set: Overrides = None) -> str:
    """The validated parameter set's JSON (the form sent to the Rust model and the workers)."""
    entries: list[tuple[str, float | str]] = []
    path = None
    if isinstance(params, Mapping):
        entries.extend(_entries(params))
    elif params is not None:
        path = os.fspath(params)
    assignments: list[str] = []
    if isinstance(set, Mapping):
        entries.extend(_entries(set))
    elif isinstance(set, str):
        assignments.append(set)
    elif set is not None:
        assignments.extend(str(a) for a in set)
    return _core.load_params(path, entries, assignments)


def parameters(params: Params = None, set: Overrides = None) -> dict[str, Any]:
    """The full, validated parameter set that ``params`` and ``set`` give, by the FMU's variable
    names (``{"pinion.Ra": 2e-07, "pinion.support_stiffness_x": 5e8, ...}``, every settable
    parameter and input in the variable table's order) with values in SI units (``float``;
    ``int`` for Integer variables, ``bool`` for Boolean ones). :func:`simulate`,
    :func:`classify` and :func:`sweep` take it back unchanged, as ``params`` or ``set``, for
    the same results. Raises ``ValueError`` with the FMU's message for a bad value and a "did
    you mean" for an unknown name."""
    return _core.parameter_values(_params_json(params, set))


def calculated_parameters(params: Params = None, set: Overrides = None) -> dict[str, float]:
    """The calculated parameters of the parameter set that ``params`` and ``set`` give, by the
    FMU's variable names, in SI units: the bodies in use, ``pinion.body_mass`` (kg),
    ``pinion.body_inertia`` (kg·m²), ``gear.body_mass``, ``gear.body_inertia`` (from the geometry
    where ``pinion.mass`` etc. are 0), as the FMU reports them after initialization."""
    return _core.calculated_values(_params_json(params, set))


def _warn_initialization(params_json: str) -> None:
    """The FMU's initialization warning for this parameter set, as a Python ``UserWarning``."""
    message = _core.initialization_warning(params_json)
    if message is not None:
        warnings.warn(message, UserWarning, stacklevel=3)


def _run(transient: int, periods: int, max_period: int, rel_tol: float) -> tuple[int, int, int, float]:
    """The run options as ``_core`` takes them. Their ranges are the command line's
    (``_core.LIMITS``), checked by ``_core`` itself; here only that the counts are integers."""
    lim = _core.LIMITS
    for name, v, lo, hi in (
        ("transient", transient, 0, lim["periods"]),
        ("periods", periods, 1, lim["periods"]),
        ("max_period", max_period, 1, lim["max_period"]),
    ):
        if int(v) != v or not lo <= v <= hi:
            raise ValueError(f"{name} = {v}: out of range, allowed [{lo}, {hi}] (integers)")
    return int(transient), int(periods), int(max_period), float(rel_tol)


def _frame(table: list[tuple[str, list[Any]]]) -> pd.DataFrame:
    return pd.DataFrame({name: values for name, values in table})


@dataclass
class Simulation:
    """One simulated operating point (what ``beveloid simulate`` writes as CSV)."""

    #: ``t_s, dte_um, dte_rate_m_per_s, force_N, stiffness_N_per_m, contact``
    time_series: pd.DataFrame
    #: ``k, dte_um, dte_rate_m_per_s``: one point per mesh period
    poincare: pd.DataFrame
    #: ``frequency_Hz, amplitude_um``: amplitude spectrum of the dynamic transmission error
    spectrum: pd.DataFrame
    #: motion, code, clusters, k, mismatch, uncertain, confirmed
    classification: dict[str, Any]
    #: the motion as the command line prints it
    description: str
    #: mesh frequency f_m (Hz)
    mesh_frequency_hz: float
    #: samples with loss of contact
    loss_of_contact_samples: int = field(default=0)


def simulate(
    params: Params = None,
    *,
    set: Overrides = None,
    transient: int = 200,
    periods: int = 256,
    max_period: int = 8,
    rel_tol: float = 1e-3,
    samples_per_period: int = 512,
) -> Simulation:
    """Simulates one operating point, as ``beveloid simulate``: ``transient`` mesh periods
    discarded, ``periods`` recorded at ``samples_per_period`` samples each, the motion classified.

    Returns a :class:`Simulation` whose DataFrames have the columns (and values, bit for bit) of
    the command line's ``simulate.csv``, ``poincare.csv`` and ``spectrum.csv``.
    """
    params_json = _params_json(params, set)
    _warn_initialization(params_json)
    r = _core.simulate(params_json, _run(transient, periods, max_period, rel_tol), int(samples_per_period))
    return Simulation(
        time_series=_frame(r["time_series"]),
        poincare=_frame(r["poincare"]),
        spectrum=_frame(r["spectrum"]),
        classification=r["classification"],
        description=r["description"],
        mesh_frequency_hz=r["mesh_frequency_hz"],
        loss_of_contact_samples=r["loss_of_contact_samples"],
    )


def classify(
    params: Params = None,
    *,
    set: Overrides = None,
    transient: int = 200,
    periods: int = 256,
    max_period: int = 8,
    rel_tol: float = 1e-3,
    lyapunov: bool = False,
    d0: float = 1e-9,
) -> dict[str, Any]:
    """Classifies the motion at one operating point, as ``beveloid classify``: period-n,
    quasi-periodic or chaotic (with the confirming re-run, and the largest Lyapunov exponent when
    ``lyapunov``, from an initial separation ``d0`` in m). Returns the keys of ``classify.json``:
    motion, code, clusters, k, lyapunov_per_s, lyapunov_per_mesh_period, mismatch, uncertain,
    confirmed, mesh_frequency_hz, loss_of_contact_samples, transient_periods, periods."""
    params_json = _params_json(params, set)
    _warn_initialization(params_json)
    text = _core.classify(params_json, _run(transient, periods, max_period, rel_tol), bool(lyapunov), float(d0))
    return json.loads(text)


def linspace(name: str, start: float | str, stop: float | str, steps: int) -> list[float]:
    """The values (SI) of the command line's ``--param name --from start --to stop --steps
    steps``; ``start`` and ``stop`` may carry a display unit (``"0.2um"``)."""
    return _core.axis(name, _text(start), _text(stop), int(steps))[1]


def _text(v: float | str) -> str:
    return v if isinstance(v, str) else repr(float(v))
