// SPDX-License-Identifier: BSD-3-Clause
// Dense spherical mapping (issue 5): known answers on a sphere, stress gradients against
// finite differences, bijectivity on an ellipsoid and a cube-like surface, fixed-seed
// reproducibility and the genus-0 checks.
#include "SurfaceTestHelpers.h"

#include "common/Error.h"
#include "graph/ShortestPaths.h"
#include "graph/SurfelGraph.h"
#include "io/OffIO.h"
#include "mapping/SphericalMapping.h"
#include "mapping/SphericalStress.h"
#include "surfaces/AnalyticSurfaces.h"
#include "surfaces/MeshSurfels.h"
#include "surfelize/Surfelizer.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cmath>
#include <functional>
#include <random>

using namespace surfelkit;

namespace
{
template <class T>
SpherePoint point(const std::vector<T>& xyz, std::size_t i)
{
  return SpherePoint(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
}

// A model's points as sphere coordinates (the fold tests take doubles).
std::vector<double> asDoubles(const std::vector<float>& xyz)
{
  return std::vector<double>(xyz.begin(), xyz.end());
}

MeshFaces facesOf(const SurfelSet& s)
{
  return MeshFaces{ s.faceOffsets.data(), s.faceIndices.data(), s.faceCount() };
}

// Orientation of every generator triangle on the sphere: a bijective, fold-free mapping
// turns them all the same way (foldedFaces, checked against known answers below).
void expectTrianglesAgree(const SurfelSet& s, const std::vector<double>& sphere)
{
  const FaceFolds folds = foldedFaces(facesOf(s), sphere);
  EXPECT_EQ(std::min(folds.Positive, folds.Negative), 0u)
    << folds.Positive << " triangles one way, " << folds.Negative << " the other";
  EXPECT_EQ(folds.Folded, 0u);
}

// Smallest angle between two mapped surfels, relative to the mean spacing sqrt(4 pi / N).
double closestPairOverSpacing(const std::vector<double>& sphere)
{
  const std::size_t n = sphere.size() / 3;
  double closest = 10;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = i + 1; j < n; ++j)
    {
      closest = std::min(closest, (point(sphere, i) - point(sphere, j)).norm());
    }
  }
  return closest / std::sqrt(4 * M_PI / double(n));
}

SphericalMappingOptions denseOptions(int references)
{
  SphericalMappingOptions o;
  o.ReferenceCount = references;
  o.Seed = 3;
  return o;
}
} // namespace

TEST(SphericalMapping, SphereMapsToItselfUpToRotation)
{
  const SurfelSet sphere = makeSphere(4); // 1,026 surfels on the unit sphere
  const SphericalMappingResult r = sphericalMapping(sphere.view(), denseOptions(50));
  // The only error left is the eSIG's: its distances run about 1.5 % long.
  EXPECT_LT(r.RMSMappingError, 0.02);
  EXPECT_EQ(r.FoldedFraction, 0.0);
  // Best orthogonal map from the input onto the output (Kabsch, mirror allowed).
  Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < sphere.size(); ++i)
  {
    cross += point(r.SphereCoordinates, i) * point(sphere.points, i).transpose();
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d rotation = svd.matrixU() * svd.matrixV().transpose();
  double worst = 0;
  for (std::size_t i = 0; i < sphere.size(); ++i)
  {
    worst = std::max(worst, (rotation * point(sphere.points, i) - point(r.SphereCoordinates, i)).norm());
  }
  EXPECT_LT(worst, 0.03) << "largest distance from a rotation of the input";
}

// Eq. 3.3 recomputed from its definition (SphericalMapping.h) with nothing of the
// mapping code but the result: the eSIG's distance fields from the error samples, the
// scale D as twice their mean, d the arc between the mapped points over pi. Every
// threshold on RMSMappingError in these tests and the benchmark rests on this.
TEST(SphericalMapping, MappingErrorMatchesItsDefinition)
{
  const SurfelSet ellipsoid = makeEllipsoid(4, 1.5, 1.0, 0.5);
  SphericalMappingOptions o = denseOptions(20);
  o.ErrorSampleCount = 40;
  const SphericalMappingResult r = sphericalMapping(ellipsoid.view(), o);
  ASSERT_EQ(r.ErrorSamples.size(), 40u);
  const std::size_t N = ellipsoid.size();
  const SurfelGraph graph = SurfelGraph::build(ellipsoid.view(), o.Graph);
  std::vector<std::vector<double>> fields;
  double sum = 0;
  for (const std::uint32_t s : r.ErrorSamples)
  {
    fields.push_back(distanceField(graph, { s }));
    for (const double g : fields.back())
    {
      sum += g;
    }
  }
  const double scale = 2 * sum / double(N * r.ErrorSamples.size());
  EXPECT_NEAR(r.DistanceScale, scale, 1e-6 * scale);
  double squares = 0;
  for (std::size_t i = 0; i < N; ++i)
  {
    double num = 0, den = 0;
    for (std::size_t k = 0; k < r.ErrorSamples.size(); ++k)
    {
      const SpherePoint a = point(r.SphereCoordinates, i), b = point(r.SphereCoordinates, r.ErrorSamples[k]);
      const double d = std::atan2(a.cross(b).norm(), a.dot(b)) / M_PI, delta = fields[k][i] / scale;
      num += (d - delta) * (d - delta);
      den += delta * delta;
    }
    const double eps = std::sqrt(num / den);
    ASSERT_NEAR(r.MappingError[i], eps, 1e-5 * eps + 1e-7) << "surfel " << i;
    squares += eps * eps;
  }
  EXPECT_NEAR(r.RMSMappingError, std::sqrt(squares / double(N)), 1e-6);
}

TEST(SphericalMapping, SquareStressGradientMatchesFiniteDifferences)
{
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss;
  const std::size_t n = 12;
  std::vector<SpherePoint> x(n);
  for (SpherePoint& p : x)
  {
    p = SpherePoint(gauss(rng), gauss(rng), gauss(rng)).normalized();
  }
  std::vector<float> delta(n * n, 0.f);
  std::uniform_real_distribution<float> u(0.05f, 0.95f);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t k = i + 1; k < n; ++k)
    {
      delta[i * n + k] = delta[k * n + i] = u(rng);
    }
  }
  std::vector<SpherePoint> gradient;
  squareStress(x, delta.data(), &gradient);
  const double h = 1e-6;
  for (std::size_t i = 0; i < n; ++i)
  {
    SpherePoint e1, e2;
    tangentBasis(x[i], e1, e2);
    EXPECT_NEAR(gradient[i].dot(x[i]), 0.0, 1e-12) << "the gradient is tangent";
    for (const SpherePoint& e : { e1, e2 })
    {
      std::vector<SpherePoint> plus = x, minus = x;
      plus[i] = moveOnSphere(x[i], h * e);
      minus[i] = moveOnSphere(x[i], -h * e);
      const double numeric = (squareStress(plus, delta.data(), nullptr) - squareStress(minus, delta.data(), nullptr)) / (2 * h);
      EXPECT_NEAR(gradient[i].dot(e), numeric, 1e-6 * (1 + std::abs(numeric))) << "point " << i;
    }
  }
}

