"""The two-stage marine gearbox chain and the SSP archives on a second engine (run by
scripts/test-fmu.sh):

    motor -> gear1 (31/73) -> shaft1 (massless coupling) -> gear2 (23/53) -> shaft2 -> propeller

two instances of beveloid_gear.fmu with their own teeth, helix and cone angles, module and face
width, and two of flexible_shaft.fmu (shaft.driven_end = 2 between the pairs, 1 before the
propeller), as one SSP 1.0 archive (``ssp --stages 2``):

- the archive: six components, every component's parameter set under the one name
  ``PARAMETER_SET``, valid against the SSP 1.0 schema;
- libcosim, the fmpy Jacobi loop and Ecos (ecospy) run it; libcosim and fmpy give the same
  bits, Ecos the same states to rounding;
- the steady state against the hand calculation through both ratios (``operating_point``), and
  with friction on, the loss of each stage against Ohlendorf's tooth loss factor;
- the one-stage archive on Ecos reaches the same steady state as on libcosim, which an archive
  with one parameter-set name per component (the form before issue 29) does not;
- halving the communication step leaves the steady state alone;
- scripts/run-up.py --stages 2 writes the run-up figure of both meshes' orders.
"""

import json
import math
import os
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import numpy as np
import pytest

import beveloid_chain as ch

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("BEVELOID_FMU_DIR", ROOT / "out"))
STOP = 1.0  # s simulated per run
WINDOW = 0.2  # s: steady-state means over the last WINDOW of a run
NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
      "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}

# The steady state by hand through both ratios (operating_point) neglects, for the lossless
# cheap gear model (harmonic stiffness, no friction, no roughness: the mesh transmits the torque
# exactly through its ratio, and no bearing or windage loss is modelled):
# - the mean of the vibration over the averaging window: in the steady state it is forced by
#   the two meshes, the slower at the stage-2 mesh frequency 23 x 764 rpm / 60 = 293 Hz; a
#   ripple of amplitude A at angular frequency w averages to at most 2 A/(w T) over T = 0.2 s.
#   The largest is the stage-2 pinion's speed ripple, A = 0.29 rad/s = 3.6e-3 of its speed
#   (measured): <= 2e-5;
# - what is left of the start-up transient after 0.8 s (the PI speed loop's, measured < 1e-5).
# Hence 2e-4 on every speed, torque and twist; measured: <= 7e-6 (libcosim, fmpy, Ecos).
RTOL_LOSSLESS = 2e-4


def fmu(stem):
    path = FMU_DIR / f"{stem}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/build-fmu.sh (or scripts/test-fmu.sh)")
    return path


@pytest.fixture(scope="module")
def two():
    return ch.Chain(stages=2, stop=STOP)


@pytest.fixture(scope="module")
def two_ssp(two, tmp_path_factory):
    return ch.write_ssp(two, tmp_path_factory.mktemp("ssp") / "gearbox.ssp")


@pytest.fixture(scope="module")
def two_libcosim(two, two_ssp, tmp_path_factory):
    return ch.run_libcosim_subprocess(two_ssp, two, tmp_path_factory.mktemp("lc") / "r.npz")


@pytest.fixture(scope="module")
def two_fmpy(two):
    return ch.run_fmpy(two, order="jacobi")


@pytest.fixture(scope="module")
def two_ecos(two, two_ssp, tmp_path_factory):
    return ch.run_ecos_subprocess(two_ssp, two, tmp_path_factory.mktemp("ecos") / "r.npz")


