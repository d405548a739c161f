#!/usr/bin/env bash
# The whole test suite: configure, build (Release) and run ctest. The README's test command.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${CORVID_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$(nproc)"
cd "$build"
ctest --output-on-failure -j"$(nproc)"
