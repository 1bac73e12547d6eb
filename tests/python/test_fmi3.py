"""The FMI 3.0 FMUs out/fmi3/*.fmu (run by scripts/test-fmu.sh; `scripts/test-fmu.sh -k fmi3`
runs these alone).

- fmpy's validate_fmu finds nothing in any of them; each carries binaries/x86_64-linux and
  binaries/x86_64-windows, byte for byte the libraries of the FMI 2.0 FMU (one binary exports
  both function sets), binaries/aarch64-linux, binaries/x86_64-darwin and aarch64-darwin (the
  slices of the FMI 2.0 FMU's universal macOS library: test_macos.py), and the committed
  modelDescription3.xml;
- the aarch64-linux libraries need no glibc symbol above 2.17 and run for real: a C master
  (tests/c_master/fmi3_master.c) cross-built with zig runs each under qemu-user with Debian's
  aarch64 glibc, and gives the same bytes as the same master built for x86_64 on the x86_64
  library (the cases of test_platforms.py's Windows agreement);
- fmpy simulates the gear pair's cheap harmonic model through FMI 3.0 Co-Simulation, and the
  result is the FMI 2.0 Co-Simulation result to round-off (the same bits: one instance state
  machine under both); through FMI 3.0 Model Exchange (fmpy's CVode) it agrees with
  Co-Simulation within the tolerances asked;
- every drivetrain FMU simulates through FMI 3.0 Co-Simulation (equal to FMI 2.0) and Model
  Exchange;
- a hostile master through fmpy: a clean run with fmpy's call logger has the expected call
  sequence, every bad start value of test_robustness.py is refused with the FMU's message under
  its FMI 3.0 function name, a diverging run is fmi3Discard with terminateSimulation;
- libcosim (the pinned libcosimpy) does not load FMI 3.0 FMUs: recorded by a strict xfail, so a
  future pin that does is noticed.
"""

import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from test_platforms import GLIBC_LIBRARIES, WINDOWS_AGREEMENT, glibc_versions, master_args, \
    run_master
from test_robustness import BAD_INPUTS, CHEAP, Capture

ROOT = Path(__file__).resolve().parents[2]
FMU2_DIR = Path(os.environ.get("BEVELOID_FMU_DIR", ROOT / "out"))
FMU3_DIR = Path(os.environ.get("BEVELOID_FMU3_DIR", FMU2_DIR / "fmi3"))
MODELS = ["beveloid_gear", "marine_propeller", "drive_motor", "flexible_shaft"]
FOLDERS = {"beveloid_gear": "simulation", "marine_propeller": "drivetrain/propeller",
           "drive_motor": "drivetrain/motor", "flexible_shaft": "drivetrain/shaft"}
ERROR, DISCARD = 3, 2
GEAR_OUTPUTS = ["mesh.dte", "mesh.force", "mesh.contact", "pinion.speed", "gear.theta",
                "pinion.x", "mesh.stiffness"]


def path(model, version=3):
    p = (FMU3_DIR if version == 3 else FMU2_DIR) / f"{model}.fmu"
    if not p.exists():
        pytest.fail(f"{p} is missing: run scripts/build-fmu.sh (or scripts/test-fmu.sh)")
    return str(p)


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_validate_and_contents(model):
    assert validate_fmu(path(model)) == []
    md = read_model_description(path(model))
    assert md.fmiVersion == "3.0"
    assert md.coSimulation.modelIdentifier == model
    assert md.modelExchange.modelIdentifier == model
    assert md.instantiationToken == read_model_description(path(model, 2)).guid
    with zipfile.ZipFile(path(model)) as z3, zipfile.ZipFile(path(model, 2)) as z2:
        binaries = sorted(n for n in z3.namelist() if n.startswith("binaries/"))
        assert binaries == [f"binaries/aarch64-darwin/{model}.dylib",
                            f"binaries/aarch64-linux/{model}.so",
                            f"binaries/x86_64-darwin/{model}.dylib",
                            f"binaries/x86_64-linux/{model}.so",
                            f"binaries/x86_64-windows/{model}.dll"]
        assert z3.read(f"binaries/x86_64-linux/{model}.so") == \
            z2.read(f"binaries/linux64/{model}.so")
        assert z3.read(f"binaries/x86_64-windows/{model}.dll") == \
            z2.read(f"binaries/win64/{model}.dll")
        packed = z3.read("modelDescription.xml").decode()
    committed = (ROOT / "src" / FOLDERS[model] / "modelDescription3.xml").read_text()
    assert re.sub(r' generationDateAndTime="[^"]*"', "", packed) == committed


