// SPDX-License-Identifier: BSD-3-Clause
#include "common/Error.h"
#include "common/KdTree.h"
#include "surfaces/AnalyticSurfaces.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

using namespace surfelkit;
using Eigen::Vector3d;

namespace
{
constexpr double Pi = 3.14159265358979323846;

Vector3d point(const SurfelSet& s, std::size_t i)
{
  return Vector3d(s.points[3 * i], s.points[3 * i + 1], s.points[3 * i + 2]);
}

Vector3d normal(const SurfelSet& s, std::size_t i)
{
  return Vector3d(s.normals[3 * i], s.normals[3 * i + 1], s.normals[3 * i + 2]);
}

double polylineLength(const std::vector<Vector3d>& path)
{
  double length = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
  {
    length += (path[i] - path[i - 1]).norm();
  }
  return length;
}

// Is q within distance r_i of some surfel centre and within r_i of its disk plane?
bool covered(const SurfelSet& s, const KdTree& tree, const Vector3d& q, float maxRadius)
{
  const float qf[3] = { float(q.x()), float(q.y()), float(q.z()) };
  bool hit = false;
  tree.forEachWithin(qf, maxRadius, [&](std::uint32_t i, float) {
    const Vector3d d = q - point(s, i);
    const Vector3d n = normal(s, i).normalized();
    const Vector3d inPlane = d - d.dot(n) * n;
    if (inPlane.norm() <= s.radii[i] * (1 + 1e-6) && std::abs(d.dot(n)) <= s.radii[i])
    {
      hit = true;
    }
  });
  return hit;
}
} // namespace

TEST(AnalyticSurfaces, SphereCountsPerLevel)
{
  const std::size_t expected[] = { 258, 1026, 4098, 16386, 65538 };
  for (int level = 3; level <= 7; ++level)
  {
    const SurfelSet s = makeSphere(level);
    EXPECT_EQ(s.size(), expected[level - 3]) << "level " << level;
    // Euler: a closed triangulated sphere has 2V - 4 faces.
    EXPECT_EQ(s.faceCount(), 2 * s.size() - 4) << "level " << level;
  }
  EXPECT_EQ(makeSphere(0).size(), 6u);
  EXPECT_THROW(makeSphere(10), Error);
  EXPECT_THROW(makeSphere(-1), Error);
  EXPECT_THROW(makeSphere(3, 0.0), Error);
}

TEST(AnalyticSurfaces, SpherePointsNormalsAndMesh)
{
  const double radius = 2.5;
  const SurfelSet s = makeSphere(5, radius);
  std::set<std::pair<std::int64_t, std::int64_t>> edges;
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    ASSERT_NEAR(point(s, i).norm(), radius, 1e-6 * radius);
    ASSERT_NEAR(normal(s, i).norm(), 1.0, 1e-6);
    ASSERT_GT(normal(s, i).dot(point(s, i).normalized()), 1 - 1e-6);
  }
  // Every triangle is outward oriented, and the mesh is closed: each edge is used twice,
  // once in each direction.
  for (std::size_t f = 0; f < s.faceCount(); ++f)
  {
    ASSERT_EQ(s.faceOffsets[f + 1] - s.faceOffsets[f], 3);
    const std::int64_t* t = &s.faceIndices[s.faceOffsets[f]];
    const Vector3d a = point(s, t[0]), b = point(s, t[1]), c = point(s, t[2]);
    ASSERT_GT((b - a).cross(c - a).dot(a + b + c), 0.0) << "face " << f;
    for (int e = 0; e < 3; ++e)
    {
      ASSERT_TRUE(edges.insert({ t[e], t[(e + 1) % 3] }).second);
    }
  }
  for (const auto& e : edges)
  {
    ASSERT_TRUE(edges.count({ e.second, e.first })) << e.first << "-" << e.second;
  }
  // No two samples coincide. Loop's masks shrink the rings around the six valence-4
  // vertices by 3/8 per level (their subdominant eigenvalue) instead of 1/2, so the
  // spread of the radii grows by about 4/3 per level: 4.0 at level 5.
  float rmin = 1e30f, rmax = 0;
  for (float r : s.radii)
  {
    rmin = std::min(rmin, r);
    rmax = std::max(rmax, r);
  }
  EXPECT_GT(rmin, 0.f);
  EXPECT_LT(rmax / rmin, 4.5f);
  EXPECT_GT(rmax / rmin, 3.5f);
}

