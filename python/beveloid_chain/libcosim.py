"""The chain on libcosim's fixed-step master (libcosimpy): in this process (``run_libcosim``) or in
a child process (``run_libcosim_subprocess``, ``python -m beveloid_chain libcosim-child``)."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from .archives import atomic_output, check_ssp
from .chain import GEAR_CHEAP, Chain
from .fmus import model_variables, stem
from .results import load_result

# The folder holding this package.
PACKAGE_PARENT = Path(__file__).resolve().parents[1]


def run_libcosim(ssp: Path, chain: Chain, record=None, runup=None, initial=None,
                 runup_calls="direct") -> dict:
    """Runs the .ssp on libcosim's fixed-step (Jacobi) master with step ``chain.step`` until
    ``chain.stop``. ``initial`` ({(component, variable): value}) are start values set over the
    SSP's parameter bindings. ``runup(t) -> (setpoint rad/s, ship speed m/s)``, if given, is
    applied with an override manipulator every ``runup.every`` seconds. Returns the recorded
    series (key "component.variable", plus "time") and timing: wall and CPU seconds of the run
    (CPU: the whole process, libcosim's worker threads included), libcosim's real-time factor.

    ``runup_calls``: how the override values are handed to libcosim. ``"direct"`` calls
    ``cosim_manipulator_slave_set_real`` through a ctypes function object and arrays built once;
    ``"libcosimpy"`` through ``CosimManipulator.slave_real_values``, which builds new ctypes
    array types and re-wraps the C function on every call (in the run-up, 50 us steps with both
    values set every step, that costs about 17 us of CPU per step more). Both hand libcosim the
    same values at the same steps, so the results are the same bits."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver

    record = chain.record() if record is None else record
    # Before libcosim sees it: libcosim does not check the archive (a truncated one killed its
    # process with SIGBUS).
    check_ssp(ssp, {c: stem(c) for c in chain.components()})
    log_output_level(CosimLogLevel.WARNING)
    t0 = time.perf_counter()
    execution = CosimExecution.from_ssp_file(str(ssp), step_size=chain.step_ns)
    index = {comp: execution.slave_index_from_instance_name(comp) for comp in chain.components()}
    if any(i is None for i in index.values()):
        raise RuntimeError(f"libcosim did not load every component: {index}")
    refs = {}
    types = {}
    for comp, i in index.items():
        for v in execution.slave_variables(i):
            refs[(comp, v.name.decode())] = v.reference
            types[(comp, v.name.decode())] = v.type
    for (comp, name), value in (initial or {}).items():
        if (comp, name) not in refs:
            raise RuntimeError(f"the SSP has no variable {comp}.{name}")
        ty, ref = types[(comp, name)], refs[(comp, name)]
        if ty == CosimVariableType.BOOLEAN.value:
            ok = execution.boolean_initial_value(index[comp], ref, bool(value))
        elif ty == CosimVariableType.INTEGER.value:
            ok = execution.integer_initial_value(index[comp], ref, int(value))
        else:
            ok = execution.real_initial_value(index[comp], ref, float(value))
        if not ok:
            raise RuntimeError(f"libcosim refused the start value {comp}.{name} = {value}")
    n = chain.steps
    observer = CosimObserver.create_time_series(buffer_size=n + 16)
    execution.add_observer(observer)
    for comp, name in record:
        observer.start_time_series(index[comp], refs[(comp, name)], CosimVariableType.REAL)
    manipulator = None
    if runup is not None:
        manipulator = CosimManipulator.create_override()
        execution.add_manipulator(manipulator)
    t_setup = time.perf_counter() - t0
    t1, c1 = time.perf_counter(), time.process_time()
    if runup is None:
        ok = execution.step(n)
        if not ok:
            raise RuntimeError(f"libcosim step failed: {execution.status().error_code}")
    else:
        every = max(1, int(round(runup.every / chain.step)))
        motor, propeller = index["motor"], index["propeller"]
        setpoint_ref = refs[("motor", "speed.setpoint")]
        ship_ref = refs[("propeller", "ship.speed")]
        if runup_calls == "direct":
            set_setpoint = _real_setter(manipulator, motor, setpoint_ref)
            set_ship = _real_setter(manipulator, propeller, ship_ref)
        elif runup_calls == "libcosimpy":
            def set_setpoint(x):
                return manipulator.slave_real_values(motor, [setpoint_ref], [x])

            def set_ship(x):
                return manipulator.slave_real_values(propeller, [ship_ref], [x])
        else:
            raise ValueError(f"runup_calls: {runup_calls!r}")
        step = execution.step
        done = 0
        while done < n:
            t = done * chain.step
            setpoint, ship = runup(t)
            if not (set_setpoint(setpoint) and set_ship(ship)):
                raise RuntimeError(f"libcosim refused an override at t = {t}")
            k = min(every, n - done)
            if not step(k):
                raise RuntimeError(f"libcosim step failed at t = {t}")
            done += k
    wall, cpu = time.perf_counter() - t1, time.process_time() - c1
    status = execution.status()
    result = {}
    times = None
    for comp, name in record:
        # From step 1: libcosimpy trims the sample arrays by counting step numbers equal to 0,
        # which would also drop the last sample of a series that starts at step 0.
        tp, steps, values = observer.time_series_real_samples(
            index[comp], refs[(comp, name)], from_step=1, sample_count=n)
        if len(values) != n:
            raise RuntimeError(f"{comp}.{name}: {len(values)} samples, expected {n}")
        result[f"{comp}.{name}"] = np.asarray(values, dtype=float)
        if times is None:
            times = np.asarray(tp, dtype=np.int64) * 1e-9
    result["time"] = times
    result["timing"] = {
        "engine": "libcosim",
        "wall_s": wall,
        "cpu_s": cpu,
        "setup_s": t_setup,
        "simulated_s": status.current_time * 1e-9,
        "real_time_factor": status.real_time_factor,
        "rolling_real_time_factor": status.rolling_average_real_time_factor,
        "steps": n,
    }
    return result


def _real_setter(manipulator, slave: int, ref: int):
    """A function x -> bool that overrides one real variable of ``slave`` with x through
    ``manipulator`` (libcosim's ``cosim_manipulator_slave_set_real``), with the C function
    object and its arrays built once. A function object of its own (``lib[name]`` is not the
    cached attribute that libcosimpy re-types on every call)."""
    from ctypes import POINTER, c_double, c_int, c_size_t, c_uint32

    from libcosimpy._internal import libcosimc

    ptr = manipulator.ptr()
    func = libcosimc()["cosim_manipulator_slave_set_real"]
    func.restype = c_int
    func.argtypes = [type(ptr), c_int, POINTER(c_uint32), c_size_t, POINTER(c_double)]
    refs = (c_uint32 * 1)(ref)
    value = (c_double * 1)()

    def set_value(x: float) -> bool:
        value[0] = x
        return func(ptr, slave, refs, 1, value) == 0

    return set_value


def initial_values(chain: Chain, setpoint: bool, full_gear: bool) -> dict:
    """The start values that put ``chain``'s set-point (``setpoint``) and its gear model
    (``full_gear``: the FMU's own defaults for what ``GEAR_CHEAP`` changes) over those of an SSP:
    {(component, variable): value}."""
    values = {}
    if setpoint:
        for comp in chain.components():
            keys = SPEED_KEYS.get(stem(comp), [])
            for name, value in chain.values(comp).items():
                if name in keys:
                    values[(comp, name)] = value
    if full_gear:
        for gear in chain.gears():
            for name in GEAR_CHEAP:
                var = model_variables(gear)[name]
                start = var.start
                if var.type == "Boolean":
                    start = str(start).lower() in ("true", "1")
                values[(gear, name)] = start
    return values


# The start values that follow the set-point, by FMU: initial speeds of the gears and shafts,
# the motor's set-point and measured speed.
SPEED_KEYS = {
    "beveloid_gear": ["operating.speed"],
    "drive_motor": ["speed.setpoint", "shaft.speed"],
    "flexible_shaft": ["shaft.initial_speed", "flange_a.speed", "flange_b.speed_input"],
}


class EngineError(RuntimeError):
    """An SSP engine failed or crashed in its child process (``run_child``)."""


class LibcosimError(EngineError):
    """libcosim failed or crashed (in its child process)."""


def run_libcosim_subprocess(ssp: Path, chain: Chain, out: Path, timeout=600, setpoint=False,
                            full_gear=False) -> dict:
    """``run_libcosim`` in a child Python process (a crash in the native library, e.g. on a bad
    SSP, cannot take the caller down: it is raised as ``LibcosimError``); returns its result.
    The SSP's values are used as written, except that with ``setpoint`` the child sets
    ``chain.setpoint_rpm`` over them and with ``full_gear`` the gear's full model."""
    return run_child("libcosim", ssp, chain, out, timeout=timeout, setpoint=setpoint,
                     full_gear=full_gear)


def run_child(engine: str, ssp: Path, chain: Chain, out: Path, timeout=600, setpoint=False,
              full_gear=False) -> dict:
    """``engine`` ("libcosim" or "ecos") on ``ssp`` in a child process (``python -m
    beveloid_chain ENGINE-child``); the archive is checked first (``archives.check_ssp``), the
    result goes to a temporary file beside ``out`` and is renamed to ``out`` only when the child
    succeeded (a crash leaves nothing at ``out``)."""
    ssp, out = Path(ssp), Path(out)
    check_ssp(ssp, {c: stem(c) for c in chain.components()})
    with atomic_output(out) as tmp:
        try:
            _child(engine, ssp, chain, tmp, timeout, setpoint, full_gear)
        finally:
            # What a crashed child left of its own temporary file (save_result writes beside
            # its --out, then renames).
            for stray in tmp.parent.glob(f".{tmp.name}.*.part"):
                stray.unlink(missing_ok=True)
    return load_result(out)


def _child(engine, ssp, chain, out, timeout, setpoint, full_gear):
    name = {"libcosim": "libcosim", "ecos": "Ecos"}[engine]
    cmd = [sys.executable, "-m", __package__, f"{engine}-child", str(ssp),
           "--step", repr(chain.step), "--stop", repr(chain.stop), "--out", str(out)]
    if chain.stages != 1:
        cmd += ["--stages", str(chain.stages)]
    if setpoint:
        cmd += ["--setpoint-rpm", repr(chain.setpoint_rpm)]
    if full_gear:
        cmd.append("--full-gear")
    if chain.shaft:
        cmd.append("--shaft")
    # The child imports this very package, wherever the parent found it.
    path = os.pathsep.join(p for p in (str(PACKAGE_PARENT), os.environ.get("PYTHONPATH")) if p)
    error = LibcosimError if engine == "libcosim" else EngineError
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout,
                              env={**os.environ, "PYTHONPATH": path})
    except subprocess.TimeoutExpired:
        raise error(f"{name} on {ssp} did not finish within {timeout} s (stopped)") from None
    if proc.returncode != 0:
        how = (f"was killed by signal {-proc.returncode}" if proc.returncode < 0
               else f"exited with status {proc.returncode}")
        lines = [line.removeprefix("error: ") for line in proc.stderr.strip().splitlines()
                 if line.strip()]
        detail = "\n".join(lines[-5:])
        raise error(f"{name} on {ssp} {how}" + (f":\n{detail}" if detail else ""))
