// SPDX-License-Identifier: BSD-3-Clause
#include "mapping/SphericalMapping.h"

#include "common/Error.h"
#include "common/KdTree.h"
#include "common/Parallel.h"
#include "common/Validate.h"
#include "graph/LevelSetHandles.h"
#include "graph/ShortestPaths.h"
#include "mapping/BijectiveRefinement.h"
#include "mapping/SphericalStress.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <optional>
#include <random>
#include <atomic>
#include <thread>

namespace surfelkit
{
namespace
{
const char* const Who = "Spherical Mapping";
using Index = SurfelGraph::Index;
constexpr float Infinity = std::numeric_limits<float>::infinity();
// References kept per surfel for the interpolation of step 2 (Franke-Nielson: the
// farthest of them sets the support radius, so NearestCount - 1 carry weight).
constexpr std::size_t NearestCount = 8;
// How many references step 1 places first, by classical scaling (see placeReferences).
// Dense starts from each of its levels, runs steps 1-2 and keeps the start of lowest
// S_D (eq. 3.2 over all surfels, which those steps cost a fraction of a second to get).
// Which first level avoids a mirrored basin depends on the references: measured on
// bunny00, n = 100, seeds 1-5, eq. 3.3 against 300 partners, 10 -> 10 or 30: .1801 ->
// .1801, .1810 -> .1810, .1773 -> .1773, .1896 -> .1771, .1709 -> .1709 (the lowest S_D
// after step 2 picked the better start at every seed; a third start, 50 first, ended
// worse than the picked one at all five); camel and armadillo reach the same basin from
// either (within 1e-4).
const std::vector<std::size_t> DenseFirstLevels = { 10, 30 };
const std::vector<std::size_t> SquareFirstLevels = { 400 };

SpherePoint spherePointOf(const float* v)
{
  return SpherePoint(v[0], v[1], v[2]).normalized();
}

// Point i of a flat 3N array of sphere coordinates, normalised (a caller's may not be).
SpherePoint coordinatesOf(const std::vector<double>& sphere, std::size_t i)
{
  return SpherePoint(sphere[3 * i], sphere[3 * i + 1], sphere[3 * i + 2]).normalized();
}

// Per-stage wall-clock seconds for the result.
class StageClock
{
public:
  explicit StageClock(std::vector<std::pair<std::string, double>>& out)
    : Out(out)
    , Start(std::chrono::steady_clock::now())
  {
  }
  void lap(const char* name)
  {
    const auto now = std::chrono::steady_clock::now();
    Out.emplace_back(name, std::chrono::duration<double>(now - Start).count());
    Start = now;
  }

private:
  std::vector<std::pair<std::string, double>>& Out;
  std::chrono::steady_clock::time_point Start;
};

void checkOptions(const SphericalMappingOptions& o)
{
  auto fail = [](const std::string& what) { throw Error(std::string(Who) + ": " + what); };
  if (o.ReferenceCount < 4)
  {
    fail("ReferenceCount must be at least 4, got " + std::to_string(o.ReferenceCount) + ".");
  }
  if (o.Iterations < 0)
  {
    fail("Iterations must not be negative, got " + std::to_string(o.Iterations) + ".");
  }
  if (o.Bijective && o.Method != SphericalMappingMethod::Dense)
  {
    fail("Bijective works with Method Dense only (it fits the n x N distances of the dense method).");
  }
  if (o.BijectiveRounds < 1)
  {
    fail("BijectiveRounds must be at least 1, got " + std::to_string(o.BijectiveRounds) + ".");
  }
  if (o.MeshStartRounds < 0)
  {
    fail("MeshStartRounds must not be negative, got " + std::to_string(o.MeshStartRounds) + ".");
  }
  if (!(o.Tolerance >= 0) || !std::isfinite(o.Tolerance))
  {
    fail("Tolerance must be a finite number >= 0.");
  }
  if (o.MaxConjugateGradientIterations < 1)
  {
    fail("MaxConjugateGradientIterations must be at least 1.");
  }
  if (!(o.ConjugateGradientTolerance >= 0) || !std::isfinite(o.ConjugateGradientTolerance))
  {
    fail("ConjugateGradientTolerance must be a finite number >= 0.");
  }
  if (o.ErrorSampleCount < 1)
  {
    fail("ErrorSampleCount must be at least 1.");
  }
  if (o.HandleSources < 0)
  {
    fail("HandleSources must not be negative, got " + std::to_string(o.HandleSources) + ".");
  }
  if (o.ValidationSampleCount < 0)
  {
    fail("ValidationSampleCount must not be negative, got " + std::to_string(o.ValidationSampleCount) + ".");
  }
  if (o.PartnerCount < 0 || o.PartnerRounds < 0)
  {
    fail("PartnerCount and PartnerRounds must not be negative, got " + std::to_string(o.PartnerCount) + " and " +
      std::to_string(o.PartnerRounds) + ".");
  }
  if (o.FoldRepairRounds < 0)
  {
    fail("FoldRepairRounds must not be negative, got " + std::to_string(o.FoldRepairRounds) + ".");
  }
  if (!(o.PoleAngle >= 0 && o.PoleAngle < 90))
  {
    fail("PoleAngle must lie in [0, 90) degrees.");
  }
  if (!(o.BoundaryGapDegrees > 0 && o.BoundaryGapDegrees <= 360))
  {
    fail("BoundaryGapDegrees must lie in (0, 360].");
  }
}

// The references by farthest point sampling and the geodesic distances the mapping needs.
struct GeodesicData
{
  std::size_t N = 0, n = 0;
  std::vector<Index> References;
  std::vector<char> IsReference;             // N
  std::vector<float> ToReferences;           // Dense: N x n, point-major (raw lengths)
  std::vector<float> BetweenReferences;      // n x n (raw lengths)
  std::vector<float> NearestDistance;        // N x NearestCount, ascending
  std::vector<std::uint32_t> NearestReference; // the reference numbers (0..n-1) of those
  std::vector<Index> ErrorSamples;
  std::vector<float> ToErrorSamples;         // N x |S_r|, point-major (raw lengths)
  std::vector<Index> ValidationSamples;      // Dense: the held-out check of step 4 (not in S_r)
  std::vector<float> ToValidationSamples;    // N x |V|, point-major (raw lengths)
  double Scale = 0;          // the geodesic length that maps to normalised arc 1
  std::vector<std::vector<double>> HandleFields; // the fields of the first HandleSources references (input ids)
};

// Eq. 3.3 squared for one surfel at x: sum (arc - delta)^2 / sum delta^2 over its sample
// partners (their images and raw geodesic lengths, scaled by invScale); 0 when every
// delta is 0. Shared by the reported error and the held-out check, so both read it alike.
double squaredMappingError(
  const SpherePoint& x, const std::vector<SpherePoint>& samples, const float* lengths, double invScale)
{
  double num = 0, den = 0;
  for (std::size_t s = 0; s < samples.size(); ++s)
  {
    const double delta = lengths[s] * invScale;
    const double r = normalisedArc(x, samples[s]) - delta;
    num += r * r;
    den += delta * delta;
  }
  return den > 0 ? num / den : 0.0;
}

// Farthest point sampling with one distance field per reference: the field of a new
// reference is its row of the n x N matrix and lowers the distance-to-the-set that
// picks the next one (the same result as a multi-source field over all references
// chosen so far, at the cost of one single-source run per reference instead of two).
// Meanwhile a second thread computes the fields of the error samples S_r, which do not
// depend on the sampling.
GeodesicData measureGeodesics(const SurfelGraph& graph, const SphericalMappingOptions& o, bool dense,
  std::size_t handleFields, const std::function<void(double)>& progress)
{
  GeodesicData data;
  const std::size_t N = graph.vertexCount();
  const std::size_t n = std::min<std::size_t>(o.ReferenceCount, N);
  const std::size_t m = std::min<std::size_t>(o.ErrorSampleCount, N);
  const std::size_t v = dense ? std::min<std::size_t>(o.ValidationSampleCount, N - m) : 0;
  data.N = N;
  data.n = n;
  std::mt19937_64 rng(o.Seed);
  {
    std::vector<Index> all(N);
    for (std::size_t i = 0; i < N; ++i)
    {
      all[i] = static_cast<Index>(i);
    }
    std::mt19937_64 sampleRng(o.Seed ^ 0x9e3779b97f4a7c15ull);
    for (std::size_t i = 0; i < m + v; ++i) // partial Fisher-Yates
    {
      std::uniform_int_distribution<std::size_t> pick(i, N - 1);
      std::swap(all[i], all[pick(sampleRng)]);
    }
    data.ErrorSamples.assign(all.begin(), all.begin() + m);
    data.ValidationSamples.assign(all.begin() + m, all.begin() + m + v);
  }
  const bool twoThreads = hardwareThreads() > 1;
  data.ToErrorSamples.assign(N * m, 0.f);
  data.ToValidationSamples.assign(N * v, 0.f);
  // The sample fields are dealt out one at a time: the second thread computes them while
  // the sampling runs, and the sampling thread takes the rest when it is done (with |V|
  // more fields than references it would otherwise wait).
  std::atomic<std::size_t> nextSample{ 0 };
  std::atomic<bool> stop{ false };
  auto errorFields = [&] {
    for (std::size_t s; !stop && (s = nextSample++) < m + v;)
    {
      const bool error = s < m;
      const std::vector<double> field =
        distanceField(graph, { error ? data.ErrorSamples[s] : data.ValidationSamples[s - m] }, 1);
      for (std::size_t j = 0; j < N; ++j)
      {
        if (error)
        {
          data.ToErrorSamples[j * m + s] = static_cast<float>(field[j]);
        }
        else
        {
          data.ToValidationSamples[j * v + s - m] = static_cast<float>(field[j]);
        }
      }
    }
  };
  // An exception must not leave the other thread (it would end the process): kept, and
  // rethrown here after the join.
  std::exception_ptr errorThreadFailure;
  std::thread errorThread;
  if (twoThreads)
  {
    errorThread = std::thread([&] {
      try
      {
        errorFields();
      }
      catch (...)
      {
        errorThreadFailure = std::current_exception();
        stop = true;
      }
    });
  }

  data.IsReference.assign(N, 0);
  if (dense)
  {
    data.ToReferences.assign(N * n, 0.f);
  }
  data.BetweenReferences.assign(n * n, 0.f);
  data.NearestDistance.assign(N * NearestCount, Infinity);
  data.NearestReference.assign(N * NearestCount, 0);
  std::vector<float> toSet(N, Infinity);
  const unsigned fieldThreads = twoThreads ? 1 : 0;
  try
  {
    const Index start = static_cast<Index>(std::uniform_int_distribution<std::size_t>(0, N - 1)(rng));
    std::vector<double> field = distanceField(graph, { start }, fieldThreads);
    Index next = static_cast<Index>(std::max_element(field.begin(), field.end()) - field.begin());
    for (std::size_t k = 0; k < n; ++k)
    {
      data.References.push_back(next);
      data.IsReference[next] = 1;
      field = distanceField(graph, { next }, fieldThreads);
      if (k < handleFields)
      {
        data.HandleFields.push_back(field);
      }
      for (std::size_t i = 0; i <= k; ++i)
      {
        data.BetweenReferences[k * n + i] = data.BetweenReferences[i * n + k] =
          static_cast<float>(field[data.References[i]]);
      }
      for (std::size_t j = 0; j < N; ++j)
      {
        const float d = static_cast<float>(field[j]);
        if (dense)
        {
          data.ToReferences[j * n + k] = d;
        }
        toSet[j] = std::min(toSet[j], d);
        float* nd = &data.NearestDistance[j * NearestCount];
        if (d < nd[NearestCount - 1])
        {
          std::uint32_t* nr = &data.NearestReference[j * NearestCount];
          std::size_t slot = NearestCount - 1;
          for (; slot > 0 && nd[slot - 1] > d; --slot)
          {
            nd[slot] = nd[slot - 1];
            nr[slot] = nr[slot - 1];
          }
          nd[slot] = d;
          nr[slot] = static_cast<std::uint32_t>(k);
        }
      }
      next = static_cast<Index>(std::max_element(toSet.begin(), toSet.end()) - toSet.begin());
      if (progress)
      {
        progress(double(k + 1) / double(n));
      }
    }
  }
  catch (...)
  {
    stop = true;
    if (errorThread.joinable())
    {
      errorThread.join();
    }
    throw;
  }
  errorFields(); // the samples the other thread has not taken
  if (errorThread.joinable())
  {
    errorThread.join();
  }
  if (errorThreadFailure)
  {
    std::rethrow_exception(errorThreadFailure);
  }
  // The normalisation: twice the mean geodesic distance from the (random) error samples,
  // so that the mean distance maps to a quarter great circle, as it is on a sphere (where
  // this equals the diameter). Normalising by the diameter instead lets protrusions set
  // the scale: with the ears of libcgal-demo's bunny00 or blobby.off's lobes the
  // diameter maps to half a great circle, the bulk of the surface is then too small for
  // the sphere, and the stress optimum lays the front and back onto each other (48 % and
  // 45 % of the surfels folded, against 30 % (Dense n = 100) / 11 % (SquareInterpolated
  // n = 1000) and 0 % with this scale).
  double sum = 0;
  for (float d : data.ToErrorSamples)
  {
    sum += d;
  }
  data.Scale = 2.0 * sum / double(data.ToErrorSamples.size());
  if (!(data.Scale > 0) || !std::isfinite(data.Scale))
  {
    throw Error(std::string(Who) + ": the mean geodesic distance is " + std::to_string(data.Scale / 2) +
      "; the surfels must span a surface.");
  }
  return data;
}

// Franke-Nielson (modified Shepard) interpolation on the sphere: weights
// ((R - g_k)_+ / (R g_k))^2 with g_k the geodesic distances to the nearest placed
// points and R the largest of them. A point on top of one takes its place.
SpherePoint interpolate(const float* distances, const std::uint32_t* which, std::size_t count,
  const std::vector<SpherePoint>& placed)
{
  if (distances[0] <= 0)
  {
    return placed[which[0]];
  }
  const double radius = distances[count - 1] > distances[0] ? distances[count - 1] : 2.0 * distances[0];
  SpherePoint sum = SpherePoint::Zero();
  for (std::size_t k = 0; k < count; ++k)
  {
    const double g = distances[k];
    const double w = std::max(0.0, radius - g) / (radius * g);
    sum += w * w * placed[which[k]];
  }
  const double norm = sum.norm();
  return norm > 1e-12 ? SpherePoint(sum / norm) : placed[which[0]];
}

// Spherical classical scaling: for points on the unit sphere x_i . x_k = cos(pi d_ik),
// so the three leading eigenvectors of cos(pi delta), scaled by the roots of their
// eigenvalues and normalised, place points whose arcs match delta when that is possible
// (exactly for a sphere). The start of step 1.
std::vector<SpherePoint> classicalScaling(const float* delta, std::size_t n, std::uint64_t seed)
{
  Eigen::MatrixXd b(n, n);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t k = 0; k < n; ++k)
    {
      b(i, k) = std::cos(M_PI * std::min(1.0f, delta[i * n + k]));
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(b);
  std::vector<SpherePoint> x(n);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Eigen::Index column = static_cast<Eigen::Index>(n) - 1 - c;
      x[i][c] = eigen.eigenvectors()(i, column) * std::sqrt(std::max(0.0, eigen.eigenvalues()[column]));
    }
    const double norm = x[i].norm();
    x[i] = norm > 1e-9 ? SpherePoint(x[i] / norm) : SpherePoint(gauss(rng), gauss(rng), gauss(rng)).normalized();
  }
  return x;
}