def test_two_stage_archive_describes_the_gearbox(two_ssp):
    with zipfile.ZipFile(two_ssp) as z:
        names = set(z.namelist())
        ssd = ElementTree.fromstring(z.read("SystemStructure.ssd"))
    comps = {c.get("name"): c for c in ssd.iterfind(".//ssd:Component", NS)}
    assert list(comps) == ["motor", "gear1", "shaft1", "gear2", "shaft2", "propeller"]
    sources = {n: c.get("source") for n, c in comps.items()}
    assert sources["gear1"] == "resources/gear1/beveloid_gear.fmu"
    assert sources["gear2"] == "resources/gear2/beveloid_gear.fmu"
    assert sources["motor"] == "resources/drive_motor.fmu"
    assert set(sources.values()) | {"SystemStructure.ssd"} == names
    conns = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"),
              c.get("endConnector")) for c in ssd.iterfind(".//ssd:Connection", NS)}
    assert conns == set(ch.TWO_STAGE_CONNECTIONS)
    # One parameter-set name for every component.
    set_names = {p.get("name") for p in ssd.iterfind(".//ssv:ParameterSet", NS)}
    assert set_names == {ch.PARAMETER_SET}

    def params(comp):
        return {p.get("name"): p[0].get("value")
                for p in comps[comp].iterfind(".//ssv:Parameter", NS)}

    g1, g2 = params("gear1"), params("gear2")
    for name in ("pinion.teeth", "gear.teeth", "pinion.helix_angle", "gear.helix_angle",
                 "pinion.cone_angle", "gear.cone_angle", "mesh.normal_module"):
        assert g1[name] != g2[name], name
    assert g1["model.drive_mode"] == g2["model.drive_mode"] == "2"
    assert params("shaft1")["shaft.driven_end"] == "2"
    assert params("shaft2")["shaft.driven_end"] == "1"
    # An overall ratio of a marine reduction gearbox.
    hand = ch.operating_point(ch.Chain(stages=2))
    assert 4 < 1 / hand["ratio"] < 6


def test_two_stage_system_structure_is_valid_ssp_1_0(two):
    import importlib.resources

    from lxml import etree

    xsd = (importlib.resources.files("pyssp_standard") / "resources"
           / "SystemStructureDescription.xsd")
    schema = etree.XMLSchema(etree.parse(str(xsd)))
    doc = etree.fromstring(ch.system_structure(two).encode())
    assert schema.validate(doc), "\n".join(str(e) for e in schema.error_log)


def test_every_stage_parameter_set_is_admissible():
    """The FMU validates its geometry (undercut, pointed tip, contact ratio, base pitches) at
    initialization: both stages' sets, with the full mesh model, pass."""
    from fmpy import simulate_fmu

    for stage in (ch.GEAR_STAGE1, ch.GEAR_STAGE2):
        r = simulate_fmu(str(fmu("beveloid_gear")), stop_time=1e-3, output_interval=1e-4,
                         start_values={**stage, "drive.torque": 0.0, "load.torque": 0.0},
                         output=["pinion.body_inertia", "mesh.stiffness"])
        assert np.all(r["mesh.stiffness"] > 0)


def steady(result, chain):
    m = ch.steady_means(result, WINDOW)
    hand = ch.operating_point(chain)
    return {series: (m[series], hand[k], m[series] / hand[k] - 1)
            for series, k in ch.checked_quantities(chain)}


def assert_lossless_steady_state(result, chain, label):
    report = steady(result, chain)
    print(f"\n{label}: " + json.dumps({k: f"{v[2]:+.2e}" for k, v in report.items()}))
    for k, (got, hand, rel) in report.items():
        assert abs(rel) < RTOL_LOSSLESS, f"{label}: {k} = {got} vs {hand} by hand ({rel:+.2e})"
    m = ch.steady_means(result, WINDOW)
    # The same through the ratios of the simulated values themselves: each pair's speeds and
    # torques, the shafts carry what the pairs pass on.
    hand = ch.operating_point(chain)
    r1, r2 = hand["ratio1"], hand["ratio2"]
    assert abs(m["gear1.gear.speed"] / (m["gear1.pinion.speed"] * r1) - 1) < RTOL_LOSSLESS
    assert abs(m["gear2.gear.speed"] / (m["gear2.pinion.speed"] * r2) - 1) < RTOL_LOSSLESS
    assert abs(m["motor.motor.torque"] / (m["shaft1.flange_a.torque"] * r1) - 1) < RTOL_LOSSLESS
    assert abs(m["shaft1.flange_a.torque"] / (m["shaft2.flange_a.torque"] * r2) - 1) \
        < RTOL_LOSSLESS


