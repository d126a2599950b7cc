// SPDX-License-Identifier: BSD-3-Clause
#include "PlyIO.h"

#include "AtomicFile.h"
#include "Color.h"
#include "Endian.h"
#include "TextFile.h"
#include "common/Error.h"
#include "common/Validate.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <vector>

namespace surfelkit
{
namespace
{
enum class Scalar
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64
};

bool scalarFromName(std::string_view name, Scalar& type)
{
  // Both the original names and the sized aliases of PLY 1.0 appear in the wild.
  static const std::pair<std::string_view, Scalar> names[] = { { "char", Scalar::Int8 },
    { "int8", Scalar::Int8 }, { "uchar", Scalar::UInt8 }, { "uint8", Scalar::UInt8 },
    { "short", Scalar::Int16 }, { "int16", Scalar::Int16 }, { "ushort", Scalar::UInt16 },
    { "uint16", Scalar::UInt16 }, { "int", Scalar::Int32 }, { "int32", Scalar::Int32 },
    { "uint", Scalar::UInt32 }, { "uint32", Scalar::UInt32 }, { "float", Scalar::Float32 },
    { "float32", Scalar::Float32 }, { "double", Scalar::Float64 },
    { "float64", Scalar::Float64 } };
  for (const auto& entry : names)
  {
    if (entry.first == name)
    {
      type = entry.second;
      return true;
    }
  }
  return false;
}

std::size_t sizeOf(Scalar type)
{
  switch (type)
  {
    case Scalar::Int8:
    case Scalar::UInt8:
      return 1;
    case Scalar::Int16:
    case Scalar::UInt16:
      return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32:
      return 4;
    case Scalar::Float64:
      return 8;
  }
  return 0;
}

bool isFloat(Scalar type)
{
  return type == Scalar::Float32 || type == Scalar::Float64;
}

struct Property
{
  std::string name;
  Scalar type = Scalar::Float32; // the item type of a list
  bool isList = false;
  Scalar countType = Scalar::UInt8;
};

struct Element
{
  std::string name;
  std::int64_t count = 0;
  std::vector<Property> properties;
  std::size_t line = 0;
};

struct Header
{
  PlyFormat format = PlyFormat::Ascii;
  std::vector<Element> elements;
  std::size_t bodyOffset = 0;
  std::size_t bodyLine = 0;
  std::vector<std::pair<std::string, double>> fieldValues;
};

// obj_info lines "obj_info surfelkit-field NAME VALUE" hold SurfelSet::fieldValues;
// other obj_info lines are other programs' and are skipped.
constexpr const char* FieldValueTag = "surfelkit-field";

std::vector<std::string_view> splitWords(std::string_view line)
{
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size())
  {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
    {
      ++i;
    }
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
    {
      ++i;
    }
    if (i > start)
    {
      words.push_back(line.substr(start, i - start));
    }
  }
  return words;
}

