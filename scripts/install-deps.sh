#!/usr/bin/env bash
# Installs what fcstudy builds with, from Debian 12's own packages. Run as root
# (or through sudo). Safe to run again: apt skips what is already there.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libeigen3-dev
  catch2 libqhull-dev libccd-dev libglpk-dev
  libcli11-dev nlohmann-json3-dev
  libcgal-demo
  python3
  python3-dev pybind11-dev python3-numpy python3-pytest
  libopenmpi-dev openmpi-bin
  dpkg-dev
  clang-14 libclang-rt-14-dev libomp-14-dev
)
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
