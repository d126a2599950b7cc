// SPDX-License-Identifier: BSD-3-Clause
// Farthest point sampling, dart throwing, the GDM descriptor (sphere: known distribution),
// its invariance to similarity transforms and resampling, and the bent-shape generator.
#include "IoTestHelpers.h"
#include "SurfaceTestHelpers.h"

#include "graph/FarthestPointSampling.h"
#include "graph/ShortestPaths.h"
#include "graph/SurfelGraph.h"
#include "retrieval/BentShapes.h"
#include "retrieval/DescriptorDatabase.h"
#include "retrieval/GdmDissimilarity.h"
#include "retrieval/GeodesicDistanceMatrix.h"
#include "surfaces/AnalyticSurfaces.h"
#include "surfaces/MeshSurfels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

using namespace surfelkit;

namespace
{
constexpr double Pi = 3.14159265358979323846;

Eigen::Vector3d pointOf(const SurfelSet& s, std::size_t i)
{
  return { s.points[3 * i], s.points[3 * i + 1], s.points[3 * i + 2] };
}

// Smallest graph distance between any two of the chosen vertices.
double smallestSeparation(const SurfelGraph& g, const std::vector<SurfelGraph::Index>& ids)
{
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < ids.size(); ++a)
  {
    const std::vector<double> d = distanceField(g, { ids[a] });
    for (std::size_t b = 0; b < ids.size(); ++b)
    {
      if (a != b)
      {
        smallest = std::min(smallest, d[ids[b]]);
      }
    }
  }
  return smallest;
}
} // namespace

TEST(FarthestPointSampling, SpreadsEvenlyAndIsSeeded)
{
  const SurfelSet sphere = makeSphere(5); // 4,098 surfels
  const SurfelGraph g = SurfelGraph::build(sphere.view());
  const auto a = farthestPointSampling(g, 40, 1);
  ASSERT_EQ(a.size(), 40u);
  EXPECT_EQ(a, farthestPointSampling(g, 40, 1));
  EXPECT_NE(a, farthestPointSampling(g, 40, 2));
  // 40 points on the unit sphere (area 4 pi): an even spread keeps them about
  // sqrt(4 pi / 40) = 0.56 apart; random points would come much closer.
  EXPECT_GT(smallestSeparation(g, a), 0.35);
  // The second point is the farthest from the first: about antipodal.
  EXPECT_LT(pointOf(sphere, a[0]).dot(pointOf(sphere, a[1])), -0.95);
  iotest::expectError([&] { farthestPointSampling(g, 0, 1); }, { "at least one" });
  iotest::expectError([&] { farthestPointSampling(g, 5000, 1); }, { "only 4098 surfels" });
}

TEST(FarthestPointSampling, DartThrowingKeepsThePoissonRadius)
{
  const SurfelSet sphere = makeSphere(5);
  const SurfelGraph g = SurfelGraph::build(sphere.view());
  const auto a = geodesicDartThrowing(g, 40, 0.4, 3);
  ASSERT_EQ(a.size(), 40u);
  EXPECT_GE(smallestSeparation(g, a), 0.4 - 1e-9);
  EXPECT_EQ(a, geodesicDartThrowing(g, 40, 0.4, 3));
  // A radius too large for 300 points shrinks until 300 fit.
  const auto b = geodesicDartThrowing(g, 300, 2.0, 3);
  EXPECT_EQ(b.size(), 300u);
  EXPECT_EQ(std::set<SurfelGraph::Index>(b.begin(), b.end()).size(), 300u);
}

TEST(FarthestPointSampling, RejectsDisconnectedGraphs)
{
  const SurfelSet other = makeSphere(3);
  const SurfelSet two = surfacetest::withShiftedCopy(other, 5.f);
  const SurfelGraph g = SurfelGraph::build(two.view());
  iotest::expectError([&] { farthestPointSampling(g, 10, 0); }, { "2 connected components" });
  GdmOptions o;
  o.ReferenceCount = 32;
  iotest::expectError([&] { computeGeodesicDistanceMatrix(two.view(), o); }, { "2 connected components", "LargestComponentOnly" });
  o.LargestComponentOnly = true;
  const GdmResult r = computeGeodesicDistanceMatrix(two.view(), o);
  EXPECT_EQ(r.SurfelsUsed, other.size());
  for (std::uint32_t id : r.ReferenceIds)
  {
    EXPECT_LT(id, two.size()); // input ids of the kept sphere
    EXPECT_EQ(id < other.size(), r.ReferenceIds[0] < other.size());
  }
}

