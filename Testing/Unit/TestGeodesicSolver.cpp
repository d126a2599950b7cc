// SPDX-License-Identifier: BSD-3-Clause
// Energy-minimising geodesics: the analytic gradient against finite differences, and
// the paths against exact geodesics of planes and spheres.
#include "IoTestHelpers.h"
#include "SurfaceTestHelpers.h"

#include "common/Error.h"
#include "geodesics/Polyline.h"
#include "geodesics/GeodesicSolver.h"
#include "geodesics/MlsSurface.h"
#include "geodesics/PathEnergy.h"
#include "geodesics/SurfelDenoising.h"
#include "surfaces/AnalyticSurfaces.h"
#include "surfelize/Surfelizer.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>

using namespace surfelkit;
using Vec3 = Eigen::Vector3d;

namespace
{
Vec3 pointOf(const SurfelSet& s, std::size_t i)
{
  return Vec3(s.points[3 * i], s.points[3 * i + 1], s.points[3 * i + 2]);
}


// A wobbly path just off a noisy sphere: points, midpoints and segments in general
// position relative to the disks (inside, outside and beyond the rims).
std::vector<Vec3> wobblyPath(std::mt19937_64& rng)
{
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vec3> path;
  for (int i = 0; i <= 12; ++i)
  {
    const double t = 0.1 * i;
    Vec3 p(std::cos(t), std::sin(t), 0.2 * std::sin(3 * t));
    p = p.normalized() * (1 + 0.02 * u(rng));
    path.push_back(p + 0.01 * Vec3(u(rng), u(rng), u(rng)));
  }
  return path;
}

void expectGradientMatchesFiniteDifferences(const SurfaceDistance& model, double tolerance)
{
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 3; ++trial)
  {
    std::vector<Vec3> path = wobblyPath(rng);
    PathEnergy energy(model, 0.7, 0.7, path.size());
    std::vector<Vec3> gradient, normals;
    energy.evaluate(path, &gradient, &normals);
    EXPECT_EQ(gradient.front(), Vec3::Zero());
    EXPECT_EQ(gradient.back(), Vec3::Zero());
    const double h = 1e-6;
    for (std::size_t i = 1; i + 1 < path.size(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        std::vector<Vec3> plus = path, minus = path;
        plus[i][c] += h;
        minus[i][c] -= h;
        const double fd = (energy.evaluate(plus, nullptr, nullptr) - energy.evaluate(minus, nullptr, nullptr)) / (2 * h);
        EXPECT_NEAR(gradient[i][c], fd, tolerance * (1 + std::abs(fd))) << "point " << i << " axis " << c;
      }
    }
  }
}

// A unit plane of n x n surfels, offset uniformly in [-r, r] along the normal, normals
// jittered by 10 degrees.
SurfelSet noisyPlane(int n)
{
  SurfacePerturbation noise;
  noise.NoiseLevel = 100;
  noise.NormalJitter = 10;
  noise.Seed = 5;
  return makePlane(n, n, 1.0, noise);
}
} // namespace

TEST(GeodesicSolver, DiskEnergyGradientMatchesFiniteDifferences)
{
  SurfacePerturbation noise;
  noise.NoiseLevel = 100;
  noise.NormalJitter = 10;
  noise.Seed = 2;
  const SurfelSet s = makeSphere(4, 1.0, noise);
  // No candidate refresh during the differences: the energy is then one smooth branch.
  DiskDistance model(s.view(), 1.0);
  expectGradientMatchesFiniteDifferences(model, 1e-4);
}

TEST(GeodesicSolver, CurvedAndAveragedDiskGradientsMatchFiniteDifferences)
{
  // Caps (on the clean sphere, where their curvature is the sphere's) and noise-averaged
  // disks (on a noisy one): the gradient is still 2 (q - closest point).
  const SurfelSet clean = makeSphere(4);
  DiskDistance curved(clean.view(), 1.0, nullptr, true);
  expectGradientMatchesFiniteDifferences(curved, 1e-4);
  SurfacePerturbation noise;
  noise.NoiseLevel = 100;
  noise.NormalJitter = 10;
  noise.Seed = 2;
  const SurfelSet noisy = makeSphere(4, 1.0, noise);
  MlsOptions wide;
  wide.BandwidthFactor = 6;
  const MlsSurface mls(noisy.view(), wide);
  DiskDistance averaged(noisy.view(), 1.0, &mls);
  expectGradientMatchesFiniteDifferences(averaged, 1e-4);
}

TEST(GeodesicSolver, CapsOfTheMeasuredCurvatureLieOnTheSphere)
{
  // Level 4 (1,026 surfels, radii ~0.1): a point of the unit sphere 0.4 radii from the
  // nearest centre is ~rho^2 / 2 = 1e-3 below the flat tangent disk, but on the cap.
  const SurfelSet s = makeSphere(4);
  const DiskDistance flat(s.view(), 1.0), curved(s.view(), 1.0, nullptr, true);
  const Vec3 c = pointOf(s, 100), n = c.normalized();
  const Vec3 t = n.unitOrthogonal();
  const double rho = 0.4 * s.radii[100];
  const Vec3 q = std::cos(rho) * n + std::sin(rho) * t; // on the sphere, arc rho from c
  CandidateCache a, b;
  Vec3 g;
  const double dFlat = std::sqrt(flat.squared(q, &g, nullptr, a));
  const double dCurved = std::sqrt(curved.squared(q, &g, nullptr, b));
  EXPECT_NEAR(dFlat, 0.5 * rho * rho, 0.2 * rho * rho);
  EXPECT_LT(dCurved, 1e-3 * dFlat);
  EXPECT_NEAR(curved.disk(100).Curvature, 1.0, 1e-3); // exact normals: the sphere's own
}

