// SPDX-License-Identifier: BSD-3-Clause
#include "common/Error.h"
#include "surfaces/AnalyticSurfaces.h"
#include "surfaces/MeshSurfels.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

using namespace surfelkit;

namespace
{
Eigen::Vector3d point(const SurfelSet& s, std::int64_t i)
{
  return Eigen::Vector3d(s.points[3 * i], s.points[3 * i + 1], s.points[3 * i + 2]);
}

// Signed volume enclosed by the triangles (divergence theorem): positive for outward faces.
double enclosedVolume(const SurfelSet& s)
{
  double volume = 0;
  for (std::size_t f = 0; f < s.faceCount(); ++f)
  {
    const std::int64_t* v = &s.faceIndices[s.faceOffsets[f]];
    volume += point(s, v[0]).dot(point(s, v[1]).cross(point(s, v[2]))) / 6;
  }
  return volume;
}
} // namespace

// makeSphere(0) is the octahedron |x| + |y| + |z| = 1 with its six vertices on the axes:
// the split mesh must be the same surface, so every vertex stays on it and the enclosed
// volume (4/3, outward) does not change.
TEST(SplitTriangles, KeepsTheSurfaceAndTheOldVertexIds)
{
  const SurfelSet octahedron = makeSphere(0);
  ASSERT_EQ(octahedron.size(), 6u);
  ASSERT_EQ(octahedron.faceCount(), 8u);
  const SurfelSet split = splitTriangles(octahedron, 2);
  EXPECT_EQ(split.size(), 66u); // 6 + 12 edge midpoints, then + 48
  EXPECT_EQ(split.faceCount(), 128u);
  EXPECT_TRUE(split.normals.empty());
  EXPECT_TRUE(split.radii.empty());
  for (std::size_t i = 0; i < octahedron.size(); ++i)
  {
    EXPECT_EQ(point(split, i), point(octahedron, i)) << "vertex " << i;
  }
  for (std::size_t i = 0; i < split.size(); ++i)
  {
    EXPECT_NEAR(point(split, i).lpNorm<1>(), 1.0, 1e-6) << "vertex " << i;
  }
  // The first split adds the edge midpoints, e.g. (0.5, 0, -0.5).
  const SurfelSet once = splitTriangles(octahedron, 1);
  ASSERT_EQ(once.size(), 18u);
  for (std::size_t i = 6; i < once.size(); ++i)
  {
    const Eigen::Vector3d m = point(once, i).cwiseAbs();
    EXPECT_EQ((m.array() == 0.5).count(), 2) << "vertex " << i << ": " << m.transpose();
    EXPECT_EQ((m.array() == 0.0).count(), 1) << "vertex " << i;
  }
  EXPECT_NEAR(enclosedVolume(octahedron), 4.0 / 3.0, 1e-6);
  EXPECT_NEAR(enclosedVolume(split), 4.0 / 3.0, 1e-6);
}

TEST(SplitTriangles, ZeroTimesReturnsTheMeshAsItIs)
{
  const SurfelSet octahedron = makeSphere(0);
  const SurfelSet same = splitTriangles(octahedron, 0);
  EXPECT_EQ(same.points, octahedron.points);
  EXPECT_EQ(same.normals, octahedron.normals);
  EXPECT_EQ(same.faceIndices, octahedron.faceIndices);
}

TEST(SplitTriangles, RefusesAVertexIdOutOfRange)
{
  SurfelSet triangle;
  triangle.points = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
  triangle.faceOffsets = { 0, 3 };
  triangle.faceIndices = { 0, 1, 3 };
  try
  {
    splitTriangles(triangle, 1);
    FAIL() << "a face with vertex 3 of 3 was split";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("vertex id 3, out of range"), std::string::npos) << e.what();
  }
}

TEST(SplitTriangles, RefusesAFaceThatIsNotATriangle)
{
  SurfelSet quad;
  quad.points = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 };
  quad.faceOffsets = { 0, 4 };
  quad.faceIndices = { 0, 1, 2, 3 };
  try
  {
    splitTriangles(quad, 1);
    FAIL() << "a quad was split";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("face 0 is not a triangle"), std::string::npos) << e.what();
  }
}

TEST(MeshSurfels, ConcavePolygonsGiveEveryCornerItsSurfel)
{
  // An L-shaped hexagon in the z = 0 plane, its corner list starting at each of four
  // corners. The fan from a corner beside the notch (start 1) has a triangle turned the
  // wrong way, whose weight cancelled corner 4's normal (refused as "in no face"), and
  // one across the notch, which gave radii of 0.625. Ear-clipped, every corner gets a
  // surfel facing +z, its disk no larger than the L's largest triangle needs (half the
  // diagonal of a 1 x 0.5 rectangle).
  const double corners[6][2] = { { 0.5, 0.5 }, { 0.5, 1 }, { 0, 1 }, { 0, 0 }, { 1, 0 }, { 1, 0.5 } };
  for (int start : { 0, 1, 3, 5 })
  {
    SurfelSet mesh;
    for (int k = 0; k < 6; ++k)
    {
      mesh.points.insert(mesh.points.end(),
        { float(corners[(start + k) % 6][0]), float(corners[(start + k) % 6][1]), 0.f });
    }
    mesh.faceOffsets = { 0, 6 };
    mesh.faceIndices = { 0, 1, 2, 3, 4, 5 };
    const SurfelSet s = surfelsFromMesh(mesh);
    ASSERT_EQ(s.size(), 6u) << start;
    for (std::size_t i = 0; i < 6; ++i)
    {
      EXPECT_NEAR(s.normals[3 * i + 2], 1.0, 1e-6) << start << ", corner " << i;
      EXPECT_LE(s.radii[i], 0.5 * std::sqrt(1.25) + 1e-6) << start << ", corner " << i;
    }
  }
}