@pytest.fixture(scope="module")
def aarch64(tmp_path_factory):
    """Each FMU's aarch64 and x86_64 libraries, and the FMI 3.0 master built for both."""
    d = tmp_path_factory.mktemp("aarch64")
    for model in MODELS:
        with zipfile.ZipFile(path(model)) as z:
            for tuple_ in ("aarch64-linux", "x86_64-linux"):
                (d / f"{model}-{tuple_}.so").write_bytes(
                    z.read(f"binaries/{tuple_}/{model}.so"))
    flags = ["-std=c11", "-O2", "-Wall", "-Wextra", "-Werror", "-I", str(ROOT / "fmi_headers")]
    src = str(ROOT / "tests" / "c_master" / "fmi3_master.c")
    subprocess.run(["cc", *flags, "-o", str(d / "master"), src, "-ldl", "-lm"], check=True)
    zigbuild = shutil.which("cargo-zigbuild")
    if zigbuild is None:
        pytest.fail("cargo-zigbuild (and its zig) is missing: scripts/build-tools.sh installs it")
    zig_python = str(Path(zigbuild).parent / "python")
    subprocess.run([zig_python, "-m", "ziglang", "cc", "-target", "aarch64-linux-gnu.2.17",
                    *flags, "-o", str(d / "master-aarch64"), src, "-ldl", "-lm"], check=True)
    return d


SYSROOT = "/usr/aarch64-linux-gnu"


@pytest.mark.parametrize("model", MODELS)
def test_aarch64_libraries_need_glibc_2_17_at_most(aarch64, model):
    versions, needed = glibc_versions(aarch64 / f"{model}-aarch64-linux.so")
    assert versions and max(versions) <= (2, 17), versions
    assert set(needed) <= GLIBC_LIBRARIES | {"ld-linux-aarch64.so.1"}, needed


@pytest.mark.parametrize("model,sets,stop,steps,outputs,rtol", WINDOWS_AGREEMENT,
                         ids=["gear-default", "gear-cheap", "gear-cheap-drivetrain", "propeller",
                              "motor", "shaft"])
