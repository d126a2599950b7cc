// SPDX-License-Identifier: BSD-3-Clause
#include "graph/LevelSetHandles.h"

#include "common/Error.h"

#include <algorithm>
#include <cmath>

namespace surfelkit
{
namespace
{
using Index = SurfelGraph::Index;

// Union-find over internal ids; an id joins when reset, so each threshold touches only
// the ids it uses.
class Partition
{
public:
  explicit Partition(std::size_t n) : Parent(n) {}
  void reset(Index x) { Parent[x] = x; }
  Index find(Index x)
  {
    while (Parent[x] != x)
    {
      Parent[x] = Parent[Parent[x]];
      x = Parent[x];
    }
    return x;
  }
  void join(Index a, Index b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
    {
      Parent[a] = b;
    }
  }

private:
  std::vector<Index> Parent;
};
} // namespace

LevelSetHandle findLevelSetHandle(
  const SurfelGraph& graph, const std::vector<double>& distances, const LevelSetHandleOptions& options)
{
  if (options.Thresholds < 2 || !(options.BandEdges > 0) || !std::isfinite(options.BandEdges) ||
    options.MinFrontSize < 1 || distances.size() != graph.vertexCount())
  {
    throw Error("findLevelSetHandle: needs Thresholds >= 2, a finite BandEdges > 0, MinFrontSize >= 1 and one "
                "distance per surfel");
  }
  const std::size_t n = graph.vertexCount();
  std::vector<double> d(n);
  std::vector<Index> order; // reachable internal ids by decreasing distance
  double largest = 0, edgeSum = 0;
  std::size_t halfEdges = 0;
  for (Index v = 0; v < n; ++v)
  {
    d[v] = distances[graph.inputId(v)];
    if (std::isfinite(d[v]))
    {
      largest = std::max(largest, d[v]);
      order.push_back(v);
    }
    for (const Index* w = graph.neighborsBegin(v); w != graph.neighborsEnd(v); ++w)
    {
      edgeSum += graph.length(v, *w);
      ++halfEdges;
    }
  }
  LevelSetHandle result;
  if (halfEdges == 0 || largest <= 0)
  {
    return result;
  }
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return d[a] > d[b]; });
  const double band = options.BandEdges * edgeSum / double(halfEdges);
  // Thresholds from the top down: the pieces {d > t} only grow, so one partition takes
  // each surfel once; the fronts are partitioned anew over their band only.
  Partition piece(n), front(n);
  std::vector<char> present(n, 0);
  std::vector<std::size_t> frontSize(n, 0);
  std::vector<std::pair<Index, Index>> fronts; // (piece, front) roots of the large fronts
  std::size_t added = 0;
  for (int k = options.Thresholds - 1; k >= 1; --k)
  {
    const double t = largest * k / options.Thresholds;
    for (; added < order.size() && d[order[added]] > t; ++added)
    {
      const Index v = order[added];
      present[v] = 1;
      piece.reset(v);
      for (const Index* w = graph.neighborsBegin(v); w != graph.neighborsEnd(v); ++w)
      {
        if (present[*w])
        {
          piece.join(v, *w);
        }
      }
    }
    // The band t < d <= t + band: the tail of the surfels added so far.
    const auto inBand = [&](Index v) { return present[v] && d[v] <= t + band; };
    std::size_t first = added;
    while (first > 0 && d[order[first - 1]] <= t + band)
    {
      --first;
    }
    for (std::size_t q = first; q < added; ++q)
    {
      front.reset(order[q]);
      frontSize[order[q]] = 0;
    }
    for (std::size_t q = first; q < added; ++q)
    {
      const Index v = order[q];
      for (const Index* w = graph.neighborsBegin(v); w != graph.neighborsEnd(v); ++w)
      {
        if (inBand(*w))
        {
          front.join(v, *w);
        }
      }
    }
    for (std::size_t q = first; q < added; ++q)
    {
      ++frontSize[front.find(order[q])];
    }
    fronts.clear();
    for (std::size_t q = first; q < added; ++q)
    {
      const Index v = order[q];
      if (front.find(v) == v && frontSize[v] >= options.MinFrontSize)
      {
        fronts.emplace_back(piece.find(v), v);
      }
    }
    std::sort(fronts.begin(), fronts.end());
    std::size_t pair = fronts.size();
    for (std::size_t q = 1; q < fronts.size() && pair == fronts.size(); ++q)
    {
      pair = fronts[q].first == fronts[q - 1].first ? q : pair;
    }
    if (pair == fronts.size())
    {
      continue;
    }
    ++result.ThresholdsShowing;
    result.Found = true;
    result.Fraction = double(k) / options.Thresholds; // the last one found is the lowest
    const Index roots[2] = { fronts[pair - 1].second, fronts[pair].second };
    for (int r = 0; r < 2; ++r)
    {
      double sum[3] = { 0, 0, 0 };
      for (std::size_t q = first; q < added; ++q)
      {
        if (front.find(order[q]) == roots[r])
        {
          const float* p = graph.internalPoint(order[q]);
          for (int c = 0; c < 3; ++c)
          {
            sum[c] += p[c];
          }
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        result.Fronts[r][c] = sum[c] / double(frontSize[roots[r]]);
      }
    }
  }
  return result;
}
} // namespace surfelkit