// Step 1: the references on the sphere. The first of them in farthest point order (a
// farthest point sampling of their own, spread over the whole surface) start from
// classical scaling; each further one is put at the interpolation of its nearest placed
// ones and fitted to them, and only then do the conjugate gradients run over all.
// The square baseline places 400 first: dense eigen-decompositions of thousands of rows
// cost minutes, and its thousands of references need no coarser start (bunny00 S5000:
// .1798 with 400, .1819 with 10). Dense places 10 first, coarse to fine: classical
// scaling of ~100 references of a limbed model can start in a basin where a large part
// lies mirrored, which steps 2-6 keep; ten spread-out ones fix the layout first.
// Measured on bunny00 (eq. 3.3 against 100 partners, seeds 1 / 2 / 3, 400 -> 10 first):
// n = 50 .2197 -> .1868, .1998 -> .1987, .1881 -> .1783; n = 100 .1780 -> .1784,
// .2103 -> .1963, .1871 -> .1815; n = 150 .2009 -> .1791, .2039 -> .1964, .1831 -> .1798
// (faces folded at seed 1, n = 50: 45 % -> 22 %); camel, armadillo, homer, blobby and
// the 3:2:1 ellipsoids at levels 5 and 6 change by 1e-4 or less at seed 1. Ten is not
// always the best first level, so Dense tries two (DenseFirstLevels).
std::vector<SpherePoint> placeReferences(
  const std::vector<float>& delta, std::size_t n, std::size_t firstLevel, const SphericalMappingOptions& o, int& iterations)
{
  const double cgTolerance = o.ConjugateGradientTolerance;
  const std::size_t first = std::min(n, firstLevel);
  std::vector<float> sub(first * first);
  for (std::size_t i = 0; i < first; ++i)
  {
    std::copy_n(&delta[i * n], first, &sub[i * first]);
  }
  std::vector<SpherePoint> x = classicalScaling(sub.data(), first, o.Seed);
  iterations = minimiseSquareStress(x, sub.data(), cgTolerance, o.MaxConjugateGradientIterations).Iterations;
  if (n == first)
  {
    return x;
  }
  x.resize(n);
  const std::size_t nearest = std::min(NearestCount, first);
  parallelChunks(
    n - first,
    [&](std::size_t begin, std::size_t end, unsigned) {
      std::vector<std::uint32_t> order(first);
      std::vector<float> distances(nearest);
      std::vector<std::uint32_t> which(nearest);
      for (std::size_t r = first + begin; r < first + end; ++r)
      {
        const float* row = &delta[r * n];
        for (std::size_t k = 0; k < first; ++k)
        {
          order[k] = static_cast<std::uint32_t>(k);
        }
        std::partial_sort(order.begin(), order.begin() + nearest, order.end(),
          [&](std::uint32_t a, std::uint32_t b) { return row[a] < row[b]; });
        for (std::size_t k = 0; k < nearest; ++k)
        {
          which[k] = order[k];
          distances[k] = row[order[k]];
        }
        x[r] = interpolate(distances.data(), which.data(), nearest, x);
        fitPoint(x[r], first, [&](std::size_t k, SpherePoint& a, double& t, double& w) {
          a = x[k];
          t = row[k];
          w = 1;
        });
      }
    },
    16);
  iterations += minimiseSquareStress(x, delta.data(), cgTolerance, o.MaxConjugateGradientIterations).Iterations;
  return x;
}

// Replaces each vector by the mean over its surfel and the surfel's eSIG neighbours,
// `passes` times (input order).
void averageOverNeighbours(const SurfelGraph& graph, std::vector<SpherePoint>& value, int passes)
{
  const std::size_t N = graph.vertexCount();
  std::vector<SpherePoint> averaged(N);
  for (int pass = 0; pass < passes; ++pass)
  {
    parallelChunks(N, [&](std::size_t begin, std::size_t end, unsigned) {
      for (std::size_t v = begin; v < end; ++v)
      {
        const Index i = graph.inputId(static_cast<Index>(v));
        SpherePoint sum = value[i];
        for (const Index* w = graph.neighborsBegin(static_cast<Index>(v)); w != graph.neighborsEnd(static_cast<Index>(v)); ++w)
        {
          sum += value[graph.inputId(*w)];
        }
        averaged[i] = sum / double(1 + (graph.neighborsEnd(static_cast<Index>(v)) - graph.neighborsBegin(static_cast<Index>(v))));
      }
    });
    value.swap(averaged);
  }
}

// Steps 3-5 of the dense method over the n x N matrix (normalised on the fly).
class DenseRefinement
{
public:
  DenseRefinement(const GeodesicData& data, const SurfelGraph& graph, std::vector<SpherePoint>& x,
    bool cellWeights, bool errorWeights)
    : Data(data)
    , Graph(graph)
    , X(x)
    , InvScale(1.0 / data.Scale)
    , Held(data.N, 0)
    , Cell(data.n, 1.0)
    , Weight(data.N, 0.5)
    , ReferenceNumber(data.N, -1)
  {
    const std::size_t N = data.N, n = data.n;
    for (std::size_t k = 0; k < n; ++k)
    {
      ReferenceNumber[data.References[k]] = int(k);
    }
    // Both weightings are explained at the top of the header; off, every term weighs 1
    // (Cell 1, W 1/2) and the fits are the thesis' uniform stress.
    if (cellWeights)
    {
      std::fill(Cell.begin(), Cell.end(), 0.0);
      for (std::size_t j = 0; j < N; ++j)
      {
        Cell[data.NearestReference[j * NearestCount]] += double(n) / double(N);
      }
    }
    if (errorWeights)
    {
      double total = 0;
      for (std::size_t j = 0; j < N; ++j)
      {
        double meanSquare = 0;
        for (std::size_t k = 0; k < n; ++k)
        {
          const double delta = data.ToReferences[j * n + k] * InvScale;
          meanSquare += Cell[k] * delta * delta;
        }
        Weight[j] = meanSquare > 0 ? double(n) / meanSquare : 0.0;
        total += Weight[j];
      }
      for (double& w : Weight)
      {
        w *= 0.5 * double(N) / total;
      }
    }
    ReferenceWeight.resize(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      ReferenceWeight[k] = Weight[data.References[k]];
    }
  }