Header parseHeader(std::string_view content, const std::string& name)
{
  Header header;
  std::size_t position = 0;
  std::size_t line = 0;
  bool sawFormat = false;
  auto fail = [&](const std::string& message) {
    throw Error(name + ", line " + std::to_string(line) + ": " + message);
  };
  while (true)
  {
    if (position >= content.size())
    {
      ++line;
      fail(line == 1 ? "empty file, expected a PLY header"
                     : "the header ends without 'end_header' (truncated or not a PLY file)");
    }
    std::size_t end = content.find('\n', position);
    const bool lastLine = end == std::string_view::npos;
    if (lastLine)
    {
      end = content.size();
    }
    const std::string_view text = content.substr(position, end - position);
    position = lastLine ? end : end + 1;
    ++line;
    const auto words = splitWords(text);
    if (line == 1)
    {
      if (words.size() != 1 || words[0] != "ply")
      {
        fail("not a PLY file: the first line must be 'ply'");
      }
      continue;
    }
    if (words.empty())
    {
      continue;
    }
    const std::string_view keyword = words[0];
    if (keyword == "obj_info" && words.size() == 4 && words[1] == FieldValueTag)
    {
      double value = 0;
      if (parseNumber(words[3], value))
      {
        header.fieldValues.emplace_back(std::string(words[2]), value);
      }
      continue;
    }
    if (keyword == "comment" || keyword == "obj_info")
    {
      continue;
    }
    if (keyword == "format")
    {
      if (words.size() != 3)
      {
        fail("expected 'format <encoding> 1.0'");
      }
      if (words[1] == "ascii")
      {
        header.format = PlyFormat::Ascii;
      }
      else if (words[1] == "binary_little_endian")
      {
        header.format = PlyFormat::BinaryLittleEndian;
      }
      else if (words[1] == "binary_big_endian")
      {
        header.format = PlyFormat::BinaryBigEndian;
      }
      else
      {
        fail("unknown PLY format " + quotedToken(words[1]) +
          " (expected ascii, binary_little_endian or binary_big_endian)");
      }
      if (words[2] != "1.0")
      {
        fail("unsupported PLY version " + quotedToken(words[2]) + " (expected 1.0)");
      }
      sawFormat = true;
    }
    else if (keyword == "element")
    {
      long long count = 0;
      if (words.size() != 3 || !parseInteger(words[2], count) || count < 0)
      {
        fail("expected 'element <name> <count>' with a count >= 0");
      }
      Element element;
      element.name = std::string(words[1]);
      element.count = count;
      element.line = line;
      for (const Element& other : header.elements)
      {
        if (other.name == element.name && (element.name == "vertex" || element.name == "face"))
        {
          fail("a second " + quotedToken(element.name) + " element");
        }
      }
      header.elements.push_back(std::move(element));
    }
    else if (keyword == "property")
    {
      if (header.elements.empty())
      {
        fail("a property before any element");
      }
      Property property;
      bool known = false;
      if (words.size() == 5 && words[1] == "list")
      {
        property.isList = true;
        Scalar countType;
        known = scalarFromName(words[2], countType) && scalarFromName(words[3], property.type);
        property.countType = countType;
        if (known && isFloat(countType))
        {
          fail("the count type of list " + quotedToken(words[4]) + " must be an integer type");
        }
        property.name = std::string(words[4]);
      }
      else if (words.size() == 3 && words[1] != "list")
      {
        known = scalarFromName(words[1], property.type);
        property.name = std::string(words[2]);
      }
      else
      {
        fail("expected 'property <type> <name>' or 'property list <count type> <type> <name>'");
      }
      if (!known)
      {
        fail("unknown property type in " + quotedToken(text.substr(0, text.find('\r'))));
      }
      header.elements.back().properties.push_back(std::move(property));
    }
    else if (keyword == "end_header")
    {
      if (!sawFormat)
      {
        fail("the header has no 'format' line");
      }
      if (lastLine && header.format != PlyFormat::Ascii)
      {
        // Without the newline the body would start inside 'end_header'.
        fail("'end_header' must end with a newline");
      }
      header.bodyOffset = position;
      header.bodyLine = line + 1;
      return header;
    }
    else
    {
      fail("unknown header keyword " + quotedToken(keyword));
    }
  }
}

// What a value being read belongs to, spelled out only when an error is reported.
struct Context
{
  const Element* element = nullptr;
  std::int64_t index = 0;
  const Property* property = nullptr;

  std::string describe() const
  {
    return quotedToken(element->name) + " " + std::to_string(index) + " of " + std::to_string(element->count) +
      ", property " + quotedToken(property->name);
  }
};

class AsciiBody
{
public:
  AsciiBody(std::string_view content, const Header& header, const std::string& name)
    : Content(content)
    , Position(header.bodyOffset)
    , Line(header.bodyLine)
    , Name(name)
  {
  }

