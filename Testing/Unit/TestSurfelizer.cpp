// SPDX-License-Identifier: BSD-3-Clause
// The surfelizer (issue 4) on meshes with known answers: the cube (12 crease edges,
// full coverage, outward normals however its faces are oriented or its vertices
// duplicated), the flat square (no crease, 4 boundary edges, no disk over the border by
// more than e_max), the open cylinder (two boundary loops), broken meshes, colours,
// target counts, the quality measures themselves, and the eSIG of a surfelized
// tetrahedron across its sharp creases.
#include "IoTestHelpers.h"
#include "common/Error.h"
#include "graph/ShortestPaths.h"
#include "graph/SurfelGraph.h"
#include "surfelize/SurfelQuality.h"
#include "surfelize/Surfelizer.h"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <vector>

using namespace surfelkit;
using Eigen::Vector3d;

namespace
{
constexpr double Pi = 3.14159265358979323846;

struct Mesh
{
  SurfelSet set;
  void point(double x, double y, double z) { set.points.insert(set.points.end(), { float(x), float(y), float(z) }); }
  void face(std::initializer_list<std::int64_t> ids)
  {
    if (set.faceOffsets.empty())
    {
      set.faceOffsets.push_back(0);
    }
    set.faceIndices.insert(set.faceIndices.end(), ids);
    set.faceOffsets.push_back(static_cast<std::int64_t>(set.faceIndices.size()));
  }
  MeshView view() const { return meshView(set); }
};

// The unit cube [0, 1]^3 as 12 outward triangles; flipEvery > 0 reverses every
// flipEvery-th triangle (inconsistent input orientation).
Mesh cube(int flipEvery = 0, bool soup = false)
{
  Mesh m;
  const int quads[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 2, 3, 7, 6 }, { 1, 2, 6, 5 },
    { 0, 4, 7, 3 } };
  const auto corner = [](int i) { return Vector3d(i & 1 ? 1 : 0, i & 2 ? 1 : 0, i & 4 ? 1 : 0); };
  // Corners 0..7 in the order x, y, z bits, relabelled so that each quad above is
  // counter-clockwise seen from outside.
  const int label[8] = { 0, 1, 3, 2, 4, 5, 7, 6 };
  if (!soup)
  {
    for (int i = 0; i < 8; ++i)
    {
      const Vector3d p = corner(label[i]);
      m.point(p.x(), p.y(), p.z());
    }
  }
  int triangle = 0;
  for (const auto& q : quads)
  {
    for (const auto& tri : { std::array<int, 3>{ q[0], q[1], q[2] }, std::array<int, 3>{ q[0], q[2], q[3] } })
    {
      std::array<std::int64_t, 3> ids{ tri[0], tri[1], tri[2] };
      if (soup)
      {
        for (int k = 0; k < 3; ++k)
        {
          const Vector3d p = corner(label[tri[k]]);
          m.point(p.x(), p.y(), p.z());
          ids[k] = static_cast<std::int64_t>(m.set.size()) - 1;
        }
      }
      if (flipEvery > 0 && triangle % flipEvery == 0)
      {
        std::swap(ids[1], ids[2]);
      }
      m.face({ ids[0], ids[1], ids[2] });
      ++triangle;
    }
  }
  return m;
}

// The square [0, 1]^2 at z = 0 as n x n quads (polygons: the surfelizer triangulates).
Mesh square(int n)
{
  Mesh m;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      m.point(double(i) / n, double(j) / n, 0.0);
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const std::int64_t a = j * (n + 1) + i;
      m.face({ a, a + 1, a + n + 2, a + n + 1 });
    }
  }
  return m;
}

// An open cylinder of radius 1 and height 2 (axis z), outward, segments around.
Mesh cylinder(int segments, int rings)
{
  Mesh m;
  for (int j = 0; j <= rings; ++j)
  {
    for (int i = 0; i < segments; ++i)
    {
      const double a = 2 * Pi * i / segments;
      m.point(std::cos(a), std::sin(a), 2.0 * j / rings);
    }
  }
  for (int j = 0; j < rings; ++j)
  {
    for (int i = 0; i < segments; ++i)
    {
      const std::int64_t a = j * segments + i, b = j * segments + (i + 1) % segments;
      m.face({ a, b, b + segments });
      m.face({ a, b + segments, a + segments });
    }
  }
  return m;
}

