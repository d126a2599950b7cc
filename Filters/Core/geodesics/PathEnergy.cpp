// SPDX-License-Identifier: BSD-3-Clause
#include "geodesics/PathEnergy.h"

#include "common/Parallel.h"
#include "geodesics/SurfelDenoising.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <thread>

namespace surfelkit
{
using Vec3 = Eigen::Vector3d;

DiskDistance::DiskDistance(const SurfelView& s, double refresh, const MlsSurface* averaging, bool curved, double maxShift)
  : Tree(s.points, s.count)
  , Averaging(averaging)
  , MaxShift(maxShift)
  , Curved(curved && !averaging)
  , Refresh2(refresh * refresh)
{
  All.resize(s.count);
  Ready.reset(new std::atomic<std::uint8_t>[s.count]);
  for (std::size_t i = 0; i < s.count; ++i)
  {
    Ready[i].store(averaging || Curved ? Raw : Done, std::memory_order_relaxed);
  }
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.count; ++i)
  {
    All[i].Centre = Vec3(s.points[3 * i], s.points[3 * i + 1], s.points[3 * i + 2]);
    All[i].Normal = Vec3(s.normals[3 * i], s.normals[3 * i + 1], s.normals[3 * i + 2]).normalized();
    All[i].Radius = s.radii[i];
    MaxRadius = std::max(MaxRadius, All[i].Radius);
    smallest = std::min(smallest, All[i].Radius);
  }
  // Fewer disks than a cache holds are all candidates whatever their radii.
  WideRadii = s.count >= CandidateCache::Size && MaxRadius > WideRadiusRatio * smallest;
  if (WideRadii)
  {
    std::vector<float> radii(s.radii, s.radii + s.count);
    std::nth_element(radii.begin(), radii.begin() + std::ptrdiff_t(0.99 * double(s.count - 1)), radii.end());
    SplitRadius = radii[std::size_t(0.99 * double(s.count - 1))];
    for (std::size_t i = 0; i < s.count; ++i)
    {
      if (All[i].Radius > SplitRadius)
      {
        LargePoints.insert(LargePoints.end(), s.points + 3 * i, s.points + 3 * i + 3);
        LargeIds.push_back(static_cast<std::uint32_t>(i));
      }
    }
    if (!LargeIds.empty())
    {
      LargeTree = std::make_unique<KdTree>(LargePoints.data(), LargeIds.size());
    }
  }
}

