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

// Median distance of an even subsample of the surfel centres to their projections onto
// mls, over the mean radius (0 for an unsupported centre).
double medianShift(const SurfelView& surfels, const MlsSurface& mls, std::size_t samples)
{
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
} // namespace

double estimateNoiseLevel(const SurfelView& surfels, std::size_t samples)
{
  if (surfels.count == 0 || samples == 0)
  {
    return 0.0;
  }
  const MlsSurface mls(surfels); // validates the arrays
  return medianShift(surfels, mls, samples);
}

double averagingShiftLimit(const SurfelView& surfels, const MlsSurface& averaging, double level, std::size_t samples)
{
  if (surfels.count == 0 || samples == 0 || !(level > 0))
  {
    return 0.0;
  }
  const bool noiseLike = medianShift(surfels, averaging, samples) <= 1.5 * level;
  return (noiseLike ? 8.0 : 3.0) * level * meanRadius(surfels);
}

double noiseAveragingBandwidth(double level)
{
  return std::max(2.0, 9.0 * std::sqrt(std::max(0.0, level)));
}

bool averagedSurfel(const MlsSurface& averaging, const Eigen::Vector3d& c, double maxShift, Eigen::Vector3d& moved,
  Eigen::Vector3d& normal)
{
  Eigen::Vector3d p, n;
  if (!averaging.project(c, p, &n) || !((p - c).norm() <= maxShift))
  {
    return false;
  }
  moved = p;
  normal = n;
  return true;
}
} // namespace surfelkit
