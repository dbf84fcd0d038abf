#!/usr/bin/env bash
# Installs the Debian 12 packages sailtank needs, only those that are missing.
# Every build dependency of the project is listed here and nowhere else.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev
  libhypre-dev libopenmpi-dev
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libgl-dev
  libvtk9-dev libosmesa6-dev
  xvfb xauth
  python3 python3-matplotlib python3-numpy
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "setup-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
