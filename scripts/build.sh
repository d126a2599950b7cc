#!/usr/bin/env bash
# Configures and builds SurfelKit into ${SURFELKIT_BUILD:-build} (Release).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SURFELKIT_BUILD:-$top/build}
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)"