// A torus (major radius 1, minor 0.3, axis z) of outward quads split into triangles;
// every face whose bit is set in flips (seeded) is reversed.
Mesh torus(int around, int tube, std::uint64_t seed)
{
  Mesh m;
  for (int i = 0; i < around; ++i)
  {
    for (int j = 0; j < tube; ++j)
    {
      const double u = 2 * Pi * i / around, v = 2 * Pi * j / tube;
      m.point((1 + 0.3 * std::cos(v)) * std::cos(u), (1 + 0.3 * std::cos(v)) * std::sin(u), 0.3 * std::sin(v));
    }
  }
  std::mt19937_64 random(seed);
  const auto id = [&](int i, int j) { return std::int64_t((i % around) * tube + j % tube); };
  for (int i = 0; i < around; ++i)
  {
    for (int j = 0; j < tube; ++j)
    {
      for (auto tri : { std::array<std::int64_t, 3>{ id(i, j), id(i + 1, j), id(i + 1, j + 1) },
             std::array<std::int64_t, 3>{ id(i, j), id(i + 1, j + 1), id(i, j + 1) } })
      {
        if (random() & 1)
        {
          std::swap(tri[1], tri[2]);
        }
        m.face({ tri[0], tri[1], tri[2] });
      }
    }
  }
  return m;
}

// A (columns + 1) x (rows + 1) grid of points position(i, j), each cell split along
// the diagonal from (i, j) to (i + 1, j + 1).
template <class Position>
Mesh grid(int columns, int rows, const Position& position)
{
  Mesh m;
  for (int j = 0; j <= rows; ++j)
  {
    for (int i = 0; i <= columns; ++i)
    {
      const Vector3d p = position(i, j);
      m.point(p.x(), p.y(), p.z());
    }
  }
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      const std::int64_t a = j * (columns + 1) + i;
      m.face({ a, a + 1, a + columns + 2 });
      m.face({ a, a + columns + 2, a + columns + 1 });
    }
  }
  return m;
}

// A corrugated sheet over [0, 1]^2: teeth ridges along y, facets at 45 degrees (every
// ridge and valley a 90-degree crease), each facet split into strips x 2 triangles, so
// that the creases are many short edges of small triangles: feature-heavy.
Mesh corrugated(int teeth, int strips)
{
  const int columns = 2 * teeth;
  return grid(columns, strips, [&](int i, int j) {
    return Vector3d(double(i) / columns, double(j) / strips, (i % 2) * 0.5 / columns);
  });
}

// A sheared n x n grid (columns lean by 0.8 of a cell), each parallelogram split along
// its long diagonal: two obtuse (129 degree) triangles sharing their longest edge, as in
// quad meshes triangulated by a tool.
Mesh shearedSheet(int n)
{
  return grid(n, n, [&](int i, int j) { return Vector3d((i + 0.8 * j) / n, double(j) / n, 0.0); });
}

Vector3d at(const std::vector<float>& a, std::size_t i)
{
  return Vector3d(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
}

// How many surfels satisfy test(centre, normal).
template <class Test>
std::size_t countSurfels(const SurfelSet& s, Test&& test)
{
  std::size_t count = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    count += test(at(s.points, i), at(s.normals, i));
  }
  return count;
}

QualityOptions quickQuality()
{
  QualityOptions q;
  q.Samples = 20000;
  q.FeatureSamples = 5000;
  return q;
}

// Every surfel of a closed convex mesh around centre faces away from it.
void expectOutward(const SurfelSet& s, const Vector3d& centre)
{
  std::size_t inward = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    inward += at(s.normals, i).dot(at(s.points, i) - centre) <= 0.0;
  }
  EXPECT_EQ(inward, 0u) << "of " << s.size() << " surfels";
}
} // namespace

TEST(Surfelizer, CubeHasTwelveCreaseEdgesAndFullCoverage)
{
  const Mesh m = cube();
  const PreparedMesh prepared = prepareMesh(m.view(), 30.0);
  EXPECT_EQ(prepared.creaseEdges, 12u);
  EXPECT_EQ(prepared.boundaryEdges, 0u);
  EXPECT_EQ(prepared.nonManifoldEdges, 0u);
  EXPECT_EQ(prepared.featureEdges.size(), 12u);
  EXPECT_NEAR(prepared.totalArea, 6.0, 1e-9);
  EXPECT_EQ(prepared.edgeCount, 18u); // 12 sides and 6 diagonals
  EXPECT_EQ(prepared.eulerCharacteristic, 2);
  EXPECT_EQ(prepared.components, 1u);

  SurfelizeOptions options;
  options.LatticeSpacing = 0.02;
  const SurfelizeResult result = surfelize(m.view(), options);
  ASSERT_GT(result.surfels.size(), 0u);
  EXPECT_EQ(result.surfels.normals.size(), 3 * result.surfels.size());
  EXPECT_EQ(result.surfels.radii.size(), result.surfels.size());
  EXPECT_FALSE(result.surfels.hasColors());
  EXPECT_GT(result.featureSurfels, 0u);
  const SurfelQuality q = measureQuality(prepared, result.surfels, quickQuality());
  EXPECT_EQ(q.coverage, 1.0);
  EXPECT_LT(q.centreMax, 1e-6); // every centre on the surface
  EXPECT_LT(q.normalMaxDegrees, 1e-3); // every disk in its face's plane
  EXPECT_EQ(q.featureSamples, 5000u);
  EXPECT_LE(q.featureMax, options.OverEdgeError); // crease samples on (or within e_max of) a disk
  expectOutward(result.surfels, Vector3d(0.5, 0.5, 0.5));
}

