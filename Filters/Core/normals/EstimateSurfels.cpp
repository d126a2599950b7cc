// SPDX-License-Identifier: BSD-3-Clause
#include "normals/EstimateSurfels.h"

#include "common/Error.h"
#include "common/KdTree.h"
#include "common/MortonOrder.h"
#include "common/Parallel.h"
#include "common/Validate.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numeric>
#include <utility>
#include <string>
#include <vector>

namespace surfelkit
{
namespace
{
const char* const Who = "EstimateSurfels";

struct Duplicate
{
  std::size_t first = std::numeric_limits<std::size_t>::max();
  std::size_t second = 0;
};

// Orients all normals consistently per component of the symmetric kNN graph and
// returns each point's component id.
std::vector<std::uint32_t> propagateOrientation(const float* points, std::size_t n,
  const std::vector<std::uint32_t>& knn, std::size_t k, std::vector<float>& normals, std::size_t& components)
{
  // Reverse kNN lists, so that the graph is symmetric (j may be i's neighbour, not vice versa).
  std::vector<std::uint32_t> reverseStart(n + 1, 0), reverse;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t m = 0; m < k; ++m)
    {
      if (knn[i * k + m] != i)
      {
        ++reverseStart[knn[i * k + m] + 1];
      }
    }
  }
  std::partial_sum(reverseStart.begin(), reverseStart.end(), reverseStart.begin());
  reverse.resize(reverseStart[n]);
  {
    std::vector<std::uint32_t> fill(reverseStart.begin(), reverseStart.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
    {
      for (std::size_t m = 0; m < k; ++m)
      {
        const std::uint32_t j = knn[i * k + m];
        if (j != i)
        {
          reverse[fill[j]++] = static_cast<std::uint32_t>(i);
        }
      }
    }
  }

  // Prim's order with a bucket queue instead of a heap: candidates are binned by
  // sqrt(1 - |n_from . n_to|) (monotone in the angle between the normals' lines, about
  // angle / sqrt(2) for small angles), so push and pop are O(1). Within a bin the order is
  // last in, first out; 512 bins resolve the angle to about 0.25 degrees near parallel.
  constexpr std::size_t bins = 512;
  struct Candidate
  {
    std::uint32_t to;
    std::uint32_t from;
  };
  std::vector<std::vector<Candidate>> frontier(bins);
  std::size_t lowest = bins;
  const std::uint32_t unseen = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> component(n, unseen);
  auto dot = [&](std::size_t a, std::size_t b) {
    return normals[3 * a] * normals[3 * b] + normals[3 * a + 1] * normals[3 * b + 1] +
      normals[3 * a + 2] * normals[3 * b + 2];
  };
  auto reach = [&](std::uint32_t from) {
    auto offer = [&](std::uint32_t to) {
      if (component[to] == unseen)
      {
        const float gap = std::sqrt(std::max(0.f, 1.f - std::abs(dot(from, to))));
        const std::size_t bin = std::min(bins - 1, static_cast<std::size_t>(gap * bins));
        frontier[bin].push_back({ to, from });
        lowest = std::min(lowest, bin);
      }
    };
    for (std::size_t m = 0; m < k; ++m)
    {
      offer(knn[from * k + m]);
    }
    for (std::uint32_t r = reverseStart[from]; r < reverseStart[from + 1]; ++r)
    {
      offer(reverse[r]);
    }
  };
  auto pop = [&](Candidate& next) {
    while (lowest < bins && frontier[lowest].empty())
    {
      ++lowest;
    }
    if (lowest == bins)
    {
      return false;
    }
    next = frontier[lowest].back();
    frontier[lowest].pop_back();
    return true;
  };

  // Visiting seeds from the top down makes every component's seed its highest point.
  std::vector<std::uint32_t> byHeight(n);
  std::iota(byHeight.begin(), byHeight.end(), 0u);
  std::sort(byHeight.begin(), byHeight.end(),
    [&](std::uint32_t a, std::uint32_t b) { return points[3 * a + 2] > points[3 * b + 2]; });
  components = 0;
  for (std::uint32_t seed : byHeight)
  {
    if (component[seed] != unseen)
    {
      continue;
    }
    const auto id = static_cast<std::uint32_t>(components++);
    if (normals[3 * seed + 2] < 0)
    {
      for (int c = 0; c < 3; ++c)
      {
        normals[3 * seed + c] = -normals[3 * seed + c];
      }
    }
    component[seed] = id;
    reach(seed);
    Candidate next;
    while (pop(next))
    {
      if (component[next.to] != unseen)
      {
        continue;
      }
      if (dot(next.from, next.to) < 0)
      {
        for (int c = 0; c < 3; ++c)
        {
          normals[3 * next.to + c] = -normals[3 * next.to + c];
        }
      }
      component[next.to] = id;
      reach(next.to);
    }
  }
  return component;
}

void orientOutward(const float* points, std::size_t n, const std::vector<std::uint32_t>& component,
  std::size_t components, const std::vector<float>& radii, std::vector<float>& normals)
{
  std::vector<Eigen::Vector3d> centroid(components, Eigen::Vector3d::Zero());
  std::vector<double> weight(components, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double a = double(radii[i]) * radii[i];
    centroid[component[i]] += a * Eigen::Vector3d(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
    weight[component[i]] += a;
  }
  for (std::size_t c = 0; c < components; ++c)
  {
    centroid[c] /= weight[c];
  }
  std::vector<double> flux(components, 0.0), scale(components, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double a = double(radii[i]) * radii[i];
    const Eigen::Vector3d d =
      Eigen::Vector3d(points[3 * i], points[3 * i + 1], points[3 * i + 2]) - centroid[component[i]];
    flux[component[i]] += a * d.dot(Eigen::Vector3d(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]));
    scale[component[i]] += a * d.norm();
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (flux[component[i]] < -0.01 * scale[component[i]])
    {
      for (int c = 0; c < 3; ++c)
      {
        normals[3 * i + c] = -normals[3 * i + c];
      }
    }
  }
}

// The unit normal at point i of the quadric height field fitted over the plane of normal
// `plane` through it (see EstimateSurfels.h), on the same side as `plane`; `plane` itself
// when the neighbours do not determine the quadric.
Eigen::Vector3d quadricNormal(const float* points, std::size_t i, const std::uint32_t* ids, std::size_t count,
  const Eigen::Vector3d& plane)
{
  const Eigen::Vector3d origin(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
  const Eigen::Vector3d e1 = plane.unitOrthogonal(), e2 = plane.cross(e1);
  // Coordinates scaled by the neighbourhood's extent, so that the normal equations are
  // well conditioned at any model size.
  double extent = 0;
  for (std::size_t m = 0; m < count; ++m)
  {
    const float* q = points + 3 * ids[m];
    extent = std::max(extent, (Eigen::Vector3d(q[0], q[1], q[2]) - origin).norm());
  }
  if (!(extent > 0))
  {
    return plane;
  }
  Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero();
  for (std::size_t m = 0; m < count; ++m)
  {
    const float* q = points + 3 * ids[m];
    const Eigen::Vector3d d = (Eigen::Vector3d(q[0], q[1], q[2]) - origin) / extent;
    const double x = d.dot(e1), y = d.dot(e2);
    Eigen::Matrix<double, 6, 1> row;
    row << x * x, x * y, y * y, x, y, 1.0;
    ata.noalias() += row * row.transpose();
    atb.noalias() += row * d.dot(plane);
  }
  Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(ata);
  lu.setThreshold(1e-9); // relative to the largest pivot: the coordinates are scaled to at most 1
  if (lu.rank() < 6)
  {
    return plane;
  }
  const Eigen::Matrix<double, 6, 1> coefficients = lu.solve(atb);
  const Eigen::Vector3d normal = (plane - coefficients[3] * e1 - coefficients[4] * e2).normalized();
  // Where the neighbours lie on one side (a rim) the slope at the point is an
  // extrapolation, and noise can tilt it far: a quadric normal over 30 degrees from the
  // plane's is not trusted (50 % noise on an open cylinder: largest error 65 degrees
  // without this, 49 with it, against 34 for the plane; means 6.8, 6.7 and 12.3).
  const double cos30 = 0.8660254037844386;
  return normal.allFinite() && normal.dot(plane) >= cos30 ? normal : plane;
}
} // namespace

namespace
{
// sqrt(lambda_0 / lambda_1) of the covariance of the points ids[0 .. count) (1 when
// lambda_1 = 0: collinear neighbours leave the plane's normal arbitrary, as thick as can
// be), and the eigen decomposition for the caller's normal.
double neighbourhoodThickness(const float* points, const std::uint32_t* ids, std::size_t count,
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>& solver)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t m = 0; m < count; ++m)
  {
    const float* q = points + 3 * ids[m];
    mean += Eigen::Vector3d(q[0], q[1], q[2]);
  }
  mean /= double(count);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t m = 0; m < count; ++m)
  {
    const float* q = points + 3 * ids[m];
    const Eigen::Vector3d d = Eigen::Vector3d(q[0], q[1], q[2]) - mean;
    covariance.noalias() += d * d.transpose();
  }
  // The closed-form 3x3 solver: eigenvalues ascending, so column 0 is the normal.
  solver.computeDirect(covariance);
  const Eigen::Vector3d spread = solver.eigenvalues();
  return spread[1] > 0 ? std::sqrt(std::max(0.0, spread[0]) / spread[1]) : 1.0;
}