TEST(GeodesicSolver, CylinderDisksStayFlat)
{
  // Principal curvatures 1 / R and 0: the cap takes the smaller, so the disks stay flat
  // (a mean-curvature cap would dip below the cylinder along its axis).
  const SurfelSet s = makeCylinder(60, 20, 2.0, 4.0);
  const DiskDistance curved(s.view(), 1.0, nullptr, true);
  for (std::uint32_t i : { 300u, 601u, 777u })
  {
    EXPECT_NEAR(curved.disk(i).Curvature, 0.0, 1e-3);
  }
}

TEST(GeodesicSolver, LargeDiskBehindNearerSmallOnesIsFound)
{
  // One disk of radius 1 in z = 0 and a row of twelve small disks (radius 0.005, so the
  // radii span 200x) standing 0.3 above it: from q = (0.5, 0, 0), on the large disk, the
  // twelve small centres are all nearer than the large one's, but the large disk is at
  // distance 0. Its radius is above the 99th percentile, so the search finds it in
  // DiskDistance's tree of large disks (the test fails without that search).
  SurfelSet s;
  auto add = [&](const Vec3& c, const Vec3& n, float r) {
    s.points.insert(s.points.end(), { float(c.x()), float(c.y()), float(c.z()) });
    s.normals.insert(s.normals.end(), { float(n.x()), float(n.y()), float(n.z()) });
    s.radii.push_back(r);
  };
  add(Vec3::Zero(), Vec3::UnitZ(), 1.0f);
  for (int k = 0; k < 12; ++k)
  {
    add(Vec3(0.4 + 0.02 * k, 0.0, 0.3), Vec3::UnitX(), 0.005f);
  }
  const DiskDistance model(s.view(), 0.01);
  CandidateCache cache;
  Vec3 g;
  EXPECT_NEAR(model.squared(Vec3(0.5, 0.0, 0.0), &g, nullptr, cache), 0.0, 1e-12);
  // Still found after a move within the refresh distance.
  EXPECT_NEAR(model.squared(Vec3(0.505, 0.0, 0.0), &g, nullptr, cache), 0.0, 1e-12);
}

TEST(GeodesicSolver, NoisyPlanePathIsAveragedStraight)
{
  // The noise level is measured (about a half), the disks are averaged, and the path
  // between the two surfels' places on the averaged plane is straight to well below the
  // noise; on the raw disks it climbs over the noise.
  const SurfelSet s = noisyPlane(60);
  GeodesicSolver averaged(s.view());
  EXPECT_GT(averaged.noiseLevel(), 0.3);
  EXPECT_LT(averaged.noiseLevel(), 0.7);
  EXPECT_TRUE(averaged.noiseAveraged());
  GeodesicOptions raw;
  raw.NoiseThreshold = -1;
  GeodesicSolver plain(s.view(), raw);
  EXPECT_FALSE(plain.noiseAveraged());
  for (auto [a, b] : { std::pair<std::uint32_t, std::uint32_t>{ 70, 3500 }, { 1810, 1865 } })
  {
    const GeodesicResult r = averaged.solve(a, b);
    const Vec3 pa = pointOf(s, a), pb = pointOf(s, b);
    const double exact = Eigen::Vector2d(pb.x() - pa.x(), pb.y() - pa.y()).norm();
    EXPECT_NEAR(r.Length, exact, 5e-4 * exact);
    for (const Vec3& v : r.Path)
    {
      EXPECT_LT(std::abs(v.z()), 0.3 * s.radii[0]); // near the averaged plane z = 0
    }
    EXPECT_GT(std::abs(plain.solve(a, b).Length - exact), 4 * std::abs(r.Length - exact));
  }
  // Clean input measures ~0 and is used as it is.
  const SurfelSet clean = makePlane(30, 30, 1.0);
  GeodesicSolver cleanSolver(clean.view());
  EXPECT_LT(cleanSolver.noiseLevel(), 1e-6);
  EXPECT_FALSE(cleanSolver.noiseAveraged());
}

TEST(GeodesicSolver, NoisyMlsModelFitsTheAveragedSurfels)
{
  // The MLS model on the same noise: at its 2-radii bandwidth the fit follows the noise
  // and the path climbs over it; fitted to the surfels moved onto the averaging surface it
  // runs flat.
  const SurfelSet s = noisyPlane(40);
  GeodesicOptions mls;
  mls.Surface = SurfaceModel::MLS;
  GeodesicSolver averaged(s.view(), mls);
  EXPECT_TRUE(averaged.noiseAveraged());
  mls.NoiseThreshold = -1;
  GeodesicSolver narrow(s.view(), mls);
  EXPECT_FALSE(narrow.noiseAveraged());
  const Vec3 pa = pointOf(s, 45), pb = pointOf(s, 1554);
  const double exact = Eigen::Vector2d(pb.x() - pa.x(), pb.y() - pa.y()).norm();
  const double flat = averaged.solve(45, 1554).Length - exact, raw = narrow.solve(45, 1554).Length - exact;
  // Measured: 0.0066 % long against 2.2 % (when the model's own bandwidth was widened to
  // the averaging one instead: 1.3 %).
  EXPECT_LT(std::abs(flat), 1e-3 * exact);
  EXPECT_LT(std::abs(flat), 0.1 * std::abs(raw)) << "raw " << raw << ", averaged " << flat;
}

