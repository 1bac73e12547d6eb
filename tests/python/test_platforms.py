"""Every FMU loads where its users are (run by scripts/test-fmu.sh on the packed out/*.fmu).

- each FMU carries binaries/linux64/<id>.so, binaries/win64/<id>.dll and
  binaries/darwin64/<id>.dylib (checked statically by test_macos.py), and nothing else;
- every linux64 library needs no glibc symbol version above 2.17 (the manylinux2014
  baseline: RHEL/CentOS 7 and later, Ubuntu 14.04 and later) and only glibc's own libraries;
- every win64 DLL imports only Windows system DLLs (no libgcc_s, libwinpthread or libstdc++
  DLLs to ship beside it);
- the win64 DLLs run for real: tests/c_master/platform_master.c, cross-compiled with mingw-w64,
  runs every FMU under wine, and the same C source compiled for Linux runs the linux64 library
  of the same FMU: the outputs are the same bits (see WINDOWS_AGREEMENT for why).
- every advertised min/max of every FMU is accepted when a master sets exactly that value.

wine 8 lacks bcryptprimitives.dll's ProcessPrng (Windows 10 and later have it, Rust's std
imports it): a stub built from tests/c_master/bcryptprimitives_stub.c is placed beside the test
master only, never in an FMU.
"""

import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("BEVELOID_FMU_DIR", ROOT / "out"))
MODELS = ["beveloid_gear", "marine_propeller", "drive_motor", "flexible_shaft"]
MINGW_CC = "x86_64-w64-mingw32-gcc"
MINGW_OBJDUMP = "x86_64-w64-mingw32-objdump"

# DLLs every Windows (10 and later) has in System32; api-ms-win-* are its API sets.
WINDOWS_SYSTEM_DLLS = {
    "kernel32.dll", "ntdll.dll", "msvcrt.dll", "userenv.dll", "ws2_32.dll", "advapi32.dll",
    "bcrypt.dll", "bcryptprimitives.dll", "user32.dll", "shell32.dll", "ole32.dll",
    "oleaut32.dll", "secur32.dll", "crypt32.dll", "synchronization.dll", "ucrtbase.dll",
}
GLIBC_LIBRARIES = {
    "libc.so.6", "libm.so.6", "libdl.so.2", "libpthread.so.0", "librt.so.1",
    "ld-linux-x86-64.so.2",
}


def fmu_path(model):
    path = FMU_DIR / f"{model}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/build-fmu.sh (or scripts/test-fmu.sh)")
    return path


@pytest.fixture(scope="module")
def unpacked(tmp_path_factory):
    root = tmp_path_factory.mktemp("unpacked")
    return {m: Path(extract(str(fmu_path(m)), unzipdir=str(root / m))) for m in MODELS}


def tool(name):
    path = shutil.which(name)
    if path is None:
        pytest.fail(f"{name} is missing (scripts/build-tools.sh installs it)")
    return path


@pytest.mark.parametrize("model", MODELS)
def test_every_fmu_carries_linux64_win64_and_darwin64(model):
    with zipfile.ZipFile(fmu_path(model)) as z:
        binaries = sorted(n for n in z.namelist() if n.startswith("binaries/"))
    assert binaries == [f"binaries/darwin64/{model}.dylib", f"binaries/linux64/{model}.so",
                        f"binaries/win64/{model}.dll"]


def glibc_versions(so):
    """The GLIBC_x.y versions the library's dynamic symbols need, and its DT_NEEDED."""
    symbols = subprocess.run(["objdump", "-T", str(so)], check=True, capture_output=True,
                             text=True).stdout
    versions = {tuple(int(p) for p in v.split(".")) for v in re.findall(r"GLIBC_(\d+(?:\.\d+)+)", symbols)}
    dynamic = subprocess.run(["objdump", "-p", str(so)], check=True, capture_output=True,
                             text=True).stdout
    needed = set(re.findall(r"^\s*NEEDED\s+(\S+)", dynamic, re.M))
    return versions, needed


@pytest.mark.parametrize("model", MODELS)
def test_linux64_needs_nothing_newer_than_glibc_2_17(unpacked, model):
    tool("objdump")
    so = unpacked[model] / "binaries" / "linux64" / f"{model}.so"
    versions, needed = glibc_versions(so)
    assert versions, "no versioned glibc symbols found: is this the right file?"
    assert max(versions) <= (2, 17), f"{so.name} needs GLIBC_{'.'.join(map(str, max(versions)))}"
    assert needed <= GLIBC_LIBRARIES, f"{so.name} needs {needed - GLIBC_LIBRARIES}"


