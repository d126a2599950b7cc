// SPDX-License-Identifier: BSD-3-Clause
#include "geodesics/MlsSurface.h"

#include "common/Error.h"
#include "common/Validate.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace surfelkit
{
namespace
{
const SurfelView& validated(const SurfelView& surfels)
{
  requirePoints(surfels, "MLS surface");
  requireNormals(surfels, "MLS surface");
  requireRadii(surfels, "MLS surface");
  return surfels;
}
} // namespace

MlsSurface::MlsSurface(const SurfelView& surfels, const MlsOptions& options)
  : Surfels(validated(surfels))
  , Options(options)
  , Tree(surfels.points, surfels.count)
{
  if (!(Options.BandwidthFactor > 0) || !std::isfinite(Options.BandwidthFactor))
  {
    throw Error("MLS surface: the bandwidth factor must be positive and finite.");
  }
  double sum = 0;
  for (std::size_t i = 0; i < Surfels.count; ++i)
  {
    sum += Surfels.radii[i];
  }
  Bandwidth = Options.BandwidthFactor * sum / static_cast<double>(Surfels.count);
}

bool MlsSurface::project(const Eigen::Vector3d& q0, Eigen::Vector3d& projected, Eigen::Vector3d* normal) const
{
  // The candidates within 3 h + margin of a gather centre are collected once into a
  // thread_local buffer (it only grows, so a projection allocates nothing in steady
  // state) and reused by the following iterations while q stays within margin of that
  // centre: the steps after the first are tiny, so one kd-tree query serves all of them.
  // Each iteration still keeps exactly the surfels within 3 h of the current q.
  // Offsets are taken relative to q, in double, so the float storage costs no precision.
  struct Candidate
  {
    Eigen::Vector3d Offset; // p_i - centre
    Eigen::Vector3d Normal;
  };
  thread_local std::vector<Candidate> candidates;

  const double h = Bandwidth;
  const double invH2 = 1.0 / (h * h);
  const double cutoff2 = 9.0 * h * h;
  const double margin = 0.5 * h;
  const float gatherRadius = static_cast<float>(3.0 * h + margin);
  const double stepTolerance = Options.Tolerance * h;
  const int maxIterations = Options.MaxIterations > 0 ? Options.MaxIterations : 1;
  const float* points = Surfels.points;
  const float* normals = Surfels.normals;

  Eigen::Vector3d q = q0;
  Eigen::Vector3d centre = q0;
  bool gathered = false;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  bool supported = false;
  for (int iteration = 0; iteration < maxIterations; ++iteration)
  {
    if (!gathered || (q - centre).squaredNorm() > margin * margin)
    {
      centre = q;
      const float qf[3] = { static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()) };
      candidates.clear();
      Tree.forEachWithin(qf, gatherRadius, [&](std::uint32_t i, float) {
        const float* p = points + 3 * std::size_t(i);
        const float* ni = normals + 3 * std::size_t(i);
        candidates.push_back({ Eigen::Vector3d(double(p[0]) - centre.x(), double(p[1]) - centre.y(),
                                 double(p[2]) - centre.z()),
          Eigen::Vector3d(ni[0], ni[1], ni[2]) });
      });
      gathered = true;
    }
    double weightSum = 0;
    Eigen::Vector3d offsetSum = Eigen::Vector3d::Zero(); // sum w (p_i - q)
    Eigen::Vector3d normalSum = Eigen::Vector3d::Zero(); // sum w n_i
    double bestWeight = -1;
    const Candidate* best = nullptr;
    const Eigen::Vector3d shift = q - centre;
    for (const Candidate& c : candidates)
    {
      const Eigen::Vector3d d = c.Offset - shift; // p_i - q
      const double d2 = d.squaredNorm();
      if (d2 > cutoff2)
      {
        continue;
      }
      const double w = std::exp(-d2 * invH2);
      weightSum += w;
      offsetSum += w * d;
      normalSum += w * c.Normal;
      if (w > bestWeight)
      {
        bestWeight = w;
        best = &c;
      }
    }
    // Weights are at least exp(-9) inside 3 h, so weightSum > 0 whenever a surfel is in.
    if (!(weightSum > 0))
    {
      if (!supported)
      {
        return false; // q0 itself has no support: projected is left untouched
      }
      break; // stepped out of support: keep the last supported point
    }
    const Eigen::Vector3d& nearestNormal = best->Normal;
    const double length = normalSum.norm();
    // Opposite normals that cancel (two sheets seen from both sides): fall back to the
    // closest surfel's normal.
    Eigen::Vector3d nn = length > 0 ? Eigen::Vector3d(normalSum / length) : nearestNormal.normalized();
    // The sum already has the surfels' orientation unless the neighbourhood straddles two
    // sheets of opposite orientation; then follow the closest surfel.
    if (nn.dot(nearestNormal) < 0)
    {
      nn = -nn;
    }
    n = nn;
    supported = true;
    // q <- q - ((q - a) . n) n with a = q + offsetSum / weightSum.
    const double step = -offsetSum.dot(n) / weightSum;
    q -= step * n;
    if (std::abs(step) <= stepTolerance)
    {
      break;
    }
  }
  projected = q;
  if (normal)
  {
    *normal = n;
  }
  return true;
}
} // namespace surfelkit
