#!/usr/bin/env bash
# Re-runs every chaotic label of a `beveloid sweep` with the largest Lyapunov exponent
# (`classify --lyapunov`: Benettin, two trajectories, solver at rel 1e-10 / abs 1e-14 m, and the
# classification's own re-run at 100× tighter tolerances), appending one line per value to
# SWEEP_DIR/lyapunov.txt. Used by scripts/paper-reconstruction.sh.
#
#   scripts/lyapunov-check.sh BEVELOID PARAMS SWEEP_DIR NAME[,NAME...] UNIT [args for classify...]
#
# NAME is the swept variable (linked names comma-separated), UNIT the unit of the first column of
# SWEEP_DIR/classification.csv (um, rpm, or empty for SI).
set -euo pipefail
B=$1 P=$2 DIR=$3 NAMES=$4 UNIT=$5
shift 5
echo "# value ($UNIT), motion, lambda_1 (1/s), lambda_1 per mesh period, evidence" > "$DIR/lyapunov.txt"
awk -F, 'NR > 1 && $2 == "chaotic" { print $1 }' "$DIR/classification.csv" |
    while read -r v; do
        sets=()
        IFS=, read -ra names <<< "$NAMES"
        for n in "${names[@]}"; do sets+=(--set "$n=${v}${UNIT}"); done
        o="$DIR/lyapunov/v$v"
        "$B" classify --params "$P" "$@" "${sets[@]}" --lyapunov --out "$o" > /dev/null
        python3 - "$v" "$o/classify.json" >> "$DIR/lyapunov.txt" <<'PY'
import json, sys
j = json.load(open(sys.argv[2]))
lam, lam_m = j["lyapunov_per_s"], j["lyapunov_per_mesh_period"]
print(f"{float(sys.argv[1]):.6g}, {j['motion']}, {lam:.4g}, {lam_m:.4g}, {j['uncertain'] or ''}")
PY
    done
