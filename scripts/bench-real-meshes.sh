#!/usr/bin/env bash
# Real-mesh geodesic accuracy: CGAL's exact polyhedral distances (ExactMeshGeodesics,
# built when libcgal-dev is present) against the eSIG path and the energy-minimising
# geodesic (BenchRealMeshGeodesics), on CGAL's sample meshes. Prints one JSON object.
#   scripts/bench-real-meshes.sh [--flat-disks] [--split-triangles K] [mesh-name ...]    (default: bunny00 refined_elephant armadillo)
#   scripts/bench-real-meshes.sh --surfelize [--target-count N] [--crease-angle DEG] [--flat-disks] [mesh-name ...]
# (--target-count 0: the surfelizer's default spacing, whatever the count; --flat-disks:
# Energy with CurvedDisks off, the setting for surfels made from a mesh; --split-triangles K:
# the vertex surfels of the mesh with every triangle split into four K times, the same
# polyhedron sampled more densely)
# Without --surfelize the surfels are the mesh vertices. With it they come from the
# feature-preserving surfelizer (N surfels, 100,000 by default; crease angle the
# surfelizer's default unless given), the endpoints are the
# surfels nearest to the vertex pairs, and CGAL's ground truth joins those surfel centres
# located on the mesh (BenchRealMeshGeodesics.cpp describes the two passes).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SURFELKIT_BUILD:-$top/build}
surfelize=0
tag=
count=100000
surfelizer=()
scoring=()
while [ $# -gt 0 ]; do
  case "$1" in
    --surfelize) surfelize=1; shift ;;
    --target-count) count=$2; shift 2 ;;
    --crease-angle) surfelizer=(--crease-angle "$2"); tag=".c$2"; shift 2 ;;
    --flat-disks) scoring+=(--flat-disks); shift ;;
    --split-triangles) scoring+=(--split-triangles "$2"); shift 2 ;;
    *) break ;;
  esac
done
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
  if [ $surfelize = 1 ]; then
    # Always redone: cheap, and the surfels must be the ones the second pass makes.
    points="$work/$name.s$count$tag.points.tsv"
    "$build/bin/BenchRealMeshGeodesics" --surfelize --target-count "$count" "${surfelizer[@]}" --write-points "$points" \
      "$mesh" "$work/$name.tsv" > /dev/null
    "$build/bin/ExactMeshGeodesics" "$mesh" --points "$points" > "$work/$name.s$count$tag.tsv"
    args+=("$mesh" "$work/$name.s$count$tag.tsv")
  else
    args+=("$mesh" "$work/$name.tsv")
  fi
done
if [ $surfelize = 1 ]; then
  "$build/bin/BenchRealMeshGeodesics" --surfelize --target-count "$count" "${surfelizer[@]}" "${scoring[@]}" "${args[@]}"
else
  "$build/bin/BenchRealMeshGeodesics" "${scoring[@]}" "${args[@]}"
fi