  // S_D of eq. 3.2 (the reference's own entry left out).
  double stress() const
  {
    const std::size_t N = Data.N, n = Data.n;
    const std::vector<SpherePoint> refs = referencePositions();
    std::vector<double> num(hardwareThreads(), 0.0), den(num.size(), 0.0);
    parallelChunks(N, [&](std::size_t begin, std::size_t end, unsigned thread) {
      double a = 0, b = 0;
      for (std::size_t j = begin; j < end; ++j)
      {
        const float* row = &Data.ToReferences[j * n];
        for (std::size_t k = 0; k < n; ++k)
        {
          if (Data.References[k] == j)
          {
            continue;
          }
          const double delta = row[k] * InvScale;
          const double r = normalisedArc(X[j], refs[k]) - delta;
          const double w = pairWeight(j, k);
          a += w * r * r;
          b += w * delta * delta;
        }
      }
      num[thread] += a;
      den[thread] += b;
    });
    double a = 0, b = 0;
    for (std::size_t t = 0; t < num.size(); ++t)
    {
      a += num[t];
      b += den[t];
    }
    return b > 0 ? std::sqrt(a / b) : 0.0;
  }

  // The held-out check of the relaxation: eq. 3.3 against the validation samples V
  // (drawn apart from the error samples S_r), RMS over all surfels. Its pairs are not in
  // S_D: it tells whether a lower S_D still means a better mapping.
  double validationError() const
  {
    const std::size_t N = Data.N, v = Data.ValidationSamples.size();
    if (v == 0)
    {
      return 0;
    }
    std::vector<SpherePoint> samples(v);
    for (std::size_t s = 0; s < v; ++s)
    {
      samples[s] = X[Data.ValidationSamples[s]];
    }
    std::vector<double> sums(hardwareThreads(), 0.0);
    parallelChunks(N, [&](std::size_t begin, std::size_t end, unsigned thread) {
      double sum = 0;
      for (std::size_t j = begin; j < end; ++j)
      {
        sum += squaredMappingError(X[j], samples, &Data.ToValidationSamples[j * v], InvScale);
      }
      sums[thread] += sum;
    });
    double sum = 0;
    for (double s : sums)
    {
      sum += s;
    }
    return std::sqrt(sum / double(N));
  }

  // Steps 3 and the second half of 4: every free non-reference surfel against the
  // references (held fixed meanwhile).
  void fitNonReferences(int maxIterations)
  {
    const std::size_t n = Data.n;
    const std::vector<SpherePoint> refs = referencePositions();
    parallelChunks(Data.N, [&](std::size_t begin, std::size_t end, unsigned) {
      for (std::size_t j = begin; j < end; ++j)
      {
        if (Data.IsReference[j] || Held[j])
        {
          continue;
        }
        const float* row = &Data.ToReferences[j * n];
        fitPoint(
          X[j], n,
          [&](std::size_t k, SpherePoint& a, double& t, double& w) {
            a = refs[k];
            t = row[k] * InvScale;
            w = pairWeight(j, k);
          },
          maxIterations);
      }
    }, 1024);
  }

  // After the weighted step 3 (CellWeights, ErrorWeights): each reference moves by the
  // mean move of the non-reference surfels next to it on the eSIG, then fits the other
  // references under the weights (against their positions before this). The references
  // stay where step 1 put them, at the optimum of the uniform stress among themselves,
  // while their neighbours go to the weighted optimum; left behind, they fold the faces
  // around them (measured: blobby 0.20 % of the faces, 3:2:1 ellipsoid level 6 0.10 %,
  // against 0 % carried along). The carry alone still left a few faces at references
  // folded under other seeds (blobby seed 2: 0.07 %, level 5 seed 3: 0.05 %; 0 % with the
  // fit), and the fit alone cost eq. 3.3 on camel (1000 partners: 0.1776 against 0.1731
  // with both; the carry alone 0.1726).
  void carryReferences(const std::vector<SpherePoint>& start)
  {
    for (std::size_t k = 0; k < Data.n; ++k)
    {
      const Index self = Data.References[k];
      const Index v = Graph.internalId(self);
      SpherePoint sum = SpherePoint::Zero();
      int count = 0;
      for (const Index* w = Graph.neighborsBegin(v); w != Graph.neighborsEnd(v); ++w)
      {
        const Index i = Graph.inputId(*w);
        if (!Data.IsReference[i])
        {
          sum += X[i] - start[i];
          ++count;
        }
      }
      if (count > 0)
      {
        X[self] = SpherePoint((start[self] + sum / double(count)).normalized());
      }
    }
    const std::size_t n = Data.n;
    const std::vector<SpherePoint> carried = referencePositions();
    std::vector<SpherePoint> fitted = carried;
    for (std::size_t k = 0; k < n; ++k)
    {
      const Index self = Data.References[k];
      fitPoint(
        fitted[k], n,
        [&](std::size_t m, SpherePoint& a, double& t, double& w) {
          a = carried[m];
          t = Data.BetweenReferences[k * n + m] * InvScale;
          w = m == k ? 0.0 : pairWeight(self, m);
        },
        20);
    }
    setReferencePositions(fitted);
  }

  // First half of step 4: every free reference against all N surfels (the others held).
  // A reference's terms are its row of the matrix, plus its column among the other
  // references' rows (weight 2 on those surfels). The references move together (they
  // interact only through their n - 1 mutual terms out of N), and the move is undone
  // if it did not lower the stress.
  void fitReferences(int maxIterations)
  {
    const std::size_t n = Data.n;
    const double before = stress();
    std::vector<SpherePoint> moved = referencePositions();
    const std::vector<SpherePoint> old = moved;
    parallelChunks(n, [&](std::size_t begin, std::size_t end, unsigned) {
      for (std::size_t k = begin; k < end; ++k)
      {
        const Index self = Data.References[k];
        if (Held[self])
        {
          continue;
        }
        fitPoint(
          moved[k], Data.N,
          [&](std::size_t j, SpherePoint& a, double& t, double& w) {
            a = X[j];
            t = Data.ToReferences[j * n + k] * InvScale;
            // A pair of references is in both of their rows.
            w = j == self ? 0.0
                          : pairWeight(j, k) + (Data.IsReference[j] ? pairWeight(self, std::size_t(ReferenceNumber[j])) : 0.0);
          },
          maxIterations);
      }
    }, 1);
    setReferencePositions(moved);
    if (stress() > before)
    {
      setReferencePositions(old);
    }
  }

  // Step 5: turn everything by 90 degrees about the x axis (a meridian through the
  // poles becomes the equator) and hold the surfels within poleAngle of the new poles.
  // The thesis needs this pass because its minimiser works in spherical coordinates,
  // whose derivatives are singular at the poles. Ours moves each point in its own
  // tangent plane and has no poles, so here the pass is one more relaxation of all
  // surfels but the held ones; it is kept so that the five steps are the thesis' own.
  void turnAndHoldPoles(double poleAngle)
  {
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 2, SpherePoint::UnitX()).toRotationMatrix();
    const double limit = std::cos(poleAngle * M_PI / 180.0);
    for (std::size_t j = 0; j < Data.N; ++j)
    {
      X[j] = (turn * X[j]).normalized();
      Held[j] = std::abs(X[j].z()) > limit ? 1 : 0;
    }
  }
  // Undoes the turn of turnAndHoldPoles (the arcs do not change), so that a round can be
  // compared with the mapping before it point by point.
  void turnBack()
  {
    const Eigen::Matrix3d back = Eigen::AngleAxisd(-M_PI / 2, SpherePoint::UnitX()).toRotationMatrix();
    for (std::size_t j = 0; j < Data.N; ++j)
    {
      X[j] = (back * X[j]).normalized();
    }
  }
  void releaseAll() { std::fill(Held.begin(), Held.end(), 0); }
  // The term weights (see pairWeight): per reference its cell, per surfel its W.
  const std::vector<double>& cells() const { return Cell; }
  const std::vector<double>& weights() const { return Weight; }

  // Step 6 (not in the thesis): one round of fitting every non-reference surfel against
  // its n references and `partners` random surfels, so that the fit sees pairs between
  // non-reference surfels too, which S_D leaves out and eq. 3.3 is mostly made of. The
  // partner distances are not computed (that would be one more field per pair): every
  // row of the n x N matrix is an exact distance field, so the triangle inequality
  // through the references bounds each pair, max_k |g_ik - g_jk| <= g_ij <=
  // min_k (g_ik + g_jk), and the midpoint of the bounds is the estimate (both bounds
  // are exact when a reference lies on the geodesic or its extension). All surfels fit
  // against the positions at the start of the round, and their moves are then averaged
  // over the eSIG neighbourhood SmoothingPasses times: each surfel's own partners and
  // estimation errors scatter its move from its neighbours' (measured on bunny00, one
  // round without the averaging: 97 % of the surfels then touch a folded mesh face,
  // against 24 % with it, and the RMS error of eq. 3.3 is 0.1809 against 0.1799), while
  // the part of the move that lowers the error is smooth.
  void fitPartners(int partners, std::uint64_t seed)
  {
    // The estimation errors are lengths on the surface, the passes reach hops of the
    // eSIG: the passes grow with sqrt(N) so that the averaged patch keeps its area (10
    // at 40 K surfels; measured on the 1 M ellipsoid: with 10 passes 0.089 % of the faces
    // folded, with these 52 0.011 %, without step 6 0.002 %).
    const int SmoothingPasses = int(std::ceil(10.0 * std::sqrt(std::max(1.0, double(Data.N) / 40000.0))));
    constexpr std::size_t PartnerBlock = 64;
    const std::size_t N = Data.N, n = Data.n, p = std::size_t(partners);
    const std::vector<SpherePoint> start = X;
    const std::vector<SpherePoint> refs = referencePositions();
    parallelChunks(N, [&](std::size_t begin, std::size_t end, unsigned) {
      std::vector<std::size_t> partner(p);
      std::vector<double> estimate(p);
      for (std::size_t j = begin; j < end; ++j)
      {
        if (Data.IsReference[j])
        {
          continue;
        }
        // splitmix64 on (seed, block of PartnerBlock surfels): the partners do not depend
        // on the threads, and a block shares them, so that their rows of the matrix stay
        // in the cache (random rows of a 134 K x 100 matrix miss it otherwise).
        std::uint64_t state = seed ^ (0x9e3779b97f4a7c15ull * (j / PartnerBlock + 1));
        auto next = [&state] {
          std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
          z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
          z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
          return z ^ (z >> 31);
        };
        const float* row = &Data.ToReferences[j * n];
        const Eigen::Map<const Eigen::ArrayXf> own(row, Eigen::Index(n));
        for (std::size_t q = 0; q < p; ++q)
        {
          partner[q] = std::size_t(next() % N);
          const Eigen::Map<const Eigen::ArrayXf> other(&Data.ToReferences[partner[q] * n], Eigen::Index(n));
          const double upper = (own + other).minCoeff(), lower = (own - other).abs().maxCoeff();
          estimate[q] = 0.5 * (upper + lower) * InvScale;
        }
        fitPoint(
          X[j], n + p,
          [&](std::size_t m, SpherePoint& a, double& t, double& w) {
            if (m < n)
            {
              a = refs[m];
              t = row[m] * InvScale;
              w = pairWeight(j, m);
              return;
            }
            a = start[partner[m - n]];
            t = estimate[m - n];
            w = partner[m - n] == j ? 0.0 : Weight[j] + Weight[partner[m - n]];
          },
          2); // a few steps: each surfel starts near its optimum, and the rounds repeat
      }
    }, 256);
    // Average the moves (chords; short, so their tangent parts) over the neighbourhoods.
    std::vector<SpherePoint> move(N);
    for (std::size_t j = 0; j < N; ++j)
    {
      move[j] = X[j] - start[j];
    }
    averageOverNeighbours(Graph, move, SmoothingPasses);
    for (std::size_t j = 0; j < N; ++j)
    {
      X[j] = Data.IsReference[j] ? start[j] : SpherePoint((start[j] + move[j]).normalized());
    }
  }