TEST(SphericalMapping, PointStressGradientMatchesFiniteDifferences)
{
  std::mt19937_64 rng(9);
  std::normal_distribution<double> gauss;
  std::vector<SpherePoint> anchors(30);
  std::vector<double> targets(30), weights(30);
  for (std::size_t m = 0; m < anchors.size(); ++m)
  {
    anchors[m] = SpherePoint(gauss(rng), gauss(rng), gauss(rng)).normalized();
    targets[m] = std::abs(gauss(rng)) * 0.3;
    weights[m] = m % 3 == 0 ? 2.0 : 1.0;
  }
  auto term = [&](std::size_t m, SpherePoint& a, double& t, double& w) {
    a = anchors[m];
    t = targets[m];
    w = weights[m];
  };
  const SpherePoint x = SpherePoint(0.3, -0.5, 0.8).normalized();
  SpherePoint e1, e2;
  tangentBasis(x, e1, e2);
  Eigen::Vector2d g;
  Eigen::Matrix2d gaussNewton;
  pointStress(x, anchors.size(), term, e1, e2, &g, &gaussNewton);
  const double h = 1e-6;
  for (int c = 0; c < 2; ++c)
  {
    const SpherePoint e = c == 0 ? e1 : e2;
    const double numeric = (pointStress(moveOnSphere(x, h * e), anchors.size(), term, e1, e2, nullptr, nullptr) -
                             pointStress(moveOnSphere(x, -h * e), anchors.size(), term, e1, e2, nullptr, nullptr)) /
      (2 * h);
    EXPECT_NEAR(g[c], numeric, 1e-7 * (1 + std::abs(numeric)));
  }
  EXPECT_GT(gaussNewton.determinant(), 0.0);
  // The fit lands at a stationary point with a lower stress.
  SpherePoint fitted = x;
  const double before = pointStress(x, anchors.size(), term, e1, e2, nullptr, nullptr);
  const double after = fitPoint(fitted, anchors.size(), term, 100);
  EXPECT_LT(after, before);
  tangentBasis(fitted, e1, e2);
  pointStress(fitted, anchors.size(), term, e1, e2, &g, &gaussNewton);
  EXPECT_LT(g.norm(), 1e-4);
}

TEST(SphericalMapping, EllipsoidMapsBijectively)
{
  const SurfelSet ellipsoid = makeEllipsoid(4, 1.5, 1.0, 0.5);
  const MeshFaces faces = facesOf(ellipsoid);
  const SphericalMappingResult r = sphericalMapping(ellipsoid.view(), denseOptions(50), {}, &faces);
  EXPECT_EQ(r.FoldedFraction, 0.0);
  expectTrianglesAgree(ellipsoid, r.SphereCoordinates);
  EXPECT_GT(closestPairOverSpacing(r.SphereCoordinates), 0.05) << "two surfels on (nearly) one spot";
  // Not a sphere: some distortion is unavoidable, but far below a failed mapping's.
  EXPECT_GT(r.RMSMappingError, 0.05);
  EXPECT_LT(r.RMSMappingError, 0.2);
  for (std::size_t i = 0; i < ellipsoid.size(); ++i)
  {
    ASSERT_NEAR(point(r.SphereCoordinates, i).norm(), 1.0, 1e-5);
  }
}

TEST(SphericalMapping, RoundedCubeMapsBijectively)
{
  const SurfelSet cube = makeRoundedCube(4, 8.0);
  const SphericalMappingResult r = sphericalMapping(cube.view(), denseOptions(50));
  EXPECT_EQ(r.FoldedFraction, 0.0);
  expectTrianglesAgree(cube, r.SphereCoordinates);
  EXPECT_GT(closestPairOverSpacing(r.SphereCoordinates), 0.05) << "two surfels on (nearly) one spot";
  EXPECT_LT(r.RMSMappingError, 0.1);
}

TEST(SphericalMapping, StepsThreeToFiveLowerTheStress)
{
  const SurfelSet ellipsoid = makeEllipsoid(4, 1.5, 1.0, 0.5);
  SphericalMappingOptions o = denseOptions(20);
  o.Iterations = 0; // steps 1 and 2 only
  const SphericalMappingResult start = sphericalMapping(ellipsoid.view(), o);
  o.Iterations = 3;
  const SphericalMappingResult refined = sphericalMapping(ellipsoid.view(), o);
  EXPECT_EQ(refined.References, start.References);
  EXPECT_LT(refined.Stress, 0.98 * start.Stress);
  EXPECT_LT(refined.RMSMappingError, start.RMSMappingError);
}

TEST(SphericalMapping, RelaxationIsCheckedOnHeldOutSurfels)
{
  const SurfelSet ellipsoid = makeEllipsoid(4, 1.5, 1.0, 0.5);
  SphericalMappingOptions o = denseOptions(20);
  const SphericalMappingResult guarded = sphericalMapping(ellipsoid.view(), o);
  EXPECT_GT(guarded.ValidationError, 0.0);
  EXPECT_LT(guarded.ValidationError, 0.3);
  EXPECT_LE(guarded.OuterIterations + (guarded.RelaxationRejected ? 1 : 0), o.Iterations);
  // The validation samples are drawn after S_r: the error samples (and so eq. 3.3) do
  // not depend on them.
  o.ValidationSampleCount = 0;
  const SphericalMappingResult unguarded = sphericalMapping(ellipsoid.view(), o);
  EXPECT_EQ(unguarded.ErrorSamples, guarded.ErrorSamples);
  EXPECT_EQ(unguarded.References, guarded.References);
  EXPECT_FALSE(unguarded.RelaxationRejected);
  EXPECT_EQ(unguarded.ValidationError, 0.0);
  EXPECT_GE(unguarded.OuterIterations, 1);
  // A round is only kept when it lowered the held-out error.
  o.ValidationSampleCount = 16;
  o.Iterations = 1;
  // Seed 0 is one where the first round raised the held-out error (measured 8 of seeds
  // 0-15; against 1000 partners the guard is within noise here, +-0.0006).
  o.Seed = 0;
  const SphericalMappingResult one = sphericalMapping(ellipsoid.view(), o);
  EXPECT_TRUE(one.RelaxationRejected);
  EXPECT_EQ(one.OuterIterations, 0);
  o.Seed = denseOptions(20).Seed;
  o.Method = SphericalMappingMethod::SquareInterpolated;
  o.ReferenceCount = 100;
  const SphericalMappingResult square = sphericalMapping(ellipsoid.view(), o);
  EXPECT_EQ(square.ValidationError, 0.0);
  EXPECT_EQ(square.ErrorSamples, guarded.ErrorSamples);
}

