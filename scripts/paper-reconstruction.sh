#!/usr/bin/env bash
# Regenerates the reconstructed paper case (issue 11 item 3) from params/paper-reconstruction.toml
# into ${OUT:-out/paper-reconstruction}: the ensembles over W–M roughness realizations (issue 28:
# Fig. 9 over Ra and Fig. 16 over speed as probabilities of each motion type, below), and for the
# file's one realization (seed 2): the bifurcation over Ra at 2500 rpm (Fig. 9), the
# bifurcation over speed (Fig. 16), each with a Lyapunov check of every chaotic label
# (scripts/lyapunov-check.sh: <sweep>/lyapunov.txt), the four-panel cases (Figs. 10–15, 17–20)
# and, with ROBUST=1, the robustness sweeps (W–M seed, ±5 % masses, solver tolerance; their
# chaotic labels are not Lyapunov-checked). docs/paper-comparison.md reports the numbers.
# TRANSIENT mesh periods of transient (default 600: the bearing modes of the heavy pair, support
# damping ratio about 0.01, ring for about 70 mesh periods per e-fold), 256 recorded.
# The run reported in docs/paper-comparison.md (46 min on one core of a shared machine):
#   ROBUST=1 STEPS_RA=30 STEPS_N=21 ROBUST_STEPS=20 THREADS=1 scripts/paper-reconstruction.sh
#
#   scripts/paper-reconstruction.sh                 # everything but the robustness sweeps
#   ROBUST=1 scripts/paper-reconstruction.sh        # and the robustness sweeps (full grid: not run)
#
# Ensembles (PARTS contains "ensemble"): REALIZATIONS W–M seeds 1..REALIZATIONS (default 20;
# seed 0 is the deterministic phases, not a random draw) at every grid point of Fig. 9 (ENS_STEPS_RA
# Ra values, default STEPS_RA) and of Fig. 16 (ENS_STEPS_N speeds from ENS_N_FROM to ENS_N_TO,
# default STEPS_N from 500 to 4500 rpm, for the Ra values ENS_FIG16_RA, default 0.2, 0.8, 1.6,
# 2.6 µm), into ensemble/fig09 and ensemble/fig16_ra*: classification.csv (a row per
# realization), regime_probability.csv (per grid value: realizations, and count, fraction and
# 95 % Wilson score interval of each class), the figures, and ensemble/summary.md (the tables of
# docs/paper-comparison.md). With SCHEDULER=tcp://host:8786 they run on that Dask scheduler
# through `${PYTHON:-python3} -m beveloid sweep --scheduler` (the same CSVs; no figures).
# PARTS (default "single,ensemble"): "single" is everything of one realization (the file's seed).
# ENS_FIGS (default "9 16") picks the ensembles to run.
# QUICK=1 is the size knob for a quick run: 3 realizations, 4 Ra values, 3 speeds.
#   QUICK=1 PARTS=ensemble scripts/paper-reconstruction.sh
#
# Extra arguments go to every command (e.g. `--set surface.seed=3`). SWEEP is given to every
# sweep (default --resume: an interrupted run of this script continues from the points its
# sweeps kept; SWEEP=--restart discards them). A sweep's progress lines are dropped, its errors
# shown.
set -euo pipefail
cd "$(dirname "$0")/.."
P=${PARAMS:-params/paper-reconstruction.toml}
OUT=${OUT:-out/paper-reconstruction}
STEPS_RA=${STEPS_RA:-59}   # Ra 0.1..3.0 µm in 0.05 µm steps
STEPS_N=${STEPS_N:-41}     # 500..4500 rpm in 100 rpm steps
THREADS=${THREADS:-0}      # 0: one per core
TRANSIENT=${TRANSIENT:-600}
ROBUST_STEPS=${ROBUST_STEPS:-30}
SWEEP=${SWEEP:---resume}
PARTS=${PARTS:-single,ensemble}
if [ "${QUICK:-0}" = 1 ]; then
    REALIZATIONS=${REALIZATIONS:-3}
    ENS_STEPS_RA=${ENS_STEPS_RA:-4}
    ENS_STEPS_N=${ENS_STEPS_N:-3}
fi
REALIZATIONS=${REALIZATIONS:-20}
ENS_STEPS_RA=${ENS_STEPS_RA:-$STEPS_RA}
ENS_STEPS_N=${ENS_STEPS_N:-$STEPS_N}
ENS_N_FROM=${ENS_N_FROM:-500rpm}   # the speed range of the Fig. 16 ensembles
ENS_N_TO=${ENS_N_TO:-4500rpm}
ENS_FIG16_RA=${ENS_FIG16_RA:-0.2 0.8 1.6 2.6}   # the Ra values (µm) of the Fig. 16 ensembles
ENS_FIGS=${ENS_FIGS:-9 16}   # which ensembles to run (the summary tables all that are there)
SCHEDULER=${SCHEDULER:-}
if [ -z "${BEVELOID:-}" ]; then
    cargo build --release --quiet --bin beveloid
