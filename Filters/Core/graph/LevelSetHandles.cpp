// SPDX-License-Identifier: BSD-3-Clause
#include "graph/LevelSetHandles.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace surfelkit
{
namespace
{
using Index = SurfelGraph::Index;

// Union-find over internal ids, reset per threshold without reallocating.
class Partition
{
public:
  explicit Partition(std::size_t n) : Parent(n) {}
  void reset() { std::iota(Parent.begin(), Parent.end(), Index(0)); }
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
  const std::size_t n = graph.vertexCount();
  std::vector<double> d(n);
  double largest = 0, edgeSum = 0;
  std::size_t halfEdges = 0;
  for (Index v = 0; v < n; ++v)
  {
    d[v] = distances[graph.inputId(v)];
    if (std::isfinite(d[v]))
    {
      largest = std::max(largest, d[v]);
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
  const double band = options.BandEdges * edgeSum / double(halfEdges);
  Partition piece(n), front(n);
  std::vector<std::size_t> frontSize(n);
  std::vector<Index> frontOfPiece(n);       // first large front seen in a piece (root), or n
  std::vector<Index> secondFront(n);
  for (int k = 1; k < options.Thresholds; ++k)
  {
    const double t = largest * k / options.Thresholds;
    piece.reset();
    front.reset();
    for (Index v = 0; v < n; ++v)
    {
      if (!(d[v] > t) || !std::isfinite(d[v]))
      {
        continue;
      }
      const bool inBand = d[v] <= t + band;
      for (const Index* w = graph.neighborsBegin(v); w != graph.neighborsEnd(v); ++w)
      {
        if (d[*w] > t && std::isfinite(d[*w]))
        {
          piece.join(v, *w);
          if (inBand && d[*w] <= t + band)
          {
            front.join(v, *w);
          }
        }
      }
    }
    std::fill(frontSize.begin(), frontSize.end(), 0);
    for (Index v = 0; v < n; ++v)
    {
      frontSize[front.find(v)] += d[v] > t && d[v] <= t + band;
    }
    std::fill(frontOfPiece.begin(), frontOfPiece.end(), Index(n));
    bool found = false;
    Index first = 0, second = 0;
    for (Index f = 0; f < n && !found; ++f)
    {
      if (frontSize[f] < options.MinFrontSize || front.find(f) != f)
      {
        continue;
      }
      const Index p = piece.find(f);
      if (frontOfPiece[p] == n)
      {
        frontOfPiece[p] = f;
      }
      else
      {
        found = true;
        first = frontOfPiece[p];
        second = f;
      }
    }
    if (!found)
    {
      continue;
    }
    ++result.ThresholdsShowing;
    if (result.Found)
    {
      continue;
    }
    result.Found = true;
    result.Fraction = double(k) / options.Thresholds;
    const Index roots[2] = { first, second };
    for (int r = 0; r < 2; ++r)
    {
      double sum[3] = { 0, 0, 0 };
      std::size_t count = 0;
      for (Index v = 0; v < n; ++v)
      {
        if (d[v] > t && d[v] <= t + band && front.find(v) == roots[r])
        {
          const float* p = graph.internalPoint(v);
          for (int c = 0; c < 3; ++c)
          {
            sum[c] += p[c];
          }
          ++count;
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        result.Fronts[r][c] = sum[c] / double(count);
      }
    }
  }
  return result;
}
} // namespace surfelkit