@pytest.mark.parametrize("engine", ["libcosim", "fmpy", "ecos"])
def test_two_stage_steady_state_by_hand(engine, two, two_libcosim, two_fmpy, two_ecos):
    """Pinion at the set-point (1800 rpm), the speeds through both ratios, T_motor = Q r1 r2,
    the intermediate shaft carrying Q r2 with the twist Q r2/k1, the propeller shaft Q with
    Q/k2 (docs/cosimulation.md, Two stages)."""
    result = {"libcosim": two_libcosim, "fmpy": two_fmpy, "ecos": two_ecos}[engine]
    assert_lossless_steady_state(result, two, engine)


def test_two_stage_libcosim_equals_fmpy_jacobi(two_libcosim, two_fmpy):
    """Six FMUs, two instances each of the gear pair and of the shaft in one process: the fmpy
    Jacobi loop and libcosim give the same numbers."""
    worst = 0.0
    for key in two_libcosim:
        if key in ("time", "timing"):
            continue
        a, b = two_libcosim[key], two_fmpy[key][1:]
        scale = np.max(np.abs(b))
        worst = max(worst, float(np.max(np.abs(a - b)) / scale))
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-9 * scale, err_msg=key)
    print(f"\nlibcosim vs fmpy Jacobi, two stages: largest difference {worst:.3g}")
    # The two pairs are different pairs: their meshes vibrate differently.
    assert not np.allclose(two_libcosim["gear1.mesh.dte"], two_libcosim["gear2.mesh.dte"])


def test_two_instances_of_one_library_are_independent(two, two_libcosim, two_fmpy, tmp_path):
    """The archive packs a copy of the FMU per component and fmpy extracts one per component,
    so each gear pair and each shaft has its own copy of its library. Here the two gear pairs
    (and the two shafts) are instances of one loaded library: fmpy with one extraction per FMU,
    and libcosim on an archive whose two gear components name one resources/beveloid_gear.fmu
    (and the shafts one resources/flexible_shaft.fmu). The numbers are the same bits: the
    instances share nothing."""
    shared = ch.run_fmpy(two, share_libraries=True)
    for key in two_fmpy:
        if key != "timing":
            assert np.array_equal(shared[key], two_fmpy[key]), key
    ssd = ch.system_structure(two)
    for comp, stem in (("gear1", "beveloid_gear"), ("gear2", "beveloid_gear"),
                       ("shaft1", "flexible_shaft"), ("shaft2", "flexible_shaft")):
        ssd = ssd.replace(f'source="resources/{comp}/{stem}.fmu"',
                          f'source="resources/{stem}.fmu"')
    one_file = tmp_path / "one_file.ssp"
    with zipfile.ZipFile(one_file, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd)
        for stem in ("drive_motor", "beveloid_gear", "flexible_shaft", "marine_propeller"):
            z.write(fmu(stem), f"resources/{stem}.fmu")
    assert set(ch.check_ssp(one_file).values()) == {
        f"resources/{s}.fmu" for s in ("drive_motor", "beveloid_gear", "flexible_shaft",
                                        "marine_propeller")}
    r = ch.run_libcosim_subprocess(one_file, two, tmp_path / "one_file.npz")
    for key in two_libcosim:
        if key not in ("time", "timing"):
            assert np.array_equal(r[key], two_libcosim[key]), key


# Outputs that follow an input at once (direct feedthrough): Ecos samples them after it has
# passed the new outputs on (its step: algorithm step, transfer, set inputs, get outputs),
# libcosim before; their samples differ by the change of one step, their steady means by
# < 1e-5. Everything else is a function of the FMUs' states.
FEEDTHROUGH = {"motor.motor.speed_error", "propeller.shaft.torque", "shaft1.flange_a.torque",
               "shaft2.flange_a.torque"}