fi
B=${BEVELOID:-${CARGO_TARGET_DIR:-target}/release/beveloid}
mkdir -p "$OUT"
summary="$OUT/summary.txt"
: > "$summary"
start=$(date +%s)

# An ensemble sweep: out-dir, then the sweep's own arguments.
ens_sweep() {
    local o=$1
    shift
    mkdir -p "$o"
    local t0
    t0=$(date +%s)
    if [ -n "$SCHEDULER" ]; then
        "${PYTHON:-python3}" -m beveloid sweep --scheduler "$SCHEDULER" --params "$P" \
            --seeds "1..$REALIZATIONS" --transient "$TRANSIENT" --out "$o" $SWEEP "$@" \
            2> >(grep -v '^progress: ' >&2) > "$o/motion.txt"
    else
        "$B" sweep --params "$P" --seeds "1..$REALIZATIONS" --transient "$TRANSIENT" \
            --threads "$THREADS" --out "$o" $SWEEP "$@" \
            2> >(grep -v '^progress: ' >&2) | grep -v '^wrote' > "$o/motion.txt"
    fi
    echo "$o: $(($(date +%s) - t0)) s" >> "$OUT/ensemble/timing.txt"
}

# The table of a regime_probability.csv in Markdown: value, realizations, then each class's
# percentage with its 95 % Wilson interval.
ens_table() { # csv title
    "${PYTHON:-python3}" - "$1" "$2" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
value = next(iter(rows[0]))
classes = [("period1", "period-1"), ("period_n", "period-n"), ("quasi_periodic", "quasi-periodic"),
           ("chaotic", "chaotic"), ("undetermined", "undetermined"), ("failed", "failed")]
print(f"{sys.argv[2]}\n")
print(f"| {value} | N | " + " | ".join(label for _, label in classes) + " |")
print("|---:|---:|" + "---:|" * len(classes))
for r in rows:
    cells = []
    for c, _ in classes:
        p, lo, hi = (100 * float(r[f"p_{c}{s}"]) for s in ("", "_lo", "_hi"))
        cells.append(f"{p:.0f} % ({lo:.0f}–{hi:.0f})" if int(r[f"n_{c}"]) else f"0 (0–{hi:.0f})")
    print(f"| {float(r[value]):g} | {r['realizations']} | " + " | ".join(cells) + " |")
print()
PY
}

if [[ ",$PARTS," == *,ensemble,* ]]; then
    mkdir -p "$OUT/ensemble"
    touch "$OUT/ensemble/timing.txt"
    # Fig. 9 as probabilities: Ra 0.1..3.0 µm at 2500 rpm, REALIZATIONS seeds at each value.
    if [[ " $ENS_FIGS " == *" 9 "* ]]; then
        ens_sweep "$OUT/ensemble/fig09" --param pinion.Ra,gear.Ra --from 0.1um --to 3.0um \
            --steps "$ENS_STEPS_RA" "$@"
    fi
    # Fig. 16 as probabilities: speed ENS_N_FROM..ENS_N_TO (default 500..4500 rpm) for the Ra
    # values ENS_FIG16_RA.
    if [[ " $ENS_FIGS " == *" 16 "* ]]; then
        for ra in $ENS_FIG16_RA; do
            ens_sweep "$OUT/ensemble/fig16_ra$ra" --param operating.speed --from "$ENS_N_FROM" \
                --to "$ENS_N_TO" --steps "$ENS_STEPS_N" --set pinion.Ra=${ra}um --set gear.Ra=${ra}um "$@"
        done
    fi
    {
        echo "Ensembles: $REALIZATIONS W–M realizations (surface.seed 1..$REALIZATIONS), transient $TRANSIENT mesh periods."
        echo
        [ ! -f "$OUT/ensemble/fig09/regime_probability.csv" ] ||
            ens_table "$OUT/ensemble/fig09/regime_probability.csv" "Fig. 9, 2500 rpm, over Ra (µm):"
        for ra in 0.2 0.8 1.6 2.6; do
            [ ! -f "$OUT/ensemble/fig16_ra$ra/regime_probability.csv" ] ||
                ens_table "$OUT/ensemble/fig16_ra$ra/regime_probability.csv" "Fig. 16, Ra = $ra µm, over speed (rpm):"
        done
    } > "$OUT/ensemble/summary.md"
    cat "$OUT/ensemble/timing.txt" >> "$summary"
