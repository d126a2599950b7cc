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
  Bandwidth = Options.BandwidthFactor * meanRadius(Surfels);
}

void MlsSurface::nearestSurfel(const Eigen::Vector3d& q, Eigen::Vector3d& centre, Eigen::Vector3d& normal) const
{
  const float qf[3] = { static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()) };
  std::uint32_t id = 0;
  float d2 = 0;
  Tree.knn(qf, 1, &id, &d2);
  const float* p = Surfels.points + 3 * std::size_t(id);
  const float* n = Surfels.normals + 3 * std::size_t(id);
  centre = Eigen::Vector3d(p[0], p[1], p[2]);
  normal = Eigen::Vector3d(n[0], n[1], n[2]).normalized();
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
          Eigen::Vector3d(ni[0], ni[1], ni[2]).normalized() });
      });
      gathered = true;
    }
    // Weighted moments of the neighbours in a frame centred at q.
    double weightSum = 0, squareSum = 0, crossSum = 0;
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
      squareSum += w * d2;
      crossSum += w * d.dot(c.Normal);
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
    // Algebraic sphere s(x) = u0 + u.x + u4 |x|^2 fitted to the weighted points and
    // normals (Guennebaud and Gross' APSS): a plane fit (the weighted-average operator)
    // shrinks curved surfaces by about h^2 k / 2, a sphere fit follows them.
    const Eigen::Vector3d P = offsetSum / weightSum, N = normalSum / weightSum;
    const double pp = squareSum / weightSum, pn = crossSum / weightSum;
    const double spread = pp - P.squaredNorm();
    const double u4 =
      Options.Fit == MlsFit::Sphere && spread > 1e-12 * h * h ? 0.5 * (pn - P.dot(N)) / spread : 0.0;
    const Eigen::Vector3d u = N - 2.0 * u4 * P;
    const double u0 = -u.dot(P) - u4 * pp;
    Eigen::Vector3d x; // the projection of q (the frame's origin)
    const double uu = u.squaredNorm();
    const Eigen::Vector3d centreOfSphere = -u / (2.0 * u4);
    const double radius2 = u4 != 0.0 ? centreOfSphere.squaredNorm() - u0 / u4 : -1.0;
    if (std::abs(u4) * h < 1e-9 || radius2 <= 0 || !(uu > 0))
    {
      if (!(uu > 0))
      {
        break;
      }
      x = -u0 / uu * u; // planar fit
    }
    else
    {
      const double distance = centreOfSphere.norm();
      x = centreOfSphere * (1.0 - std::sqrt(radius2) / distance);
    }
    Eigen::Vector3d nn = u + 2.0 * u4 * x;
    const double length = nn.norm();
    nn = length > 0 ? Eigen::Vector3d(nn / length) : best->Normal;
    // Orientation from the closest surfel (the fit's gradient sign is arbitrary).
    if (nn.dot(best->Normal) < 0)
    {
      nn = -nn;
    }
    n = nn;
    supported = true;
    q += x;
    if (x.norm() <= stepTolerance)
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
