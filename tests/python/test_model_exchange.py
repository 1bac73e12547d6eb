"""FMI 2.0 Model Exchange of every FMU, simulated by fmpy's CVode (the importer's solver), against
the same FMU's Co-Simulation (its own adaptive solver) — run by scripts/test-fmu.sh.

- every FMU declares both interfaces, its states (<Derivatives>) and event indicators, and
  validates clean;
- the cheap harmonic gear model, all 8 DOF, in both drive modes: ME agrees with CS within the
  tolerances asked;
- the Kahraman-Singh setting (torsional only): without impacts ME agrees with CS; with impacts
  (light load, lightly damped) the event indicators let CVode locate every contact change, so ME
  reproduces the impact sequence of CS (same count, same instants) and the motion, through
  FMI 2.0 and FMI 3.0 (out/fmi3);
- the drivetrain FMUs: shaft (exact CS step) and propeller agree to round-off level, the motor
  within its CS sub-step discretization.
"""

import math
import os
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from test_fmu import default_inertias

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("BEVELOID_FMU_DIR", ROOT / "out"))
FMU3_DIR = Path(os.environ.get("BEVELOID_FMU3_DIR", FMU_DIR / "fmi3"))
GEAR = FMU_DIR / "beveloid_gear.fmu"
STATES = {"beveloid_gear": 16, "drive_motor": 2, "flexible_shaft": 2, "marine_propeller": 0}
INDICATORS = {"beveloid_gear": 2, "drive_motor": 2, "flexible_shaft": 0, "marine_propeller": 0}
# The FMUs with exact directional derivatives (fmi2GetDirectionalDerivative): all.
DERIVATIVES = set(STATES)
CHEAP = {"mesh.stiffness_model": 2, "model.roughness": False, "model.friction": False}


def path(stem, version=2):
    p = (FMU_DIR if version == 2 else FMU3_DIR) / f"{stem}.fmu"
    if not p.exists():
        pytest.fail(f"{p} is missing: run scripts/build-fmu.sh (or scripts/test-fmu.sh)")
    return str(p)


def both(stem, stop, interval, names, start_values, rtol_me, cs_extra=None, version=2):
    """The same experiment through Co-Simulation and Model Exchange (CVode), FMI 2.0 or 3.0."""
    cs = simulate_fmu(path(stem, version), fmi_type="CoSimulation", stop_time=stop,
                      output_interval=interval, output=names,
                      start_values={**start_values, **(cs_extra or {})})
    me = simulate_fmu(path(stem, version), fmi_type="ModelExchange", solver="CVode", stop_time=stop,
                      output_interval=interval, output=names, start_values=start_values,
                      relative_tolerance=rtol_me, record_events=True)
    return cs, me


def at_output_times(me, times):
    """ME rows at the output times (the last row of each time: after an event there)."""
    last = {}
    for row in me:
        last[float(row["time"])] = row
    missing = [t for t in times if float(t) not in last]
    assert not missing, f"ME has no row at {missing[:3]}"
    return np.array([last[float(t)] for t in times])


def worst(me_rows, cs, name):
    """Largest |ME - CS| of a signal over its range in CS."""
    return np.max(np.abs(me_rows[name].astype(float) - cs[name])) / np.ptp(cs[name])


@pytest.mark.parametrize("stem", sorted(STATES))
def test_both_interfaces_are_declared_and_validate(stem):
    assert validate_fmu(path(stem)) == []
    md = read_model_description(path(stem))
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == stem
    provides = stem in DERIVATIVES
    assert bool(md.modelExchange.providesDirectionalDerivative) == provides
    assert bool(md.coSimulation.providesDirectionalDerivative) == provides
    assert len(md.derivatives) == STATES[stem]
    assert md.numberOfEventIndicators == INDICATORS[stem]
    for d in md.derivatives:
        state = d.variable.derivative
        assert state is not None and state.causality in ("local", "output"), d.variable.name
        assert d.variable.name == f"der({state.name})"
        assert float(state.nominal) > 0


@pytest.mark.parametrize("drive_mode", [1, 2])
def test_model_exchange_agrees_with_co_simulation_on_the_cheap_model(drive_mode):
    names = ["mesh.dte", "mesh.force", "gear.speed", "pinion.x", "gear.bearing_force_y"]
    sets = {**CHEAP, "model.drive_mode": drive_mode}
    stop, interval = 4e-3, 1e-5
    cs, me = both("beveloid_gear", stop, interval, names, sets, rtol_me=1e-8,
                  cs_extra={"solver.rel_tol": 1e-10, "solver.abs_tol": 1e-14})
    rows = at_output_times(me, cs["time"])
    for name in names:
        w = worst(rows, cs, name)
        print(f"drive mode {drive_mode}, {name}: worst |ME - CS| = {w:.2e} of its range")
        assert w < 5e-5, (name, w)