TEST(AnalyticSurfaces, RadiiReachTriangulationNeighbours)
{
  const SurfelSet s = makeSphere(3);
  std::vector<double> farthest(s.size(), 0.0);
  for (std::size_t f = 0; f < s.faceCount(); ++f)
  {
    const std::int64_t* t = &s.faceIndices[3 * f];
    for (int e = 0; e < 3; ++e)
    {
      const double d = (point(s, t[e]) - point(s, t[(e + 1) % 3])).norm();
      farthest[t[e]] = std::max(farthest[t[e]], d);
      farthest[t[(e + 1) % 3]] = std::max(farthest[t[(e + 1) % 3]], d);
    }
  }
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    EXPECT_NEAR(s.radii[i], farthest[i], 1e-6);
  }
}

TEST(AnalyticSurfaces, PlaneGrid)
{
  const SurfelSet s = makePlane(50, 50, 1.0);
  ASSERT_EQ(s.size(), 2500u);
  EXPECT_EQ(s.faceCount(), 2u * 49 * 49);
  const double h = 1.0 / 49;
  // Row-major from (-0.5, -0.5): neighbours along x and y are h apart.
  EXPECT_NEAR(point(s, 0).x(), -0.5, 1e-7);
  EXPECT_NEAR(point(s, 2499).y(), 0.5, 1e-7);
  EXPECT_NEAR((point(s, 1) - point(s, 0)).norm(), h, 1e-7);
  EXPECT_NEAR((point(s, 50) - point(s, 0)).norm(), h, 1e-7);
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    ASSERT_EQ(point(s, i).z(), 0.0);
    ASSERT_EQ(normal(s, i), Vector3d(0, 0, 1));
  }
  // Interior samples reach their diagonal neighbour.
  EXPECT_NEAR(s.radii[51], h * std::sqrt(2.0), 1e-6);
  // Non-square grids keep square cells; the longer side is `size` long.
  const SurfelSet r = makePlane(11, 6, 2.0);
  EXPECT_EQ(r.size(), 66u);
  EXPECT_NEAR(point(r, 10).x() - point(r, 0).x(), 2.0, 1e-6);
  EXPECT_NEAR(point(r, 65).y() - point(r, 0).y(), 1.0, 1e-6);
  EXPECT_THROW(makePlane(1, 5), Error);
}

TEST(AnalyticSurfaces, CylinderGrid)
{
  // Table 2.2: 50 m x 50 m, 5,002 surfels; Table 2.4: 30 m x 30 m, 12,060 surfels.
  const SurfelSet s = makeCylinder(122, 41, 50.0, 50.0);
  ASSERT_EQ(s.size(), 5002u);
  EXPECT_EQ(makeCylinder(201, 60, 30.0, 30.0).size(), 12060u);
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    const Vector3d p = point(s, i), n = normal(s, i);
    ASSERT_NEAR(std::hypot(p.x(), p.y()), 25.0, 1e-5);
    ASSERT_LE(std::abs(p.z()), 25.0 + 1e-5);
    ASSERT_NEAR(n.norm(), 1.0, 1e-6);
    ASSERT_NEAR(n.z(), 0.0, 1e-7);
    ASSERT_GT(n.dot(Vector3d(p.x(), p.y(), 0).normalized()), 1 - 1e-6);
  }
  const double around = 2 * 25.0 * std::sin(Pi / 122), along = 50.0 / 40;
  EXPECT_NEAR((point(s, 1) - point(s, 0)).norm(), around, 1e-4);
  EXPECT_NEAR((point(s, 122) - point(s, 0)).norm(), along, 1e-5);
  // Spacing nearly square, and the seam closes: the last sample of a ring neighbours the first.
  EXPECT_NEAR(around / along, 1.0, 0.05);
  EXPECT_NEAR((point(s, 121) - point(s, 0)).norm(), around, 1e-4);
  EXPECT_NEAR(s.radii[122 * 20 + 7], std::hypot(around, along), 1e-4);
  EXPECT_EQ(s.faceCount(), 2u * 122 * 40);
}

