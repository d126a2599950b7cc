// SPDX-License-Identifier: BSD-3-Clause
#include "surfaces/Polygons.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace surfelkit
{
void polygonTriangles(const float* points, const std::int64_t* ids, int n, std::vector<std::array<int, 3>>& out)
{
  out.clear();
  if (n == 3)
  {
    out.push_back({ 0, 1, 2 });
    return;
  }
  using Vec3 = Eigen::Vector3d;
  using Vec2 = Eigen::Vector2d;
  const auto corner = [&](int k) {
    const float* p = points + 3 * ids[k];
    return Vec3(p[0], p[1], p[2]);
  };
  Vec3 normal = Vec3::Zero();
  for (int k = 0; k < n; ++k)
  {
    normal += corner(k).cross(corner((k + 1) % n));
  }
  bool convex = true;
  for (int k = 0; k < n && convex; ++k)
  {
    const Vec3 a = corner(k), b = corner((k + 1) % n), c = corner((k + 2) % n);
    convex = (b - a).cross(c - b).dot(normal) >= 0.0;
  }
  if (convex)
  {
    for (int k = 1; k + 1 < n; ++k)
    {
      out.push_back({ 0, k, k + 1 });
    }
    return;
  }
  const Vec3 axis = normal.normalized(); // unit, so that turns stay in range at any scale
  const Vec3 u = (std::abs(axis.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY()).cross(axis).normalized();
  const Vec3 w = axis.cross(u);
  std::vector<Vec2> flat(n);
  std::vector<int> left(n);
  for (int k = 0; k < n; ++k)
  {
    flat[k] = Vec2(corner(k).dot(u), corner(k).dot(w)); // counter-clockwise about the normal
    left[k] = k;
  }
  const auto turn = [&](int a, int b, int c) {
    const Vec2 ab = flat[b] - flat[a], bc = flat[c] - flat[b];
    return ab.x() * bc.y() - ab.y() * bc.x();
  };
  bool clipped = true;
  while (left.size() > 3 && clipped)
  {
    clipped = false;
    const int m = static_cast<int>(left.size());
    for (int k = 0; k < m && !clipped; ++k)
    {
      const int a = left[(k + m - 1) % m], b = left[k], c = left[(k + 1) % m];
      if (!(turn(a, b, c) > 0.0))
      {
        continue; // a reflex or flat corner is no ear
      }
      bool empty = true;
      for (int j = 0; j < m && empty; ++j)
      {
        const int p = left[j];
        empty = p == a || p == b || p == c || turn(a, b, p) < 0.0 || turn(b, c, p) < 0.0 || turn(c, a, p) < 0.0;
      }
      if (empty)
      {
        out.push_back({ a, b, c });
        left.erase(left.begin() + k);
        clipped = true;
      }
    }
  }
  for (std::size_t k = 1; k + 1 < left.size(); ++k)
  {
    out.push_back({ left[0], left[k], left[k + 1] });
  }
}
} // namespace surfelkit
