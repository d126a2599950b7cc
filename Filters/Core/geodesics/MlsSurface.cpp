// SPDX-License-Identifier: BSD-3-Clause
#include "geodesics/MlsSurface.h"

#include "common/Error.h"
#include "common/Parallel.h"
#include "common/Validate.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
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

// Why cells and a second tree. A displaced surfel lies anywhere within MaxShift of its
// input centre, so a gather through the input's tree must search MaxShift wider (8
// noise levels: 2.3x the surfels on the noisy spheres) and look every id up; done for
// every gather, that doubled the time of a path on the noisy 262,146-surfel sphere.
// Instead whole cells of the input are placed (those around a path's initial polyline
// at once, by placeNear, in parallel), and the kept placements get a tree of their own,
// searched at the gather radius. Cells a wandering path reaches later are placed in
// bursts; the tree is rebuilt once RebuildAfterGathers gathers have placed nothing, the
// wide search serving in between.
namespace
{
constexpr std::size_t RebuildAfterGathers = 256;
// A projection fits the surfels within CutoffReach h of q; a gather collects those
// within GatherReach h of its centre, so that it serves while q moves less than the
// difference.
constexpr double CutoffReach = 3.0, GatherReach = 3.5;
// Float rounding of the placements and of the query: searches reach this much farther.
constexpr double Slack = 1.0 + 1e-6;

// Cells are 1 / CellSpan of the reach (gather radius plus MaxShift) wide, and the
// (2 CellSpan + 1)^3 around a query's cell cover its reach. Thinner cells place fewer
// surfels outside it: with 2 instead of 1, the first path on the noisy 262,146-surfel
// sphere took 1.03 s instead of 1.15 s, three paths 2.82 s instead of 3.05 s.
constexpr std::int64_t CellSpan = 2;

// Cell coordinate along one axis, clamped so that with its neighbours +-CellSpan it
// packs into 21 bits. Clamping only merges the outer cells: points within a reach of
// each other stay within CellSpan cells.
constexpr std::int64_t CellLimit = std::int64_t(1) << 20;
std::int64_t cellCoordinate(double x, double cellSize)
{
  return std::int64_t(
    std::clamp(std::floor(x / cellSize), double(CellSpan - CellLimit), double(CellLimit - 1 - CellSpan)));
}

std::uint64_t cellKey(std::int64_t x, std::int64_t y, std::int64_t z)
{
  const auto bits = [](std::int64_t c) { return std::uint64_t(c + CellLimit); };
  return (bits(x) << 42) | (bits(y) << 21) | bits(z);
}
} // namespace

// Cells taken for placing (marked placed, so that none is taken twice) and their surfels.
struct MlsSurface::Pending
{
  std::vector<std::uint32_t> Cells, Around, Members; // Around: cells whose neighbourhood these complete
};

MlsSurface::MlsSurface(const SurfelView& surfels, const MlsOptions& options, SurfelMover mover, double maxShift)
  : MlsSurface(surfels, options)
{
  if (!mover || !(maxShift >= 0) || !std::isfinite(maxShift))
  {
    throw Error("MLS surface: a displaced surface needs a mover and a finite shift bound >= 0.");
  }
  Mover = std::move(mover);
  MaxShift = maxShift;
  CellSize = (GatherReach * Bandwidth + MaxShift) * Slack / double(CellSpan);
  std::unordered_map<std::uint64_t, std::uint32_t> cellOf; // packed cell coordinates -> cell
  SurfelCell.resize(surfels.count);
  for (std::size_t i = 0; i < surfels.count; ++i)
  {
    const float* p = surfels.points + 3 * i;
    const std::uint64_t key = cellKey(
      cellCoordinate(p[0], CellSize), cellCoordinate(p[1], CellSize), cellCoordinate(p[2], CellSize));
    SurfelCell[i] = cellOf.emplace(key, static_cast<std::uint32_t>(cellOf.size())).first->second;
  }
  CellOf = std::move(cellOf);
  CellStart.assign(CellOf.size() + 1, 0);
  for (const std::uint32_t c : SurfelCell)
  {
    ++CellStart[c + 1];
  }
  for (std::size_t c = 0; c < CellOf.size(); ++c)
  {
    CellStart[c + 1] += CellStart[c];
  }
  CellMembers.resize(surfels.count);
  std::vector<std::uint32_t> next(CellStart.begin(), CellStart.end() - 1);
  for (std::size_t i = 0; i < surfels.count; ++i)
  {
    CellMembers[next[SurfelCell[i]]++] = static_cast<std::uint32_t>(i);
  }
  CellPlaced.assign(CellOf.size(), 0);
  AroundPlaced.assign(CellOf.size(), 0);
  KeptIndex.assign(surfels.count, NotKept);
}

void MlsSurface::takeCell(std::uint32_t cell, Pending& pending) const
{
  if (!CellPlaced[cell])
  {
    CellPlaced[cell] = 1;
    pending.Cells.push_back(cell);
    pending.Members.insert(pending.Members.end(), CellMembers.begin() + CellStart[cell],
      CellMembers.begin() + CellStart[cell + 1]);
  }
}