def test_the_glibc_check_can_fail(tmp_path):
    """The check above on a library built here against this machine's glibc (2.34 or later
    on the development machines) sees the newer versions."""
    src = tmp_path / "t.c"
    src.write_text("#include <math.h>\n#include <pthread.h>\n"
                   "static pthread_key_t k;\n"
                   "double f(double x) { pthread_key_create(&k, 0); return exp(x) + log(x); }\n")
    so = tmp_path / "libt.so"
    subprocess.run(["cc", "-shared", "-fPIC", "-O1", "-o", str(so), str(src), "-lm", "-lpthread"],
                   check=True)
    versions, _ = glibc_versions(so)
    assert max(versions) > (2, 17)


def dll_imports(dll):
    out = subprocess.run([tool(MINGW_OBJDUMP), "-p", str(dll)], check=True, capture_output=True,
                         text=True).stdout
    return {name.lower() for name in re.findall(r"DLL Name:\s*(\S+)", out)}


@pytest.mark.parametrize("model", MODELS)
def test_win64_imports_only_windows_system_dlls(unpacked, model):
    dll = unpacked[model] / "binaries" / "win64" / f"{model}.dll"
    imports = dll_imports(dll)
    assert "kernel32.dll" in imports, imports
    foreign = {d for d in imports if d not in WINDOWS_SYSTEM_DLLS and not d.startswith("api-ms-win-")}
    assert not foreign, f"{dll.name} needs DLLs that are not part of Windows: {foreign}"
    exports = subprocess.run([tool(MINGW_OBJDUMP), "-p", str(dll)], check=True,
                             capture_output=True, text=True).stdout
    for fn in ["fmi2Instantiate", "fmi2DoStep", "fmi2GetFMUstate", "fmi2SerializeFMUstate"]:
        assert re.search(rf"\b{fn}\b", exports), f"{dll.name} does not export {fn}"


def test_the_import_check_can_fail(tmp_path):
    """A DLL that links another, non-system DLL (as a default mingw C++ build links
    libstdc++-6.dll): the check sees the foreign import."""
    cc = tool(MINGW_CC)
    (tmp_path / "helper.c").write_text("__declspec(dllexport) int helper(void) { return 1; }\n")
    (tmp_path / "t.c").write_text("__declspec(dllimport) int helper(void);\n"
                                  "__declspec(dllexport) int f(void) { return helper(); }\n")
    subprocess.run([cc, "-shared", "-o", str(tmp_path / "libhelper-1.dll"), str(tmp_path / "helper.c"),
                    f"-Wl,--out-implib,{tmp_path / 'libhelper.dll.a'}"], check=True)
    subprocess.run([cc, "-shared", "-o", str(tmp_path / "t.dll"), str(tmp_path / "t.c"),
                    f"-L{tmp_path}", "-lhelper"], check=True)
    imports = dll_imports(tmp_path / "t.dll")
    assert "libhelper-1.dll" in imports
    assert {d for d in imports if d not in WINDOWS_SYSTEM_DLLS} == {"libhelper-1.dll"}


# --- the win64 binaries under wine against the linux64 ones ---------------------------------

@pytest.fixture(scope="module")
def masters(tmp_path_factory):
    """The test master for Linux, and for Windows beside the ProcessPrng stub."""
    d = tmp_path_factory.mktemp("masters")
    flags = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-I", str(ROOT / "fmi_headers")]
    src = str(ROOT / "tests" / "c_master" / "platform_master.c")
    subprocess.run(["cc", *flags, "-o", str(d / "master"), src, "-ldl"], check=True)
    subprocess.run([tool(MINGW_CC), *flags, "-o", str(d / "master.exe"), src], check=True)
    subprocess.run([tool(MINGW_CC), *flags, "-shared", "-o", str(d / "bcryptprimitives.dll"),
                    str(ROOT / "tests" / "c_master" / "bcryptprimitives_stub.c"), "-ladvapi32"],
                   check=True)
    return d


@pytest.fixture(scope="module")
def wine_env(tmp_path_factory):
    tool("wine")
    env = dict(os.environ)
    env.update(WINEPREFIX=str(tmp_path_factory.mktemp("wineprefix")), WINEDEBUG="-all",
               WINEDLLOVERRIDES="bcryptprimitives=n,b", DISPLAY="")
    # The prefix is made on first use (tens of seconds): once, here.
    subprocess.run(["wine", "cmd", "/c", "exit"], env=env, capture_output=True, timeout=600)
    return env


def variables(model):
    md = read_model_description(str(fmu_path(model)))
    return md, {v.name: v for v in md.modelVariables}


def master_args(model, stop, steps, every, sets, outputs):
    md, vs = variables(model)
    kinds = {"Real": "r", "Integer": "i", "Boolean": "b"}
    args = [md.guid, repr(stop), str(steps), str(every)]
    args += [f"{kinds[vs[n].type]}:{vs[n].valueReference}={v}" for n, v in sets.items()]
    args += ["--"] + [str(vs[n].valueReference) for n in outputs]
    return args