  double read(Scalar, const Context& context)
  {
    this->skipSpace();
    if (this->Position >= this->Content.size())
    {
      this->fail("unexpected end of file in " + context.describe() +
        " (the header declares more data than the file has)");
    }
    const std::size_t start = this->Position;
    while (this->Position < this->Content.size() && !isSpace(this->Content[this->Position]))
    {
      ++this->Position;
    }
    const std::string_view token = this->Content.substr(start, this->Position - start);
    double value;
    if (!parseNumber(token, value))
    {
      this->fail("expected a number for " + context.describe() + ", got " + quotedToken(token));
    }
    this->ValueLine = this->Line;
    return value;
  }

  void finish(const Header&)
  {
    this->skipSpace();
    if (this->Position < this->Content.size())
    {
      this->ValueLine = this->Line;
      this->fail("more data than the header declares (element counts do not match the data)");
    }
  }

  // Reports at the last value read.
  [[noreturn]] void failAtValue(const std::string& message) const
  {
    throw Error(this->Name + ", line " + std::to_string(this->ValueLine) + ": " + message);
  }

private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

  void skipSpace()
  {
    while (this->Position < this->Content.size() && isSpace(this->Content[this->Position]))
    {
      if (this->Content[this->Position] == '\n')
      {
        ++this->Line;
      }
      ++this->Position;
    }
  }

  [[noreturn]] void fail(const std::string& message) const
  {
    throw Error(this->Name + ", line " + std::to_string(this->Line) + ": " + message);
  }

  std::string_view Content;
  std::size_t Position;
  std::size_t Line;
  std::size_t ValueLine = 0;
  const std::string& Name;
};

class BinaryBody
{
public:
  BinaryBody(std::string_view content, const Header& header, const std::string& name)
    : Content(content)
    , Position(header.bodyOffset)
    , Swap((header.format == PlyFormat::BinaryLittleEndian) != hostIsLittleEndian())
    , Name(name)
  {
  }

  double read(Scalar type, const Context& context)
  {
    const std::size_t size = sizeOf(type);
    if (this->Content.size() - this->Position < size)
    {
      this->ValueOffset = this->Position;
      this->failAtValue("truncated file: " + context.describe() + " needs " +
        std::to_string(size) + " bytes, " + std::to_string(this->Content.size() - this->Position) +
        " left (file size " + std::to_string(this->Content.size()) + ")");
    }
    unsigned char bytes[8];
    std::memcpy(bytes, this->Content.data() + this->Position, size);
    if (this->Swap)
    {
      std::reverse(bytes, bytes + size);
    }
    this->ValueOffset = this->Position;
    this->Position += size;
    switch (type)
    {
      case Scalar::Int8:
        return as<std::int8_t>(bytes);
      case Scalar::UInt8:
        return as<std::uint8_t>(bytes);
      case Scalar::Int16:
        return as<std::int16_t>(bytes);
      case Scalar::UInt16:
        return as<std::uint16_t>(bytes);
      case Scalar::Int32:
        return as<std::int32_t>(bytes);
      case Scalar::UInt32:
        return as<std::uint32_t>(bytes);
      case Scalar::Float32:
        return as<float>(bytes);
      case Scalar::Float64:
        return as<double>(bytes);
    }
    return 0;
  }

  void finish(const Header&)
  {
    if (this->Position != this->Content.size())
    {
      this->ValueOffset = this->Position;
      this->failAtValue(std::to_string(this->Content.size() - this->Position) +
        " bytes after the last element (element counts do not match the data)");
    }
  }

  [[noreturn]] void failAtValue(const std::string& message) const
  {
    throw Error(this->Name + ", byte offset " + std::to_string(this->ValueOffset) + ": " + message);
  }

private:
  template <typename T>
  static double as(const unsigned char* bytes)
  {
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return static_cast<double>(value);
  }

  std::string_view Content;
  std::size_t Position;
  std::size_t ValueOffset = 0;
  bool Swap;
  const std::string& Name;
};

