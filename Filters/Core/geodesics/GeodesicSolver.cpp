// SPDX-License-Identifier: BSD-3-Clause
#include "geodesics/GeodesicSolver.h"

#include "common/Error.h"
#include "common/LineMinimum.h"
#include "common/Parallel.h"
#include "common/Validate.h"
#include "geodesics/HoferPottmann.h"
#include "geodesics/PathEnergy.h"
#include "geodesics/Polyline.h"
#include "geodesics/SurfelDenoising.h"
#include "graph/ShortestPaths.h"
#include "graph/SurfelGraph.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <string>
#include <thread>

namespace surfelkit
{
namespace
{
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
const char* const Who = "Energy Geodesic";

// Solves P z = g for the block-tridiagonal approximation of the Hessian of L + alpha D:
// diagonal blocks 4 I + 2 alpha n n^T, off-diagonal blocks -2 I (interior points only).
// L alone makes the problem as ill-conditioned as a 1-D Laplacian (condition ~ n^2);
// with this preconditioner the conjugate gradients need a few dozen iterations whatever
// the number of control points. Block Thomas elimination, O(n).
void precondition(const std::vector<Vec3>& g, const std::vector<Vec3>& normals, double alpha, std::vector<Vec3>& z)
{
  const std::size_t m = g.size();
  z.assign(m, Vec3::Zero());
  if (m < 3)
  {
    return;
  }
  const std::size_t n = m - 2;
  std::vector<Mat3> inverse(n);
  std::vector<Vec3> y(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    const Vec3& nk = normals[k + 1];
    Mat3 b = 4.0 * Mat3::Identity() + 2.0 * alpha * nk * nk.transpose();
    Vec3 r = g[k + 1];
    if (k > 0)
    {
      b -= 4.0 * inverse[k - 1];
      r += 2.0 * inverse[k - 1] * y[k - 1];
    }
    inverse[k] = b.inverse();
    y[k] = r;
  }
  z[n] = inverse[n - 1] * y[n - 1];
  for (std::size_t k = n - 1; k-- > 0;)
  {
    z[k + 1] = inverse[k] * (y[k] + 2.0 * z[k + 2]);
  }
}

struct MinimiseResult
{
  int Iterations = 0;
  bool Converged = false;
};

// Preconditioned Polak-Ribiere conjugate gradients (PR+, restarted when the direction
// stops descending) on the interior points of path, with strong Wolfe steps (wolfeStep):
// every energy evaluation yields the gradient at no extra kd-tree query, so the step
// search uses slopes, and the gradient at the accepted step is the next iteration's.
MinimiseResult minimise(PathEnergy& energy, std::vector<Vec3>& path, double alpha, double tolerance, int maxIterations)
{
  MinimiseResult result;
  if (path.size() < 3)
  {
    result.Converged = true;
    return result;
  }
  const std::size_t m = path.size();
  auto dot = [m](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    double sum = 0;
    for (std::size_t i = 0; i < m; ++i)
    {
      sum += a[i].dot(b[i]);
    }
    return sum;
  };
  std::vector<Vec3> g, normals, z, zOld, d(m), trial(m), gTrial, normalsTrial;
  double f = energy.evaluate(path, &g, &normals);
  precondition(g, normals, alpha, z);
  for (std::size_t i = 0; i < m; ++i)
  {
    d[i] = -z[i];
  }
  double gz = dot(g, z);
  double step = 1.0, slope = -gz;
  for (int it = 0; it < maxIterations; ++it)
  {
    result.Iterations = it + 1;
    double evaluatedAt = -1, fTrial = 0;
    auto phi = [&](double t, double& slopeAt) {
      for (std::size_t i = 0; i < m; ++i)
      {
        trial[i] = path[i] + t * d[i];
      }
      fTrial = energy.evaluate(trial, &gTrial, &normalsTrial);
      evaluatedAt = t;
      slopeAt = dot(gTrial, d);
      return fTrial;
    };
    double fNew;
    const double t = wolfeStep(phi, f, slope, step, fNew);
    if (t <= 0)
    {
      result.Converged = true; // no descent left along the preconditioned gradient
      break;
    }
    const double fOld = f;
    zOld.swap(z); // z_k, for the Polak-Ribiere numerator g_{k+1} . (z_{k+1} - z_k)
    if (evaluatedAt == t)
    {
      path.swap(trial);
      g.swap(gTrial);
      normals.swap(normalsTrial);
      f = fTrial;
    }
    else
    {
      for (std::size_t i = 0; i < m; ++i)
      {
        path[i] += t * d[i];
      }
      f = energy.evaluate(path, &g, &normals);
    }
    if (2.0 * std::abs(fOld - f) <= tolerance * (std::abs(fOld) + std::abs(f)) + 1e-300)
    {
      result.Converged = true;
      break;
    }
    precondition(g, normals, alpha, z);
    const double gzNew = dot(g, z), gzOld = dot(g, zOld);
    const double beta = std::max(0.0, (gzNew - gzOld) / gz);
    gz = gzNew;
    for (std::size_t i = 0; i < m; ++i)
    {
      d[i] = -z[i] + beta * d[i];
    }
    double descent = dot(d, g);
    if (descent >= 0)
    {
      for (std::size_t i = 0; i < m; ++i)
      {
        d[i] = -z[i];
      }
      descent = -gzNew;
    }
    // The first trial step expects the same decrease as the last step gave (Nocedal and
    // Wright, eq. 3.60); a preconditioned step near 1 is the natural one.
    step = std::min(1.0, t * slope / descent);
    slope = descent;
  }
  return result;
}

// Up-sampling of thesis 2.4.3/2.4.4: the segments to split are those beside a vertex
// where the path turns by more than the curvature threshold, and those whose midpoints
// lie farther from the surface than mean + k * sd of all midpoint distances.
std::vector<char> controlPoints(const std::vector<Vec3>& path, PathEnergy& energy, double curvatureDegrees, double distanceK)
{
  if (path.size() < 2)
  {
    return {};
  }
  const std::size_t segments = path.size() - 1;
  std::vector<char> split(segments, 0);
  const double cosLimit = std::cos(curvatureDegrees * M_PI / 180.0);
  for (std::size_t i = 1; i + 1 < path.size(); ++i)
  {
    const Vec3 a = path[i] - path[i - 1], b = path[i + 1] - path[i];
    const double denominator = a.norm() * b.norm();
    if (denominator > 0 && a.dot(b) / denominator < cosLimit)
    {
      split[i - 1] = split[i] = 1;
    }
  }
  const std::vector<double> distance = energy.midpointDistances(path);
  double mean = 0, sq = 0;
  for (double x : distance)
  {
    mean += x;
    sq += x * x;
  }
  mean /= double(segments);
  const double sd = std::sqrt(std::max(0.0, sq / double(segments) - mean * mean));
  for (std::size_t i = 0; i < segments; ++i)
  {
    if (distance[i] > mean + distanceK * sd && distance[i] > 0)
    {
      split[i] = 1;
    }
  }
  return split;
}

// The path with the midpoints of the segments marked in split inserted; empty when none is.
std::vector<Vec3> withMidpoints(const std::vector<Vec3>& path, const std::vector<char>& split)
{
  if (std::find(split.begin(), split.end(), 1) == split.end())
  {
    return {};
  }
  std::vector<Vec3> denser;
  denser.reserve(path.size() + split.size());
  for (std::size_t i = 0; i < split.size(); ++i)
  {
    denser.push_back(path[i]);
    if (split[i])
    {
      denser.push_back(0.5 * (path[i] + path[i + 1]));
    }
  }
  denser.push_back(path.back());
  return denser;
}

// Curvature of the path at each vertex measured over a window of at least `window` arc
// length on each side: the turning angle between the chords to the window ends, over
// their mean length. Noise of the surfels bends a minimised path at the scale of the
// surfel spacing; over a window of two radii it averages out, the surface's own
// curvature does not.
std::vector<double> windowedCurvature(const std::vector<Vec3>& path, double window)
{
  const std::size_t m = path.size();
  std::vector<double> arc(m, 0.0), kappa(m, 0.0);
  for (std::size_t i = 1; i < m; ++i)
  {
    arc[i] = arc[i - 1] + (path[i] - path[i - 1]).norm();
  }
  std::size_t back = 0, ahead = 0;
  for (std::size_t i = 1; i + 1 < m; ++i)
  {
    while (back + 1 < i && arc[i] - arc[back + 1] >= window)
    {
      ++back;
    }
    ahead = std::max(ahead, i + 1);
    while (ahead + 1 < m && arc[ahead] - arc[i] < window)
    {
      ++ahead;
    }
    const Vec3 a = path[i] - path[back], b = path[ahead] - path[i];
    const double la = a.norm(), lb = b.norm();
    if (la > 0 && lb > 0)
    {
      const double angle = std::acos(std::clamp(a.dot(b) / (la * lb), -1.0, 1.0));
      kappa[i] = angle / (0.5 * (la + lb));
    }
  }
  if (m > 2)
  {
    kappa[0] = kappa[1];
    kappa[m - 1] = kappa[m - 2];
  }
  return kappa;
}

// Multi-resolution step (thesis 2.4.4) with a bias model: on a surface of curvature k a
// minimised path with spacing s sits inside the surface by about (s k)^2 / alpha of the
// radius, so it is too short by that fraction. The segments to split are those whose
// turn s k exceeds the threshold; `predictedGain` receives the length increase the split
// should bring if the path only lost its bias (it lets the caller reject a refinement
// that instead made the path follow surfel noise).
std::vector<char> curvedSegments(
  const std::vector<Vec3>& path, double window, double thresholdRadians, double alpha, double& predictedGain)
{
  const std::vector<double> kappa = windowedCurvature(path, window);
  std::vector<char> split(path.size() > 0 ? path.size() - 1 : 0, 0);
  double length = 0, bias = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
  {
    const double s = (path[i + 1] - path[i]).norm();
    const double turn = s * std::max(kappa[i], kappa[i + 1]);
    length += s;
    if (turn > thresholdRadians)
    {
      split[i] = 1;
      bias += s * 0.75 * turn * turn / std::max(alpha, 1e-9); // halving s removes 3/4 of it
    }
  }
  predictedGain = length > 0 ? bias / length : 0;
  return split;
}

// Whether a minimised path leaves the surface the surfels sample, across a gap between
// two sheets (lips, a flap lying on the surface, a limb against the body):
// - a segment jumps the gap: its midpoint lies farther than `gap` from every disk;
// - the path slides across on disks of both sheets where they overlap, which the
//   distance terms cannot see (camel, surfelized: one pair 44 % short, 0.55 mean radii
//   off the disks at most). The disks nearest to two consecutive points show it: each
//   lies in front of the other and their normals are more than FacingAngle apart, so
//   the path passes between two sheets that face each other.
// Measured on the surfelized camel and bull (crease angle 20, 200 pairs): the crossing
// paths reach 143-168 degrees there, those that stay on the surface at most 130
// (transitions over concave creases).
// One crossing both tests miss: surfelized bull at crease 30, pair 157304-18128 (1.54 %
// short) hops over the cleft of a hoof between walls 132 degrees apart, its midpoint 0.33
// mean radii off the disks. Asking instead, above 120 degrees, that each point lie more
// than 0.3 segment lengths from the other disk's plane catches it (a valid crossing
// passes at the crease, on both planes: above 120 degrees, the valid crossings of 100
// paths each on bull at crease 30 and camel at crease 20 reached 0.05). It was not
// adopted: the pieces then still cut through the hoof's thin wall (0.83 % short), and no
// test surface reproduces the hop yet.
constexpr double FacingAngle = 135.0;

bool leavesSurface(const std::vector<Vec3>& path, const DiskDistance& disks, double gap)
{
  const double cosFacing = std::cos(FacingAngle * M_PI / 180.0);
  CandidateCache cache, midCache;
  std::uint32_t previous = 0;
  for (std::size_t i = 0; i < path.size(); ++i)
  {
    disks.squared(path[i], nullptr, nullptr, cache);
    const std::uint32_t id = cache.Nearest;
    if (i > 0 && id != previous)
    {
      const Disk& a = disks.disk(previous);
      const Disk& b = disks.disk(id);
      const Vec3 chord = b.Centre - a.Centre;
      if (a.Normal.dot(b.Normal) < cosFacing && a.Normal.dot(chord) > 0 && b.Normal.dot(chord) < 0)
      {
        return true;
      }
    }
    if (i > 0 && disks.squared(0.5 * (path[i - 1] + path[i]), nullptr, nullptr, midCache) > gap * gap)
    {
      return true;
    }
    previous = id;
  }
  return false;
}

// Whether a minimised path of `length` from a graph path of graphLength cut through the
// solid: the eSIG keeps the two sides of a plate apart, but the distance terms do not
// (both sides' disks, or the MLS surface, lie close to a path straight through it).
// Over many edges the graph path is longer than the geodesic by the graph's zigzag only:
// Dijkstra's RMS error is 2.5-3.6 % on the noisy rows of Table 2.6 (pairs at least 10
// mean radii apart; BenchEnergyGeodesics --energy-only --only noise) and 1-2 % on
// CGAL's meshes, so a geodesic under half of it has cut through. Over a few edges it is
// not: on noise the eSIG often joins near neighbours through a third surfel (a noisy
// plane, 100 %: a 0.020 pair by a 0.049 path), so paths shorter than CutMinRadii mean
// radii are not judged by length.
// Measured (closed 1 x 1 x t boxes, 20,000 surfels, a top surfel to the one below it,
// exact 0.61-0.65, 60 mean radii): Surfels t = 0.01 gave 0.017, MLS t = 0.02 0.037; a
// wedge of 4.6 degrees 0.42 from a graph path of 1.0 (exact 0.61).
constexpr double CutRatio = 0.5, CutMinRadii = 10.0;

bool cutShort(double length, double graphLength, double meanRadius)
{
  return graphLength >= CutMinRadii * meanRadius && length < CutRatio * graphLength;
}
} // namespace

struct GeodesicSolver::Impl
{
  SurfelView Surfels;
  GeodesicOptions Options;
  SurfelGraph Graph;
  std::unique_ptr<PointToPointSearch> Search;
  std::unique_ptr<MlsSurface> Averaging; // the noise-averaging surface, when the input is noisy
  double MaxShift = 0;                   // the farthest Averaging moves a surfel
  std::unique_ptr<MlsSurface> Mls;       // declared after Averaging, which its mover uses
  bool NoiseAveraged = false;            // NoiseLevel over NoiseThreshold: Averaging is set
  std::unique_ptr<SurfaceDistance> Distance;
  double MeanRadius = 0;
  double NoiseLevel = 0;
  const DiskDistance* Disks = nullptr;   // Distance, when the model is Surfels