TEST(AnalyticSurfaces, NoiseBoundedAndSeeded)
{
  const SurfelSet clean = makeSphere(5);
  SurfacePerturbation p;
  p.NoiseLevel = 50;
  p.Seed = 7;
  const SurfelSet a = makeSphere(5, 1.0, p), b = makeSphere(5, 1.0, p);
  p.Seed = 8;
  const SurfelSet c = makeSphere(5, 1.0, p);
  ASSERT_EQ(a.size(), clean.size());
  double largest = 0;
  std::size_t differentFromOtherSeed = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    // Shifted along the radial normal only, by at most r / 2.
    const double shift = point(a, i).norm() - 1.0;
    ASSERT_LE(std::abs(shift), 0.5 * clean.radii[i] + 1e-6);
    ASSERT_NEAR((point(a, i) - point(clean, i)).norm(), std::abs(shift), 1e-5);
    largest = std::max(largest, std::abs(shift) / clean.radii[i]);
    ASSERT_EQ(point(a, i), point(b, i));
    differentFromOtherSeed += point(a, i) != point(c, i);
  }
  // U[-r/2, r/2] over 4,098 samples reaches close to the bound.
  EXPECT_GT(largest, 0.49);
  EXPECT_GT(differentFromOtherSeed, a.size() * 99 / 100);

  p.NoiseLevel = 100;
  const SurfelSet plane = makePlane(30, 30, 1.0, p);
  double planeLargest = 0;
  for (std::size_t i = 0; i < plane.size(); ++i)
  {
    ASSERT_LE(std::abs(point(plane, i).z()), plane.radii[i] * (1 + 1e-6));
    planeLargest = std::max(planeLargest, std::abs(point(plane, i).z()) / plane.radii[i]);
  }
  EXPECT_GT(planeLargest, 0.95);
}

TEST(AnalyticSurfaces, NormalJitterWithinAngle)
{
  SurfacePerturbation p;
  p.NormalJitter = 10;
  p.Seed = 3;
  const SurfelSet s = makeCylinder(60, 20, 30, 30, p);
  const SurfelSet clean = makeCylinder(60, 20, 30, 30);
  double largest = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    ASSERT_NEAR(normal(s, i).norm(), 1.0, 1e-6);
    ASSERT_EQ(point(s, i), point(clean, i)); // jitter leaves the centres alone
    const double angle = std::acos(std::min(1.0, normal(s, i).dot(normal(clean, i)))) * 180 / Pi;
    ASSERT_LE(angle, 10.0 + 1e-3);
    largest = std::max(largest, angle);
  }
  EXPECT_GT(largest, 9.5);
  // The noise stream is independent of the jitter stream.
  SurfacePerturbation both = p;
  both.NoiseLevel = 50;
  SurfacePerturbation noiseOnly;
  noiseOnly.NoiseLevel = 50;
  noiseOnly.Seed = 3;
  const SurfelSet x = makeCylinder(60, 20, 30, 30, both), y = makeCylinder(60, 20, 30, 30, noiseOnly);
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    ASSERT_EQ(point(x, i), point(y, i));
  }
  p.NormalJitter = 200;
  EXPECT_THROW(makePlane(5, 5, 1, p), Error);
}

