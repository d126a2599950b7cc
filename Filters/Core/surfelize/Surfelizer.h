// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Triangle mesh -> surfels (thesis 4.3), feature preserving.
//
// 1. The mesh is cleaned: polygons are triangulated (a fan when convex, else by ear
//    clipping, so concave ones stay inside themselves), vertices at exactly the same
//    position are welded (triangle soups such as STL files share no vertex ids),
//    triangles with a repeated vertex or zero area are dropped, as are repeats of a
//    triangle (the same three vertices, either way round; looked for where edges are
//    non-manifold, so a lone triangle given twice stays), and face orientation is
//    made consistent by propagation across manifold edges; each connected component is
//    then flipped outward when closed (positive signed volume) or, when open, to agree
//    with the larger part of the input's own orientation.
// 2. Preserved edges: boundary edges (one triangle), non-manifold edges (three or more)
//    and crease edges (dihedral angle above theta_t).
// 3. Along every preserved edge, each adjacent triangle gets a row of surfels in its own
//    plane of radius r_f = clamp(h / sqrt 2 + e_max, r_min, r_max), centred at depth
//    d = r_f - e_max inside it, spaced by at most s = 2 sqrt(2 r_f e_max - e_max^2): so
//    no disk sticks out over the edge by more than e_max (the over-edge error) and the
//    row covers the strip of depth 2 d along the edge. In small triangles rows are at
//    most 0.3 of the triangle's height deep (smaller disks); towards a corner their disks
//    shrink (depth <= t tan(angle) to stay inside the triangle, or t tan(angle / 2) to
//    stay within e_max of a preserved neighbour edge too), down to one that covers the
//    corner. Such shrunken disks may be smaller than r_min (never than e_max).
// 4. Flat vertices (farther than d_t from the area-weighted average plane of their
//    triangles, eq. 4.5, is non-flat) not on a preserved edge get a disk in that plane of
//    radius min (a triangle of the vertex has a preserved edge) or max (otherwise)
//    incident edge length, clamped to [r_min, r_max] and to e_max over the preserved
//    edges of their own and their neighbours' triangles. A vertex disk no larger than a
//    lattice pixel's is left out where the lattice covers its triangles with as few
//    surfels and no tilt, and kept where they are all smaller than a pixel (the lattice
//    would give each its own); none is larger than 4 pixels', so that the lattice
//    spacing sets the resolution everywhere (and a target count can be met).
// 5. The rest of every triangle is rasterised on a square lattice of spacing h aligned
//    with its longest edge: one surfel per pixel at the pixel centre with radius h/sqrt 2
//    (half the pixel diagonal). Triangles inside one of their vertex disks and pixels
//    inside a feature strip or a vertex disk are skipped; a pixel cut by the triangle's
//    border gets a disk that covers just its part of the triangle (slivers below 1e-4 of
//    a pixel are left to their neighbours); next to a feature strip only the part beyond
//    the strip counts; a pixel whose disk would still stick out over a preserved edge by
//    more than e_max is split into four, recursively (at most 6 times).
// Every point of every kept triangle therefore lies on some disk (vertex disks: within
// d_t off their plane), and no disk sticks out over a preserved edge by more than e_max
// (up to the split limit: when e_max < h / (64 sqrt 2) the last split ones may).
// TargetCount searches h, with h / sqrt 2 kept in [r_min, r_max]. On meshes with many
// preserved edges the rows, and one surfel per small triangle that no vertex disk holds
// (curved or noisy within d_t), set a floor to the count;
// when even h = sqrt 2 r_max gives more than the target, the feature budget grows with
// the spacing: e_max and r_max are scaled by a factor k in [1, 100] (r_max <= 1, e_max
// <= 1) and h = sqrt 2 r_max k, k searched for the target. The result reports the e_max,
// r_max and k used; a count still off (k = 100 not enough) is the caller's to report.
//
// Lengths in the options are fractions of the bounding-box diagonal, so one setting fits
// meshes of any scale. The thesis states no values; the defaults here were chosen on
// CGAL's sample meshes (see the benchmark).
#include "common/SurfelSet.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace surfelkit
{
// A polygon mesh borrowed from its owner (e.g. a SurfelSet read from OFF/PLY, or VTK
// arrays). Colours are optional: per point (interpolated) or per face (constant).
struct MeshView
{
  const float* points = nullptr; // 3 * pointCount
  std::size_t pointCount = 0;
  const std::int64_t* faceOffsets = nullptr; // faceCount + 1 entries into faceIndices
  const std::int64_t* faceIndices = nullptr;
  std::size_t faceCount = 0;
  const std::uint8_t* pointColors = nullptr; // 3 * pointCount or null
  const std::uint8_t* faceColors = nullptr;  // 3 * faceCount or null
};

// The mesh of a set read from a file (points, faces, point colours).
MeshView meshView(const SurfelSet& mesh);

// The cleaned mesh of step 1 with its preserved edges (step 2).
struct PreparedMesh
{
  const float* points = nullptr; // the input's; triangles use welded (first) ids
  std::size_t pointCount = 0;
  std::vector<std::array<std::uint32_t, 3>> triangles;    // consistently oriented
  std::vector<std::array<std::uint32_t, 3>> colorCorners; // input point ids (colour lookup)
  std::vector<std::uint32_t> triangleFace;                // the input face of each triangle
  std::vector<std::array<double, 3>> normals;             // unit, per triangle
  std::vector<double> areas;
  // Bit k of preserved[t]: the edge from corner k to corner k + 1 of triangle t is preserved.
  std::vector<std::uint8_t> preserved;
  std::vector<std::array<std::uint32_t, 2>> featureEdges; // each preserved edge once
  // Vertex -> incident triangles, compressed rows: those of vertex v (ascending) are
  // vertexTriangles[vertexTriangleOffsets[v] .. vertexTriangleOffsets[v + 1]).
  std::vector<std::uint32_t> vertexTriangleOffsets, vertexTriangles;
  std::size_t creaseEdges = 0, boundaryEdges = 0, nonManifoldEdges = 0;
  std::size_t droppedTriangles = 0; // repeated vertex, zero area or a repeat of another
  std::size_t weldedPoints = 0;     // points merged into an earlier one at the same place
  std::size_t components = 0; // of triangles joined across manifold edges
  std::size_t edgeCount = 0;
  std::int64_t eulerCharacteristic = 0; // V - E + F of the cleaned mesh (V: one per fan of triangles at a vertex)
  double diagonal = 0.0; // of the used points' bounding box
  double totalArea = 0.0;
};

// Throws surfelkit::Error for a mesh without points or faces, NaN/Inf coordinates, a
// face with fewer than 3 vertices or an out-of-range vertex id (naming the face), or
// no triangle of non-zero area.
PreparedMesh prepareMesh(const MeshView& mesh, double creaseAngleDegrees);

struct SurfelizeOptions
{
  double CreaseAngle = 30.0;         // theta_t in degrees: dihedral angle of a crease edge
  double FlatnessThreshold = 2.0e-4; // d_t
  double OverEdgeError = 2.0e-4;     // e_max
  double MinRadius = 1.0e-4;         // r_min, for feature and vertex surfels
  double MaxRadius = 1.0e-2;         // r_max
  // The lattice spacing h, directly or found for a target surfel count.
  bool UseTargetCount = false;
  double LatticeSpacing = 2.0e-3;
  std::size_t TargetCount = 100000;
};

struct SurfelizeResult
{
  SurfelSet surfels; // points, unit normals, radii, colours when the mesh has some
  double diagonal = 0.0; // of the mesh's bounding box, the unit of the options' lengths
  double latticeSpacing = 0.0; // h used, absolute
  // e_max and r_max used, absolute: the options' unless TargetCount had to relax them
  // (featureRelaxation = k > 1, see above).
  double overEdgeError = 0.0, maxRadius = 0.0, featureRelaxation = 1.0;
  std::size_t featureSurfels = 0, vertexSurfels = 0, latticeSurfels = 0;
  std::size_t repeatedCentresDropped = 0; // feature surfels dropped on another's centre (see Surfelizer.cpp)
  std::size_t creaseEdges = 0, boundaryEdges = 0, nonManifoldEdges = 0; // of the mesh
  // The cleaned mesh's topology, which the surfels alone can only be guessed from
  // (SphericalMappingOptions::SourceMesh takes it): a closed genus-0 mesh has
  // eulerCharacteristic 2, one component and no boundary or non-manifold edge.
  std::int64_t eulerCharacteristic = 0;
  std::size_t components = 0;
};

// progress, when given, is called from the calling thread with fractions in [0, 1].
// Throws surfelkit::Error for bad options and as prepareMesh does.
SurfelizeResult surfelize(const MeshView& mesh, const SurfelizeOptions& options = {},
  const std::function<void(double)>& progress = {});
// The same on a mesh already prepared (with options.CreaseAngle).
SurfelizeResult surfelize(const PreparedMesh& mesh, const MeshView& source,
  const SurfelizeOptions& options, const std::function<void(double)>& progress = {});

// The naive conversion the thesis compares with (Rusinkiewicz and Levoy): one surfel per
// used vertex, area-weighted normal of its triangles, radius = the largest covering
// radius of its triangles (surfaces/CoveringRadius.h: the corner disks of that radius
// cover each triangle in its plane), as the real-mesh geodesics benchmark builds them.
SurfelSet perVertexSurfels(const PreparedMesh& mesh);
} // namespace surfelkit
