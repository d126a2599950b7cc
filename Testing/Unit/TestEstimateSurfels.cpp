// SPDX-License-Identifier: BSD-3-Clause
#include "common/Error.h"
#include "common/KdTree.h"
#include "normals/EstimateSurfels.h"
#include "surfaces/AnalyticSurfaces.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

using namespace surfelkit;
using Eigen::Vector3d;

namespace
{
constexpr double Pi = 3.14159265358979323846;

std::vector<float> randomSphere(std::size_t n, std::uint64_t seed, Vector3d centre = Vector3d::Zero(), double r = 1)
{
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<float> points;
  for (std::size_t i = 0; i < n; ++i)
  {
    const Vector3d p = centre + r * Vector3d(g(rng), g(rng), g(rng)).normalized();
    points.insert(points.end(), { float(p.x()), float(p.y()), float(p.z()) });
  }
  return points;
}

std::vector<float> randomSquare(std::size_t n, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  std::vector<float> points;
  for (std::size_t i = 0; i < n; ++i)
  {
    points.insert(points.end(), { u(rng), u(rng), 0.f });
  }
  return points;
}

SurfelView viewOf(const std::vector<float>& points)
{
  SurfelView v;
  v.points = points.data();
  v.count = points.size() / 3;
  return v;
}

Vector3d at(const std::vector<float>& a, std::size_t i)
{
  return Vector3d(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
}

double angleDegrees(const Vector3d& a, const Vector3d& b)
{
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / Pi;
}

// Is q on some disk (within r_i of the centre in the disk's plane, near the plane)?
bool covered(const SurfelSet& s, const KdTree& tree, const Vector3d& q, float searchRadius)
{
  const float qf[3] = { float(q.x()), float(q.y()), float(q.z()) };
  bool hit = false;
  tree.forEachWithin(qf, searchRadius, [&](std::uint32_t i, float) {
    const Vector3d d = q - at(s.points, i), n = at(s.normals, i);
    if ((d - d.dot(n) * n).norm() <= s.radii[i] && std::abs(d.dot(n)) <= s.radii[i])
    {
      hit = true;
    }
  });
  return hit;
}

std::string errorOf(const std::vector<float>& points, const EstimateSurfelsOptions& options = {})
{
  try
  {
    estimateSurfels(viewOf(points), options);
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(EstimateSurfels, RandomSphereNormalsRadialAndOutward)
{
  const std::vector<float> points = randomSphere(5000, 1, Vector3d(2, -1, 3), 2.0);
  const SurfelSet s = estimateSurfels(viewOf(points));
  ASSERT_EQ(s.size(), 5000u);
  ASSERT_EQ(s.normals.size(), 3 * s.size());
  ASSERT_EQ(s.radii.size(), s.size());
  double worst = 0, sum = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    ASSERT_NEAR(at(s.normals, i).norm(), 1.0, 1e-5);
    const double angle = angleDegrees(at(s.normals, i), at(points, i) - Vector3d(2, -1, 3));
    ASSERT_LT(angle, 90.0) << "normal " << i << " points inward";
    worst = std::max(worst, angle);
    sum += angle;
  }
  EXPECT_LT(worst, 8.0);
  EXPECT_LT(sum / s.size(), 2.0);
  EXPECT_EQ(s.points, points);
}

TEST(EstimateSurfels, NoiseOfTheSpacingIsReported)
{
  // 16,386 points of the unit sphere (spacing about 0.028) scattered radially by Gaussian
  // noise of sd 0.045, as libcgal-demo's sphere_20k.xyz is: 10 neighbours fit nearly
  // arbitrary planes, which the report says; 120 fit good ones.
  const SurfelSet sphere = makeSphere(6);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> offset(0.0, 0.045);
  std::vector<float> points;
  for (std::size_t i = 0; i < sphere.size(); ++i)
  {
    const Vector3d p = at(sphere.points, i);
    const Vector3d q = p * (1.0 + offset(rng));
    points.insert(points.end(), { float(q.x()), float(q.y()), float(q.z()) });
  }
  auto meanError = [&](const SurfelSet& s) {
    double sum = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
      sum += angleDegrees(at(s.normals, i), at(sphere.points, i));
    }
    return sum / double(s.size());
  };
  EstimateSurfelsReport report;
  const SurfelSet swamped = estimateSurfels(viewOf(points), {}, {}, &report);
  EXPECT_GT(report.MedianThickness, 0.6);
  EXPECT_NE(report.Warning.find("NeighborCount 10"), std::string::npos) << report.Warning;
  EXPECT_GT(meanError(swamped), 25.0); // measured 36
  EstimateSurfelsOptions wide;
  wide.NeighborCount = 120;
  const SurfelSet fitted = estimateSurfels(viewOf(points), wide, {}, &report);
  EXPECT_LT(report.MedianThickness, 0.6);
  EXPECT_TRUE(report.Warning.empty()) << report.Warning;
  EXPECT_LT(meanError(fitted), 8.0);
  // NeighborCount 0 finds such a count itself: the first of 10, 20, 40, 80, 160 that
  // reads thin enough.
  EstimateSurfelsOptions chosen;
  chosen.NeighborCount = 0;
  const SurfelSet automatic = estimateSurfels(viewOf(points), chosen, {}, &report);
  EXPECT_GE(report.NeighborCountUsed, 40);
  EXPECT_LE(report.MedianThickness, 0.6);
  EXPECT_TRUE(report.Warning.empty()) << report.Warning;
  EXPECT_LT(meanError(automatic), 10.0);
  // The same points without the noise read as clean, and keep 10 neighbours.
  estimateSurfels(sphere.view(), chosen, {}, &report);
  EXPECT_EQ(report.NeighborCountUsed, 10);
  EXPECT_LT(report.MedianThickness, 0.1);
  EXPECT_TRUE(report.Warning.empty());
}

TEST(EstimateSurfels, QuadricNormalsFollowCurvedSurfaces)
{
  // 926 random points of a sphere: the PCA plane's normal is the one at its
  // neighbourhood's centroid, off the point where the sampling is uneven; the quadric's
  // is the surface's at the point.
  const std::vector<float> points = randomSphere(926, 5, Vector3d::Zero(), 10.0);
  auto meanError = [&](NormalFit fit) {
    EstimateSurfelsOptions options;
    options.Fit = fit;
    const SurfelSet s = estimateSurfels(viewOf(points), options);
    double sum = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
      sum += angleDegrees(at(s.normals, i), at(points, i));
    }
    return sum / double(s.size());
  };
  const double plane = meanError(NormalFit::Plane), quadric = meanError(NormalFit::Quadric);
  EXPECT_GT(plane, 1.0);  // measured 1.9
  EXPECT_LT(quadric, 0.2); // measured 0.05
}

TEST(EstimateSurfels, SubdividedSphereMatchesExactNormals)
{
  const SurfelSet sphere = makeSphere(5);
  const SurfelSet s = estimateSurfels(sphere.view());
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    // The sampling is densest (and PCA neighbourhoods most lopsided) around the six
    // valence-4 vertices of the octahedron.
    ASSERT_LT(angleDegrees(at(s.normals, i), at(sphere.normals, i)), 2.0) << i;
  }
}

