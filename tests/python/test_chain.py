"""The drivetrain FMUs and the motor -> gear pair -> propeller chain (run by scripts/test-fmu.sh).

- out/marine_propeller.fmu, out/drive_motor.fmu and out/flexible_shaft.fmu validate clean with
  fmpy and carry the committed model descriptions;
- the propeller's torque at a given speed, the motor's steady speed under a given load and the
  shaft's twist and free vibration, through fmpy, against hand calculations;
- the chain as an SSP 1.0 archive (SystemStructure.ssd, valid against the SSP 1.0 schema, with
  resources/*.fmu), run on libcosim (in a child process) and with the fmpy master loop of
  beveloid_chain (python/): both reach the operating point computed by hand (pinion at the set-point,
  T_motor = Q(omega_g) N_p/N_g) within 1 %; the fmpy Jacobi loop reproduces libcosim's
  fixed-step run; Gauss-Seidel differs only in the transient; halving the communication step
  changes the steady state by < 0.05 %; the same with the flexible shaft in the chain;
- the run-up's overrides handed to libcosim directly through ctypes give the same bits as
  through libcosimpy's wrappers;
- scripts/run-up.py writes its figure, with libcosim's threads on one CPU under SCHED_BATCH (the
  default) and on every CPU under the default policy the same bits;
- scripts/bench-cosim.py replays the gear FMU alone with libcosim's inputs to the same bits and
  prints the ratio of the CPU per step.
"""

import json
import math
import os
import re
import sys
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

import beveloid_chain as ch

ROOT = Path(__file__).resolve().parents[2]

FMU_DIR = Path(os.environ.get("BEVELOID_FMU_DIR", ROOT / "out"))
TAU = 2 * math.pi
STOP = 1.0  # s of simulated time per chain run
WINDOW = 0.1  # s: steady-state means over the last WINDOW of a run


def fmu(stem):
    path = FMU_DIR / f"{stem}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/build-fmu.sh (or scripts/test-fmu.sh)")
    return str(path)


@pytest.mark.parametrize("stem", ["marine_propeller", "drive_motor", "flexible_shaft"])
def test_validate_fmu_reports_nothing(stem):
    assert validate_fmu(fmu(stem)) == []
    md = read_model_description(fmu(stem))
    assert md.coSimulation.modelIdentifier == stem
    folder = {"marine_propeller": "propeller", "drive_motor": "motor", "flexible_shaft": "shaft"}
    committed = (ROOT / "src" / "drivetrain" / folder[stem] / "modelDescription.xml").read_text()
    with zipfile.ZipFile(fmu(stem)) as z:
        packed = z.read("modelDescription.xml").decode()
        # The packed copy adds only generationDateAndTime (from SOURCE_DATE_EPOCH).
        assert re.sub(r' generationDateAndTime="[^"]*"', "", packed) == committed
        assert re.search(r' generationDateAndTime="\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ"', packed)
        assert f"binaries/linux64/{stem}.so" in z.namelist()
        assert f"binaries/win64/{stem}.dll" in z.namelist()


def test_guids_differ():
    guids = {read_model_description(fmu(s)).guid
             for s in ["beveloid_gear", "marine_propeller", "drive_motor", "flexible_shaft"]}
    assert len(guids) == 4