TEST(Surfelizer, CubeDisksStayWithinOverEdgeErrorOfTheFaces)
{
  // A disk in a face plane of the cube sticks out of the cube by how far it reaches past
  // the face's edges: at most e_max (corners included).
  const Mesh m = cube();
  SurfelizeOptions options;
  options.LatticeSpacing = 0.05;
  options.OverEdgeError = 0.002;
  const SurfelizeResult result = surfelize(m.view(), options);
  const double eMax = options.OverEdgeError * std::sqrt(3.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < result.surfels.size(); ++i)
  {
    const Vector3d p = at(result.surfels.points, i), n = at(result.surfels.normals, i);
    const double r = result.surfels.radii[i];
    for (int axis = 0; axis < 3; ++axis)
    {
      // In-plane axes: the disk reaches r along them (n is an axis).
      const double along = r * std::sqrt(std::max(0.0, 1.0 - n[axis] * n[axis]));
      worst = std::max({ worst, along - p[axis], p[axis] + along - 1.0 });
    }
  }
  EXPECT_LE(worst, eMax * (1 + 1e-4));
}

TEST(Surfelizer, InconsistentOrientationStillGivesOutwardNormals)
{
  for (int flipEvery : { 2, 3, 5 })
  {
    const Mesh m = cube(flipEvery);
    const PreparedMesh prepared = prepareMesh(m.view(), 30.0);
    EXPECT_EQ(prepared.creaseEdges, 12u) << flipEvery;
    SurfelizeOptions options;
    options.LatticeSpacing = 0.05;
    expectOutward(surfelize(m.view(), options).surfels, Vector3d(0.5, 0.5, 0.5));
  }
  // The whole cube inside out: the signed volume turns it back.
  Mesh inverted = cube(1);
  SurfelizeOptions options;
  options.LatticeSpacing = 0.05;
  expectOutward(surfelize(inverted.view(), options).surfels, Vector3d(0.5, 0.5, 0.5));
}

TEST(Surfelizer, RandomlyFlippedTorusComesOutOutward)
{
  // Non-convex and closed: half of its faces reversed at random, every surfel must still
  // face away from the tube's centre circle.
  for (std::uint64_t seed : { 1u, 2u })
  {
    const Mesh m = torus(48, 16, seed);
    const PreparedMesh prepared = prepareMesh(m.view(), 30.0);
    EXPECT_EQ(prepared.boundaryEdges, 0u);
    EXPECT_EQ(prepared.creaseEdges, 0u); // 22.5 degrees between neighbouring tube strips
    EXPECT_EQ(prepared.eulerCharacteristic, 0); // genus 1
    SurfelizeOptions options;
    options.LatticeSpacing = 0.01;
    const SurfelizeResult result = surfelize(m.view(), options);
    const std::size_t inward = countSurfels(result.surfels, [](const Vector3d& p, const Vector3d& n) {
      return n.dot(p - Vector3d(p.x(), p.y(), 0).normalized()) <= 0.0;
    });
    EXPECT_EQ(inward, 0u) << "seed " << seed << ", of " << result.surfels.size();
    EXPECT_EQ(measureQuality(prepared, result.surfels, quickQuality()).coverage, 1.0);
  }
}

TEST(Surfelizer, DuplicatedVerticesAreWelded)
{
  // A triangle soup (STL style): 36 points, no shared ids.
  const Mesh m = cube(0, true);
  ASSERT_EQ(m.set.size(), 36u);
  const PreparedMesh prepared = prepareMesh(m.view(), 30.0);
  EXPECT_EQ(prepared.weldedPoints, 28u);
  EXPECT_EQ(prepared.boundaryEdges, 0u);
  EXPECT_EQ(prepared.creaseEdges, 12u);
  EXPECT_EQ(prepared.eulerCharacteristic, 2); // the welded cube's, not the soup's 36 - 36 + 12
}