TEST(EstimateSurfels, PlaneNormalsConsistent)
{
  const std::vector<float> points = randomSquare(4000, 2);
  for (bool outward : { true, false })
  {
    EstimateSurfelsOptions options;
    options.OrientOutward = outward;
    const SurfelSet s = estimateSurfels(viewOf(points), options);
    for (std::size_t i = 0; i < s.size(); ++i)
    {
      // A flat piece keeps the Hoppe seed's sign: +z.
      ASSERT_GT(s.normals[3 * i + 2], 0.9999f) << i;
    }
  }
}

TEST(EstimateSurfels, NoisyCylinderConsistentAndOutward)
{
  SurfacePerturbation p;
  p.NoiseLevel = 50;
  p.Seed = 4;
  const SurfelSet cylinder = makeCylinder(122, 41, 50, 50, p);
  const SurfelSet s = estimateSurfels(cylinder.view());
  double sum = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    // Noise of half a radius tilts single normals a lot; a flipped one would be near 180.
    const Vector3d radial = Vector3d(s.points[3 * i], s.points[3 * i + 1], 0).normalized();
    const double angle = angleDegrees(at(s.normals, i), radial);
    ASSERT_LT(angle, 60.0) << i;
    sum += angle;
  }
  EXPECT_LT(sum / s.size(), 15.0);
  // Without noise only the one-sided neighbourhoods of the rim rows (and ties among
  // equidistant grid neighbours) tilt the PCA normals, by little more than a degree.
  const SurfelSet clean = estimateSurfels(makeCylinder(122, 41, 50, 50).view());
  for (std::size_t i = 0; i < clean.size(); ++i)
  {
    const Vector3d radial = Vector3d(clean.points[3 * i], clean.points[3 * i + 1], 0).normalized();
    ASSERT_LT(angleDegrees(at(clean.normals, i), radial), 2.0) << i;
  }
}