def test_aarch64_under_qemu_gives_the_x86_64_bits(aarch64, model, sets, stop, steps, outputs,
                                                 rtol):
    qemu = shutil.which("qemu-aarch64")
    if qemu is None or not Path(SYSROOT, "lib", "ld-linux-aarch64.so.1").exists():
        pytest.fail("qemu-user or Debian's libc6-arm64-cross is missing "
                    "(scripts/build-tools.sh --test installs them)")
    args = master_args(model, stop, steps, 10, sets, outputs)
    x86 = run_master([str(aarch64 / "master"), str(aarch64 / f"{model}-x86_64-linux.so"), *args])
    arm = run_master([qemu, "-L", SYSROOT, str(aarch64 / "master-aarch64"),
                      str(aarch64 / f"{model}-aarch64-linux.so"), *args])
    assert x86.shape == arm.shape == (steps // 10 + 1, len(outputs) + 1)
    assert np.abs(x86[:, 1:]).max() > 0
    # Pure-Rust libm and uncontracted IEEE arithmetic: the same bits on both architectures.
    assert x86.tobytes() == arm.tobytes()


@pytest.mark.parametrize("fpenv", ["upward", "downward", "towardzero", "ftz", "upward-ftz"])
def test_aarch64_under_a_hostile_fp_environment_gives_the_round_to_nearest_bits(aarch64, fpenv):
    """The full gear model's aarch64 library, every fmi3 call made with FPCR in another rounding
    mode or flush-to-zero (the master checks FPCR is given back after each call), gives the bits
    of the x86_64 library in round-to-nearest: the FMU's FP guard on aarch64 (issue 24)."""
    qemu = shutil.which("qemu-aarch64")
    if qemu is None or not Path(SYSROOT, "lib", "ld-linux-aarch64.so.1").exists():
        pytest.fail("qemu-user or Debian's libc6-arm64-cross is missing "
                    "(scripts/build-tools.sh --test installs them)")
    model, sets, stop, steps, outputs, _ = WINDOWS_AGREEMENT[0]
    assert model == "beveloid_gear" and not sets, "the full default model"
    args = master_args(model, stop, steps, 10, sets, outputs)
    x86 = run_master([str(aarch64 / "master"), str(aarch64 / f"{model}-x86_64-linux.so"), *args])
    env = {**os.environ, "FMI3_MASTER_FPENV": fpenv}
    arm = run_master([qemu, "-L", SYSROOT, str(aarch64 / "master-aarch64"),
                      str(aarch64 / f"{model}-aarch64-linux.so"), *args], env=env)
    assert np.abs(x86[:, 1:]).max() > 0
    assert x86.tobytes() == arm.tobytes()


def assert_same(a, b, names, rtol=0.0):
    assert len(a) == len(b)
    np.testing.assert_array_equal(a["time"], b["time"])
    for name in names:
        x, y = a[name].astype(float), b[name].astype(float)
        scale = max(np.max(np.abs(y)), 1e-300)
        np.testing.assert_allclose(x, y, rtol=0, atol=rtol * scale, err_msg=name)


CHEAP_RUN = dict(stop_time=5e-3, output_interval=5e-5, start_values=CHEAP, output=GEAR_OUTPUTS)


@pytest.fixture(scope="module")
def gear_cs2():
    return simulate_fmu(path("beveloid_gear", 2), **CHEAP_RUN)


@pytest.fixture(scope="module")
def gear_cs3():
    return simulate_fmu(path("beveloid_gear"), **CHEAP_RUN)


def test_fmi3_co_simulation_equals_fmi2_to_round_off(gear_cs2, gear_cs3):
    # Round-off would be allowed; the two interfaces give the very same bits.
    assert_same(gear_cs3, gear_cs2, GEAR_OUTPUTS, rtol=0.0)


def test_fmi3_model_exchange_agrees_with_co_simulation(gear_cs3):
    rtol = 1e-8
    me = simulate_fmu(path("beveloid_gear"), fmi_type="ModelExchange", relative_tolerance=rtol,
                      **CHEAP_RUN)
    assert len(me) == len(gear_cs3)
    # CVode at rtol 1e-8 against the FMU's own Dormand-Prince at its default 1e-7: both
    # errors are far below 1e-5 of each signal's range (mesh.contact is exact).
    assert_same(me, gear_cs3, [n for n in GEAR_OUTPUTS if n != "mesh.contact"], rtol=1e-5)
    assert np.mean(me["mesh.contact"] == gear_cs3["mesh.contact"]) > 0.98


@pytest.mark.parametrize("model", MODELS[1:])
def test_every_fmi3_drivetrain_fmu_simulates(model):
    cs2 = simulate_fmu(path(model, 2), stop_time=1.0)
    cs3 = simulate_fmu(path(model), stop_time=1.0)
    names = [n for n in cs2.dtype.names if n != "time"]
    assert names and len(cs3) == len(cs2) > 10
    assert_same(cs3, cs2, names)
    me = simulate_fmu(path(model), stop_time=1.0, fmi_type="ModelExchange",
                      output_interval=cs3["time"][1] - cs3["time"][0])
    assert len(me) == len(cs3)
    for name in names:
        assert np.all(np.isfinite(me[name].astype(float))), name


class Capture3(Capture):
    """Capture with FMI 3.0's logger callback (no instance name)."""

    def logger(self, instance_environment, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))


