// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Input checks shared by every algorithm. Each throws surfelkit::Error naming the first
// offending surfel, so a filter reports one clear message instead of a wrong answer.
#include "SurfelSet.h"

#include <string>

namespace surfelkit
{
// Non-empty, every coordinate finite, and a bounding-box diagonal of 0 or within
// [1e-15, 1e18]: the kd-trees and the surfel graph compare squared distances in single
// precision, which overflow above (measured on a scaled sphere: at 1e20 the eSIG silently
// lost 60 % of its edges) and lose precision below (at 1e-25 it called neighbours
// duplicates; at 1e-15 a hundred million surfels are still about 1e-19 apart, squared
// 1e-38, the smallest normal float).
void requirePoints(const SurfelView& surfels, const std::string& who);

// Normals present, finite and of non-zero length. hint names a filter that makes them.
void requireNormals(const SurfelView& surfels, const std::string& who,
  const std::string& hint = "run 'Estimate Surfels' first");

// Radii present, finite and positive.
void requireRadii(const SurfelView& surfels, const std::string& who,
  const std::string& hint = "run 'Estimate Surfels' first");
} // namespace surfelkit