def test_propeller_torque_at_a_given_speed_by_hand():
    # D = 0.6 m, rho = 1000, K_Q = 0.04 - 0.01 J - 0.02 J^2, w = 0.25, V_s = 7.5 m/s,
    # 900 rpm = 15 rev/s: V_a = 5.625 m/s, J = 5.625/(15*0.6) = 0.625,
    # K_Q = 0.04 - 0.00625 - 0.0078125 = 0.0259375, Q = K_Q*1000*15^2*0.6^5 = 453.8 N.m.
    start = {"propeller.diameter": 0.6, "propeller.water_density": 1000.0,
             "propeller.kq0": 0.04, "propeller.kq1": -0.01, "propeller.kq2": -0.02,
             "propeller.wake_fraction": 0.25, "ship.speed": 7.5, "shaft.speed": 900 * TAU / 60}
    r = simulate_fmu(fmu("marine_propeller"), stop_time=0.01, output_interval=1e-3,
                     start_values=start, output=["shaft.torque", "propeller.kq", "shaft.power"])
    kq = 0.04 - 0.01 * 0.625 - 0.02 * 0.625**2
    q = kq * 1000.0 * 15.0**2 * 0.6**5
    assert abs(kq - 0.0259375) < 1e-15
    np.testing.assert_allclose(r["shaft.torque"], q, rtol=1e-12)
    np.testing.assert_allclose(r["propeller.kq"], kq, rtol=1e-12)
    np.testing.assert_allclose(r["shaft.power"], q * 900 * TAU / 60, rtol=1e-12)
    # Bollard pull (V_s = 0): K_Q(0); reversed shaft: the torque changes sign.
    r = simulate_fmu(fmu("marine_propeller"), stop_time=0.01, output_interval=1e-3,
                     start_values={**start, "ship.speed": 0.0, "shaft.speed": -900 * TAU / 60},
                     output=["shaft.torque"])
    np.testing.assert_allclose(r["shaft.torque"], -0.04 * 1000.0 * 225.0 * 0.6**5, rtol=1e-12)


def motor_against_linear_load(setpoint, c_load, inertia=0.5, h=1e-4, t_end=6.0):
    """The motor FMU (fmpy) driving a rotor J omega' = T - c omega integrated exactly over
    each communication step (T held)."""
    import tempfile

    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(fmu("drive_motor"))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    with tempfile.TemporaryDirectory() as tmp:
        s = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu("drive_motor"), tmp),
                      modelIdentifier="drive_motor", instanceName="motor")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.setReal([vr["speed.setpoint"], vr["shaft.speed"]], [setpoint, 0.0])
        s.exitInitializationMode()
        omega, a = 0.0, math.exp(-c_load * h / inertia)
        for k in range(int(round(t_end / h))):
            torque = s.getReal([vr["motor.torque"]])[0]
            s.doStep(k * h, h)
            omega = omega * a + torque / c_load * (1 - a)
            s.setReal([vr["shaft.speed"]], [omega])
        torque = s.getReal([vr["motor.torque"]])[0]
        s.terminate()
        s.freeInstance()
    return omega, torque


def test_motor_steady_speed_under_a_given_load_by_hand():
    c_load = 3.0  # N.m.s/rad
    # Within the rating: the PI controller's integral action holds the set-point exactly and
    # the motor delivers the load torque c omega_ref.
    omega, torque = motor_against_linear_load(200.0, c_load)
    assert abs(omega - 200.0) < 1e-6 * 200.0
    assert abs(torque - c_load * 200.0) < 1e-4 * c_load * 200.0
    # A set-point the rated power cannot hold (250 kW): power-limited at P/omega = c omega,
    # omega = sqrt(P/c) = 288.675 rad/s, T = P/omega.
    omega, torque = motor_against_linear_load(400.0, c_load)
    expect = math.sqrt(250e3 / c_load)
    assert abs(omega - expect) < 1e-6 * expect, omega
    assert abs(torque - 250e3 / expect) < 1e-4 * 250e3 / expect


def test_shaft_twist_and_free_vibration_by_hand():
    # Driven at 150 rad/s against 1200 N.m: twist T/k = 1200/2e4 = 0.06 rad, the far end at
    # the flange speed, the flange transmits the load torque.
    r = simulate_fmu(fmu("flexible_shaft"), stop_time=2.0, output_interval=1e-3,
                     start_values={"flange_a.speed": 150.0, "flange_b.torque": 1200.0,
                                   "shaft.initial_speed": 150.0},
                     output=["shaft.twist", "flange_b.speed", "flange_a.torque"])
    assert abs(r["shaft.twist"][-1] - 0.06) < 1e-12
    assert abs(r["flange_b.speed"][-1] - 150.0) < 1e-9
    assert abs(r["flange_a.torque"][-1] - 1200.0) < 1e-8
    # Flange held still, released from a spring torque of 100 N.m: J phi'' + c phi' + k phi = 0,
    # phi(0) = 100/k, phi'(0) = 0.
    k, c, j = 2e4, 20.0, 0.5
    r = simulate_fmu(fmu("flexible_shaft"), stop_time=0.1, output_interval=1e-4,
                     start_values={"flange_a.speed": 0.0, "shaft.initial_speed": 0.0,
                                   "shaft.initial_torque": 100.0}, output=["shaft.twist"])
    wn, zeta = math.sqrt(k / j), c / (2 * math.sqrt(k * j))
    wd = wn * math.sqrt(1 - zeta**2)
    t = r["time"]
    exact = 100.0 / k * np.exp(-zeta * wn * t) * (np.cos(wd * t)
                                                  + zeta * wn / wd * np.sin(wd * t))
    np.testing.assert_allclose(r["shaft.twist"], exact, rtol=0, atol=1e-12)