TEST(GeodesicDistanceMatrix, SphereHasTheSineDistribution)
{
  // Geodesic distances between evenly spread points of a sphere: the arc angle theta has
  // density sin(theta) / 2 on [0, pi], mean pi / 2. The matrix is normalised by its sum,
  // so theta_ij = m_ij * M (M - 1) * pi / 2 (the mean entry is the mean distance).
  const SurfelSet sphere = makeSphere(6, 2.5); // 16,386 surfels, radius 2.5
  GdmOptions o;
  o.ReferenceCount = 256;
  o.BinCount = 16;
  const GdmResult r = computeGeodesicDistanceMatrix(sphere.view(), o);
  const int m = 256;
  ASSERT_EQ(r.Matrix.size(), std::size_t(m) * m);
  double sum = 0, worstRelative = 0;
  std::vector<double> theta;
  for (int i = 0; i < m; ++i)
  {
    EXPECT_EQ(r.Matrix[i * m + i], 0.0);
    for (int j = 0; j < m; ++j)
    {
      sum += r.Matrix[i * m + j];
      EXPECT_EQ(r.Matrix[i * m + j], r.Matrix[j * m + i]);
      if (i < j)
      {
        theta.push_back(r.Matrix[i * m + j] * m * (m - 1) * Pi / 2);
      }
    }
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
  // Kolmogorov-Smirnov distance to F(theta) = (1 - cos theta) / 2.
  std::sort(theta.begin(), theta.end());
  double ks = 0;
  for (std::size_t k = 0; k < theta.size(); ++k)
  {
    const double f = (1 - std::cos(std::min(theta[k], Pi))) / 2;
    ks = std::max({ ks, std::abs(f - double(k) / theta.size()), std::abs(f - double(k + 1) / theta.size()) });
  }
  EXPECT_LT(ks, 0.03);
  // The mean row histogram against the bin probabilities of that distribution: bin k
  // holds theta / (pi / 2) in [k, k + 1) * 3 / 16.
  for (int k = 0; k < 16; ++k)
  {
    double mean = 0;
    for (int i = 0; i < m; ++i)
    {
      mean += r.Descriptor.row(i)[k] / m;
    }
    const double lo = std::min(Pi, k * 3.0 / 16 * Pi / 2), hi = std::min(Pi, (k + 1) * 3.0 / 16 * Pi / 2);
    const double expected = (std::cos(lo) - std::cos(hi)) / 2;
    EXPECT_NEAR(mean, expected, 0.01) << "bin " << k;
  }
  // Every row histogram sums to 1.
  for (int i = 0; i < m; ++i)
  {
    double total = 0;
    for (int k = 0; k < 16; ++k)
    {
      total += r.Descriptor.row(i)[k];
    }
    EXPECT_NEAR(total, 1.0, 1e-5);
  }
}

TEST(GeodesicDistanceMatrix, SphereDistancesMatchGreatCircles)
{
  const SurfelSet sphere = makeSphere(6, 2.5);
  GdmOptions o;
  o.ReferenceCount = 64;
  const GdmResult r = computeGeodesicDistanceMatrix(sphere.view(), o);
  // Undo the normalisation with the exact mean, then compare entry by entry.
  double exactSum = 0;
  std::vector<double> exact(64 * 64);
  for (int i = 0; i < 64; ++i)
  {
    for (int j = 0; j < 64; ++j)
    {
      exact[i * 64 + j] = sphereGeodesicDistance(pointOf(sphere, r.ReferenceIds[i]), pointOf(sphere, r.ReferenceIds[j]), 2.5);
      exactSum += exact[i * 64 + j];
    }
  }
  double rms = 0;
  int count = 0;
  for (int i = 0; i < 64; ++i)
  {
    for (int j = 0; j < 64; ++j)
    {
      if (i != j)
      {
        const double rel = r.Matrix[i * 64 + j] * exactSum / exact[i * 64 + j] - 1;
        rms += rel * rel;
        ++count;
      }
    }
  }
  EXPECT_LT(std::sqrt(rms / count), 0.03); // eSIG paths are a few percent long (Table 2.2)
}

TEST(GeodesicDistanceMatrix, InvariantToSimilarityAndResampling)
{
  // A model against a rotated, scaled, resampled copy of itself (another seed) and
  // against other classes: the copy must be far closer.
  BentShapeOptions a;
  a.SurfelCount = 8000;
  a.Seed = 1;
  BentShapeOptions copy = a;
  copy.Seed = 2;
  GdmOptions o;
  o.ReferenceCount = 128;
  const GdmDescriptor model = computeGeodesicDistanceMatrix(makeBentShape(BentShapeClass::Humanoid, a).view(), o).Descriptor;
  const GdmDescriptor same = computeGeodesicDistanceMatrix(makeBentShape(BentShapeClass::Humanoid, copy).view(), o).Descriptor;
  const double self = matchGdmDescriptors(model, same).Dissimilarity;
  for (BentShapeClass other : { BentShapeClass::Quadruped, BentShapeClass::Snake, BentShapeClass::Spider })
  {
    const GdmDescriptor d = computeGeodesicDistanceMatrix(makeBentShape(other, copy).view(), o).Descriptor;
    EXPECT_LT(3 * self, matchGdmDescriptors(model, d).Dissimilarity) << bentShapeClassName(other);
    EXPECT_LT(3 * self, matchGdmDescriptors(model, d, HistogramDistance::ScaleSearch).Dissimilarity)
      << bentShapeClassName(other);
  }
  // A descriptor against itself: 0 for both distances (Scale Search tries s = 1 too; its
  // 100 spaced scales alone gave 1.8 on blobby).
  EXPECT_EQ(matchGdmDescriptors(model, model).Dissimilarity, 0.0);
  EXPECT_EQ(matchGdmDescriptors(model, model, HistogramDistance::ScaleSearch).Dissimilarity, 0.0);
  // The cost matrix (float lanes) agrees with eq. 4.24 computed plainly.
  const std::vector<double> cost = histogramCostMatrix(model, same, HistogramDistance::ChiSquare);
  for (int i = 0; i < 128; i += 7)
  {
    for (int j = 0; j < 128; j += 5)
    {
      EXPECT_NEAR(cost[i * 128 + j], chiSquareDistance(model.row(i), same.row(j), model.BinCount), 1e-6);
    }
  }
  // Matching is symmetric in cost (a perfect matching read backwards), and zero on itself.
  EXPECT_NEAR(matchGdmDescriptors(same, model).Dissimilarity, self, 1e-9);
  EXPECT_EQ(matchGdmDescriptors(model, model).Dissimilarity, 0.0);
}

TEST(GeodesicDistanceMatrix, ReproducibleAndChecked)
{
  const SurfelSet sphere = makeSphere(4);
  GdmOptions o;
  o.ReferenceCount = 32;
  o.BinCount = 8;
  const GdmResult a = computeGeodesicDistanceMatrix(sphere.view(), o);
  EXPECT_EQ(a.Descriptor.Histograms, computeGeodesicDistanceMatrix(sphere.view(), o).Descriptor.Histograms);
  o.Sampling = ReferenceSampling::DartThrowing;
  EXPECT_EQ(computeGeodesicDistanceMatrix(sphere.view(), o).ReferenceIds.size(), 32u);
  o.ReferenceCount = 1;
  iotest::expectError([&] { computeGeodesicDistanceMatrix(sphere.view(), o); }, { "ReferenceCount (M) must be at least 2" });
  o.ReferenceCount = 5000;
  iotest::expectError([&] { computeGeodesicDistanceMatrix(sphere.view(), o); }, { "exceeds the 1026 surfels" });
  SurfelSet bare = sphere;
  bare.normals.clear();
  iotest::expectError([&] { computeGeodesicDistanceMatrix(bare.view(), {}); }, { "Geodesic Distance Matrix", "Normals" });
  GdmDescriptor other = a.Descriptor;
  other.BinCount = 4;
  other.Histograms.resize(32 * 4);
  iotest::expectError([&] { matchGdmDescriptors(a.Descriptor, other); }, { "not comparable", "32 x 8", "32 x 4" });
}

TEST(GeodesicDistanceMatrix, ThinningLargeInputsKeepsTheDescriptor)
{
  BentShapeOptions b;
  b.SurfelCount = 12000;
  const SurfelSet s = makeBentShape(BentShapeClass::Quadruped, b);
  GdmOptions full, thin;
  full.ReferenceCount = thin.ReferenceCount = 128;
  full.GraphSurfelLimit = 0;
  thin.GraphSurfelLimit = 4000;
  const GdmResult r = computeGeodesicDistanceMatrix(s.view(), thin);
  EXPECT_GT(r.SurfelsUsed, 3000u);
  EXPECT_LT(r.SurfelsUsed, 5000u);
  const GdmDescriptor other = computeGeodesicDistanceMatrix(makeBentShape(BentShapeClass::Humanoid, b).view(), full).Descriptor;
  const double thinned = matchGdmDescriptors(computeGeodesicDistanceMatrix(s.view(), full).Descriptor, r.Descriptor).Dissimilarity;
  EXPECT_LT(3 * thinned, matchGdmDescriptors(r.Descriptor, other).Dissimilarity);
}

TEST(MeshVertexSurfels, NormalsAndRadiiFromTheFaces)
{
  const SurfelSet octahedron = makeSphere(0); // 6 vertices, 8 faces
  const SurfelSet s = surfelsFromMesh(octahedron);
  ASSERT_EQ(s.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i)
  {
    const Eigen::Vector3d p = pointOf(s, i), n(s.normals[3 * i], s.normals[3 * i + 1], s.normals[3 * i + 2]);
    EXPECT_NEAR(n.dot(p), 1.0, 1e-6); // outward, along the vertex direction by symmetry
    EXPECT_NEAR(s.radii[i], std::sqrt(2.0 / 3.0), 1e-6); // circumradius of a face (edge sqrt 2)
  }
  SurfelSet points = octahedron;
  points.faceOffsets.clear();
  iotest::expectError([&] { surfelsFromMesh(points); }, { "no faces" });
}

TEST(BentShapes, SeededConnectedAndNearTheRequestedSize)
{
  for (int c = 0; c < BentShapeClassCount; ++c)
  {
    BentShapeOptions o;
    o.SurfelCount = 3000;
    o.Pose = 3;
    o.Seed = 9;
    const SurfelSet s = makeBentShape(BentShapeClass(c), o);
    EXPECT_GT(s.size(), 2700u) << bentShapeClassName(BentShapeClass(c));
    EXPECT_LT(s.size(), 3300u) << bentShapeClassName(BentShapeClass(c));
    EXPECT_EQ(s.points, makeBentShape(BentShapeClass(c), o).points);
    EXPECT_EQ(SurfelGraph::build(s.view()).componentCount(), 1u) << bentShapeClassName(BentShapeClass(c));
    for (std::size_t i = 0; i < s.size(); ++i)
    {
      const double len = std::sqrt(double(s.normals[3 * i]) * s.normals[3 * i] +
        double(s.normals[3 * i + 1]) * s.normals[3 * i + 1] + double(s.normals[3 * i + 2]) * s.normals[3 * i + 2]);
      ASSERT_NEAR(len, 1.0, 1e-4);
    }
  }
}

TEST(BentShapes, PosesBendWithoutStretching)
{
  // Same class, other pose: a different shape in space, but (nearly) the same area, which
  // the bends preserve (only the joint blends change).
  BentShapeOptions rest, bent;
  rest.SurfelCount = bent.SurfelCount = 6000;
  rest.RandomSimilarity = bent.RandomSimilarity = false;
  bent.Pose = 2;
  const SurfelSet a = makeBentShape(BentShapeClass::Humanoid, rest), b = makeBentShape(BentShapeClass::Humanoid, bent);
  // All radii equal the Poisson spacing h and N ~ 0.7 A / h^2, so sum r^2 ~ 0.7 A.
  auto area = [](const SurfelSet& s) {
    double sum = 0;
    for (float r : s.radii)
    {
      sum += double(r) * r;
    }
    return sum;
  };
  EXPECT_NE(a.points, b.points);
  EXPECT_NEAR(area(a) / area(b), 1.0, 0.05);
}

TEST(DescriptorDatabase, RanksTheFolderAndMatchesAllPairs)
{
  const std::filesystem::path folder = std::filesystem::path(SURFELKIT_TEST_OUTPUT) / "gdm-database";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  GdmOptions o;
  o.ReferenceCount = 64;
  std::vector<GdmDescriptor> all;
  const char* names[] = { "a-sphere", "b-sphere", "c-cylinder" };
  const SurfelSet shapes[] = { makeSphere(4), makeSphere(5, 3.0), makeCylinder(60, 60, 1.0, 3.0) };
  for (int k = 0; k < 3; ++k)
  {
    all.push_back(computeGeodesicDistanceMatrix(shapes[k].view(), o).Descriptor);
    writeGdmDescriptor((folder / (std::string(names[k]) + ".gdm")).string(), all.back());
  }
  const DescriptorDatabase db = loadDescriptorDatabase(folder.string());
  EXPECT_EQ(db.Names, (std::vector<std::string>{ "a-sphere", "b-sphere", "c-cylinder" }));
  const std::vector<RankedModel> ranked = rankDatabase(all[0], db);
  ASSERT_EQ(ranked.size(), 3u);
  EXPECT_EQ(ranked[0].Index, 0u);
  EXPECT_EQ(ranked[0].Dissimilarity, 0.0);
  EXPECT_EQ(ranked[1].Index, 1u); // the other sphere before the cylinder
  const std::vector<double> matrix = databaseDistanceMatrix(db);
  EXPECT_EQ(matrix[0 * 3 + 1], ranked[1].Dissimilarity);
  EXPECT_EQ(matrix[1 * 3 + 0], matrix[0 * 3 + 1]);
  EXPECT_EQ(matrix[2 * 3 + 2], 0.0);
  iotest::expectError([] { loadDescriptorDatabase("/nonexistent/folder"); }, { "cannot be read" });
}