void MlsSurface::takeAround(const Eigen::Vector3d& q, Pending& pending) const
{
  if (!q.allFinite())
  {
    return; // no cell to look at; the projection finds no support
  }
  const std::int64_t x = cellCoordinate(q.x(), CellSize), y = cellCoordinate(q.y(), CellSize),
                     z = cellCoordinate(q.z(), CellSize);
  // Most gathers fall in a cell whose neighbourhood is placed already: one lookup.
  const auto own = CellOf.find(cellKey(x, y, z));
  if (own != CellOf.end() && AroundPlaced[own->second])
  {
    return;
  }
  for (std::int64_t dx = x - CellSpan; dx <= x + CellSpan; ++dx)
  {
    for (std::int64_t dy = y - CellSpan; dy <= y + CellSpan; ++dy)
    {
      for (std::int64_t dz = z - CellSpan; dz <= z + CellSpan; ++dz)
      {
        const auto found = CellOf.find(cellKey(dx, dy, dz));
        if (found != CellOf.end())
        {
          takeCell(found->second, pending);
        }
      }
    }
  }
  if (own != CellOf.end())
  {
    pending.Around.push_back(own->second);
  }
}

bool MlsSurface::place(const Pending& pending) const
{
  if (pending.Cells.empty())
  {
    for (const std::uint32_t cell : pending.Around)
    {
      AroundPlaced[cell] = 1;
    }
    return false;
  }
  try
  {
    std::vector<Eigen::Vector3d> centre(pending.Members.size()), normal(pending.Members.size());
    std::vector<std::uint8_t> kept(pending.Members.size());
    parallelChunks(
      pending.Members.size(),
      [&](std::size_t begin, std::size_t end, unsigned) {
        for (std::size_t k = begin; k < end; ++k)
        {
          kept[k] = Mover(pending.Members[k], centre[k], normal[k]);
        }
      },
      64);
    const std::size_t keptCount = static_cast<std::size_t>(std::count(kept.begin(), kept.end(), 1));
    KeptPoints.reserve(KeptPoints.size() + 3 * keptCount);
    KeptNormals.reserve(KeptNormals.size() + 3 * keptCount);
    for (std::size_t k = 0; k < pending.Members.size(); ++k)
    {
      if (kept[k])
      {
        KeptIndex[pending.Members[k]] = static_cast<std::uint32_t>(KeptPoints.size() / 3);
        for (int a = 0; a < 3; ++a)
        {
          KeptPoints.push_back(static_cast<float>(centre[k][a]));
          KeptNormals.push_back(static_cast<float>(normal[k][a]));
        }
      }
    }
  }
  catch (...)
  {
    // Nothing was kept (the appends cannot throw once reserved): the cells are free again.
    for (const std::uint32_t cell : pending.Cells)
    {
      CellPlaced[cell] = 0;
    }
    throw;
  }
  for (const std::uint32_t cell : pending.Around)
  {
    AroundPlaced[cell] = 1;
  }
  return true;
}

void MlsSurface::rebuildKeptTree() const
{
  KeptTreeSize = KeptPoints.size() / 3;
  KeptTree = KeptTreeSize ? std::make_unique<KdTree>(KeptPoints.data(), KeptTreeSize) : nullptr;
}

void MlsSurface::placeNear(const std::vector<Eigen::Vector3d>& points) const
{
  if (!Mover)
  {
    return;
  }
  Pending pending;
  for (const Eigen::Vector3d& q : points)
  {
    takeAround(q, pending);
  }
  place(pending);
  if (KeptTreeSize != KeptPoints.size() / 3)
  {
    rebuildKeptTree();
  }
}

void MlsSurface::nearestSurfel(const Eigen::Vector3d& q, Eigen::Vector3d& centre, Eigen::Vector3d& normal) const
{
  const float qf[3] = { static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()) };
  std::vector<std::uint32_t> ids(1);
  std::vector<float> d2(1);
  std::size_t found = Tree.knn(qf, 1, ids.data(), d2.data());
  // Displaced: the placement of the nearest input surfel that is kept, searched among
  // 8, 64, ... nearest; it depends on q alone, not on what earlier queries placed.
  for (std::size_t k = 8; Mover && found > 0; k *= 8)
  {
    k = std::min(k, Surfels.count);
    ids.resize(k);
    d2.resize(k);
    found = Tree.knn(qf, k, ids.data(), d2.data());
    Pending pending;
    for (std::size_t j = 0; j < found; ++j)
    {
      takeCell(SurfelCell[ids[j]], pending);
    }
    place(pending);
    for (std::size_t j = 0; j < found; ++j)
    {
      if (KeptIndex[ids[j]] != NotKept)
      {
        const float* p = KeptPoints.data() + 3 * std::size_t(KeptIndex[ids[j]]);
        const float* n = KeptNormals.data() + 3 * std::size_t(KeptIndex[ids[j]]);
        centre = Eigen::Vector3d(p[0], p[1], p[2]);
        normal = Eigen::Vector3d(n[0], n[1], n[2]).normalized();
        return;
      }
    }
    if (k == Surfels.count)
    {
      break; // none is kept: the input's nearest stands in
    }
  }
  const float* p = Surfels.points + 3 * std::size_t(ids[0]);
  const float* n = Surfels.normals + 3 * std::size_t(ids[0]);
  centre = Eigen::Vector3d(p[0], p[1], p[2]);
  normal = Eigen::Vector3d(n[0], n[1], n[2]).normalized();
}

