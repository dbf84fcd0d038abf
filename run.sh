#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: install what is missing, build (Release), run the
# default session headless and write its results under out/.
#   ./run.sh [SESSION.json]
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup-deps.sh
scripts/build.sh
SESSION=${1:-resources/sessions/iacc-course-change-case2.json}
OUT=${SAILTANK_OUT:-out/$(basename "$SESSION" .json)}
CLI=build/bin/sailtank-cli
mkdir -p "$OUT"
$CLI validate "$SESSION"
$CLI hydrostatics "$SESSION" --json > "$OUT/hydrostatics.json"
$CLI equilibrium "$SESSION" --json > "$OUT/equilibrium.json"
$CLI export-hull "$SESSION" --out "$OUT/hull.vtp"
$CLI grid "$SESSION" --out "$OUT/grid.vts" > "$OUT/grid.json"
$CLI render "$SESSION" --out "$OUT/hull.png" --width 1280 --height 800
# The coupled 6-DOF run with the fast hull model (not CFD); the CFD towing tank is not wired yet.
if $CLI run "$SESSION" --out "$OUT/run"; then
  echo "run: $OUT/run/history.csv, $OUT/run/summary.json"
else
  echo "run: this session's procedure cannot be run by the fast model (see the message above)"
fi
echo "results written to $(pwd)/$OUT"
