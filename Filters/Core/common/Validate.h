// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Input checks shared by every algorithm. Each throws surfelkit::Error naming the first
// offending surfel, so a filter reports one clear message instead of a wrong answer.
#include "SurfelSet.h"

#include <cmath>
#include <string>

namespace surfelkit
{
// value in single precision, the storage of every surfel set; false when a finite value
// lies beyond its range (+-3.4e38) and would turn into infinity, which the readers and
// the VTK conversion refuse rather than change the data. NaN and infinity themselves
// pass, for the checks below to name.
inline bool toSingle(double value, float& single)
{
  single = static_cast<float>(value);
  return std::isfinite(single) || !std::isfinite(value);
}

// Non-empty, every coordinate finite, and a bounding-box diagonal of 0 or within
// [1e-15, 1e18]: the kd-trees and the surfel graph compare squared distances in single
// precision, which overflow above (measured on a scaled sphere: at 1e20 the eSIG silently
// lost 60 % of its edges) and lose precision below (at 1e-25 it called neighbours
// duplicates; at 1e-15 a hundred million surfels are still about 1e-19 apart, squared
// 1e-38, the smallest normal float); and the bounding box's centre within 1e4 diagonals
// of the origin, where single precision keeps the shape (see Validate.cpp).
// hint, when given, says what to change (for a source: its size), in place of rescaling
// the input.
void requirePoints(const SurfelView& surfels, const std::string& who, const std::string& hint = {});

// For a message about points at one position: when the points lie far enough from the
// origin for single precision to round distinct points together (over 100 bounding-box
// diagonals), a sentence that says so and how to avoid it; else empty.
std::string roundingNote(const SurfelView& surfels);

// Normals present, finite and of non-zero length. hint names a filter that makes them.
void requireNormals(const SurfelView& surfels, const std::string& who,
  const std::string& hint = "run 'Estimate Surfels' first (on a triangle mesh, 'Surfelize Mesh')");

// Radii present, finite and positive.
void requireRadii(const SurfelView& surfels, const std::string& who,
  const std::string& hint = "run 'Estimate Surfels' first (on a triangle mesh, 'Surfelize Mesh')");
} // namespace surfelkit