def assert_ecos_equals_libcosim(ecos, libcosim, chain, label):
    """Ecos's fixed-step algorithm is Jacobi too, with time as a sum of doubles where libcosim
    counts integer nanoseconds: the states agree to rounding (seen: up to 2e-9 of each
    signal's range, in the mesh forces; 1e-8 asked), the feedthrough outputs in their steady
    means."""
    assert len(ecos["time"]) == len(libcosim["time"]) == chain.steps
    np.testing.assert_allclose(ecos["time"], libcosim["time"], rtol=0, atol=1e-12)
    worst = 0.0
    for key in libcosim:
        if key in ("time", "timing") or key in FEEDTHROUGH:
            continue
        a, b = libcosim[key], ecos[key]
        scale = np.max(np.abs(a))
        worst = max(worst, float(np.max(np.abs(a - b)) / scale))
        np.testing.assert_allclose(b, a, rtol=0, atol=1e-8 * scale, err_msg=key)
    ml, me = ch.steady_means(libcosim, WINDOW), ch.steady_means(ecos, WINDOW)
    for key in FEEDTHROUGH & set(libcosim):
        if key != "motor.motor.speed_error":
            assert abs(me[key] / ml[key] - 1) < 1e-5, key
    print(f"\n{label}: Ecos vs libcosim, states: largest difference {worst:.3g}")


def test_two_stage_ecos_equals_libcosim(two, two_ecos, two_libcosim):
    assert two_ecos["timing"]["parameter_set"] == ch.PARAMETER_SET
    assert_ecos_equals_libcosim(two_ecos, two_libcosim, two, "two stages")


def test_one_stage_archive_on_ecos_and_libcosim(tmp_path):
    """The one-stage archive on Ecos: the operating point by hand and libcosim's run. Written
    with one parameter-set name per component (as before issue 29), Ecos applies the one set it
    is given (the gear's) and runs the motor and propeller on their FMUs' defaults: another
    operating point (the issue's report: 500 rpm set-point, yet the gear's 2500 rpm)."""
    c = ch.Chain(stop=STOP)
    ssp = ch.write_ssp(c, tmp_path / "one.ssp")
    lc = ch.run_libcosim_subprocess(ssp, c, tmp_path / "lc.npz")
    ec = ch.run_ecos_subprocess(ssp, c, tmp_path / "ecos.npz")
    assert_ecos_equals_libcosim(ec, lc, c, "one stage")
    hand = ch.operating_point(c)
    m = ch.steady_means(ec, WINDOW)
    assert abs(m["gear.pinion.speed"] / hand["pinion.speed"] - 1) < 1e-3
    assert abs(m["motor.motor.torque"] / hand["motor.torque"] - 1) < 1e-3
    # The old form: a set per component, named after it.
    slow = ch.Chain(stop=0.3, setpoint_rpm=500.0)
    ssd = ch.system_structure(slow)
    for comp in slow.components():
        ssd = ssd.replace(f'name="{ch.PARAMETER_SET}"', f'name="{comp}"', 1)
    old = tmp_path / "old.ssp"
    with zipfile.ZipFile(ssp) as src, zipfile.ZipFile(old, "w") as z:
        for name in src.namelist():
            z.writestr(name, ssd if name == "SystemStructure.ssd" else src.read(name))
    from ecospy import EcosSimulation

    shared = ch.run_ecos(ch.write_ssp(slow, tmp_path / "slow.ssp"), slow)
    with ch.unpacked_ssp(old) as folder, EcosSimulation(step_size=slow.step,
                                                        ssp_path=folder) as sim:
        assert sim.init(parameter_set="gear")
        sim.step(slow.steps)
        old_pinion = sim.get_real("gear::pinion.speed")
        old_setpoint = sim.get_real("motor::speed.setpoint")
        sim.terminate()
    assert abs(shared["gear.pinion.speed"][-1] / (500 * ch.RPM) - 1) < 0.01
    assert abs(old_setpoint / (2500 * ch.RPM) - 1) < 1e-12  # the motor FMU's default
    assert abs(old_pinion / (500 * ch.RPM) - 1) > 0.5


