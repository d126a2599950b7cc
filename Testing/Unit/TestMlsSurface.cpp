// SPDX-License-Identifier: BSD-3-Clause
#include "common/Error.h"
#include "geodesics/MlsSurface.h"
#include "surfaces/AnalyticSurfaces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace surfelkit;
using Eigen::Vector3d;

namespace
{
constexpr double Pi = 3.14159265358979323846;

// Points within +-offset of the unit sphere, uniform in direction.
std::vector<Vector3d> pointsNearUnitSphere(int count, double offset, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> shift(-offset, offset);
  std::vector<Vector3d> points;
  for (int i = 0; i < count; ++i)
  {
    Vector3d d(gauss(rng), gauss(rng), gauss(rng));
    points.push_back(d.normalized() * (1.0 + shift(rng)));
  }
  return points;
}

} // namespace

TEST(MlsSurface, SphereProjectionLandsOnTheSphereWithRadialNormals)
{
  const SurfelSet sphere = makeSphere(6);
  const MlsSurface surface(sphere.view());
  const double h = surface.bandwidth();
  const double expectedRadius = 1.0;
  // Within 10 degrees of the six octahedron vertices Loop's sampling gets up to 4x
  // denser; the bound there is looser.
  double worstRadius = 0, worstRadiusNearVertices = 0, worstAngle = 0;
  int far = 0;
  for (const Vector3d& q : pointsNearUnitSphere(1000, 0.02, 7))
  {
    Vector3d p, n;
    ASSERT_TRUE(surface.project(q, p, &n));
    const double error = std::abs(p.norm() - expectedRadius);
    const double toVertex = std::acos(std::min(1.0, p.normalized().cwiseAbs().maxCoeff())) * 180 / Pi;
    if (toVertex > 10)
    {
      worstRadius = std::max(worstRadius, error);
      ++far;
    }
    else
    {
      worstRadiusNearVertices = std::max(worstRadiusNearVertices, error);
    }
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    worstAngle = std::max(worstAngle, std::acos(std::min(1.0, n.dot(p.normalized()))) * 180 / Pi);
    // Projecting a projected point again stays put.
    Vector3d again;
    ASSERT_TRUE(surface.project(p, again));
    EXPECT_LT((again - p).norm(), 1e-6 * h);
  }
  EXPECT_GT(far, 800);
  EXPECT_LT(worstRadius, 1e-4);
  EXPECT_LT(worstRadiusNearVertices, 1e-3);
  EXPECT_LT(worstAngle, 1.0);
}

TEST(MlsSurface, SphereFitDoesNotShrinkCurvedSurfaces)
{
  // A plane fit (weighted average and normal) would sit h^2 / 2 inside the unit sphere:
  // 1.8e-3 at level 6 and 4.5e-4 at level 7; the sphere fit stays on it at both levels,
  // and on a sphere of radius 3 too.
  for (int level : { 6, 7 })
  {
    for (double radius : { 1.0, 3.0 })
    {
      const SurfelSet sphere = makeSphere(level, radius);
      const MlsSurface surface(sphere.view());
      Vector3d p;
      ASSERT_TRUE(surface.project(radius * 1.01 * Vector3d(0.3, -0.5, 0.81).normalized(), p));
      EXPECT_NEAR(p.norm(), radius, 1e-6 * radius) << "level " << level << " radius " << radius;
      EXPECT_LT(1e-6 * radius, 0.1 * surface.bandwidth() * surface.bandwidth() / radius); // the test can tell
    }
  }
}

TEST(MlsSurface, NormalsFollowTheSurfelOrientation)
{
  // Inward-pointing surfel normals give inward MLS normals.
  SurfelSet sphere = makeSphere(5);
  for (float& c : sphere.normals)
  {
    c = -c;
  }
  const MlsSurface surface(sphere.view());
  Vector3d p, n;
  ASSERT_TRUE(surface.project(Vector3d(0.1, 0.7, -0.72), p, &n));
  EXPECT_LT(n.dot(p.normalized()), -0.9998);
}

TEST(MlsSurface, PlaneProjectionIsExact)
{
  const SurfelSet plane = makePlane(41, 41, 2.0);
  const MlsSurface surface(plane.view());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> xy(-0.9, 0.9), z(-0.05, 0.05);
  for (int i = 0; i < 200; ++i)
  {
    const Vector3d q(xy(rng), xy(rng), z(rng));
    Vector3d p, n;
    ASSERT_TRUE(surface.project(q, p, &n));
    EXPECT_NEAR(p.z(), 0.0, 1e-12);
    EXPECT_NEAR(p.x(), q.x(), 1e-12); // moved along the normal only
    EXPECT_NEAR(p.y(), q.y(), 1e-12);
    EXPECT_NEAR(n.z(), 1.0, 1e-12);
  }
}

TEST(MlsSurface, NoSupportReturnsFalseAndLeavesTheOutputAlone)
{
  const SurfelSet plane = makePlane(11, 11, 1.0);
  const MlsSurface surface(plane.view());
  const double h = surface.bandwidth();
  Vector3d p(7, 8, 9), n(1, 2, 3);
  EXPECT_FALSE(surface.project(Vector3d(0, 0, 3.01 * h), p, &n));
  EXPECT_EQ(p, Vector3d(7, 8, 9));
  EXPECT_EQ(n, Vector3d(1, 2, 3));
  EXPECT_FALSE(surface.project(Vector3d(10, 10, 0), p));
  EXPECT_TRUE(surface.project(Vector3d(0, 0, 2.9 * h), p, &n));
  EXPECT_NEAR(p.z(), 0.0, 1e-12);
}