TEST(EstimateSurfels, OrientOutwardFlipsOpenBowl)
{
  // A bowl (the sphere below z = -0.3): its highest points are the rim, where the Hoppe
  // seed (+z) points into the bowl. The flux test turns it to the convex side.
  std::vector<float> all = randomSphere(8000, 3), bowl;
  for (std::size_t i = 0; i < all.size() / 3; ++i)
  {
    if (all[3 * i + 2] < -0.3f)
    {
      bowl.insert(bowl.end(), { all[3 * i], all[3 * i + 1], all[3 * i + 2] });
    }
  }
  EstimateSurfelsOptions options;
  const SurfelSet outward = estimateSurfels(viewOf(bowl), options);
  options.OrientOutward = false;
  const SurfelSet seeded = estimateSurfels(viewOf(bowl), options);
  for (std::size_t i = 0; i < outward.size(); ++i)
  {
    ASSERT_GT(at(outward.normals, i).dot(at(bowl, i)), 0.9) << i;
    ASSERT_LT(at(seeded.normals, i).dot(at(bowl, i)), -0.9) << i;
  }
}

TEST(EstimateSurfels, ComponentsOrientedSeparately)
{
  std::vector<float> points = randomSphere(2000, 5, Vector3d(0, 0, 0)), other = randomSphere(1500, 6, Vector3d(5, 1, -4), 0.7);
  points.insert(points.end(), other.begin(), other.end());
  const SurfelSet s = estimateSurfels(viewOf(points));
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    const Vector3d centre = i < 2000 ? Vector3d(0, 0, 0) : Vector3d(5, 1, -4);
    ASSERT_LT(angleDegrees(at(s.normals, i), at(points, i) - centre), 15.0) << i;
  }
}

TEST(EstimateSurfels, RadiiCoverRandomSamplings)
{
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g;
  {
    const std::vector<float> points = randomSphere(5000, 7);
    const SurfelSet s = estimateSurfels(viewOf(points));
    const KdTree tree(s.points.data(), s.size());
    const float rmax = *std::max_element(s.radii.begin(), s.radii.end());
    for (int q = 0; q < 20000; ++q)
    {
      const Vector3d x = Vector3d(g(rng), g(rng), g(rng)).normalized();
      ASSERT_TRUE(covered(s, tree, x, rmax)) << "sphere query " << q;
    }
  }
  {
    const std::vector<float> points = randomSquare(5000, 8);
    const SurfelSet s = estimateSurfels(viewOf(points));
    const KdTree tree(s.points.data(), s.size());
    const float rmax = *std::max_element(s.radii.begin(), s.radii.end());
    std::uniform_real_distribution<double> u(-0.45, 0.45);
    for (int q = 0; q < 20000; ++q)
    {
      ASSERT_TRUE(covered(s, tree, Vector3d(u(rng), u(rng), 0), rmax)) << "plane query " << q;
    }
  }
}

TEST(EstimateSurfels, RadiusIsTheChosenNeighbourDistance)
{
  // On a regular grid the 4 nearest others are at h, the next 4 at h sqrt(2), then 2 h.
  const SurfelSet plane = makePlane(20, 20, 19.0);
  EstimateSurfelsOptions options;
  options.RadiusNeighbor = 4;
  EXPECT_NEAR(estimateSurfels(plane.view(), options).radii[10 * 20 + 10], 1.0, 1e-6);
  options.RadiusNeighbor = 8;
  EXPECT_NEAR(estimateSurfels(plane.view(), options).radii[10 * 20 + 10], std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(estimateSurfels(plane.view()).radii[10 * 20 + 10], 2.0, 1e-6);
  options.RadiusNeighbor = 12; // beyond the PCA neighbourhood: queried further
  EXPECT_NEAR(estimateSurfels(plane.view(), options).radii[10 * 20 + 10], 2.0, 1e-6);
  options.RadiusNeighbor = 13;
  EXPECT_NEAR(estimateSurfels(plane.view(), options).radii[10 * 20 + 10], std::sqrt(5.0), 1e-6);
}

TEST(EstimateSurfels, Errors)
{
  EXPECT_NE(errorOf({}).find("no points"), std::string::npos);
  std::vector<float> points = randomSphere(100, 10);
  points[3 * 42 + 1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(errorOf(points).find("point 42"), std::string::npos);
  points = randomSphere(9, 10);
  EXPECT_NE(errorOf(points).find("fewer than"), std::string::npos);
  points = randomSphere(100, 10);
  for (int c = 0; c < 3; ++c)
  {
    points[3 * 77 + c] = points[3 * 13 + c];
  }
  EXPECT_NE(errorOf(points).find("points 13 and 77"), std::string::npos) << errorOf(points);
  EstimateSurfelsOptions bad;
  bad.NeighborCount = 2;
  EXPECT_NE(errorOf(randomSphere(100, 1), bad).find("at least 3"), std::string::npos);
}