TEST(GeodesicSolver, GaussianNoiseTailsAreAveragedToo)
{
  // Gaussian offsets (sd half a radius) have tails beyond 3 noise levels, which the
  // averaging used to leave where they were; an endpoint there made the path too long
  // by its offset (libcgal-demo's sphere_20k.xyz: EG 2.2 % against 0.10 %).
  SurfelSet s = makePlane(50, 50, 1.0);
  const double r = meanRadius(s.view());
  std::mt19937 rng(3);
  std::normal_distribution<double> offset(0.0, 0.5 * r);
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    s.points[3 * i + 2] = static_cast<float>(offset(rng));
  }
  const double level = estimateNoiseLevel(s.view());
  ASSERT_GT(level, 0.15);
  const std::uint32_t a = 60, b = 2440;
  s.points[3 * a + 2] = static_cast<float>(5.0 * level * r); // beyond 3 levels, within 8
  MlsOptions averaging;
  averaging.BandwidthFactor = noiseAveragingBandwidth(level);
  const MlsSurface surface(s.view(), averaging);
  EXPECT_NEAR(averagingShiftLimit(s.view(), surface, level), 8.0 * level * r, 1e-12);
  GeodesicSolver solver(s.view());
  const GeodesicResult path = solver.solve(a, b);
  EXPECT_LT(std::abs(path.Path.front().z()), 0.5 * level * r) << "the endpoint stayed off the surface";
  const Vec3 pa = pointOf(s, a), pb = pointOf(s, b);
  const double exact = Eigen::Vector2d(pb.x() - pa.x(), pb.y() - pa.y()).norm();
  EXPECT_NEAR(path.Length, exact, 2e-3 * exact);
}

TEST(GeodesicSolver, DisplacedMlsSurfaceFitsTheSurfelsItsMoverKeeps)
{
  // The MLS model on noisy input: a surface fitted to the surfels moved onto the
  // averaging surface, one left out because the limit says noise cannot have put it
  // where it is. Placed lazily, it projects as the surface fitted to that moved set,
  // built here in full.
  SurfelSet s = noisyPlane(100);
  const double level = estimateNoiseLevel(s.view()), r = meanRadius(s.view());
  // Off by 8 levels: within the averaging surface's support, beyond the 3-level limit.
  // (An outlier outside every other surfel's support projects onto a fit of itself and
  // stays; it is then too far from the rest to touch a path's projections.)
  const std::uint32_t outlier = 5050; // mid-plane
  s.points[3 * outlier + 2] = static_cast<float>(8.0 * level * r);
  MlsOptions averaging;
  averaging.BandwidthFactor = noiseAveragingBandwidth(level);
  const MlsSurface surface(s.view(), averaging);
  const double maxShift = 3.0 * level * r;
  SurfelSet moved;
  for (std::uint32_t i = 0; i < s.size(); ++i)
  {
    const Eigen::Vector3d c(s.points[3 * i], s.points[3 * i + 1], s.points[3 * i + 2]);
    Eigen::Vector3d p, n;
    if (averagedSurfel(surface, c, maxShift, p, n))
    {
      for (int a = 0; a < 3; ++a)
      {
        moved.points.push_back(float(p[a]));
        moved.normals.push_back(float(n[a]));
      }
      moved.radii.push_back(s.radii[i]);
      // Moved along the normal only, onto the plane z = 0 (the noise averages out).
      EXPECT_NEAR(p.x(), c.x(), 0.2 * r);
      EXPECT_LT(std::abs(p.z()), 0.2 * r) << i;
      EXPECT_GT(n.z(), 0.99) << i;
    }
  }
  ASSERT_EQ(moved.size(), s.size() - 1); // the outlier alone is left out
  const MlsSurface full(moved.view());
  std::atomic<int> calls{ 0 }; // the mover runs on several threads
  std::vector<std::atomic<int>> placements(s.size()); // per surfel
  const MlsSurface lazy(
    s.view(), {},
    [&](std::uint32_t i, Eigen::Vector3d& centre, Eigen::Vector3d& normal) {
      ++calls;
      ++placements[i];
      const Eigen::Vector3d c(s.points[3 * i], s.points[3 * i + 1], s.points[3 * i + 2]);
      return averagedSurfel(surface, c, maxShift, centre, normal);
    },
    maxShift);
  EXPECT_NEAR(lazy.bandwidth(), full.bandwidth(), 1e-6 * full.bandwidth()); // equal radii here, but for float rounding
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(-0.4, 0.4), z(-2 * r, 2 * r);
  const Eigen::Vector3d atOutlier(s.points[3 * outlier], s.points[3 * outlier + 1], s.points[3 * outlier + 2]);
  std::vector<Eigen::Vector3d> queries{ atOutlier };
  while (queries.size() < 50)
  {
    queries.emplace_back(u(random), u(random), z(random));
  }
  // placeNear places up front what projections there need.
  lazy.placeNear({ atOutlier });
  const int placedNear = calls;
  EXPECT_GT(placedNear, 0);
  Eigen::Vector3d there;
  ASSERT_TRUE(lazy.project(atOutlier, there));
  EXPECT_EQ(calls, placedNear);
  // The first round places what it needs and gathers through the input's tree; after
  // 256 projections without a placement the placed surfels get a tree of their own.
  int placedAfterFirstRound = 0;
  for (int round = 0; round < 8; ++round)
  {
    for (std::size_t k = 0; k < queries.size(); ++k)
    {
      Eigen::Vector3d a, b, na, nb;
      ASSERT_TRUE(full.project(queries[k], a, &na));
      ASSERT_TRUE(lazy.project(queries[k], b, &nb));
      EXPECT_LT((a - b).norm(), 1e-5 * r) << round << " " << k;
      EXPECT_GT(na.dot(nb), 1 - 1e-9) << round << " " << k;
      EXPECT_LT(std::abs(b.z()), 0.2 * r) << k; // not drawn toward the outlier
      if (round == 0 && k == 0)
      {
        // Only the surfels near the query are placed (the cells around it).
        EXPECT_GT(calls, 0);
        EXPECT_LT(calls, int(s.size()) / 4);
      }
    }
    if (round == 0)
    {
      placedAfterFirstRound = calls;
      EXPECT_LE(placedAfterFirstRound, int(s.size())); // each surfel placed once at most
      for (std::size_t i = 0; i < s.size(); ++i)
      {
        EXPECT_LE(placements[i].load(), 1) << i;
      }
    }
  }
  EXPECT_EQ(calls, placedAfterFirstRound);
  Eigen::Vector3d centre, normal;
  lazy.nearestSurfel(atOutlier, centre, normal);
  EXPECT_LT(std::abs(centre.z()), 0.2 * r); // a kept neighbour, not the left-out outlier
  EXPECT_THROW(MlsSurface(s.view(), {}, SurfelMover(), maxShift), Error);
  EXPECT_THROW(MlsSurface(s.view(), {}, [](std::uint32_t, Eigen::Vector3d&, Eigen::Vector3d&) { return false; },
                 std::numeric_limits<double>::infinity()),
    Error);
}

