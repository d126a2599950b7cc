// SPDX-License-Identifier: BSD-3-Clause
// The eSIG against hand-made configurations and an O(N^2) reference construction.
#include "common/Error.h"
#include "graph/SurfelGraph.h"
#include "surfaces/AnalyticSurfaces.h"

#include <Eigen/Dense>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <utility>

using surfelkit::SurfelGraph;
using surfelkit::SurfelGraphOptions;
using surfelkit::SurfelSet;
using Edge = std::pair<unsigned, unsigned>;

namespace
{
std::string difference(const std::set<Edge>& a, const std::set<Edge>& b)
{
  std::string out;
  for (const Edge& e : a)
  {
    if (!b.count(e))
    {
      out += " +(" + std::to_string(e.first) + "," + std::to_string(e.second) + ")";
    }
  }
  for (const Edge& e : b)
  {
    if (!a.count(e))
    {
      out += " -(" + std::to_string(e.first) + "," + std::to_string(e.second) + ")";
    }
  }
  return out;
}

std::set<Edge> edgesOf(const SurfelGraph& g)
{
  std::set<Edge> edges;
  g.forEachEdge([&](unsigned a, unsigned b, float) { edges.insert({ a, b }); });
  return edges;
}

SurfelSet flatSet(const std::vector<std::array<float, 3>>& points, float radius)
{
  SurfelSet s;
  for (const auto& p : points)
  {
    s.points.insert(s.points.end(), p.begin(), p.end());
    s.normals.insert(s.normals.end(), { 0.f, 0.f, 1.f });
    s.radii.push_back(radius);
  }
  return s;
}

// The definition of thesis 2.3.1 written the slow, obvious way.
std::set<Edge> referenceEdges(const SurfelSet& s, const SurfelGraphOptions& o)
{
  const std::size_t n = s.size();
  auto dist = [&](std::size_t i, std::size_t j) {
    double d2 = 0;
    for (int c = 0; c < 3; ++c)
    {
      const double d = double(s.points[3 * i + c]) - s.points[3 * j + c];
      d2 += d * d;
    }
    return std::sqrt(d2);
  };
  auto unitNormal = [&](std::size_t i) {
    Eigen::Vector3d v(s.normals[3 * i], s.normals[3 * i + 1], s.normals[3 * i + 2]);
    return Eigen::Vector3d(v.normalized());
  };
  auto at = [&](std::size_t i) { return Eigen::Vector3d(s.points[3 * i], s.points[3 * i + 1], s.points[3 * i + 2]); };
  std::vector<double> r(n);
  std::vector<char> flat(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::vector<std::pair<double, std::size_t>> d;
    for (std::size_t j = 0; j < n; ++j)
    {
      if (j != i)
      {
        d.push_back({ dist(i, j), j });
      }
    }
    std::sort(d.begin(), d.end());
    r[i] = d[o.NeighborCount - 1].first;
    // Flat on its own side (for the sharp-crease test): two or more of the k nearest with
    // normals within 30 degrees, every chord to them within asin 0.2 of the tangent plane.
    int agreeing = 0;
    bool within = true;
    for (int m = 0; m < o.NeighborCount; ++m)
    {
      const std::size_t j = d[m].second;
      if (unitNormal(i).dot(unitNormal(j)) >= std::cos(30 * M_PI / 180))
      {
        ++agreeing;
        within = within && std::abs(unitNormal(i).dot(at(j) - at(i))) <= 0.2 * d[m].first;
      }
    }
    flat[i] = agreeing >= 2 && within;
    if (o.UseSurfelRadius)
    {
      r[i] = std::max(r[i], double(s.radii[i]));
    }
  }
  std::vector<std::vector<std::pair<std::size_t, double>>> adj(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = i + 1; j < n; ++j)
    {
      const double d = dist(i, j);
      double dot = 0, ni = 0, nj = 0;
      for (int c = 0; c < 3; ++c)
      {
        dot += double(s.normals[3 * i + c]) * s.normals[3 * j + c];
        ni += double(s.normals[3 * i + c]) * s.normals[3 * i + c];
        nj += double(s.normals[3 * j + c]) * s.normals[3 * j + c];
      }
      dot /= std::sqrt(ni * nj);
      // The chord's angle to the plane normal to n_i / |n_i| + n_j / |n_j|.
      double along = 0, mean = 0;
      for (int c = 0; c < 3; ++c)
      {
        const double m = s.normals[3 * i + c] / std::sqrt(ni) + s.normals[3 * j + c] / std::sqrt(nj);
        along += m * (double(s.points[3 * j + c]) - s.points[3 * i + c]);
        mean += m * m;
      }
      const double tilt = std::asin(std::min(1.0, std::abs(along) / (std::sqrt(mean) * d)));
      const double tiltLimit = 0.5 * std::acos(std::clamp(dot, -1.0, 1.0)) + o.MaxChordTilt * M_PI / 180;
      const bool tilted = o.MaxChordTilt < 90 && tiltLimit < M_PI / 2 && tilt > tiltLimit;
      // Beyond MaxNormalAngle: the two faces of a crease, each surfel within its radius of
      // the line where the tangent planes meet, on opposite sides of each other's planes
      // (convex or concave), normals at most 170 degrees apart.
      bool crease = false;
      if (o.JoinSharpCreases && flat[i] && flat[j] && dot >= std::cos(170 * M_PI / 180))
      {
        Eigen::Vector3d pi, pj, ni, nj;
        for (int c = 0; c < 3; ++c)
        {
          pi[c] = s.points[3 * i + c];
          pj[c] = s.points[3 * j + c];
          ni[c] = s.normals[3 * i + c];
          nj[c] = s.normals[3 * j + c];
        }
        ni.normalize();
        nj.normalize();
        const Eigen::Vector3d u = ni.cross(nj);
        const Eigen::Vector3d onLine = (ni.dot(pi) * nj.cross(u) + nj.dot(pj) * u.cross(ni)) / u.squaredNorm();
        auto fromLine = [&](const Eigen::Vector3d& p) { return (p - onLine).cross(u).norm() / u.norm(); };
        crease = ni.dot(pj - pi) * nj.dot(pi - pj) > 0 && fromLine(pi) <= r[i] && fromLine(pj) <= r[j];
      }
      const bool normalsAgree = dot >= std::cos(o.MaxNormalAngle * M_PI / 180) ? !tilted : crease;
      if (d <= r[i] + r[j] && (!o.UseNormals || normalsAgree))
      {
        adj[i].push_back({ j, d });
        adj[j].push_back({ i, d });
      }
    }
  }
  std::vector<double> limit(n, 1e300);
  for (std::size_t i = 0; i < n && o.PruneLongEdges; ++i)
  {
    std::vector<double> l;
    for (auto& e : adj[i])
    {
      l.push_back(e.second);
    }
    if (l.size() < 2)
    {
      continue;
    }
    std::sort(l.begin(), l.end());
    auto q = [&](double f) {
      double pos = f * (l.size() - 1);
      std::size_t k = std::size_t(pos);
      return k + 1 < l.size() ? l[k] + (pos - k) * (l[k + 1] - l[k]) : l[k];
    };
    limit[i] = q(0.75) + o.IQRFactor * (q(0.75) - q(0.25));
  }
  std::set<Edge> edges;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (auto& e : adj[i])
    {
      // edges at the threshold are kept (the graph computes in float)
      if (i < e.first && e.second <= limit[i] * (1 + 1e-6) && e.second <= limit[e.first] * (1 + 1e-6))
      {
        edges.insert({ unsigned(i), unsigned(e.first) });
      }
    }
  }
  return edges;
}
} // namespace