enum class Role
{
  Skip,
  X,
  Y,
  Z,
  NX,
  NY,
  NZ,
  Radius,
  Red,
  Green,
  Blue,
  FaceIndices
};

Role roleOf(const std::string& element, const Property& property)
{
  if (element == "face")
  {
    const bool indices = property.name == "vertex_indices" || property.name == "vertex_index";
    return property.isList && indices ? Role::FaceIndices : Role::Skip;
  }
  if (element != "vertex" || property.isList)
  {
    return Role::Skip;
  }
  static const std::pair<const char*, Role> names[] = { { "x", Role::X }, { "y", Role::Y },
    { "z", Role::Z }, { "nx", Role::NX }, { "ny", Role::NY }, { "nz", Role::NZ },
    { "radius", Role::Radius }, { "red", Role::Red }, { "green", Role::Green },
    { "blue", Role::Blue }, { "diffuse_red", Role::Red }, { "diffuse_green", Role::Green },
    { "diffuse_blue", Role::Blue } };
  for (const auto& entry : names)
  {
    if (property.name == entry.first)
    {
      return entry.second;
    }
  }
  return Role::Skip;
}

std::uint8_t toColor(double value, Scalar type)
{
  // Float colours are conventionally in [0, 1], integer ones in [0, 255].
  return colorByte(value, isFloat(type));
}

// Integers as integers ("7", not "7.000000"), so messages quote what the file says.
std::string formatNumber(double value)
{
  std::ostringstream text;
  text << std::setprecision(17) << value;
  return text.str();
}

template <class Body>
std::int64_t readCount(Body& body, const Property& property, const Context& context)
{
  // Ascii values are not held to their declared type: 1e19 for a uchar count would
  // overflow the cast below. No count type holds more than 2^32 - 1.
  const double count = body.read(property.countType, context);
  if (!(count >= 0 && count <= 4294967295.0) || count != std::floor(count))
  {
    body.failAtValue("invalid list length " + formatNumber(count) + " in " + context.describe());
  }
  return static_cast<std::int64_t>(count);
}