TEST(MlsSurface, BadInputThrows)
{
  SurfelSet sphere = makeSphere(2);
  SurfelView noNormals = sphere.view();
  noNormals.normals = nullptr;
  EXPECT_THROW(MlsSurface{ noNormals }, Error);
  SurfelView noRadii = sphere.view();
  noRadii.radii = nullptr;
  EXPECT_THROW(MlsSurface{ noRadii }, Error);
  EXPECT_THROW(MlsSurface{ SurfelView{} }, Error);
  MlsOptions badBandwidth;
  badBandwidth.BandwidthFactor = 0;
  EXPECT_THROW(MlsSurface(sphere.view(), badBandwidth), Error);
  sphere.radii[5] = -1;
  EXPECT_THROW(MlsSurface{ sphere.view() }, Error);
}

TEST(MlsSurface, PlaneFitIsExactOnAPlaneAndShrinksASphereByAboutHalfHSquared)
{
  MlsOptions plane;
  plane.Fit = MlsFit::Plane;
  const SurfelSet grid = makePlane(40, 40, 1.0);
  const MlsSurface flat(grid.view(), plane);
  Vector3d p, n;
  ASSERT_TRUE(flat.project(Vector3d(0.013, -0.21, 0.05), p, &n));
  EXPECT_NEAR(p.z(), 0.0, 1e-9);
  EXPECT_NEAR(p.x(), 0.013, 1e-9); // the projection is orthogonal: no sideways drift
  EXPECT_NEAR(std::abs(n.z()), 1.0, 1e-9);

  // On the unit sphere the weighted centroid lies inside by about h^2 / 2 (k = 1), so
  // the plane fit's surface does; the sphere fit stays on the sphere.
  const SurfelSet sphere = makeSphere(6);
  const MlsSurface planeFit(sphere.view(), plane), sphereFit(sphere.view());
  const double h = planeFit.bandwidth();
  double planeShrink = 0, sphereError = 0;
  const std::vector<Vector3d> probes = pointsNearUnitSphere(200, 0.01, 3);
  for (const Vector3d& q : probes)
  {
    ASSERT_TRUE(planeFit.project(q, p));
    planeShrink += 1.0 - p.norm();
    ASSERT_TRUE(sphereFit.project(q, p));
    sphereError = std::max(sphereError, std::abs(1.0 - p.norm()));
  }
  planeShrink /= double(probes.size());
  EXPECT_GT(planeShrink, 0.25 * h * h);
  EXPECT_LT(planeShrink, 1.0 * h * h);
  EXPECT_LT(sphereError, 0.1 * planeShrink);
}

TEST(MlsSurface, DisplacedSurfaceFindsSurfelsMovedSideways)
{
  // A mover that shifts surfels along the plane by up to maxShift (2 h), most by nearly
  // that much in +x: a surfel can land next to a query from a cell beyond the ones a
  // gather radius alone would search. Its normals vary (on a plane with one normal every
  // subset of the surfels fits the same surface, and a missing one would go unseen). The
  // displaced surface must project as a plain surface fitted to the moved set.
  const SurfelSet s = makePlane(60, 60);
  const MlsSurface plain(s.view());
  const double h = plain.bandwidth(), maxShift = 2.0 * h;
  auto shifted = [&](std::uint32_t i) {
    const double length = maxShift * (i % 3 ? 0.999 : 0.5);
    return Vector3d(s.points[3 * i] + length, s.points[3 * i + 1], 0.0);
  };
  auto tilted = [](const Vector3d& p) {
    return Vector3d(0.3 * std::sin(9.0 * p.x()), 0.3 * std::cos(7.0 * p.y()), 1.0).normalized();
  };
  SurfelSet moved = s;
  for (std::uint32_t i = 0; i < s.size(); ++i)
  {
    const Vector3d p = shifted(i), n = tilted(p);
    for (int a = 0; a < 3; ++a)
    {
      moved.points[3 * i + a] = static_cast<float>(p[a]);
      moved.normals[3 * i + a] = static_cast<float>(n[a]);
    }
  }
  const MlsSurface full(moved.view());
  auto displacedSurface = [&] {
    return MlsSurface(
      s.view(), {},
      [&](std::uint32_t i, Vector3d& centre, Vector3d& normal) {
        centre = shifted(i);
        normal = tilted(centre);
        return true;
      },
      maxShift);
  };
  // A fresh surface for each query: on one surface, earlier queries would have placed
  // the cells a later one needs.
  std::mt19937 random(4);
  std::uniform_real_distribution<double> u(-0.45, 0.45), z(-h, h);
  for (int k = 0; k < 100; ++k)
  {
    const Vector3d q(u(random), u(random), z(random));
    Vector3d a, b;
    ASSERT_TRUE(full.project(q, a));
    ASSERT_TRUE(displacedSurface().project(q, b));
    EXPECT_LT((a - b).norm(), 1e-7 * h) << k; // float-stored normals
  }
  const MlsSurface displaced = displacedSurface();
  // Beyond the support the nearest kept surfel stands in: the same whatever was placed
  // before (after placing a far corner, as on a fresh surface).
  const Vector3d above(0.3, 0.3, 12.5 * h);
  Vector3d c1, n1, c2, n2, p;
  displacedSurface().nearestSurfel(above, c1, n1);
  displaced.project(Vector3d(-0.4, -0.4, 0.0), p);
  displaced.nearestSurfel(above, c2, n2);
  EXPECT_EQ(c1, c2);
  EXPECT_LT((c1 - Vector3d(0.3, 0.3, 0.0)).norm(), maxShift + 0.02); // its input centre is a grid point
}
