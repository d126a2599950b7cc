// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Surfels at the vertices of a triangle (or polygon) mesh: normal = area-weighted average
// of the incident face normals (oriented as the faces are), radius = the largest covering
// radius of the incident triangles (surfaces/CoveringRadius.h: the smallest disks that
// still cover every triangle, so they stick out of a curved mesh least). For a full
// feature-preserving conversion use the surfelizer (surfelize/Surfelizer.h).
#include "common/SurfelSet.h"

#include <cstdint>
#include <vector>

namespace surfelkit
{
// The mesh's points with those normals and radii (no faces, no colours). A vertex in no
// non-degenerate face has no orientation: with vertexIds it is dropped and vertexIds
// receives the mesh vertex id of every surfel; without, it is an error (the surfel ids
// must then equal the vertex ids). Throws surfelkit::Error for a set without faces or
// with a face index out of range.
SurfelSet surfelsFromMesh(const SurfelSet& mesh, std::vector<std::uint32_t>* vertexIds = nullptr);

// The mesh with every triangle split into four at its edge midpoints, `times` times. The
// surface and the faces' orientation do not change, and the old vertices keep their ids
// (the midpoints are appended), so distances between them are the same on the split
// mesh: a denser vertex sampling of one polyhedron. Normals, radii and colours are
// dropped when times > 0 (they belonged to the old vertices). Throws surfelkit::Error for
// a face that is not a triangle or names a vertex that does not exist.
SurfelSet splitTriangles(SurfelSet mesh, int times);
} // namespace surfelkit
