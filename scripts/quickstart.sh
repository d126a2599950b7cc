#!/usr/bin/env bash
# The main job: install what is missing, build, then run the quickstart pvpython example
# on a generated surfel sphere. It prints geodesic figures and writes
# build/quickstart.png (distance field as splats, the shortest path drawn in red).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SURFELKIT_BUILD:-$top/build}
"$top/scripts/install-deps.sh"
SURFELKIT_BUILD="$build" "$top/scripts/build.sh"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython --force-offscreen-rendering "$top/Examples/Python/quickstart.py" \
  --plugin "$build/lib/paraview-plugins/SurfelKit/SurfelKit.so" --output "$build/quickstart.png"
