// SPDX-License-Identifier: BSD-3-Clause
#include "surfaces/MeshSurfels.h"

#include "common/Error.h"
#include "surfaces/CoveringRadius.h"
#include "surfaces/Polygons.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <string>
#include <unordered_map>

namespace surfelkit
{
SurfelSet surfelsFromMesh(const SurfelSet& mesh, std::vector<std::uint32_t>* vertexIds)
{
  const char* const who = "Mesh vertex surfels";
  if (mesh.faceCount() == 0)
  {
    throw Error(std::string(who) + ": the mesh has no faces to put surfels on.");
  }
  using Vec3 = Eigen::Vector3d;
  const std::size_t n = mesh.size();
  std::vector<Vec3> normal(n, Vec3::Zero());
  std::vector<double> radius(n, 0.0);
  auto p = [&](std::int64_t i) { return Vec3(mesh.points[3 * i], mesh.points[3 * i + 1], mesh.points[3 * i + 2]); };
  std::vector<std::array<int, 3>> triangles;
  for (std::size_t f = 0; f < mesh.faceCount(); ++f)
  {
    const std::int64_t begin = mesh.faceOffsets[f], end = mesh.faceOffsets[f + 1];
    for (std::int64_t k = begin; k < end; ++k)
    {
      if (mesh.faceIndices[k] < 0 || std::size_t(mesh.faceIndices[k]) >= n)
      {
        throw Error(std::string(who) + ": face " + std::to_string(f) + " has a vertex id out of range.");
      }
    }
    // The polygon's triangles (concave ones ear-clipped, so that no radius covers its
    // notch); the cross product's length is twice the area, which is the weight.
    const std::int64_t* ids = mesh.faceIndices.data() + begin;
    polygonTriangles(mesh.points.data(), ids, static_cast<int>(end - begin), triangles);
    for (const std::array<int, 3>& t : triangles)
    {
      const std::int64_t a = ids[t[0]], b = ids[t[1]], c = ids[t[2]];
      const Vec3 w = (p(b) - p(a)).cross(p(c) - p(a));
      const double cover = triangleCoveringRadius(p(a), p(b), p(c));
      for (std::int64_t v : { a, b, c })
      {
        normal[v] += w;
        radius[v] = std::max(radius[v], cover);
      }
    }
  }
  SurfelSet s;
  s.points.reserve(3 * n);
  s.normals.reserve(3 * n);
  s.radii.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!(radius[i] > 0) || !(normal[i].norm() > 0))
    {
      if (!vertexIds)
      {
        throw Error(std::string(who) + ": vertex " + std::to_string(i) +
          " belongs to no (non-degenerate) face: no surfel for it.");
      }
      continue;
    }
    if (vertexIds)
    {
      vertexIds->push_back(static_cast<std::uint32_t>(i));
    }
    const Vec3 u = normal[i].normalized();
    s.points.insert(s.points.end(), mesh.points.begin() + 3 * i, mesh.points.begin() + 3 * i + 3);
    s.normals.insert(s.normals.end(), { float(u.x()), float(u.y()), float(u.z()) });
    s.radii.push_back(float(radius[i]));
  }
  return s;
}

SurfelSet splitTriangles(SurfelSet mesh, int times)
{
  if (times > 0)
  {
    mesh.normals.clear(); // per old vertex; surfelsFromMesh takes the normals from the faces
    mesh.radii.clear();
    mesh.colors.clear();
  }
  for (std::size_t k = 0; times > 0 && k < mesh.faceIndices.size(); ++k)
  {
    const std::int64_t v = mesh.faceIndices[k];
    if (v < 0 || std::size_t(v) >= mesh.size())
    {
      throw Error("Split triangles: a face has the vertex id " + std::to_string(v) + ", out of range.");
    }
  }
  for (int t = 0; t < times; ++t)
  {
    const std::size_t faces = mesh.faceCount();
    std::unordered_map<std::uint64_t, std::int64_t> midpoint;
    auto middle = [&](std::int64_t a, std::int64_t b) {
      const std::uint64_t key = std::uint64_t(std::min(a, b)) << 32 | std::uint64_t(std::max(a, b));
      const auto found = midpoint.find(key);
      if (found != midpoint.end())
      {
        return found->second;
      }
      const std::int64_t id = std::int64_t(mesh.size());
      for (int c = 0; c < 3; ++c)
      {
        mesh.points.push_back(0.5f * (mesh.points[3 * a + c] + mesh.points[3 * b + c]));
      }
      midpoint.emplace(key, id);
      return id;
    };
    std::vector<std::int64_t> offsets{ 0 }, indices;
    for (std::size_t f = 0; f < faces; ++f)
    {
      if (mesh.faceOffsets[f + 1] - mesh.faceOffsets[f] != 3)
      {
        throw Error("Split triangles: face " + std::to_string(f) + " is not a triangle.");
      }
      const std::int64_t* v = &mesh.faceIndices[mesh.faceOffsets[f]];
      const std::int64_t m[3] = { middle(v[0], v[1]), middle(v[1], v[2]), middle(v[2], v[0]) };
      const std::int64_t split[12] = { v[0], m[0], m[2], m[0], v[1], m[1], m[2], m[1], v[2], m[0], m[1], m[2] };
      indices.insert(indices.end(), split, split + 12);
      for (int k = 1; k <= 4; ++k)
      {
        offsets.push_back(offsets.back() + 3);
      }
    }
    mesh.faceOffsets.swap(offsets);
    mesh.faceIndices.swap(indices);
  }
  return mesh;
}
} // namespace surfelkit
