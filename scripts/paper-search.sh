#!/usr/bin/env bash
# The coarse search behind params/paper-reconstruction.toml (issue 11 item 3; the log is in
# docs/paper-comparison.md, "Search log"). Each probe is an Ra sweep 0.1–3 µm at 2500 rpm on
# the parameter file with some `--set` overrides, on a coarse grid (STEPS Ra values, TRANSIENT
# mesh periods of transient, PERIODS recorded), summarised in one line of $OUT/search.log as
# Ra:label[section spread of δ in µm] (P1 period-1, QP quasi-periodic, CH chaotic, "~n" nearly
# period-n). Labels on such short records are indicative only.
#
#   scripts/paper-search.sh NAME [--set name=value ...]     # one probe
set -euo pipefail
cd "$(dirname "$0")/.."
P=${PARAMS:-params/paper-reconstruction.toml}
OUT=${OUT:-out/paper-search}
STEPS=${STEPS:-12}
TRANSIENT=${TRANSIENT:-150}
PERIODS=${PERIODS:-96}
FROM=${FROM:-0.1um}
TO=${TO:-3um}
B=${CARGO_TARGET_DIR:-target}/release/beveloid
[ -x "$B" ] || cargo build --release --quiet --bin beveloid
name=$1
shift
o="$OUT/$name"
mkdir -p "$o"
"$B" sweep --params "$P" --param pinion.Ra,gear.Ra --from "$FROM" --to "$TO" --steps "$STEPS" \
    --transient "$TRANSIENT" --periods "$PERIODS" --threads "${THREADS:-1}" --out "$o" "$@" \
    > "$o/motion.txt" 2> /dev/null
line=$(python3 - "$o" <<'PY'
import csv, sys, collections
d = sys.argv[1]
sec = collections.defaultdict(list)
for r in csv.DictReader(open(d + "/bifurcation.csv")):
    sec[float(r["value_um"])].append(float(r["dte_um"]))
out = []
for r in csv.DictReader(open(d + "/classification.csv")):
    v = float(r["value_um"])
    s = sec[v]
    m = r["motion"]
    label = {"quasi-periodic": "QP", "chaotic": "CH"}.get(m, m.replace("period-", "P"))
    if "nearly period-" in r["evidence"]:
        label += "~" + r["evidence"].split("nearly period-")[1].split()[0]
    out.append(f"{v:.3g}:{label}[{max(s) - min(s):.2g}]")
print(" ".join(out))
PY
)
echo "$name ($*): $line" | tee -a "$OUT/search.log"
