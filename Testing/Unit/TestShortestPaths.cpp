// SPDX-License-Identifier: BSD-3-Clause
// Dijkstra and bidirectional A* against Floyd-Warshall on small random graphs.
#include "common/Error.h"
#include "graph/ShortestPaths.h"
#include "graph/SurfelGraph.h"
#include "surfaces/AnalyticSurfaces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace surfelkit;

namespace
{
// Random points in a cube with random edges, a few components.
struct RandomGraph
{
  SurfelSet Surfels;
  std::vector<std::uint32_t> Ends;
};

RandomGraph randomGraph(std::uint64_t seed, int n, int edges)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  RandomGraph r;
  for (int i = 0; i < n; ++i)
  {
    r.Surfels.points.insert(r.Surfels.points.end(), { u(rng), u(rng), u(rng) });
  }
  std::uniform_int_distribution<int> pick(0, n - 1);
  for (int e = 0; e < edges; ++e)
  {
    const int a = pick(rng);
    // mostly near ids, so that paths have several hops
    const int b = std::min(n - 1, std::max(0, a + pick(rng) % 7 - 3));
    r.Ends.push_back(a);
    r.Ends.push_back(b);
  }
  return r;
}

std::vector<std::vector<double>> floydWarshall(const RandomGraph& r)
{
  const std::size_t n = r.Surfels.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, inf));
  auto len = [&](std::size_t a, std::size_t b) {
    double s = 0;
    for (int c = 0; c < 3; ++c)
    {
      const double x = double(r.Surfels.points[3 * a + c]) - r.Surfels.points[3 * b + c];
      s += x * x;
    }
    return std::sqrt(s);
  };
  for (std::size_t i = 0; i < n; ++i)
  {
    d[i][i] = 0;
  }
  for (std::size_t e = 0; e < r.Ends.size(); e += 2)
  {
    const auto a = r.Ends[e], b = r.Ends[e + 1];
    d[a][b] = d[b][a] = std::min(d[a][b], len(a, b));
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  return d;
}
} // namespace

TEST(ShortestPaths, DijkstraMatchesFloydWarshall)
{
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
  {
    const RandomGraph r = randomGraph(seed, 120, 150 + 40 * int(seed));
    const auto g = SurfelGraph::fromEdges(r.Surfels.view(), r.Ends);
    const auto all = floydWarshall(r);
    for (std::uint32_t s : { 0u, 17u, 63u, 119u })
    {
      const auto d = distanceField(g, { s });
      for (std::size_t v = 0; v < d.size(); ++v)
      {
        if (std::isinf(all[s][v]))
        {
          EXPECT_TRUE(std::isinf(d[v]));
        }
        else
        {
          EXPECT_NEAR(d[v], all[s][v], 1e-9) << "seed " << seed << " " << s << " -> " << v;
        }
      }
    }
  }
}

TEST(ShortestPaths, MultipleSourcesGiveTheNearest)
{
  const RandomGraph r = randomGraph(11, 100, 260);
  const auto g = SurfelGraph::fromEdges(r.Surfels.view(), r.Ends);
  const auto all = floydWarshall(r);
  const auto d = distanceField(g, { 3, 50, 97 });
  for (std::size_t v = 0; v < d.size(); ++v)
  {
    const double expected = std::min({ all[3][v], all[50][v], all[97][v] });
    if (std::isinf(expected))
      EXPECT_TRUE(std::isinf(d[v]));
    else
      EXPECT_NEAR(d[v], expected, 1e-9);
  }
}

TEST(ShortestPaths, PointToPointEqualsOneToAll)
{
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
  {
    const RandomGraph r = randomGraph(seed + 20, 150, 300);
    const auto g = SurfelGraph::fromEdges(r.Surfels.view(), r.Ends);
    PointToPointSearch search(g);
    for (std::uint32_t s = 0; s < 150; s += 13)
    {
      const auto d = distanceField(g, { s });
      for (std::uint32_t t = 0; t < 150; t += 7)
      {
        const GraphPath p = search.find(s, t);
        ASSERT_EQ(p.Reachable, std::isfinite(d[t])) << s << " -> " << t;
        if (!p.Reachable)
        {
          continue;
        }
        EXPECT_NEAR(p.Length, d[t], 1e-9) << s << " -> " << t;
        ASSERT_FALSE(p.Vertices.empty());
        EXPECT_EQ(p.Vertices.front(), s);
        EXPECT_EQ(p.Vertices.back(), t);
        // consecutive path vertices are graph edges, and their lengths add up
        double sum = 0;
        for (std::size_t i = 1; i < p.Vertices.size(); ++i)
        {
          const auto a = g.internalId(p.Vertices[i - 1]), b = g.internalId(p.Vertices[i]);
          EXPECT_NE(std::find(g.neighborsBegin(a), g.neighborsEnd(a), b), g.neighborsEnd(a));
          sum += g.length(a, b);
        }
        EXPECT_NEAR(sum, p.Length, 1e-12);
      }
    }
  }
}

TEST(ShortestPaths, IdsOutOfRangeAreRefused)
{
  const RandomGraph r = randomGraph(3, 10, 20);
  const auto g = SurfelGraph::fromEdges(r.Surfels.view(), r.Ends);
  EXPECT_THROW(distanceField(g, { 10 }), Error);
  EXPECT_THROW(distanceField(g, {}), Error);
  PointToPointSearch search(g);
  EXPECT_THROW(search.find(0, 10), Error);
  try
  {
    requireVertexId(g, -1, "target");
    FAIL();
  }
  catch (const Error& e)
  {
    EXPECT_STREQ(e.what(), "the target id -1 is out of range [0, 10).");
  }
}

TEST(ShortestPaths, VeryUnevenEdgesStayExact)
{
  // A chain of points 1e-5 apart inside a random graph: the edge-length ratio exceeds
  // the bucket count, so short edges re-enter the bucket being processed.
  RandomGraph r = randomGraph(5, 100, 400);
  for (int i = 0; i < 20; ++i)
  {
    r.Surfels.points.insert(r.Surfels.points.end(), { 0.5f + 1e-5f * float(i + 1), 0.5f, 0.5f });
    r.Ends.push_back(i == 0 ? 0u : 99u + unsigned(i));
    r.Ends.push_back(100u + unsigned(i));
  }
  r.Ends.push_back(119);
  r.Ends.push_back(50);
  const auto g = SurfelGraph::fromEdges(r.Surfels.view(), r.Ends);
  ASSERT_GT(g.longestEdge() / g.shortestEdge(), 4096.f);
  const auto all = floydWarshall(r);
  for (std::uint32_t s : { 0u, 50u, 110u })
  {
    const auto d = distanceField(g, { s });
    for (std::size_t v = 0; v < d.size(); ++v)
    {
      if (std::isinf(all[s][v]))
        EXPECT_TRUE(std::isinf(d[v]));
      else
        EXPECT_NEAR(d[v], all[s][v], 1e-9) << s << " -> " << v;
    }
  }
}

TEST(ShortestPaths, PointToPointFromSeveralSourcesTakesTheNearest)
{
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
  {
    const RandomGraph r = randomGraph(seed + 40, 150, 320);
    const auto g = SurfelGraph::fromEdges(r.Surfels.view(), r.Ends);
    PointToPointSearch search(g);
    for (const std::vector<std::uint32_t>& sources :
      { std::vector<std::uint32_t>{ 3, 77, 140 }, std::vector<std::uint32_t>{ 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11 } })
    {
      const auto d = distanceField(g, sources);
      for (std::uint32_t t = 0; t < 150; t += 5)
      {
        const GraphPath p = search.find(sources, t);
        ASSERT_EQ(p.Reachable, std::isfinite(d[t])) << t;
        if (p.Reachable)
        {
          EXPECT_NEAR(p.Length, d[t], 1e-9) << t;
          EXPECT_NE(std::find(sources.begin(), sources.end(), p.Vertices.front()), sources.end());
          EXPECT_EQ(p.Vertices.back(), t);
        }
      }
    }
  }
}

TEST(ShortestPaths, ThreadedDistanceFieldEqualsSerial)
{
  // Large enough for the automatic choice to use threads; both runs must agree exactly
  // and match the plane's Euclidean distances within the graph's metrication error.
  const SurfelSet plane = makePlane(700, 700);
  const auto g = SurfelGraph::build(plane.view());
  const auto serial = distanceField(g, { 1234, 240000 }, 1);
  const auto threaded = distanceField(g, { 1234, 240000 }, 2);
  ASSERT_EQ(serial.size(), threaded.size());
  std::size_t differing = 0;
  for (std::size_t v = 0; v < serial.size(); ++v)
  {
    differing += serial[v] != threaded[v] ? 1 : 0;
  }
  EXPECT_EQ(differing, 0u);
  auto at = [&](std::size_t i) { return Eigen::Vector3d(plane.points[3 * i], plane.points[3 * i + 1], 0); };
  for (std::size_t v = 0; v < serial.size(); v += 997)
  {
    const double exact = std::min((at(v) - at(1234)).norm(), (at(v) - at(240000)).norm());
    EXPECT_GE(threaded[v], exact * (1 - 1e-6));
    EXPECT_LE(threaded[v], exact * 1.03 + 1e-12);
  }
}
