#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: install what is missing, build (Release), run the
# default session headless and write its results under out/.
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup-deps.sh
scripts/build.sh
SESSION=${1:-resources/sessions/wigley-fn0316.json}
OUT=${SAILTANK_OUT:-out/$(basename "$SESSION" .json)}
mkdir -p "$OUT"
build/bin/sailtank-cli validate "$SESSION"
build/bin/sailtank-cli hydrostatics "$SESSION" --json > "$OUT/hydrostatics.json"
build/bin/sailtank-cli equilibrium "$SESSION" --json > "$OUT/equilibrium.json"
build/bin/sailtank-cli export-hull "$SESSION" --out "$OUT/hull.vtp"
echo "results written to $(pwd)/$OUT"
