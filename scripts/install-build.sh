#!/usr/bin/env bash
# Installs the built fcstudy under /usr/local (cmake's default prefix): the
# CLI, the libraries, headers and CMake config, the six meshes and the Python
# module, which Debian's python3 then finds (/usr/local/lib/python3.*/
# dist-packages), so `python3 -c "import fcstudy"` works. Run as root or
# through sudo. Usage: scripts/install-build.sh [BUILD_DIR] (default build).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO cmake --install "$build" >/dev/null
echo "install-build: installed $build under $(sed -n 's/^CMAKE_INSTALL_PREFIX:PATH=//p' "$build/CMakeCache.txt")"