private:
  // The weight of the term between surfel j and reference k: its cell's size times
  // W_j + W_k (1 with both weightings off).
  double pairWeight(std::size_t j, std::size_t k) const
  {
    return Cell[k] * (Weight[j] + ReferenceWeight[k]);
  }
  std::vector<SpherePoint> referencePositions() const
  {
    std::vector<SpherePoint> refs(Data.n);
    for (std::size_t k = 0; k < Data.n; ++k)
    {
      refs[k] = X[Data.References[k]];
    }
    return refs;
  }
  void setReferencePositions(const std::vector<SpherePoint>& refs)
  {
    for (std::size_t k = 0; k < Data.n; ++k)
    {
      X[Data.References[k]] = refs[k];
    }
  }

  const GeodesicData& Data;
  const SurfelGraph& Graph;
  std::vector<SpherePoint>& X;
  const double InvScale;
  std::vector<char> Held;
  std::vector<double> Cell;   // n: surfels nearest each reference, times n / N (mean 1)
  std::vector<double> Weight; // N: W_j of eq. 3.3, mean 1/2
  std::vector<int> ReferenceNumber; // N: k for reference k, else -1
  std::vector<double> ReferenceWeight; // n: W of reference k
};

// S_C of eq. 3.1 over the references.
double referenceStress(const std::vector<SpherePoint>& refs, const std::vector<float>& delta)
{
  double den = 0;
  for (float d : delta)
  {
    den += double(d) * d;
  }
  return den > 0 ? std::sqrt(2.0 * squareStress(refs, delta.data(), nullptr) / den) : 0.0;
}

// Eq. 3.3 for every surfel against the error samples.
void mappingErrors(const GeodesicData& data, const std::vector<SpherePoint>& x, SphericalMappingResult& result)
{
  const std::size_t N = data.N, m = data.ErrorSamples.size();
  std::vector<SpherePoint> samples(m);
  for (std::size_t s = 0; s < m; ++s)
  {
    samples[s] = x[data.ErrorSamples[s]];
  }
  const double inv = 1.0 / data.Scale;
  result.MappingError.assign(N, 0.f);
  parallelChunks(N, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t j = begin; j < end; ++j)
    {
      result.MappingError[j] = static_cast<float>(std::sqrt(squaredMappingError(x[j], samples, &data.ToErrorSamples[j * m], inv)));
    }
  });
  double sum = 0;
  for (float e : result.MappingError)
  {
    sum += double(e) * e;
  }
  result.RMSMappingError = std::sqrt(sum / double(N));
}

// Tangent-plane offsets of the eSIG neighbours of internal vertex v; calls
// visit(neighbour input id, u) with u the 2-D offset in a basis oriented by the normal.
template <class Visit>
void forEachTangentNeighbour(const SurfelGraph& graph, const SurfelView& surfels, Index v, Visit&& visit)
{
  const Index i = graph.inputId(v);
  const SpherePoint normal = spherePointOf(surfels.normals + 3 * std::size_t(i));
  SpherePoint e1, e2;
  tangentBasis(normal, e1, e2);
  const float* p = graph.internalPoint(v);
  for (const Index* w = graph.neighborsBegin(v); w != graph.neighborsEnd(v); ++w)
  {
    const float* q = graph.internalPoint(*w);
    const SpherePoint d(double(q[0]) - p[0], double(q[1]) - p[1], double(q[2]) - p[2]);
    visit(graph.inputId(*w), Eigen::Vector2d(d.dot(e1), d.dot(e2)));
  }
}

// ---- Fold repair (not in the thesis; see repairFolds in the header) ----
// The stress sees distances only, so a patch (an ear, a limb) can come out as its own
// mirror image at about the same stress; a bijective map needs it turned back.

// The repair's orientation test is on triangles, not on the fan determinant of
// foldedSurfels: a least-squares determinant stays positive while single triangles of
// the fan flip (measured on bunny00: a guard on it kept the surfels 3.6 % folded while
// 20.6 % of the mesh faces folded). Each surfel's fan: the nearest eSIG neighbour in
// each of Sectors equal angular sectors of its tangent plane (basis oriented by the
// normal), in angular order, and the triangles (surfel, neighbour, next neighbour) of
// angular gap under 180 degrees. All eSIG neighbours by angle would give slivers between
// near and far neighbours of nearly one direction, inverted without any fold. A map
// whose Jacobian keeps the orientation keeps that cyclic order (a linear map of positive
// determinant does), so in a fold-free map these triangles turn one way on the sphere
// (seen from outside, as in foldedFaces).
class FanRings
{
public:
  FanRings(const SurfelGraph& graph, const SurfelView& surfels)
    : Graph(graph)
    , Offsets(graph.vertexCount() + 1, 0)
  {
    const std::size_t N = graph.vertexCount();
    std::vector<std::array<Index, Sectors>> ring(N);
    std::vector<std::uint8_t> size(N, 0), closes(N, 0);
    parallelChunks(N, [&](std::size_t begin, std::size_t end, unsigned) {
      std::array<double, Sectors> nearest, angle;
      std::array<Index, Sectors> who;
      for (std::size_t v = begin; v < end; ++v)
      {
        nearest.fill(std::numeric_limits<double>::infinity());
        forEachTangentNeighbour(graph, surfels, Index(v), [&](Index k, const Eigen::Vector2d& u) {
          double a = std::atan2(u.y(), u.x());
          a += a < 0 ? 2 * M_PI : 0.0;
          const int s = std::min(Sectors - 1, int(a / (2 * M_PI / Sectors)));
          if (u.squaredNorm() < nearest[s])
          {
            nearest[s] = u.squaredNorm();
            who[s] = k;
            angle[s] = a;
          }
        });
        std::array<double, Sectors> at;
        int m = 0;
        for (int s = 0; s < Sectors; ++s)
        {
          if (nearest[s] < std::numeric_limits<double>::infinity())
          {
            ring[v][m] = who[s];
            at[m++] = angle[s];
          }
        }
        size[v] = std::uint8_t(m);
        for (int q = 0; q < m && m >= 3; ++q)
        {
          const double gap = (q + 1 < m ? at[q + 1] : at[0] + 2 * M_PI) - at[q];
          closes[v] |= std::uint8_t((gap < M_PI ? 1u : 0u) << q);
        }
      }
    });
    for (std::size_t v = 0; v < N; ++v)
    {
      Offsets[v + 1] = Offsets[v] + size[v];
    }
    Ring.resize(Offsets[N]);
    Closes.resize(Offsets[N]);
    for (std::size_t v = 0; v < N; ++v)
    {
      for (std::size_t q = 0; q < size[v]; ++q)
      {
        Ring[Offsets[v] + q] = ring[v][q];
        Closes[Offsets[v] + q] = (closes[v] >> q) & 1u;
      }
    }
  }

  // Calls visit(s) for each triangle of v's fan, s the orientation (triple product) of
  // its image.
  template <class Visit>
  void triangles(Index v, const std::vector<SpherePoint>& x, Visit&& visit) const
  {
    const SpherePoint& c = x[Graph.inputId(v)];
    const std::size_t b = Offsets[v], e = Offsets[v + 1];
    for (std::size_t q = b; q < e; ++q)
    {
      if (Closes[q])
      {
        const SpherePoint& a = x[Ring[q]];
        const SpherePoint& d = x[Ring[q + 1 < e ? q + 1 : b]];
        visit((a - c).cross(d - c).dot(a + c + d));
      }
    }
  }
  // Triangles of v's fan not of orientation `majority` (flat ones too).
  int bad(Index v, const std::vector<SpherePoint>& x, int majority) const
  {
    int count = 0;
    triangles(v, x, [&](double s) { count += majority * s > 0 ? 0 : 1; });
    return count;
  }
  const SurfelGraph& Graph;

private:
  static constexpr int Sectors = 8;
  std::vector<std::size_t> Offsets; // per internal vertex, into Ring
  std::vector<Index> Ring;          // input ids of the fan's neighbours by angle
  std::vector<char> Closes;         // the triangle (entry, next entry) is in the fan
};

// Per input id: the misoriented triangles of its fan.
std::vector<int> fanBad(const FanRings& fans, const std::vector<SpherePoint>& x, int majority)
{
  const SurfelGraph& graph = fans.Graph;
  std::vector<int> bad(graph.vertexCount(), 0);
  parallelChunks(graph.vertexCount(), [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t v = begin; v < end; ++v)
    {
      bad[graph.inputId(static_cast<Index>(v))] = fans.bad(static_cast<Index>(v), x, majority);
    }
  });
  return bad;
}

// +1 or -1: the orientation of most fan triangles.
int majorityOrientation(const FanRings& fans, const std::vector<SpherePoint>& x)
{
  std::atomic<long long> balance{0};
  parallelChunks(fans.Graph.vertexCount(), [&](std::size_t begin, std::size_t end, unsigned) {
    long long local = 0;
    for (std::size_t v = begin; v < end; ++v)
    {
      fans.triangles(static_cast<Index>(v), x, [&](double s) { local += s > 0 ? 1 : (s < 0 ? -1 : 0); });
    }
    balance += local;
  });
  return balance.load() >= 0 ? 1 : -1;
}

std::vector<double> flatten(const std::vector<SpherePoint>& x)
{
  std::vector<double> out(3 * x.size());
  for (std::size_t j = 0; j < x.size(); ++j)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[3 * j + c] = x[j][c];
    }
  }
  return out;
}

