#!/usr/bin/env bash
# One command on a fresh Debian 12 machine: install what is missing, build (Release, the build
# users get), then run the whole suite through ctest and end with its summary.
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup-deps.sh
scripts/build.sh
cd build
ctest --output-on-failure --parallel "$(nproc)" --timeout 900 "$@"
