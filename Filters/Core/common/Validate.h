// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Input checks shared by every algorithm. Each throws surfelkit::Error naming the first
// offending surfel, so a filter reports one clear message instead of a wrong answer.
#include "SurfelSet.h"

#include <string>

namespace surfelkit
{
// Non-empty and every coordinate finite.
void requirePoints(const SurfelView& surfels, const std::string& who);

// Normals present, finite and of non-zero length. hint names a filter that makes them.
void requireNormals(const SurfelView& surfels, const std::string& who,
  const std::string& hint = "run 'Estimate Surfels' first");

// Radii present, finite and positive.
void requireRadii(const SurfelView& surfels, const std::string& who,
  const std::string& hint = "run 'Estimate Surfels' first");
} // namespace surfelkit
