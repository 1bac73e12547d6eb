#!/usr/bin/env bash
# The exact Jacobian's worth under SUNDIALS CVODE (issue 26 item 4): the gear FMU's Model
# Exchange integrated by CVODE (BDF, Newton, dense linear solver) from a C master,
# tests/c_master/cvode_master.c, with CVODE's own difference-quotient Jacobian ("fd"), with a
# Jacobian function filled from fmi2GetDirectionalDerivative ("fmu") and, the control, with a
# Jacobian function giving J = 0 ("zero": Newton becomes a fixed-point iteration; where it does
# as well, the Jacobian does not matter), at rtol 1e-6 and 1e-8 (RTOLS)
# (absolute tolerance rtol x each state's nominal, as fmpy's CVode), state events on the event
# indicators, output every 10 us over STOP (default 0.05 s); against the same FMU's
# Co-Simulation at rtol 1e-10, abs_tol 1e-14 m (the accuracy reference) and at its defaults
# (the cost baseline: every CPU time is also given as a ratio to it). For each model of MODELS:
#
#   full         the defaults: potential-energy stiffness, fractal roughness, friction
#   pe           the PE stiffness on smooth flanks, no friction
#   pe+friction  the PE stiffness on smooth flanks with friction
#   cheap        harmonic stiffness (mesh.stiffness_model = 2), roughness and friction off
#   impacts      the Kahraman-Singh setting with impacts of tests/python/test_model_exchange.py
#                (torsional only, harmonic, light load: the teeth separate and impact, 119
#                state events) over 60 mesh periods, output every 1/64 period
#
#   scripts/bench-cvode-jacobian.sh [fmu]   # default out/beveloid_gear.fmu (built when missing)
#   MODELS="full cheap" JACOBIANS=fd,fmu REPEAT=3 STOP=0.05 PROFILE=1 JAC_EVERY=1 \
#       METHOD=adams MAX_ORDER=12 RTOLS=1e-6,1e-7,1e-8 scripts/bench-cvode-jacobian.sh
#
# Prints the master's lines and a Markdown table. CPU time: the process's CPU clock from
# fmi2Instantiate to fmi2FreeInstance (set-up, initialization and the mesh table included),
# the best of REPEAT runs (default 3). PROFILE=1 adds the wall-time share spent in the FMU's
# calls of the right-hand side, the Jacobian function and the root function (the shares of the
# last run's wall time). JAC_EVERY=n has CVODE set up its linear solver and evaluate the
# Jacobian every n steps (1: a fresh Jacobian at every step; default: CVODE's own reuse).
# METHOD=adams has CVODE use Adams-Moulton instead of BDF (still with Newton and the
# Jacobian), MAX_ORDER=q caps its order (CVodeSetMaxOrd), RTOLS the relative tolerances
# (default 1e-6,1e-8).
# Needs Debian's libsundials-dev (CVODE 6.4.1 in Debian 12), installed with apt-get when
# missing (as root or with password-less sudo), and gcc.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
log() { printf 'bench-cvode-jacobian: %s\n' "$*" >&2; }
die() { log "error: $*"; exit 1; }
MODELS="${MODELS:-full pe pe+friction cheap impacts}"
REPEAT="${REPEAT:-3}"
STOP="${STOP:-0.05}"
JACOBIANS="${JACOBIANS:-fd,fmu,zero}"

have_cvode() { # the headers the master includes, where the C compiler finds them
    printf '#include <cvode/cvode.h>\n#include <sunlinsol/sunlinsol_dense.h>\n' \
        | "${CC:-gcc}" -E -x c - >/dev/null 2>&1
}
if ! have_cvode; then
    sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null \
            || die "libsundials-dev is missing; apt-get install it (needs root)"
        sudo=(sudo -n)
    fi
    log "installing libsundials-dev with apt-get"
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update -qq >&2 || log "apt-get update failed; trying the install anyway"
    "${sudo[@]}" apt-get install -y -qq --no-install-recommends libsundials-dev >&2 \
        || die "apt-get install libsundials-dev failed"
fi
sundials="$(dpkg-query -W -f='${Version}' libsundials-dev 2>/dev/null || echo unknown)"

fmu="${1:-out/beveloid_gear.fmu}"
if [ ! -f "$fmu" ]; then
    [ -z "${1:-}" ] || die "no FMU $fmu"
    scripts/build-fmu.sh >/dev/null
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
python3 -m zipfile -e "$fmu" "$tmp/fmu"
"${CC:-gcc}" -std=c99 -O2 -Wall -Wextra -Werror -I fmi_headers -o "$tmp/cvode_master" \
    tests/c_master/cvode_master.c -lsundials_cvode -lsundials_nvecserial \
    -lsundials_sunmatrixdense -lsundials_sunlinsoldense -ldl -lm