// NeighborCount 0: the smallest of 10, 20, 40, 80, 160 (those at most n / 8, so that a
// neighbourhood stays a small part of the shape; 10 always) whose median thickness over
// up to 2,000 points spread through the Morton order is at most the warning's 0.6; where
// none is, the thinnest. Noise of about the spacing reads thick at first and thinner
// only past a few dozen neighbours (sphere_20k.xyz: 0.67 at 10, 0.70 at 40, 0.59 at 80),
// so every candidate is probed rather than stopping at the first rise.
std::size_t automaticNeighborCount(const float* points, std::size_t n, const KdTree& tree, bool& passed)
{
  passed = true;
  std::vector<std::size_t> candidates = { 10 };
  for (std::size_t k = 20; k <= 160 && k <= n / 8; k *= 2)
  {
    candidates.push_back(k);
  }
  const std::size_t samples = std::min<std::size_t>(n, 2000);
  std::vector<std::vector<float>> thickness(candidates.size(), std::vector<float>(samples));
  parallelChunks(samples, [&](std::size_t begin, std::size_t end, unsigned) {
    std::vector<std::uint32_t> ids(candidates.back());
    std::vector<float> d2(candidates.back());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    for (std::size_t s = begin; s < end; ++s)
    {
      const std::size_t i = s * n / samples;
      const std::size_t found = tree.knn(points + 3 * i, candidates.back(), ids.data(), d2.data());
      for (std::size_t c = 0; c < candidates.size(); ++c)
      {
        thickness[c][s] = float(neighbourhoodThickness(points, ids.data(), std::min(found, candidates[c]), solver));
      }
    }
  });
  std::size_t best = 0;
  float bestMedian = std::numeric_limits<float>::infinity();
  for (std::size_t c = 0; c < candidates.size(); ++c)
  {
    std::nth_element(thickness[c].begin(), thickness[c].begin() + samples / 2, thickness[c].end());
    const float median = thickness[c][samples / 2];
    if (median <= 0.6f)
    {
      return candidates[c];
    }
    if (median < bestMedian)
    {
      bestMedian = median;
      best = c;
    }
  }
  passed = false;
  return candidates[best];
}
} // namespace