def test_ecos_run_leaves_no_files_behind(tmp_path, monkeypatch):
    """Ecos unpacks an .ssp given as a file into the temporary folder and leaves it there (13 MB
    for this chain); run_ecos hands it an unpacked folder it removes itself. The temporary
    folder of this process (TMPDIR, read by Ecos and by Python) is empty after a run, and the
    run equals one from the archive file as Ecos unpacks it (the same bits)."""
    from ecospy import EcosSimulation

    c = ch.Chain(stop=0.01)
    ssp = ch.write_ssp(c, tmp_path / "one.ssp")
    temp = tmp_path / "temp"
    temp.mkdir()
    monkeypatch.setenv("TMPDIR", str(temp))
    monkeypatch.setattr(tempfile, "tempdir", None)
    r = ch.run_ecos(ssp, c)
    assert list(temp.iterdir()) == []
    with EcosSimulation(step_size=c.step, ssp_path=str(ssp)) as sim:
        assert sim.init(parameter_set=ch.PARAMETER_SET)
        sim.step(c.steps)
        speed = sim.get_real("gear::pinion.speed")
        sim.terminate()
    left = [p.name for p in temp.iterdir()]
    assert len(left) == 1 and left[0].startswith("ecos_ssp_"), left  # what run_ecos avoids
    assert r["gear.pinion.speed"][-1] == speed


def test_two_stage_friction_losses_by_hand(tmp_path):
    """With friction on (the cheap mesh otherwise), on libcosim: the speeds are still those of
    the ratios (the PI controller's integral action and the kinematics hold them), the
    propeller and its shaft still carry Q(omega); each stage now needs more torque at its
    pinion than its gear passes on through the ratio: T_p = T_g r/eta. By hand, the loss
    1 - eta = mu H_V with Ohlendorf's tooth loss factor H_V = pi (u + 1)/(z1 u cos beta_b)
    (1 - eps_a + eps_1^2 + eps_2^2) (ISO/TR 14179-2) at the mid-face section, with the mean
    friction coefficient mu the FMU reports. H_V assumes mu constant along the path of contact
    and the load shared evenly in double contact, and neglects the cone angle's variation of the
    profile along the face: it is an estimate, within a factor of about two (seen: the model's
    loss is 1.36 and 1.26 times the estimate, 0.16 % and 0.24 % per stage)."""
    c = ch.Chain(stages=2, stop=STOP, gear_params={"model.friction": True})
    rec = c.record() + [(g, "mesh.friction_coefficient") for g in c.gears()]
    ssp = ch.write_ssp(c, tmp_path / "friction.ssp")
    r = ch.run_libcosim(ssp, c, record=rec)
    m = ch.steady_means(r, WINDOW)
    hand = ch.operating_point(c)
    for series, k in ch.checked_quantities(c):
        if series.endswith("speed") or series in ("propeller.shaft.torque",
                                                  "shaft2.flange_a.torque"):
            assert abs(m[series] / hand[k] - 1) < RTOL_LOSSLESS, series
    q = m["shaft2.flange_a.torque"]
    t_p2 = m["shaft1.flange_a.torque"]
    losses = {"gear2": t_p2 / (q * hand["ratio2"]) - 1,
              "gear1": m["motor.motor.torque"] / (t_p2 * hand["ratio1"]) - 1}
    for g, stage in (("gear1", ch.GEAR_STAGE1), ("gear2", ch.GEAR_STAGE2)):
        mu = m[f"{g}.mesh.friction_coefficient"]
        estimate = mu * tooth_loss_factor(stage)
        print(f"\n{g}: loss {losses[g]:.4%}, mu {mu:.4f}, mu H_V {estimate:.4%}, "
              f"ratio {losses[g] / estimate:.3f}")
        assert 0.5 < losses[g] / estimate < 2.0, g