TEST(SurfelGraph, LineOfFourPointsWithKOne)
{
  // Spacing 1, 1, 3: nearest-neighbour spheres r = 1, 1, 1, 3 -> 0-1, 1-2, 2-3 (1 + 3 >= 3)
  // and 1-3 (1 + 3 >= 4); 0-2 (1 + 1 < 2? no: 2 <= 2 joins). Pruning off.
  SurfelSet s = flatSet({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 5, 0, 0 } }, 0.1f);
  SurfelGraphOptions o;
  o.NeighborCount = 1;
  o.PruneLongEdges = false;
  const auto g = SurfelGraph::build(s.view(), o);
  const std::set<Edge> expected = { { 0, 1 }, { 0, 2 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
  EXPECT_EQ(edgesOf(g), expected);
  EXPECT_EQ(g.componentCount(), 1u);
}

TEST(SurfelGraph, SurfelRadiusGrowsSpheres)
{
  SurfelSet s = flatSet({ { 0, 0, 0 }, { 1, 0, 0 }, { 10, 0, 0 }, { 11, 0, 0 } }, 0.1f);
  SurfelGraphOptions o;
  o.NeighborCount = 1;
  o.PruneLongEdges = false;
  auto g = SurfelGraph::build(s.view(), o);
  EXPECT_EQ(edgesOf(g), (std::set<Edge>{ { 0, 1 }, { 2, 3 } }));
  EXPECT_EQ(g.componentCount(), 2u);
  s.radii[1] = 9.5f; // reaches point 2's sphere (9.5 + 1 >= 9)
  g = SurfelGraph::build(s.view(), o);
  EXPECT_TRUE(edgesOf(g).count({ 1, 2 }));
  EXPECT_EQ(g.componentCount(), 1u);
  o.UseSurfelRadius = false;
  g = SurfelGraph::build(s.view(), o);
  EXPECT_EQ(g.componentCount(), 2u);
}

TEST(SurfelGraph, RadiiFarBeyondTheSpacingAreRefused)
{
  // A level-4 sphere (radius over 4th-neighbour distance about 1) whose points were
  // scaled without its radii, as ParaView's Transform does: at 1e-2 the graph would join
  // almost every pair; at 1/20 the ratio, 20, is still that of real surfel sets.
  const SurfelSet sphere = surfelkit::makeSphere(4);
  auto shrunk = [&](float factor) {
    SurfelSet out = sphere;
    for (float& x : out.points)
    {
      x *= factor;
    }
    return out;
  };
  try
  {
    SurfelGraph::build(shrunk(1e-2f).view());
    ADD_FAILURE() << "no error";
  }
  catch (const surfelkit::Error& e)
  {
    const std::string text = e.what();
    EXPECT_NE(text.find("the surfel radii are far larger than the point spacing: the median radius is 10"),
      std::string::npos) << text;
    EXPECT_NE(text.find("scale Radius by the same factor"), std::string::npos) << text;
  }
  EXPECT_NO_THROW(SurfelGraph::build(shrunk(1.f / 20).view()));
  SurfelGraphOptions noRadii;
  noRadii.UseSurfelRadius = false;
  const SurfelGraph g = SurfelGraph::build(shrunk(1e-2f).view(), noRadii);
  EXPECT_EQ(g.edgeCount(), SurfelGraph::build(sphere.view(), noRadii).edgeCount());
}

TEST(SurfelGraph, OpposedNormalsArePrePruned)
{
  // Two sheets 0.5 apart with opposite normals (a thin plate): no edge crosses.
  SurfelSet s;
  for (int side = 0; side < 2; ++side)
  {
    for (int i = 0; i < 6; ++i)
    {
      for (int j = 0; j < 6; ++j)
      {
        s.points.insert(s.points.end(), { float(i), float(j), side * 0.5f });
        s.normals.insert(s.normals.end(), { 0.f, 0.f, side ? 1.f : -1.f });
        s.radii.push_back(0.8f);
      }
    }
  }
  SurfelGraphOptions o;
  auto g = SurfelGraph::build(s.view(), o);
  EXPECT_EQ(g.componentCount(), 2u);
  o.UseNormals = false;
  g = SurfelGraph::build(s.view(), o);
  EXPECT_EQ(g.componentCount(), 1u);
}

TEST(SurfelGraph, ChordsOutOfTheTangentPlaneAreDropped)
{
  // A flap 1.5 above a plane, both facing up (the normal test lets every chord between
  // them through): the chords are steeper than any crease could make them (35 degrees
  // and more against normals 0 degrees apart).
  SurfelSet s;
  for (int i = 0; i < 8; ++i)
  {
    for (int j = 0; j < 8; ++j)
    {
      s.points.insert(s.points.end(), { float(i), float(j), 0.f });
      if (i < 3)
      {
        s.points.insert(s.points.end(), { i + 0.5f, float(j), 1.5f });
      }
    }
  }
  s.normals.resize(s.points.size(), 0.f);
  for (std::size_t k = 0; k < s.size(); ++k)
  {
    s.normals[3 * k + 2] = 1.f;
    s.radii.push_back(0.8f);
  }
  SurfelGraphOptions o;
  o.PruneLongEdges = false;
  o.MaxChordTilt = 30;
  EXPECT_EQ(SurfelGraph::build(s.view(), o).componentCount(), 2u);
  o.MaxChordTilt = 90;
  EXPECT_EQ(SurfelGraph::build(s.view(), o).componentCount(), 1u);
}

TEST(SurfelGraph, ChordsAcrossACreaseAreKept)
{
  // A plane folded by 90 degrees (convex) and by 95 degrees (concave): the chords across
  // the fold tilt by up to half the normal angle (an end on the fold line) and all stay.
  for (const double turn : { 90.0, -95.0 })
  {
    const double a = turn * M_PI / 180;
    SurfelSet s;
    for (int i = 0; i < 6; ++i)
    {
      for (int j = 0; j < 6; ++j)
      {
        s.points.insert(s.points.end(), { -float(i), float(j), 0.f });
        s.normals.insert(s.normals.end(), { 0.f, 0.f, 1.f });
        // the other side: i along the direction turned down by the angle
        s.points.insert(s.points.end(), { float(i * std::cos(a)), float(j), float(-i * std::sin(a)) });
        s.normals.insert(s.normals.end(), { float(std::sin(a)), 0.f, float(std::cos(a)) });
        s.radii.insert(s.radii.end(), { 0.7f, 0.7f });
      }
    }
    // the fold line is sampled twice (i = 0 on both sides): keep one copy
    SurfelSet once;
    for (std::size_t k = 0; k < s.size(); ++k)
    {
      if (k % 2 == 1 && k < 12)
      {
        continue;
      }
      once.points.insert(once.points.end(), &s.points[3 * k], &s.points[3 * k + 3]);
      once.normals.insert(once.normals.end(), &s.normals[3 * k], &s.normals[3 * k + 3]);
      once.radii.push_back(s.radii[k]);
    }
    SurfelGraphOptions o;
    o.PruneLongEdges = false;
    const std::set<Edge> tested = edgesOf(SurfelGraph::build(once.view(), o));
    o.MaxChordTilt = 90;
    EXPECT_EQ(difference(tested, edgesOf(SurfelGraph::build(once.view(), o))), "") << "turn " << turn;
  }
}

TEST(SurfelGraph, SharpCreasesAreJoined)
{
  // Folds by 125 degrees, convex and concave: the normal test (100 degrees) drops every
  // chord across the fold, the sharp-crease test keeps those whose ends lie within their
  // spheres of influence of the fold line.
  for (const double turn : { 125.0, -125.0 })
  {
    const double a = turn * M_PI / 180;
    SurfelSet s;
    for (int i = 0; i < 6; ++i)
    {
      for (int j = 0; j < 6; ++j)
      {
        s.points.insert(s.points.end(), { -float(i) - 0.5f, float(j), 0.f });
        s.normals.insert(s.normals.end(), { 0.f, 0.f, 1.f });
        const float x = float(i) + 0.5f;
        s.points.insert(s.points.end(), { float(x * std::cos(a)), float(j), float(-x * std::sin(a)) });
        s.normals.insert(s.normals.end(), { float(std::sin(a)), 0.f, float(std::cos(a)) });
        s.radii.insert(s.radii.end(), { 0.7f, 0.7f });
      }
    }
    SurfelGraphOptions o;
    o.PruneLongEdges = false;
    const SurfelGraph joined = SurfelGraph::build(s.view(), o);
    EXPECT_EQ(joined.componentCount(), 1u) << "turn " << turn;
    std::size_t across = 0;
    joined.forEachEdge([&](std::uint32_t p, std::uint32_t q, float) {
      if (p % 2 != q % 2)
      {
        ++across;
        // both ends next to the fold line (the first column, 0.5 from it)
        EXPECT_LT(std::abs(s.points[3 * p]) + std::abs(s.points[3 * p + 2]), 1.5f) << "turn " << turn;
        EXPECT_LT(std::abs(s.points[3 * q]) + std::abs(s.points[3 * q + 2]), 1.5f) << "turn " << turn;
      }
    });
    EXPECT_GE(across, 6u) << "turn " << turn;
    o.JoinSharpCreases = false;
    EXPECT_EQ(SurfelGraph::build(s.view(), o).componentCount(), 2u) << "turn " << turn;
  }
}

TEST(SurfelGraph, FlippedCapIsNoCrease)
{
  // A coarse sphere whose cap has inward normals: across the cap's rim the normals are
  // 150-170 degrees apart and each tangent plane meets the other next to both surfels,
  // as at a crease, but each surfel lies below the other's plane while one normal points
  // in: the offsets along the normals have one sign, and the cap stays apart (as the
  // normal test alone leaves it; the orientation warning is what reports it).
  SurfelSet s;
  const int n = 300;
  for (int k = 0; k < n; ++k)
  {
    const double z = 1 - (2 * k + 1.0) / n, rho = std::sqrt(1 - z * z), phi = k * M_PI * (3 - std::sqrt(5.0));
    const float p[3] = { float(rho * std::cos(phi)), float(rho * std::sin(phi)), float(z) };
    s.points.insert(s.points.end(), p, p + 3);
    const float sign = z > 0.7 ? -1.f : 1.f;
    s.normals.insert(s.normals.end(), { sign * p[0], sign * p[1], sign * p[2] });
    s.radii.push_back(0.05f);
  }
  SurfelGraphOptions o;
  EXPECT_EQ(SurfelGraph::build(s.view(), o).componentCount(), 2u);
}

TEST(SurfelGraph, NoisyNormalsAreNoCreases)
{
  // A plane with position noise of 5 % of the spacing and one normal in seven turned at
  // random by more than MaxNormalAngle, no two of them side by side: geometrically many
  // such pairs look like the two faces of a crease, but a surfel whose neighbours
  // disagree with its normal is not flat on its own side, and no edge beyond
  // MaxNormalAngle is kept. (A strip of flipped normals is flat on its own side, and
  // its rim can be joined to the rest: the two lie side by side on one sheet.)
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  SurfelSet s;
  for (int i = 0; i < 30; ++i)
  {
    for (int j = 0; j < 30; ++j)
    {
      s.points.insert(s.points.end(), { i + 0.05f * u(rng), j + 0.05f * u(rng), 0.05f * u(rng) });
      Eigen::Vector3f normal(0, 0, 1);
      if ((i * 30 + j) % 7 == 3)
      {
        do
        {
          normal = Eigen::Vector3f(u(rng), u(rng), u(rng));
        } while (normal.norm() > 1 || normal.normalized().z() > std::cos(110 * M_PI / 180));
        normal.normalize();
      }
      s.normals.insert(s.normals.end(), { normal.x(), normal.y(), normal.z() });
      s.radii.push_back(0.8f);
    }
  }
  SurfelGraphOptions o;
  std::size_t beyond = 0;
  SurfelGraph::build(s.view(), o).forEachEdge([&](std::uint32_t p, std::uint32_t q, float) {
    beyond += s.normals[3 * p] * s.normals[3 * q] + s.normals[3 * p + 1] * s.normals[3 * q + 1] +
        s.normals[3 * p + 2] * s.normals[3 * q + 2] < std::cos(100 * M_PI / 180);
  });
  EXPECT_EQ(beyond, 0u);
}

TEST(SurfelGraph, KnifeEdgeJoinsOnlyAtItsRim)
{
  // A wedge of 20 degrees (normals 160 degrees apart): away from the rim its two sides
  // are close enough for their spheres to meet, but the line where their planes meet
  // (the rim) is farther than the spheres reach, so they stay apart there.
  const double half = 10 * M_PI / 180;
  SurfelSet s;
  for (int i = 0; i < 16; ++i)
  {
    for (int j = 0; j < 6; ++j)
    {
      for (const int side : { 1, -1 })
      {
        const double x = 0.5 * i + (side < 0 ? 0.25 : 0.0);
        s.points.insert(s.points.end(), { float(x * std::cos(half)), float(0.5 * j), float(side * x * std::sin(half)) });
        s.normals.insert(s.normals.end(), { float(-std::sin(half)), 0.f, float(side * std::cos(half)) });
        s.radii.push_back(1.f);
      }
    }
  }
  SurfelGraphOptions o;
  o.PruneLongEdges = false;
  const SurfelGraph g = SurfelGraph::build(s.view(), o);
  EXPECT_EQ(g.componentCount(), 1u);
  std::size_t across = 0, meetingFar = 0;
  g.forEachEdge([&](std::uint32_t p, std::uint32_t q, float) {
    if (p % 2 != q % 2)
    {
      ++across;
      EXPECT_LE(s.points[3 * p], 1.f); // within a radius of the rim
      EXPECT_LE(s.points[3 * q], 1.f);
    }
  });
  // The sides do meet far from the rim (the test is not passed for want of candidates).
  for (std::size_t p = 0; p < s.size(); p += 2)
  {
    for (std::size_t q = 1; q < s.size(); q += 2)
    {
      const float dx = s.points[3 * p] - s.points[3 * q], dy = s.points[3 * p + 1] - s.points[3 * q + 1],
                  dz = s.points[3 * p + 2] - s.points[3 * q + 2];
      meetingFar += s.points[3 * p] > 3.f && dx * dx + dy * dy + dz * dz < 2.f * 2.f;
    }
  }
  EXPECT_GT(across, 0u);
  EXPECT_GT(meetingFar, 0u);
}

TEST(SurfelGraph, StatisticalPruningDropsTheLongEdge)
{
  // A 5x5 grid plus one far point whose big sphere reaches the grid: every grid vertex
  // sees that edge as an outlier of its own lengths.
  std::vector<std::array<float, 3>> pts;
  for (int i = 0; i < 5; ++i)
  {
    for (int j = 0; j < 5; ++j)
    {
      pts.push_back({ float(i), float(j), 0 });
    }
  }
  pts.push_back({ 8, 2, 0 });
  SurfelSet s = flatSet(pts, 0.5f);
  s.radii.back() = 5.f;
  SurfelGraphOptions o;
  o.PruneLongEdges = false;
  auto unpruned = edgesOf(SurfelGraph::build(s.view(), o));
  EXPECT_TRUE(unpruned.count({ 22, 25 })); // (4, 2) - (8, 2), length 4
  o.PruneLongEdges = true;
  auto pruned = edgesOf(SurfelGraph::build(s.view(), o));
  EXPECT_FALSE(pruned.count({ 22, 25 }));
  EXPECT_EQ(difference(pruned, referenceEdges(s, o)), "");
}

TEST(SurfelGraph, MatchesBruteForceOnRandomSurfels)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  for (int trial = 0; trial < 5; ++trial)
  {
    SurfelSet s;
    for (int i = 0; i < 400; ++i)
    {
      // noisy bumpy sheet, varying density and normals
      const float x = u(rng), y = u(rng) * u(rng);
      s.points.insert(s.points.end(), { x, y, 0.05f * std::sin(9 * x) + 0.01f * u(rng) });
      float nx = 0.3f * (u(rng) - 0.5f), ny = 0.3f * (u(rng) - 0.5f), nz = trial % 2 ? 1.f : (u(rng) - 0.3f);
      s.normals.insert(s.normals.end(), { nx, ny, nz == 0 ? 1 : nz });
      s.radii.push_back(0.01f + 0.04f * u(rng));
    }
    SurfelGraphOptions o;
    o.NeighborCount = 1 + trial;
    o.IQRFactor = 0.5 + 0.5 * trial;
    o.UseSurfelRadius = trial != 3;
    o.MaxChordTilt = trial == 4 ? 90 : 15 * trial;
    EXPECT_EQ(difference(edgesOf(SurfelGraph::build(s.view(), o)), referenceEdges(s, o)), "") << "trial " << trial;
  }
}

