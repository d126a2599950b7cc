// SPDX-License-Identifier: BSD-3-Clause
#include "graph/ShortestPaths.h"

#include "common/Error.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <cmath>
#include <queue>
#include <string>

namespace surfelkit
{
namespace
{
using Index = SurfelGraph::Index;
constexpr double Infinity = std::numeric_limits<double>::infinity();

struct HeapEntry
{
  double Key;
  Index Vertex;
  bool operator>(const HeapEntry& o) const { return Key > o.Key; }
};
using MinHeap = std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<HeapEntry>>;

MinHeap makeHeap(std::size_t reserve)
{
  std::vector<HeapEntry> storage;
  storage.reserve(reserve);
  return MinHeap(std::greater<HeapEntry>(), std::move(storage));
}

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
  for (Index v : Touched)
  {
    Forward.Distance[v] = Backward.Distance[v] = Infinity;
    Forward.Settled[v] = Backward.Settled[v] = 0;
  }
  Touched.clear();
}

GraphPath PointToPointSearch::find(Index source, Index target)
{
  requireVertexId(Graph, source, "source");
  requireVertexId(Graph, target, "target");
  GraphPath path;
  const Index s = Graph.internalId(source), t = Graph.internalId(target);
  if (Graph.componentOfInternal(s) != Graph.componentOfInternal(t))
  {
    return path;
  }
  path.Reachable = true;
  if (s == t)
  {
    path.Vertices = { source };
    return path;
  }
  reset();

  // Average potential pi(v) = (|v - t| - |v - s|) / 2: keys g_f + pi forward and g_b - pi
  // backward are both consistent, and the searches may stop once the two top keys add up
  // to the best meeting length found.
  const float* ps = Graph.internalPoint(s);
  const float* pt = Graph.internalPoint(t);
  auto potential = [&](Index v) {
    const float* p = Graph.internalPoint(v);
    return 0.5 * (euclid(p, pt) - euclid(p, ps));
  };

  MinHeap heaps[2] = { makeHeap(1024), makeHeap(1024) };
  Side* sides[2] = { &Forward, &Backward };
  const double sign[2] = { 1.0, -1.0 };
  sides[0]->Distance[s] = 0;
  sides[1]->Distance[t] = 0;
  Touched.push_back(s);
  Touched.push_back(t);
  heaps[0].push({ potential(s), s });
  heaps[1].push({ -potential(t), t });

  double best = Infinity;
  Index meetFrom = s, meetTo = t; // best path: s ~> meetFrom -> meetTo ~> t
  auto dropStale = [&](int d) {
    while (!heaps[d].empty() && sides[d]->Settled[heaps[d].top().Vertex])
    {
      heaps[d].pop();
    }
  };
  for (;;)
  {
    dropStale(0);
    dropStale(1);
    if (heaps[0].empty() || heaps[1].empty() || heaps[0].top().Key + heaps[1].top().Key >= best)
    {
      break;
    }
    // Advance the side with the smaller frontier key.
    const int d = heaps[0].top().Key <= heaps[1].top().Key ? 0 : 1;
    Side& me = *sides[d];
    Side& other = *sides[1 - d];
    const Index v = heaps[d].top().Vertex;
    heaps[d].pop();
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
        heaps[d].push({ gw + sign[d] * potential(*w), *w });
      }
      if (other.Distance[*w] < Infinity && gw + other.Distance[*w] < best)
      {
        best = gw + other.Distance[*w];
        meetFrom = d == 0 ? v : *w;
        meetTo = d == 0 ? *w : v;
      }
    }
  }

  // s ~> meetFrom via forward parents, meetTo ~> t via backward parents.
  std::vector<Index> head;
  for (Index v = meetFrom;; v = Forward.Parent[v])
  {
    head.push_back(v);
    if (v == s)
    {
      break;
    }
  }
  std::reverse(head.begin(), head.end());
  if (meetTo != meetFrom)
  {
    for (Index v = meetTo;; v = Backward.Parent[v])
    {
      head.push_back(v);
      if (v == t)
      {
        break;
      }
    }
  }
  path.Length = 0;
  path.Vertices.reserve(head.size());
  for (std::size_t i = 0; i < head.size(); ++i)
  {
    path.Vertices.push_back(Graph.inputId(head[i]));
    if (i > 0)
    {
      path.Length += Graph.length(head[i - 1], head[i]);
    }
  }
  return path;
}
} // namespace surfelkit