def tooth_loss_factor(stage: dict) -> float:
    """Ohlendorf's H_V of a helical pair at its mid-face section (no profile shift, addendum
    1 m_n, pressure angle 20 degrees: the FMU's defaults)."""
    z1, z2 = stage["pinion.teeth"], stage["gear.teeth"]
    mn, beta, an = stage["mesh.normal_module"], stage["pinion.helix_angle"], math.radians(20)
    at = math.atan(math.tan(an) / math.cos(beta))
    r1, r2 = mn * z1 / (2 * math.cos(beta)), mn * z2 / (2 * math.cos(beta))
    rb1, rb2 = r1 * math.cos(at), r2 * math.cos(at)
    pbt = 2 * math.pi * rb1 / z1
    e1 = (math.sqrt((r1 + mn) ** 2 - rb1 ** 2) - r1 * math.sin(at)) / pbt
    e2 = (math.sqrt((r2 + mn) ** 2 - rb2 ** 2) - r2 * math.sin(at)) / pbt
    beta_b = math.asin(math.sin(beta) * math.cos(an))
    u = z2 / z1
    return math.pi * (u + 1) / (z1 * u * math.cos(beta_b)) * (1 - (e1 + e2) + e1**2 + e2**2)


def test_tooth_loss_factor_by_hand():
    """H_V of a spur pair 20/40 (alpha 20 deg, m 1): contact ratios by hand."""
    at = math.radians(20)
    r1, r2 = 10.0, 20.0
    rb1, rb2 = r1 * math.cos(at), r2 * math.cos(at)
    pb = 2 * math.pi * rb1 / 20
    e1 = (math.sqrt(11.0**2 - rb1**2) - r1 * math.sin(at)) / pb
    e2 = (math.sqrt(21.0**2 - rb2**2) - r2 * math.sin(at)) / pb
    assert 1.5 < e1 + e2 < 1.7  # 1.60 for a 20/40 pair
    hv = math.pi * (2 + 1) / (20 * 2) * (1 - e1 - e2 + e1**2 + e2**2)
    stage = {"pinion.teeth": 20, "gear.teeth": 40, "mesh.normal_module": 1.0,
             "pinion.helix_angle": 0.0}
    assert tooth_loss_factor(stage) == pytest.approx(hv, rel=1e-12)


def test_two_stage_step_size_study(two, two_fmpy):
    """100 us -> 50 us: the steady state changes by < 2e-5 (seen: <= 1.3e-6; the integral
    action removes the speed error whatever the step, and the coupling between the stages, a
    mode near 90 Hz with omega h ~ 0.06 at 100 us, is well damped)."""
    half = ch.Chain(stages=2, stop=STOP, step=two.step / 2)
    r2 = ch.run_fmpy(half)
    m1, m2 = ch.steady_means(two_fmpy, WINDOW), ch.steady_means(r2, WINDOW)
    rel = {s: m2[s] / m1[s] - 1 for s, _ in ch.checked_quantities(two)}
    print("\nstep 100 us -> 50 us: " + json.dumps({k: f"{v:+.2e}" for k, v in rel.items()}))
    for k, v in rel.items():
        assert abs(v) < 2e-5, f"{k}: {v:+.2e}"


def test_run_up_of_both_meshes_writes_the_figure(tmp_path):
    """scripts/run-up.py --stages 2 with a short ramp, 1500 -> 1800 rpm in 0.3 s (the full run:
    300 -> 1800 rpm in 4 s, about 11 s): the figure of both meshes' orders is written and the
    chain follows the set-point."""
    png = tmp_path / "run_up_stages.png"
    proc = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "run-up.py"), "--stages", "2", "--rpm0", "1500",
         "--ramp", "0.3", "--hold0", "0.05", "--hold1", "0.25", "--out", str(png)],
        capture_output=True, text=True, timeout=600,
        env={**os.environ, "BEVELOID_FMU_DIR": str(FMU_DIR)})
    assert proc.returncode == 0, proc.stdout + proc.stderr
    summary = json.loads(proc.stdout.strip().splitlines()[-1])
    assert png.stat().st_size > 20_000
    assert abs(summary["final_pinion_rpm"] / 1800.0 - 1) < 0.01, summary
    with np.load(png.with_suffix(".npz")) as z:
        assert {"gear1.gear.bearing_force_y", "gear2.gear.bearing_force_y"} <= set(z.files)
    # Nothing half-written beside it.
    assert not list(tmp_path.glob(".*.part"))