TEST(SurfelGraph, MatchesBruteForceAcrossRandomFolds)
{
  // Two half-planes meeting at a random fold of 100-178 degrees, convex or concave, with
  // jittered normals and radii of either side's own size: the sharp-crease rule (line
  // distances with each end's own radius, the sign test, the 170-degree limit, the
  // flatness gate) against the reference's independent construction.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::size_t creaseEdges = 0;
  for (int trial = 0; trial < 12; ++trial)
  {
    const double turn = (100 + 78 * u(rng)) * M_PI / 180 * (trial % 2 ? 1 : -1);
    SurfelSet s;
    for (int i = 0; i < 300; ++i)
    {
      const bool far = i % 2;
      const double along = 0.02 + 0.5 * u(rng), across = u(rng);
      const Eigen::Vector3d p = far ? Eigen::Vector3d(along * std::cos(turn), across, -along * std::sin(turn))
                                    : Eigen::Vector3d(-along, across, 0);
      Eigen::Vector3d n = far ? Eigen::Vector3d(std::sin(turn), 0, std::cos(turn)) : Eigen::Vector3d(0, 0, 1);
      n += 0.03 * Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
      s.points.insert(s.points.end(), { float(p.x()), float(p.y()), float(p.z()) });
      s.normals.insert(s.normals.end(), { float(n.x()), float(n.y()), float(n.z()) });
      s.radii.push_back(float((far ? 0.04 : 0.08) * (0.5 + u(rng))));
    }
    SurfelGraphOptions o;
    o.NeighborCount = 3 + trial % 5;
    o.PruneLongEdges = trial % 3 != 0;
    const std::set<Edge> reference = referenceEdges(s, o);
    EXPECT_EQ(difference(edgesOf(SurfelGraph::build(s.view(), o)), reference), "") << "trial " << trial;
    for (const Edge& e : reference)
    {
      creaseEdges += (e.first % 2) != (e.second % 2);
    }
  }
  EXPECT_GT(creaseEdges, 100u); // the rule is exercised, not only the normal test
}