TEST(GeodesicSolver, AveragingThatMovesTheSurfaceIsHeldToThreeLevels)
{
  // On a thin cylinder (diameter 6 mean radii) the wide sphere fit cuts through the
  // surface: the surfels would move by far more than the stated noise level, as on coarse
  // models whose relief reads as noise. The limit then stays at 3 levels.
  const SurfelSet s = makeCylinder(12, 40, 1.0, 4.0);
  const double r = meanRadius(s.view()), level = 0.2;
  MlsOptions averaging;
  averaging.BandwidthFactor = noiseAveragingBandwidth(level);
  const MlsSurface surface(s.view(), averaging);
  EXPECT_NEAR(averagingShiftLimit(s.view(), surface, level), 3.0 * level * r, 1e-12);
}

TEST(GeodesicSolver, MlsEnergyGradientMatchesFiniteDifferences)
{
  const SurfelSet s = makeSphere(5);
  MlsSurface mls(s.view());
  MlsDistance model(mls);
  // The MLS gradient treats the projection as the closest point: first-order exact.
  expectGradientMatchesFiniteDifferences(model, 2e-3);
}

TEST(GeodesicSolver, MlsDistanceOutsideTheSupportPullsTowardsTheNearestSurfel)
{
  // Beyond 3 h of every surfel the MLS surface has no support. A point there used to feel
  // no pull (distance 0), and paths drifted away: 15 times the graph path on
  // libcgal-demo's blobby.xyz. Now it is drawn to the nearest surfel centre.
  const SurfelSet plane = makePlane(11, 11, 1.0); // centres on a 0.1 grid in [-0.5, 0.5]^2
  MlsSurface mls(plane.view());
  MlsDistance model(mls);
  CandidateCache cache;
  const Vec3 q(0.52, 0.31, 4 * mls.bandwidth());
  Vec3 p, gradient, normal;
  ASSERT_FALSE(mls.project(q, p));
  const Vec3 nearest(0.5, 0.3, 0.0);
  EXPECT_NEAR(model.squared(q, &gradient, &normal, cache), (q - nearest).squaredNorm(), 1e-6);
  EXPECT_LT((gradient - 2.0 * (q - nearest)).norm(), 1e-6);
  EXPECT_NEAR(normal.z(), 1.0, 1e-12);
}

TEST(GeodesicSolver, PlanePathIsTheStraightSegment)
{
  const SurfelSet s = makePlane(60, 60, 1.0);
  for (bool multi : { false, true })
  {
    GeodesicOptions o;
    o.MultiResolution = multi;
    GeodesicSolver solver(s.view(), o);
    // Directions off the grid axes and diagonals, where the graph path zigzags.
    for (auto [a, b] : { std::pair<std::uint32_t, std::uint32_t>{ 0, 3560 }, { 5, 2000 }, { 1750, 135 } })
    {
      const GeodesicResult r = solver.solve(a, b);
      const Vec3 pa = pointOf(s, a), pb = pointOf(s, b);
      const double exact = (pb - pa).norm();
      EXPECT_NEAR(r.Length, exact, 1e-6 * exact);
      EXPECT_GT(r.InitialLength, r.Length * (1 + 1e-4));
      EXPECT_EQ(r.Path.front(), pa);
      EXPECT_EQ(r.Path.back(), pb);
      for (const Vec3& v : r.Path)
      {
        // on the segment: no distance from the line through the endpoints
        EXPECT_LT(((v - pa).cross(pb - pa)).norm() / exact, 1e-6);
      }
    }
  }
}

