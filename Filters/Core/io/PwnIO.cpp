// SPDX-License-Identifier: BSD-3-Clause
#include "PwnIO.h"

#include "TextFile.h"
#include "common/Error.h"
#include "common/Validate.h"

#include <algorithm>
#include <vector>

namespace surfelkit
{
SurfelSet parsePwn(std::string_view content, const std::string& name)
{
  TextLines lines(content, name);
  std::vector<std::string_view> tokens;
  SurfelSet out;
  long long announced = -1;
  std::size_t announcedAt = 0;
  bool first = true;
  bool normals = false;
  while (lines.next(tokens))
  {
    if (first && tokens.size() == 1)
    {
      if (!parseInteger(tokens[0], announced) || announced < 0)
      {
        lines.fail("expected a point count or 'x y z [nx ny nz]', got " + quotedToken(tokens[0]));
      }
      announcedAt = lines.lineNumber();
      first = false;
      continue;
    }
    const std::string what = "point " + std::to_string(out.size());
    if (tokens.size() != 3 && tokens.size() != 6)
    {
      lines.fail(what + " has " + std::to_string(tokens.size()) +
        " values, expected 3 (x y z) or 6 (x y z nx ny nz)");
    }
    if (out.size() == 0)
    {
      normals = tokens.size() == 6;
    }
    first = false;
    const std::size_t needed = normals ? 6 : 3;
    if (tokens.size() != needed)
    {
      lines.fail(what + " has " + std::to_string(tokens.size()) + " values, but the points before it have " +
        std::to_string(needed));
    }
    for (std::size_t c = 0; c < needed; ++c)
    {
      double value;
      if (!parseNumber(tokens[c], value))
      {
        lines.fail(what + ": expected a number, got " + quotedToken(tokens[c]));
      }
      float stored;
      if (!toSingle(value, stored))
      {
        lines.fail(what + ": " + std::string(tokens[c]) + " is beyond single precision (+-3.4e38)");
      }
      (c < 3 ? out.points : out.normals).push_back(stored);
    }
  }
  if (announced >= 0 && static_cast<long long>(out.size()) != announced)
  {
    throw Error(name + ", line " + std::to_string(announcedAt) + ": the count line announces " +
      std::to_string(announced) + " points, the file has " + std::to_string(out.size()));
  }
  if (first)
  {
    throw Error(name + ": empty file, expected lines of 'x y z [nx ny nz]'");
  }
  if (std::all_of(out.normals.begin(), out.normals.end(), [](float c) { return c == 0.f; }))
  {
    out.normals.clear(); // a placeholder column (libcgal-demo's blobby.xyz), no normals
  }
  return out;
}

bool canReadPwn(const std::string& path)
{
  std::string prefix;
  std::vector<std::string_view> tokens;
  if (!firstContentLine(path, prefix, tokens))
  {
    return false;
  }
  long long count;
  if (tokens.size() == 1)
  {
    return parseInteger(tokens[0], count);
  }
  double value;
  return (tokens.size() == 3 || tokens.size() == 6) && parseNumber(tokens[0], value) &&
    parseNumber(tokens[1], value) && parseNumber(tokens[2], value);
}

SurfelSet readPwn(const std::string& path)
{
  const std::string content = readFileContent(path);
  return parsePwn(content, path);
}
} // namespace surfelkit