TEST(Surfelizer, RepeatedTrianglesAreDroppedEitherWayRound)
{
  // The cube with every face listed twice, the second time the same way round or
  // reversed: the same surfels as the clean cube (they came out at the same points, and
  // the reversed faces as a second sheet with opposite normals).
  const Mesh clean = cube();
  SurfelizeOptions options;
  options.LatticeSpacing = 0.05;
  const SurfelizeResult reference = surfelize(clean.view(), options);
  for (const bool reversed : { false, true })
  {
    Mesh twice = clean;
    const std::size_t faces = clean.set.faceOffsets.size() - 1;
    for (std::size_t f = 0; f < faces; ++f)
    {
      const std::int64_t* ids = clean.set.faceIndices.data() + clean.set.faceOffsets[f];
      if (reversed)
      {
        twice.face({ ids[0], ids[2], ids[1] });
      }
      else
      {
        twice.face({ ids[0], ids[1], ids[2] });
      }
    }
    const PreparedMesh prepared = prepareMesh(twice.view(), 30.0);
    EXPECT_EQ(prepared.droppedTriangles, 12u) << reversed;
    EXPECT_EQ(prepared.creaseEdges, 12u) << reversed;
    EXPECT_EQ(prepared.nonManifoldEdges, 0u) << reversed;
    EXPECT_EQ(prepared.eulerCharacteristic, 2) << reversed;
    const SurfelizeResult result = surfelize(twice.view(), options);
    EXPECT_EQ(result.surfels.points, reference.surfels.points) << reversed;
    EXPECT_EQ(result.surfels.normals, reference.surfels.normals) << reversed;
  }
}

TEST(Surfelizer, FlatSquareHasNoCreasesAndStaysInside)
{
  const Mesh m = square(4);
  const PreparedMesh prepared = prepareMesh(m.view(), 30.0);
  EXPECT_EQ(prepared.triangles.size(), 32u); // quads fan-triangulated
  EXPECT_EQ(prepared.creaseEdges, 0u);
  EXPECT_EQ(prepared.boundaryEdges, 16u);
  SurfelizeOptions options;
  options.LatticeSpacing = 0.01;
  options.OverEdgeError = 0.001;
  const SurfelizeResult result = surfelize(m.view(), options);
  const double eMax = options.OverEdgeError * std::sqrt(2.0);
  double worstOver = 0.0, worstTilt = 0.0;
  for (std::size_t i = 0; i < result.surfels.size(); ++i)
  {
    const Vector3d p = at(result.surfels.points, i), n = at(result.surfels.normals, i);
    const double r = result.surfels.radii[i];
    EXPECT_EQ(p.z(), 0.0f);
    worstTilt = std::max(worstTilt, 1.0 - n.z()); // all +z: the input's orientation
    worstOver = std::max({ worstOver, r - p.x(), p.x() + r - 1.0, r - p.y(), p.y() + r - 1.0 });
  }
  EXPECT_LT(worstTilt, 1e-6);
  EXPECT_LE(worstOver, eMax * (1 + 1e-4));
  const SurfelQuality q = measureQuality(prepared, result.surfels, quickQuality());
  EXPECT_EQ(q.coverage, 1.0);
  EXPECT_LE(q.featureMax, eMax);
  // Interior vertices are flat: they carry vertex disks (the mesh is coarser than the lattice).
  EXPECT_GT(result.vertexSurfels, 0u);
}

TEST(Surfelizer, MeshesFinerThanTheLatticeTakeVertexDisks)
{
  // A square of 150 x 150 quads (45,000 triangles, their edges within r_max) on lattices
  // coarser than its triangles: the lattice alone gives every triangle a surfel of its
  // own, so a coarser lattice gave no fewer surfels. Its flat interior vertices now carry
  // disks that hold their triangles.
  const Mesh m = square(150);
  const PreparedMesh prepared = prepareMesh(m.view(), 30.0);
  std::size_t previous = std::numeric_limits<std::size_t>::max();
  for (const double spacing : { 0.02, 0.03, 0.05 })
  {
    SurfelizeOptions options;
    options.LatticeSpacing = spacing;
    const SurfelizeResult result = surfelize(m.view(), options);
    // The boundary's feature rows aside.
    const std::size_t inside = result.vertexSurfels + result.latticeSurfels;
    EXPECT_LT(inside, prepared.triangles.size() * 3 / 4) << spacing;
    EXPECT_LE(inside, previous) << spacing;
    previous = inside;
    EXPECT_EQ(measureQuality(prepared, result.surfels, quickQuality()).coverage, 1.0) << spacing;
  }
}

TEST(Surfelizer, ConcavePolygonsAreTriangulatedInsideThemselves)
{
  // An L-shaped hexagon (the unit square without its upper right quarter), its corner
  // list starting at each of four corners: a fan from a corner beside the notch covers
  // part of it (libcgal-demo's corner_poly.off came out with area 24 instead of 22). Ear clipping
  // gives 4 triangles of total area 3/4, and no surfel lies in the notch.
  const double corners[6][2] = { { 0.5, 0.5 }, { 0.5, 1 }, { 0, 1 }, { 0, 0 }, { 1, 0 }, { 1, 0.5 } };
  for (int start : { 0, 1, 3, 5 })
  {
    Mesh m;
    for (int k = 0; k < 6; ++k)
    {
      m.point(corners[(start + k) % 6][0], corners[(start + k) % 6][1], 0.0);
    }
    m.face({ 0, 1, 2, 3, 4, 5 });
    const PreparedMesh prepared = prepareMesh(m.view(), 30.0);
    ASSERT_EQ(prepared.triangles.size(), 4u) << start;
    double area = 0.0;
    for (double a : prepared.areas)
    {
      area += a;
    }
    EXPECT_NEAR(area, 0.75, 1e-9) << start;
    SurfelizeOptions options;
    options.LatticeSpacing = 0.01;
    const SurfelizeResult result = surfelize(m.view(), options);
    const std::size_t inNotch = countSurfels(
      result.surfels, [](const Vector3d& p, const Vector3d&) { return p.x() > 0.5 + 1e-6 && p.y() > 0.5 + 1e-6; });
    EXPECT_EQ(inNotch, 0u) << start;
    EXPECT_EQ(measureQuality(prepared, result.surfels, quickQuality()).coverage, 1.0) << start;
  }
}

