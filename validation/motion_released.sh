#!/usr/bin/env bash
# The coupled boat with the CFD hull forces (sailtank-cli run --hull-forces cfd, SailingYacht +
# CfdHullForces with the added-mass stabilisation of coupledStep):
#   wigley   resources/sessions/wigley-fn0316-released.json: the Wigley accelerated to Fn 0.316,
#            heave and pitch free -> dynamic sinkage and trim (history.csv), against the towed
#            run wigley-fn0316-coarse.json at the rest attitude (vertical force and pitch moment
#            that the free hull must shed).
#   iacc     resources/sessions/iacc-forced-roll-25.json: the IACC towed up to Fn 0.35, then rolled
#            at 30 deg per L/U to +25, -25 and back, heave free, on a GRID (default 30x12x16).
#   validation/motion_released.sh wigley|iacc [NIxNJxNK]
# Output in out/validation/motion/<case>/; the numbers: validation/motion_released.py.
set -euo pipefail
cd "$(dirname "$0")/.."
CASE=${1:?wigley or iacc}
GRID=${2:-30x12x16}
mkdir -p out/validation/motion
CLI=build/bin/sailtank-cli
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
session_on_grid() {  # session grid -> session file on that grid, hull path absolute
  python3 - "$1" "$2" "$PWD" <<'PY'
import json, sys
name, grid, root = sys.argv[1:]
s = json.load(open(f"{root}/resources/sessions/{name}.json"))
s.pop("view", None)
if "file" in s["hull"]:
    s["hull"]["file"] = f"{root}/hulls/{s['hull']['file']}"
ni, nj, nk = (int(v) for v in grid.split("x"))
s["numerics"]["grid"] = {"ni": ni, "nj": nj, "nk": nk}
print(json.dumps(s, indent=2))
PY
}
case $CASE in
wigley)
  for s in wigley-fn0316-released wigley-fn0316-coarse; do
    dir=out/validation/motion/wigley/$s
    mkdir -p "$dir"
    session_on_grid $s 30x12x16 > "$dir/session.json"
    steps=()
    [ $s = wigley-fn0316-coarse ] && steps=(--steps ${SAILTANK_TOWED_STEPS:-1200})
    $CLI run "$dir/session.json" --hull-forces cfd "${steps[@]}" --out "$dir" 2> "$dir/log.txt" || true
  done
  python3 validation/motion_released.py wigley out/validation/motion/wigley ;;
iacc)
  dir=out/validation/motion/iacc/$GRID
  mkdir -p "$dir"
  session_on_grid iacc-forced-roll-25 "$GRID" > "$dir/session.json"
  $CLI run "$dir/session.json" --hull-forces cfd --out "$dir" 2> "$dir/log.txt" || true
  python3 validation/motion_released.py iacc "$dir" ;;
*) echo "validation/motion_released.sh: expected wigley or iacc, got '$CASE'" >&2; exit 2 ;;
esac