// Step 6 fits the surfels to random partners at distances estimated through the
// references. It is judged here against 1000 partners, not on the 16 held-out surfels
// that decide whether a round is kept (a kept round lowers their error by construction).
// On the level-5 ellipsoid under the uniform stress, unchecked rounds lower eq. 3.3
// (measured 0.125821 -> 0.125510 -> 0.125464) and leave the mapping nearly fold-free.
// Under the default weights they do not help here (0.125320 -> 0.125331), and the
// held-out check undoes the round: the map is then the one without step 6, bit for bit.
TEST(SphericalMapping, PartnerRoundsLowerTheErrorAgainstManyPartners)
{
  const SurfelSet ellipsoid = makeEllipsoid(5, 1.5, 1.0, 0.5);
  const MeshFaces faces = facesOf(ellipsoid);
  SphericalMappingOptions o = denseOptions(100);
  o.CellWeights = false;
  o.ErrorWeights = false;
  o.ErrorSampleCount = 1000;
  o.ValidationSampleCount = 0;
  o.PartnerRounds = 0;
  const SphericalMappingResult without = sphericalMapping(ellipsoid.view(), o, {}, &faces);
  EXPECT_EQ(without.PartnerRoundsKept, 0);
  o.PartnerRounds = 1;
  const SphericalMappingResult one = sphericalMapping(ellipsoid.view(), o, {}, &faces);
  EXPECT_EQ(one.PartnerRoundsKept, 1);
  EXPECT_EQ(one.ErrorSamples, without.ErrorSamples);
  EXPECT_LT(one.RMSMappingError, without.RMSMappingError - 1e-4);
  o.PartnerRounds = 2;
  const SphericalMappingResult two = sphericalMapping(ellipsoid.view(), o, {}, &faces);
  EXPECT_EQ(two.PartnerRoundsKept, 2);
  EXPECT_FALSE(two.PartnerRejected);
  EXPECT_LT(two.RMSMappingError, one.RMSMappingError);
  // Not quite fold-free on the faces (measured: 0.46 % of the surfels on folded faces,
  // 0.63 % without step 6); FoldedFraction counts the surfels on them.
  EXPECT_LT(foldedFaces(faces, two.SphereCoordinates).Folded, faces.FaceCount / 500);
  EXPECT_LE(two.FoldedFraction, without.FoldedFraction);
  const std::vector<std::uint8_t> onFolded = foldedFaces(faces, two.SphereCoordinates).OnFoldedFace;
  EXPECT_EQ(two.Folded, onFolded);
  EXPECT_EQ(two.FoldedFraction,
    double(std::count(onFolded.begin(), onFolded.end(), std::uint8_t(1))) / double(ellipsoid.size()));
  // The defaults: weights on, 100 partners, the held-out check.
  SphericalMappingOptions d = denseOptions(100);
  d.PartnerRounds = 0;
  const SphericalMappingResult noStep6 = sphericalMapping(ellipsoid.view(), d, {}, &faces);
  d.PartnerRounds = 1;
  const SphericalMappingResult checked = sphericalMapping(ellipsoid.view(), d, {}, &faces);
  EXPECT_TRUE(checked.PartnerRejected);
  EXPECT_EQ(checked.PartnerRoundsKept, 0);
  EXPECT_EQ(checked.SphereCoordinates, noStep6.SphereCoordinates);
  EXPECT_EQ(checked.ValidationError, noStep6.ValidationError);
}

// The weights of steps 3-6 aim at the expectation of eq. 3.3 over its random partners, so
// they are judged against many partners (100 leave differences of this size in the
// sampling noise). Measured here: 0.12549 uniform, 0.12532 weighted.
TEST(SphericalMapping, WeightsLowerTheErrorAgainstManyPartners)
{
  const SurfelSet ellipsoid = makeEllipsoid(5, 1.5, 1.0, 0.5);
  const MeshFaces faces = facesOf(ellipsoid);
  SphericalMappingOptions o = denseOptions(100);
  o.ErrorSampleCount = 1000;
  const SphericalMappingResult weighted = sphericalMapping(ellipsoid.view(), o, {}, &faces);
  o.CellWeights = false;
  o.ErrorWeights = false;
  const SphericalMappingResult uniform = sphericalMapping(ellipsoid.view(), o, {}, &faces);
  EXPECT_EQ(weighted.ErrorSamples, uniform.ErrorSamples);
  EXPECT_LT(weighted.RMSMappingError, uniform.RMSMappingError - 1e-4);
  EXPECT_EQ(weighted.FoldedFraction, 0.0);
  EXPECT_EQ(foldedFaces(faces, weighted.SphereCoordinates).Folded, 0u);
  // Each weighting alone: the cell weights carry most of the gain.
  o.CellWeights = true;
  const SphericalMappingResult cells = sphericalMapping(ellipsoid.view(), o, {}, &faces);
  EXPECT_LT(cells.RMSMappingError, uniform.RMSMappingError);
}

TEST(SphericalMapping, SquareInterpolatedBaselineOnASphere)
{
  const SurfelSet sphere = makeSphere(4);
  SphericalMappingOptions o = denseOptions(200);
  o.Method = SphericalMappingMethod::SquareInterpolated;
  const SphericalMappingResult r = sphericalMapping(sphere.view(), o);
  EXPECT_EQ(r.References.size(), 200u);
  EXPECT_EQ(r.OuterIterations, 0);
  EXPECT_LT(r.RMSMappingError, 0.03);
  EXPECT_LT(r.Stress, 0.03);
}

TEST(SphericalMapping, FixedSeedReproduces)
{
  const SurfelSet ellipsoid = makeEllipsoid(3, 1.2, 1.0, 0.8);
  const SphericalMappingResult a = sphericalMapping(ellipsoid.view(), denseOptions(20));
  const SphericalMappingResult b = sphericalMapping(ellipsoid.view(), denseOptions(20));
  EXPECT_EQ(a.References, b.References);
  EXPECT_EQ(a.ErrorSamples, b.ErrorSamples);
  EXPECT_EQ(a.SphereCoordinates, b.SphereCoordinates);
  EXPECT_EQ(a.MappingError, b.MappingError);
  SphericalMappingOptions other = denseOptions(20);
  other.Seed = 4;
  const SphericalMappingResult c = sphericalMapping(ellipsoid.view(), other);
  EXPECT_NE(a.ErrorSamples, c.ErrorSamples);
}

