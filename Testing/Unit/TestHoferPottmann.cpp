// SPDX-License-Identifier: BSD-3-Clause
#include "geodesics/HoferPottmann.h"
#include "geodesics/Polyline.h"
#include "surfaces/AnalyticSurfaces.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace surfelkit;
using Eigen::Vector3d;

namespace
{
constexpr double Pi = 3.14159265358979323846;


// The exact geodesic's samples, interior ones pushed sideways by a smooth bump of the
// given amplitude plus random jitter (both along `side`, then along the path direction).
std::vector<Vector3d> perturbedPath(const std::vector<Vector3d>& exact, const Vector3d& side,
  double bump, double jitter, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vector3d> path = exact;
  const std::size_t n = path.size();
  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    const double t = double(i) / double(n - 1);
    const Vector3d along = (exact[i + 1] - exact[i - 1]).normalized();
    path[i] += (bump * std::sin(Pi * t) + jitter * u(rng)) * side + jitter * u(rng) * along;
  }
  return path;
}
} // namespace

TEST(HoferPottmann, SphereConvergesToTheGreatCircle)
{
  const SurfelSet sphere = makeSphere(6);
  const MlsSurface surface(sphere.view());
  const Vector3d a = Vector3d(1, 0.2, -0.3).normalized(), b = Vector3d(-0.2, 0.9, 0.4).normalized();
  const Vector3d planeNormal = a.cross(b).normalized();
  const ExactGeodesic exact = sphereGeodesic(a, b, 1.0, 25);
  const std::vector<Vector3d> initial = perturbedPath(exact.path, planeNormal, 0.08, 0.01, 11);

  const HoferPottmannResult hp = hoferPottmann(surface, initial, 1e-10, 5000);
  ASSERT_EQ(hp.Path.size(), initial.size());
  EXPECT_TRUE(hp.Converged) << hp.Iterations << " sweeps";
  EXPECT_EQ(hp.Path.front(), initial.front());
  EXPECT_EQ(hp.Path.back(), initial.back());
  const double exactLength = sphereGeodesicDistance(a, b);
  EXPECT_NEAR(exactLength, exact.length, 1e-12);
  EXPECT_NEAR(polylineLength(hp.Path) / exactLength, 1.0, 5e-3);
  double worst = 0;
  for (const Vector3d& v : hp.Path)
  {
    worst = std::max(worst, std::abs(v.dot(planeNormal)));
  }
  EXPECT_LT(worst, 1e-3);
  // Interior vertices stay on the MLS surface.
  for (std::size_t i = 1; i + 1 < hp.Path.size(); ++i)
  {
    Vector3d p;
    ASSERT_TRUE(surface.project(hp.Path[i], p));
    EXPECT_LT((p - hp.Path[i]).norm(), 1e-6);
  }
}

TEST(HoferPottmann, PlaneConvergesToTheStraightSegment)
{
  const SurfelSet plane = makePlane(51, 51, 2.0);
  const MlsSurface surface(plane.view());
  const Vector3d a(-0.7, -0.5, 0), b(0.6, 0.65, 0);
  const ExactGeodesic exact = planeGeodesic(a, b, 21);
  // Sideways in the plane and off it: the first projection takes the vertices back down.
  const Vector3d side = Vector3d::UnitZ().cross(b - a).normalized();
  std::vector<Vector3d> initial = perturbedPath(exact.path, side, 0.15, 0.02, 5);
  for (std::size_t i = 1; i + 1 < initial.size(); ++i)
  {
    initial[i].z() += 0.01 * std::cos(double(i));
  }

  const HoferPottmannResult hp = hoferPottmann(surface, initial, 1e-12, 5000);
  EXPECT_TRUE(hp.Converged) << hp.Iterations << " sweeps";
  EXPECT_EQ(hp.Path.front(), initial.front());
  EXPECT_EQ(hp.Path.back(), initial.back());
  EXPECT_NEAR(polylineLength(hp.Path) / planeGeodesicDistance(a, b), 1.0, 1e-6);
  const Vector3d direction = (b - a).normalized();
  for (const Vector3d& v : hp.Path)
  {
    EXPECT_NEAR(v.z(), 0.0, 1e-12);
    EXPECT_LT((v - a - (v - a).dot(direction) * direction).norm(), 1e-4);
  }
}

TEST(HoferPottmann, TrivialPathsAndSweepCap)
{
  const SurfelSet plane = makePlane(11, 11, 1.0);
  const MlsSurface surface(plane.view());
  const std::vector<Vector3d> segment{ Vector3d(-0.3, 0, 0.1), Vector3d(0.3, 0, 0.1) };
  const HoferPottmannResult two = hoferPottmann(surface, segment, 1e-6, 10);
  EXPECT_EQ(two.Path, segment); // endpoints are never moved, not even projected
  EXPECT_TRUE(two.Converged);

  std::vector<Vector3d> zigzag;
  for (int i = 0; i <= 10; ++i)
  {
    zigzag.emplace_back(-0.4 + 0.08 * i, (i % 2 ? 0.1 : -0.1) * (i % 10 ? 1 : 0), 0);
  }
  const HoferPottmannResult capped = hoferPottmann(surface, zigzag, 0.0, 3);
  EXPECT_EQ(capped.Iterations, 3);
  EXPECT_FALSE(capped.Converged);
  EXPECT_LT(polylineLength(capped.Path), polylineLength(zigzag));
}
