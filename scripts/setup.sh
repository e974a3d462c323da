#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian 12 packages Palpate needs (only those missing), then configures and builds in Release.
# Usage: scripts/setup.sh [BUILD_DIR] [extra cmake args...]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
shift || true

packages=(
  g++ cmake ninja-build pkg-config clang-format git
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libqt6openglwidgets6 qt6-qpa-plugins
  libgl-dev libgl1-mesa-dri libglm-dev zlib1g-dev
  libdcmtk-dev libnifti2-dev libteem-dev teem-apps
  orthanc dcmtk
  xvfb xauth fonts-dejavu-core
  python3 python3-numpy python3-vtk9 python3-nibabel python3-pydicom mricron-data
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing missing packages: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
# PALPATE_BUILD_TARGETS (space-separated) builds only those targets; default everything.
# shellcheck disable=SC2086
cmake --build "$build" --parallel "$(nproc)" ${PALPATE_BUILD_TARGETS:+--target $PALPATE_BUILD_TARGETS}