TEST(AnalyticSurfaces, Outliers)
{
  SurfacePerturbation p;
  p.OutlierFraction = 0.05;
  p.Seed = 11;
  const SurfelSet s = makeSphere(5, 1.0, p);
  const std::size_t n = 4098;
  ASSERT_EQ(s.size(), n + static_cast<std::size_t>(std::llround(0.05 * n)));
  ASSERT_EQ(s.radii.size(), s.size());
  ASSERT_EQ(s.normals.size(), 3 * s.size());
  double largest = 0;
  const float rmax = *std::max_element(s.radii.begin(), s.radii.end());
  for (std::size_t i = n; i < s.size(); ++i)
  {
    const double off = std::abs(point(s, i).norm() - 1.0);
    ASSERT_LE(off, 2 * s.radii[i] + 1e-6);
    largest = std::max(largest, off / s.radii[i]);
  }
  EXPECT_GT(largest, 1.5);
  EXPECT_LE(largest, 2.0 + 1e-4);
  EXPECT_GT(rmax, 0.f);
  // The triangulation covers the noise-free samples only.
  for (std::int64_t id : s.faceIndices)
  {
    ASSERT_LT(id, static_cast<std::int64_t>(n));
  }
}

TEST(AnalyticSurfaces, PlaneDisksCoverWithoutHoles)
{
  for (double noise : { 0.0, 50.0 })
  {
    SurfacePerturbation p;
    p.NoiseLevel = noise;
    p.Seed = 5;
    const SurfelSet s = makePlane(40, 40, 2.0, p);
    const KdTree tree(s.points.data(), s.size());
    const float rmax = *std::max_element(s.radii.begin(), s.radii.end());
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int q = 0; q < 5000; ++q)
    {
      const Vector3d x(u(rng), u(rng), 0.0);
      ASSERT_TRUE(covered(s, tree, x, 2 * rmax)) << "noise " << noise << " at " << x.transpose();
    }
  }
}

TEST(AnalyticSurfaces, SphereDisksCover)
{
  const SurfelSet s = makeSphere(4);
  const KdTree tree(s.points.data(), s.size());
  const float rmax = *std::max_element(s.radii.begin(), s.radii.end());
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g;
  for (int q = 0; q < 5000; ++q)
  {
    const Vector3d x = Vector3d(g(rng), g(rng), g(rng)).normalized();
    ASSERT_TRUE(covered(s, tree, x, 2 * rmax)) << x.transpose();
  }
}

TEST(AnalyticSurfaces, PlaneGeodesics)
{
  const Vector3d a(0, 0, 0), b(3, 4, 0);
  EXPECT_DOUBLE_EQ(planeGeodesicDistance(a, b), 5.0);
  const ExactGeodesic g = planeGeodesic(a, b, 101);
  ASSERT_EQ(g.path.size(), 101u);
  EXPECT_EQ(g.path.front(), a);
  EXPECT_EQ(g.path.back(), b);
  EXPECT_NEAR(polylineLength(g.path), 5.0, 1e-12);
  EXPECT_NEAR((g.path[50] - Vector3d(1.5, 2, 0)).norm(), 0.0, 1e-12);
  EXPECT_THROW(planeGeodesic(a, b, 1), Error);
}

