#!/usr/bin/env bash
# Builds the Release tree and runs every benchmark executable in build/bench/, printing their tables.
# Record the medians with the commit in bench/RESULTS.md.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-deps.sh
scripts/build.sh
echo "commit $(git rev-parse --short HEAD), $(nproc) cores, $(date -u +%F)"
for b in build/bench/bench_*; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  "$b" "$@"
done