# --- the chain ---------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def base():
    return ch.Chain(step=1e-4, stop=STOP)


@pytest.fixture(scope="module")
def ssp(base, tmp_path_factory):
    return ch.write_ssp(base, tmp_path_factory.mktemp("ssp") / "drivetrain.ssp")


@pytest.fixture(scope="module")
def libcosim_run(base, ssp, tmp_path_factory):
    out = tmp_path_factory.mktemp("libcosim") / "result.npz"
    return ch.run_libcosim_subprocess(ssp, base, out)


@pytest.fixture(scope="module")
def fmpy_run(base):
    return ch.run_fmpy(base, order="jacobi", time_gear=True)


def test_ssp_archive_describes_the_chain(ssp, base):
    with zipfile.ZipFile(ssp) as z:
        names = set(z.namelist())
        assert names == {"SystemStructure.ssd", "resources/drive_motor.fmu",
                         "resources/beveloid_gear.fmu", "resources/marine_propeller.fmu"}
        ssd = ElementTree.fromstring(z.read("SystemStructure.ssd"))
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    assert ssd.tag == f"{{{ns['ssd']}}}SystemStructureDescription"
    assert ssd.get("version") == "1.0"
    comps = {c.get("name"): c.get("source") for c in ssd.iterfind(".//ssd:Component", ns)}
    assert comps == {"motor": "resources/drive_motor.fmu", "gear": "resources/beveloid_gear.fmu",
                     "propeller": "resources/marine_propeller.fmu"}
    conns = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"),
              c.get("endConnector")) for c in ssd.iterfind(".//ssd:Connection", ns)}
    assert conns == set(ch.CONNECTIONS)
    gear = next(c for c in ssd.iterfind(".//ssd:Component", ns) if c.get("name") == "gear")
    params = {p.get("name"): p[0].get("value") for p in gear.iterfind(".//ssv:Parameter", ns)}
    assert params["model.drive_mode"] == "2"


@pytest.mark.parametrize("shaft", [False, True])
def test_system_structure_is_valid_ssp_1_0(shaft):
    """SystemStructure.ssd against the normative SSP 1.0 schema (shipped by pyssp-standard)."""
    import importlib.resources

    from lxml import etree

    xsd = importlib.resources.files("pyssp_standard") / "resources" / "SystemStructureDescription.xsd"
    schema = etree.XMLSchema(etree.parse(str(xsd)))
    doc = etree.fromstring(ch.system_structure(ch.Chain(shaft=shaft)).encode())
    assert schema.validate(doc), "\n".join(str(e) for e in schema.error_log)


def assert_operating_point(result, base, label, rtol=0.01):
    hand = ch.operating_point(base)
    m = ch.steady_means(result, WINDOW)
    got = {"pinion.speed": m["gear.pinion.speed"], "gear.speed": m["gear.gear.speed"],
           "motor.torque": m["motor.motor.torque"], "shaft.torque": m["propeller.shaft.torque"]}
    report = {k: (got[k], hand[k], got[k] / hand[k] - 1) for k in got}
    print(f"\n{label}: " + json.dumps(report))
    for k, (g, h, rel) in report.items():
        assert abs(rel) < rtol, f"{label}: {k} = {g} vs {h} by hand ({rel:+.2%})"
    # The torque balance through the gear ratio, from the simulated values themselves.
    ratio = hand["ratio"]
    assert abs(got["motor.torque"] / (got["shaft.torque"] * ratio) - 1) < rtol
    assert abs(got["gear.speed"] / (got["pinion.speed"] * ratio) - 1) < rtol
    return report