const Disk& DiskDistance::disk(std::uint32_t i) const
{
  Disk& d = All[i];
  std::atomic<std::uint8_t>& state = Ready[i];
  if (state.load(std::memory_order_acquire) == Done)
  {
    return d;
  }
  // Set up by the first thread to need it; others wait (it takes microseconds). Curving
  // a disk reads its neighbours' centres and normals, which nothing writes: only
  // averaging moves them, and averaged disks are not curved.
  std::uint8_t expected = Raw;
  if (!state.compare_exchange_strong(expected, Busy, std::memory_order_acquire))
  {
    while (state.load(std::memory_order_acquire) != Done)
    {
      if (state.load(std::memory_order_relaxed) == Raw)
      {
        return disk(i); // the thread setting it up failed and gave it back
      }
      std::this_thread::yield();
    }
    return d;
  }
  try
  {
    if (Averaging)
    {
      averagedSurfel(*Averaging, d.Centre, MaxShift, d.Centre, d.Normal);
    }
    if (Curved)
    {
      const float query[3] = { float(d.Centre.x()), float(d.Centre.y()), float(d.Centre.z()) };
      std::uint32_t ids[CandidateCache::Size + 1];
      float d2[CandidateCache::Size + 1];
      const std::size_t found = Tree.knn(query, CandidateCache::Size + 1, ids, d2);
      // Shape operator S (2 x 2, symmetric, in a tangent frame) by least squares from
      // dn = S dc over the neighbours' tangential offsets; a sphere with outward normals
      // gives S = I / radius.
      const Vec3 e1 = d.Normal.unitOrthogonal(), e2 = d.Normal.cross(e1);
      Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
      Vec3 atb = Vec3::Zero();
      for (std::size_t k = 0; k < found; ++k)
      {
        if (ids[k] == i)
        {
          continue;
        }
        // The neighbours' raw normals and centres (All[j] may not be set up yet).
        const Disk& other = All[ids[k]];
        const Vec3 dc = other.Centre - d.Centre, dn = other.Normal - d.Normal;
        const Vec3 row1(dc.dot(e1), dc.dot(e2), 0.0), row2(0.0, dc.dot(e1), dc.dot(e2));
        ata += row1 * row1.transpose() + row2 * row2.transpose();
        atb += row1 * dn.dot(e1) + row2 * dn.dot(e2);
      }
      double bend = 0;
      if (ata.determinant() > 1e-12 * std::pow(ata.trace(), 3))
      {
        const Vec3 x = ata.ldlt().solve(atb);
        const double mean = 0.5 * (x[0] + x[2]);
        const double half = std::sqrt(0.25 * (x[0] - x[2]) * (x[0] - x[2]) + x[1] * x[1]);
        const double k1 = mean - half, k2 = mean + half;
        // The isotropic bend that stays on the outer side of the surface in every
        // direction: the smaller principal curvature where both bend the same way, none
        // at saddles (a cylinder keeps flat disks; a sphere gets its own curvature).
        bend = k1 > 0 ? k1 : k2 < 0 ? k2 : 0.0;
      }
      const double limit = 0.5 / d.Radius;
      d.Curvature = std::clamp(bend, -limit, limit);
      const double angle = d.Radius / (1.0 / std::abs(d.Curvature)); // as closestOnDisk had it: the same bits
      d.CapCos = std::cos(angle);
      d.CapSin = std::sin(angle);
      d.CapDepth = d.Curvature != 0 ? (1.0 - d.CapCos) / std::abs(d.Curvature) : 0.0;
    }
  }
  catch (...)
  {
    state.store(Raw, std::memory_order_release);
    throw;
  }
  state.store(Done, std::memory_order_release);
  return d;
}

namespace
{
// The closest point of a disk (flat or a spherical cap) to q. Flat: c + u min(1, r / |u|)
// with u the in-plane part of q - c. Cap of sphere centre o and radius R: the point of the
// sphere in q's direction from o, or the rim point in the same meridian plane when that
// direction lies beyond the cap's angle r / R (the distance to the sphere's points grows
// with their angle from q's direction, so the rim point is the closest of the cap).
Vec3 closestOnDisk(const Disk& disk, const Vec3& q)
{
  const Vec3 w = q - disk.Centre;
  const double h = w.dot(disk.Normal);
  if (std::abs(disk.Curvature) * disk.Radius < 1e-9)
  {
    Vec3 u = w - h * disk.Normal;
    const double rho2 = u.squaredNorm();
    if (rho2 > disk.Radius * disk.Radius)
    {
      u *= disk.Radius / std::sqrt(rho2);
    }
    return disk.Centre + u;
  }
  const double R = 1.0 / std::abs(disk.Curvature);
  const Vec3 axis = disk.Curvature > 0 ? disk.Normal : Vec3(-disk.Normal); // from o to the centre
  const Vec3 v = w + R * axis;                                            // q - o
  const double length = v.norm();
  if (!(length > 0))
  {
    return disk.Centre;
  }
  const Vec3 e = v / length;
  const double cosine = e.dot(axis);
  if (cosine >= disk.CapCos)
  {
    return disk.Centre - R * axis + R * e;
  }
  Vec3 t = e - cosine * axis;
  const double tn = t.norm();
  if (!(tn > 0))
  {
    t = axis.unitOrthogonal(); // q straight behind the cap: every rim point is as close
  }
  else
  {
    t /= tn;
  }
  return disk.Centre - R * axis + R * (disk.CapCos * axis + disk.CapSin * t);
}
} // namespace