TEST(Surfelizer, OpenCylinderHasTwoBoundaryLoops)
{
  const Mesh m = cylinder(32, 4);
  const PreparedMesh prepared = prepareMesh(m.view(), 30.0);
  EXPECT_EQ(prepared.creaseEdges, 0u); // 11.25 degrees between neighbouring strips
  EXPECT_EQ(prepared.boundaryEdges, 64u);
  // The boundary edges form two closed loops: every endpoint has degree 2, and the
  // loops split by z.
  std::map<std::uint32_t, int> degree;
  std::set<float> heights;
  for (const auto& e : prepared.featureEdges)
  {
    ++degree[e[0]];
    ++degree[e[1]];
    EXPECT_EQ(m.set.points[3 * e[0] + 2], m.set.points[3 * e[1] + 2]);
    heights.insert(m.set.points[3 * e[0] + 2]);
  }
  EXPECT_EQ(degree.size(), 64u);
  for (const auto& [v, d] : degree)
  {
    EXPECT_EQ(d, 2) << "vertex " << v;
  }
  EXPECT_EQ(heights, (std::set<float>{ 0.f, 2.f }));

  SurfelizeOptions options;
  options.LatticeSpacing = 0.01;
  const SurfelizeResult result = surfelize(m.view(), options);
  const SurfelQuality q = measureQuality(prepared, result.surfels, quickQuality());
  EXPECT_EQ(q.coverage, 1.0);
  EXPECT_LE(q.featureMax, options.OverEdgeError);
  std::size_t inward = 0;
  for (std::size_t i = 0; i < result.surfels.size(); ++i)
  {
    const Vector3d p = at(result.surfels.points, i), n = at(result.surfels.normals, i);
    inward += n.x() * p.x() + n.y() * p.y() <= 0.0;
  }
  EXPECT_EQ(inward, 0u); // open: the input's (outward) orientation is kept
}

TEST(Surfelizer, BrokenMeshesAreHandled)
{
  Mesh m = square(1); // two triangles of the unit square (as one quad)
  m.point(0.5, 0.0, 0.0); // 4: on the edge (0, 1): a zero-area triangle
  m.point(0.5, 0.5, 1.0); // 5: a fin on the diagonal (0, 3): non-manifold edge
  m.face({ 0, 4, 1 });    // zero area (collinear)
  m.face({ 2, 2, 3 });    // repeated vertex
  m.face({ 0, 3, 5 });    // third triangle on the diagonal 0-3
  const PreparedMesh prepared = prepareMesh(m.view(), 30.0);
  EXPECT_EQ(prepared.droppedTriangles, 2u);
  EXPECT_EQ(prepared.nonManifoldEdges, 1u);
  EXPECT_EQ(prepared.triangles.size(), 3u);
  SurfelizeOptions options;
  options.LatticeSpacing = 0.02;
  const SurfelizeResult result = surfelize(m.view(), options);
  EXPECT_GT(result.surfels.size(), 0u);
  EXPECT_EQ(measureQuality(prepared, result.surfels, quickQuality()).coverage, 1.0);
}

TEST(Surfelizer, BadInputIsRejectedWithOneMessage)
{
  Mesh m = square(1);
  SurfelSet points = m.set;
  points.faceOffsets.clear();
  points.faceIndices.clear();
  iotest::expectError([&] { surfelize(meshView(points)); }, { "no faces" });
  Mesh outOfRange = square(1);
  outOfRange.face({ 0, 1, 9 });
  iotest::expectError([&] { surfelize(outOfRange.view()); }, { "face 1", "vertex 9", "4 points" });
  Mesh nan = square(1);
  nan.set.points[4] = std::numeric_limits<float>::quiet_NaN();
  iotest::expectError([&] { surfelize(nan.view()); }, { "point 1", "NaN" });
  Mesh flat;
  flat.point(0, 0, 0);
  flat.point(1, 0, 0);
  flat.point(2, 0, 0);
  flat.face({ 0, 1, 2 });
  iotest::expectError([&] { surfelize(flat.view()); }, { "no triangle of non-zero area" });
  Mesh sliver; // area 5e-10: not zero, but no surfel fits
  sliver.point(0, 0, 0);
  sliver.point(1, 0, 0);
  sliver.point(0.5, 1e-9, 0);
  sliver.face({ 0, 1, 2 });
  iotest::expectError([&] { surfelize(sliver.view()); }, { "no surfel could be placed", "1 triangles", "5e-10" });
  SurfelizeOptions bad;
  bad.MinRadius = 0.1;
  bad.MaxRadius = 0.01;
  iotest::expectError([&] { surfelize(m.view(), bad); }, { "radius range" });
  SurfelizeOptions tiny;
  tiny.LatticeSpacing = 1e-6; // 5e11 pixels on the unit square
  iotest::expectError([&] { surfelize(m.view(), tiny); }, { "lattice spacing", "more than the 200000000 allowed" });
}

