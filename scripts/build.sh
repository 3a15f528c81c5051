#!/usr/bin/env bash
# Configures (CMake preset "release", build/) and builds. Extra arguments go to `cmake --build` (e.g. --target neuroevo).
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ ! -f build/CMakeCache.txt ]]; then
  cmake --preset release
fi
cmake --build build -j "$(nproc)" "$@"