double DiskDistance::squared(const Vec3& q, Vec3* gradient, Vec3* normal, CandidateCache& cache) const
{
  CandidateCache::Candidates* set = &cache.Sets[cache.Current];
  if ((q - set->Anchor).squaredNorm() > Refresh2)
  {
    // The other set, where it was found near q; else it is found anew there.
    cache.Current = 1 - cache.Current;
    set = &cache.Sets[cache.Current];
  }
  if ((q - set->Anchor).squaredNorm() > Refresh2)
  {
    const float query[3] = { float(q.x()), float(q.y()), float(q.z()) };
    // With wide radii the search below needs an upper bound on the distance to the
    // nearest disk: the nearest of the disks kept for the last two places q was near,
    // where it was near (within two refresh distances: a far trial step would widen
    // the search by its length), else of the 8 nearest centres' disks (a kd-tree
    // query that was a sixth of the time of a path on bunny00 surfelized to 133 K).
    double nearest = std::numeric_limits<double>::infinity();
    for (const CandidateCache::Candidates& kept : cache.Sets)
    {
      if (!WideRadii || (q - kept.Anchor).squaredNorm() > 4.0 * Refresh2)
      {
        continue;
      }
      for (std::size_t k = 0; k < kept.Count; ++k)
      {
        nearest = std::min(nearest, (q - closestOnDisk(kept.Disks[k], q)).norm());
      }
    }
    std::uint32_t ids[CandidateCache::Size];
    float d2[CandidateCache::Size];
    std::size_t found = 0;
    if (!WideRadii || !(nearest < std::numeric_limits<double>::infinity()))
    {
      found = Tree.knn(query, CandidateCache::Size, ids, d2);
      for (std::size_t k = 0; k < found; ++k)
      {
        set->Disks[k] = disk(ids[k]);
        set->Ids[k] = ids[k];
        if (WideRadii)
        {
          nearest = std::min(nearest, (q - closestOnDisk(set->Disks[k], q)).norm());
        }
      }
      set->Count = found;
    }
    if (WideRadii)
    {
      // Radii over orders of magnitude (a surfelized mesh: tiny disks along its edges,
      // large ones inside its triangles): the nearest centres need not include the disk
      // nearest to q, nor the one nearest after a move within the refresh distance. The
      // candidates are the disks whose distance can be below the nearest found plus
      // twice that distance, |q - c| - r <= nearest + 2 refresh, those with the smallest
      // such bound kept (with equal radii: the nearest centres). Measured on CGAL's
      // meshes surfelized to 100 K surfels, EG with the 8 nearest centres -> this:
      // elephant 0.241 -> 0.106 %, bull 2.39 -> 0.77 %, armadillo 0.422 -> 0.254 %, at
      // 2.5-9x the time per path. It relies on the surfelizer bounding how far disks
      // stick out over edges: surfelized with a 90-degree crease angle (edges up to 90
      // degrees not preserved), the far disks that reach over them become candidates
      // and paths cut concave edges: bull 0.676 -> 0.800 %, armadillo 0.538 -> 0.907 %.
      const double reach = nearest + 2.0 * std::sqrt(Refresh2);
      std::array<std::pair<double, std::uint32_t>, CandidateCache::Size> best;
      std::size_t count = 0;
      auto consider = [&](std::uint32_t id, float squaredDistance) {
        const double bound = std::sqrt(double(squaredDistance)) - All[id].Radius;
        if (bound > reach || (count == best.size() && bound >= best[count - 1].first))
        {
          return;
        }
        std::size_t k = count < best.size() ? count++ : count - 1;
        for (; k > 0 && best[k - 1].first > bound; --k)
        {
          best[k] = best[k - 1];
        }
        best[k] = { bound, id };
      };
      // Disks up to SplitRadius from the main tree, the larger ones from their own. The
      // window is widened by 1e-6 so that rounding to float cannot drop a disk whose
      // bound is within reach.
      Tree.forEachWithin(query, float((reach + SplitRadius) * (1 + 1e-6)), [&](std::uint32_t id, float squaredDistance) {
        if (All[id].Radius <= SplitRadius)
        {
          consider(id, squaredDistance);
        }
      });
      if (LargeTree)
      {
        LargeTree->forEachWithin(query, float(reach + MaxRadius),
          [&](std::uint32_t k, float squaredDistance) { consider(LargeIds[k], squaredDistance); });
      }
      for (std::size_t k = 0; k < count; ++k)
      {
        set->Disks[k] = disk(best[k].second);
        set->Ids[k] = best[k].second;
      }
      set->Count = count;
      if (count == 0)
      {
        // None within reach (rounding): the disk of the nearest centre.
        if (found == 0)
        {
          Tree.knn(query, 1, ids, d2);
        }
        set->Disks[0] = disk(ids[0]);
        set->Ids[0] = ids[0];
        set->Count = 1;
      }
    }
    set->Anchor = q;
  }
  double best = std::numeric_limits<double>::infinity(), bestLength = best;
  Vec3 closest = q;
  std::size_t bestK = 0;
  for (std::size_t k = 0; k < set->Count; ++k)
  {
    const Disk& d = set->Disks[k];
    if (best < std::numeric_limits<double>::infinity())
    {
      // A disk is no nearer than the slab of offsets from its tangent plane that it
      // spans (the plane itself when flat), nor than |q - c| - r (a cap's points lie
      // within r of its centre too): most candidates are ruled out by a dot product. The
      // margins keep rounding from ever skipping a disk the full test would have kept,
      // so the answer is the same bits.
      const Vec3 w = q - d.Centre;
      const double reach = d.Radius + bestLength;
      if (w.squaredNorm() > reach * reach * (1 + 1e-9) + 1e-300)
      {
        continue;
      }
      const double h = w.dot(d.Normal);
      double gap = std::abs(h);
      if (d.CapDepth > 0)
      {
        const double low = d.Curvature > 0 ? -d.CapDepth : 0.0, high = d.Curvature < 0 ? d.CapDepth : 0.0;
        gap = h < low ? low - h : h > high ? h - high : 0.0;
      }
      if (gap * gap > best + 1e-9 * (best + w.squaredNorm()))
      {
        continue;
      }
    }
    const Vec3 p = closestOnDisk(d, q);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best)
    {
      best = d2;
      bestLength = std::sqrt(d2);
      closest = p;
      bestK = k;
    }
  }
  if (gradient)
  {
    *gradient = 2.0 * (q - closest);
  }
  if (normal)
  {
    *normal = set->Count ? set->Disks[bestK].Normal : Vec3(Vec3::UnitZ());
  }
  cache.Nearest = set->Count ? set->Ids[bestK] : 0;
  return set->Count ? best : 0.0;
}

