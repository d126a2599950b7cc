// SPDX-License-Identifier: BSD-3-Clause
#include "OffIO.h"

#include "Color.h"
#include "TextFile.h"
#include "common/Error.h"
#include "common/Validate.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace surfelkit
{
namespace
{
struct Variant
{
  bool textures = false;
  bool colors = false;
  bool normals = false;
  bool homogeneous = false;
};

// Parses the [ST][C][N][4][n]OFF keyword; false when the word is not such a keyword.
bool parseKeyword(std::string_view word, Variant& variant, const TextLines& lines)
{
  if (word.size() < 3 || word.substr(word.size() - 3) != "OFF")
  {
    return false;
  }
  std::string_view prefix = word.substr(0, word.size() - 3);
  const auto take = [&prefix](std::string_view part) {
    if (prefix.substr(0, part.size()) == part)
    {
      prefix.remove_prefix(part.size());
      return true;
    }
    return false;
  };
  variant.textures = take("ST");
  variant.colors = take("C");
  variant.normals = take("N");
  variant.homogeneous = take("4");
  if (take("n"))
  {
    lines.fail("nOFF (vertices of arbitrary dimension) is not supported");
  }
  if (!prefix.empty())
  {
    lines.fail("unknown OFF variant " + quotedToken(word));
  }
  return true;
}

double number(const TextLines& lines, std::string_view token, const std::string& what)
{
  double value;
  if (!parseNumber(token, value))
  {
    lines.fail("expected a number for " + what + ", got " + quotedToken(token));
  }
  return value;
}

// A value stored in single precision (see toSingle).
float single(const TextLines& lines, double value, const std::string& what)
{
  float stored;
  if (!toSingle(value, stored))
  {
    lines.fail(what + ": " + shortNumber(value) + " is beyond single precision (+-3.4e38)");
  }
  return stored;
}
} // namespace

SurfelSet parseOff(std::string_view content, const std::string& name)
{
  TextLines lines(content, name);
  std::vector<std::string_view> tokens;
  if (!lines.next(tokens))
  {
    throw Error(name + ", line 1: empty file, expected an OFF header");
  }

  Variant variant;
  std::size_t countsAt = 0;
  if (parseKeyword(tokens[0], variant, lines))
  {
    if (tokens.size() > 1 && tokens[1] == "BINARY")
    {
      lines.fail("binary OFF is not supported");
    }
    countsAt = 1;
    if (tokens.size() == 1)
    {
      if (!lines.next(tokens))
      {
        lines.fail("the file ends after the OFF keyword, expected the vertex and face counts");
      }
      countsAt = 0;
    }
  }
  else
  {
    long long ignored;
    if (!parseInteger(tokens[0], ignored))
    {
      lines.fail("not an OFF file: expected 'OFF' or the vertex and face counts, got " +
        quotedToken(tokens[0]));
    }
  }
  const std::size_t countTokens = tokens.size() - countsAt;
  long long vertexCount = -1, faceCount = -1, edgeCount = 0;
  if ((countTokens != 2 && countTokens != 3) ||
    !parseInteger(tokens[countsAt], vertexCount) || !parseInteger(tokens[countsAt + 1], faceCount) ||
    (countTokens == 3 && !parseInteger(tokens[countsAt + 2], edgeCount)) || vertexCount < 0 ||
    faceCount < 0)
  {
    lines.fail("expected the vertex, face and edge counts as integers >= 0");
  }

  SurfelSet out;
  // Bounded by the text size so that a corrupt count cannot exhaust memory.
  const auto reserveFor = [&content](long long count) {
    return static_cast<std::size_t>(std::min<long long>(count, static_cast<long long>(content.size())));
  };
  out.points.reserve(3 * reserveFor(vertexCount));
  if (variant.normals)
  {
    out.normals.reserve(3 * reserveFor(vertexCount));
  }
  if (variant.colors)
  {
    out.colors.reserve(3 * reserveFor(vertexCount));
  }

  const std::size_t coordinates = variant.homogeneous ? 4 : 3;
  const std::size_t required = coordinates + (variant.normals ? 3 : 0);
  for (long long v = 0; v < vertexCount; ++v)
  {
    if (!lines.next(tokens))
    {
      lines.fail("unexpected end of file: the header declares " + std::to_string(vertexCount) +
        " vertices, the file has " + std::to_string(v));
    }
    const std::string what = "vertex " + std::to_string(v);
    if (tokens.size() < required)
    {
      lines.fail(what + " has " + std::to_string(tokens.size()) + " values, expected at least " +
        std::to_string(required));
    }
    double xyzw[4] = { 0, 0, 0, 1 };
    for (std::size_t c = 0; c < coordinates; ++c)
    {
      xyzw[c] = number(lines, tokens[c], what);
    }
    // 4OFF stores x y z w for the point (x/w, y/w, z/w): w = 0 is a point at infinity
    // and a non-finite w gives NaN, neither of which is a surfel centre.
    if (variant.homogeneous && (xyzw[3] == 0.0 || !std::isfinite(xyzw[3])))
    {
      lines.fail(what + ": the homogeneous coordinate w is '" + std::string(tokens[3]) +
        "', expected a finite non-zero number");
    }
    for (int c = 0; c < 3; ++c)
    {
      const double coordinate = xyzw[c] / xyzw[3];
      if (std::isfinite(xyzw[c]) && !std::isfinite(coordinate))
      {
        // A 4OFF quotient (1e300 / 1e-300) that overflows even double.
        lines.fail(what + ": " + shortNumber(xyzw[c]) + " / " + shortNumber(xyzw[3]) +
          " is beyond single precision (+-3.4e38)");
      }
      out.points.push_back(single(lines, coordinate, what));
    }
    std::size_t next = coordinates;
    if (variant.normals)
    {
      for (int c = 0; c < 3; ++c)
      {
        out.normals.push_back(single(lines, number(lines, tokens[next++], what + " normal"), what + " normal"));
      }
    }
    if (variant.colors)
    {
      const std::size_t colorTokens = tokens.size() - next - (variant.textures ? 2 : 0);
      if (tokens.size() < next + (variant.textures ? 2 : 0) || (colorTokens != 3 && colorTokens != 4))
      {
        lines.fail(what + " needs 3 or 4 colour components (r g b [a])");
      }
      // Geomview's rule: colours written with a decimal point are in [0, 1].
      bool unitRange = false;
      for (std::size_t c = 0; c < 3; ++c)
      {
        const std::string_view t = tokens[next + c];
        unitRange = unitRange || t.find_first_of(".eE") != std::string_view::npos;
      }
      for (std::size_t c = 0; c < 3; ++c)
      {
        out.colors.push_back(colorByte(number(lines, tokens[next + c], what + " colour"), unitRange));
      }
    }
  }

  if (faceCount > 0)
  {
    out.faceOffsets.reserve(reserveFor(faceCount) + 1);
    out.faceOffsets.push_back(0);
  }
  for (long long f = 0; f < faceCount; ++f)
  {
    if (!lines.next(tokens))
    {
      lines.fail("unexpected end of file: the header declares " + std::to_string(faceCount) +
        " faces, the file has " + std::to_string(f));
    }
    const std::string what = "face " + std::to_string(f);
    long long n = 0;
    if (!parseInteger(tokens[0], n))
    {
      lines.fail(what + ": expected the vertex count, got " + quotedToken(tokens[0]));
    }
    if (n < 3)
    {
      lines.fail(what + " has " + std::to_string(n) + " vertices, a face needs at least 3");
    }
    if (static_cast<long long>(tokens.size()) - 1 < n)
    {
      lines.fail(what + " declares " + std::to_string(n) + " vertices but lists " +
        std::to_string(tokens.size() - 1));
    }
    for (long long k = 1; k <= n; ++k)
    {
      long long index = 0;
      if (!parseInteger(tokens[k], index))
      {
        lines.fail(what + ": expected a vertex index, got " + quotedToken(tokens[k]));
      }
      if (index < 0 || index >= vertexCount)
      {
        lines.fail(what + ": vertex index " + std::to_string(index) + " out of range (the file has " +
          std::to_string(vertexCount) + " vertices)");
      }
      out.faceIndices.push_back(index);
    }
    out.faceOffsets.push_back(static_cast<std::int64_t>(out.faceIndices.size()));
  }

  if (lines.next(tokens))
  {
    lines.fail("more data than the header declares (" + std::to_string(vertexCount) +
      " vertices, " + std::to_string(faceCount) + " faces)");
  }
  return out;
}

bool canReadOff(const std::string& path)
{
  // The first content line, as parseOff sees it.
  std::string prefix;
  std::vector<std::string_view> tokens;
  if (!firstContentLine(path, prefix, tokens))
  {
    return false;
  }
  const std::string_view word = tokens[0];
  long long count;
  return (word.size() >= 3 && word.substr(word.size() - 3) == "OFF") ||
    (tokens.size() >= 2 && parseInteger(word, count));
}

SurfelSet readOff(const std::string& path)
{
  const std::string content = readFileContent(path);
  return parseOff(content, path);
}
} // namespace surfelkit