TEST(AnalyticSurfaces, SphereGeodesics)
{
  const Vector3d x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  EXPECT_NEAR(sphereGeodesicDistance(x, y), Pi / 2, 1e-14);
  EXPECT_NEAR(sphereGeodesicDistance(x, -x), Pi, 1e-14);
  EXPECT_NEAR(sphereGeodesicDistance(x, x), 0.0, 1e-14);
  // Off-sphere points are projected radially; the radius scales the arc.
  EXPECT_NEAR(sphereGeodesicDistance(3 * x, 0.5 * z, 2.0), Pi, 1e-14);
  // 60 degrees: (1,0,0) to (1/2, sqrt(3)/2, 0).
  EXPECT_NEAR(sphereGeodesicDistance(x, Vector3d(0.5, std::sqrt(3.0) / 2, 0)), Pi / 3, 1e-14);
  // Nearly identical points: atan2 keeps the tiny angle exact.
  EXPECT_NEAR(sphereGeodesicDistance(x, Vector3d(1, 1e-9, 0)), 1e-9, 1e-20);

  for (const auto& ends : { std::make_pair(x, y), std::make_pair(x, Vector3d(-x)), std::make_pair(y, y),
         std::make_pair(Vector3d(1, 2, 3), Vector3d(-3, 1, -0.5)) })
  {
    const double radius = 1.5;
    const ExactGeodesic g = sphereGeodesic(ends.first, ends.second, radius, 2001);
    ASSERT_EQ(g.path.size(), 2001u);
    EXPECT_NEAR(g.length, sphereGeodesicDistance(ends.first, ends.second, radius), 1e-12);
    EXPECT_NEAR((g.path.front() - radius * ends.first.normalized()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((g.path.back() - radius * ends.second.normalized()).norm(), 0.0, 1e-12);
    for (const Vector3d& p : g.path)
    {
      ASSERT_NEAR(p.norm(), radius, 1e-12);
    }
    // A fine chord polyline approaches the arc length from below.
    EXPECT_NEAR(polylineLength(g.path), g.length, 1e-6 * std::max(1.0, g.length));
    EXPECT_LE(polylineLength(g.path), g.length + 1e-12);
    // Equal spacing in arc length.
    EXPECT_NEAR((g.path[1] - g.path[0]).norm(), (g.path[1000] - g.path[999]).norm(), 1e-12);
  }
  // Antipodal path: through a point a quarter turn away from both ends.
  const ExactGeodesic half = sphereGeodesic(z, -z, 1.0, 3);
  EXPECT_NEAR(half.path[1].z(), 0.0, 1e-12);
  EXPECT_THROW(sphereGeodesicDistance(Vector3d::Zero(), x), Error);
}

TEST(AnalyticSurfaces, CylinderGeodesics)
{
  const double r = 15.0;
  const auto at = [&](double angleDegrees, double z) {
    const double t = angleDegrees * Pi / 180;
    return Vector3d(r * std::cos(t), r * std::sin(t), z);
  };
  // Along a generator: straight, the height difference.
  EXPECT_NEAR(cylinderGeodesicDistance(at(30, -10), at(30, 12), r), 22.0, 1e-12);
  // Around a ring: the arc.
  EXPECT_NEAR(cylinderGeodesicDistance(at(0, 0), at(90, 0), r), r * Pi / 2, 1e-12);
  // Unrolled: a quarter turn and 10 m up, sqrt((15 pi / 2)^2 + 10^2).
  EXPECT_NEAR(cylinderGeodesicDistance(at(0, 0), at(90, 10), r), std::hypot(r * Pi / 2, 10.0), 1e-12);
  // Wrap-around: from 350 to 10 degrees is 20 degrees through the seam, not 340.
  EXPECT_NEAR(cylinderGeodesicDistance(at(350, 0), at(10, 5), r), std::hypot(r * 20 * Pi / 180, 5.0), 1e-12);
  EXPECT_NEAR(cylinderGeodesicDistance(at(10, 5), at(350, 0), r), std::hypot(r * 20 * Pi / 180, 5.0), 1e-12);
  // 200 degrees apart: the other way round (160 degrees) is shorter.
  EXPECT_NEAR(cylinderGeodesicDistance(at(0, 0), at(200, 0), r), r * 160 * Pi / 180, 1e-12);
  // Points off the surface are projected radially (the noisy samples' case).
  EXPECT_NEAR(cylinderGeodesicDistance(2 * at(0, 0), at(90, 0), r), r * Pi / 2, 1e-12);

  const ExactGeodesic g = cylinderGeodesic(at(340, -12), at(60, 14), r, 4001);
  const double expected = std::hypot(r * 80 * Pi / 180, 26.0);
  EXPECT_NEAR(g.length, expected, 1e-12);
  EXPECT_NEAR(polylineLength(g.path), expected, 1e-5);
  EXPECT_LE(polylineLength(g.path), expected + 1e-12);
  EXPECT_NEAR((g.path.front() - at(340, -12)).norm(), 0, 1e-12);
  EXPECT_NEAR((g.path.back() - at(60, 14)).norm(), 0, 1e-12);
  for (const Vector3d& p : g.path)
  {
    ASSERT_NEAR(std::hypot(p.x(), p.y()), r, 1e-12);
    // Crosses the seam (angle 0): never visits the back side.
    ASSERT_GT(p.x(), r * std::cos(60 * Pi / 180) - 1e-9);
  }
  EXPECT_THROW(cylinderGeodesicDistance(Vector3d(0, 0, 1), at(0, 0), r), Error);
}
