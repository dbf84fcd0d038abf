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
# The coupled 6-DOF run with the fast hull model (not CFD).
if $CLI run "$SESSION" --out "$OUT/run"; then
  echo "run: $OUT/run/history.csv, $OUT/run/summary.json"
else
  echo "run: this session's procedure cannot be run by the fast model (see the message above)"
fi
# A short CFD towing-tank run (the Wigley hull at Fn 0.316 on a coarse grid, the first 60 steps of
# the speed ramp) with its ParaView files, and the hull's pressure rendered from them.
TANK=$OUT/tank-wigley
$CLI run resources/sessions/wigley-fn0316-coarse.json --hull-forces cfd --steps 60 --out "$TANK"
$CLI render "$TANK" --out "$TANK/hull-cp.png" --field cp --width 1280 --height 800 \
  || echo "render: could not render $TANK (see the message above)"
echo "results written to $(pwd)/$OUT"