double MlsDistance::squared(const Vec3& q, Vec3* gradient, Vec3* normal, CandidateCache& cache) const
{
  Vec3 p, n;
  if (!Mls.project(q, p, &n, &cache.Mls))
  {
    Mls.nearestSurfel(q, p, n);
  }
  if (gradient)
  {
    *gradient = 2.0 * (q - p);
  }
  if (normal)
  {
    *normal = n;
  }
  return (q - p).squaredNorm();
}

PathEnergy::PathEnergy(const SurfaceDistance& model, double alpha, double beta, std::size_t points, LoopTeam* team)
  : Model(&model)
  , Team(team)
  , Alpha(alpha)
  , Beta(beta)
  , PointCache(points)
  , MidCache(points > 0 ? points - 1 : 0)
{
}

double PathEnergy::evaluate(const std::vector<Vec3>& v, std::vector<Vec3>* gradient, std::vector<Vec3>* normals)
{
  const std::size_t m = v.size();
  if (PointCache.size() < m)
  {
    PointCache.resize(m);
    MidCache.resize(m);
  }
  std::vector<Vec3> unusedNormals;
  if (gradient && !normals)
  {
    normals = &unusedNormals;
  }
  if (gradient)
  {
    gradient->assign(m, Vec3::Zero());
    normals->assign(m, Vec3::UnitZ());
  }
  // The distance queries first, each point and midpoint on its own (in parallel with a
  // team: each touches only its own cache), then the sums in one fixed order, so that
  // the energy is the same bits on any number of threads.
  Queried.resize(m);
  auto query = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      Query& q = Queried[i];
      if (i + 1 < m)
      {
        q.Segment = (v[i + 1] - v[i]).squaredNorm();
        // U needs a segment to divide by: a collapsed one (coincident points)
        // contributes nothing rather than 0/0.
        if (q.Segment >= 1e-30)
        {
          q.Mid = Model->squared(0.5 * (v[i] + v[i + 1]), gradient ? &q.MidGradient : nullptr, nullptr, MidCache[i]);
        }
      }
      if (i > 0 && i + 1 < m)
      {
        q.Point = Model->squared(v[i], gradient ? &q.PointGradient : nullptr, gradient ? &q.Normal : nullptr, PointCache[i]);
      }
    }
  };
  if (Team)
  {
    Team->run(m, query);
  }
  else
  {
    query(0, m);
  }
  double energy = 0;
  for (std::size_t i = 0; i + 1 < m; ++i)
  {
    const Query& q = Queried[i];
    const double s = q.Segment;
    energy += s;
    if (s < 1e-30)
    {
      continue;
    }
    const double D = q.Mid;
    const double ratio = D / s;
    energy += Beta * D * ratio;
    if (gradient)
    {
      // |e|^2 gives -2e on v_i and +2e on v_{i+1}; U_i = D^2 / s gives D G / s on each
      // (the midpoint moves by half as much) and +-2 (D / s)^2 e through the length.
      const Vec3 e = v[i + 1] - v[i];
      const Vec3& g = q.MidGradient;
      (*gradient)[i] += -2.0 * e + Beta * (ratio * g + 2.0 * ratio * ratio * e);
      (*gradient)[i + 1] += 2.0 * e + Beta * (ratio * g - 2.0 * ratio * ratio * e);
    }
  }
  for (std::size_t i = 1; i + 1 < m; ++i)
  {
    energy += Alpha * Queried[i].Point;
    if (gradient)
    {
      (*gradient)[i] += Alpha * Queried[i].PointGradient;
      (*normals)[i] = Queried[i].Normal;
    }
  }
  if (gradient && m > 0)
  {
    (*gradient)[0].setZero();
    (*gradient)[m - 1].setZero();
  }
  return energy;
}

