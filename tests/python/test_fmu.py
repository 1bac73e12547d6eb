"""End-to-end tests of out/beveloid_gear.fmu with fmpy (run by scripts/test-fmu.sh).

- fmpy's validate_fmu finds nothing;
- simulate_fmu with the default parameters, and with an input signal for drive.torque, agrees
  with the same experiment run by Simulation directly (examples/reference_run.rs);
- start values given to fmpy take effect (mesh.backlash0, pinion.teeth);
- the Kahraman-Singh limit run through the FMU matches a scipy solution of the single-DOF
  equation (as tests/dynamics_limits.rs does on the Rust side).
"""

import io
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parents[2]
FMU = Path(os.environ.get("BEVELOID_FMU", ROOT / "out" / "beveloid_gear.fmu"))
REFERENCE = Path(
    os.environ.get(
        "BEVELOID_REFERENCE_RUN", ROOT / "target" / "release" / "examples" / "reference_run"
    )
)
OUTPUTS = ["mesh.dte", "mesh.force", "mesh.stiffness", "mesh.contact", "pinion.theta",
           "pinion.x", "gear.speed", "gear.bearing_force_y", "mesh.phase"]


@pytest.fixture(scope="session")
def fmu():
    if not FMU.exists():
        pytest.fail(f"{FMU} is missing: run scripts/build-fmu.sh (or scripts/test-fmu.sh)")
    return str(FMU)


@pytest.fixture(scope="session")
def start_values(fmu):
    md = read_model_description(fmu)
    convert = {"Real": float, "Integer": int, "Boolean": lambda s: str(s).lower() in ("true", "1")}
    return {v.name: convert[v.type](v.start) for v in md.modelVariables if v.start is not None}


def default_inertias(sv):
    """The polar inertias J_p, J_g of the default pair's bodies from its geometry (the FMU's
    pinion.body_inertia, gear.body_inertia), written out: a disc of the reference radius
    m_n N / (2 cos beta) over the face width less the bore, J = m (r^2 + r_i^2) / 2."""
    out = []
    for g in ("pinion", "gear"):
        r = float(sv["mesh.normal_module"]) * int(sv[f"{g}.teeth"]) / (2 * math.cos(float(sv[f"{g}.helix_angle"])))
        bore = float(sv[f"{g}.bore_radius"])
        m = float(sv[f"{g}.density"]) * math.pi * (r * r - bore * bore) * float(sv["mesh.face_width"])
        out.append(0.5 * m * (r * r + bore * bore))
    return out


def reference_run(stop, interval, sets=None, input_table=None, tolerance=1e-7):
    """The same experiment with Simulation called directly, as a structured array."""
    if not REFERENCE.exists():
        subprocess.run(["cargo", "build", "--release", "--example", "reference_run"],
                       cwd=ROOT, check=True)
    args = [str(REFERENCE), "--stop", repr(stop), "--interval", repr(interval),
            "--tolerance", repr(tolerance)]
    for name, value in (sets or {}).items():
        args += ["--set", f"{name}={value!r}"]
    if input_table is not None:
        name, table = input_table
        args += ["--input", name + "=" + ",".join(f"{t!r}:{v!r}" for t, v in table)]
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    return np.genfromtxt(io.StringIO(out), delimiter=",", names=True, deletechars="")


def assert_agree(result, reference, names=OUTPUTS, rtol=1e-12):
    assert len(result) == len(reference)
    np.testing.assert_allclose(result["time"], reference["time"], rtol=1e-12, atol=0)
    for name in names:
        a, b = result[name].astype(float), reference[name]
        scale = max(np.max(np.abs(b)), 1e-300)
        np.testing.assert_allclose(a, b, rtol=0, atol=rtol * scale, err_msg=name)


def test_validate_fmu_reports_nothing(fmu):
    assert validate_fmu(fmu) == []


def test_default_run_matches_the_rust_reference(fmu):
    stop, interval = 5e-3, 5e-5
    result = simulate_fmu(fmu, stop_time=stop, output_interval=interval, output=OUTPUTS)
    assert_agree(result, reference_run(stop, interval))
    assert np.all(result["mesh.force"] > 0)
    assert set(np.unique(result["mesh.contact"])) <= {-1, 0, 1}


def test_input_signal_for_drive_torque_matches_the_rust_reference(fmu):
    stop, interval = 5e-3, 5e-5
    table = [(0.0, 800.0), (2e-3, 1200.0), (4e-3, 400.0), (5e-3, 400.0)]
    signal = np.array(table, dtype=[("time", np.float64), ("drive.torque", np.float64)])
    result = simulate_fmu(fmu, stop_time=stop, output_interval=interval, input=signal,
                          output=OUTPUTS + ["drive.torque"])
    reference = reference_run(stop, interval, input_table=("drive.torque", table))
    assert_agree(result, reference)
    # The input reached the model: the recorded torque follows the signal.
    np.testing.assert_allclose(result["drive.torque"][-1], 400.0)
    unforced = simulate_fmu(fmu, stop_time=stop, output_interval=interval, output=OUTPUTS)
    assert not np.allclose(result["mesh.force"], unforced["mesh.force"])