# The Kahraman-Singh impact case (test_model_exchange.py's kahraman_singh with zeta 0.05,
# k1 0.2, Omega 0.8, F_m 0.1, F_a 0.1): the stop time, the output interval, then name=value.
kahraman_singh() {
    python3 - "$1" <<'PY'
import math, sys
import xml.etree.ElementTree as ET
sv = {}
for v in ET.parse(sys.argv[1]).getroot().iter("ScalarVariable"):
    for child in v:
        if "start" in child.attrib:
            sv[v.get("name")] = child.get("start")
f = lambda name: float(sv[name])
zeta, k1, omega, f_mean, f_alt, b = 0.05, 0.2, 0.8, 0.1, 0.1, 50e-6
n = [int(sv["pinion.teeth"]), int(sv["gear.teeth"])]
rb = [f("mesh.normal_module") * z / 2 * math.cos(f("mesh.normal_pressure_angle")) for z in n]
# The default pair's polar inertias (a disc of the reference radius less the bore).
j = []
for g, z in zip(("pinion", "gear"), n):
    r = f("mesh.normal_module") * z / (2 * math.cos(f(g + ".helix_angle")))
    bore = f(g + ".bore_radius")
    m = f(g + ".density") * math.pi * (r * r - bore * bore) * f("mesh.face_width")
    j.append(0.5 * m * (r * r + bore * bore))
m_e = 1.0 / (rb[0] ** 2 / j[0] + rb[1] ** 2 / j[1])
omega_n = math.sqrt(f("mesh.k_mean") / m_e)
force = f_mean * f("mesh.k_mean") * b
period = 2 * math.pi / (omega * omega_n)
sets = {
    "mesh.stiffness_model": 2, "model.roughness": "false", "model.friction": "false",
    "pinion.helix_angle": 0.0, "gear.helix_angle": 0.0, "pinion.cone_angle": 0.0,
    "gear.cone_angle": 0.0, "model.translational_dofs": "false",
    "drive.torque_fluctuation": 0.0, "mesh.backlash0": b, "mesh.k_amp1": k1,
    "mesh.k_amp2": 0.0, "mesh.k_amp3": 0.0, "mesh.damping_ratio": zeta,
    "mesh.ste_amplitude": f_alt * b, "mesh.ste_phase": math.pi / 2,
    "operating.speed": omega * omega_n / n[0], "drive.torque": force * rb[0],
    "load.torque": force * rb[1], "pinion.inertia": j[0], "gear.inertia": j[1],
}
print(repr(60 * period))
print(repr(period / 64))
for k, v in sets.items():
    print(f"{k}={v}")
PY
}

cpu="$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)"
echo "CVODE (libsundials-dev $sundials) on the gear FMU's Model Exchange, $STOP s simulated," \
     "output every 10 us (impacts: 60 mesh periods, output every 1/64 period), best CPU time of $REPEAT${JAC_EVERY:+, a Jacobian at most every $JAC_EVERY steps};" \
     "$(nproc) cores, $cpu," \
     "load $(cut -d' ' -f1 /proc/loadavg) at the start"
results="$tmp/results"
: >"$results"
for model in $MODELS; do
    case "$model" in
        full) sets=() ;;
        pe) sets=(model.roughness=false model.friction=false) ;;
        pe+friction) sets=(model.roughness=false) ;;
        cheap) sets=(mesh.stiffness_model=2 model.roughness=false model.friction=false) ;;
        impacts) mapfile -t sets < <(kahraman_singh "$tmp/fmu/modelDescription.xml") ;;
        *) die "unknown model $model (full, pe, pe+friction, cheap, impacts)" ;;
    esac
    span=(--stop "$STOP")
    if [ "$model" = impacts ]; then # the first two lines: --stop and --interval
        span=(--stop "${sets[0]}" --interval "${sets[1]}")
        sets=("${sets[@]:2}")
    fi
    extra=()
    [ -z "${PROFILE:-}" ] || extra+=(--profile)
    [ -z "${JAC_EVERY:-}" ] || extra+=(--jac-every "$JAC_EVERY")
    [ -z "${METHOD:-}" ] || extra+=(--method "$METHOD")
    [ -z "${MAX_ORDER:-}" ] || extra+=(--max-order "$MAX_ORDER")
    [ -z "${RTOLS:-}" ] || extra+=(--rtol "$RTOLS")
    "$tmp/cvode_master" "$tmp/fmu" "${span[@]}" --repeat "$REPEAT" --jac "$JACOBIANS" "${extra[@]}" \
        ${sets[@]+"${sets[@]}"} | sed "s/^/model=$model /" | tee -a "$results"
done
echo "load $(cut -d' ' -f1 /proc/loadavg) at the end"
echo
# The table: one row per model and run.
awk '
function get(k,   i, kv) {
    for (i = 1; i <= NF; i++) { split($i, kv, "="); if (kv[1] == k) return substr($i, length(k) + 2) }
    return ""
}
BEGIN {
    print "| model | run | CPU time (x CS) | steps | RHS evals (+ for the Jacobian) | Jacobians | Newton iterations (conv. fails) | error-test fails | mesh.dte error |"
    print "|---|---|---|---|---|---|---|---|---|"
}
get("run") == "cs" {
    printf "| %s | Co-Simulation, defaults | %s s (1) | | | | | | %s |\n", get("model"), get("cpu"), get("err")
}
get("run") == "me" {
    jac = get("jac") == "fd" ? "CVODE differences" : get("jac") == "fmu" ? "FMU Jacobian" : "J = 0"
    extra = get("jac") == "fmu" ? get("dirder") " dir. der." : get("lin_rhs")
    share = get("in_rhs") == "" ? "" : sprintf(" [in the FMU: RHS %.0f%%, Jacobian %.0f%%, indicators %.0f%%]", 100 * get("in_rhs") / get("wall"), 100 * get("in_jac") / get("wall"), 100 * get("in_roots") / get("wall"))
    printf "| %s | ME %s rtol %s, %s | %s s (%s)%s | %s | %s + %s | %s | %s (%s) | %s | %s |\n", get("model"), toupper(get("method")), get("rtol"), jac, get("cpu"), get("ratio"), share, get("steps"), get("rhs"), extra, get("jac_evals"), get("newton"), get("conv_fails"), get("err_fails"), get("err")
}' "$results"
echo
echo "(mesh.dte error: the largest difference from Co-Simulation at rtol 1e-10, abs_tol 1e-14 m," \
     "over the range of its mesh.dte)"