TEST(Surfelizer, ColoursAreInterpolated)
{
  // Red grows with x from 0 to 200: each surfel's red is 200 x (within rounding).
  Mesh m = square(1);
  m.set.colors = { 0, 7, 9, 200, 7, 9, 0, 7, 9, 200, 7, 9 }; // points (0,0) (1,0) (0,1) (1,1)
  SurfelizeOptions options;
  options.LatticeSpacing = 0.05;
  const SurfelizeResult result = surfelize(m.view(), options);
  ASSERT_EQ(result.surfels.colors.size(), 3 * result.surfels.size());
  for (std::size_t i = 0; i < result.surfels.size(); ++i)
  {
    EXPECT_NEAR(result.surfels.colors[3 * i], 200.0 * result.surfels.points[3 * i], 1.01);
    EXPECT_EQ(result.surfels.colors[3 * i + 1], 7);
    EXPECT_EQ(result.surfels.colors[3 * i + 2], 9);
  }
  // Face colours: constant per face (the two triangles of the quad share one face).
  Mesh faces = cube();
  std::vector<std::uint8_t> faceColors;
  for (int f = 0; f < 12; ++f)
  {
    faceColors.insert(faceColors.end(), { std::uint8_t(20 * f), 1, 2 });
  }
  MeshView view = faces.view();
  view.faceColors = faceColors.data();
  const SurfelizeResult colored = surfelize(view, options);
  ASSERT_EQ(colored.surfels.colors.size(), 3 * colored.surfels.size());
  for (std::size_t i = 0; i < colored.surfels.size(); ++i)
  {
    // Face f of the cube list lies on a known side: its colour 20 f names it.
    const Vector3d p = at(colored.surfels.points, i);
    const int f = colored.surfels.colors[3 * i] / 20;
    ASSERT_LT(f, 12);
    const double side[6] = { p.z(), 1 - p.z(), p.y(), 1 - p.y(), 1 - p.x(), p.x() };
    EXPECT_LT(side[f / 2], 1e-6) << "surfel " << i << " coloured as face " << f;
  }
}

TEST(Surfelizer, TargetCountIsMetWithinTenPercent)
{
  const Mesh m = cylinder(64, 16);
  for (std::size_t target : { 50000u, 200000u })
  {
    SurfelizeOptions options;
    options.UseTargetCount = true;
    options.TargetCount = target;
    const SurfelizeResult result = surfelize(m.view(), options);
    EXPECT_NEAR(double(result.surfels.size()), double(target), 0.1 * target);
  }
  // Half the spacing, more than twice the surfels (the lattice goes with 1 / h^2).
  SurfelizeOptions coarse, fine;
  coarse.LatticeSpacing = 0.01;
  fine.LatticeSpacing = 0.005;
  EXPECT_GT(surfelize(m.view(), fine).surfels.size(), 2 * surfelize(m.view(), coarse).surfels.size());
}

TEST(Surfelizer, LowTargetOnAFeatureHeavyMeshRelaxesTheFeatureBudget)
{
  const Mesh m = corrugated(20, 10);
  const PreparedMesh prepared = prepareMesh(m.view(), 30.0);
  ASSERT_EQ(prepared.creaseEdges, 39u * 10u);
  // The coarsest lattice (radius r_max) with the rows at e_max: far more than wanted.
  SurfelizeOptions coarsest;
  coarsest.LatticeSpacing = std::sqrt(2.0) * coarsest.MaxRadius;
  const std::size_t floor = surfelize(m.view(), coarsest).surfels.size();
  const std::size_t target = 15000;
  ASSERT_GT(floor, 2 * target);

  SurfelizeOptions options;
  options.UseTargetCount = true;
  options.TargetCount = target;
  const SurfelizeResult result = surfelize(m.view(), options);
  EXPECT_NEAR(double(result.surfels.size()), double(target), 0.1 * target);
  EXPECT_GT(result.featureRelaxation, 1.0);
  EXPECT_NEAR(result.overEdgeError, result.featureRelaxation * options.OverEdgeError * prepared.diagonal,
    1e-12 * prepared.diagonal);
  EXPECT_NEAR(result.maxRadius, result.featureRelaxation * options.MaxRadius * prepared.diagonal,
    1e-12 * prepared.diagonal);
  // Still a cover, and the creases within the e_max used.
  const SurfelQuality q = measureQuality(prepared, result.surfels, quickQuality());
  EXPECT_EQ(q.coverage, 1.0);
  EXPECT_LE(q.featureMax * prepared.diagonal, result.overEdgeError * (1 + 1e-4));

  // A target the lattice reaches leaves e_max and r_max alone.
  options.TargetCount = 2 * floor;
  const SurfelizeResult fine = surfelize(m.view(), options);
  EXPECT_NEAR(double(fine.surfels.size()), double(options.TargetCount), 0.1 * options.TargetCount);
  EXPECT_EQ(fine.featureRelaxation, 1.0);
  EXPECT_EQ(fine.overEdgeError, options.OverEdgeError * prepared.diagonal);
}