// Part 1 of the repair: every eSIG-connected patch of folded surfels (foldedSurfels:
// the triangle test also marks slivers of noise, which would join the patches up) is
// reflected across the plane through the centre nearest the images of its rim (the
// unfolded surfels next to it), i.e. the great circle nearest the rim. A reflection is
// kept only where it leaves fewer misoriented fan triangles in the patch and its rim
// (the only fans it changes). Largest patches first; the passes repeat while a
// reflection was kept (a patch can hold a smaller mirrored one).
// Tried and dropped: the inversion in the small circle fitted to the rim (keeps a small
// rim in place): on bunny00 2.9 % of the faces folded as with the great circle, but eq.
// 3.3 0.258 against 0.226.
std::size_t reflectPatches(const FanRings& fans, const SurfelView& surfels, std::vector<SpherePoint>& x, int majority)
{
  const SurfelGraph& graph = fans.Graph;
  const std::size_t N = graph.vertexCount();
  std::size_t reflected = 0;
  std::vector<char> mark(N, 0); // 1: in the patch, 2: on its rim
  for (int pass = 0; pass < 4; ++pass)
  {
    const std::vector<std::uint8_t> folded = foldedSurfels(graph, surfels, flatten(x));
    std::vector<std::vector<Index>> patches; // internal ids
    std::vector<char> seen(N, 0);
    for (std::size_t s = 0; s < N; ++s)
    {
      if (seen[s] || !folded[graph.inputId(static_cast<Index>(s))])
      {
        continue;
      }
      std::vector<Index> patch{ static_cast<Index>(s) };
      seen[s] = 1;
      for (std::size_t head = 0; head < patch.size(); ++head)
      {
        for (const Index* w = graph.neighborsBegin(patch[head]); w != graph.neighborsEnd(patch[head]); ++w)
        {
          if (!seen[*w] && folded[graph.inputId(*w)])
          {
            seen[*w] = 1;
            patch.push_back(*w);
          }
        }
      }
      patches.push_back(std::move(patch));
    }
    std::sort(patches.begin(), patches.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
    bool kept = false;
    for (const std::vector<Index>& patch : patches)
    {
      for (Index v : patch)
      {
        mark[v] = 1;
      }
      std::vector<Index> rim;
      for (Index v : patch)
      {
        for (const Index* w = graph.neighborsBegin(v); w != graph.neighborsEnd(v); ++w)
        {
          if (!mark[*w])
          {
            mark[*w] = 2;
            rim.push_back(*w);
          }
        }
      }
      auto badCount = [&] {
        std::size_t count = 0;
        for (const std::vector<Index>* set : std::initializer_list<const std::vector<Index>*>{ &patch, &rim })
        {
          for (Index v : *set)
          {
            count += std::size_t(fans.bad(v, x, majority));
          }
        }
        return count;
      };
      if (rim.size() >= 3)
      {
        Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
        for (Index v : rim)
        {
          const SpherePoint& p = x[graph.inputId(v)];
          scatter += p * p.transpose();
        }
        // The smallest eigenvalue's vector: the normal of the plane through the centre.
        const SpherePoint c = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
        const std::size_t before = badCount();
        std::vector<SpherePoint> old(patch.size());
        for (std::size_t q = 0; q < patch.size(); ++q)
        {
          SpherePoint& p = x[graph.inputId(patch[q])];
          old[q] = p;
          p = (p - 2.0 * p.dot(c) * c).normalized();
        }
        if (badCount() < before)
        {
          ++reflected;
          kept = true;
        }
        else
        {
          for (std::size_t q = 0; q < patch.size(); ++q)
          {
            x[graph.inputId(patch[q])] = old[q];
          }
        }
      }
      for (const std::vector<Index>* set : std::initializer_list<const std::vector<Index>*>{ &patch, &rim })
      {
        for (Index v : *set)
        {
          mark[v] = 0;
        }
      }
    }
    if (!kept)
    {
      break;
    }
  }
  return reflected;
}

// Part 2: a fold guard on moves. proposal[i] is where point i would go. All points move
// at once; every fan with more misoriented triangles than before then halves the steps
// of its surfel and its neighbours, and the moves are retried; after MaxHalvings those
// steps are dropped (repeated until no fan got worse). Judging the moves together, not
// each with its neighbours held, lets a coherent move (a patch shifting as a whole)
// through at full length. One pass is O(N k), k the fan size. Returns the points moved.
std::size_t guardedMoves(const FanRings& fans, std::vector<SpherePoint>& x, const std::vector<SpherePoint>& proposal,
  int majority)
{
  constexpr int MaxHalvings = 6;
  const SurfelGraph& graph = fans.Graph;
  const std::size_t N = graph.vertexCount();
  const std::vector<int> badBefore = fanBad(fans, x, majority);
  const std::vector<SpherePoint> start = x;
  std::vector<double> scale(N, 1.0);
  std::vector<char> shrink(N, 0);
  for (int attempt = 0;; ++attempt)
  {
    for (std::size_t i = 0; i < N; ++i)
    {
      x[i] = scale[i] == 1.0 ? proposal[i] : SpherePoint((start[i] + scale[i] * (proposal[i] - start[i])).normalized());
    }
    const std::vector<int> badNow = fanBad(fans, x, majority);
    std::fill(shrink.begin(), shrink.end(), 0);
    std::size_t worse = 0;
    for (std::size_t i = 0; i < N; ++i)
    {
      if (badNow[i] <= badBefore[i])
      {
        continue;
      }
      ++worse;
      const Index v = graph.internalId(static_cast<Index>(i));
      shrink[i] = 1;
      for (const Index* w = graph.neighborsBegin(v); w != graph.neighborsEnd(v); ++w)
      {
        shrink[graph.inputId(*w)] = 1;
      }
    }
    if (worse == 0)
    {
      break;
    }
    if (attempt > MaxHalvings + 50)
    {
      x = start; // not settled: the pass is dropped, so that it never folds
      return 0;
    }
    for (std::size_t i = 0; i < N; ++i)
    {
      if (shrink[i])
      {
        scale[i] = attempt < MaxHalvings ? 0.5 * scale[i] : 0.0;
      }
    }
  }
  std::size_t moved = 0;
  for (std::size_t i = 0; i < N; ++i)
  {
    moved += scale[i] > 0 && (proposal[i] - start[i]).squaredNorm() > 1e-20;
  }
  return moved;
}

// The repair's driver: reflect the mirrored patches, then `rounds` guarded passes in
// which the surfels of misoriented fans move to the mean of their neighbours
// (untangling; the others stay). Returns the patches reflected.
std::size_t runFoldRepair(const SurfelGraph& graph, const SurfelView& surfels, std::vector<SpherePoint>& x, int rounds)
{
  const std::size_t N = graph.vertexCount();
  const std::vector<std::uint8_t> folded = foldedSurfels(graph, surfels, flatten(x));
  if (std::count(folded.begin(), folded.end(), 1) == 0)
  {
    return 0; // fold-free: left as it is
  }
  const FanRings fans(graph, surfels);
  const int majority = majorityOrientation(fans, x);
  const std::size_t reflected = reflectPatches(fans, surfels, x, majority);
  std::vector<SpherePoint> proposal;
  for (int round = 0; round < rounds; ++round)
  {
    proposal = x;
    const std::vector<int> bad = fanBad(fans, x, majority);
    parallelChunks(N, [&](std::size_t begin, std::size_t end, unsigned) {
      for (std::size_t v = begin; v < end; ++v)
      {
        const Index i = graph.inputId(static_cast<Index>(v));
        if (bad[i] == 0)
        {
          continue;
        }
        SpherePoint sum = SpherePoint::Zero();
        for (const Index* w = graph.neighborsBegin(static_cast<Index>(v)); w != graph.neighborsEnd(static_cast<Index>(v)); ++w)
        {
          sum += x[graph.inputId(*w)];
        }
        if (sum.squaredNorm() > 0)
        {
          proposal[i] = sum.normalized();
        }
      }
    });
    guardedMoves(fans, x, proposal, majority);
  }
  return reflected;
}

// whose: "the mesh", or "the mesh the surfels were made from"; components 0 when not
// known (the eSIG's single component then stands for it).
void requireGenusZero(const MeshTopology& t, std::size_t components, const std::string& whose)
{
  if (t.BoundaryEdges > 0 || t.NonManifoldEdges > 0)
  {
    throw Error(std::string(Who) + ": " + whose + " is not a closed surface (" + std::to_string(t.BoundaryEdges) +
      " boundary edges, " + std::to_string(t.NonManifoldEdges) +
      " edges shared by more than two faces); spherical mapping needs a closed genus-0 surface.");
  }
  if (components > 1)
  {
    throw Error(std::string(Who) + ": " + whose + " has " + std::to_string(components) +
      " pieces; spherical mapping needs one closed genus-0 surface (map each piece apart).");
  }
  if (t.EulerCharacteristic != 2)
  {
    const std::string detail = t.EulerCharacteristic < 2 && t.EulerCharacteristic % 2 == 0
      ? " (a closed surface of genus " + std::to_string((2 - t.EulerCharacteristic) / 2) + ", or several pieces)"
      : components > 0 ? "" : " (several pieces, or surfels outside the faces)";
    throw Error(std::string(Who) + ": " + whose + " has Euler characteristic V - E + F = " +
      std::to_string(t.EulerCharacteristic) + detail + "; spherical mapping needs a closed genus-0 surface (2).");
  }
}
} // namespace

MeshTopology meshTopology(std::size_t vertexCount, const MeshFaces& faces)
{
  if (vertexCount >= (std::size_t(1) << 31))
  {
    throw Error(std::string(Who) + ": meshes of 2^31 vertices or more are not supported.");
  }
  std::vector<std::uint64_t> edges;
  for (std::size_t f = 0; f < faces.FaceCount; ++f)
  {
    const std::int64_t b = faces.Offsets[f], e = faces.Offsets[f + 1];
    for (std::int64_t k = b; k < e; ++k)
    {
      const std::int64_t u = faces.Indices[k], v = faces.Indices[k + 1 < e ? k + 1 : b];
      if (u < 0 || v < 0 || std::uint64_t(u) >= vertexCount || std::uint64_t(v) >= vertexCount)
      {
        throw Error(std::string(Who) + ": face " + std::to_string(f) + " refers to a point id out of range.");
      }
      // The key is the undirected edge; the lowest bit says which way this face runs it.
      edges.push_back((std::uint64_t(std::min(u, v)) << 33) | (std::uint64_t(std::max(u, v)) << 1) | (u > v ? 1u : 0u));
    }
  }
  std::sort(edges.begin(), edges.end());
  MeshTopology t;
  std::size_t unique = 0;
  for (std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i, reversed = 0;
    while (j < edges.size() && edges[j] >> 1 == edges[i] >> 1)
    {
      reversed += edges[j] & 1u;
      ++j;
    }
    ++unique;
    t.BoundaryEdges += j - i == 1;
    t.NonManifoldEdges += j - i > 2;
    t.MisorientedEdges += j - i == 2 && reversed != 1;
    i = j;
  }
  t.EulerCharacteristic =
    std::int64_t(vertexCount) - std::int64_t(unique) + std::int64_t(faces.FaceCount);
  return t;
}