TEST(GeodesicSolver, SpherePathFollowsTheGreatCircle)
{
  const SurfelSet s = makeSphere(6);
  GeodesicOptions o;
  GeodesicSolver solver(s.view(), o);
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<std::uint32_t> pick(0, std::uint32_t(s.size() - 1));
  double worst = 0, finalSquares = 0, initialSquares = 0;
  for (int k = 0; k < 10; ++k)
  {
    const std::uint32_t a = pick(rng), b = pick(rng);
    const Vec3 pa = pointOf(s, a), pb = pointOf(s, b);
    if (pa.dot(pb) < -0.95 || a == b)
    {
      continue; // near-antipodal pairs have many geodesics
    }
    const GeodesicResult r = solver.solve(a, b);
    const double exact = sphereGeodesicDistance(pa, pb, 1.0);
    worst = std::max(worst, std::abs(r.Length - exact) / exact);
    EXPECT_LT(std::abs(r.Length - exact) / exact, 0.003);
    finalSquares += std::pow((r.Length - exact) / exact, 2);
    initialSquares += std::pow((r.InitialLength - exact) / exact, 2);
    const Vec3 plane = pa.cross(pb).normalized();
    for (const Vec3& v : r.Path)
    {
      EXPECT_LT(std::abs(v.dot(plane)), 5e-3); // in the great circle's plane (spacing 0.03)
      EXPECT_NEAR(v.norm(), 1.0, 2e-3);        // on the sphere
    }
    EXPECT_EQ(r.Path.front(), pa);
    EXPECT_EQ(r.Path.back(), pb);
  }
  EXPECT_GT(worst, 0); // the pairs were measured
  EXPECT_LT(finalSquares, 0.05 * initialSquares); // RMS error at least 4.5x below the graph path
}

// At the thesis' Alpha the springs pull a path bent around the unit sphere below the
// disks, so it comes out short; the penalty continuation puts it on them.
TEST(GeodesicSolver, PenaltyContinuationRemovesTheShortBias)
{
  const SurfelSet s = makeSphere(4);
  GeodesicOptions plain;
  plain.PenaltyRounds = 0;
  GeodesicOptions penalty;
  ASSERT_GT(penalty.PenaltyRounds, 0); // the default
  GeodesicSolver a(s.view(), plain), b(s.view(), penalty);
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<std::uint32_t> pick(0, std::uint32_t(s.size() - 1));
  double plainSquares = 0, penaltySquares = 0;
  int measured = 0;
  for (int k = 0; k < 8; ++k)
  {
    const std::uint32_t i = pick(rng), j = pick(rng);
    const Vec3 pi = pointOf(s, i), pj = pointOf(s, j);
    if (pi.dot(pj) < -0.95 || pi.dot(pj) > 0.9)
    {
      continue;
    }
    const double exact = sphereGeodesicDistance(pi, pj, 1.0);
    const GeodesicResult ra = a.solve(i, j), rb = b.solve(i, j);
    EXPECT_LT(ra.Length, exact); // the bias: short
    plainSquares += std::pow((ra.Length - exact) / exact, 2);
    penaltySquares += std::pow((rb.Length - exact) / exact, 2);
    for (const Vec3& v : rb.Path)
    {
      EXPECT_NEAR(v.norm(), 1.0, 2e-3);
    }
    ++measured;
  }
  ASSERT_GT(measured, 2);
  EXPECT_LT(penaltySquares, 0.01 * plainSquares); // measured: RMS 0.0066 % -> 0.0002 %
}

TEST(GeodesicSolver, CollapsedSegmentsKeepTheEnergyFinite)
{
  const SurfelSet s = makeSphere(4);
  DiskDistance model(s.view(), 0.5 * s.radii[0]);
  std::mt19937_64 rng(5);
  std::vector<Vec3> path = wobblyPath(rng);
  path[4] = path[5]; // two coincident control points
  PathEnergy energy(model, 0.7, 0.7, 2); // caches sized too small on purpose: they grow
  std::vector<Vec3> gradient;
  const double e = energy.evaluate(path, &gradient, nullptr);
  EXPECT_TRUE(std::isfinite(e));
  for (const Vec3& g : gradient)
  {
    EXPECT_TRUE(g.allFinite());
  }
}

TEST(GeodesicSolver, IdenticalEndsGiveLengthZero)
{
  const SurfelSet s = makeSphere(4);
  GeodesicSolver solver(s.view());
  const GeodesicResult r = solver.solve(17, 17);
  EXPECT_EQ(r.Length, 0.0);
  ASSERT_EQ(r.Path.size(), 1u);
  EXPECT_EQ(r.Path[0], pointOf(s, 17));
}

TEST(GeodesicSolver, DisconnectedEndsAndBadIdsAreRefused)
{
  const SurfelSet two = surfacetest::withShiftedCopy(makePlane(10, 10, 1.0), 5.f);
  GeodesicSolver solver(two.view());
  try
  {
    solver.solve(0, 150);
    FAIL() << "no error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("different components"), std::string::npos) << e.what();
  }
  try
  {
    solver.solve(0, 200);
    FAIL() << "no error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("end id 200 is out of range"), std::string::npos) << e.what();
  }
  SurfelSet bare = two;
  bare.normals.clear();
  EXPECT_THROW(GeodesicSolver(bare.view()), Error);
}