PathEnergy PathEnergy::withMidpoints(const std::vector<char>& split) const
{
  PathEnergy denser(*Model, Alpha, Beta, 0, Team);
  denser.PointCache.reserve(2 * split.size() + 1);
  denser.MidCache.reserve(2 * split.size());
  for (std::size_t i = 0; i < split.size(); ++i)
  {
    denser.PointCache.push_back(i < PointCache.size() ? PointCache[i] : CandidateCache());
    const CandidateCache mid = i < MidCache.size() ? MidCache[i] : CandidateCache();
    denser.MidCache.push_back(mid);
    if (split[i])
    {
      denser.PointCache.push_back(mid); // the new point is the old midpoint
      denser.MidCache.push_back(mid);
    }
  }
  denser.PointCache.push_back(split.size() < PointCache.size() ? PointCache[split.size()] : CandidateCache());
  return denser;
}

void PathEnergy::setWeights(double alpha, double beta)
{
  Alpha = alpha;
  Beta = beta;
}

std::vector<double> PathEnergy::midpointDistances(const std::vector<Vec3>& v)
{
  if (MidCache.size() < v.size())
  {
    MidCache.resize(v.size());
  }
  std::vector<double> d(v.size() > 0 ? v.size() - 1 : 0);
  for (std::size_t i = 0; i + 1 < v.size(); ++i)
  {
    d[i] = std::sqrt(Model->squared(0.5 * (v[i] + v[i + 1]), nullptr, nullptr, MidCache[i]));
  }
  return d;
}
} // namespace surfelkit
