#!/usr/bin/env bash
# Configures and builds Surround into build/ (every executable in build/bin/).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${SURROUND_JOBS:-$(nproc)}
# Let ccache reuse objects across checkouts in other folders (CI builds a fresh clone).
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(pwd)}
cmake -S . -B build -DCMAKE_BUILD_TYPE=${SURROUND_BUILD_TYPE:-Release} "$@" >/dev/null
cmake --build build -j"$jobs"