def kahraman_singh(case):
    """Start values of the torsional-only harmonic gear in the nondimensional Kahraman-Singh
    setting (as in test_fmu.py) and the period of the mesh excitation (s)."""
    md = read_model_description(path("beveloid_gear"))
    sv = {v.name: v.start for v in md.modelVariables if v.start is not None}
    f = lambda name: float(sv[name])
    b = 50e-6
    n_p, n_g = int(sv["pinion.teeth"]), int(sv["gear.teeth"])
    rb = [f("mesh.normal_module") * n / 2 * math.cos(f("mesh.normal_pressure_angle"))
          for n in (n_p, n_g)]
    j_p, j_g = default_inertias(sv)
    m_e = 1.0 / (rb[0] ** 2 / j_p + rb[1] ** 2 / j_g)
    omega_n = math.sqrt(f("mesh.k_mean") / m_e)
    force = case["f_mean"] * f("mesh.k_mean") * b
    sets = {
        **CHEAP, "pinion.helix_angle": 0.0, "gear.helix_angle": 0.0,
        "pinion.cone_angle": 0.0, "gear.cone_angle": 0.0, "model.translational_dofs": False,
        "drive.torque_fluctuation": 0.0, "mesh.backlash0": b, "mesh.k_amp1": case["k1"],
        "mesh.k_amp2": 0.0, "mesh.k_amp3": 0.0, "mesh.damping_ratio": case["zeta"],
        "mesh.ste_amplitude": case["f_alt"] * b, "mesh.ste_phase": math.pi / 2,
        "operating.speed": case["omega"] * omega_n / n_p,
        "drive.torque": force * rb[0], "load.torque": force * rb[1],
        # The default pair's bodies, given: the spur pair's own (from β = 0) would differ.
        "pinion.inertia": j_p, "gear.inertia": j_g,
    }
    return sets, 2 * math.pi / (case["omega"] * omega_n)


TIGHT = {"solver.rel_tol": 1e-10, "solver.abs_tol": 1e-15}


def test_model_exchange_agrees_with_co_simulation_without_impacts():
    sets, period = kahraman_singh(dict(zeta=0.05, k1=0.2, omega=0.6, f_mean=0.5, f_alt=0.1))
    cs, me = both("beveloid_gear", 60 * period, period / 64, ["mesh.dte", "mesh.contact"],
                  sets, rtol_me=1e-9, cs_extra=TIGHT)
    assert np.all(cs["mesh.contact"] == 1), "no impacts in this case"
    assert len(me) == len(cs), "no events without impacts"
    assert worst(at_output_times(me, cs["time"]), cs, "mesh.dte") < 1e-5


def contact_changes(result):
    """(time, new contact state) at every output row where mesh.contact changes."""
    c = result["mesh.contact"]
    k = np.nonzero(np.diff(c))[0] + 1
    return result["time"][k], c[k]


@pytest.mark.parametrize("version", [2, 3])
def test_event_indicators_let_model_exchange_reproduce_the_impact_sequence(version):
    sets, period = kahraman_singh(dict(zeta=0.05, k1=0.2, omega=0.8, f_mean=0.1, f_alt=0.1))
    interval = period / 64
    cs, me = both("beveloid_gear", 60 * period, interval, ["mesh.dte", "mesh.contact"], sets,
                  rtol_me=1e-9, cs_extra=TIGHT, version=version)
    cs_times, cs_states = contact_changes(cs)
    assert len(cs_times) > 50, "the teeth separate and impact, many times"
    # fmpy records a row before and after each event: one event per located contact change.
    events = len(me) - len(np.unique(me["time"]))
    rows = at_output_times(me, cs["time"])
    me_times, me_states = contact_changes(rows)
    print(f"FMI {version}.0: {len(cs_times)} contact changes in CS, {events} state events "
          "located by CVode")
    assert events == len(cs_times)
    assert np.array_equal(me_states, cs_states)
    assert np.max(np.abs(me_times - cs_times)) <= interval * (1 + 1e-9)
    assert worst(rows, cs, "mesh.dte") < 1e-4


