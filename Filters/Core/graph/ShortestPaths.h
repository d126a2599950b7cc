// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shortest paths on a SurfelGraph: the fast geodesics of thesis section 2.3.2.
//
// distanceField: Dijkstra's distances from one or several sources to every vertex, by
// delta-stepping (buckets as wide as the shortest edge, in the graph's Morton order for
// locality; two threads on large graphs).
// PointToPointSearch: bidirectional A* with the Euclidean distance as the lower bound
// (average potentials, so both searches share one consistent reduced length); it settles
// a small region around the straight segment instead of the whole surface. Its
// workspace is reused between queries and reset in time proportional to what the
// previous query touched, so batches of queries cost no O(N) clearing.
#include "graph/SurfelGraph.h"

#include <cstdint>
#include <limits>
#include <vector>

namespace surfelkit
{
// Geodesic distance (sum of edge lengths) from the nearest source to every vertex, in
// input ids; +infinity where no source is reachable. threads = 0 picks a count by graph
// size. Throws on ids out of range or an empty source list.
std::vector<double> distanceField(
  const SurfelGraph& graph, const std::vector<SurfelGraph::Index>& sources, unsigned threads = 0);

struct GraphPath
{
  std::vector<SurfelGraph::Index> Vertices; // input ids, source first
  double Length = 0;
  bool Reachable = false;
  std::size_t Settled = 0; // vertices taken from the heaps (search effort)
};

class PointToPointSearch
{
public:
  explicit PointToPointSearch(const SurfelGraph& graph);

  // Shortest path from the nearest of the sources to the target (input ids). When no
  // source shares the target's component, returns Reachable = false without searching.
  // Throws on ids out of range or an empty source list.
  GraphPath find(const std::vector<SurfelGraph::Index>& sources, SurfelGraph::Index target);
  GraphPath find(SurfelGraph::Index source, SurfelGraph::Index target)
  {
    return find(std::vector<SurfelGraph::Index>{ source }, target);
  }

private:
  struct HeapEntry
  {
    double Key;
    SurfelGraph::Index Vertex;
    bool operator>(const HeapEntry& o) const { return Key > o.Key; }
  };
  struct Side
  {
    std::vector<double> Distance;
    std::vector<SurfelGraph::Index> Parent;
    std::vector<char> Settled;
    std::vector<HeapEntry> Heap; // binary min-heap (std::push_heap with greater)
  };
  void reset();

  const SurfelGraph& Graph;
  Side Forward, Backward;
  std::vector<SurfelGraph::Index> Touched;
  std::vector<SurfelGraph::Index> Chain;
};

// Checks an input id against the vertex count, naming the role ("source", "target").
void requireVertexId(const SurfelGraph& graph, std::int64_t id, const char* role);
} // namespace surfelkit