TEST(SphericalMapping, FarthestPointReferencesAreSpread)
{
  const SurfelSet sphere = makeSphere(4);
  const SphericalMappingResult r = sphericalMapping(sphere.view(), denseOptions(12));
  // The first reference's farthest surfel is next: nearly antipodal on a sphere.
  EXPECT_LT(point(sphere.points, r.References[0]).dot(point(sphere.points, r.References[1])), -0.99);
  // Twice the mean geodesic distance: the diameter pi on the unit sphere.
  EXPECT_NEAR(r.DistanceScale, M_PI, 0.06 * M_PI);
  double closest = 2;
  for (std::size_t i = 0; i < r.References.size(); ++i)
  {
    for (std::size_t k = i + 1; k < r.References.size(); ++k)
    {
      closest = std::min(closest, (point(sphere.points, r.References[i]) - point(sphere.points, r.References[k])).norm());
    }
  }
  EXPECT_GT(closest, 0.6) << "12 references on a unit sphere keep well apart";
}

TEST(SphericalMapping, RefusesOpenSurfaces)
{
  const auto refusal = [](const SurfelSet& s, int n, const MeshFaces* faces = nullptr) {
    try
    {
      sphericalMapping(s.view(), denseOptions(n), {}, faces);
    }
    catch (const Error& e)
    {
      return std::string(e.what());
    }
    return std::string("mapped");
  };
  const SurfelSet plane = makePlane(30, 30);
  std::string text = refusal(plane, 10);
  EXPECT_NE(text.find("the rim of a hole"), std::string::npos) << text;
  EXPECT_NE(refusal(makeCylinder(40, 20, 1.0, 1.0), 10), "mapped");
  // Too few for a rim group of 8, yet flat: six surfels (as five in a row) used to map.
  SurfelSet six = makePlane(3, 2);
  text = refusal(six, 4);
  EXPECT_NE(text.find("lie in one plane (or on a line)"), std::string::npos) << text;
  // Far from the origin (5e3, within requirePoints' 1e4 diagonals) and tilted, float
  // rounding lifts it off its plane: still flat.
  for (std::size_t i = 0; i < six.size(); ++i)
  {
    float* p = &six.points[3 * i];
    const float x = p[0], z = p[2];
    p[0] = 5e3f + 0.6f * x - 0.8f * z;
    p[2] = 5e3f + 0.8f * x + 0.6f * z;
  }
  text = refusal(six, 4);
  EXPECT_NE(text.find("lie in one plane (or on a line)"), std::string::npos) << text;
  // With its triangles, the plane fails the exact mesh check, which counts the edges.
  const MeshFaces faces = facesOf(plane);
  text = refusal(plane, 10, &faces);
  EXPECT_NE(text.find("116 boundary edges"), std::string::npos) << text;
}

TEST(SphericalMapping, RimCountKeepsOnlyLongGroups)
{
  // A row of 12 disks of radius 0.1, 0.3 apart (linked: 0.3 <= 2 (0.1 + 0.1)), and two
  // pairs far from it and from each other.
  SurfelSet s;
  for (int i = 0; i < 12; ++i)
  {
    s.points.insert(s.points.end(), { 0.3f * i, 0, 0 });
  }
  s.points.insert(s.points.end(), { 0, 5, 0, 0.35f, 5, 0, 0, -5, 0, 0, -5, 0.39f });
  s.normals.assign(s.points.size(), 0.f);
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    s.normals[3 * i + 2] = 1;
  }
  s.radii.assign(s.size(), 0.1f);
  std::vector<std::size_t> boundary;
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    if (i != 4)
    {
      boundary.push_back(i);
    }
  }
  // Without surfel 4 the row breaks into 4 and 7 (0.6 apart > 0.4), neither of 8.
  EXPECT_EQ(rimSurfelCount(s.view(), boundary), 0u);
  EXPECT_EQ(rimSurfelCount(s.view(), boundary, 4), 11u);
  EXPECT_EQ(rimSurfelCount(s.view(), boundary, 2), 15u);
  boundary.push_back(4);
  EXPECT_EQ(rimSurfelCount(s.view(), boundary), 12u);
  // Radii widen the link: the pair at y = -5 (0.39 apart) joins only with 0.1-wide disks.
  s.radii[14] = s.radii[15] = 0.09f;
  EXPECT_EQ(rimSurfelCount(s.view(), boundary, 2), 14u);
}

// The level-6 sphere (16,386 surfels) with holes of radius rho mean disk radii cut
// around random centres.
SurfelSet sphereWithHoles(int holes, double rho)
{
  const SurfelSet sphere = makeSphere(6);
  double meanRadius = 0;
  for (float r : sphere.radii)
  {
    meanRadius += r / double(sphere.size());
  }
  std::mt19937 rng(1);
  std::normal_distribution<double> gauss;
  std::vector<Eigen::Vector3d> centres;
  for (int h = 0; h < holes; ++h)
  {
    centres.push_back(Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized());
  }
  SurfelSet cut;
  for (std::size_t i = 0; i < sphere.size(); ++i)
  {
    const Eigen::Vector3d p(sphere.points[3 * i], sphere.points[3 * i + 1], sphere.points[3 * i + 2]);
    if (std::none_of(centres.begin(), centres.end(), [&](const Eigen::Vector3d& c) { return (p - c).norm() < rho * meanRadius; }))
    {
      cut.points.insert(cut.points.end(), &sphere.points[3 * i], &sphere.points[3 * i + 3]);
      cut.normals.insert(cut.normals.end(), &sphere.normals[3 * i], &sphere.normals[3 * i + 3]);
      cut.radii.push_back(sphere.radii[i]);
    }
  }
  return cut;
}

TEST(SphericalMapping, SmallHolesGetAWarningLargerOnesAreRefused)
{
  // Measured (a helper's review): 20 holes of 2 mean radii leave 41 boundary surfels, in
  // groups under 8, against 32 allowed; 60 holes of 2.5 radii 227, 89 in long groups.
  const SphericalMappingResult small = sphericalMapping(sphereWithHoles(20, 2.0).view(), denseOptions(10));
  EXPECT_NE(small.GapWarning.find("so do small holes"), std::string::npos) << small.GapWarning;
  EXPECT_EQ(sphericalMapping(makeSphere(6).view(), denseOptions(10)).GapWarning, "");
  try
  {
    sphericalMapping(sphereWithHoles(60, 2.5).view(), denseOptions(10));
    ADD_FAILURE() << "60 holes were mapped";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("the rim of a hole"), std::string::npos) << e.what();
  }
}

