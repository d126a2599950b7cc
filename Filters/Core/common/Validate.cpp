// SPDX-License-Identifier: BSD-3-Clause
#include "Validate.h"

#include "Error.h"

#include <algorithm>
#include <cmath>

namespace surfelkit
{
namespace
{
// The points' bounding box (NaN when a coordinate is not finite): its diagonal, and how
// far its centre lies from the origin.
struct Bounds
{
  double diagonal, centreDistance;
};

Bounds bounds(const SurfelView& s)
{
  double low[3] = { s.points[0], s.points[1], s.points[2] }, high[3] = { low[0], low[1], low[2] };
  for (std::size_t i = 0; i < 3 * s.count; ++i)
  {
    low[i % 3] = std::min(low[i % 3], double(s.points[i]));
    high[i % 3] = std::max(high[i % 3], double(s.points[i]));
  }
  double d2 = 0, c2 = 0;
  for (int k = 0; k < 3; ++k)
  {
    d2 += (high[k] - low[k]) * (high[k] - low[k]);
    c2 += 0.25 * (high[k] + low[k]) * (high[k] + low[k]);
  }
  return { std::sqrt(d2), std::sqrt(c2) };
}

// Surfels are stored in single precision, which rounds a coordinate by up to 6e-8 of its
// size: a model lying far from the origin for its size loses its shape (measured, the
// unit sphere moved by 1e5: geodesics 0.25 % short and the eSIG changed; by 1e6: points
// 0.067 apart read as duplicates). Within 1e4 diagonals the rounding stays under 6e-4 of
// the diagonal, which the unit sphere moved by 1e4 measured as 7e-5 on its geodesics;
// dense sets can still round points together there (bunny00 moved by 1e4, 6e3
// diagonals, surfelized to 100,000), which roundingNote then explains.
constexpr double MaxCentreDistance = 1e4;
} // namespace

void requirePoints(const SurfelView& s, const std::string& who, const std::string& hint)
{
  if (s.count == 0 || !s.points)
  {
    throw Error(who + ": the input has no points.");
  }
  for (std::size_t i = 0; i < 3 * s.count; ++i)
  {
    if (!std::isfinite(s.points[i]))
    {
      throw Error(who + ": point " + std::to_string(i / 3) + " has a NaN or infinite coordinate" +
        (hint.empty() ? std::string(".") : "; " + hint + "."));
    }
  }
  const auto [diagonal, centreDistance] = bounds(s);
  if (diagonal > 1e18 || (diagonal > 0.0 && diagonal < 1e-15))
  {
    throw Error(who + ": the points span a bounding-box diagonal of " + shortNumber(diagonal) +
      ", outside 1e-15 .. 1e18, where squared distances in single precision overflow or underflow; " +
      (hint.empty() ? std::string("rescale the input (a Transform filter)") : hint) + ".");
  }
  if (diagonal > 0.0 && centreDistance > MaxCentreDistance * diagonal)
  {
    throw Error(who + ": the points lie " + shortNumber(centreDistance / diagonal) +
      " times their bounding-box diagonal from the origin, where single precision (the surfels' storage) rounds "
      "their coordinates by up to " + shortNumber(6e-8 * centreDistance / diagonal) + " of the diagonal, and "
      "geodesics and graphs lose the model's shape; move it towards the origin first (e.g. a Transform filter "
      "translating by minus its centre, " + shortNumber(centreDistance) + " away).");
  }
}

std::string roundingNote(const SurfelView& s)
{
  if (s.count < 2 || !s.points)
  {
    return {};
  }
  const auto [diagonal, centreDistance] = bounds(s);
  if (!(centreDistance > 100.0 * diagonal))
  {
    return {};
  }
  return " The points lie " + shortNumber(centreDistance / diagonal) + " times their bounding-box diagonal from the " +
    "origin, where single precision (the surfels' storage) rounds coordinates by up to " +
    shortNumber(6e-8 * centreDistance / diagonal) + " of the diagonal: points apart in the input can become one. " +
    "Moving the model towards the origin (a Transform filter) keeps them apart.";
}

void requireNormals(const SurfelView& s, const std::string& who, const std::string& hint)
{
  if (!s.normals)
  {
    throw Error(who + ": the input has no 'Normals' point array of 3 components; " + hint + ".");
  }
  for (std::size_t i = 0; i < s.count; ++i)
  {
    const float* n = s.normals + 3 * i;
    const double len2 = double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2];
    if (!std::isfinite(len2) || len2 < 1e-12)
    {
      throw Error(who + ": the normal of point " + std::to_string(i) +
        " is zero-length or not finite; " + hint + ".");
    }
  }
}

void requireRadii(const SurfelView& s, const std::string& who, const std::string& hint)
{
  if (!s.radii)
  {
    throw Error(who + ": the input has no 'Radius' point array of 1 component; " + hint + ".");
  }
  for (std::size_t i = 0; i < s.count; ++i)
  {
    if (!(s.radii[i] > 0.f) || !std::isfinite(s.radii[i]))
    {
      throw Error(who + ": the radius of point " + std::to_string(i) + " is not a positive finite number; " + hint + ".");
    }
  }
  // A disk far wider than the whole set cannot be one of its surfels (measured: radii of
  // 1e30 on the surfels of a sphere with x > 0.999 passed every check and nearly doubled
  // the eSIG's edges). Not any wider than the set: the centres of a few large disks span
  // less than the surface (the surfelizer turns a unit square into 2 disks of radius
  // 0.90 with centres 0.5 apart).
  const double diagonal = s.points && s.count > 1 ? bounds(s).diagonal : 0.0;
  const float* widest = std::max_element(s.radii, s.radii + s.count);
  if (diagonal > 0.0 && *widest > 100.0 * diagonal)
  {
    throw Error(who + ": the radius of point " + std::to_string(widest - s.radii) + " (" + shortNumber(*widest) +
      ") is over 100 times the bounding-box diagonal of all points (" + shortNumber(diagonal) +
      "), far wider than the surface they sample: are the radii in other units than the points?");
  }
}
} // namespace surfelkit
