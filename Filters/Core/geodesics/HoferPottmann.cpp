// SPDX-License-Identifier: BSD-3-Clause
#include "geodesics/HoferPottmann.h"

#include "common/Error.h"
#include "geodesics/Polyline.h"

#include <cmath>
#include <cstddef>

namespace surfelkit
{
HoferPottmannResult hoferPottmann(
  const MlsSurface& surface, std::vector<Eigen::Vector3d> path, double tolerance, int maxIterations)
{
  for (const Eigen::Vector3d& v : path)
  {
    if (!v.allFinite())
    {
      throw Error("Hofer-Pottmann: the initial path has a NaN or infinite vertex.");
    }
  }
  HoferPottmannResult result;
  const std::size_t n = path.size();
  if (n < 3)
  {
    // No interior vertex: the path is already what it can be.
    result.Path = std::move(path);
    result.Converged = true;
    return result;
  }

  // Surface normals at the interior vertices, kept from their last projection. A vertex
  // without support (off the surface by more than 3 h) stays where it is, with no normal:
  // its tangent plane is unknown, so it moves straight to the target and is projected
  // again from there.
  std::vector<Eigen::Vector3d> normals(n, Eigen::Vector3d::Zero());
  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    Eigen::Vector3d projected, normal;
    if (surface.project(path[i], projected, &normal))
    {
      path[i] = projected;
      normals[i] = normal;
    }
  }

  double length = polylineLength(path);
  for (int sweep = 0; sweep < maxIterations; ++sweep)
  {
    // Gauss-Seidel: each vertex sees its predecessor's new position. The length is
    // accumulated on the fly from the segments behind the sweep, so a sweep is one pass.
    double newLength = 0;
    for (std::size_t i = 1; i + 1 < n; ++i)
    {
      const Eigen::Vector3d target = 0.5 * (path[i - 1] + path[i + 1]);
      Eigen::Vector3d move = target - path[i];
      move -= move.dot(normals[i]) * normals[i]; // stay in the tangent plane at v_i
      Eigen::Vector3d projected, normal;
      if (surface.project(path[i] + move, projected, &normal))
      {
        path[i] = projected;
        normals[i] = normal;
      }
      newLength += (path[i] - path[i - 1]).norm();
    }
    newLength += (path[n - 1] - path[n - 2]).norm();
    result.Iterations = sweep + 1;
    const double change = std::abs(newLength - length);
    length = newLength;
    if (change <= tolerance * length)
    {
      result.Converged = true;
      break;
    }
  }
  result.Path = std::move(path);
  return result;
}
} // namespace surfelkit
