#!/usr/bin/env bash
# Installs the Debian 12 packages gaitapp needs to build, test and render.
# Idempotent: apt-get skips what is already installed.
set -euo pipefail
PKGS=(
  build-essential cmake ninja-build pkg-config
  libsimbody-dev coinor-libipopt-dev libeigen3-dev libtinyxml2-dev libsundials-dev
  libosmesa6-dev libgtest-dev libbenchmark-dev
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev ffmpeg
  libfreetype-dev fonts-dejavu-core nlohmann-json3-dev libpng-dev zlib1g-dev
  libplplot-dev plplot-driver-cairo
  libopenmpi-dev openmpi-bin
  python3-dev pybind11-dev python3-numpy python3-pytest
)
PKGS+=("$@")  # extra packages from callers (scripts/setup_fuzz.sh)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi
