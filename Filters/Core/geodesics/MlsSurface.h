// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A moving-least-squares surface over a surfel set (point-set surface in the sense of
// Alexa et al. / Levin), used two ways: as the surface model of the energy-minimising
// geodesics (distance = distance to the projection) and by the Hofer-Pottmann baseline.
//
// Projection of q: fit a local surface to the surfels near q (positions and normals,
// Gaussian weights exp(-|p_i - q|^2 / h^2)), move q to its closest point on it, and
// repeat until the step is below Tolerance * h. Two fits:
//  - Sphere (default): an algebraic sphere (APSS, Guennebaud and Gross 2007), which
//    follows curved surfaces;
//  - Plane: the plane through the weighted centroid with the weighted mean normal (the
//    weighted-average projection of Alexa et al. / Adamson and Alexa), the operator of
//    the thesis' era; it shrinks curved surfaces by about h^2 k / 2 and lets noise through
//    more, which is what the thesis' Hofer-Pottmann figures reflect.
// The bandwidth h is BandwidthFactor times the mean surfel radius (the "stated bandwidth
// rule"); surfels beyond 3 h are ignored.
#include "common/KdTree.h"
#include "common/SurfelSet.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

namespace surfelkit
{
enum class MlsFit
{
  Sphere,
  Plane
};

struct MlsOptions
{
  MlsFit Fit = MlsFit::Sphere;
  double BandwidthFactor = 2.0; // h = factor * mean surfel radius
  int MaxIterations = 20;
  double Tolerance = 1e-7; // relative to h
};

// Where a displaced surface (below) puts surfel i: its new centre and unit normal, or
// false to leave the surfel out.
using SurfelMover = std::function<bool(std::uint32_t i, Eigen::Vector3d& centre, Eigen::Vector3d& normal)>;

class MlsSurface
{
public:
  // A surfel near a projection, relative to its gather centre.
  struct Candidate
  {
    Eigen::Vector3d Offset; // p_i - centre
    Eigen::Vector3d Normal;
  };
  // The surfels gathered around Centre for one projection, which a caller may keep for
  // the next projection of a nearby point (the energy's minimiser moves each path point
  // by small steps): project() reuses them while they still hold every surfel it needs.
  struct Neighbourhood
  {
    Eigen::Vector3d Centre = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    std::vector<Candidate> Candidates;
  };

  // Needs points, normals and radii; throws surfelkit::Error otherwise. The surfel
  // arrays must outlive the surface.
  MlsSurface(const SurfelView& surfels, const MlsOptions& options = {});

  // The surface fitted to the surfels as `mover` places them (the MLS model on noisy
  // input fits the surfels moved onto a noise-averaging surface), placed where
  // projections first need them, a cell of the input at a time: one path's projections
  // touch a corridor of the set, so a million-surfel scan costs no million placements up
  // front (see MlsSurface.cpp). mover must move no surfel farther than maxShift (finite)
  // and be safe to call from several threads. h comes from the mean radius of all the
  // surfels, left-out ones included (a surface fitted to the moved set alone takes it
  // from the kept ones: on libcgal-demo's blobby.xyz, with 24 % left out, h differs by
  // 0.02 % and a path's length, MultiResolution off, by 0.18 %). project() and
  // nearestSurfel() then add to the placements: not thread-safe on one instance.
  MlsSurface(const SurfelView& surfels, const MlsOptions& options, SurfelMover mover, double maxShift);

  // Projects q onto the surface; normal (optional) receives the unit surface normal
  // there. Returns false when no surfel lies within 3 h of q (q is left unchanged).
  // keep, when given, holds the gathered surfels between calls (see Neighbourhood);
  // the result is the same but for the order of the sums.
  bool project(const Eigen::Vector3d& q, Eigen::Vector3d& projected, Eigen::Vector3d* normal = nullptr,
    Neighbourhood* keep = nullptr) const;

  // The centre and unit normal of the surfel nearest to q (displaced: the placement of
  // the input surfel nearest to q among those the mover keeps; the input's nearest when
  // it keeps none).
  void nearestSurfel(const Eigen::Vector3d& q, Eigen::Vector3d& centre, Eigen::Vector3d& normal) const;

  // Displaced surface: places now, in one parallel pass, what projections near these
  // points will need (a path's initial polyline), so that they find it placed; nothing
  // for a plain surface.
  void placeNear(const std::vector<Eigen::Vector3d>& points) const;

  double bandwidth() const { return Bandwidth; }

private:
  struct Pending; // displaced: cells taken for placing
  // The surfels within gatherRadius of centre (displaced: as placed, placing them first).
  void gather(const Eigen::Vector3d& centre, double gatherRadius, std::vector<Candidate>& candidates) const;
  // Displaced surface: take a cell / the cells around q not placed yet; place what was
  // taken (true if anything), leaving the cells free again if the mover throws.
  void takeCell(std::uint32_t cell, Pending& pending) const;
  void takeAround(const Eigen::Vector3d& q, Pending& pending) const;
  bool place(const Pending& pending) const;
  void rebuildKeptTree() const;

  SurfelView Surfels;
  MlsOptions Options;
  KdTree Tree;
  double Bandwidth = 0;

  // Displaced surface. Cells are cubes of the input's space, CellSize wide: a surfel
  // that lands within the gather radius of q starts in q's cell's neighbourhood, the
  // 5 x 5 x 5 cells around it (see MlsSurface.cpp).
  SurfelMover Mover; // empty: the surfels as given
  double MaxShift = 0, CellSize = 0;
  std::unordered_map<std::uint64_t, std::uint32_t> CellOf; // packed cell coordinates -> cell
  std::vector<std::uint32_t> SurfelCell;                   // surfel -> its cell
  std::vector<std::uint32_t> CellStart, CellMembers;       // the surfels of each cell (CSR)
  mutable std::vector<std::uint8_t> CellPlaced, AroundPlaced; // a cell / its neighbourhood placed
  static constexpr std::uint32_t NotKept = ~std::uint32_t(0);
  mutable std::vector<std::uint32_t> KeptIndex;           // surfel -> its placed copy, or NotKept
  mutable std::vector<float> KeptPoints, KeptNormals;     // the kept placements, 3 floats each
  mutable std::unique_ptr<KdTree> KeptTree;               // over KeptPoints; stale when shorter
  mutable std::size_t KeptTreeSize = 0, GathersSincePlacement = 0;
};
} // namespace surfelkit