// How many surfels share their centre with an earlier one (bit for bit).
std::size_t repeatedCentres(const SurfelSet& s)
{
  std::set<std::array<float, 3>> seen;
  std::size_t repeated = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    repeated += !seen.insert({ s.points[3 * i], s.points[3 * i + 1], s.points[3 * i + 2] }).second;
  }
  return repeated;
}

TEST(Surfelizer, NoTwoSurfelsShareACentre)
{
  // The eSIG rejects duplicate points. They came from disks on an edge that both of its
  // triangles placed (small obtuse triangles of split quads, each covered by the midpoint
  // disk of their common longest edge: the sheared sheet on a coarse lattice; small right
  // triangles, whose circumcentre lies on that edge: the split squares; corner runs
  // on an edge left unpreserved) and from the two rows meeting on a corner's bisector
  // where both edges are preserved (the cube's and the corrugated sheet's corners).
  struct Case
  {
    const char* Name;
    Mesh M;
    double Spacing;
  };
  // Right triangles (squares split in two, in a tilted plane): each one's circumcentre is
  // the midpoint of its hypotenuse, which the triangle across shares.
  const Mesh squares = grid(17, 17, [](int i, int j) { return Vector3d(i / 17.0, 0.6 * j / 17.0, 0.8 * j / 17.0); });
  const Case cases[] = { { "cube", cube(), 0.02 }, { "sheared sheet", shearedSheet(20), 0.1 },
    { "corrugated", corrugated(20, 10), 0.005 }, { "split squares", squares, 0.1 } };
  for (const Case& c : cases)
  {
    SurfelizeOptions options;
    options.LatticeSpacing = c.Spacing;
    const SurfelizeResult result = surfelize(c.M.view(), options);
    ASSERT_GT(result.surfels.size(), 0u) << c.Name;
    EXPECT_EQ(repeatedCentres(result.surfels), 0u) << c.Name << ": " << result.surfels.size() << " surfels";
    const SurfelQuality q = measureQuality(prepareMesh(c.M.view(), options.CreaseAngle), result.surfels, quickQuality());
    EXPECT_EQ(q.coverage, 1.0) << c.Name;
  }
}

TEST(Surfelizer, BeatsPerVertexSurfelsOnTheCube)
{
  // Per-vertex disks sit at the corners with diagonal normals: they miss most of each
  // face in its plane.
  const Mesh m = cube();
  const PreparedMesh prepared = prepareMesh(m.view(), 30.0);
  const SurfelSet naive = perVertexSurfels(prepared);
  EXPECT_EQ(naive.size(), 8u);
  SurfelizeOptions options;
  options.LatticeSpacing = 0.05;
  const QualityOptions qo = quickQuality();
  const SurfelQuality ours = measureQuality(prepared, surfelize(m.view(), options).surfels, qo);
  const SurfelQuality theirs = measureQuality(prepared, naive, qo);
  EXPECT_LT(theirs.coverage, 0.5);
  EXPECT_LT(ours.sampleRms, 0.01 * theirs.sampleRms);
  // Corner normals are at least 54.7 degrees off every face (exactly that for a
  // symmetric corner; the triangulation weights some faces twice).
  EXPECT_GT(theirs.normalMaxDegrees, std::acos(1.0 / std::sqrt(3.0)) * 180.0 / Pi - 0.5);
  EXPECT_LT(ours.normalMaxDegrees, 1e-3);
}