def run3(capture, **kwargs):
    kwargs.setdefault("stop_time", 1e-3)
    kwargs.setdefault("output_interval", 1e-4)
    return simulate_fmu(path("beveloid_gear"), validate=True, logger=capture.logger,
                        fmi_call_logger=capture.calls.append, **kwargs)


def test_fmi3_clean_run_with_validation_and_fmi_call_logger():
    cap = Capture3()
    result = run3(cap, output=["mesh.force"])
    assert len(result) == 11 and result["time"][-1] == pytest.approx(1e-3)
    names = [c.split("(")[0] for c in cap.calls]
    assert names[0] == "fmi3InstantiateCoSimulation"
    assert names.index("fmi3EnterInitializationMode") < names.index("fmi3ExitInitializationMode")
    assert names.count("fmi3DoStep") == 10
    assert names[-2:] == ["fmi3Terminate", "fmi3FreeInstance"]
    for call in cap.calls[1:-1]:
        assert call.endswith("-> OK"), call
    assert not [m for m in cap.messages if m[0] >= DISCARD]


# FMI 2.0's function names in the messages of test_robustness.py, under FMI 3.0.
FMI3_NAMES = {"fmi2SetReal:": "fmi3SetFloat64:", "fmi2SetInteger:": "fmi3SetInt32:",
              "fmi2ExitInitializationMode:": "fmi3ExitInitializationMode:"}


def fmi3_message(message):
    for old, new in FMI3_NAMES.items():
        message = message.replace(old, new)
    return message


@pytest.mark.parametrize("start_values,message", BAD_INPUTS,
                         ids=[",".join(s) for s, _ in BAD_INPUTS])
def test_fmi3_bad_input_is_refused_with_the_fmus_message(start_values, message):
    cap = Capture3()
    with pytest.raises(FMICallException) as raised:
        run3(cap, start_values=start_values)
    assert raised.value.status == ERROR
    assert cap.has(ERROR, "logStatusError", fmi3_message(message)), cap.messages


def test_fmi3_bad_tolerance_is_refused_in_enter_initialization_mode():
    cap = Capture3()
    with pytest.raises(FMICallException):
        run3(cap, relative_tolerance=2.0)
    assert cap.has(ERROR, "logStatusError", "fmi3EnterInitializationMode: tolerance = 2 rejected",
                   "solver.rel_tol = 2: out of range, allowed (0, 1)"), cap.messages


def test_fmi3_diverging_run_is_a_discard_with_terminate_simulation():
    cap = Capture3()
    with pytest.raises(FMICallException) as raised:
        run3(cap, start_values={**CHEAP, "drive.torque": 1e7}, stop_time=1e-2,
             output_interval=1e-3)
    assert raised.value.status == DISCARD
    steps = [c for c in cap.calls if c.startswith("fmi3DoStep(")]
    assert len(steps) == 1 and "terminateSimulation=True" in steps[0], steps
    assert cap.has(DISCARD, "logStatusDiscard", "fmi3DoStep: ", "state diverged"), cap.messages


LIBCOSIM_CHILD = """
import sys
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimSlave import CosimLocalSlave
ex = CosimExecution.from_step_size(step_size=100_000)
slave = CosimLocalSlave(fmu_path=sys.argv[1], instance_name="propeller")
assert ex.add_local_slave(local_slave=slave) >= 0
assert ex.simulate_until(target_time=10_000_000)
"""


def libcosim_runs(fmu):
    child = subprocess.run([sys.executable, "-c", LIBCOSIM_CHILD, fmu], capture_output=True,
                           timeout=120)
    return child.returncode == 0


def test_libcosim_runs_the_fmi2_propeller():
    """The control for the test below: the same child runs the FMI 2.0 FMU."""
    assert libcosim_runs(path("marine_propeller", 2))


@pytest.mark.xfail(strict=True, reason="libcosimpy 0.0.6 loads FMI 1.0/2.0 FMUs only: "
                   "adding an FMI 3.0 FMU crashes the process")
def test_libcosim_runs_the_fmi3_propeller():
    assert libcosim_runs(path("marine_propeller"))
