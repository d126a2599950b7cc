#!/usr/bin/env bash
# Real-mesh geodesic accuracy: CGAL's exact polyhedral distances (ExactMeshGeodesics,
# built when libcgal-dev is present) against the eSIG path and the energy-minimising
# geodesic (BenchRealMeshGeodesics), on CGAL's sample meshes. Prints one JSON object.
#   scripts/bench-real-meshes.sh [mesh-name ...]    (default: bunny00 refined_elephant armadillo)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SURFELKIT_BUILD:-$top/build}
"$top/scripts/fetch-cgal-data.sh" "$build/cgal-data" >&2
[ -x "$build/bin/ExactMeshGeodesics" ] || { echo "error: $build/bin/ExactMeshGeodesics is missing (libcgal-dev not installed at configure time?)" >&2; exit 1; }
meshes=("$@")
[ ${#meshes[@]} -gt 0 ] || meshes=(bunny00 refined_elephant armadillo)
work="$build/real-mesh"
mkdir -p "$work"
args=()
for name in "${meshes[@]}"; do
  mesh="$build/cgal-data/data/meshes/$name.off"
  [ -f "$mesh" ] || { echo "error: no mesh $mesh" >&2; exit 1; }
  [ -s "$work/$name.tsv" ] || "$build/bin/ExactMeshGeodesics" "$mesh" > "$work/$name.tsv"
  args+=("$mesh" "$work/$name.tsv")
done
"$build/bin/BenchRealMeshGeodesics" "${args[@]}"