// A triangular prism of side 1 and length 2 (120-degree bends along its long edges),
// closed or without its top cap.
SurfelSet trianglePrism(bool closed)
{
  SurfelSet prism;
  const float apex = 0.5f * std::sqrt(3.f);
  prism.points = { 0, 0, 0, 1, 0, 0, 0.5f, apex, 0, 0, 0, 2, 1, 0, 2, 0.5f, apex, 2 };
  std::vector<std::array<std::int64_t, 3>> triangles = { { 0, 2, 1 } };
  if (closed)
  {
    triangles.push_back({ 3, 4, 5 });
  }
  for (std::int64_t i = 0; i < 3; ++i)
  {
    const std::int64_t j = (i + 1) % 3;
    triangles.push_back({ i, j, j + 3 });
    triangles.push_back({ i, j + 3, i + 3 });
  }
  prism.faceOffsets = { 0 };
  for (const auto& t : triangles)
  {
    prism.faceIndices.insert(prism.faceIndices.end(), t.begin(), t.end());
    prism.faceOffsets.push_back(std::int64_t(prism.faceIndices.size()));
  }
  return prism;
}

TEST(SphericalMapping, BoundaryTestSeesAcrossCreasesOverNinetyDegrees)
{
  // Surfelized, each face of a crease gets its own row of disks in its own plane. Seen in
  // a row disk's plane, the other face of a 120-degree bend folds back to the near side,
  // and the eSIG's normal test (100 degrees) dropped it before the eSIG joined sharp
  // creases (JoinSharpCreases): the graph-only test then called 1,474
  // of these 9,972 surfels boundary surfels (measured by a helper's reimplementation),
  // where 19 are allowed. What is left (6) sits at its six corners (total angle 240).
  SurfelizeOptions options;
  options.UseTargetCount = true;
  options.TargetCount = 10000;
  const SurfelSet closed = surfelize(meshView(trianglePrism(true)), options).surfels;
  const SurfelSet open = surfelize(meshView(trianglePrism(false)), options).surfels;
  const std::size_t closedBoundary = boundarySurfels(SurfelGraph::build(closed.view()), closed.view(), 150).size();
  const std::size_t openBoundary = boundarySurfels(SurfelGraph::build(open.view()), open.view(), 150).size();
  EXPECT_LE(closedBoundary, closed.size() / 500) << "of " << closed.size();
  // The open end's rim: 3 edges of length 1 at about the lattice spacing (0.02).
  EXPECT_GT(openBoundary, 100u) << "of " << open.size();
  EXPECT_NO_THROW(sphericalMapping(closed.view(), denseOptions(10)));
  EXPECT_THROW(sphericalMapping(open.view(), denseOptions(10)), Error);
}

TEST(SphericalMapping, SurfelsOfAKnownMeshAreCheckedByItsTopology)
{
  // Surfels made from a mesh carry its topology (SurfelizeResult), which replaces the
  // point-set boundary test. That test is made to misread the closed prism here by a
  // narrow BoundaryGapDegrees, as it misreads the spikes of real closed meshes (cow.off:
  // 76 boundary surfels of 20,000, 40 allowed).
  SurfelizeOptions options;
  options.UseTargetCount = true;
  options.TargetCount = 5000;
  const SurfelizeResult closed = surfelize(meshView(trianglePrism(true)), options);
  const SurfelizeResult open = surfelize(meshView(trianglePrism(false)), options);
  EXPECT_EQ(closed.eulerCharacteristic, 2);
  EXPECT_EQ(closed.components, 1u);
  EXPECT_EQ(open.eulerCharacteristic, 1);
  EXPECT_EQ(open.boundaryEdges, 3u);
  auto source = [](const SurfelizeResult& r) {
    SourceMeshTopology t;
    t.Known = true;
    t.EulerCharacteristic = r.eulerCharacteristic;
    t.Components = r.components;
    t.BoundaryEdges = r.boundaryEdges;
    t.NonManifoldEdges = r.nonManifoldEdges;
    return t;
  };
  SphericalMappingOptions o = denseOptions(10);
  o.BoundaryGapDegrees = 60;
  const auto message = [&](const SurfelizeResult& r) {
    try
    {
      sphericalMapping(r.surfels.view(), o);
    }
    catch (const Error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(closed).find("the rim of a hole"), std::string::npos);
  o.SourceMesh = source(closed);
  EXPECT_EQ(message(closed), "");
  o.SourceMesh = source(open);
  EXPECT_NE(message(open).find("the mesh the surfels were made from is not a closed surface (3 boundary edges"),
    std::string::npos)
    << message(open);
  // A closed mesh of genus 1, and two closed pieces, as the surfelizer would report them.
  o.SourceMesh = source(closed);
  o.SourceMesh.EulerCharacteristic = 0;
  EXPECT_NE(message(closed).find("Euler characteristic V - E + F = 0 (a closed surface of genus 1"),
    std::string::npos)
    << message(closed);
  o.SourceMesh.EulerCharacteristic = 4;
  o.SourceMesh.Components = 2;
  EXPECT_NE(message(closed).find("the mesh the surfels were made from has 2 pieces"), std::string::npos)
    << message(closed);
}

TEST(SphericalMapping, RefusesSeveralComponents)
{
  const SurfelSet two = surfacetest::withShiftedCopy(makeSphere(3), 5.f);
  try
  {
    sphericalMapping(two.view(), denseOptions(10));
    FAIL() << "two spheres were mapped as one";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("2 connected components"), std::string::npos) << e.what();
  }
}

TEST(SphericalMapping, RefusesMeshesOfHigherGenus)
{
  // A torus as a grid of quads split into triangles: V - E + F = 0.
  const int around = 24, along = 12;
  SurfelSet torus;
  for (int i = 0; i < around; ++i)
  {
    for (int j = 0; j < along; ++j)
    {
      const double u = 2 * M_PI * i / around, v = 2 * M_PI * j / along;
      const double ring = 1.0 + 0.4 * std::cos(v);
      torus.points.insert(torus.points.end(),
        { float(ring * std::cos(u)), float(ring * std::sin(u)), float(0.4 * std::sin(v)) });
      torus.normals.insert(torus.normals.end(),
        { float(std::cos(v) * std::cos(u)), float(std::cos(v) * std::sin(u)), float(std::sin(v)) });
      torus.radii.push_back(0.3f);
    }
  }
  torus.faceOffsets.push_back(0);
  auto id = [&](int i, int j) { return std::int64_t(((i + around) % around) * along + (j + along) % along); };
  for (int i = 0; i < around; ++i)
  {
    for (int j = 0; j < along; ++j)
    {
      for (std::int64_t v : { id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j), id(i + 1, j + 1), id(i, j + 1) })
      {
        torus.faceIndices.push_back(v);
      }
      torus.faceOffsets.push_back(std::int64_t(torus.faceIndices.size()) - 3);
      torus.faceOffsets.push_back(std::int64_t(torus.faceIndices.size()));
    }
  }
  const MeshFaces faces = facesOf(torus);
  const MeshTopology t = meshTopology(torus.size(), faces);
  EXPECT_EQ(t.EulerCharacteristic, 0);
  EXPECT_EQ(t.BoundaryEdges, 0u);
  try
  {
    sphericalMapping(torus.view(), denseOptions(10), {}, &faces);
    FAIL() << "a torus was mapped";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("genus 1"), std::string::npos) << e.what();
  }
  // The sphere's own triangulation passes the same check.
  const SurfelSet sphere = makeSphere(2);
  EXPECT_EQ(meshTopology(sphere.size(), facesOf(sphere)).EulerCharacteristic, 2);
}

