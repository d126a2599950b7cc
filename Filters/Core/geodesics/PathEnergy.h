// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The energy of thesis section 2.4.1 over a piecewise-linear path with fixed endpoints,
//   E(P) = sum_i |v_{i+1} - v_i|^2 + Alpha sum_i d^2(v_i) + Beta sum_i d^2(m_i)^2 / |v_{i+1} - v_i|^2,
// with its analytic gradient, for two surface models: the nearest surfel disk and the
// MLS surface. Used by GeodesicSolver; public so that tests can check the gradient.
#include "common/KdTree.h"
#include "common/SurfelSet.h"
#include "geodesics/MlsSurface.h"

#include <Eigen/Core>

#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace surfelkit
{
class LoopTeam;

// A surfel disk in the form the distance evaluation wants: unit normal, in double so
// that the energy is smooth down to the minimiser's tolerance (float centres would make
// it a staircase at 1e-7).
//
// Curvature (signed, 1 / length; 0 for a flat disk) bends the disk into a spherical cap
// of arc radius Radius that is tangent to the flat disk at the centre and curves away
// from the normal when positive (a sphere with outward normals has +1 / its radius).
struct Disk
{
  Eigen::Vector3d Centre, Normal;
  double Radius;
  double Curvature = 0;
  // A cap's half-angle Radius / R (R = 1 / |Curvature|) as cosine and sine, set with
  // Curvature: the trigonometry was a sixth of the time of a path on curved disks.
  double CapCos = 1, CapSin = 0;
  // How far the cap bends away from its tangent plane (to -Normal where Curvature > 0,
  // to +Normal where < 0; 0 when flat): its points' offsets from that plane lie between.
  double CapDepth = 0;
};

// The nearest disks of an evaluation point, copied here and kept while the point stays
// close to where they were found: the minimiser moves points by small steps, so most
// evaluations need no kd-tree query and touch no memory outside the cache. Two sets are
// kept, the last two places queried: a line search's trial step moves a point away and
// the accepted step often brings it back (bunny00 surfelized to 133 K surfels: a
// refinement round's kd-tree queries 18,548 with one set, 9,981 with two).
struct CandidateCache
{
  static constexpr std::size_t Size = 8;
  struct Candidates
  {
    Eigen::Vector3d Anchor = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    std::array<Disk, Size> Disks;
    std::array<std::uint32_t, Size> Ids;
    std::size_t Count = 0;
  };
  std::array<Candidates, 2> Sets;
  std::size_t Current = 0;    // the set last used
  std::uint32_t Nearest = 0; // DiskDistance: the id of the disk the last query found nearest
  MlsSurface::Neighbourhood Mls; // MlsDistance: the surfels around the point, kept likewise
};

// Squared distance to a surface model, its gradient and the surface normal nearby.
class SurfaceDistance
{
public:
  virtual ~SurfaceDistance() = default;
  virtual double squared(const Eigen::Vector3d& q, Eigen::Vector3d* gradient, Eigen::Vector3d* normal,
    CandidateCache& cache) const = 0;
};

// Distance to the nearest surfel disk (centre c, unit normal n, radius r): the closest
// point of a disk is c + u min(1, r / |u|) with u the in-plane part of q - c, and the
// gradient of the squared distance is 2 (q - closest). Candidates are the 8 nearest
// centres, or, when the radii span orders of magnitude, the 8 disks with the smallest
// lower bound |q - c| - r on their distance among those that can be nearest; they are
// refreshed once q has moved farther than `refresh` from where they were found.
//
// With `averaging` (noisy input, see SurfelDenoising.h), disk i is centred at the
// projection of surfel i's centre onto that MLS surface, with the MLS normal there
// (radius kept); a disk without MLS support, or whose projection lies farther than
// maxShift from its centre, stays as it is. A disk is projected when a query first
// needs it: a path touches a few thousand disks, so a million-surfel set costs no
// million projections up front, and is safe from several threads at once (each with its
// own caches); `averaging` must outlive the instance.
//
// With `curved`, each disk (not averaged ones) is a spherical cap. Its curvature comes
// from the shape operator fitted to the surfel's 8 nearest neighbours (dn = S dc, least
// squares in the tangent plane; exact on spheres and cylinders with exact normals): the
// smaller principal curvature where both have the same sign, 0 at saddles. Why: flat
// disks tangent to a convex surface lie outside it by ~k rho^2 / 2 at distance rho from
// their centres, so a path riding on them is systematically long on coarse curved
// samplings (sphere of 1,026 surfels: +0.12 %); a cap of the smaller curvature removes
// that in every direction it can without dipping inside the surface in any (a cap of the
// mean curvature on a cylinder sinks below it along the axis: measured 0.027 % EG
// instead of 0.004 %). |k| r is capped at 0.5 so that a badly estimated normal cannot
// curl a cap up.
class DiskDistance final : public SurfaceDistance
{
public:
  DiskDistance(const SurfelView& surfels, double refresh, const MlsSurface* averaging = nullptr, bool curved = false,
    double maxShift = std::numeric_limits<double>::infinity());
  double squared(const Eigen::Vector3d& q, Eigen::Vector3d* gradient, Eigen::Vector3d* normal,
    CandidateCache& cache) const override;
  // Disk i as the distance sees it (averaged when `averaging` was given).
  const Disk& disk(std::uint32_t i) const;

private:
  KdTree Tree;
  const MlsSurface* Averaging;
  double MaxShift; // an averaged disk moves at most this far
  bool Curved;
  mutable std::vector<Disk> All;
  // Disk i averaged / given its curvature yet: Raw, Busy (being set up), Done.
  enum : std::uint8_t { Raw, Busy, Done };
  std::unique_ptr<std::atomic<std::uint8_t>[]> Ready;
  double Refresh2;
  double MaxRadius = 0; // bounds the candidate search (see squared())
  // Radii spanning more than this factor pick candidates by disk distance (see squared()).
  // The test surfaces and CGAL's meshes' vertex surfels span at most 41x (sphere level
  // 9: 12.7x), where the nearest centres serve and cost less; the surfelizer's output
  // spans 260x (refined_elephant) to 5.6e6x (bull), its edge disks going down to e_max.
  static constexpr double WideRadiusRatio = 100.0;
  bool WideRadii = false;
  // With wide radii, the largest 1 % of the disks (radius above SplitRadius) also sit in
  // a tree of their own, so the search for the rest needs a window of reach plus
  // SplitRadius, not plus MaxRadius (bull surfelized: 0.0024 against 0.0082).
  double SplitRadius = std::numeric_limits<double>::infinity();
  std::vector<float> LargePoints;
  std::vector<std::uint32_t> LargeIds;
  std::unique_ptr<KdTree> LargeTree;
};

// Distance to the MLS projection; the projection is the nearest surface point to first
// order, so the gradient of the squared distance is 2 (q - projection). Beyond the MLS
// support (3 h from every surfel) the nearest surfel centre stands in for the projection,
// so that a point that stepped out is drawn back.
class MlsDistance final : public SurfaceDistance
{
public:
  explicit MlsDistance(const MlsSurface& mls)
    : Mls(mls)
  {
  }
  double squared(const Eigen::Vector3d& q, Eigen::Vector3d* gradient, Eigen::Vector3d* normal,
    CandidateCache& cache) const override;

private:
  const MlsSurface& Mls;
};

class PathEnergy
{
public:
  // points: the number of path points (endpoints included) the caches are sized for
  // (they grow if a longer path comes). team, when given, shares each evaluation's
  // distance queries among its threads (the model must then be safe to query from
  // several threads, each with its own caches); the results are the same bits.
  PathEnergy(const SurfaceDistance& model, double alpha, double beta, std::size_t points, LoopTeam* team = nullptr);

  // Energy of the path; with gradient, also dE/dv of every point (zero at the fixed
  // endpoints) and, when normals is given, the surface normal near each point (for the
  // preconditioner).
  double evaluate(const std::vector<Eigen::Vector3d>& path, std::vector<Eigen::Vector3d>* gradient,
    std::vector<Eigen::Vector3d>* normals);

  // Distances of the segment midpoints to the surface (for up-sampling).
  std::vector<double> midpointDistances(const std::vector<Eigen::Vector3d>& path);

  // The energy of the path with a midpoint in every segment i with split[i] (the control
  // points and multi-resolution rounds): each new point and segment starts with the
  // candidates of the segment it came from, found within half a segment of it, so that
  // a round starts without a kd-tree query per point (the caches check their own distance).
  PathEnergy withMidpoints(const std::vector<char>& split) const;
  void setWeights(double alpha, double beta);

private:
  const SurfaceDistance* Model;
  LoopTeam* Team;
  double Alpha, Beta;
  std::vector<CandidateCache> PointCache, MidCache;
  // What evaluate() queried for point i and the midpoint of segment i.
  struct Query
  {
    double Segment = 0, Mid = 0, Point = 0; // |v_{i+1} - v_i|^2, d^2(m_i), d^2(v_i)
    Eigen::Vector3d MidGradient, PointGradient, Normal;
  };
  std::vector<Query> Queried;
};
} // namespace surfelkit
