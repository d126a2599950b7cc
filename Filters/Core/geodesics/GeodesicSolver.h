// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Accurate geodesics between two surfels (thesis section 2.4): starting from the eSIG
// shortest path, a piecewise-linear path v_0 .. v_{n+1} with fixed endpoints minimises
//   E(P) = sum |v_{i+1} - v_i|^2 + Alpha sum d^2(v_i) + Beta sum d^2(m_i)^2 / |v_{i+1} - v_i|^2
// (m_i the segment midpoints, d the distance to the surface model: the nearest surfel
// disk, or the MLS surface), by Polak-Ribiere conjugate gradients. The thesis' Brent
// line search is replaced by a strong Wolfe one on slopes (wolfeStep in LineMinimum.h):
// the same EG and EP to 2-3 digits on every row of BenchEnergyGeodesics, 1.1-4.4x less
// time per path. Control points are added at midpoints where the path turns sharply or a
// midpoint lies far from the surface. A minimised path that left the surface
// (GeodesicResult::LeftSurface: across a gap between sheets, Surfels model, or through
// a thin part, a long path under half its eSIG path, either model) is minimised again
// in pieces between graph-path vertices. The Hofer-Pottmann method on the MLS surface is the
// baseline, from the same initial path.
#include "common/SurfelSet.h"
#include "geodesics/MlsSurface.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace surfelkit
{
class SurfelGraph;

enum class SurfaceModel
{
  Surfels, // distance to the nearest surfel disk
  MLS      // distance to the MLS projection
};

enum class GeodesicMethod
{
  Energy,       // this thesis
  HoferPottmann // the HP baseline on the MLS surface (ignores SurfaceModel)
};

struct GeodesicOptions
{
  double Alpha = 0.7;
  double Beta = 0.7;
  SurfaceModel Surface = SurfaceModel::Surfels;
  GeodesicMethod Method = GeodesicMethod::Energy;
  double Tolerance = 1e-7;          // stop when the relative energy (HP: length) change is below
  int MaxIterations = 500;          // conjugate-gradient iterations of each minimisation round (HP: sweeps)
  // Degrees. On the graph path: a sharper turn at a vertex adds the midpoints beside it.
  // In the multi-resolution rounds: a segment is split when its length times the path's
  // curvature (measured over two mean surfel radii) exceeds it.
  double CurvatureThreshold = 0.5;
  double DistanceThreshold = 1.0;   // k: a midpoint farther than mean + k * sd from the surface is added
  bool MultiResolution = true;      // thesis 2.4.4: minimise, up-sample, repeat (see GeodesicSolver.cpp)
  int MaxRefinements = 6;           // up-sampling rounds of the multi-resolution scheme
  // Noise handling of the energy (see SurfelDenoising.h): the noise level is measured
  // from the input (median distance of the centres to the MLS surface, in mean radii);
  // above NoiseThreshold the Surfels model moves the disks onto an MLS surface wide
  // enough to average the noise, and the path runs on those, and the MLS model is fitted
  // to the surfels moved onto it (see averagedSurfel). Negative: never. 0.15 lies between
  // what clean but coarse models read (their relief at the sampling scale: CGAL's
  // elephant, bull, camel, armadillo meshes 0.07-0.13, where averaging moved EG by
  // -0.2..+0.5 points) and what 50 % noise reads (0.23-0.24 on the test surfaces).
  double NoiseThreshold = 0.15;
  double DenoiseBandwidth = 0; // MLS bandwidth factor of the noise-averaging surface; 0: from the noise level
  // Surfels model: each disk is a spherical cap of the curvature its neighbours' normals
  // show (see DiskDistance), so paths do not ride outside curved surfaces on flat disks.
  // Off suits surfels made from a triangle mesh (the surfelizer's disks lie in its flat
  // faces; caps bent across a crease dip under it): see BenchRealMeshGeodesics.cpp.
  bool CurvedDisks = true;
  // Penalty continuation: after the multi-resolution scheme, Alpha and Beta are multiplied
  // by PenaltyGrowth this many times, the path re-minimised from where it is each time,
  // so that it ends on the surface instead of below it by ~h^2 k / Alpha (short by about
  // (h k)^2 / Alpha). 0: off. Two rounds (Alpha 70): spheres L3-L7 EG 0.0066 -> 0.0001-
  // 0.0004 %; coarse CGAL meshes (vertex surfels) elephant 6.75 -> 1.98 %, armadillo
  // 1.80 -> 0.57 %. More rounds overfit the coarse meshes' disk union (4: elephant 3.2 %).
  int PenaltyRounds = 2;
  double PenaltyGrowth = 10.0;
  MlsOptions Mls;
};

struct GeodesicResult
{
  std::vector<Eigen::Vector3d> Path;        // v_0 .. v_{n+1}
  std::vector<Eigen::Vector3d> InitialPath; // the eSIG shortest path
  double Length = 0;
  double InitialLength = 0;
  int Iterations = 0; // summed over every minimisation round (so can exceed MaxIterations)
  bool Converged = false;
  // The minimised path left the surface: across a gap between two sheets (Surfels
  // model; leavesSurface in GeodesicSolver.cpp) or through a thin part (under half the
  // graph path; cutShort there), so Path was minimised in pieces between graph-path
  // vertices (or is the graph path, where that is shorter).
  bool LeftSurface = false;
};

// Non-empty (a warning to show) when Alpha or Beta exceeds StiffPenalty. A stiff
// penalty holds the path near where it starts, so that it cannot slide along the
// surface and comes out long: on the level-5 sphere (4,098 surfels, 10 pairs, Energy on
// surfels, Alpha = Beta) EG is 0.0002 % at 0.7, 0.013 % at 1,000, 0.15 % at 3,000,
// 0.84 % at 10,000 and 12 % at 10^6, against 1.03 % for the eSIG path. The penalty
// continuation (PenaltyRounds) is the way to end on the surface.
constexpr double StiffPenalty = 1000;
std::string stiffPenaltyWarning(const GeodesicOptions& options);

class GeodesicSolver
{
public:
  // Builds what the options need (eSIG, kd-tree of the disks, MLS surface) once; the
  // surfel arrays must outlive the solver. graphEdges, when given and not empty, are
  // the eSIG's edges (pairs of input ids, e.g. a Surfel Graph built with other options)
  // instead of the default one. Throws surfelkit::Error on bad input.
  GeodesicSolver(const SurfelView& surfels, const GeodesicOptions& options = {},
    const std::vector<std::uint32_t>* graphEdges = nullptr);
  ~GeodesicSolver();

  // The geodesic between two surfels (input ids), its energy evaluated on `threads`
  // threads (0: every hardware thread; at most 4 and the hardware threads; Energy only,
  // and not with the MLS model on noisy input), the same bits on any number. Throws surfelkit::Error on ids out of
  // range and when the two lie in different components of the eSIG. Not thread-safe:
  // solve() reuses the solver's search workspace; use one solver per thread.
  GeodesicResult solve(std::uint32_t start, std::uint32_t end, unsigned threads = 0);
  // The threads solve(start, end, threads) evaluates a path on.
  unsigned pathThreads(unsigned threads = 0) const;

  // The geodesics of many pairs, on `threads` threads (0: every hardware thread; the
  // MLS model on noisy input always runs on one), the same bit for bit as solve() on
  // each pair in turn. progress, when given, is called on the calling thread with the
  // number of pairs done so far; returning false stops the batch, and the results then
  // hold the pairs before the first one left undone. Throws the error solve() would
  // throw for the first bad pair.
  std::vector<GeodesicResult> solveAll(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
    const std::function<bool(std::size_t)>& progress = {}, unsigned threads = 0);

  // The noise level measured from the input (0 when not measured: Hofer-Pottmann, or
  // NoiseThreshold < 0) and whether it was averaged (disks or surfels moved).
  double noiseLevel() const;
  bool noiseAveraged() const;

  // The eSIG it built (for its diagnostics, e.g. normalOrientationWarning).
  const SurfelGraph& graph() const;

private:
  struct Impl;
  std::unique_ptr<Impl> P;
};
} // namespace surfelkit
