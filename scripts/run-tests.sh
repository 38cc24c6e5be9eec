#!/usr/bin/env bash
# The test command of the README (and of CI): install what is missing, build
# (Release), run the whole CTest suite on both cores.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
ctest --test-dir build -j2 --output-on-failure --timeout 900
bash scripts/run-fuzzers.sh --seconds 20
