// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Object File Format (Geomview OFF), the mesh format of CGAL's sample data.
//
// Accepted: the keyword line [C][N][4]OFF (with or without the counts on the same
// line; ST texture prefixes are skipped), or no keyword at all (counts first); '#'
// comments and blank lines anywhere; vertices "x y z [w] [nx ny nz] [r g b [a]]" one per
// line, colours as integers 0..255 or floats 0..1; faces "n i1 ... in [colour]" with
// n >= 3. A file with 0 faces is a point set. Binary OFF and nOFF are rejected. Errors
// name the file and "line N".
#include "common/SurfelSet.h"

#include <string>
#include <string_view>

namespace surfelkit
{
SurfelSet readOff(const std::string& path);
// Whether the file starts like an OFF file (cheap, never throws).
bool canReadOff(const std::string& path);
// The same from text already in memory; name is used in error messages.
SurfelSet parseOff(std::string_view content, const std::string& name);
} // namespace surfelkit