TEST(SurfelGraph, FromEdgesKeepsExactlyThoseEdges)
{
  SurfelSet s = flatSet({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 } }, 1.f);
  const auto g = SurfelGraph::fromEdges(s.view(), { 0, 1, 3, 2, 2, 2 });
  EXPECT_EQ(edgesOf(g), (std::set<Edge>{ { 0, 1 }, { 2, 3 } }));
  EXPECT_EQ(g.componentCount(), 2u);
  EXPECT_THROW(SurfelGraph::fromEdges(s.view(), { 0, 4 }), surfelkit::Error);
}

TEST(SurfelGraph, FlippedNormalsAreCountedAndReported)
{
  // A 20 x 20 grid of spacing 1: spheres of influence of radius 1 inside, so an interior
  // surfel meets the 12 others within 2 (4 at 1, 4 at sqrt 2, 4 at 2).
  std::vector<std::array<float, 3>> points;
  for (int i = 0; i < 20; ++i)
  {
    for (int j = 0; j < 20; ++j)
    {
      points.push_back({ float(i), float(j), 0.f });
    }
  }
  SurfelSet s = flatSet(points, 0.8f);
  auto g = SurfelGraph::build(s.view());
  EXPECT_EQ(g.oppositeSideBySidePairs(), 0u);
  EXPECT_GT(g.meetingPairs(), 6u * 300); // each pair once
  EXPECT_EQ(surfelkit::normalOrientationWarning(g), "");

  const std::size_t centre = 10 * 20 + 10;
  s.normals[3 * centre + 2] = -1.f;
  g = SurfelGraph::build(s.view());
  EXPECT_EQ(g.oppositeSideBySidePairs(), 12u);
  // One surfel in 400 is no pattern, but it is a component of its own, and a split graph
  // hears of any flipped pair.
  ASSERT_EQ(g.componentCount(), 2u);
  EXPECT_NE(surfelkit::normalOrientationWarning(g).find("inconsistently oriented: 12 of"), std::string::npos);
  EXPECT_NE(surfelkit::normalOrientationWarning(g).find("Single flipped surfels split off"), std::string::npos);

  for (std::size_t k = 0; k < s.size(); ++k)
  {
    s.normals[3 * k + 2] = (k / 20 + k % 20) % 2 ? -1.f : 1.f; // a checkerboard
  }
  g = SurfelGraph::build(s.view());
  EXPECT_GT(g.oppositeSideBySidePairs(), g.meetingPairs() / 3);
  const std::string warning = surfelkit::normalOrientationWarning(g);
  EXPECT_NE(warning.find("inconsistently oriented: " + std::to_string(g.oppositeSideBySidePairs()) + " of " +
              std::to_string(g.meetingPairs())),
    std::string::npos)
    << warning;

  // The two sides of a plate half a spacing thick, back to back and facing each other,
  // are no flipped normals, though their chords lie within 30 degrees of both planes.
  for (const float outward : { 1.f, -1.f })
  {
    SurfelSet plate;
    for (int side = 0; side < 2; ++side)
    {
      for (const auto& p : points)
      {
        plate.points.insert(plate.points.end(), { p[0], p[1], side * 0.5f });
        plate.normals.insert(plate.normals.end(), { 0.f, 0.f, (side ? 1.f : -1.f) * outward });
        plate.radii.push_back(0.8f);
      }
    }
    g = SurfelGraph::build(plate.view());
    EXPECT_EQ(g.componentCount(), 2u);
    EXPECT_EQ(g.oppositeSideBySidePairs(), 0u) << "outward " << outward;
  }
}