namespace
{
// Widest angular gap between the directions in angles (radians; sorted here); 2 pi and
// more when there are fewer than 3, which leave no surfel surrounded.
double widestGap(std::vector<double>& angles)
{
  if (angles.size() < 3)
  {
    return 4 * M_PI;
  }
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * M_PI - angles.back();
  for (std::size_t k = 1; k < angles.size(); ++k)
  {
    gap = std::max(gap, angles[k] - angles[k - 1]);
  }
  return gap;
}

// The 99th percentile of the radii: the boundary tests treat wider disks as outliers.
float ordinaryRadiusLimit(const SurfelView& surfels)
{
  std::vector<float> radii(surfels.radii, surfels.radii + surfels.count);
  const std::size_t at99 = std::size_t(0.99 * double(radii.size() - 1));
  std::nth_element(radii.begin(), radii.begin() + std::ptrdiff_t(at99), radii.end());
  return radii[at99];
}

// The direction in which surfel j lies from surfel i, as an angle in i's tangent plane.
// The chord is first taken into the pair's mean tangent plane: across a crease that
// plane is the bisector, and a chord there points over the crease, while a chord
// projected straight onto i's plane folds back to i's own side once the faces bend by
// more than 90 degrees (a prism's edges, a knife edge), which read as boundaries.
// Normals nearly opposite have no mean plane; their chord is projected as it is.
double directionFrom(const SurfelView& surfels, std::size_t i, std::size_t j, const SpherePoint& e1, const SpherePoint& e2)
{
  const SpherePoint ni = spherePointOf(surfels.normals + 3 * i), nj = spherePointOf(surfels.normals + 3 * j);
  SpherePoint d = (Eigen::Map<const Eigen::Vector3f>(surfels.points + 3 * j) -
    Eigen::Map<const Eigen::Vector3f>(surfels.points + 3 * i)).cast<double>();
  const SpherePoint mean = ni + nj;
  if (mean.squaredNorm() > 0.01) // normals under about 174 degrees apart
  {
    d -= d.dot(mean) / mean.squaredNorm() * mean;
  }
  return std::atan2(d.dot(e2), d.dot(e1));
}
} // namespace

std::vector<std::size_t> boundarySurfels(const SurfelGraph& graph, const SurfelView& surfels, double gapDegrees)
{
  // A surfel is on a boundary when its directions leave a gap wider than gapDegrees twice:
  // to its eSIG neighbours, and to every disk that reaches its own (|p_i - p_j| <=
  // r_i + r_j). The graph alone misses surface around fine sampling: the long-edge pruning
  // drops a lattice disk beside a row of small crease disks, and the normal test drops
  // the other face of a crease over MaxNormalAngle where the sharp-crease test does not
  // see one. Measured on libcgal-demo's meshes surfelized to 20,000 surfels: of the 52
  // closed genus-0 ones in one eSIG component the graph test alone refused 14 (hand
  // 1,301 boundary surfels, oblong 1,537, part 1,080, homer 278, bull 97, against 39-63
  // allowed), both tests refuse 5 (cactus 161, hand 116, oblong 72, homer 55, icosahedron
  // 40: thin pleats and spikes of coarse meshes). Since the eSIG joins sharp creases
  // (JoinSharpCreases), 59 closed genus-0 meshes are one component, and both tests refuse
  // 8: those 5 (hand 113) and cow 76, triceratops 66, u 79, whose spikes had been cut off
  // before; the tetrahedra, pyramid and spool now pass. oblong-shuffled (66) is refused
  // too, though it is closed once its seam is welded. The meshes with holes or borders
  // are still refused (the fewest: mannequin-devil 133, lion-head 163 of 39-61 allowed),
  // but for ChineseDragon-10kv's hole of 6 edges, which its disks cover (2 surfels), now
  // that its 11 components are one. Counted in groups (rimSurfelCount) the spikes and
  // pleats no longer add up: the largest groups of those 9 sets are 4-37 surfels (u 37,
  // hand 23, cow 15), the largest of the sets with holes 124-1350, and every closed
  // genus-0 set is mapped (those 9 with GapWarning). Surfels made by the surfelizer are
  // checked against their mesh instead (SourceMesh), which is exact for all of these.
  const double gapLimit = gapDegrees * M_PI / 180.0;
  std::vector<std::size_t> suspects;
  {
    std::vector<std::vector<std::size_t>> found(hardwareThreads());
    parallelChunks(graph.vertexCount(), [&](std::size_t begin, std::size_t end, unsigned thread) {
      std::vector<double> angles;
      for (std::size_t v = begin; v < end; ++v)
      {
        const std::size_t i = graph.inputId(static_cast<Index>(v));
        SpherePoint e1, e2;
        tangentBasis(spherePointOf(surfels.normals + 3 * i), e1, e2);
        angles.clear();
        for (const Index* w = graph.neighborsBegin(static_cast<Index>(v)); w != graph.neighborsEnd(static_cast<Index>(v)); ++w)
        {
          angles.push_back(directionFrom(surfels, i, graph.inputId(*w), e1, e2));
        }
        if (widestGap(angles) > gapLimit)
        {
          found[thread].push_back(i);
        }
      }
    });
    for (const auto& f : found)
    {
      suspects.insert(suspects.end(), f.begin(), f.end());
    }
  }
  if (suspects.empty())
  {
    return {};
  }
  const KdTree tree(surfels.points, surfels.count);
  // Disks wider than 99 % of the others are left out of the search, whose radius would
  // otherwise grow with the widest one (one disk of 0.7 on a 360 K plane of diagonal
  // 1.4 made the test 11x slower); missing a disk can only leave more gaps.
  const float widest = ordinaryRadiusLimit(surfels);
  std::vector<std::uint8_t> onBoundary(suspects.size(), 0);
  parallelChunks(suspects.size(), [&](std::size_t begin, std::size_t end, unsigned) {
    std::vector<double> angles;
    for (std::size_t k = begin; k < end; ++k)
    {
      const std::size_t i = suspects[k];
      SpherePoint e1, e2;
      tangentBasis(spherePointOf(surfels.normals + 3 * i), e1, e2);
      const float ri = surfels.radii[i];
      angles.clear();
      tree.forEachWithin(surfels.points + 3 * i, ri + widest, [&](std::uint32_t j, float d2) {
        const float reach = ri + surfels.radii[j];
        if (j != i && surfels.radii[j] <= widest && d2 <= reach * reach)
        {
          angles.push_back(directionFrom(surfels, i, j, e1, e2));
        }
      });
      onBoundary[k] = widestGap(angles) > gapLimit;
    }
  }, 64);
  std::vector<std::size_t> boundary;
  for (std::size_t k = 0; k < suspects.size(); ++k)
  {
    if (onBoundary[k])
    {
      boundary.push_back(suspects[k]);
    }
  }
  std::sort(boundary.begin(), boundary.end());
  return boundary;
}

std::size_t rimSurfelCount(const SurfelView& surfels, const std::vector<std::size_t>& boundary, std::size_t minGroup)
{
  // Twice the reach of the disks links a rim along which not every surfel sees a gap:
  // linked over eSIG edges, libcgal-demo's cylinder's two rims fell into groups of about
  // 9, at twice the reach they are two groups of 269.
  if (boundary.size() < minGroup)
  {
    return 0;
  }
  // Radii are capped at the 99th percentile, as in boundarySurfels: one wide disk would
  // otherwise join far groups. Each pair is found from its wider disk, whose search
  // radius 4 r covers the link 2 (r_i + r_j); a search as wide as the widest disk from
  // every surfel made one disk of 0.5 cost 100 times more on 791 K surfels.
  const float cap = ordinaryRadiusLimit(surfels);
  std::vector<float> points(3 * boundary.size()), radii(boundary.size());
  for (std::size_t k = 0; k < boundary.size(); ++k)
  {
    std::copy_n(surfels.points + 3 * boundary[k], 3, &points[3 * k]);
    radii[k] = std::min(surfels.radii[boundary[k]], cap);
  }
  const KdTree tree(points.data(), boundary.size());
  std::vector<std::size_t> group(boundary.size());
  for (std::size_t k = 0; k < group.size(); ++k)
  {
    group[k] = k;
  }
  const auto root = [&](std::size_t k) {
    while (group[k] != k)
    {
      k = group[k] = group[group[k]];
    }
    return k;
  };
  for (std::size_t k = 0; k < boundary.size(); ++k)
  {
    tree.forEachWithin(&points[3 * k], 4 * radii[k], [&](std::uint32_t j, float d2) {
      const float reach = 2 * (radii[k] + radii[j]);
      if (d2 <= reach * reach)
      {
        group[root(k)] = root(j);
      }
    });
  }
  std::vector<std::size_t> size(boundary.size(), 0);
  for (std::size_t k = 0; k < boundary.size(); ++k)
  {
    ++size[root(k)];
  }
  std::size_t count = 0;
  for (std::size_t k = 0; k < boundary.size(); ++k)
  {
    count += size[root(k)] >= minGroup ? 1 : 0;
  }
  return count;
}

std::vector<std::uint8_t> foldedSurfels(
  const SurfelGraph& graph, const SurfelView& surfels, const std::vector<double>& sphere)
{
  const std::size_t N = graph.vertexCount();
  std::vector<signed char> sign(N, 0);
  parallelChunks(N, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t v = begin; v < end; ++v)
    {
      const Index i = graph.inputId(static_cast<Index>(v));
      const SpherePoint x = coordinatesOf(sphere, std::size_t(i));
      SpherePoint f1, f2;
      tangentBasis(x, f1, f2);
      Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
      forEachTangentNeighbour(graph, surfels, static_cast<Index>(v), [&](Index k, const Eigen::Vector2d& u) {
        const SpherePoint d = coordinatesOf(sphere, std::size_t(k)) - x;
        m += Eigen::Vector2d(d.dot(f1), d.dot(f2)) * u.transpose();
      });
      const double det = m.determinant();
      sign[i] = det > 0 ? 1 : (det < 0 ? -1 : 0);
    }
  });
  std::size_t positive = 0, negative = 0;
  for (signed char s : sign)
  {
    positive += s > 0;
    negative += s < 0;
  }
  const signed char majority = positive >= negative ? 1 : -1;
  std::vector<std::uint8_t> folded(N);
  for (std::size_t i = 0; i < N; ++i)
  {
    folded[i] = sign[i] != majority;
  }
  return folded;
}

std::size_t repairFolds(const SurfelGraph& graph, const SurfelView& surfels, std::vector<double>& sphere, int rounds)
{
  const std::size_t N = graph.vertexCount();
  if (sphere.size() != 3 * N)
  {
    throw Error(std::string(Who) + ": repairFolds needs 3 coordinates per surfel.");
  }
  std::vector<SpherePoint> x(N);
  for (std::size_t j = 0; j < N; ++j)
  {
    x[j] = coordinatesOf(sphere, j);
  }
  const std::vector<SpherePoint> given = x;
  const std::size_t reflected = runFoldRepair(graph, surfels, x, rounds);
  for (std::size_t j = 0; j < N; ++j)
  {
    if (x[j] == given[j])
    {
      continue; // untouched points keep their input as given (not renormalised)
    }
    for (int c = 0; c < 3; ++c)
    {
      sphere[3 * j + c] = x[j][c];
    }
  }
  return reflected;
}