TEST(GeodesicSolver, WeightsThatIgnoreTheSurfaceAreRefused)
{
  const SurfelSet s = makeSphere(3);
  GeodesicOptions o;
  o.Alpha = 0;
  o.Beta = 0;
  iotest::expectError([&] { GeodesicSolver(s.view(), o); }, { "Alpha and Beta are both 0" });
  o.Method = GeodesicMethod::HoferPottmann; // uses neither weight
  EXPECT_NO_THROW(GeodesicSolver(s.view(), o));
  o.Method = GeodesicMethod::Energy;
  o.Beta = 0.7; // the midpoint term alone still sees the surface
  EXPECT_NO_THROW(GeodesicSolver(s.view(), o));
  o.Alpha = std::numeric_limits<double>::quiet_NaN();
  iotest::expectError([&] { GeodesicSolver(s.view(), o); }, { "finite non-negative" });
}

TEST(GeodesicSolver, OptionsOutOfRangeAreRefusedByName)
{
  const SurfelSet s = makeSphere(3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<std::function<void(GeodesicOptions&)>, std::string>> cases = {
    { [&](GeodesicOptions& o) { o.Tolerance = nan; }, "Tolerance must be a finite number >= 0" },
    { [](GeodesicOptions& o) { o.Tolerance = -1; }, "Tolerance must be a finite number >= 0" },
    { [](GeodesicOptions& o) { o.MaxIterations = 0; }, "MaxIterations must be at least 1" },
    { [&](GeodesicOptions& o) { o.CurvatureThreshold = nan; }, "CurvatureThreshold must lie in [0, 180]" },
    { [](GeodesicOptions& o) { o.DistanceThreshold = -2; }, "DistanceThreshold must be a finite number >= 0" },
    { [](GeodesicOptions& o) { o.MaxRefinements = -1; }, "MaxRefinements must not be negative" },
    { [&](GeodesicOptions& o) { o.NoiseThreshold = nan; }, "NoiseThreshold must be a number" },
    { [](GeodesicOptions& o) { o.DenoiseBandwidth = -1; }, "NoiseBandwidth must be a finite number >= 0" },
    { [](GeodesicOptions& o) { o.PenaltyRounds = -1; }, "PenaltyRounds must not be negative" },
    { [](GeodesicOptions& o) { o.PenaltyGrowth = 0.5; }, "PenaltyGrowth must be a finite number >= 1" },
  };
  for (const auto& [spoil, message] : cases)
  {
    GeodesicOptions o;
    spoil(o);
    iotest::expectError([&] { GeodesicSolver(s.view(), o); }, { message });
  }
  GeodesicOptions o;
  o.NoiseThreshold = -1; // negative switches the noise test off: still valid
  o.Tolerance = 0;       // run to MaxIterations: still valid
  EXPECT_NO_THROW(GeodesicSolver(s.view(), o));
}

TEST(GeodesicSolver, PathThatLeavesTheSurfaceAcrossASlitGoesDownIt)
{
  // A plane with a slit 0.5 wide and 5 deep (profile in x-z, extruded along y, spacing
  // 0.25; disk radius 0.18, 0.4 on the walls, mean 0.31). The eSIG goes down and up the
  // slit; the minimised path slides up the walls and crosses the mouth, where it stays
  // within 0.25 of the walls' disks (which stick out above the mouth) but passes between
  // walls that face each other. The geodesic between the two ends runs down the slit:
  // 2.75 + 5 + 0.5 + 5 + 2.75.
  const double exact = 16;
  SurfelSet s;
  auto add = [&](double x, double z, double nx, double nz) {
    for (int j = -6; j <= 6; ++j)
    {
      s.points.insert(s.points.end(), { float(x), float(0.25 * j), float(z) });
      s.normals.insert(s.normals.end(), { float(nx), 0.f, float(nz) });
      s.radii.push_back(nx != 0 ? 0.4f : 0.18f);
    }
  };
  for (int i = 0; i < 12; ++i)
  {
    add(-0.25 - 0.25 * i, 0, 0, 1); // left plane
    add(0.75 + 0.25 * i, 0, 0, 1);  // right plane
  }
  for (int k = 0; k < 20; ++k)
  {
    add(0, -0.125 - 0.25 * k, 1, 0);    // left wall, facing right
    add(0.5, -0.125 - 0.25 * k, -1, 0); // right wall, facing left
  }
  add(0.125, -5, 0, 1); // floor
  add(0.375, -5, 0, 1);
  auto idOf = [&](float x) {
    for (std::size_t k = 0; k < s.size(); ++k)
    {
      if (s.points[3 * k] == x && s.points[3 * k + 1] == 0.f && s.points[3 * k + 2] == 0.f)
      {
        return std::uint32_t(k);
      }
    }
    return std::uint32_t(-1);
  };
  // The defaults: the slit's corners read as noise, so the path runs on averaged disks.
  // (With NoiseThreshold -1 the first minimisation hops over the mouth in one segment,
  // from the left plane's rim onto the right wall, its midpoint 0.14 from the left wall's
  // disk: that the test does not tell from a chord over a concave crease, and the path
  // comes out 6 long.)
  GeodesicSolver solver(s.view());
  const GeodesicResult r = solver.solve(idOf(-2.75f), idOf(3.25f));
  EXPECT_TRUE(r.LeftSurface);
  // Down the slit, in pieces between graph vertices (across the mouth: 6.9); the graph
  // path's chords cut the four corners, 15.17
  EXPECT_GT(r.Length, 0.9 * exact);
  EXPECT_LT(r.Length, 1.01 * r.InitialLength);
  for (const Vec3& v : r.Path)
  {
    // never in the open space of the slit: on a wall (x = 0 or 0.5) or near the floor
    EXPECT_FALSE(v.x() > 0.05 && v.x() < 0.45 && v.z() > -4.5) << v.transpose();
  }
}

TEST(GeodesicSolver, PathThroughAThinPlateIsCaught)
{
  // A closed 1 x 1 x t box surfelized to 20,000 surfels (median radius 0.01), from the
  // top surfel nearest (0.3, 0.5) to the bottom one under it. The eSIG goes round the
  // rim at x = 0 (exact 0.6 + t); the minimised paths went straight through, within a
  // disk radius of both sides' disks (Surfels, t = 0.01: 0.017) or of the MLS surface
  // (t = 0.02: 0.037).
  for (const auto& [thickness, model] :
    { std::pair{ 0.01, SurfaceModel::Surfels }, std::pair{ 0.02, SurfaceModel::MLS } })
  {
    SurfelSet box;
    for (int i = 0; i < 8; ++i)
    {
      box.points.insert(box.points.end(), { float(i & 1), float((i >> 1) & 1), i & 4 ? float(thickness) : 0.f });
    }
    const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 },
      { 1, 3, 7, 5 } };
    box.faceOffsets.push_back(0);
    for (const auto& q : quads)
    {
      box.faceIndices.insert(box.faceIndices.end(), { q[0], q[1], q[2], q[3] });
      box.faceOffsets.push_back(static_cast<std::int64_t>(box.faceIndices.size()));
    }
    SurfelizeOptions surfelizing;
    surfelizing.UseTargetCount = true;
    surfelizing.TargetCount = 20000;
    const SurfelSet s = surfelize(meshView(box), surfelizing).surfels;
    const auto nearest = [&](float z) {
      std::uint32_t best = 0;
      double bestD = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < s.size(); ++i)
      {
        const Vec3 p = pointOf(s, i);
        const double d = (p - Vec3(0.3, 0.5, z)).norm();
        if (p.z() == z && d < bestD)
        {
          bestD = d;
          best = std::uint32_t(i);
        }
      }
      return best;
    };
    GeodesicOptions o;
    o.Surface = model;
    GeodesicSolver solver(s.view(), o);
    const GeodesicResult r = solver.solve(nearest(float(thickness)), nearest(0.f));
    EXPECT_TRUE(r.LeftSurface) << thickness;
    EXPECT_GT(r.Length, 0.9 * (0.6 + thickness)) << thickness;
    EXPECT_LE(r.Length, r.InitialLength) << thickness;
  }
}