// Out of project(), whose fitting loop is the hot one: inlined there, the gather made
// paths on the noisy level-7 sphere 3 % slower.
void MlsSurface::gather(const Eigen::Vector3d& centre, double gatherRadius, std::vector<Candidate>& candidates) const
{
  // A displaced surfel lies within MaxShift of its input centre, where the tree has it.
  const float searchRadius = static_cast<float>((gatherRadius + MaxShift) * Slack);
  const float qf[3] = { static_cast<float>(centre.x()), static_cast<float>(centre.y()), static_cast<float>(centre.z()) };
  // Surfel k of float arrays, relative to centre.
  const auto candidateOf = [&centre](const float* points, const float* normals, std::size_t k) {
    const float* p = points + 3 * k;
    const float* n = normals + 3 * k;
    return Candidate{ Eigen::Vector3d(double(p[0]) - centre.x(), double(p[1]) - centre.y(), double(p[2]) - centre.z()),
      Eigen::Vector3d(n[0], n[1], n[2]).normalized() };
  };
  candidates.clear();
  if (!Mover)
  {
    Tree.forEachWithin(qf, searchRadius,
      [&](std::uint32_t i, float) { candidates.push_back(candidateOf(Surfels.points, Surfels.normals, i)); });
  }
  else
  {
    // Placing runs projections on the mover's surface, which fill this thread's
    // candidates: they are collected after it.
    Pending pending;
    takeAround(centre, pending);
    GathersSincePlacement = place(pending) ? 0 : GathersSincePlacement + 1;
    candidates.clear();
    const std::size_t keptCount = KeptPoints.size() / 3;
    if (KeptTreeSize != keptCount && GathersSincePlacement >= RebuildAfterGathers)
    {
      rebuildKeptTree();
    }
    const double gather2 = gatherRadius * gatherRadius;
    const float* keptPoints = KeptPoints.data();
    const float* keptNormals = KeptNormals.data();
    auto add = [&](std::uint32_t k) {
      const Candidate c = candidateOf(keptPoints, keptNormals, k);
      if (c.Offset.squaredNorm() <= gather2)
      {
        candidates.push_back(c);
      }
    };
    if (KeptTreeSize == keptCount && KeptTree)
    {
      // A little wider in float: the test in double decides.
      KeptTree->forEachWithin(qf, static_cast<float>(gatherRadius * Slack), [&](std::uint32_t k, float) { add(k); });
    }
    else if (keptCount > 0)
    {
      const std::uint32_t* keptIndex = KeptIndex.data();
      Tree.forEachWithin(qf, searchRadius, [&](std::uint32_t i, float) {
        if (keptIndex[i] != NotKept)
        {
          add(keptIndex[i]);
        }
      });
    }
  }
}

bool MlsSurface::project(
  const Eigen::Vector3d& q0, Eigen::Vector3d& projected, Eigen::Vector3d* normal, Neighbourhood* keep) const
{
  // The candidates within 3 h + margin of a gather centre are collected once into a
  // buffer (the caller's Neighbourhood, else a thread_local one; either only grows, so
  // a projection allocates nothing in steady state) and reused by the following
  // iterations, and with keep by the following projections, while q stays within margin
  // of that centre: the steps after the first are tiny, so one kd-tree query serves
  // all of them.
  // Each iteration still keeps exactly the surfels within 3 h of the current q.
  // Offsets are taken relative to q, in double, so the float storage costs no precision.
  thread_local std::vector<Candidate> own;
  std::vector<Candidate>& candidates = keep ? keep->Candidates : own;

  const double h = Bandwidth;
  const double invH2 = 1.0 / (h * h);
  const double cutoff2 = CutoffReach * CutoffReach * h * h;
  const double margin = (GatherReach - CutoffReach) * h;
  const double gatherRadius = GatherReach * h;
  const double stepTolerance = Options.Tolerance * h;
  const int maxIterations = Options.MaxIterations > 0 ? Options.MaxIterations : 1;

  Eigen::Vector3d q = q0;
  Eigen::Vector3d centre = keep ? keep->Centre : q0;
  bool gathered = keep != nullptr; // a kept neighbourhood stands until q leaves it
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  bool supported = false;
  for (int iteration = 0; iteration < maxIterations; ++iteration)
  {
    if (!gathered || !((q - centre).squaredNorm() <= margin * margin))
    {
      centre = q;
      gather(centre, gatherRadius, candidates);
      gathered = true;
      if (keep)
      {
        keep->Centre = centre;
      }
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
