// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The length of a polyline, shared by the geodesic methods, their tests and benchmarks.
#include <Eigen/Core>

#include <vector>

namespace surfelkit
{
inline double polylineLength(const std::vector<Eigen::Vector3d>& path)
{
  double length = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
  {
    length += (path[i] - path[i - 1]).norm();
  }
  return length;
}
} // namespace surfelkit
