#!/usr/bin/env bash
# The test command: install what is missing, fetch CGAL's sample data (real meshes and
# point sets, from the Debian package libcgal-demo), build, and run the whole ctest
# suite (unit, VTK C++, pvpython, image regression, examples) under xvfb-run.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SURFELKIT_BUILD:-$top/build}
"$top/scripts/install-deps.sh"
SURFELKIT_BUILD="$build" "$top/scripts/build.sh"
"$top/scripts/fetch-cgal-data.sh" "$build/cgal-data"
cd "$build"
# -noreset: an X server resets when its last client leaves, and a test that opens the
# display again during that reset gets "bad X server connection" (see
# Testing/run-retrying-x.sh).
SURFELKIT_CGAL_DATA="$build/cgal-data/data" xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  ctest --output-on-failure -j 2 --timeout 600
