// SPDX-License-Identifier: BSD-3-Clause
#include "graph/ShortestPaths.h"

#include "common/Error.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <cmath>
#include <functional>
#include <string>

namespace surfelkit
{
namespace
{
using Index = SurfelGraph::Index;
constexpr double Infinity = std::numeric_limits<double>::infinity();

double euclid(const float* p, const float* q)
{
  const double dx = double(p[0]) - q[0], dy = double(p[1]) - q[1], dz = double(p[2]) - q[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}
} // namespace

void requireVertexId(const SurfelGraph& graph, std::int64_t id, const char* role)
{
  if (id < 0 || static_cast<std::uint64_t>(id) >= graph.vertexCount())
  {
    throw Error(std::string("the ") + role + " id " + std::to_string(id) + " is out of range [0, " +
      std::to_string(graph.vertexCount()) + ").");
  }
}

std::vector<double> distanceField(const SurfelGraph& g, const std::vector<Index>& sources)
{
  if (sources.empty())
  {
    throw Error("no source ids were given.");
  }
  const std::size_t n = g.vertexCount();
  // Delta-stepping with cyclic buckets of width delta. With delta no longer than the
  // shortest edge, no relaxation lands in the bucket being processed, so each vertex is
  // scanned once and buckets need no ordering inside: pushes and pops are plain vector
  // appends, 2-3x faster than a binary heap here. Graphs with very uneven edges get a
  // wider delta (at most 4096 buckets); shorter edges then re-enter the current bucket
  // and are scanned again until it settles, which keeps the result exact.
  struct Entry
  {
    Index Vertex;
    double Distance;
  };
  const double longest = g.longestEdge();
  const double delta = std::max<double>(g.shortestEdge(), longest / 4096.0) * (1.0 - 1e-9);
  const std::size_t bucketCount = delta > 0 ? static_cast<std::size_t>(longest / delta) + 2 : 1;
  auto bucketOf = [&](double d) { return delta > 0 ? static_cast<std::size_t>(d / delta) : 0; };
  std::vector<std::vector<Entry>> buckets(bucketCount);
  std::vector<double> dist(n, Infinity);
  std::size_t pending = 0;
  for (Index s : sources)
  {
    requireVertexId(g, s, "source");
    dist[g.internalId(s)] = 0;
    buckets[0].push_back({ g.internalId(s), 0.0 });
    ++pending;
  }
  for (std::size_t b = 0; pending > 0; ++b)
  {
    std::vector<Entry>& bucket = buckets[b % bucketCount];
    for (std::size_t i = 0; i < bucket.size(); ++i)
    {
      const Entry e = bucket[i];
      --pending;
      if (e.Distance != dist[e.Vertex])
      {
        continue; // stale: the vertex was reached more cheaply since
      }
      const float* p = g.internalPoint(e.Vertex);
      for (const Index* w = g.neighborsBegin(e.Vertex); w != g.neighborsEnd(e.Vertex); ++w)
      {
        if (dist[*w] <= e.Distance)
        {
          continue; // no edge length can improve it
        }
        const double candidate = e.Distance + euclid(p, g.internalPoint(*w));
        if (candidate < dist[*w])
        {
          dist[*w] = candidate;
          buckets[bucketOf(candidate) % bucketCount].push_back({ *w, candidate });
          ++pending;
        }
      }
    }
    bucket.clear();
  }
  std::vector<double> byInput(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    byInput[g.inputId(static_cast<Index>(v))] = dist[v];
  }
  return byInput;
}

PointToPointSearch::PointToPointSearch(const SurfelGraph& graph)
  : Graph(graph)
{
  for (Side* side : { &Forward, &Backward })
  {
    side->Distance.assign(graph.vertexCount(), Infinity);
    side->Parent.assign(graph.vertexCount(), 0);
    side->Settled.assign(graph.vertexCount(), 0);
  }
}

void PointToPointSearch::reset()
{
  Forward.Heap.clear();
  Backward.Heap.clear();
  for (Index v : Touched)
  {
    Forward.Distance[v] = Backward.Distance[v] = Infinity;
    Forward.Settled[v] = Backward.Settled[v] = 0;
  }
  Touched.clear();
}

GraphPath PointToPointSearch::find(const std::vector<Index>& sourceIds, Index target)
{
  if (sourceIds.empty())
  {
    throw Error("no source ids were given.");
  }
  for (Index s : sourceIds)
  {
    requireVertexId(Graph, s, "source");
  }
  requireVertexId(Graph, target, "target");
  GraphPath path;
  const Index t = Graph.internalId(target);
  std::vector<Index> sources;
  for (Index s : sourceIds)
  {
    if (Graph.componentOfInternal(Graph.internalId(s)) == Graph.componentOfInternal(t))
    {
      sources.push_back(Graph.internalId(s));
    }
  }
  if (sources.empty())
  {
    return path;
  }
  path.Reachable = true;
  if (std::find(sources.begin(), sources.end(), t) != sources.end())
  {
    path.Vertices = { target };
    return path;
  }
  reset();

  // Average potential pi(v) = (|v - t| - h_S(v)) / 2 with h_S the Euclidean distance to
  // the nearest source: keys g_f + pi forward and g_b - pi backward are both consistent,
  // and the searches may stop once the two top keys add up to the best meeting length
  // found. Past a few sources h_S costs more than it saves and is dropped (0 is a
  // consistent bound too).
  const float* pt = Graph.internalPoint(t);
  const bool boundSources = sources.size() <= 8;
  auto potential = [&](Index v) {
    const float* p = Graph.internalPoint(v);
    double hs = 0;
    if (boundSources)
    {
      hs = Infinity;
      for (Index s : sources)
      {
        hs = std::min(hs, euclid(p, Graph.internalPoint(s)));
      }
    }
    return 0.5 * (euclid(p, pt) - hs);
  };

  Side* sides[2] = { &Forward, &Backward };
  const double sign[2] = { 1.0, -1.0 };
  auto push = [](Side& side, double key, Index v) {
    side.Heap.push_back({ key, v });
    std::push_heap(side.Heap.begin(), side.Heap.end(), std::greater<HeapEntry>());
  };
  auto popTop = [](Side& side) {
    std::pop_heap(side.Heap.begin(), side.Heap.end(), std::greater<HeapEntry>());
    side.Heap.pop_back();
  };
  for (Index s : sources)
  {
    Forward.Distance[s] = 0;
    Forward.Parent[s] = s; // a source is its own parent: the path walk stops there
    Touched.push_back(s);
    push(Forward, potential(s), s);
  }
  Backward.Distance[t] = 0;
  Touched.push_back(t);
  push(Backward, -potential(t), t);

  double best = Infinity;
  Index meetFrom = sources[0], meetTo = t; // best path: source ~> meetFrom -> meetTo ~> t
  auto dropStale = [&](Side& side) {
    while (!side.Heap.empty() && side.Settled[side.Heap.front().Vertex])
    {
      popTop(side);
    }
  };
  for (;;)
  {
    dropStale(Forward);
    dropStale(Backward);
    if (Forward.Heap.empty() || Backward.Heap.empty() ||
      Forward.Heap.front().Key + Backward.Heap.front().Key >= best)
    {
      break;
    }
    // Advance the side with the smaller frontier key.
    const int d = Forward.Heap.front().Key <= Backward.Heap.front().Key ? 0 : 1;
    Side& me = *sides[d];
    Side& other = *sides[1 - d];
    const Index v = me.Heap.front().Vertex;
    popTop(me);
    me.Settled[v] = 1;
    ++path.Settled;
    const double gv = me.Distance[v];
    const float* pv = Graph.internalPoint(v);
    for (const Index* w = Graph.neighborsBegin(v); w != Graph.neighborsEnd(v); ++w)
    {
      const double gw = gv + euclid(pv, Graph.internalPoint(*w));
      if (gw < me.Distance[*w])
      {
        if (me.Distance[*w] == Infinity && other.Distance[*w] == Infinity)
        {
          Touched.push_back(*w);
        }
        me.Distance[*w] = gw;
        me.Parent[*w] = v;
        push(me, gw + sign[d] * potential(*w), *w);
      }
      if (other.Distance[*w] < Infinity && gw + other.Distance[*w] < best)
      {
        best = gw + other.Distance[*w];
        meetFrom = d == 0 ? v : *w;
        meetTo = d == 0 ? *w : v;
      }
    }
  }

  // source ~> meetFrom via forward parents, meetTo ~> t via backward parents.
  Chain.clear();
  for (Index v = meetFrom;; v = Forward.Parent[v])
  {
    Chain.push_back(v);
    if (Forward.Parent[v] == v)
    {
      break;
    }
  }
  std::reverse(Chain.begin(), Chain.end());
  for (Index v = meetTo;; v = Backward.Parent[v])
  {
    Chain.push_back(v);
    if (v == t)
    {
      break;
    }
  }
  path.Vertices.reserve(Chain.size());
  for (std::size_t i = 0; i < Chain.size(); ++i)
  {
    path.Vertices.push_back(Graph.inputId(Chain[i]));
    if (i > 0)
    {
      path.Length += Graph.length(Chain[i - 1], Chain[i]);
    }
  }
  return path;
}
} // namespace surfelkit