FaceFolds foldedFaces(const MeshFaces& faces, const std::vector<double>& sphere)
{
  const std::size_t count = sphere.size() / 3;
  auto at = [&](std::int64_t i, std::size_t f) {
    if (i < 0 || std::uint64_t(i) >= count)
    {
      throw Error(std::string(Who) + ": face " + std::to_string(f) + " refers to a point id out of range.");
    }
    return coordinatesOf(sphere, std::size_t(i));
  };
  std::vector<signed char> sign(faces.FaceCount, 0);
  FaceFolds out;
  out.Faces = faces.FaceCount;
  for (std::size_t f = 0; f < faces.FaceCount; ++f)
  {
    const std::int64_t b = faces.Offsets[f], e = faces.Offsets[f + 1];
    double turn = 0;
    for (std::int64_t k = b + 1; k + 1 < e; ++k)
    {
      const SpherePoint a = at(faces.Indices[b], f), p = at(faces.Indices[k], f), q = at(faces.Indices[k + 1], f);
      turn += (p - a).cross(q - a).dot(a + p + q);
    }
    sign[f] = turn > 0 ? 1 : (turn < 0 ? -1 : 0);
    out.Positive += turn > 0;
    out.Negative += turn < 0;
  }
  const signed char majority = out.Positive >= out.Negative ? 1 : -1;
  out.OnFoldedFace.assign(count, 0);
  for (std::size_t f = 0; f < faces.FaceCount; ++f)
  {
    if (sign[f] == majority)
    {
      continue;
    }
    ++out.Folded;
    for (std::int64_t k = faces.Offsets[f]; k < faces.Offsets[f + 1]; ++k)
    {
      out.OnFoldedFace[std::size_t(faces.Indices[k])] = 1;
    }
  }
  return out;
}