TEST(GeodesicSolver, ShortPathsOnNoiseAreNotTakenForCuts)
{
  // On noise the eSIG often joins near neighbours through a third surfel, over twice
  // as long as the geodesic: that is no cut through the solid (the rule for long paths
  // made such pairs up to 3.7 times too long, with LeftSurface set).
  SurfacePerturbation noise;
  noise.NoiseLevel = 100;
  noise.Seed = 3;
  const SurfelSet s = makePlane(50, 50, 1.0, noise);
  for (const SurfaceModel model : { SurfaceModel::Surfels, SurfaceModel::MLS })
  {
    GeodesicOptions o;
    o.Surface = model;
    GeodesicSolver solver(s.view(), o);
    std::mt19937 rng(5);
    double worst = 0;
    for (int k = 0; k < 100; ++k)
    {
      const int ax = int(rng() % 50), ay = int(rng() % 50);
      const int bx = std::clamp(ax + int(rng() % 5) - 2, 0, 49), by = std::clamp(ay + int(rng() % 5) - 2, 0, 49);
      const std::uint32_t a = std::uint32_t(ay * 50 + ax), b = std::uint32_t(by * 50 + bx);
      if (a == b)
      {
        continue;
      }
      const GeodesicResult r = solver.solve(a, b);
      const double planar = std::hypot(s.points[3 * a] - s.points[3 * b], s.points[3 * a + 1] - s.points[3 * b + 1]);
      EXPECT_FALSE(r.LeftSurface) << a << " " << b;
      worst = std::max(worst, r.Length / planar - 1);
    }
    EXPECT_LT(worst, 0.1);
  }
}

TEST(GeodesicSolver, StiffPenaltiesGetAWarning)
{
  GeodesicOptions o;
  EXPECT_TRUE(stiffPenaltyWarning(o).empty());
  o.Alpha = StiffPenalty;
  EXPECT_TRUE(stiffPenaltyWarning(o).empty());
  o.Beta = 2 * StiffPenalty;
  const std::string text = stiffPenaltyWarning(o);
  EXPECT_NE(text.find("Alpha 1e+03 and Beta 2e+03"), std::string::npos) << text;
  EXPECT_NE(text.find("PenaltyRounds"), std::string::npos) << text;
  o.Method = GeodesicMethod::HoferPottmann; // ignores the weights
  EXPECT_TRUE(stiffPenaltyWarning(o).empty());
}

