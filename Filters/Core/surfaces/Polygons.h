// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Triangles of mesh polygons, for the surfelizer, the mesh vertex surfels and the bijective
// spherical map. (SphericalMapping's fold check sums the signed turns of a fan, which is
// the polygon's whatever its triangulation.)
#include <array>
#include <cstdint>
#include <vector>

namespace surfelkit
{
// The n - 2 triangles of a polygon (corners ids[0..n-1] in order), as positions in it:
// a fan from corner 0 when it is convex, as nearly every face is; else ear clipping in
// the plane of its Newell normal, since a concave polygon's fan covers its notch
// (libcgal-demo's corner_poly.off, L-shaped hexagons, came out with area 24 instead of
// 22). A polygon with no ear left (self-intersecting, or touching itself along a line as
// two of mpi.off's faces do) is fanned from there on. The scan for an ear starts over
// after each one, O(n^3) for n corners: faces have few. (Going on from the last ear
// instead left one of mpi.off's self-touching faces with a zero-area triangle.)
// points: 3 floats per vertex; ids: the polygon's n vertex ids. out is cleared first.
void polygonTriangles(const float* points, const std::int64_t* ids, int n, std::vector<std::array<int, 3>>& out);
} // namespace surfelkit
