// SPDX-License-Identifier: BSD-3-Clause
#include "retrieval/GdmDissimilarity.h"

#include "common/Error.h"
#include "retrieval/Assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace surfelkit
{
namespace
{
// 100 equally spaced scales and s = 1 itself, which they miss (the nearest is 1.0034):
// without it a shape's Scale Search dissimilarity to itself was not 0 (blobby: 1.77 at
// the defaults, 12 % of its distance to an ellipsoid).
constexpr int SpacedScales = 100, ScaleCount = SpacedScales + 1;
constexpr double SmallestScale = 2.0 / 3.0, LargestScale = 1.5;
constexpr double SampledRange = 3.0; // x in [0, 3] mean distances

void requireComparable(const GdmDescriptor& a, const GdmDescriptor& b)
{
  requireValidDescriptor(a, "GDM Dissimilarity (first descriptor)");
  requireValidDescriptor(b, "GDM Dissimilarity (second descriptor)");
  if (a.ReferenceCount != b.ReferenceCount || a.BinCount != b.BinCount || a.HistogramRange != b.HistogramRange)
  {
    throw Error("GDM Dissimilarity: the descriptors are not comparable: M x B = " + std::to_string(a.ReferenceCount) +
      " x " + std::to_string(a.BinCount) + " (range " + std::to_string(a.HistogramRange) + ") against " +
      std::to_string(b.ReferenceCount) + " x " + std::to_string(b.BinCount) + " (range " +
      std::to_string(b.HistogramRange) + "); compute both with the same ReferenceCount, BinCount and HistogramRange.");
  }
}

// A row histogram as a piecewise-linear density over x (in mean distances), through the
// bin centres, zero beyond the last one.
struct Density
{
  const float* Bins;
  int Count;
  double Width;
  double operator()(double x) const
  {
    const double at = x / Width - 0.5; // position in bin-centre units
    if (at <= 0)
    {
      return x < 0 ? 0.0 : Bins[0] / Width;
    }
    const int k = static_cast<int>(at);
    if (k >= Count - 1)
    {
      return 0.0;
    }
    const double t = at - k;
    return ((1 - t) * Bins[k] + t * Bins[k + 1]) / Width;
  }
  double mean() const
  {
    double m = 0;
    for (int k = 0; k < Count; ++k)
    {
      m += Bins[k] * (k + 0.5) * Width;
    }
    return m;
  }
};

// Samples of the mean-normalised densities: g(t) = mu f(mu t) at the grid points, once per
// row (first descriptor) and once per row and scale s as s g(s t) (second descriptor).
std::vector<float> sampleRows(const GdmDescriptor& d, const std::vector<double>& scales, int samples)
{
  const double width = d.HistogramRange / d.BinCount, step = SampledRange / samples;
  std::vector<float> out(std::size_t(d.ReferenceCount) * scales.size() * samples);
  float* o = out.data();
  for (int i = 0; i < d.ReferenceCount; ++i)
  {
    const Density f{ d.row(i), d.BinCount, width };
    const double mu = std::max(f.mean(), 1e-12);
    for (double s : scales)
    {
      for (int g = 0; g < samples; ++g)
      {
        const double t = (g + 0.5) * step;
        *o++ = static_cast<float>(s * mu * f(mu * s * t));
      }
    }
  }
  return out;
}

// Eq. 4.24 in float, 8 bins at a time in independent lanes (the compiler turns them into
// SIMD; a single running sum could not be reordered). The M x M costs of one pair are
// most of its matching time, and a query ranks a whole database. Agrees with
// chiSquareDistance to float rounding.
double chiSquareLanes(const float* a, const float* b, int bins)
{
  float lanes[8] = {};
  int k = 0;
  for (; k + 8 <= bins; k += 8)
  {
    for (int l = 0; l < 8; ++l)
    {
      // Empty bin pairs have diff = 0: dividing by the smallest normal float instead of
      // skipping them keeps the loop free of branches.
      const float total = std::max(a[k + l] + b[k + l], std::numeric_limits<float>::min());
      const float diff = a[k + l] - b[k + l];
      lanes[l] += diff * diff / total;
    }
  }
  float sum = 0;
  for (float lane : lanes)
  {
    sum += lane;
  }
  for (; k < bins; ++k)
  {
    const float total = a[k] + b[k], diff = a[k] - b[k];
    sum += total > 0.f ? diff * diff / total : 0.f;
  }
  return 0.5 * double(sum);
}
} // namespace

double chiSquareDistance(const float* a, const float* b, int bins)
{
  double sum = 0;
  for (int k = 0; k < bins; ++k)
  {
    const double total = double(a[k]) + b[k];
    if (total > 0)
    {
      const double diff = double(a[k]) - b[k];
      sum += diff * diff / total;
    }
  }
  return 0.5 * sum;
}

std::vector<double> histogramCostMatrix(const GdmDescriptor& a, const GdmDescriptor& b, HistogramDistance distance)
{
  requireComparable(a, b);
  const int m = a.ReferenceCount, bins = a.BinCount;
  std::vector<double> cost(std::size_t(m) * m);
  if (distance == HistogramDistance::ChiSquare)
  {
    for (int i = 0; i < m; ++i)
    {
      for (int j = 0; j < m; ++j)
      {
        cost[std::size_t(i) * m + j] = chiSquareLanes(a.row(i), b.row(j), bins);
      }
    }
    return cost;
  }
  const int samples = 2 * bins;
  std::vector<double> scales(ScaleCount, 1.0);
  for (int k = 0; k < SpacedScales; ++k)
  {
    scales[k] = SmallestScale + (LargestScale - SmallestScale) * k / (SpacedScales - 1);
  }
  const std::vector<float> fa = sampleRows(a, { 1.0 }, samples);
  const std::vector<float> fb = sampleRows(b, scales, samples);
  const double step = SampledRange / samples;
  for (int i = 0; i < m; ++i)
  {
    const float* x = fa.data() + std::size_t(i) * samples;
    for (int j = 0; j < m; ++j)
    {
      float best = std::numeric_limits<float>::infinity();
      const float* y = fb.data() + std::size_t(j) * ScaleCount * samples;
      for (int s = 0; s < ScaleCount; ++s, y += samples)
      {
        float l1 = 0;
        for (int g = 0; g < samples; ++g)
        {
          l1 += std::abs(x[g] - y[g]);
        }
        best = std::min(best, l1);
      }
      cost[std::size_t(i) * m + j] = best * step;
    }
  }
  return cost;
}

GdmMatch matchGdmDescriptors(const GdmDescriptor& a, const GdmDescriptor& b, HistogramDistance distance)
{
  const std::vector<double> cost = histogramCostMatrix(a, b, distance);
  const int m = a.ReferenceCount;
  const Assignment assignment = solveAssignment(cost, m);
  GdmMatch match;
  match.SourceRowOf = assignment.ColumnOfRow;
  match.Costs.resize(m);
  for (int i = 0; i < m; ++i)
  {
    match.Costs[i] = cost[std::size_t(i) * m + match.SourceRowOf[i]];
  }
  match.Dissimilarity = assignment.Cost;
  return match;
}
} // namespace surfelkit