template <class Body>
void readBody(Body& body, const Header& header, std::size_t remainingBytes, SurfelSet& out,
  const std::string& name)
{
  const Element* vertex = nullptr;
  for (const Element& element : header.elements)
  {
    if (element.name == "vertex")
    {
      vertex = &element;
    }
  }
  const std::int64_t vertexCount = vertex->count;
  // A corrupt count must not trigger a huge allocation before the truncation is found.
  const auto reserveFor = [remainingBytes](std::int64_t count) {
    return static_cast<std::size_t>(std::min<std::int64_t>(count, static_cast<std::int64_t>(remainingBytes)));
  };

  for (const Element& element : header.elements)
  {
    std::vector<Role> roles;
    std::array<bool, 12> has{};
    for (const Property& property : element.properties)
    {
      roles.push_back(roleOf(element.name, property));
      has[static_cast<int>(roles.back())] = true;
    }
    const auto present = [&has](Role role) { return has[static_cast<int>(role)]; };
    const bool isVertex = &element == vertex;
    const bool normals = present(Role::NX) && present(Role::NY) && present(Role::NZ);
    const bool colors = present(Role::Red) && present(Role::Green) && present(Role::Blue);
    const bool radii = present(Role::Radius);
    const bool isFace = element.name == "face";
    if (isVertex)
    {
      if (!present(Role::X) || !present(Role::Y) || !present(Role::Z))
      {
        throw Error(name + ", line " + std::to_string(element.line) +
          ": the vertex element lacks one of the properties x, y, z");
      }
      out.points.reserve(3 * reserveFor(element.count));
      if (normals)
      {
        out.normals.reserve(3 * reserveFor(element.count));
      }
      if (radii)
      {
        out.radii.reserve(reserveFor(element.count));
      }
      if (colors)
      {
        out.colors.reserve(3 * reserveFor(element.count));
      }
    }
    if (isFace)
    {
      if (!present(Role::FaceIndices))
      {
        throw Error(name + ", line " + std::to_string(element.line) +
          ": the face element has no list property vertex_indices (or vertex_index)");
      }
      out.faceOffsets.reserve(reserveFor(element.count) + 1);
      out.faceOffsets.push_back(0);
    }
    if (element.properties.empty())
    {
      continue;
    }

    Context context;
    context.element = &element;
    float point[3] = { 0, 0, 0 }, normal[3] = { 0, 0, 0 }, radius = 0;
    std::uint8_t color[3] = { 0, 0, 0 };
    for (std::int64_t index = 0; index < element.count; ++index)
    {
      context.index = index;
      bool sawIndices = false;
      for (std::size_t p = 0; p < element.properties.size(); ++p)
      {
        const Property& property = element.properties[p];
        context.property = &property;
        const Role role = roles[p];
        if (property.isList)
        {
          const std::int64_t count = readCount(body, property, context);
          const bool indices = role == Role::FaceIndices && !sawIndices;
          if (indices && count < 3)
          {
            body.failAtValue(context.describe() + " lists " + std::to_string(count) +
              " vertices, a face needs at least 3");
          }
          for (std::int64_t k = 0; k < count; ++k)
          {
            const double value = body.read(property.type, context);
            if (indices)
            {
              if (!(value >= 0 && value < static_cast<double>(vertexCount)) ||
                value != std::floor(value))
              {
                body.failAtValue(context.describe() + ": vertex index " + formatNumber(value) +
                  " out of range (the file has " + std::to_string(vertexCount) + " vertices)");
              }
              out.faceIndices.push_back(static_cast<std::int64_t>(value));
            }
          }
          if (indices)
          {
            sawIndices = true;
            out.faceOffsets.push_back(static_cast<std::int64_t>(out.faceIndices.size()));
          }
          continue;
        }
        const double value = body.read(property.type, context);
        if (!isVertex)
        {
          continue;
        }
        const auto single = [&] {
          float stored;
          if (!toSingle(value, stored))
          {
            body.failAtValue(context.describe() + ": " + shortNumber(value) + " is beyond single precision (+-3.4e38)");
          }
          return stored;
        };
        switch (role)
        {
          case Role::X:
            point[0] = single();
            break;
          case Role::Y:
            point[1] = single();
            break;
          case Role::Z:
            point[2] = single();
            break;
          case Role::NX:
            normal[0] = single();
            break;
          case Role::NY:
            normal[1] = single();
            break;
          case Role::NZ:
            normal[2] = single();
            break;
          case Role::Radius:
            radius = single();
            break;
          case Role::Red:
            color[0] = toColor(value, property.type);
            break;
          case Role::Green:
            color[1] = toColor(value, property.type);
            break;
          case Role::Blue:
            color[2] = toColor(value, property.type);
            break;
          default:
            break;
        }
      }
      if (isVertex)
      {
        out.points.insert(out.points.end(), point, point + 3);
        if (normals)
        {
          out.normals.insert(out.normals.end(), normal, normal + 3);
        }
        if (radii)
        {
          out.radii.push_back(radius);
        }
        if (colors)
        {
          out.colors.insert(out.colors.end(), color, color + 3);
        }
      }
    }
  }
  body.finish(header);
}

// Shortest text that reads back to the same float.
void appendFloat(std::string& text, float value)
{
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  text.append(buffer, result.ptr);
}

template <typename T>
void appendBinary(std::string& bytes, T value, bool swap)
{
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (swap)
  {
    std::reverse(raw, raw + sizeof(T));
  }
  bytes.append(raw, sizeof(T));
}