def run_master(cmd, env=None):
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=900)
    assert r.returncode == 0, f"{cmd[0]} failed ({r.returncode}):\n{r.stderr[-3000:]}"
    return np.array([[float(x) for x in line.split()] for line in r.stdout.splitlines()])


CHEAP = {"mesh.stiffness_model": 2, "model.roughness": 0, "model.friction": 0}
GEAR_OUTPUTS = ["mesh.dte", "mesh.force", "pinion.speed", "gear.bearing_force_y", "pinion.theta"]

# (model, parameters, stop time, steps, outputs, tolerance relative to each signal's range).
# The physics calls the pure-Rust libm crate for exp, log, pow, sin, cos, ..., not the
# platform's C math library, and the rest is IEEE arithmetic that Rust neither reorders nor
# contracts: the two platforms give the same bits. (With the C libraries, glibc's against
# mingw-w64's and msvcrt's, the full gear model differed by 6e-5 of a signal's range after
# 20 ms, its last-bit differences having changed the adaptive solver's step decisions; the
# cheap model by 1e-13.) So the tolerance is zero.
WINDOWS_AGREEMENT = [
    ("beveloid_gear", {}, 0.02, 200, GEAR_OUTPUTS, 0.0),
    ("beveloid_gear", CHEAP, 0.02, 200, GEAR_OUTPUTS, 0.0),
    ("beveloid_gear", {**CHEAP, "model.drive_mode": 2}, 0.02, 200, GEAR_OUTPUTS, 0.0),
    ("marine_propeller", {"shaft.speed": 150.0, "ship.speed": 8.0}, 0.1, 100,
     ["shaft.torque", "propeller.kq", "shaft.power"], 0.0),
    ("drive_motor", {"speed.setpoint": 200.0, "shaft.speed": 150.0}, 0.1, 100,
     ["motor.torque", "motor.torque_limit", "motor.speed_error", "motor.power"], 0.0),
    ("flexible_shaft", {"flange_a.speed": 150.0, "flange_b.torque": 1000.0}, 0.1, 100,
     ["flange_a.torque", "flange_b.speed", "shaft.twist", "shaft.spring_torque"], 0.0),
]


@pytest.mark.parametrize("model,sets,stop,steps,outputs,rtol", WINDOWS_AGREEMENT,
                         ids=["gear-default", "gear-cheap", "gear-cheap-drivetrain", "propeller",
                              "motor", "shaft"])
def test_win64_under_wine_gives_the_linux64_numbers(unpacked, masters, wine_env, model, sets,
                                                   stop, steps, outputs, rtol):
    args = master_args(model, stop, steps, 10, sets, outputs)
    so = unpacked[model] / "binaries" / "linux64" / f"{model}.so"
    dll = unpacked[model] / "binaries" / "win64" / f"{model}.dll"
    linux = run_master([str(masters / "master"), str(so), *args])
    windows = run_master(["wine", str(masters / "master.exe"), str(dll), *args], env=wine_env)
    assert linux.shape == windows.shape == (steps // 10 + 1, len(outputs) + 1)
    assert np.array_equal(linux[:, 0], windows[:, 0])
    assert np.all(np.isfinite(windows))
    scale = np.ptp(linux[:, 1:], axis=0) + np.abs(linux[:, 1:]).max(axis=0) * 1e-12 + 1e-300
    worst = (np.abs(windows[:, 1:] - linux[:, 1:]) / scale).max(axis=0)
    print(f"{model} {sets}: worst difference / range = {dict(zip(outputs, worst))}")
    assert np.all(worst <= rtol), dict(zip(outputs, worst))
    if rtol == 0.0:
        assert linux.tobytes() == windows.tobytes()
    # The runs computed something (the propeller's torque, the shaft's twist, ...).
    assert np.abs(linux[:, 1:]).max() > 0


# --- every advertised bound is an accepted value --------------------------------------------

@pytest.mark.parametrize("model", MODELS)
def test_every_advertised_bound_is_accepted(unpacked, model):
    md, _ = variables(model)
    slave = FMU2Slave(guid=md.guid, unzipDirectory=str(unpacked[model]),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bounds")
    slave.instantiate()
    checked = 0
    try:
        for v in md.modelVariables:
            if v.causality not in ("parameter", "input") or v.type == "Boolean":
                continue
            for bound in (v.min, v.max):
                if bound is None:
                    continue
                value = float(bound)
                # fmpy raises on any status other than fmi2OK.
                if v.type == "Real":
                    slave.setReal([v.valueReference], [value])
                else:
                    slave.setInteger([v.valueReference], [int(value)])
                checked += 1
            slave.reset()
    finally:
        slave.freeInstance()
    assert checked >= 2
