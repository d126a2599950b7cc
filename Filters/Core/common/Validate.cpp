// SPDX-License-Identifier: BSD-3-Clause
#include "Validate.h"

#include "Error.h"

#include <algorithm>
#include <cmath>

namespace surfelkit
{
namespace
{
// Bounding-box diagonal of the points (NaN when a coordinate is not finite).
double boundingDiagonal(const SurfelView& s)
{
  double low[3] = { s.points[0], s.points[1], s.points[2] }, high[3] = { low[0], low[1], low[2] };
  for (std::size_t i = 0; i < 3 * s.count; ++i)
  {
    low[i % 3] = std::min(low[i % 3], double(s.points[i]));
    high[i % 3] = std::max(high[i % 3], double(s.points[i]));
  }
  return std::sqrt((high[0] - low[0]) * (high[0] - low[0]) + (high[1] - low[1]) * (high[1] - low[1]) +
    (high[2] - low[2]) * (high[2] - low[2]));
}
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
  const double diagonal = boundingDiagonal(s);
  if (diagonal > 1e18 || (diagonal > 0.0 && diagonal < 1e-15))
  {
    throw Error(who + ": the points span a bounding-box diagonal of " + shortNumber(diagonal) +
      ", outside 1e-15 .. 1e18, where squared distances in single precision overflow or underflow; " +
      (hint.empty() ? std::string("rescale the input (a Transform filter)") : hint) + ".");
  }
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
  const double diagonal = s.points && s.count > 1 ? boundingDiagonal(s) : 0.0;
  const float* widest = std::max_element(s.radii, s.radii + s.count);
  if (diagonal > 0.0 && *widest > 100.0 * diagonal)
  {
    throw Error(who + ": the radius of point " + std::to_string(widest - s.radii) + " (" + shortNumber(*widest) +
      ") is over 100 times the bounding-box diagonal of all points (" + shortNumber(diagonal) +
      "), far wider than the surface they sample: are the radii in other units than the points?");
  }
}
} // namespace surfelkit