SurfelSet estimateSurfels(const SurfelView& cloud, const EstimateSurfelsOptions& options,
  const std::function<void(double)>& progress, EstimateSurfelsReport* diagnostics)
{
  requirePoints(cloud, Who);
  if (options.NeighborCount < 3 && options.NeighborCount != 0)
  {
    throw Error(std::string(Who) + ": the neighbour count must be at least 3 (or 0: chosen from the points), got " +
      std::to_string(options.NeighborCount) + ".");
  }
  if (options.RadiusNeighbor < 1)
  {
    throw Error(std::string(Who) + ": the radius neighbour must be at least 1, got " +
      std::to_string(options.RadiusNeighbor) + ".");
  }
  const std::size_t n = cloud.count;
  const bool automatic = options.NeighborCount == 0;
  const std::size_t fewestNeighbours = automatic ? 10 : std::size_t(options.NeighborCount); // the smallest candidate
  const std::size_t kr = static_cast<std::size_t>(options.RadiusNeighbor);
  if (n < fewestNeighbours || n < kr + 1)
  {
    throw Error(std::string(Who) + ": the input has " + std::to_string(n) + " points, fewer than the " +
      std::to_string(std::max(fewestNeighbours, kr + 1)) + " the neighbourhoods need.");
  }
  if (n > std::numeric_limits<std::uint32_t>::max() - 1)
  {
    throw Error(std::string(Who) + ": more than 2^32 - 2 points are not supported.");
  }
  const auto report = [&](double f) {
    if (progress)
    {
      progress(f);
    }
  };

  // All the work runs on a spatially sorted copy; results go back to input order at the end.
  const std::vector<std::uint32_t> order = mortonOrder(cloud.points, n);
  std::vector<float> sorted(3 * n);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::copy(cloud.points + 3 * order[i], cloud.points + 3 * order[i] + 3, sorted.begin() + 3 * i);
  }
  const float* points = sorted.data();
  const KdTree tree(points, n);
  bool samplePassed = false; // NeighborCount 0: a candidate read under 0.6 on the sample
  const std::size_t k =
    automatic ? automaticNeighborCount(points, n, tree, samplePassed) : std::size_t(options.NeighborCount);
  report(0.1);

  std::vector<float> normals(3 * n), radii(n);
  // The quadric has 6 coefficients; 18 points fit it stably on clean curved samplings
  // (sphere926.pwn: 10 give 0.79 degrees mean error, 18 give 0.045, 30 give 0.073).
  const std::size_t quadricPoints = std::min(std::max<std::size_t>(k, 18), n);
  const bool quadric = options.Fit == NormalFit::Quadric;
  const std::size_t query = std::max({ k, kr + 1, quadric ? quadricPoints : std::size_t(0) });
  std::vector<std::uint32_t> knn(n * k);
  std::vector<float> thickness(n); // see EstimateSurfelsReport::MedianThickness
  std::vector<Duplicate> duplicates(workerCount(n));

  parallelChunks(n, [&](std::size_t begin, std::size_t end, unsigned thread) {
    std::vector<std::uint32_t> ids(query);
    std::vector<float> d2(query);
    for (std::size_t i = begin; i < end; ++i)
    {
      tree.knn(points + 3 * i, query, ids.data(), d2.data());
      for (std::size_t m = 0; m < query && d2[m] == 0.f; ++m)
      {
        if (ids[m] != i)
        {
          const std::size_t a = std::min(order[i], order[ids[m]]), b = std::max(order[i], order[ids[m]]);
          if (a < duplicates[thread].first)
          {
            duplicates[thread] = { a, b };
          }
        }
      }
      std::copy(ids.begin(), ids.begin() + k, knn.begin() + i * k);
      // Sorted by distance, with the point itself first (no duplicates): entry kr is the
      // kr-th nearest other point.
      radii[i] = std::sqrt(d2[kr]);

      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
      thickness[i] = static_cast<float>(neighbourhoodThickness(points, ids.data(), k, solver));
      Eigen::Vector3d normal = solver.eigenvectors().col(0).normalized();
      if (quadric)
      {
        normal = quadricNormal(points, i, ids.data(), quadricPoints, normal);
      }
      for (int c = 0; c < 3; ++c)
      {
        normals[3 * i + c] = static_cast<float>(normal[c]);
      }
    }
  });
  const auto firstDuplicate = std::min_element(duplicates.begin(), duplicates.end(),
    [](const Duplicate& a, const Duplicate& b) { return a.first < b.first; });
  if (firstDuplicate->first < n)
  {
    throw Error(std::string(Who) + ": points " + std::to_string(firstDuplicate->first) + " and " +
      std::to_string(firstDuplicate->second) +
      " are at the same position; remove duplicate points first (e.g. with 'Clean', which keeps only points that "
      "cells use: give bare points vertex cells with 'Convert To Point Cloud' first)." + roundingNote(cloud));
  }
  report(0.6);
  if (diagnostics)
  {
    diagnostics->NeighborCountUsed = int(k);
    std::nth_element(thickness.begin(), thickness.begin() + n / 2, thickness.end());
    diagnostics->MedianThickness = thickness[n / 2];
    diagnostics->Warning.clear();
    if (diagnostics->MedianThickness > 0.6)
    {
      char shown[16];
      std::snprintf(shown, sizeof shown, "%.2f", diagnostics->MedianThickness);
      diagnostics->Warning = std::string(Who) + ": the normals are unreliable: the neighbourhoods of " +
        (automatic ? "the " + std::to_string(k) + " points chosen for NeighborCount 0 (automatic)"
                   : "NeighborCount " + std::to_string(k) + " points") +
        " are " + shown +
        " times as thick across their PCA planes as they are wide at the median (clean scans read under 0.1, "
        "coarse meshes under 0.45). Either the points scatter across the surface by about their spacing (noise), "
        "or they are too few to sample its shape. " +
        (automatic && !samplePassed
            ? std::string("Every count NeighborCount 0 tries (10 up to 160, at most an eighth of the points) read "
                          "thicker on its sample of the points, and this one the thinnest, so more neighbours do not "
                          "help here: likely the points are too few for the detail of the shape.")
         : automatic
            ? std::string("NeighborCount 0 chose this count on a sample of the points, where it read thinner; for "
                          "noise, a larger NeighborCount may still help.")
                   : std::string("For noise, raise NeighborCount (or set 0 to choose): on libcgal-demo's "
                                 "sphere_20k.xyz, 120 instead of 10 takes the normals from 42 to 4 degrees off at "
                                 "the median (the warning clears near 80), and NeighborCount 0 chooses 80 there."));
    }
  }

  std::size_t components = 0;
  const std::vector<std::uint32_t> component = propagateOrientation(points, n, knn, k, normals, components);
  report(0.9);
  if (options.OrientOutward)
  {
    orientOutward(points, n, component, components, radii, normals);
  }

  SurfelSet out;
  out.points.assign(cloud.points, cloud.points + 3 * n);
  out.normals.resize(3 * n);
  out.radii.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::copy(normals.begin() + 3 * i, normals.begin() + 3 * i + 3, out.normals.begin() + 3 * order[i]);
    out.radii[order[i]] = radii[i];
  }
  report(1.0);
  return out;
}
} // namespace surfelkit