TEST(SurfelQuality, KnownAnswersOnTheSquare)
{
  const Mesh m = square(1);
  const PreparedMesh prepared = prepareMesh(m.view(), 30.0);
  QualityOptions qo = quickQuality();
  qo.Samples = 50000;
  SurfelSet one;
  one.points = { 0.5f, 0.5f, 0.f };
  one.normals = { 0.f, 0.f, 1.f };
  // The inscribed disk covers pi / 4 of the square, the circumscribed one all of it.
  one.radii = { 0.5f };
  SurfelQuality q = measureQuality(prepared, one, qo);
  EXPECT_NEAR(q.coverage, Pi / 4, 0.01);
  EXPECT_EQ(q.featureSamples, 5000u); // the 4 boundary edges
  EXPECT_NEAR(q.featureMax, (std::sqrt(0.5) - 0.5) / std::sqrt(2.0), 1e-3); // the corners
  one.radii = { float(std::sqrt(0.5)) + 1e-6f };
  q = measureQuality(prepared, one, qo);
  EXPECT_EQ(q.coverage, 1.0);
  EXPECT_EQ(q.sampleMax, 0.0);
  // Lifted by 0.1: every sample is 0.1 off (outside the tolerance), the centre too.
  one.points[2] = 0.1f;
  q = measureQuality(prepared, one, qo);
  EXPECT_EQ(q.coverage, 0.0);
  EXPECT_NEAR(q.sampleRms, 0.1 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(q.centreMax, 0.1 / std::sqrt(2.0), 1e-6);
  // Tilted by 30 degrees about x.
  one.points[2] = 0.f;
  one.normals = { 0.f, float(std::sin(Pi / 6)), float(std::cos(Pi / 6)) };
  q = measureQuality(prepared, one, qo);
  EXPECT_NEAR(q.normalMaxDegrees, 30.0, 1e-3);
  EXPECT_NEAR(q.normalRmsDegrees, 30.0, 1e-3);
}

TEST(Surfelizer, TetrahedronCreasesJoinTheGraph)
{
  // A regular tetrahedron's faces turn by 109.5 degrees at each edge, beyond the eSIG's
  // MaxNormalAngle (100): the crease rows of two faces meet only through the sharp-crease
  // test. With it the graph is one piece and the graph distance between points of two
  // faces is close to the exact one, the straight line over the unfolded pair of faces.
  Mesh m;
  const Vector3d corner[4] = { { 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 }, { -1, -1, 1 } };
  for (const Vector3d& c : corner)
  {
    m.point(c.x(), c.y(), c.z());
  }
  m.face({ 0, 1, 2 });
  m.face({ 0, 3, 1 });
  m.face({ 0, 2, 3 });
  m.face({ 1, 3, 2 });
  SurfelizeOptions options;
  options.LatticeSpacing = 0.02;
  const SurfelSet surfels = surfelize(m.view(), options).surfels;
  auto nearest = [&](const Vector3d& q) {
    std::uint32_t best = 0;
    for (std::uint32_t i = 1; i < surfels.size(); ++i)
    {
      const Vector3d p(surfels.points[3 * i], surfels.points[3 * i + 1], surfels.points[3 * i + 2]);
      const Vector3d b(surfels.points[3 * best], surfels.points[3 * best + 1], surfels.points[3 * best + 2]);
      best = (p - q).squaredNorm() < (b - q).squaredNorm() ? i : best;
    }
    return best;
  };
  auto at = [&](std::uint32_t i) {
    return Vector3d(surfels.points[3 * i], surfels.points[3 * i + 1], surfels.points[3 * i + 2]);
  };
  // Faces 0-1-2 and 0-3-1 share the edge 0-1. Points a third of the way from the
  // centroids toward their far corners, so that the unfolded straight line crosses the
  // shared edge inside it.
  const Vector3d e0 = corner[0], e1 = corner[1];
  const std::uint32_t s = nearest((corner[0] + corner[1] + 3 * corner[2]) / 5);
  const std::uint32_t t = nearest((corner[0] + corner[1] + 3 * corner[3]) / 5);
  // Unfold t's face about the shared edge into the plane of s's face.
  const Vector3d along = (e1 - e0).normalized();
  auto offEdge = [&](const Vector3d& p) { return (p - e0) - (p - e0).dot(along) * along; };
  const Vector3d away = -offEdge(corner[2]).normalized();
  const Vector3d unfolded = e0 + (at(t) - e0).dot(along) * along + offEdge(at(t)).norm() * away;
  const double exact = (at(s) - unfolded).norm();

  SurfelGraphOptions go;
  const SurfelGraph graph = SurfelGraph::build(surfels.view(), go);
  EXPECT_EQ(graph.componentCount(), 1u);
  const double length = distanceField(graph, { s })[t];
  // (chords across a convex crease pass under it, so the graph may also come out short)
  EXPECT_NEAR(length / exact, 1.0, 0.05) << "exact " << exact << ", graph " << length;

  go.JoinSharpCreases = false; // the thesis' eSIG: each face is a piece of its own
  const SurfelGraph split = SurfelGraph::build(surfels.view(), go);
  EXPECT_EQ(split.componentCount(), 4u);
  EXPECT_TRUE(std::isinf(distanceField(split, { s })[t]));
}
