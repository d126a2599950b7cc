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
# A ParaView process now and then loses its connection to the shared Xvfb ("bad X
# server connection ... Aborting", three times in six full runs on a loaded 2-core
# machine, a different test each time, each passing alone), so a failed test is run
# once more; a real failure fails both times.
SURFELKIT_CGAL_DATA="$build/cgal-data/data" xvfb-run -a ctest --output-on-failure -j 2 --timeout 600 --repeat until-pass:2