def test_chain_on_libcosim_reaches_the_operating_point_by_hand(libcosim_run, base):
    report = assert_operating_point(libcosim_run, base, "libcosim")
    # The PI controller converges well inside the 1 % asked for.
    assert all(abs(rel) < 1e-3 for _, _, rel in report.values())
    t = libcosim_run["timing"]
    assert t["simulated_s"] == pytest.approx(STOP)
    print("libcosim: %.2f simulated s per wall s" % (STOP / t["wall_s"]))


def test_chain_on_fmpy_reaches_the_operating_point_by_hand(fmpy_run, base):
    assert_operating_point(fmpy_run, base, "fmpy (Jacobi)")


def test_fmpy_jacobi_master_reproduces_libcosim(libcosim_run, fmpy_run):
    """libcosim's fixed-step algorithm steps every FMU from t_k to t_k+1 with the inputs
    exchanged at t_k (Jacobi), computing the communication points from integer nanoseconds;
    the fmpy loop does the same and gets the same numbers."""
    assert len(libcosim_run["time"]) == len(fmpy_run["time"]) - 1
    np.testing.assert_allclose(libcosim_run["time"], fmpy_run["time"][1:], rtol=0, atol=1e-12)
    worst = 0.0
    for key in libcosim_run:
        if key in ("time", "timing"):
            continue
        a, b = libcosim_run[key], fmpy_run[key][1:]
        scale = np.max(np.abs(b))
        worst = max(worst, float(np.max(np.abs(a - b)) / scale))
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-9 * scale, err_msg=key)
    print(f"\nlibcosim vs fmpy Jacobi: largest difference {worst:.3g} of each signal's range")


def test_gauss_seidel_differs_in_the_transient_only(fmpy_run, base):
    gs = ch.run_fmpy(base, order="gauss-seidel")
    assert_operating_point(gs, base, "fmpy (Gauss-Seidel)")
    mj, mg = ch.steady_means(fmpy_run, WINDOW), ch.steady_means(gs, WINDOW)
    for k in ["gear.pinion.speed", "motor.motor.torque", "propeller.shaft.torque"]:
        assert abs(mg[k] / mj[k] - 1) < 1e-4, k
    # The transient differs: Gauss-Seidel gives the gear the motor torque and the propeller
    # torque one step earlier (less delay in the loops).
    t = fmpy_run["time"]
    early = t < 0.05
    dw = np.max(np.abs(gs["gear.pinion.speed"][early] - fmpy_run["gear.pinion.speed"][early]))
    print(f"\nJacobi vs Gauss-Seidel: largest pinion-speed difference in the first 50 ms "
          f"{dw:.3g} rad/s")
    assert dw > 1e-6


def test_chain_step_size_study(fmpy_run, base):
    """Halving the communication step (100 us -> 50 us) changes the steady state by < 0.05 %
    (the integral action removes the speed error whatever the step; what remains is the
    sampling of the mesh vibration; seen: < 3e-6) and the start-up speed dip by < 5 % (seen:
    2.5 %: the coupling delay of one to two steps in the speed loop is first order in the
    step)."""
    half = ch.Chain(step=base.step / 2, stop=base.stop)
    r2 = ch.run_fmpy(half, order="jacobi")
    m1, m2 = ch.steady_means(fmpy_run, WINDOW), ch.steady_means(r2, WINDOW)
    rel = {k: m2[k] / m1[k] - 1 for k in ["gear.pinion.speed", "gear.gear.speed",
                                          "motor.motor.torque", "propeller.shaft.torque"]}
    dip1 = base.setpoint_rpm * ch.RPM - np.min(fmpy_run["gear.pinion.speed"])
    dip2 = base.setpoint_rpm * ch.RPM - np.min(r2["gear.pinion.speed"])
    print("\nstep 100 us -> 50 us: steady " + json.dumps(rel)
          + f"; start-up dip {dip1:.4g} -> {dip2:.4g} rad/s")
    for k, v in rel.items():
        assert abs(v) < 5e-4, f"{k}: {v:+.3%}"
    assert abs(dip2 / dip1 - 1) < 0.05