// Known answers for both fold measures: the sphere's own points as the mapping (no
// fold), mirrored (no fold either: a mirror image is as good), and with the cap z > 0.5
// mirrored (x -> -x) onto itself, which folds exactly that cap.
TEST(SphericalMapping, FoldMeasuresFindAMirroredCap)
{
  const SurfelSet sphere = makeSphere(3); // 642 surfels, 1,280 triangles
  const MeshFaces faces = facesOf(sphere);
  ASSERT_EQ(meshTopology(sphere.size(), faces).MisorientedEdges, 0u);
  const SurfelGraph graph = SurfelGraph::build(sphere.view());
  auto count = [](const std::vector<std::uint8_t>& flags) {
    return std::size_t(std::count(flags.begin(), flags.end(), std::uint8_t(1)));
  };

  const FaceFolds same = foldedFaces(faces, asDoubles(sphere.points));
  EXPECT_EQ(same.Folded, 0u);
  EXPECT_EQ(same.Positive, faces.FaceCount) << "outward faces turn counter-clockwise seen from outside";
  EXPECT_EQ(count(same.OnFoldedFace), 0u);
  EXPECT_EQ(count(foldedSurfels(graph, sphere.view(), asDoubles(sphere.points))), 0u);

  std::vector<double> mirrored = asDoubles(sphere.points), cap = asDoubles(sphere.points);
  for (std::size_t i = 0; i < sphere.size(); ++i)
  {
    mirrored[3 * i] = -mirrored[3 * i];
    if (sphere.points[3 * i + 2] > 0.5f)
    {
      cap[3 * i] = -cap[3 * i];
    }
  }
  const FaceFolds flipped = foldedFaces(faces, mirrored);
  EXPECT_EQ(flipped.Folded, 0u);
  EXPECT_EQ(flipped.Negative, faces.FaceCount);
  EXPECT_EQ(count(foldedSurfels(graph, sphere.view(), mirrored)), 0u);

  // Faces wholly inside the cap are folded, faces wholly outside are not; the ones
  // across its rim may go either way.
  std::size_t inside = 0, across = 0;
  for (std::size_t f = 0; f < faces.FaceCount; ++f)
  {
    int in = 0;
    for (int c = 0; c < 3; ++c)
    {
      in += sphere.points[3 * std::size_t(sphere.faceIndices[3 * f + c]) + 2] > 0.5f;
    }
    inside += in == 3;
    across += in == 1 || in == 2;
  }
  const FaceFolds capFolds = foldedFaces(faces, cap);
  EXPECT_GT(inside, 50u);
  EXPECT_GE(capFolds.Folded, inside);
  EXPECT_LE(capFolds.Folded, inside + across);
  const std::vector<std::uint8_t> folded = foldedSurfels(graph, sphere.view(), cap);
  for (std::size_t i = 0; i < sphere.size(); ++i)
  {
    const float z = sphere.points[3 * i + 2];
    if (z > 0.75f || z < 0.25f)
    {
      EXPECT_EQ(folded[i], z > 0.75f ? 1 : 0) << "surfel " << i << " at z = " << z;
      EXPECT_EQ(capFolds.OnFoldedFace[i], z > 0.75f ? 1 : 0) << "surfel " << i << " at z = " << z;
    }
  }

  // One face turned the other way round: its three edges are run the same way twice.
  SurfelSet turned = sphere;
  std::swap(turned.faceIndices[1], turned.faceIndices[2]);
  EXPECT_EQ(meshTopology(turned.size(), facesOf(turned)).MisorientedEdges, 3u);
}

TEST(SphericalMapping, RejectsBadOptions)
{
  const SurfelSet sphere = makeSphere(2);
  const std::vector<std::function<void(SphericalMappingOptions&)>> bad = {
    [](SphericalMappingOptions& o) { o.ReferenceCount = 3; },
    [](SphericalMappingOptions& o) { o.Iterations = -1; },
    [](SphericalMappingOptions& o) { o.ValidationSampleCount = -1; },
    [](SphericalMappingOptions& o) { o.PartnerCount = -1; },
    [](SphericalMappingOptions& o) { o.PartnerRounds = -1; },
    [](SphericalMappingOptions& o) { o.FoldRepairRounds = -1; },
  };
  for (std::size_t k = 0; k < bad.size(); ++k)
  {
    SphericalMappingOptions o;
    bad[k](o);
    EXPECT_THROW(sphericalMapping(sphere.view(), o), Error) << "bad option " << k;
  }
  SurfelSet bare = makeSphere(2);
  bare.normals.clear();
  EXPECT_THROW(sphericalMapping(bare.view(), SphericalMappingOptions{}), Error);
}

TEST(SphericalMapping, ReportsProgressInOrder)
{
  const SurfelSet sphere = makeSphere(3);
  std::vector<double> seen;
  sphericalMapping(sphere.view(), denseOptions(10), [&](double f) { seen.push_back(f); });
  ASSERT_GT(seen.size(), 5u);
  for (std::size_t i = 1; i < seen.size(); ++i)
  {
    EXPECT_GE(seen[i], seen[i - 1]);
  }
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
}