void checkConsistent(const SurfelSet& s, const std::string& path)
{
  const std::string prefix = "cannot write '" + path + "': ";
  const std::size_t n = s.size();
  if (s.points.size() % 3 != 0)
  {
    throw Error(prefix + "the point array's length is not a multiple of 3");
  }
  if (s.hasNormals() && s.normals.size() != 3 * n)
  {
    throw Error(prefix + "the set has " + std::to_string(n) + " points but " +
      std::to_string(s.normals.size() / 3) + " normals");
  }
  if (s.hasRadii() && s.radii.size() != n)
  {
    throw Error(prefix + "the set has " + std::to_string(n) + " points but " +
      std::to_string(s.radii.size()) + " radii");
  }
  if (s.hasColors() && s.colors.size() != 3 * n)
  {
    throw Error(prefix + "the set has " + std::to_string(n) + " points but " +
      std::to_string(s.colors.size() / 3) + " colours");
  }
  if (!s.faceOffsets.empty())
  {
    if (s.faceOffsets.front() != 0 ||
      s.faceOffsets.back() != static_cast<std::int64_t>(s.faceIndices.size()) ||
      !std::is_sorted(s.faceOffsets.begin(), s.faceOffsets.end()))
    {
      throw Error(prefix + "the face offsets do not describe the face index array");
    }
    if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    {
      throw Error(prefix + "too many points for 32-bit face indices");
    }
  }
  else if (!s.faceIndices.empty())
  {
    throw Error(prefix + "face indices without face offsets");
  }
}
} // namespace

SurfelSet parsePly(std::string_view content, const std::string& name)
{
  const Header header = parseHeader(content, name);
  bool hasVertex = false;
  for (const Element& element : header.elements)
  {
    hasVertex = hasVertex || element.name == "vertex";
  }
  if (!hasVertex)
  {
    throw Error(name + ", line " + std::to_string(header.bodyLine - 1) +
      ": the header declares no 'vertex' element");
  }
  SurfelSet out;
  const std::size_t remaining = content.size() - header.bodyOffset;
  if (header.format == PlyFormat::Ascii)
  {
    AsciiBody body(content, header, name);
    readBody(body, header, remaining, out, name);
  }
  else
  {
    BinaryBody body(content, header, name);
    readBody(body, header, remaining, out, name);
  }
  out.fieldValues = header.fieldValues;
  return out;
}

bool canReadPly(const std::string& path)
{
  const std::string prefix = readFilePrefix(path, 5);
  return prefix.rfind("ply\n", 0) == 0 || prefix.rfind("ply\r\n", 0) == 0;
}

SurfelSet readPly(const std::string& path)
{
  const std::string content = readFileContent(path);
  return parsePly(content, path);
}

