// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Plain point lists (.xyz, .pwn "points with normals"), the point format of CGAL's
// sample data: one point per line, "x y z" or "x y z nx ny nz", '#' comments and blank
// lines anywhere. Some writers put the point count alone on the first line; it is
// checked against the points found. The first point decides whether the set has
// normals and every later line must have the same number of values: other column
// layouts (colours, intensities, CGAL's 9-value triangle soups) are rejected rather
// than misread as normals. Normals that are all 0 0 0 are a placeholder column and read
// as none. Errors name the file and "line N".
#include "common/SurfelSet.h"

#include <string>
#include <string_view>

namespace surfelkit
{
SurfelSet readPwn(const std::string& path);
// Whether the file starts like a point list (cheap, never throws).
bool canReadPwn(const std::string& path);
// The same from text already in memory; name is used in error messages.
SurfelSet parsePwn(std::string_view content, const std::string& name);
} // namespace surfelkit
