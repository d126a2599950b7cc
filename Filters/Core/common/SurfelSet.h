// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A surfel is an oriented disk: centre, unit normal, radius and an optional colour.
// SurfelSet owns the arrays (readers and generators fill it); SurfelView borrows them
// (the VTK wrappers point it at vtkFloatArray storage, so algorithms run zero-copy).
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace surfelkit
{
struct SurfelView
{
  const float* points = nullptr;  // 3 * count, xyz interleaved
  const float* normals = nullptr; // 3 * count or null
  const float* radii = nullptr;   // count or null
  std::size_t count = 0;
};

struct SurfelSet
{
  std::vector<float> points;          // 3 * size()
  std::vector<float> normals;         // 3 * size() or empty
  std::vector<float> radii;           // size() or empty
  std::vector<std::uint8_t> colors;   // 3 * size() (RGB) or empty
  // Mesh connectivity when the file had faces: faceOffsets has faces + 1 entries
  // indexing into faceIndices (empty for point sets).
  std::vector<std::int64_t> faceOffsets;
  std::vector<std::int64_t> faceIndices;
  // Named numbers about the whole set (VTK field data of one value each), e.g. the
  // topology Surfelize Mesh records of its mesh; PLY files keep them (PlyIO.h).
  std::vector<std::pair<std::string, double>> fieldValues;

  std::size_t size() const { return points.size() / 3; }
  bool hasNormals() const { return !normals.empty(); }
  bool hasRadii() const { return !radii.empty(); }
  bool hasColors() const { return !colors.empty(); }
  std::size_t faceCount() const { return faceOffsets.empty() ? 0 : faceOffsets.size() - 1; }

  SurfelView view() const
  {
    SurfelView v;
    v.points = points.data();
    v.normals = normals.empty() ? nullptr : normals.data();
    v.radii = radii.empty() ? nullptr : radii.data();
    v.count = size();
    return v;
  }
};

// Mean disk radius of a view with radii (0 when empty): the length unit that the
// geodesic solver, the MLS bandwidth and the noise level are all expressed in.
inline double meanRadius(const SurfelView& s)
{
  double sum = 0;
  for (std::size_t i = 0; i < s.count; ++i)
  {
    sum += s.radii[i];
  }
  return s.count ? sum / static_cast<double>(s.count) : 0.0;
}
} // namespace surfelkit