SphericalMappingResult sphericalMapping(const SurfelView& surfels, const SphericalMappingOptions& o,
  const std::function<void(double)>& progress, const MeshFaces* faces)
{
  checkOptions(o);
  requirePoints(surfels, Who);
  requireNormals(surfels, Who);
  requireRadii(surfels, Who);
  if (surfels.count < 4)
  {
    throw Error(std::string(Who) + ": the input has " + std::to_string(surfels.count) +
      " surfels; a closed surface needs at least 4.");
  }
  auto report = [&](double from, double to) {
    return [&progress, from, to](double f) {
      if (progress)
      {
        progress(from + (to - from) * f);
      }
    };
  };
  SphericalMappingResult result;
  StageClock clock(result.Seconds);
  const bool sourceKnown = !(faces && faces->FaceCount > 0) && o.SourceMesh.Known;
  if (faces && faces->FaceCount > 0)
  {
    requireGenusZero(meshTopology(surfels.count, *faces), 0, "the mesh");
  }
  else if (sourceKnown)
  {
    MeshTopology t;
    t.EulerCharacteristic = o.SourceMesh.EulerCharacteristic;
    t.BoundaryEdges = o.SourceMesh.BoundaryEdges;
    t.NonManifoldEdges = o.SourceMesh.NonManifoldEdges;
    requireGenusZero(t, o.SourceMesh.Components, "the mesh the surfels were made from");
  }
  if (!(faces && faces->FaceCount > 0) && o.Bijective)
  {
    throw Error(std::string(Who) + ": Bijective needs a mesh (surfels at its vertices, with its faces): its fold-free "
      "start and its orientation guard work on triangles, and a point set has none. Switch Bijective off for point sets.");
  }
  const SurfelGraph graph = SurfelGraph::build(surfels, o.Graph, report(0.0, 0.05));
  result.NormalOrientationWarning = normalOrientationWarning(graph);
  if (graph.componentCount() != 1)
  {
    const std::string& orientation = result.NormalOrientationWarning;
    throw Error(std::string(Who) + ": the eSIG of the surfels has " + std::to_string(graph.componentCount()) +
      " connected components; spherical mapping needs one closed genus-0 surface (map each piece apart)." +
      (orientation.empty() ? "" : " " + orientation));
  }
  // The boundary-gap test is for point sets; a mesh that passed the exact check above is
  // closed, and thin or sharp parts of it can show gaps (39 of 17,495 surfels of
  // libcgal-demo's closed man.off).
  const bool checkedMesh = faces && faces->FaceCount > 0;
  // The fold measure: with faces it is exact (each face's turning on the sphere); the
  // neighbour test of foldedSurfels, all a point set has, misreads strongly compressed
  // but fold-free parts (measured, Bijective, seed 1: bunny00 6.7 % of the surfels
  // flagged with no face folded; camel 25.7 % with 0.62 % of the faces folded, 1.4 % of
  // the surfels on them, when the output was still float: 0.03 % in double).
  const auto foldedOf = [&](const std::vector<double>& sphere) {
    return checkedMesh ? foldedFaces(*faces, sphere).OnFoldedFace : foldedSurfels(graph, surfels, sphere);
  };
  const auto foldedShare = [&](const std::vector<SpherePoint>& points) {
    const std::vector<std::uint8_t> folded = foldedOf(flatten(points));
    return double(std::count(folded.begin(), folded.end(), std::uint8_t(1))) / double(points.size());
  };
  const bool checkedTopology = checkedMesh || sourceKnown;
  const std::vector<std::size_t> boundary =
    checkedTopology ? std::vector<std::size_t>() : boundarySurfels(graph, surfels, o.BoundaryGapDegrees);
  const std::size_t rim = rimSurfelCount(surfels, boundary);
  const std::size_t allowed = std::max<std::size_t>(8, surfels.count / 500);
  const std::string gap = " whose eSIG neighbours and the disks reaching theirs leave an angular gap wider than " +
    std::to_string(int(o.BoundaryGapDegrees)) + " degrees around them";
  if (rim > allowed)
  {
    throw Error(std::string(Who) + ": " + std::to_string(rim) + " of " + std::to_string(surfels.count) +
      " surfels lie on the rim of a hole (groups of " + std::to_string(RimGroup) + " or more surfels" + gap +
      "): the surface has holes or is open; spherical mapping needs a closed genus-0 surface.");
  }
  if (!checkedTopology)
  {
    // Too few surfels for the rim test's groups can still lie flat (5 in a row mapped,
    // "100 % folded"): a closed surface encloses a volume.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    double largest = 0; // coordinate, for the float rounding of a flat set far out
    for (std::size_t i = 0; i < surfels.count; ++i)
    {
      const Eigen::Vector3d p = Eigen::Vector3f(surfels.points + 3 * i).cast<double>();
      mean += p;
      largest = std::max(largest, p.cwiseAbs().maxCoeff());
    }
    mean /= double(surfels.count);
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < surfels.count; ++i)
    {
      const Eigen::Vector3d d = Eigen::Vector3f(surfels.points + 3 * i).cast<double>() - mean;
      covariance += d * d.transpose();
    }
    // Root-mean-square spread along the principal axes, thinnest first.
    const Eigen::Vector3d spread =
      (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance / double(surfels.count)).eigenvalues())
        .cwiseMax(0.0)
        .cwiseSqrt();
    if (!(spread[0] > std::max(1e-6 * spread[2], 8 * double(std::numeric_limits<float>::epsilon()) * largest)))
    {
      throw Error(std::string(Who) + ": the surfels lie in one plane (or on a line), so they enclose no volume "
        "and sample no closed surface.");
    }
  }
  if (boundary.size() > allowed)
  {
    result.GapWarning = std::string(Who) + ": " + std::to_string(boundary.size()) + " of " +
      std::to_string(surfels.count) + " surfels look like boundary surfels (surfels" + gap + "), but only " +
      std::to_string(rim) + " lie in groups of " + std::to_string(RimGroup) + " or more, as the rim of a hole " +
      "would. The tips of spikes and thin pleats of a closed surface make such small groups, and so do small " +
      "holes: if the surface has holes, the map is not meaningful.";
  }
  clock.lap("graph");

  const bool dense = o.Method == SphericalMappingMethod::Dense;
  GeodesicData data =
    measureGeodesics(graph, o, dense, checkedTopology ? 0 : o.HandleSources, report(0.05, 0.55));
  // The handle test of point sets sweeps the fields of the first references, which are
  // far apart: from the first alone it warns on 13 of the 25 libcgal-demo sets with
  // handles, from the first six on 19 (BenchPointSetTopology). A warning, not an error,
  // since the test also sees bridges of the graph (LevelSetHandles.h).
  std::vector<LevelSetHandle> handles(data.HandleFields.size());
  parallelItems(handles.size(), [&](std::size_t k) { handles[k] = findLevelSetHandle(graph, data.HandleFields[k]); });
  std::vector<std::vector<double>>().swap(data.HandleFields); // 48 MB at 1 M surfels
  for (std::size_t k = 0; k < handles.size(); ++k)
  {
    const LevelSetHandle& handle = handles[k];
    if (handle.Found)
    {
      char text[400];
      std::snprintf(text, sizeof text,
        "the eSIG looks like a surface with a handle: the distance front from surfel %u splits, at %.0f %% of its "
        "largest distance, into two loops around one piece of the rest (near (%.3g, %.3g, %.3g) and (%.3g, %.3g, "
        "%.3g)).", unsigned(data.References[k]), 100 * handle.Fraction, handle.Fronts[0][0], handle.Fronts[0][1],
        handle.Fronts[0][2], handle.Fronts[1][0], handle.Fronts[1][1], handle.Fronts[1][2]);
      result.HandleWarning = std::string(Who) + ": " + text +
        " A genus-0 surface has none: either the surface has one, and no fold-free map exists, or the graph bridges "
        "two parts that nearly touch, and the distances run across the bridge (Surfel Graph shows its edges there).";
      break;
    }
  }
  const std::size_t N = data.N, n = data.n;
  result.References.assign(data.References.begin(), data.References.end());
  result.ErrorSamples.assign(data.ErrorSamples.begin(), data.ErrorSamples.end());
  result.DistanceScale = data.Scale;
  clock.lap("distances");

  // Step 1.
  std::vector<float> delta(data.BetweenReferences);
  for (float& d : delta)
  {
    d = static_cast<float>(d / data.Scale);
  }
  // Step 2 from the references placed by step 1.
  const std::size_t nearest = std::min(NearestCount, n);
  auto interpolateAll = [&](const std::vector<SpherePoint>& refs) {
    std::vector<SpherePoint> x(N);
    parallelChunks(N, [&](std::size_t begin, std::size_t end, unsigned) {
      for (std::size_t j = begin; j < end; ++j)
      {
        x[j] = interpolate(&data.NearestDistance[j * NearestCount], &data.NearestReference[j * NearestCount],
          nearest, refs);
      }
    });
    for (std::size_t k = 0; k < n; ++k)
    {
      x[data.References[k]] = refs[k];
    }
    return x;
  };
  // Steps 1 and 2; Dense from each of its first levels, keeping the start of lowest S_D.
  // The weights of S_D depend only on the distances, so one refinement object (bound to
  // x) measures every start and then runs steps 3-6.
  std::vector<SpherePoint> x;
  std::optional<DenseRefinement> refinement;
  if (dense)
  {
    refinement.emplace(data, graph, x, o.CellWeights, o.ErrorWeights);
  }
  double startStress = std::numeric_limits<double>::infinity();
  std::size_t firstPlaced = 0;
  // Bijective replaces steps 3-6 and starts from an embedding of its own: one start does.
  const std::vector<std::size_t> levels = !dense ? SquareFirstLevels
    : o.Bijective                              ? std::vector<std::size_t>{ DenseFirstLevels.front() }
                                               : DenseFirstLevels;
  for (const std::size_t level : levels)
  {
    if (std::min(n, level) == firstPlaced)
    {
      continue; // n at most the smaller level: the same start again
    }
    firstPlaced = std::min(n, level);
    int iterations = 0;
    std::vector<SpherePoint> best = interpolateAll(placeReferences(delta, n, level, o, iterations));
    result.ConjugateGradientIterations += iterations;
    best.swap(x); // x: this start; best: the best one before it (none at first)
    const double stress = levels.size() > 1 ? refinement->stress() : 0.0;
    if (best.empty() || stress < startStress)
    {
      startStress = stress;
    }
    else
    {
      x.swap(best);
    }
  }
  if (progress)
  {
    progress(0.62);
  }
  clock.lap("steps1and2");

  if (dense)
  {
    // Steps 3-5. Gauss-Newton needs more steps from the interpolated start than later,
    // when every surfel starts next to its optimum.
    //
    // The relaxation (steps 4-5) lowers S_D but can raise the mapping error: the
    // references then fit the surfels that were placed from them, and the pairs between
    // non-reference surfels, which S_D does not see, get worse (measured, eq. 3.3 with
    // n = 100: bunny00 0.1815 after step 3, 0.1839 / 0.1861 / 0.1907 after 1 / 2 / 3
    // relaxations, while S_D fell 0.1909 -> 0.1878). So each relaxation round is checked
    // against the validation samples V (eq. 3.3 on fields apart from S_r) and undone,
    // ending the iteration, when it raised their error; rounds go on while the stress
    // and that error drop.
    DenseRefinement& refine = *refinement;
    auto step3 = [&] {
      if (o.Iterations > 0)
      {
        const std::vector<SpherePoint> started = x;
        refine.fitNonReferences(20);
        if (o.CellWeights || o.ErrorWeights)
        {
          refine.carryReferences(started);
        }
      }
    };
    // Steps 4-6 from x, reporting progress over [from, to]; the clock takes their stages
    // (with step 3's) when `lap`.
    auto steps4to6 = [&](double from, double to, bool lap) {
      double stress = refine.stress();
      double check = refine.validationError();
      result.ValidationError = check;
      result.OuterIterations = 0;
      result.RelaxationRejected = false;
      result.PartnerRoundsKept = 0;
      result.PartnerRejected = false;
      std::vector<SpherePoint> before;
      // Ends a round: reports `done`, and undoes the round since `before` when it raised
      // the held-out error (never without V).
      auto undoneIfWorse = [&](double done, double newCheck, bool& rejected) {
        if (progress)
        {
          progress(from + (to - from) * done);
        }
        if (data.ValidationSamples.empty() || newCheck <= check)
        {
          return false;
        }
        x = before;
        rejected = true;
        return true;
      };
      for (int it = 0; it < o.Iterations; ++it)
      {
        before = x;
        refine.fitReferences(2); // step 4
        refine.fitNonReferences(5);
        refine.turnAndHoldPoles(o.PoleAngle); // step 5
        refine.fitReferences(2);
        refine.fitNonReferences(5);
        refine.releaseAll();
        refine.turnBack();
        refine.fitNonReferences(5); // step 3 again, the pole surfels too
        const double newStress = refine.stress();
        const double newCheck = refine.validationError();
        if (undoneIfWorse(0.9 * double(it + 1) / double(o.Iterations), newCheck, result.RelaxationRejected))
        {
          break;
        }
        result.OuterIterations = it + 1;
        const bool settled = stress - newStress <= o.Tolerance * stress &&
          (data.ValidationSamples.empty() || check - newCheck <= o.Tolerance * check);
        stress = newStress;
        check = newCheck;
        result.ValidationError = check;
        if (settled)
        {
          break;
        }
      }
      if (lap)
      {
        clock.lap("steps3to5");
      }
      // Step 6, each round checked on V like the relaxation; not with Iterations 0, which
      // stops after step 2.
      for (int round = 0; o.Iterations > 0 && round < o.PartnerRounds && o.PartnerCount > 0; ++round)
      {
        before = x;
        refine.fitPartners(o.PartnerCount, o.Seed * 0x100000001b3ull + std::uint64_t(round));
        const double newCheck = refine.validationError();
        if (undoneIfWorse(0.9 + 0.1 * double(round + 1) / double(o.PartnerRounds), newCheck, result.PartnerRejected))
        {
          break;
        }
        result.PartnerRoundsKept = round + 1;
        check = newCheck;
        result.ValidationError = check;
      }
      if (lap)
      {
        clock.lap("step6");
      }
    };
    // The fold-free map of a mesh (Bijective, and the mesh start below), with the
    // weights of the Dense fits.
    auto bijectiveProblem = [&] {
      BijectiveProblem problem;
      problem.N = N;
      problem.n = n;
      problem.References = data.References.data();
      problem.ToReferences = data.ToReferences.data();
      problem.Scale = data.Scale;
      problem.ReferenceCell = refine.cells().data();
      problem.VertexWeight = refine.weights().data();
      problem.Points = surfels.points;
      problem.FaceOffsets = faces->Offsets;
      problem.FaceIndices = faces->Indices;
      problem.FaceCount = faces->FaceCount;
      return problem;
    };
    // Puts the map into x; returns its statistics.
    auto bijectiveMap = [&](const BijectiveProblem& problem, int rounds, double from, double to) {
      BijectiveOptions bo;
      bo.Rounds = rounds;
      bo.PartnerCount = std::min(bo.PartnerCount, o.PartnerCount); // 0 switches partners off, as for step 6
      bo.Seed = o.Seed * 0x100000001b3ull;
      BijectiveResult mapped = bijectiveSphericalMap(problem, bo, report(from, to));
      x = std::move(mapped.X);
      mapped.X.clear();
      return mapped;
    };
    if (o.Bijective)
    {
      // Replaces steps 3-6, whose folded optimum it cannot start from (the stress would
      // have to unfold ears and limbs through their rims); FoldRepair has nothing to do.
      const BijectiveProblem problem = bijectiveProblem();
      const BijectiveResult mapped = bijectiveMap(problem, o.BijectiveRounds, 0.62, 0.99);
      result.Bijective = true;
      result.InvertedTriangles = countInvertedTriangles(problem, x);
      result.ValidationError = refine.validationError();
      clock.lap("bijective");
      // Its parts, within "bijective" (not further stages).
      result.Seconds.emplace_back("bijective_start", mapped.StartSeconds);
      result.Seconds.emplace_back("bijective_targets", mapped.TargetSeconds);
      result.Seconds.emplace_back("bijective_joint_moves", mapped.JointSeconds);
      result.Seconds.emplace_back("bijective_sweeps", mapped.SweepSeconds);
      result.Seconds.emplace_back("bijective_crushed_sweeps", mapped.CrushedSeconds);
      result.BijectiveJointAttempts = mapped.JointAttempts;
      result.BijectiveCrushedVisits = mapped.CrushedVisits;
    }
    else
    {
      const bool meshStart = faces && faces->FaceCount > 0 && o.MeshStartRounds > 0 && o.Iterations > 0;
      step3();
      steps4to6(0.62, meshStart ? 0.85 : 0.99, true);
      if (meshStart)
      {
        // The mesh start (see the top): a few rounds of the fold-free map, then step 3;
        // steps 4-6 only when that alone is already below the first result's S_D (a
        // better basin), and kept when they end lower still, V not higher.
        const std::vector<SpherePoint> first = x;
        const double firstStress = refine.stress();
        const SphericalMappingResult firstResult = result;
        try
        {
          bijectiveMap(bijectiveProblem(), o.MeshStartRounds, 0.85, 0.9);
          step3();
          if (refine.stress() < firstStress)
          {
            steps4to6(0.9, 0.99, false);
            // The held-out error too: a lower S_D alone can map worse (see steps 4-5).
            result.MeshStartKept = refine.stress() < firstStress &&
              (data.ValidationSamples.empty() || result.ValidationError <= firstResult.ValidationError);
          }
        }
        catch (const Error&)
        {
          // A mesh the exact checks pass but the fold-free map cannot start from (a
          // vertex on no face): the first result stands.
          result.MeshStartKept = false;
        }
        if (!result.MeshStartKept)
        {
          x = first;
          result = firstResult;
        }
        clock.lap("mesh_start");
      }
      if (o.FoldRepair)
      {
        // Untangling only, as for the baseline: proposals from step 4's fits, tried first,
        // gained nothing in eq. 3.3 under the guard (bunny00 .2260 vs .2262) and left
        // more faces folded (2.82 % vs 2.45 %; camel 13.7 vs 13.2 %, homer 7.5 vs 6.7 %)
        // at 3x the time: every step toward lower stress folds a fan, the stress
        // preferring the mirrored patch.
        result.FoldedFractionBeforeRepair = foldedShare(x);
        result.PatchesReflected = runFoldRepair(graph, surfels, x, o.FoldRepairRounds);
        result.FoldRepaired = true;
        result.ValidationError = refine.validationError();
        clock.lap("foldrepair");
      }
    }
    result.Stress = refine.stress();
  }
  else
  {
    std::vector<SpherePoint> refs(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      refs[k] = x[data.References[k]];
    }
    result.Stress = referenceStress(refs, delta);
    if (o.FoldRepair)
    {
      result.FoldedFractionBeforeRepair = foldedShare(x);
      result.PatchesReflected = runFoldRepair(graph, surfels, x, o.FoldRepairRounds);
      result.FoldRepaired = true;
      clock.lap("foldrepair");
    }
  }

  result.SphereCoordinates = flatten(x);
  mappingErrors(data, x, result);
  result.Folded = foldedOf(result.SphereCoordinates);
  std::size_t folded = 0;
  for (std::uint8_t f : result.Folded)
  {
    folded += f;
  }
  result.FoldedFraction = double(folded) / double(N);
  if (!result.FoldRepaired)
  {
    result.FoldedFractionBeforeRepair = result.FoldedFraction;
  }
  clock.lap("evaluation");
  if (progress)
  {
    progress(1.0);
  }
  return result;
}
} // namespace surfelkit
