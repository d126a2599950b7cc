// SPDX-License-Identifier: BSD-3-Clause
#include "geodesics/SurfelDenoising.h"

#include "common/Parallel.h"
#include "geodesics/MlsSurface.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace surfelkit
{
namespace
{
Eigen::Vector3d centre(const SurfelView& s, std::size_t i)
{
  return Eigen::Vector3d(s.points[3 * i], s.points[3 * i + 1], s.points[3 * i + 2]);
}
} // namespace

double estimateNoiseLevel(const SurfelView& surfels, std::size_t samples)
{
  if (surfels.count == 0 || samples == 0)
  {
    return 0.0;
  }
  const MlsSurface mls(surfels); // validates the arrays
  const std::size_t n = std::min(samples, surfels.count);
  std::vector<double> residual(n, 0.0);
  parallelChunks(
    n,
    [&](std::size_t begin, std::size_t end, unsigned) {
      for (std::size_t k = begin; k < end; ++k)
      {
        // Even stride over the ids: deterministic, and spread over the whole set.
        const std::size_t i = k * surfels.count / n;
        const Eigen::Vector3d c = centre(surfels, i);
        Eigen::Vector3d p;
        residual[k] = mls.project(c, p) ? (p - c).norm() : 0.0;
      }
    },
    256);
  std::nth_element(residual.begin(), residual.begin() + n / 2, residual.end());
  const double r = meanRadius(surfels);
  return r > 0 ? residual[n / 2] / r : 0.0;
}

double noiseAveragingBandwidth(double level)
{
  return std::max(2.0, 9.0 * std::sqrt(std::max(0.0, level)));
}
} // namespace surfelkit
