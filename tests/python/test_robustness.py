"""The FMU under fmpy when things go wrong (run by scripts/test-fmu.sh).

- a clean run with validate=True and fmpy's own FMI call logger: the expected call sequence,
  every call OK;
- one negative test per bad input given as a start value (or experiment setting): fmpy's run
  fails, and the FMU's logger reported an fmi2Error naming the function, the variable, the value
  and the allowed range;
- a diverging run: fmi2DoStep returns fmi2Discard with fmi2Terminated = true, so fmpy records the
  last successful time and ends cleanly (no retry loop);
- a step too long for the per-call budget: fmi2Discard with fmi2Terminated = false (retry
  shorter after a rollback); fmpy retries without a rollback and the FMU refuses that with
  fmi2Error, so the run ends there instead of looping.
"""

import math
import os
from pathlib import Path

import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException

ROOT = Path(__file__).resolve().parents[2]
FMU = Path(os.environ.get("BEVELOID_FMU", ROOT / "out" / "beveloid_gear.fmu"))
CHEAP = {"mesh.stiffness_model": 2, "model.roughness": False, "model.friction": False}
ERROR, DISCARD = 3, 2


@pytest.fixture(scope="module")
def fmu():
    if not FMU.exists():
        pytest.fail(f"{FMU} is missing: run scripts/build-fmu.sh (or scripts/test-fmu.sh)")
    return str(FMU)


class Capture:
    """The FMU's log messages (fmpy `logger=`) and fmpy's FMI call log (`fmi_call_logger=`)."""

    def __init__(self):
        self.messages, self.calls = [], []

    def logger(self, component, instance_name, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))

    def has(self, status, category, *parts):
        return any(s == status and c == category and all(p in m for p in parts)
                   for s, c, m in self.messages)


def run(fmu, capture, **kwargs):
    kwargs.setdefault("stop_time", 1e-3)
    kwargs.setdefault("output_interval", 1e-4)
    return simulate_fmu(fmu, validate=True, logger=capture.logger,
                        fmi_call_logger=capture.calls.append, **kwargs)


def test_clean_run_with_validation_and_fmi_call_logger(fmu):
    cap = Capture()
    result = run(fmu, cap, output=["mesh.force", "mesh.dte"])
    assert len(result) == 11 and result["time"][-1] == pytest.approx(1e-3)
    names = [c.split("(")[0] for c in cap.calls]
    assert names[:2] == ["fmi2Instantiate", "fmi2SetupExperiment"]
    assert names.index("fmi2EnterInitializationMode") < names.index("fmi2ExitInitializationMode")
    assert names.count("fmi2DoStep") == 10
    assert names[-2:] == ["fmi2Terminate", "fmi2FreeInstance"]
    assert "stopTimeDefined=1, stopTime=0.001" in cap.calls[1]
    for call in cap.calls[1:-1]:
        assert call.endswith("-> OK"), call
    assert not [m for m in cap.messages if m[0] >= DISCARD]