def test_drivetrain_fmus_in_model_exchange_agree_with_co_simulation():
    # The shaft: CS integrates its linear equations exactly over each step.
    names = ["flange_a.torque", "flange_b.speed", "shaft.twist"]
    sets = {"flange_a.speed": 150.0, "flange_b.torque": 1200.0, "shaft.initial_speed": 100.0}
    cs, me = both("flexible_shaft", 0.5, 1e-3, names, sets, rtol_me=1e-10)
    rows = at_output_times(me, cs["time"])
    for name in names:
        assert worst(rows, cs, name) < 1e-6, name
    # The propeller has no state: the same numbers.
    names = ["shaft.torque", "shaft.power"]
    cs, me = both("marine_propeller", 0.1, 1e-3, names, {}, rtol_me=1e-8)
    rows = at_output_times(me, cs["time"])
    for name in names:
        np.testing.assert_allclose(rows[name], cs[name], rtol=1e-12)
    # The motor saturating then settling: CS integrates in sub-steps of tau/20 and stops
    # integrating one sub-step before the limit, so the two differ by at most K_i e tau/20.
    sets = {"speed.setpoint": 200.0, "shaft.speed": 150.0}
    cs, me = both("drive_motor", 0.2, 1e-3, ["motor.torque"], sets, rtol_me=1e-9)
    rows = at_output_times(me, cs["time"])
    bound = 400.0 * 50.0 * 2e-3 / 20
    assert np.max(np.abs(rows["motor.torque"] - cs["motor.torque"])) <= 1.01 * bound
    assert rows["motor.torque"][-1] == pytest.approx(1200.0, abs=1e-6)
    assert len(me) > len(cs), "CVode located the saturation as a state event"


@pytest.mark.parametrize("stem", sorted(STATES))
def test_directional_derivatives_through_fmpy_match_central_differences(stem, tmp_path):
    """An independent importer's view of the partial derivatives: fmpy's FMU2Model loads the
    packed binary, and fmi2GetDirectionalDerivative of every Real output and state derivative
    with respect to every state and Real input, at the initial point, equals central differences
    of fmi2GetDerivatives and fmi2GetReal (scaled by the knowns' magnitudes, within 1e-6 of the
    row's largest entry)."""
    from ctypes import POINTER, c_double

    from fmpy import extract
    from fmpy.fmi2 import FMU2Model

    md = read_model_description(path(stem))
    real = lambda v: v.type == "Real"
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and real(v)]
    inputs = [v.valueReference for v in md.modelVariables if v.causality == "input" and real(v)]
    states = [d.variable.derivative.valueReference for d in md.derivatives]
    derivatives = [d.variable.valueReference for d in md.derivatives]
    unzipdir = extract(path(stem), unzipdir=str(tmp_path / stem))
    fmu = FMU2Model(
        guid=md.guid,
        unzipDirectory=unzipdir,
        modelIdentifier=md.modelExchange.modelIdentifier,
        instanceName="jacobian",
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    n = len(states)
    x0 = np.zeros(n)
    buffer = np.zeros(n)
    pointer = lambda a: a.ctypes.data_as(POINTER(c_double))
    if n:
        fmu.getContinuousStates(pointer(x0), n)
    u0 = np.array(fmu.getReal(inputs))
    nominals = [float(d.variable.derivative.nominal or 1.0) for d in md.derivatives]
    scale = nominals + [max(abs(u), 1.0) for u in u0]
    unknowns = outputs + derivatives

    def values():
        v = list(fmu.getReal(outputs))
        if n:
            fmu.getDerivatives(pointer(buffer), n)
            v += list(buffer)
        return np.array(v)

    def move(j, h):
        if j < n:
            x = x0.copy()
            x[j] += h
            fmu.setContinuousStates(pointer(x), n)
        else:
            fmu.setReal([inputs[j - n]], [u0[j - n] + h])

    knowns = states + inputs
    exact = np.array(
        [fmu.getDirectionalDerivative(unknowns, [k], [1.0]) for k in knowns]
    ).T  # rows: unknowns, columns: knowns
    numeric = np.zeros_like(exact)
    rounding = np.zeros_like(exact)
    for j in range(len(knowns)):
        h = 1e-4 * scale[j]
        move(j, h)
        plus = values()
        move(j, -h)
        minus = values()
        move(j, 0.0)
        numeric[:, j] = (plus - minus) / (2 * h)
        rounding[:, j] = 8 * np.finfo(float).eps * np.maximum(abs(plus), abs(minus)) / (2 * h)
    fmu.terminate()
    fmu.freeInstance()
    scaled = np.array(scale)
    row = np.max(np.abs(exact) * scaled, axis=1, keepdims=True)
    excess = np.maximum(np.abs(exact - numeric) - rounding, 0.0) * scaled
    err = np.where(row > 0, excess / np.where(row > 0, row, 1.0), excess)
    worst = np.unravel_index(np.argmax(err), err.shape)
    assert err[worst] < 1e-6, (
        f"{stem}: d {md.modelVariables[unknowns[worst[0]]].name} / "
        f"d {md.modelVariables[knowns[worst[1]]].name}: exact {exact[worst]}, "
        f"central {numeric[worst]}"
    )