TEST(SurfelGraph, BadInputIsRefusedWithAClearMessage)
{
  auto message = [](const SurfelSet& s, SurfelGraphOptions o = {}) {
    try
    {
      SurfelGraph::build(s.view(), o);
    }
    catch (const surfelkit::Error& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SurfelSet empty;
  EXPECT_NE(message(empty).find("no points"), std::string::npos);

  SurfelSet s = flatSet({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 }, { 4, 0, 0 }, { 5, 0, 0 } }, 1.f);
  SurfelSet bad = s;
  bad.points[4] = NAN;
  EXPECT_NE(message(bad).find("point 1 has a NaN"), std::string::npos);
  bad = s;
  bad.normals.clear();
  EXPECT_NE(message(bad).find("no 'Normals'"), std::string::npos);
  EXPECT_NE(message(bad).find("Estimate Surfels"), std::string::npos);
  bad = s;
  std::fill(bad.normals.begin() + 6, bad.normals.begin() + 9, 0.f);
  EXPECT_NE(message(bad).find("normal of point 2 is zero-length"), std::string::npos);
  bad = s;
  bad.radii.clear();
  EXPECT_NE(message(bad).find("no 'Radius'"), std::string::npos);
  bad = s;
  bad.radii[3] = 501.f; // the points span 5
  EXPECT_NE(message(bad).find("radius of point 3 (501) is over 100 times the bounding-box diagonal of all points (5)"),
    std::string::npos) << message(bad);
  bad.radii[3] = 499.f;
  EXPECT_EQ(message(bad), "no error");
  bad = s;
  std::copy_n(&bad.points[9], 3, &bad.points[12]); // point 4 := point 3
  EXPECT_NE(message(bad).find("points 3 and 4 are duplicates"), std::string::npos);
  // Far from the origin for its size, single precision would round it out of shape.
  bad = s;
  for (std::size_t i = 0; i < bad.size(); ++i)
  {
    bad.points[3 * i + 1] = 6e4f; // 1.2e4 diagonals away
  }
  EXPECT_NE(message(bad).find("lie 1.2e+04 times their bounding-box diagonal from the origin"), std::string::npos)
    << message(bad);
  for (std::size_t i = 0; i < bad.size(); ++i)
  {
    bad.points[3 * i + 1] = 4e4f;
  }
  EXPECT_EQ(message(bad), "no error");
  SurfelGraphOptions big;
  big.NeighborCount = 6;
  EXPECT_NE(message(s, big).find("too few for a surfel graph: it needs at least"), std::string::npos);
  SurfelGraphOptions negative;
  negative.MaxChordTilt = -1;
  EXPECT_NE(message(s, negative).find("MaxChordTilt must be at least 0"), std::string::npos);
  SurfelGraphOptions angle;
  angle.MaxNormalAngle = -10; // used to give a graph without edges
  EXPECT_NE(message(s, angle).find("MaxNormalAngle must lie in [0, 180] degrees, got -10"), std::string::npos);
  SurfelGraphOptions factor;
  factor.IQRFactor = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(s, factor).find("IQRFactor must be a finite number >= 0"), std::string::npos);
  SurfelGraphOptions many;
  many.NeighborCount = 65;
  EXPECT_NE(message(s, many).find("NeighborCount must lie in 1..64, got 65"), std::string::npos);

  // Scales whose squared distances leave single precision: refused with the extent,
  // not a graph that lost edges (x 1e20) or "duplicates" (x 1e-25).
  auto scaled = [&](float scale) {
    SurfelSet out = s;
    for (float& x : out.points)
    {
      x *= scale;
    }
    for (float& r : out.radii)
    {
      r *= scale;
    }
    return out;
  };
  for (const float scale : { 1e20f, 1e-25f })
  {
    EXPECT_NE(message(scaled(scale)).find("bounding-box diagonal of 5e"), std::string::npos) << message(scaled(scale));
  }
  for (const float scale : { 1e16f, 1e-14f })
  {
    EXPECT_EQ(SurfelGraph::build(scaled(scale).view()).edgeCount(), SurfelGraph::build(s.view()).edgeCount()) << scale;
  }
}