  struct Minimised
  {
    std::vector<Vec3> Path;
    int Iterations = 0;
    bool Converged = false;
  };
  // The thesis' scheme on a graph path with fixed ends: control points, minimisation,
  // multi-resolution rounds, penalty continuation. graphLength: the length of the eSIG
  // path it came from (before any noise averaging moved its vertices).
  // team: shares each energy evaluation among its threads (nullptr: this thread).
  Minimised minimiseFrom(std::vector<Vec3> path, double graphLength, LoopTeam* team) const;
  // The fallback for a path that left the surface: the graph path (vertices first..last)
  // cut at its middle vertex, each half minimised on its own and cut again while it still
  // leaves, down to single eSIG edges. The cuts pin the path to graph vertices, which lie
  // on the surface.
  Minimised minimiseHalves(const std::vector<Vec3>& graphPath, std::size_t first, std::size_t last, LoopTeam* team) const;
  Minimised minimisePiece(const std::vector<Vec3>& graphPath, std::size_t first, std::size_t last, LoopTeam* team) const;
  // GeodesicSolver::solve with the given search workspace (one per thread), the path's
  // energy evaluated on `threads` threads (see pathThreads).
  GeodesicResult solve(PointToPointSearch& search, std::uint32_t start, std::uint32_t end, unsigned threads) const;
  // The threads one path may use when `requested` are free (0: every hardware thread).
  unsigned pathThreads(unsigned requested) const;
  // Whether solve may run on several threads at once (see GeodesicSolver::solveAll).
  bool threadSafe() const;
  // Whether a path minimised from a graph path of graphLength left the surface: across a
  // gap (leavesSurface, Surfels model) or, either model, through the solid (cutShort).
  bool left(const std::vector<Vec3>& minimised, double graphLength) const
  {
    return cutShort(polylineLength(minimised), graphLength, MeanRadius) ||
      (Disks && leavesSurface(minimised, *Disks, MeanRadius));
  }
};

GeodesicSolver::Impl::Minimised GeodesicSolver::Impl::minimiseFrom(
  std::vector<Vec3> path, double graphLength, LoopTeam* team) const
{
  const GeodesicOptions& o = Options;
  Minimised result;
  // Control points from the thesis' rules on the graph path, then minimise. One energy
  // goes through every round, so that its candidate caches carry over (PathEnergy::
  // withMidpoints); a refinement that is not kept leaves it as it was.
  PathEnergy energy(*Distance, o.Alpha, o.Beta, path.size(), team);
  {
    const std::vector<char> split = controlPoints(path, energy, o.CurvatureThreshold, o.DistanceThreshold);
    std::vector<Vec3> denser = withMidpoints(path, split);
    if (!denser.empty())
    {
      path.swap(denser);
      energy = energy.withMidpoints(split);
    }
  }
  {
    const MinimiseResult m = minimise(energy, path, o.Alpha, o.Tolerance, o.MaxIterations);
    result.Iterations = m.Iterations;
    result.Converged = m.Converged;
  }
  // Multi-resolution: split where the surface curves, minimise again, and keep the
  // finer path only while its length grows no more than removing the bias explains.
  for (int round = 0; o.MultiResolution && round < o.MaxRefinements; ++round)
  {
    double predicted = 0;
    const std::vector<char> split =
      curvedSegments(path, 2.0 * MeanRadius, o.CurvatureThreshold * M_PI / 180.0, o.Alpha, predicted);
    std::vector<Vec3> finer = withMidpoints(path, split);
    if (finer.empty())
    {
      break;
    }
    PathEnergy finerEnergy = energy.withMidpoints(split);
    const MinimiseResult m = minimise(finerEnergy, finer, o.Alpha, o.Tolerance, o.MaxIterations);
    const double before = polylineLength(path), after = polylineLength(finer);
    const double gain = (after - before) / before;
    if (gain > 2.0 * predicted + 10.0 * o.Tolerance)
    {
      break; // the finer path follows surfel noise: keep the coarser one
    }
    result.Iterations += m.Iterations;
    result.Converged = m.Converged;
    path.swap(finer);
    energy = std::move(finerEnergy);
    if (std::abs(gain) <= o.Tolerance)
    {
      break;
    }
  }
  // The penalty rounds work on the energy itself: a round that is not kept ends them,
  // and its caches, moved with the stiffer path, still check their own distance.
  double alpha = o.Alpha, beta = o.Beta;
  for (int round = 0; round < o.PenaltyRounds; ++round)
  {
    alpha *= o.PenaltyGrowth;
    beta *= o.PenaltyGrowth;
    std::vector<Vec3> stiffer = path;
    energy.setWeights(alpha, beta);
    const MinimiseResult m = minimise(energy, stiffer, alpha, o.Tolerance, o.MaxIterations);
    // The graph path lies on the surface (its eSIG chords a little inside), so the
    // geodesic is not much shorter than it: a stiffer round that ends more than 5 %
    // longer than the graph path was pulled onto the wrong disks (across a gap of a
    // coarse model, or of noise-averaged disks), not onto the surface; keep the last one.
    if (polylineLength(stiffer) > std::max(1.05 * graphLength, polylineLength(path)))
    {
      break;
    }
    path.swap(stiffer);
    result.Iterations += m.Iterations;
    result.Converged = m.Converged;
  }
  result.Path = std::move(path);
  return result;
}

GeodesicSolver::Impl::Minimised GeodesicSolver::Impl::minimiseHalves(
  const std::vector<Vec3>& graphPath, std::size_t first, std::size_t last, LoopTeam* team) const
{
  const std::size_t middle = first + (last - first) / 2;
  Minimised head = minimisePiece(graphPath, first, middle, team);
  const Minimised tail = minimisePiece(graphPath, middle, last, team);
  head.Path.insert(head.Path.end(), tail.Path.begin() + 1, tail.Path.end());
  head.Iterations += tail.Iterations;
  head.Converged = head.Converged && tail.Converged;
  return head;
}

GeodesicSolver::Impl::Minimised GeodesicSolver::Impl::minimisePiece(
  const std::vector<Vec3>& graphPath, std::size_t first, std::size_t last, LoopTeam* team) const
{
  const std::vector<Vec3> piece(graphPath.begin() + first, graphPath.begin() + last + 1);
  if (last - first < 2)
  {
    Minimised edge;
    edge.Path = piece;
    edge.Converged = true;
    return edge;
  }
  const double pieceLength = polylineLength(piece);
  Minimised whole = minimiseFrom(piece, pieceLength, team);
  if (!left(whole.Path, pieceLength))
  {
    return whole;
  }
  Minimised halves = minimiseHalves(graphPath, first, last, team);
  halves.Iterations += whole.Iterations;
  return halves;
}

GeodesicSolver::GeodesicSolver(
  const SurfelView& surfels, const GeodesicOptions& options, const std::vector<std::uint32_t>* graphEdges)
  : P(std::make_unique<Impl>())
{
  requirePoints(surfels, Who);
  requireNormals(surfels, Who);
  requireRadii(surfels, Who);
  if (!(options.Alpha >= 0) || !(options.Beta >= 0) || !std::isfinite(options.Alpha) || !std::isfinite(options.Beta))
  {
    throw Error(std::string(Who) + ": Alpha and Beta must be finite non-negative numbers, got " +
      shortNumber(options.Alpha) + " and " + shortNumber(options.Beta) + ".");
  }
  if (options.Method == GeodesicMethod::Energy && options.Alpha == 0 && options.Beta == 0)
  {
    // Only the distance terms see the surface: without them the minimum is the chord.
    throw Error(std::string(Who) + ": Alpha and Beta are both 0, so the energy is the path length alone and its "
      "minimum is the straight chord through the model; give at least one of them a positive weight.");
  }
  auto require = [](bool ok, const std::string& what, double got) {
    if (!ok)
    {
      throw Error(std::string(Who) + ": " + what + ", got " + std::to_string(got) + ".");
    }
  };
  const GeodesicOptions& o = options;
  require(o.Tolerance >= 0 && std::isfinite(o.Tolerance), "Tolerance must be a finite number >= 0", o.Tolerance);
  require(o.MaxIterations >= 1, "MaxIterations must be at least 1", o.MaxIterations);
  require(o.CurvatureThreshold >= 0 && o.CurvatureThreshold <= 180, "CurvatureThreshold must lie in [0, 180] degrees",
    o.CurvatureThreshold);
  require(o.DistanceThreshold >= 0 && std::isfinite(o.DistanceThreshold),
    "DistanceThreshold must be a finite number >= 0", o.DistanceThreshold);
  require(o.MaxRefinements >= 0, "MaxRefinements must not be negative", o.MaxRefinements);
  require(!std::isnan(o.NoiseThreshold), "NoiseThreshold must be a number (negative: no noise test)", o.NoiseThreshold);
  require(o.DenoiseBandwidth >= 0 && std::isfinite(o.DenoiseBandwidth),
    "NoiseBandwidth must be a finite number >= 0 (0: from the noise level)", o.DenoiseBandwidth);
  require(o.PenaltyRounds >= 0, "PenaltyRounds must not be negative", o.PenaltyRounds);
  require(o.PenaltyGrowth >= 1 && std::isfinite(o.PenaltyGrowth), "PenaltyGrowth must be a finite number >= 1",
    o.PenaltyGrowth);
  P->Surfels = surfels;
  P->Options = options;
  P->Graph = graphEdges && !graphEdges->empty() ? SurfelGraph::fromEdges(surfels, *graphEdges)
                                                : SurfelGraph::build(surfels);
  P->Search = std::make_unique<PointToPointSearch>(P->Graph);
  P->MeanRadius = meanRadius(surfels);
  // Both surface models of the energy average noise they measure (the Hofer-Pottmann
  // baseline keeps its operator as given, as in the thesis).
  if (options.Method == GeodesicMethod::Energy && options.NoiseThreshold >= 0)
  {
    P->NoiseLevel = estimateNoiseLevel(surfels);
    P->NoiseAveraged = P->NoiseLevel > options.NoiseThreshold;
  }
  if (P->NoiseAveraged)
  {
    MlsOptions averaging;
    averaging.Tolerance = 1e-4; // surfel centres need no more: the averaged noise is ~1e-2 r
    averaging.BandwidthFactor =
      options.DenoiseBandwidth > 0 ? options.DenoiseBandwidth : noiseAveragingBandwidth(P->NoiseLevel);
    P->Averaging = std::make_unique<MlsSurface>(surfels, averaging);
  }
  // A surfel the averaging surface would move farther than noise of the measured level
  // could have put it lies where that surface bridges parts of a coarse model (measured:
  // CGAL's bull with PCA-plane normals, in an earlier build: 5.1 % EG raw, 17.8 % averaged
  // without a limit, 5.3 % with one); it stays where it is (Surfels) or is left out (MLS).
  // The limit is noise-aware: see averagingShiftLimit.
  if (P->Averaging)
  {
    P->MaxShift = averagingShiftLimit(surfels, *P->Averaging, P->NoiseLevel);
  }
  if (options.Method == GeodesicMethod::HoferPottmann)
  {
    P->Mls = std::make_unique<MlsSurface>(surfels, options.Mls);
  }
  else if (options.Surface == SurfaceModel::MLS)
  {
    // On noise, a fit over a few neighbours follows it: at 2 mean radii libcgal-demo's
    // blobby.xyz (level 0.78) had surfel centres 4.7 radii off the sphere-fit surface, and
    // the path between them came out 2.7x its eSIG path (PCA-plane normals). So the MLS
    // surface is fitted to the surfels moved onto the averaging surface, once for all
    // paths; widening the model's own bandwidth to the averaging one instead cost every
    // projection of every path ~16x the neighbours (blobby: 155 s for one path). Each
    // surfel is moved when a projection first needs it (see MlsSurface).
    if (P->Averaging)
    {
      const MlsSurface& averaging = *P->Averaging;
      const double maxShift = P->MaxShift;
      P->Mls = std::make_unique<MlsSurface>(surfels, options.Mls,
        [&averaging, maxShift, surfels](std::uint32_t i, Eigen::Vector3d& centre, Eigen::Vector3d& normal) {
          const float* p = surfels.points + 3 * std::size_t(i);
          return averagedSurfel(averaging, Eigen::Vector3d(p[0], p[1], p[2]), maxShift, centre, normal);
        },
        maxShift);
    }
    else
    {
      P->Mls = std::make_unique<MlsSurface>(surfels, options.Mls);
    }
    P->Distance = std::make_unique<MlsDistance>(*P->Mls);
  }
  else
  {
    // Candidates are refreshed once a point has moved half a mean surfel radius.
    auto disks = std::make_unique<DiskDistance>(
      surfels, 0.5 * P->MeanRadius, P->Averaging.get(), options.CurvedDisks, P->MaxShift);
    P->Disks = disks.get();
    P->Distance = std::move(disks);
  }
}

GeodesicSolver::~GeodesicSolver() = default;

std::string stiffPenaltyWarning(const GeodesicOptions& options)
{
  if (options.Method != GeodesicMethod::Energy || (options.Alpha <= StiffPenalty && options.Beta <= StiffPenalty))
  {
    return {};
  }
  return "Alpha " + shortNumber(options.Alpha) + " and Beta " + shortNumber(options.Beta) + ": weights over " +
    std::to_string(static_cast<int>(StiffPenalty)) + " hold the path near where it starts, and it comes out long (on a sphere: " +
    "EG 0.15 % at 3,000 and 12 % at 10^6, against 0.0002 % at the thesis' 0.7). To end the path on the surface, " +
    "keep them small and use PenaltyRounds.";
}

double GeodesicSolver::noiseLevel() const
{
  return P->NoiseLevel;
}

bool GeodesicSolver::noiseAveraged() const
{
  return P->NoiseAveraged;
}

const SurfelGraph& GeodesicSolver::graph() const
{
  return P->Graph;
}

GeodesicResult GeodesicSolver::solve(std::uint32_t start, std::uint32_t end, unsigned threads)
{
  return P->solve(*P->Search, start, end, P->pathThreads(threads));
}

unsigned GeodesicSolver::pathThreads(unsigned threads) const
{
  return P->pathThreads(threads);
}

// Past a few threads the chunks of a path of a few hundred points get too small to gain
// (measured on 2 cores only), and each helper spins between evaluations: never more
// than the cores either, where a spinning helper would take a core from another.
constexpr unsigned MaxPathThreads = 4;

unsigned GeodesicSolver::Impl::pathThreads(unsigned requested) const
{
  requested = requested == 0 ? hardwareThreads() : requested;
  return Options.Method == GeodesicMethod::Energy && threadSafe()
    ? std::min({ requested, hardwareThreads(), MaxPathThreads })
    : 1;
}

bool GeodesicSolver::Impl::threadSafe() const
{
  // Only the MLS model on noisy input fits a displaced surface, which places surfels
  // as projections first need them (MlsSurface): one thread at a time.
  return !(Mls && Averaging && Options.Method == GeodesicMethod::Energy);
}

std::vector<GeodesicResult> GeodesicSolver::solveAll(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
  const std::function<bool(std::size_t)>& progress, unsigned threads)
{
  const std::size_t count = pairs.size();
  const unsigned requested = threads == 0 ? hardwareThreads() : threads;
  threads = P->threadSafe() ? static_cast<unsigned>(std::min<std::size_t>(requested, std::max<std::size_t>(count, 1))) : 1;
  // One pair (a single StartId / EndId): its threads share each energy evaluation instead.
  const unsigned perPath = threads == 1 ? P->pathThreads(requested) : 1;
  std::vector<GeodesicResult> results(count);
  std::vector<char> done(count, 0);
  std::vector<std::exception_ptr> errors(count);
  // Pairs are handed out in order, and after a failure no pair past it is started, so
  // the error thrown is the one solve() would meet first, whatever the threads' timing.
  std::atomic<std::size_t> next{ 0 }, finished{ 0 }, firstFailure{ count };
  // Helpers still working, guarded by `idle` so that the calling thread wakes as soon as
  // the last one ends (and every 20 ms before that, to report and poll for an abort).
  int running = 0;
  std::mutex idle;
  std::condition_variable ended;
  std::atomic<bool> stop{ false };
  // Progress, on the calling thread only; a callback that throws stops the batch too.
  std::exception_ptr progressError;
  auto report = [&] {
    try
    {
      if (progress && !stop && !progress(finished.load()))
      {
        stop = true;
      }
    }
    catch (...)
    {
      progressError = std::current_exception();
      stop = true;
    }
  };
  auto work = [&](PointToPointSearch& search, bool reports) {
    for (;;)
    {
      const std::size_t k = next.fetch_add(1);
      if (k >= count || k > firstFailure.load() || stop.load())
      {
        return;
      }
      try
      {
        results[k] = P->solve(search, pairs[k].first, pairs[k].second, perPath);
        done[k] = 1;
      }
      catch (...)
      {
        errors[k] = std::current_exception();
        std::size_t seen = firstFailure.load();
        while (k < seen && !firstFailure.compare_exchange_weak(seen, k))
        {
        }
      }
      finished.fetch_add(1);
      if (reports)
      {
        report();
      }
    }
  };
  report(); // a batch started with abort already asked for runs no pair
  // The calling thread is one of the workers; once it runs out of pairs it goes on
  // reporting (and polling for an abort) until the helpers are done.
  std::vector<std::unique_ptr<PointToPointSearch>> searches;
  std::vector<std::thread> helpers;
  auto changeRunning = [&](int change) {
    const std::lock_guard<std::mutex> lock(idle);
    running += change;
  };
  try
  {
    for (unsigned t = 1; t < threads; ++t)
    {
      searches.push_back(std::make_unique<PointToPointSearch>(P->Graph));
      changeRunning(+1);
      try
      {
        helpers.emplace_back(
          [&](PointToPointSearch& search) {
            work(search, false);
            changeRunning(-1);
            ended.notify_one();
          },
          std::ref(*searches.back()));
      }
      catch (...)
      {
        changeRunning(-1);
        throw;
      }
    }
  }
  catch (...)
  {
    // A thread that could not start: the others share its pairs.
  }
  work(*P->Search, true);
  for (std::unique_lock<std::mutex> lock(idle); running > 0;)
  {
    ended.wait_for(lock, std::chrono::milliseconds(20));
    lock.unlock();
    report();
    lock.lock();
  }
  for (std::thread& helper : helpers)
  {
    helper.join();
  }
  if (progressError)
  {
    std::rethrow_exception(progressError);
  }
  // The pairs before the first one not done: all of them unless stopped. A pair that
  // failed past them, started before the stop, does not cost the user those.
  const std::size_t kept = std::size_t(std::find(done.begin(), done.end(), 0) - done.begin());
  if (firstFailure.load() < count && !(stop && firstFailure.load() > kept))
  {
    std::rethrow_exception(errors[firstFailure.load()]);
  }
  results.resize(kept);
  return results;
}

GeodesicResult GeodesicSolver::Impl::solve(
  PointToPointSearch& search, std::uint32_t start, std::uint32_t end, unsigned threads) const
{
  const SurfelView& s = Surfels;
  requireVertexId(Graph, start, "start");
  requireVertexId(Graph, end, "end");
  const GraphPath initial = search.find(start, end);

  if (!initial.Reachable)
  {
    throw Error("the start surfel " + std::to_string(start) + " and the end surfel " + std::to_string(end) +
      " lie in different components of the surfel graph: no geodesic joins them.");
  }
  GeodesicResult result;
  for (std::uint32_t id : initial.Vertices)
  {
    result.InitialPath.emplace_back(s.points[3 * id], s.points[3 * id + 1], s.points[3 * id + 2]);
  }
  result.InitialLength = polylineLength(result.InitialPath);
  std::vector<Vec3> path = result.InitialPath;
  if (Averaging)
  {
    // Noisy input: the path joins the surfels' places on the noise-averaged surface and
    // starts from the graph path's vertices moved there.
    for (std::size_t k = 0; k < path.size(); ++k)
    {
      if (Disks)
      {
        path[k] = Disks->disk(initial.Vertices[k]).Centre;
      }
      else
      {
        Vec3 normal;
        averagedSurfel(*Averaging, path[k], MaxShift, path[k], normal);
      }
    }
  }
  if (Mls)
  {
    Mls->placeNear(path); // noisy input: the surfels around the path, in one parallel pass
  }
  const GeodesicOptions& o = Options;
  if (path.size() < 2)
  {
    result.Path = path;
    result.Converged = true;
    return result;
  }

  if (o.Method == GeodesicMethod::HoferPottmann)
  {
    HoferPottmannResult hp = hoferPottmann(*Mls, path, o.Tolerance, o.MaxIterations);
    result.Path = std::move(hp.Path);
    result.Iterations = hp.Iterations;
    result.Converged = hp.Converged;
    result.Length = polylineLength(result.Path);
    return result;
  }

  std::unique_ptr<LoopTeam> team = threads > 1 ? std::make_unique<LoopTeam>(threads) : nullptr;
  Minimised minimised = minimiseFrom(path, result.InitialLength, team.get());
  // A path that left the surface (across a gap, or through the solid) is minimised again
  // in pieces between graph-path vertices (see minimiseHalves), or is the graph path
  // itself where that is shorter: both stay on the surface, and the geodesic is the
  // shorter. Not an earlier stage: on the paths that left (camel, bull, surfelized) the
  // first minimisation already had.
  if (left(minimised.Path, polylineLength(path)))
  {
    result.LeftSurface = true;
    const int iterations = minimised.Iterations;
    minimised = minimiseHalves(path, 0, path.size() - 1, team.get());
    minimised.Iterations += iterations;
    if (polylineLength(minimised.Path) > polylineLength(path))
    {
      minimised.Path = path;
    }
  }
  result.Iterations = minimised.Iterations;
  result.Converged = minimised.Converged;
  result.Path = std::move(minimised.Path);
  result.Length = polylineLength(result.Path);
  if (!std::isfinite(result.Length))
  {
    throw Error("the minimisation between surfels " + std::to_string(start) + " and " + std::to_string(end) +
      " diverged (non-finite length); check the input for degenerate surfels.");
  }
  return result;
}
} // namespace surfelkit