fi
[[ ",$PARTS," == *,single,* ]] || { echo "run time: $(($(date +%s) - start)) s" >> "$summary"; cat "$summary"; exit 0; }
ra_sweep() { # out-dir steps args...
    local o=$1 n=$2
    shift 2
    mkdir -p "$o"
    "$B" sweep --params "$P" --param pinion.Ra,gear.Ra --from 0.1um --to 3.0um --steps "$n" \
        --transient "$TRANSIENT" --threads "$THREADS" --out "$o" $SWEEP "$@" \
        2> >(grep -v '^progress: ' >&2) | grep -v '^wrote' > "$o/motion.txt"
}

# Fig. 9: bifurcation over Ra (both flanks) at 2500 rpm, T_p = 800 N·m, T_g = 1250 N·m.
ra_sweep "$OUT/fig09" "$STEPS_RA" "$@"

# Every chaotic label of Fig. 9 again with the largest Lyapunov exponent (fig09/lyapunov.txt).
scripts/lyapunov-check.sh "$B" "$P" "$OUT/fig09" pinion.Ra,gear.Ra um --transient "$TRANSIENT" "$@"

# Figs. 10–15: the four panels at 2500 rpm for the paper's Ra values.
for ra in 0.2 0.8 1.2 1.6 1.8 2.6 2.8; do
    echo "Ra = $ra um, 2500 rpm: $("$B" simulate --params "$P" --set pinion.Ra=${ra}um \
        --set gear.Ra=${ra}um --transient "$TRANSIENT" --out "$OUT/ra${ra}_n2500" "$@" | sed -n 2p)" >> "$summary"
done

# Fig. 16 (a)–(d): bifurcation over speed for four Ra values.
for ra in 0.2 0.8 1.6 2.6; do
    mkdir -p "$OUT/fig16_ra$ra"
    "$B" sweep --params "$P" --param operating.speed --from 500rpm --to 4500rpm --steps "$STEPS_N" \
        --set pinion.Ra=${ra}um --set gear.Ra=${ra}um --transient "$TRANSIENT" --threads "$THREADS" \
        --out "$OUT/fig16_ra$ra" $SWEEP "$@" 2> >(grep -v '^progress: ' >&2) \
        | grep -v '^wrote' > "$OUT/fig16_ra$ra/motion.txt"
    scripts/lyapunov-check.sh "$B" "$P" "$OUT/fig16_ra$ra" operating.speed rpm \
        --transient "$TRANSIENT" --set pinion.Ra=${ra}um --set gear.Ra=${ra}um "$@"
done

# Figs. 17–20: the four panels for Ra × speed.
for ra in 0.2 0.8 1.6 2.6; do
    for n in 1000 4000; do
        echo "Ra = $ra um, $n rpm: $("$B" simulate --params "$P" --set pinion.Ra=${ra}um \
            --set gear.Ra=${ra}um --set operating.speed=${n}rpm --transient "$TRANSIENT" --out "$OUT/ra${ra}_n$n" "$@" \
            | sed -n 2p)" >> "$summary"
    done
done

if [ "${ROBUST:-0}" = 1 ]; then
    # W–M phases: other seeds than the file's 2 (0: the deterministic phases φ_n = 0).
    for seed in 0 1 3; do
        ra_sweep "$OUT/robust/seed$seed" "$ROBUST_STEPS" --set surface.seed=$seed "$@"
    done
    # ±5 % in both masses and both inertias.
    for f in 0.95 1.05; do
        sets=$(awk -v f="$f" '
            /^\[/ { s = substr($0, 2, length($0) - 2) }
            /^(mass|inertia) *=/ { printf "--set %s.%s=%.6g ", s, $1, $3 * f }' "$P")
        # shellcheck disable=SC2086
        ra_sweep "$OUT/robust/mass$f" "$ROBUST_STEPS" $sets "$@"
    done
    # Solver: 100× tighter DOPRI5 tolerances than the parameter file's.
    ra_sweep "$OUT/robust/tol1e-9" "$ROBUST_STEPS" --set solver.rel_tol=1e-9 \
        --set solver.abs_tol=1e-13 "$@"
    # The same Ra values as the robustness sweeps, with the file as it is.
    ra_sweep "$OUT/robust/base" "$ROBUST_STEPS" "$@"
fi

echo "run time: $(($(date +%s) - start)) s" >> "$summary"
cat "$summary"
echo "figures in $OUT"
