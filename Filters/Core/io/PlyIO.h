// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Surfel PLY: the exchange format of point-based graphics (one vertex element with
// position, normal, radius and colour) and of triangle meshes (a face element).
//
// Reading accepts the three PLY encodings and every PLY scalar type for every
// property. Vertex properties used: x y z (required), nx ny nz, radius, red green blue
// (or diffuse_red ...; integer types taken as 0..255, float types as 0..1). Faces come
// from the list property vertex_indices (or vertex_index) of element "face". Anything
// else (properties, elements) is skipped. Errors name the file and "line N" (ascii) or
// "byte offset N" (binary).
//
// Writing produces x y z [nx ny nz] [radius] [red green blue] as float32 (colours as
// uchar) for the attributes the set has, plus a face element when it has faces; the
// file is replaced atomically (see AtomicFile.h).
#include "common/SurfelSet.h"

#include <string>
#include <string_view>

namespace surfelkit
{
enum class PlyFormat
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

SurfelSet readPly(const std::string& path);
// Whether the file starts like a PLY file (cheap, never throws).
bool canReadPly(const std::string& path);
// The same from bytes already in memory; name is used in error messages.
SurfelSet parsePly(std::string_view content, const std::string& name);

// The set's fieldValues go into the header as "obj_info surfelkit-field NAME VALUE"
// lines (names of one word; the value as the shortest text that reads back exactly),
// which readPly reads back.
void writePly(const std::string& path, const SurfelSet& surfels,
  PlyFormat format = PlyFormat::BinaryLittleEndian);
} // namespace surfelkit
