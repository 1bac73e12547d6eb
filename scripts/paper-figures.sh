#!/usr/bin/env bash
# Regenerates the paper's figures (phase plane / Poincaré / time / spectrum panels, bifurcation
# diagrams over Ra and speed) and a Ra × speed regime map with the current model, into
# ${OUT:-out/paper}. Extra arguments go to every command, e.g. `--params my.toml` or
# `--set mesh.stiffness_model=1`. Sweep resolution by STEPS (default 146 Ra / 121 speed values).
# SWEEP is given to every sweep (default --resume: a run of this script that was interrupted
# continues from the points its sweeps kept; SWEEP=--restart discards them).
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${OUT:-out/paper}
STEPS_RA=${STEPS:-146}
STEPS_N=${STEPS:-121}
SWEEP=${SWEEP:---resume}
cargo build --release --quiet --bin beveloid
B=target/release/beveloid
mkdir -p "$OUT"
summary="$OUT/summary.txt"
: > "$summary"

mkdir -p "$OUT/fig09"
# Fig. 9: bifurcation over Ra (both flanks) at 2500 rpm, T_p = 800 N·m, T_g = 1250 N·m.
$B sweep --param pinion.Ra,gear.Ra --from 0.1um --to 3.0um --steps "$STEPS_RA" --out "$OUT/fig09" $SWEEP "$@" \
    | grep -v '^wrote' > "$OUT/fig09/motion.txt"

# Figs. 10–15: the four panels at 2500 rpm for the paper's Ra values.
for ra in 0.2 0.8 1.2 1.6 1.8 2.6 2.8; do
    echo "Ra = $ra um, 2500 rpm: $($B simulate --set pinion.Ra=${ra}um --set gear.Ra=${ra}um \
        --out "$OUT/ra${ra}_n2500" "$@" | sed -n 2p)" >> "$summary"
done

# Fig. 16 (a)–(d): bifurcation over speed for four Ra values.
for ra in 0.2 0.8 1.6 2.6; do
    mkdir -p "$OUT/fig16_ra$ra"
    $B sweep --param operating.speed --from 500rpm --to 4500rpm --steps "$STEPS_N" \
        --set pinion.Ra=${ra}um --set gear.Ra=${ra}um --out "$OUT/fig16_ra$ra" $SWEEP "$@" \
        | grep -v '^wrote' > "$OUT/fig16_ra$ra/motion.txt"
done

# Figs. 17–20: the four panels for Ra × speed.
for ra in 0.2 0.8 1.6 2.6; do
    for n in 1000 2500 4000; do
        echo "Ra = $ra um, $n rpm: $($B simulate --set pinion.Ra=${ra}um --set gear.Ra=${ra}um \
            --set operating.speed=${n}rpm --out "$OUT/ra${ra}_n$n" "$@" | sed -n 2p)" >> "$summary"
    done
done

# Regime map Ra × speed (not in the paper; summarises Figs. 9 and 16).
$B sweep2d --x pinion.Ra,gear.Ra --x-from 0.1um --x-to 3.0um --x-steps 30 \
    --y operating.speed --y-from 500rpm --y-to 4500rpm --y-steps 41 --out "$OUT/regime" $SWEEP "$@" > /dev/null

cat "$summary"
echo "figures in $OUT"
