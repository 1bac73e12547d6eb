#!/usr/bin/env bash
# Regenerates the reconstructed paper case (issue 11 item 3) from params/paper-reconstruction.toml
# into ${OUT:-out/paper-reconstruction}: the bifurcation over Ra at 2500 rpm (Fig. 9), the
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
cargo build --release --quiet --bin beveloid
B=${CARGO_TARGET_DIR:-target}/release/beveloid
mkdir -p "$OUT"
summary="$OUT/summary.txt"
: > "$summary"
start=$(date +%s)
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