// Known answers for the fold repair: the part x > 0.1 of the sphere reflected across
// the plane x = 0 lies folded over its rim (the circle x = 0.1, near the great circle
// x = 0), as a mirrored limb does; the repair reflects it back, so the map is about the
// identity again, with 0 folded surfels and faces. A fold-free map, here a rotation,
// is left unchanged.
TEST(SphericalMapping, FoldRepairTurnsAMirroredCapBack)
{
  const SurfelSet sphere = makeSphere(4);
  const MeshFaces faces = facesOf(sphere);
  const SurfelGraph graph = SurfelGraph::build(sphere.view());
  auto count = [](const std::vector<std::uint8_t>& flags) {
    return std::size_t(std::count(flags.begin(), flags.end(), std::uint8_t(1)));
  };

  std::vector<double> folded = asDoubles(sphere.points);
  std::size_t moved = 0;
  const float radius = std::sqrt(sphere.points[0] * sphere.points[0] + sphere.points[1] * sphere.points[1] +
    sphere.points[2] * sphere.points[2]);
  for (std::size_t i = 0; i < sphere.size(); ++i)
  {
    if (sphere.points[3 * i] > 0.1f * radius)
    {
      folded[3 * i] = -folded[3 * i];
      ++moved;
    }
  }
  ASSERT_GT(moved, 200u) << sphere.size() << " surfels, radius " << radius;
  ASSERT_GT(count(foldedSurfels(graph, sphere.view(), folded)), 100u);
  ASSERT_GT(foldedFaces(faces, folded).Folded, 100u);
  EXPECT_EQ(repairFolds(graph, sphere.view(), folded), 1u);
  EXPECT_EQ(count(foldedSurfels(graph, sphere.view(), folded)), 0u);
  EXPECT_EQ(foldedFaces(faces, folded).Folded, 0u);
  for (std::size_t k = 0; k < folded.size(); ++k)
  {
    // The rim's plane is fitted to its surfels, which lie only about on x = 0.1, so
    // the cap comes back up to a slight turn (measured: under 0.03), and the guarded
    // passes move a few surfels along the seam (measured: up to 0.052).
    EXPECT_NEAR(folded[k], sphere.points[k] / radius, 0.08) << "coordinate " << k;
  }

  // A rotation: no fold, nothing to do.
  std::vector<double> turned(sphere.points.size());
  const double c = std::cos(0.7), s = std::sin(0.7);
  for (std::size_t i = 0; i < sphere.size(); ++i)
  {
    const float* p = &sphere.points[3 * i];
    turned[3 * i] = c * p[0] - s * p[1];
    turned[3 * i + 1] = s * p[0] + c * p[1];
    turned[3 * i + 2] = p[2];
  }
  const std::vector<double> before = turned;
  EXPECT_EQ(repairFolds(graph, sphere.view(), turned), 0u);
  EXPECT_EQ(turned, before);
}

namespace
{
// A sphere with two long ears (radial bumps of height 2.5 around two axes 50 degrees
// apart), its triangulation kept: the stress maps an ear as its mirror image (the
// unconstrained map folds), a shape like bunny00's ears in 2,562 vertices.
SurfelSet earedSphere()
{
  SurfelSet mesh = makeSphere(4);
  const Eigen::Vector3d axes[2] = { Eigen::Vector3d(std::sin(0.44), 0, std::cos(0.44)),
    Eigen::Vector3d(-std::sin(0.44), 0, std::cos(0.44)) };
  for (std::size_t i = 0; i < mesh.size(); ++i)
  {
    const Eigen::Vector3d p = point(mesh.points, i).normalized();
    double r = 1;
    for (const auto& axis : axes)
    {
      r += 2.5 * std::exp(-(1 - p.dot(axis)) / 0.02);
    }
    for (int c = 0; c < 3; ++c)
    {
      mesh.points[3 * i + c] = float(r * p[c]);
    }
  }
  SurfelSet surfels = surfelsFromMesh(mesh);
  surfels.faceOffsets = mesh.faceOffsets;
  surfels.faceIndices = mesh.faceIndices;
  return surfels;
}

// Dense n = 50 on earedSphere with uniform fits and no mesh start: it mirrors the ears
// (the eq. 3.3 weights fold only 4 faces there, RMS 0.152, and the mesh start leaves
// the mirrored basin), the premise of the next two tests.
SphericalMappingOptions mirroringOptions()
{
  SphericalMappingOptions o = denseOptions(50);
  o.CellWeights = false;
  o.ErrorWeights = false;
  o.MeshStartRounds = 0;
  return o;
}
} // namespace

TEST(SphericalMapping, BijectiveLeavesNoFoldedFaceWhereTheStressFolds)
{
  const SurfelSet ears = earedSphere();
  const MeshFaces faces = facesOf(ears);
  SphericalMappingOptions o = mirroringOptions();
  const SphericalMappingResult free = sphericalMapping(ears.view(), o, {}, &faces);
  // Measured: 322 of 5,120 faces folded, RMS 0.292 (the ears mirrored).
  EXPECT_GT(foldedFaces(faces, free.SphereCoordinates).Folded, 100u);
  o.Bijective = true;
  const SphericalMappingResult bijective = sphericalMapping(ears.view(), o, {}, &faces);
  EXPECT_TRUE(bijective.Bijective);
  expectTrianglesAgree(ears, bijective.SphereCoordinates);
  EXPECT_EQ(bijective.InvertedTriangles, 0u);
  // Measured 0.169: here the fold-free map fits the distances better than the folded one.
  EXPECT_LT(bijective.RMSMappingError, free.RMSMappingError);
  EXPECT_LT(bijective.RMSMappingError, 0.2);
  EXPECT_GT(closestPairOverSpacing(bijective.SphereCoordinates), 1e-4);

  // Bit-reproducible: the colour classes make the sweeps independent of the threads.
  const SphericalMappingResult again = sphericalMapping(ears.view(), o, {}, &faces);
  EXPECT_EQ(again.SphereCoordinates, bijective.SphereCoordinates);
  EXPECT_EQ(again.RMSMappingError, bijective.RMSMappingError);
}

// The mesh start: the uniform fits above end in a basin with both ears mirrored; from
// one round of the fold-free map, steps 3-6 end at a lower stress, and that result is
// kept. A point set has no mesh start.
TEST(SphericalMapping, MeshStartLeavesAMirroredBasin)
{
  const SurfelSet ears = earedSphere();
  const MeshFaces faces = facesOf(ears);
  SphericalMappingOptions o = mirroringOptions();
  const SphericalMappingResult mirrored = sphericalMapping(ears.view(), o, {}, &faces);
  EXPECT_FALSE(mirrored.MeshStartKept);
  o.MeshStartRounds = SphericalMappingOptions().MeshStartRounds;
  EXPECT_GT(o.MeshStartRounds, 0);
  const SphericalMappingResult started = sphericalMapping(ears.view(), o, {}, &faces);
  EXPECT_TRUE(started.MeshStartKept);
  EXPECT_LT(started.Stress, mirrored.Stress);
  // Measured: RMS 0.292 -> 0.179, faces folded 322 -> 66.
  EXPECT_LT(started.RMSMappingError, 0.2);
  EXPECT_GT(mirrored.RMSMappingError, 0.25);
  EXPECT_LT(foldedFaces(faces, started.SphereCoordinates).Folded, 100u);
  const SphericalMappingResult pointSet = sphericalMapping(ears.view(), o);
  EXPECT_FALSE(pointSet.MeshStartKept);
  // With the eq. 3.3 weights nothing is mirrored here (4 faces folded): the mesh start is
  // not kept, and the result is the first one, field for field.
  SphericalMappingOptions weighted = denseOptions(50);
  const SphericalMappingResult tried = sphericalMapping(ears.view(), weighted, {}, &faces);
  weighted.MeshStartRounds = 0;
  const SphericalMappingResult plain = sphericalMapping(ears.view(), weighted, {}, &faces);
  EXPECT_FALSE(tried.MeshStartKept);
  EXPECT_EQ(tried.SphereCoordinates, plain.SphereCoordinates);
  EXPECT_EQ(tried.Stress, plain.Stress);
  EXPECT_EQ(tried.ValidationError, plain.ValidationError);
  EXPECT_EQ(tried.RMSMappingError, plain.RMSMappingError);
  EXPECT_EQ(tried.OuterIterations, plain.OuterIterations);
  EXPECT_EQ(tried.PartnerRoundsKept, plain.PartnerRoundsKept);
  EXPECT_EQ(tried.RelaxationRejected, plain.RelaxationRejected);
  EXPECT_EQ(tried.PartnerRejected, plain.PartnerRejected);
  o.MeshStartRounds = -1;
  EXPECT_THROW(sphericalMapping(ears.view(), o, {}, &faces), surfelkit::Error);
}