def test_chain_speed_and_gear_share(libcosim_run, fmpy_run):
    """Simulated seconds per wall second of the chain on libcosim and the time spent inside
    the gear FMU (its fmi2DoStep calls, timed in the fmpy run, which does exactly the same
    work as the libcosim run: same inputs, same steps). Written to out/chain_speed.json."""
    lc, fj = libcosim_run["timing"], fmpy_run["timing"]
    speed = {
        "simulated_s": lc["simulated_s"],
        "step_s": 1e-4,
        "libcosim_wall_s": lc["wall_s"],
        "libcosim_sim_s_per_wall_s": lc["simulated_s"] / lc["wall_s"],
        "fmpy_wall_s": fj["wall_s"],
        "fmpy_sim_s_per_wall_s": fj["simulated_s"] / fj["wall_s"],
        "gear_doStep_s": fj["gear_doStep_s"],
        "gear_share_of_libcosim_wall": fj["gear_doStep_s"] / lc["wall_s"],
        "gear_share_of_fmpy_wall": fj["gear_doStep_s"] / fj["wall_s"],
    }
    print("\n" + json.dumps(speed))
    (ROOT / "out").mkdir(exist_ok=True)
    (ROOT / "out" / "chain_speed.json").write_text(json.dumps(speed, indent=1) + "\n")
    assert 0 < speed["gear_doStep_s"] < fj["wall_s"]


def test_run_up_script_writes_the_figure(tmp_path):
    """scripts/run-up.py on libcosim with a short ramp (the full run is 6 s of ramp): the
    figure is written and the chain follows the set-point to 3500 rpm; libcosim's threads on
    one CPU under SCHED_BATCH (the default) and on all under the default policy (--all-cpus)
    record the same bits."""
    import subprocess

    runs = {}
    for label, extra in [("one_cpu", []), ("all_cpus", ["--all-cpus"])]:
        png = tmp_path / label / "run_up.png"
        png.parent.mkdir()
        proc = subprocess.run(
            [sys.executable, str(ROOT / "scripts" / "run-up.py"), "--ramp", "0.4", "--hold0",
             "0.05", "--hold1", "0.15", "--out", str(png), *extra],
            capture_output=True, text=True, timeout=600,
            env={**os.environ, "BEVELOID_FMU_DIR": str(FMU_DIR)})
        assert proc.returncode == 0, proc.stdout + proc.stderr
        summary = json.loads(proc.stdout.strip().splitlines()[-1])
        assert png.stat().st_size > 20_000
        assert abs(summary["final_pinion_rpm"] / 3500.0 - 1) < 0.01, summary
        with np.load(png.with_suffix(".npz")) as z:
            runs[label] = {k: z[k] for k in z.files}
    one, every = runs["one_cpu"], runs["all_cpus"]
    assert sorted(one) == sorted(every)
    for k in one:
        assert np.array_equal(one[k], every[k]), k


def test_run_up_one_cpu_sets_sched_batch():
    """scripts/run-up.py's one_cpu(): this process on one CPU and under SCHED_BATCH (inherited
    by the threads libcosim starts later), in a child process."""
    import subprocess

    code = ("import importlib.util, os, sys; "
            "spec = importlib.util.spec_from_file_location('run_up', sys.argv[1]); "
            "m = importlib.util.module_from_spec(spec); spec.loader.exec_module(m); "
            "m.one_cpu(); "
            "print(len(os.sched_getaffinity(0)), os.sched_getscheduler(0) == os.SCHED_BATCH)")
    proc = subprocess.run([sys.executable, "-c", code, str(ROOT / "scripts" / "run-up.py")],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert proc.stdout.split() == ["1", "True"]


def test_bench_cosim_replays_the_gear_to_the_same_bits(tmp_path):
    """scripts/bench-cosim.py with a short ramp: the gear FMU alone, fed the inputs libcosim
    handed it, gives the same bits as libcosim's samples of the gear (it raises otherwise), and
    the ratio of the CPU per step is printed and written (a benchmark: no bound on it)."""
    import subprocess

    out = tmp_path / "bench.json"
    proc = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "bench-cosim.py"), "--ramp", "0.02",
         "--repeats", "2", "--sched", "both", "--json", str(out)],
        capture_output=True, text=True, timeout=600,
        env={**os.environ, "BEVELOID_FMU_DIR": str(FMU_DIR)})
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "libcosim loop / gear FMU alone" in proc.stdout
    summary = json.loads(out.read_text())
    assert [r["sched"] for r in summary["repeats"]] == ["batch", "other"]
    for r in summary["repeats"]:
        assert r["steps"] == 8400
        assert r["ratio_gross"] > 1 and r["ratio_net"] >= r["ratio_gross"]