def test_start_values_take_effect(fmu, start_values):
    stop, interval = 2e-3, 5e-5
    base = simulate_fmu(fmu, stop_time=stop, output_interval=interval,
                        output=["mesh.backlash", "mesh.dte", "mesh.phase"])
    # b(t) = b0 + the roughness's share, which is the same in both runs.
    assert np.all(base["mesh.backlash"] >= start_values["mesh.backlash0"])
    sets = {"mesh.backlash0": 100e-6}
    wide = simulate_fmu(fmu, stop_time=stop, output_interval=interval, start_values=sets,
                        output=OUTPUTS + ["mesh.backlash"])
    extra = 100e-6 - start_values["mesh.backlash0"]
    np.testing.assert_allclose(wide["mesh.backlash"] - base["mesh.backlash"], extra, rtol=1e-9)
    # In contact on the drive flank the deflection grows with the backlash (delta = b + F/k).
    shift = np.mean(wide["mesh.dte"] - base["mesh.dte"])
    assert shift == pytest.approx(extra, rel=0.05)
    assert_agree(wide, reference_run(stop, interval, sets))

    teeth = simulate_fmu(fmu, stop_time=stop, output_interval=interval,
                         start_values={"pinion.teeth": 30}, output=["mesh.phase"])
    # The mesh phase advances N_p cycles per pinion revolution: 30/32 as fast.
    def cycles(r):
        return np.sum(np.mod(np.diff(r["mesh.phase"]), 1.0))
    assert cycles(teeth) / cycles(base) == pytest.approx(30 / 32, rel=1e-6)


def ks_rhs(zeta, k1, omega, f_mean, f_alt):
    """x'' + 2 zeta x' + (1 - k1 cos(omega tau)) g(x) = f_mean + f_alt omega^2 cos(omega tau)."""
    def rhs(tau, y):
        x, v = y
        g = x - 1.0 if x > 1.0 else (x + 1.0 if x < -1.0 else 0.0)
        c = math.cos(omega * tau)
        return [v, f_mean + f_alt * omega * omega * c - 2.0 * zeta * v - (1.0 - k1 * c) * g]
    return rhs


@pytest.mark.parametrize("case", [
    dict(zeta=0.05, k1=0.2, omega=0.6, f_mean=0.5, f_alt=0.1, separates=False),
    dict(zeta=0.05, k1=0.2, omega=0.8, f_mean=0.1, f_alt=0.1, separates=True),
])
def test_kahraman_singh_limit_matches_a_scipy_reference(fmu, start_values, case):
    b = 50e-6
    p = {k: start_values[k] for k in ["mesh.k_mean", "mesh.normal_module", "mesh.normal_pressure_angle"]}
    n_p, n_g = start_values["pinion.teeth"], start_values["gear.teeth"]
    rb = [p["mesh.normal_module"] * n / 2 * math.cos(p["mesh.normal_pressure_angle"])
          for n in (n_p, n_g)]
    j_p, j_g = default_inertias(start_values)
    m_e = 1.0 / (rb[0] ** 2 / j_p + rb[1] ** 2 / j_g)
    omega_n = math.sqrt(p["mesh.k_mean"] / m_e)
    force = case["f_mean"] * p["mesh.k_mean"] * b
    sets = {
        "pinion.helix_angle": 0.0, "gear.helix_angle": 0.0,
        "pinion.cone_angle": 0.0, "gear.cone_angle": 0.0,
        "model.friction": False, "model.roughness": False, "model.translational_dofs": False,
        "mesh.stiffness_model": 2, "drive.torque_fluctuation": 0.0,
        "mesh.backlash0": b, "mesh.k_amp1": case["k1"], "mesh.k_amp2": 0.0, "mesh.k_amp3": 0.0,
        "mesh.damping_ratio": case["zeta"], "mesh.ste_amplitude": case["f_alt"] * b,
        "mesh.ste_phase": math.pi / 2, "operating.speed": case["omega"] * omega_n / n_p,
        "drive.torque": force * rb[0], "load.torque": force * rb[1],
        "solver.rel_tol": 1e-10, "solver.abs_tol": 1e-15,
        # The default pair's bodies, given: the spur pair's own (from β = 0) would differ.
        "pinion.inertia": j_p, "gear.inertia": j_g,
    }
    periods, compare, per_period = 120, 20, 64
    period = 2 * math.pi / (case["omega"] * omega_n)
    stop = periods * period
    result = simulate_fmu(fmu, stop_time=stop, output_interval=period / per_period,
                          start_values=sets, relative_tolerance=1e-10,
                          output=["mesh.dte", "mesh.contact"])
    tau = result["time"] * omega_n
    x = result["mesh.dte"] / b
    sol = solve_ivp(ks_rhs(**{k: v for k, v in case.items() if k != "separates"}),
                    (0.0, tau[-1]), [x[0], 0.0], method="DOP853", rtol=1e-12, atol=1e-12,
                    t_eval=tau, max_step=2 * math.pi / case["omega"] / 200)
    assert sol.success
    last = tau >= tau[-1] - compare * 2 * math.pi / case["omega"] * (1 + 1e-9)
    amplitude = np.ptp(sol.y[0][last])
    worst = np.max(np.abs(x[last] - sol.y[0][last]))
    print(f"Kahraman-Singh: worst {worst:.3e}, amplitude {amplitude:.3e}")
    assert worst < 1e-4 * max(amplitude, 1.0), (worst, amplitude)
    separated = np.mean(result["mesh.contact"][last] == 0)
    assert (separated > 0.05) if case["separates"] else (separated == 0.0)
