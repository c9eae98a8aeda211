#!/usr/bin/env bash
# Configures and builds Surround into build/ (every executable in build/bin/).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${SURROUND_JOBS:-$(nproc)}
cmake -S . -B build -DCMAKE_BUILD_TYPE=${SURROUND_BUILD_TYPE:-Release} "$@" >/dev/null
cmake --build build -j"$jobs"