BAD_INPUTS = [
    ({"pinion.Ra": math.nan}, "fmi2SetReal: pinion.Ra = NaN: must be finite, allowed [0.00000001, 0.00005] m"),
    ({"gear.Ra": 0.0}, "fmi2SetReal: gear.Ra = 0: out of range, allowed [0.00000001, 0.00005] m"),
    ({"pinion.Ra": -2e-7}, "pinion.Ra = -0.0000002: out of range"),
    ({"pinion.teeth": 3}, "fmi2SetInteger: pinion.teeth = 3: out of range, allowed [5, 500]"),
    ({"surface.calibrate_from_ra": False, "pinion.fractal_dimension": 2.5},
     "fmi2SetReal: pinion.fractal_dimension = 2.5: out of range, allowed (1, 2)"),
    ({"gear.fractal_dimension": 1.0}, "gear.fractal_dimension = 1: out of range, allowed (1, 2)"),
    ({"pinion.support_stiffness_x": -5e8},
     "fmi2SetReal: pinion.support_stiffness_x = -500000000: out of range, allowed [0, 10000000000000]"),
    ({"gear.support_damping_y": -1.0}, "gear.support_damping_y = -1: out of range, allowed [0, 1000000000]"),
    ({"mesh.damping_ratio": math.inf}, "mesh.damping_ratio = inf: must be finite, allowed [0, 1]"),
    ({"solver.rel_tol": 0.0}, "fmi2SetReal: solver.rel_tol = 0: out of range, allowed (0, 1)"),
    ({"solver.abs_tol": -1e-11}, "solver.abs_tol = -0.00000000001: out of range, allowed (0, 1]"),
    ({"drive.torque": math.nan}, "fmi2SetReal: drive.torque = NaN: must be finite, allowed [-10000000, 10000000]"),
    ({"mesh.stiffness_model": 3}, "mesh.stiffness_model = 3: out of range, allowed [1, 2]"),
    # In range one by one, but no gear pair: refused when the model is built.
    ({"pinion.teeth": 12},
     "fmi2ExitInitializationMode: the parameters do not give a valid model: pinion.profile_shift"),
    ({**CHEAP, "mesh.k_amp1": 0.7, "mesh.k_amp2": 0.4},
     "fmi2ExitInitializationMode: the parameters do not give a valid model: mesh.k_amp1 + mesh.k_amp2"),
]


@pytest.mark.parametrize("start_values,message", BAD_INPUTS,
                         ids=[",".join(s) for s, _ in BAD_INPUTS])
def test_bad_input_is_refused_with_the_fmus_message(fmu, start_values, message):
    cap = Capture()
    with pytest.raises(FMICallException) as raised:
        run(fmu, cap, start_values=start_values)
    assert raised.value.status == ERROR
    assert cap.has(ERROR, "logStatusError", message), cap.messages


def test_bad_tolerance_is_refused_with_the_fmus_message(fmu):
    cap = Capture()
    with pytest.raises(FMICallException):
        run(fmu, cap, relative_tolerance=2.0)
    assert cap.has(ERROR, "logStatusError", "fmi2SetupExperiment: tolerance = 2 rejected",
                   "solver.rel_tol = 2: out of range, allowed (0, 1)"), cap.messages


def test_diverging_run_ends_cleanly_at_the_last_successful_time(fmu):
    cap = Capture()
    result = run(fmu, cap, start_values={**CHEAP, "drive.torque": 1e7}, stop_time=1e-2,
                 output_interval=1e-3, output=["mesh.force"])
    steps = [c for c in cap.calls if c.startswith("fmi2DoStep(")]
    assert len(steps) == 1 and steps[0].endswith("-> DISCARD"), steps
    assert any(c.startswith("fmi2GetBooleanStatus(") for c in cap.calls)
    assert cap.calls[-2:][0].startswith("fmi2Terminate")
    assert 0 < result["time"][-1] < 1e-3
    assert cap.has(DISCARD, "logStatusDiscard", "fmi2DoStep: ", "state diverged",
                   "fmi2Terminated is now true"), cap.messages


def test_step_over_the_budget_is_a_retryable_discard_and_fmpy_stops(fmu):
    cap = Capture()
    with pytest.raises(FMICallException) as raised:
        run(fmu, cap, start_values=CHEAP, stop_time=2e6, output_interval=1e6)
    assert raised.value.status == ERROR
    steps = [c for c in cap.calls if c.startswith("fmi2DoStep(")]
    assert [s.rsplit("-> ", 1)[1] for s in steps] == ["DISCARD", "ERROR"], steps
    assert cap.has(DISCARD, "logStatusDiscard", "too many solver steps",
                   "fmi2Terminated stays false"), cap.messages
    assert cap.has(ERROR, "logStatusError", "fmi2DoStep: illegal call sequence",
                   "not allowed in state stepFailed"), cap.messages