// Where the stress optimum is fold-free the bijective map reaches it; on an elongated
// surface, smooth and convex as it is, the stress optimum folds (the surface taken in
// two along its length, which spares the girth the stretch a fold-free map needs), and
// the fold-free map pays for it in eq. 3.3.
TEST(SphericalMapping, ElongatedSpheroidsFoldUnderTheStress)
{
  struct Case
  {
    double Length;
    bool Folds;
  };
  for (const Case c : { Case{ 2.0, false }, Case{ 3.0, true } })
  {
    SCOPED_TRACE("spheroid " + std::to_string(c.Length) + ":1:1");
    const SurfelSet spheroid = makeEllipsoid(4, c.Length, 1.0, 1.0);
    const MeshFaces faces = facesOf(spheroid);
    SphericalMappingOptions o = denseOptions(50);
    const SphericalMappingResult dense = sphericalMapping(spheroid.view(), o, {}, &faces);
    o.Bijective = true;
    const SphericalMappingResult bijective = sphericalMapping(spheroid.view(), o, {}, &faces);
    expectTrianglesAgree(spheroid, bijective.SphereCoordinates);
    const double folded = double(foldedFaces(faces, dense.SphereCoordinates).Folded) / double(faces.FaceCount);
    if (c.Folds)
    {
      // Measured (1,026 vertices): 46 % of the faces folded, RMS 0.184 against 0.221
      // fold-free.
      EXPECT_GT(folded, 0.3);
      EXPECT_GT(bijective.RMSMappingError, 1.1 * dense.RMSMappingError);
    }
    else
    {
      // Measured: no face folded, RMS 0.1318 and 0.1327 fold-free.
      EXPECT_EQ(folded, 0.0);
      EXPECT_NEAR(bijective.RMSMappingError, dense.RMSMappingError, 0.02 * dense.RMSMappingError);
    }
  }
}

TEST(SphericalMapping, BijectiveRefusesPointSetsAndTheBaseline)
{
  const SurfelSet ellipsoid = makeEllipsoid(3, 3, 2, 1);
  SphericalMappingOptions o = denseOptions(20);
  o.Bijective = true;
  try
  {
    sphericalMapping(ellipsoid.view(), o); // no faces given: a point set
    FAIL() << "a point set was mapped bijectively";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("Bijective needs a mesh"), std::string::npos) << e.what();
  }
  const MeshFaces faces = facesOf(ellipsoid);
  o.Method = SphericalMappingMethod::SquareInterpolated;
  EXPECT_THROW(sphericalMapping(ellipsoid.view(), o, {}, &faces), Error);
  o.Method = SphericalMappingMethod::Dense;
  o.BijectiveRounds = 0;
  EXPECT_THROW(sphericalMapping(ellipsoid.view(), o, {}, &faces), Error);
}

// Real data: bunny00 from SURFELKIT_CGAL_DATA=<libcgal-demo>/data (skipped without),
// surfels at its vertices.
class SphericalMappingOnBunny : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const char* root = std::getenv("SURFELKIT_CGAL_DATA");
    if (!root)
    {
      GTEST_SKIP() << "SURFELKIT_CGAL_DATA is not set (see scripts/fetch-cgal-data.sh)";
    }
    Mesh = readOff(std::string(root) + "/meshes/bunny00.off");
    Surfels = surfelsFromMesh(Mesh);
    ASSERT_EQ(Surfels.size(), Mesh.size());
    Options.Seed = 1;
  }
  SphericalMappingResult map() const
  {
    const MeshFaces faces = facesOf(Mesh);
    return sphericalMapping(Surfels.view(), Options, {}, &faces);
  }
  std::size_t folded(const SphericalMappingResult& r) const
  {
    return foldedFaces(facesOf(Mesh), r.SphereCoordinates).Folded;
  }
  SurfelSet Mesh, Surfels;
  SphericalMappingOptions Options;
};

// The unconstrained map mirrors the ears (20.5 % of the faces, RMS 0.180); this does not.
TEST_F(SphericalMappingOnBunny, BijectiveHasNoFoldedFace)
{
  Options.Bijective = true;
  const SphericalMappingResult r = map();
  EXPECT_EQ(folded(r), 0u);
  EXPECT_EQ(r.InvertedTriangles, 0u);
  // The face test is what FoldedFraction reports for a mesh; the neighbour test flags
  // 6.7 % of these surfels, where the map compresses strongly without folding.
  EXPECT_EQ(r.FoldedFraction, 0.0);
  EXPECT_LT(r.RMSMappingError, 0.19); // measured 0.1838 (unconstrained 0.1784)
}

// The coarse-to-fine step 1 of Dense: with classical scaling of all 50 references,
// bunny00 at seed 1 fell into a basin with a large part mirrored (RMS 0.2197, 45 % of
// the faces folded, against 0.1780 / 19 % at n = 100).
TEST_F(SphericalMappingOnBunny, DenseWithFiftyReferencesAvoidsTheMirroredBasin)
{
  Options.ReferenceCount = 50;
  const SphericalMappingResult r = map();
  EXPECT_LT(r.RMSMappingError, 0.195); // measured 0.1868
  EXPECT_LT(double(folded(r)), 0.3 * double(Mesh.faceCount())); // 22 %
}

// Dense starts from 10 and from 30 references placed first and keeps the start of lower
// S_D: at seed 4 the 10-first start alone ends with more of the model mirrored (RMS
// 0.2086, 23.3 % of the faces folded).
TEST_F(SphericalMappingOnBunny, DenseKeepsTheStartOfLowerStress)
{
  Options.Seed = 4;
  const SphericalMappingResult r = map();
  EXPECT_LT(r.RMSMappingError, 0.2); // measured 0.1916
  EXPECT_LT(double(folded(r)), 0.21 * double(Mesh.faceCount())); // 19.4 %
}