namespace
{
// Random pairs of distinct surfels, the same for a given seed.
std::vector<std::pair<std::uint32_t, std::uint32_t>> randomPairs(std::size_t surfels, std::size_t count, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::uint32_t> id(0, static_cast<std::uint32_t>(surfels - 1));
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  while (pairs.size() < count)
  {
    const std::uint32_t a = id(rng), b = id(rng);
    if (a != b)
    {
      pairs.emplace_back(a, b);
    }
  }
  return pairs;
}

void expectSameResult(const GeodesicResult& a, const GeodesicResult& b, const std::string& what)
{
  EXPECT_EQ(a.Path, b.Path) << what;
  EXPECT_EQ(a.InitialPath, b.InitialPath) << what;
  EXPECT_EQ(a.Length, b.Length) << what;
  EXPECT_EQ(a.Iterations, b.Iterations) << what;
  EXPECT_EQ(a.LeftSurface, b.LeftSurface) << what;
}

// solveAll on four threads, and solve() with each path's energy on three threads (as
// many as there are cores, if fewer), against solve() on one thread on each pair in
// turn, on a fresh solver each (lazily set up disks and placements start from nothing
// in all).
void expectBatchEqualsOneByOne(const SurfelSet& s, const GeodesicOptions& options, std::size_t count)
{
  const auto pairs = randomPairs(s.size(), count, 5);
  GeodesicSolver serial(s.view(), options), batch(s.view(), options), shared(s.view(), options);
  const std::vector<GeodesicResult> all = batch.solveAll(pairs, {}, 4);
  ASSERT_EQ(all.size(), pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k)
  {
    const GeodesicResult one = serial.solve(pairs[k].first, pairs[k].second, 1);
    expectSameResult(all[k], one, "batch, pair " + std::to_string(k));
    expectSameResult(shared.solve(pairs[k].first, pairs[k].second, 3), one, "3 threads, pair " + std::to_string(k));
  }
  // A batch of one pair shares that pair's evaluations among its threads.
  GeodesicSolver single(s.view(), options);
  const std::vector<GeodesicResult> first = single.solveAll({ pairs[0] }, {}, 2);
  ASSERT_EQ(first.size(), 1u);
  expectSameResult(first[0], all[0], "batch of one"); // both the first pair of a fresh solver
}
} // namespace

TEST(GeodesicSolver, BatchOnThreadsEqualsOnePairAfterAnother)
{
  // Curved disks (their curvature set up when first needed), noise-averaged disks, the
  // MLS model plain and displaced (which runs on one thread), and Hofer-Pottmann.
  const SurfelSet clean = makeSphere(4);
  SurfacePerturbation noise;
  noise.NoiseLevel = 100;
  noise.Seed = 3;
  const SurfelSet noisy = makeSphere(4, 1.0, noise);
  GeodesicOptions surfels, mls, hp;
  mls.Surface = SurfaceModel::MLS;
  hp.Method = GeodesicMethod::HoferPottmann;
  expectBatchEqualsOneByOne(clean, surfels, 24);
  expectBatchEqualsOneByOne(noisy, surfels, 24);
  expectBatchEqualsOneByOne(clean, mls, 6);
  expectBatchEqualsOneByOne(noisy, mls, 6);
  expectBatchEqualsOneByOne(clean, hp, 6);
}

TEST(GeodesicSolver, BatchReportsTheFirstBadPairAndStopsWhenAsked)
{
  const SurfelSet two = surfacetest::withShiftedCopy(makePlane(10, 10, 1.0), 5.f);
  GeodesicSolver solver(two.view());
  // Pairs 0-5 and 7 are fine; 6 joins the two planes, 9 names no surfel.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs = randomPairs(100, 10, 7);
  pairs[6] = { 3, 150 };
  pairs[9] = { 3, 500 };
  try
  {
    solver.solveAll(pairs, {}, 4);
    FAIL() << "no error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("surfel 3 and the end surfel 150"), std::string::npos) << e.what();
  }
  // A stop asked for before the batch starts runs no pair; one asked after the first
  // pair keeps that pair on one thread, and on two the pairs before the first one not
  // done, as solve() gives them.
  const auto more = randomPairs(100, 40, 8);
  std::size_t reports = 0;
  EXPECT_TRUE(solver.solveAll(more, [&](std::size_t) { return ++reports, false; }, 2).empty());
  EXPECT_EQ(reports, 1u);
  auto afterOne = [](std::size_t done) { return done < 1; };
  EXPECT_EQ(solver.solveAll(more, afterOne, 1).size(), 1u);
  const std::vector<GeodesicResult> some = solver.solveAll(more, afterOne, 2);
  EXPECT_GE(some.size(), 1u);
  for (std::size_t k = 0; k < some.size(); ++k)
  {
    EXPECT_EQ(some[k].Length, solver.solve(more[k].first, more[k].second).Length);
  }
  // A progress callback that throws stops the batch and its error comes through.
  EXPECT_THROW(solver.solveAll(more, [](std::size_t done) -> bool {
    if (done > 0)
    {
      throw std::runtime_error("observer failed");
    }
    return true;
  }, 2), std::runtime_error);
}