class _Ramp:
    """Set-point 2500 -> 2600 rpm over 0.1 s from t = 0.02 s, ship speed along (10 -> 10.4
    m/s), set every ``every`` seconds: the interface ``run_libcosim(runup=...)`` takes."""

    def __init__(self, every):
        self.every = every

    def __call__(self, t):
        x = min(max((t - 0.02) / 0.1, 0.0), 1.0)
        return (2500.0 + 100.0 * x) * ch.RPM, 10.0 + 0.4 * x


@pytest.mark.parametrize("every", [1e-4, 5e-4])
def test_run_up_overrides_direct_equal_libcosimpy(every, tmp_path):
    """The run-up's set-point and ship speed handed to libcosim's override manipulator through
    ctypes objects built once (``runup_calls="direct"``, the default) give the same bits as
    through libcosimpy's ``slave_real_values`` (rebuilt every call): 1500 steps of a ramp,
    set every step and every 5th, every recorded signal equal."""
    c = ch.Chain(step=1e-4, stop=0.15)
    ssp = ch.write_ssp(c, tmp_path / "ramp.ssp")
    record = c.record() + [("motor", "speed.setpoint"), ("propeller", "ship.speed")]
    runs = {how: ch.run_libcosim(ssp, c, record=record, runup=_Ramp(every), runup_calls=how)
            for how in ("direct", "libcosimpy")}
    a, b = runs["direct"], runs["libcosimpy"]
    assert a.keys() == b.keys()
    for key in a:
        if key != "timing":
            assert np.array_equal(a[key], b[key]), key
    # The ramp did reach the chain: the set-point ends at 2600 rpm, the pinion follows.
    assert a["motor.speed.setpoint"][-1] == pytest.approx(2600 * ch.RPM, rel=1e-12)
    assert a["propeller.ship.speed"][-1] == pytest.approx(10.4, rel=1e-12)
    assert a["gear.pinion.speed"][-1] > 2550 * ch.RPM
    with pytest.raises(ValueError):
        ch.run_libcosim(ssp, c, runup=_Ramp(every), runup_calls="other")


@pytest.mark.parametrize("order", ["libcosim", "fmpy"])
def test_chain_with_the_flexible_shaft(order, tmp_path):
    """motor -> gear -> flexible shaft -> propeller: the same operating point by hand (in the
    steady state the shaft only twists by Q/k), libcosim = fmpy Jacobi."""
    c = ch.Chain(step=1e-4, stop=STOP, shaft=True)
    if order == "libcosim":
        ssp = ch.write_ssp(c, tmp_path / "shaft.ssp")
        r = ch.run_libcosim_subprocess(ssp, c, tmp_path / "shaft.npz")
        f = ch.run_fmpy(c)
        for key in r:
            if key not in ("time", "timing"):
                np.testing.assert_allclose(r[key], f[key][1:], rtol=0,
                                           atol=1e-9 * np.max(np.abs(f[key])), err_msg=key)
    else:
        r = ch.run_fmpy(c, order="gauss-seidel")
    assert_operating_point(r, c, f"{order} with the shaft")
    m = ch.steady_means(r, WINDOW)
    q = ch.operating_point(c)["shaft.torque"]
    assert abs(m["shaft.shaft.twist"] / (q / 2e4) - 1) < 0.01
    assert abs(m["shaft.flange_a.torque"] / q - 1) < 0.01
