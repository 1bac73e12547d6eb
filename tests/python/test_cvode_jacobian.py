"""The gear FMU's exact Jacobian under SUNDIALS CVODE (run by scripts/test-fmu.sh, whose
scripts/build-tools.sh --test installs Debian's libsundials-dev).

The C master tests/c_master/cvode_master.c integrates the FMU's Model Exchange with CVODE (BDF,
Newton, dense linear solver), once with CVODE's difference-quotient Jacobian and once with a
Jacobian function filled from fmi2GetDirectionalDerivative, against the FMU's Co-Simulation at
rtol 1e-10. The cost comparison is the benchmark scripts/bench-cvode-jacobian.sh (docs/fmu.md,
"which to use when"); here, cheaply, that both are right:

- the full default model over 2 ms at rtol 1e-8: the FMU's Jacobian is the one CVODE uses (no
  difference quotients, 16 directional derivatives per Jacobian), and both runs agree with
  Co-Simulation, and with each other, within 500 rtol of the range of mesh.dte (the 50 ms runs
  of the benchmark are within 40-130 rtol);
- the Kahraman-Singh setting with impacts (test_model_exchange.py's): the event indicators stop
  CVODE at every contact change with either Jacobian, the same number of times, and the motion
  agrees with Co-Simulation as through fmpy's CVode (1e-4 of the range). Here, unlike on the
  default model, Newton needs a Jacobian: with J = 0 (the master's "zero" control) its
  iteration fails to converge 236 times, with either true Jacobian never; so a wrong FMU
  Jacobian is seen.
"""

import os
import subprocess
import zipfile
from pathlib import Path

import pytest

from test_model_exchange import kahraman_singh

ROOT = Path(__file__).resolve().parents[2]
FMU = Path(os.environ.get("BEVELOID_FMU", ROOT / "out" / "beveloid_gear.fmu"))
SUNDIALS = ["-lsundials_cvode", "-lsundials_nvecserial", "-lsundials_sunmatrixdense",
            "-lsundials_sunlinsoldense"]


@pytest.fixture(scope="module")
def master(tmp_path_factory):
    """The unpacked FMU and the CVODE master built against it (the benchmark's flags)."""
    if not FMU.exists():
        pytest.fail(f"{FMU} is missing: run scripts/build-fmu.sh (or scripts/test-fmu.sh)")
    probe = subprocess.run(["cc", "-E", "-x", "c", "-"], input="#include <cvode/cvode.h>\n",
                           capture_output=True, text=True)
    if probe.returncode != 0:
        pytest.fail("SUNDIALS CVODE is missing: scripts/build-tools.sh --test installs Debian's "
                    "libsundials-dev")
    d = tmp_path_factory.mktemp("cvode")
    with zipfile.ZipFile(FMU) as z:
        z.extractall(d / "fmu")
    exe = d / "cvode_master"
    subprocess.run(["cc", "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror",
                    "-I", str(ROOT / "fmi_headers"), "-o", str(exe),
                    str(ROOT / "tests" / "c_master" / "cvode_master.c"), *SUNDIALS,
                    "-ldl", "-lm"], check=True)
    return exe, d / "fmu"


def run(master, *args, sets=None):
    """The master's runs as {name: {key: value}}, name "cs-ref", "cs", "fd <rtol>", "fmu <rtol>"."""
    exe, fmu = master
    text = lambda v: ("true" if v else "false") if isinstance(v, bool) else repr(v)
    r = subprocess.run([str(exe), str(fmu), *args,
                        *[f"{k}={text(v)}" for k, v in (sets or {}).items()]],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, f"cvode_master failed ({r.returncode}):\n{r.stderr[-3000:]}"
    runs = {}
    for line in r.stdout.splitlines():
        fields = dict(f.split("=", 1) for f in line.split())
        name = fields["run"] if fields["run"] != "me" else f"{fields['jac']} {fields['rtol']}"
        runs[name] = {k: v if k in ("run", "jac", "method") else float(v) for k, v in fields.items()}
    print(r.stdout)
    return runs


def test_the_fmu_jacobian_is_used_and_both_agree_with_co_simulation(master):
    rtol = 1e-8
    runs = run(master, "--stop", "0.002", "--rtol", repr(rtol))
    fd, exact = runs["fd 1e-08"], runs["fmu 1e-08"]
    assert runs["cs-ref"]["states"] == 16 and runs["cs-ref"]["span"] > 0
    # CVODE's own Jacobian: 16 right-hand sides each; the FMU's: 16 directional derivatives.
    assert fd["jac_evals"] > 0 and fd["lin_rhs"] == 16 * fd["jac_evals"] and fd["dirder"] == 0
    assert exact["jac_evals"] > 0 and exact["lin_rhs"] == 0
    assert exact["dirder"] == 16 * exact["jac_evals"]
    for r in (fd, exact):
        assert r["err"] < 500 * rtol, r
    assert exact["vs_fd"] < 500 * rtol


def test_adams_with_the_fmu_jacobian_agrees_with_co_simulation(master):
    """CVODE's Adams-Moulton method (--method adams, the bench's METHOD=adams) on the same
    2 ms: the FMU's Jacobian serves it as it does BDF, and the motion is the same."""
    rtol = 1e-8
    runs = run(master, "--stop", "0.002", "--rtol", repr(rtol), "--jac", "fmu",
               "--method", "adams")
    adams = runs["fmu 1e-08"]
    assert adams["method"] == "adams"
    assert adams["jac_evals"] > 0 and adams["dirder"] == 16 * adams["jac_evals"]
    assert adams["err"] < 500 * rtol, adams


def test_state_events_with_either_jacobian(master):
    sets, period = kahraman_singh(dict(zeta=0.05, k1=0.2, omega=0.8, f_mean=0.1, f_alt=0.1))
    runs = run(master, "--stop", repr(60 * period), "--interval", repr(period / 64),
               "--rtol", "1e-9", sets=sets)
    fd, exact = runs["fd 1e-09"], runs["fmu 1e-09"]
    assert fd["events"] > 50, "the teeth separate and impact, many times"
    assert exact["events"] == fd["events"]
    assert exact["lin_rhs"] == 0 and exact["dirder"] == 16 * exact["jac_evals"]
    for r in (fd, exact):
        assert r["err"] < 1e-4, r
        assert r["conv_fails"] == 0, r
