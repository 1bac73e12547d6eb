"""rust-fmi's simulator `fmi-sim` 0.7.0 (a strict importer: its parser refuses any attribute it
does not know, such as `unit` on an FMI 3.0 variable) on every FMU, FMI 2.0 (out/*.fmu) and
FMI 3.0 (out/fmi3/*.fmu), Co-Simulation and Model Exchange. scripts/test-fmu.sh sets
BEVELOID_FMI_SIM to the binary scripts/fmi-sim.sh installs (pinned, under .tools/fmi-sim, on
the first run: 9.4 minutes of build on a shared 2-core VM); a pytest run without that variable
skips these tests, saying so.

Each run must exit with status 0 and write a CSV of time and exactly the FMU's outputs up to
the stop time, whose last row is what fmpy gets from the same FMU with the same start values:
- Co-Simulation (fmi-sim steps at its output interval): fmpy's Co-Simulation with that
  communication step, to round-off on every output;
- Model Exchange (fmi-sim integrates with forward Euler at its output interval): fmpy's
  Co-Simulation (the FMU's own integrator) within the error of Euler's first order at that step,
  on the outputs named per model (the gear pair over 2 ms at a 0.1 us step, where 1 us
  diverges: the mesh is stiff).
"""

import csv
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

ROOT = Path(__file__).resolve().parents[2]
FMU2_DIR = Path(os.environ.get("BEVELOID_FMU_DIR", ROOT / "out"))
FMU3_DIR = Path(os.environ.get("BEVELOID_FMU3_DIR", FMU2_DIR / "fmi3"))

# model: (start values, stop time, Co-Simulation step, Euler step, {output: relative tolerance
# of Model Exchange against Co-Simulation}).
CASES = {
    "beveloid_gear": ({}, 2e-3, 1e-5, 1e-7,
                      {"pinion.speed": 2e-5, "gear.speed": 2e-5, "mesh.force": 2e-3}),
    # A set-point step: the PI controller drives the torque to its limit.
    "drive_motor": ({"speed.setpoint": 300.0}, 1.0, 1e-4, 1e-4,
                    {"motor.torque": 5e-3, "motor.power": 5e-3, "motor.speed_error": 1e-6}),
    # A torque at flange b: the shaft twists to torque / stiffness.
    "flexible_shaft": ({"flange_b.torque": 500.0}, 1.0, 1e-4, 1e-4,
                       {"shaft.twist": 1e-6, "flange_a.torque": 1e-6, "flange_b.speed": 1e-6}),
    "marine_propeller": ({}, 1.0, 1e-4, 1e-4, {"shaft.torque": 1e-9, "shaft.power": 1e-9}),
}
MODELS = list(CASES)


def fmi_sim():
    exe = os.environ.get("BEVELOID_FMI_SIM")
    if not exe:
        pytest.skip("fmi-sim is not installed: scripts/fmi-sim.sh installs it (minutes), then "
                    "scripts/test-fmu.sh runs these")
    if not Path(exe).is_file():
        pytest.fail(f"BEVELOID_FMI_SIM={exe} is no file")
    return exe


def fmu(model, version):
    p = (FMU3_DIR if version == 3 else FMU2_DIR) / f"{model}.fmu"
    if not p.exists():
        pytest.fail(f"{p} is missing: run scripts/build-fmu.sh (or scripts/test-fmu.sh)")
    return str(p)


def run_fmi_sim(path, interface, start, stop, step, tmp_path):
    out = tmp_path / f"{interface}.csv"
    args = [fmi_sim(), "--model", path, "-o", str(out), interface, "-f", repr(stop),
            "--output-interval", repr(step)]
    for name, value in start.items():
        args += ["--init-values", f"{name}={value!r}"]
    p = subprocess.run(args, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, f"{args}: {p.stdout[-2000:]}{p.stderr[-2000:]}"
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(x) for x in r] for r in rows[1:]]


def reference(path, start, stop, step):
    r = simulate_fmu(path, fmi_type="CoSimulation", start_values=start, stop_time=stop,
                     step_size=step, output_interval=step)
    return r[-1]


@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("interface", ["co-simulation", "model-exchange"])
@pytest.mark.parametrize("model", MODELS)
def test_fmi_sim_runs_every_fmu(model, interface, version, tmp_path):
    path = fmu(model, version)
    start, stop, cs_step, euler_step, me_tolerances = CASES[model]
    step = cs_step if interface == "co-simulation" else euler_step
    header, rows = run_fmi_sim(path, interface, start, stop, step, tmp_path)
    outputs = [v.name for v in read_model_description(path).modelVariables
               if v.causality == "output"]
    assert header == ["time"] + outputs
    times = np.array([r[0] for r in rows])
    assert times[0] == 0.0 and np.all(np.diff(times) >= 0)
    assert times[-1] == pytest.approx(stop, rel=1e-12)
    last = dict(zip(header, rows[-1]))
    ref = reference(path, start, stop, cs_step)
    if interface == "co-simulation":
        for name in outputs:
            assert last[name] == pytest.approx(float(ref[name]), rel=1e-9, abs=1e-12), name
    else:
        for name, rel in me_tolerances.items():
            assert last[name] == pytest.approx(float(ref[name]), rel=rel), name
    # Something happened: the checked outputs are not all zero.
    assert any(abs(last[n]) > 0 for n in me_tolerances)