void writePly(const std::string& path, const SurfelSet& s, PlyFormat format)
{
  checkConsistent(s, path);
  const std::size_t n = s.size();
  const std::size_t faces = s.faceCount();
  std::size_t longestFace = 0;
  for (std::size_t f = 0; f < faces; ++f)
  {
    longestFace = std::max<std::size_t>(longestFace, s.faceOffsets[f + 1] - s.faceOffsets[f]);
  }
  const bool byteCounts = longestFace <= 255;

  std::string header = "ply\nformat ";
  header += format == PlyFormat::Ascii ? "ascii"
    : format == PlyFormat::BinaryLittleEndian ? "binary_little_endian"
                                              : "binary_big_endian";
  header += " 1.0\ncomment SurfelKit surfel set\n";
  for (const auto& [name, value] : s.fieldValues)
  {
    // One word per name, so that the line reads back; others are left out.
    const bool oneWord = !name.empty() &&
      std::all_of(name.begin(), name.end(), [](char c) { return c > ' ' && c < 127; });
    if (oneWord && std::isfinite(value))
    {
      // The shortest text that reads back to the same double, whatever the locale.
      char number[32];
      const auto written = std::to_chars(number, number + sizeof number, value);
      header += std::string("obj_info ") + FieldValueTag + " " + name + " " + std::string(number, written.ptr) + "\n";
    }
  }
  header += "element vertex " + std::to_string(n) + "\n";
  header += "property float x\nproperty float y\nproperty float z\n";
  if (s.hasNormals())
  {
    header += "property float nx\nproperty float ny\nproperty float nz\n";
  }
  if (s.hasRadii())
  {
    header += "property float radius\n";
  }
  if (s.hasColors())
  {
    header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  }
  if (faces > 0)
  {
    header += "element face " + std::to_string(faces) + "\n";
    header += byteCounts ? "property list uchar int vertex_indices\n"
                         : "property list int int vertex_indices\n";
  }
  header += "end_header\n";

  const bool ascii = format == PlyFormat::Ascii;
  const bool swap = (format == PlyFormat::BinaryLittleEndian) != hostIsLittleEndian();
  writeFileAtomically(path, [&](std::ostream& stream) {
    stream.write(header.data(), static_cast<std::streamsize>(header.size()));
    std::string chunk;
    const auto flushIfFull = [&](bool force) {
      if (force || chunk.size() > (1u << 16))
      {
        stream.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
        chunk.clear();
      }
    };
    const auto putFloat = [&](float value, bool last) {
      if (ascii)
      {
        appendFloat(chunk, value);
        chunk += last ? '\n' : ' ';
      }
      else
      {
        appendBinary(chunk, value, swap);
      }
    };
    for (std::size_t i = 0; i < n; ++i)
    {
      const bool more = s.hasNormals() || s.hasRadii() || s.hasColors();
      putFloat(s.points[3 * i], false);
      putFloat(s.points[3 * i + 1], false);
      putFloat(s.points[3 * i + 2], !more);
      if (s.hasNormals())
      {
        const bool last = !s.hasRadii() && !s.hasColors();
        putFloat(s.normals[3 * i], false);
        putFloat(s.normals[3 * i + 1], false);
        putFloat(s.normals[3 * i + 2], last);
      }
      if (s.hasRadii())
      {
        putFloat(s.radii[i], !s.hasColors());
      }
      if (s.hasColors())
      {
        for (int c = 0; c < 3; ++c)
        {
          const std::uint8_t value = s.colors[3 * i + c];
          if (ascii)
          {
            chunk += std::to_string(value);
            chunk += c == 2 ? '\n' : ' ';
          }
          else
          {
            chunk += static_cast<char>(value);
          }
        }
      }
      flushIfFull(false);
    }
    for (std::size_t f = 0; f < faces; ++f)
    {
      const std::int64_t begin = s.faceOffsets[f], end = s.faceOffsets[f + 1];
      const std::int64_t count = end - begin;
      if (count < 3)
      {
        throw Error("cannot write '" + path + "': face " + std::to_string(f) + " has " + std::to_string(count) +
          " vertices, and a face needs at least 3 (as the reader requires)");
      }
      if (ascii)
      {
        chunk += std::to_string(count);
      }
      else if (byteCounts)
      {
        chunk += static_cast<char>(static_cast<std::uint8_t>(count));
      }
      else
      {
        appendBinary(chunk, static_cast<std::int32_t>(count), swap);
      }
      for (std::int64_t k = begin; k < end; ++k)
      {
        const std::int64_t index = s.faceIndices[k];
        // Checked here rather than up front: this pass reads the indices anyway, and a
        // failure this late is exactly what the atomic write protects against.
        if (index < 0 || index >= static_cast<std::int64_t>(n))
        {
          throw Error("cannot write '" + path + "': face " + std::to_string(f) +
            " refers to vertex " + std::to_string(index) + ", but the set has " +
            std::to_string(n) + " points");
        }
        if (ascii)
        {
          chunk += ' ';
          chunk += std::to_string(index);
        }
        else
        {
          appendBinary(chunk, static_cast<std::int32_t>(index), swap);
        }
      }
      if (ascii)
      {
        chunk += '\n';
      }
      flushIfFull(false);
    }
    flushIfFull(true);
  });
}
} // namespace surfelkit
