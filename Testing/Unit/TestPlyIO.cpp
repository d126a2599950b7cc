// SPDX-License-Identifier: BSD-3-Clause
#include "IoTestHelpers.h"

#include "common/Error.h"
#include "io/AtomicFile.h"
#include "io/PlyIO.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <sys/stat.h>

using namespace surfelkit;
using iotest::expectError;
using iotest::readBytes;
using iotest::scratch;
using iotest::writeBytes;

namespace
{
// Writes PLY bodies value by value in any of the three encodings, independently of
// the writer under test, so that the reader is checked against bytes laid out by hand.
class PlyBuilder
{
public:
  explicit PlyBuilder(PlyFormat format)
    : Format(format)
  {
  }

  void header(const std::string& lines)
  {
    const char* name = this->Format == PlyFormat::Ascii ? "ascii"
      : this->Format == PlyFormat::BinaryLittleEndian   ? "binary_little_endian"
                                                        : "binary_big_endian";
    this->Bytes = "ply\nformat " + std::string(name) + " 1.0\n" + lines + "end_header\n";
    this->HeaderSize = this->Bytes.size();
    this->HeaderLines = static_cast<std::size_t>(std::count(this->Bytes.begin(), this->Bytes.end(), '\n'));
  }

  template <typename T>
  void put(T value)
  {
    if (this->Format == PlyFormat::Ascii)
    {
      std::ostringstream text;
      text << std::setprecision(17);
      if constexpr (sizeof(T) == 1)
      {
        text << static_cast<int>(value);
      }
      else
      {
        text << value;
      }
      this->Bytes += (this->AtLineStart ? "" : " ") + text.str();
      this->AtLineStart = false;
      return;
    }
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if ((this->Format == PlyFormat::BinaryBigEndian) == hostIsLittleEndian())
    {
      std::reverse(raw, raw + sizeof(T));
    }
    this->Bytes.append(raw, sizeof(T));
  }

  void endRecord()
  {
    if (this->Format == PlyFormat::Ascii)
    {
      this->Bytes += "\n";
      this->AtLineStart = true;
    }
  }

  std::string Bytes;
  std::size_t HeaderSize = 0;
  std::size_t HeaderLines = 0;

private:
  PlyFormat Format;
  bool AtLineStart = true;
};

// Every PLY scalar type under both spellings, list properties in the vertex element,
// an unknown element between vertex and face, and extra face properties.
const char* const MixedHeader = "comment every scalar type, unknown properties and elements\n"
                                "obj_info hand-written\n"
                                "element vertex 2\n"
                                "property char flag\n"
                                "property double x\n"
                                "property float32 y\n"
                                "property int16 z\n"
                                "property list uint8 int32 tags\n"
                                "property float nx\n"
                                "property float ny\n"
                                "property float nz\n"
                                "property uint radius\n"
                                "property uint8 diffuse_red\n"
                                "property uchar diffuse_green\n"
                                "property uchar diffuse_blue\n"
                                "property ushort u16\n"
                                "property int8 i8\n"
                                "property float64 f64\n"
                                "element edge 1\n"
                                "property int vertex1\n"
                                "property uint32 vertex2\n"
                                "element face 2\n"
                                "property uchar flags\n"
                                "property list int uint vertex_index\n"
                                "property float quality\n";

// badIndex replaces the last face index; returns the offset/line where it was written.
PlyBuilder mixedFile(PlyFormat format, std::uint32_t lastIndex = 0, std::size_t* lastIndexAt = nullptr)
{
  PlyBuilder b(format);
  b.header(MixedHeader);
  // vertex 0
  b.put<std::int8_t>(-3);
  b.put<double>(1.5);
  b.put<float>(-2.25f);
  b.put<std::int16_t>(-7);
  b.put<std::uint8_t>(2);
  b.put<std::int32_t>(11);
  b.put<std::int32_t>(12);
  b.put<float>(0.f);
  b.put<float>(0.f);
  b.put<float>(1.f);
  b.put<std::uint32_t>(4);
  b.put<std::uint8_t>(10);
  b.put<std::uint8_t>(20);
  b.put<std::uint8_t>(30);
  b.put<std::uint16_t>(65535);
  b.put<std::int8_t>(-128);
  b.put<double>(1e300);
  b.endRecord();
  // vertex 1
  b.put<std::int8_t>(5);
  b.put<double>(1e-7);
  b.put<float>(3.f);
  b.put<std::int16_t>(32767);
  b.put<std::uint8_t>(0);
  b.put<float>(1.f);
  b.put<float>(0.f);
  b.put<float>(0.f);
  b.put<std::uint32_t>(2);
  b.put<std::uint8_t>(255);
  b.put<std::uint8_t>(0);
  b.put<std::uint8_t>(128);
  b.put<std::uint16_t>(0);
  b.put<std::int8_t>(127);
  b.put<double>(-0.5);
  b.endRecord();
  // edge
  b.put<std::int32_t>(0);
  b.put<std::uint32_t>(1);
  b.endRecord();
  // faces
  b.put<std::uint8_t>(1);
  b.put<std::int32_t>(3);
  b.put<std::uint32_t>(0);
  b.put<std::uint32_t>(1);
  b.put<std::uint32_t>(0);
  b.put<float>(0.5f);
  b.endRecord();
  b.put<std::uint8_t>(2);
  b.put<std::int32_t>(4);
  b.put<std::uint32_t>(1);
  b.put<std::uint32_t>(0);
  b.put<std::uint32_t>(1);
  if (lastIndexAt)
  {
    *lastIndexAt = b.Bytes.size();
  }
  b.put<std::uint32_t>(lastIndex);
  b.put<float>(1.f);
  b.endRecord();
  return b;
}

void expectMixedContent(const SurfelSet& s)
{
  EXPECT_EQ(s.points, (std::vector<float>{ 1.5f, -2.25f, -7.f, static_cast<float>(1e-7), 3.f, 32767.f }));
  EXPECT_EQ(s.normals, (std::vector<float>{ 0.f, 0.f, 1.f, 1.f, 0.f, 0.f }));
  EXPECT_EQ(s.radii, (std::vector<float>{ 4.f, 2.f }));
  EXPECT_EQ(s.colors, (std::vector<std::uint8_t>{ 10, 20, 30, 255, 0, 128 }));
  EXPECT_EQ(s.faceOffsets, (std::vector<std::int64_t>{ 0, 3, 7 }));
  EXPECT_EQ(s.faceIndices, (std::vector<std::int64_t>{ 0, 1, 0, 1, 0, 1, 0 }));
}

// Bitwise, so that -0.0 versus 0.0 or a changed NaN payload would be caught.
void expectSameBits(const std::vector<float>& expected, const std::vector<float>& actual)
{
  ASSERT_EQ(expected.size(), actual.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    std::uint32_t a, b;
    std::memcpy(&a, &expected[i], 4);
    std::memcpy(&b, &actual[i], 4);
    EXPECT_EQ(a, b) << "value " << i << ": expected " << expected[i] << ", got " << actual[i];
  }
}

SurfelSet awkwardSurfels(bool normals, bool radii, bool colors)
{
  SurfelSet s;
  s.points = { 0.1f, -0.f, 123456.789f, 1e-38f, -3.4e38f, 7.f, 2.5f, 1.f / 3.f, -1e-45f };
  if (normals)
  {
    s.normals = { 0.f, 0.f, 1.f, 0.6f, -0.8f, 0.f, 0.57735026f, 0.57735026f, -0.57735026f };
  }
  if (radii)
  {
    s.radii = { 0.01f, 2.f, 1e-5f };
  }
  if (colors)
  {
    s.colors = { 0, 128, 255, 1, 2, 3, 254, 253, 252 };
  }
  return s;
}

const PlyFormat AllFormats[] = { PlyFormat::Ascii, PlyFormat::BinaryLittleEndian,
  PlyFormat::BinaryBigEndian };

const char* formatName(PlyFormat format)
{
  return format == PlyFormat::Ascii ? "ascii"
    : format == PlyFormat::BinaryLittleEndian ? "binary little endian"
                                              : "binary big endian";
}
} // namespace

TEST(PlyIO, RoundTripEveryFormatAndAttributeCombination)
{
  const std::string path = scratch("roundtrip.ply");
  for (PlyFormat format : AllFormats)
  {
    for (int mask = 0; mask < 8; ++mask)
    {
      SCOPED_TRACE(std::string(formatName(format)) + ", attributes " + std::to_string(mask));
      const SurfelSet written = awkwardSurfels(mask & 1, mask & 2, mask & 4);
      writePly(path, written, format);
      const SurfelSet read = readPly(path);
      expectSameBits(written.points, read.points);
      expectSameBits(written.normals, read.normals);
      expectSameBits(written.radii, read.radii);
      EXPECT_EQ(written.colors, read.colors);
      EXPECT_TRUE(read.faceOffsets.empty());
      EXPECT_TRUE(read.faceIndices.empty());
    }
  }
}

TEST(PlyIO, RoundTripMeshWithLongFace)
{
  SurfelSet mesh;
  const int n = 300;
  for (int i = 0; i < n; ++i)
  {
    mesh.points.insert(mesh.points.end(), { std::cos(i * 0.02f), std::sin(i * 0.02f), 0.f });
  }
  // A triangle, a quad and one polygon too long for a uchar count, which makes the
  // writer switch the list count type.
  mesh.faceOffsets = { 0, 3, 7, 7 + n };
  mesh.faceIndices = { 0, 1, 2, 3, 4, 5, 6 };
  for (int i = 0; i < n; ++i)
  {
    mesh.faceIndices.push_back(n - 1 - i);
  }
  const std::string path = scratch("mesh.ply");
  for (PlyFormat format : AllFormats)
  {
    SCOPED_TRACE(formatName(format));
    writePly(path, mesh, format);
    const SurfelSet read = readPly(path);
    expectSameBits(mesh.points, read.points);
    EXPECT_EQ(mesh.faceOffsets, read.faceOffsets);
    EXPECT_EQ(mesh.faceIndices, read.faceIndices);
    EXPECT_EQ(3u, read.faceCount());
  }
}

TEST(PlyIO, FieldValuesRoundTripAsObjInfoLines)
{
  SurfelSet s = awkwardSurfels(true, true, false);
  s.fieldValues = { { "EulerCharacteristic", -4 }, { "LatticeSpacing", 0.1 + 1e-17 }, { "Tiny", 1e-300 },
    { "two words", 1 }, { "NotFinite", std::numeric_limits<double>::infinity() } };
  const std::string path = scratch("fields.ply");
  for (PlyFormat format : AllFormats)
  {
    SCOPED_TRACE(formatName(format));
    writePly(path, s, format);
    const SurfelSet read = readPly(path);
    // Names of more than one word and values that are not finite cannot be read back,
    // and are left out; the rest come back exactly.
    const std::vector<std::pair<std::string, double>> kept(s.fieldValues.begin(), s.fieldValues.begin() + 3);
    EXPECT_EQ(read.fieldValues, kept);
    expectSameBits(s.points, read.points);
  }
  // Other programs' obj_info lines, and a malformed one of ours, are skipped.
  writeBytes(path, "ply\nformat ascii 1.0\nobj_info num_cols 640\nobj_info surfelkit-field Broken\n"
                   "obj_info surfelkit-field Bad x\nobj_info surfelkit-field Count 7\nelement vertex 1\n"
                   "property float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n");
  const SurfelSet read = readPly(path);
  ASSERT_EQ(read.fieldValues.size(), 1u);
  EXPECT_EQ(read.fieldValues[0].first, "Count");
  EXPECT_EQ(read.fieldValues[0].second, 7.0);
}

TEST(PlyIO, WritesTheDocumentedAsciiLayout)
{
  SurfelSet s;
  s.points = { 0.5f, -1.f, 2.f };
  s.normals = { 0.f, 0.f, 1.f };
  s.radii = { 0.25f };
  s.colors = { 1, 2, 3 };
  const std::string path = scratch("layout.ply");
  writePly(path, s, PlyFormat::Ascii);
  EXPECT_EQ(readBytes(path),
    "ply\nformat ascii 1.0\ncomment SurfelKit surfel set\nelement vertex 1\n"
    "property float x\nproperty float y\nproperty float z\n"
    "property float nx\nproperty float ny\nproperty float nz\n"
    "property float radius\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\n"
    "end_header\n0.5 -1 2 0 0 1 0.25 1 2 3\n");
}

TEST(PlyIO, BinaryIsFloat32WithUcharColours)
{
  const SurfelSet s = awkwardSurfels(true, true, true);
  const std::string path = scratch("size.ply");
  writePly(path, s, PlyFormat::BinaryLittleEndian);
  const std::string bytes = readBytes(path);
  const std::size_t header = bytes.find("end_header\n") + 11;
  EXPECT_EQ(bytes.size() - header, 3u * (7 * 4 + 3));
  float first;
  std::memcpy(&first, bytes.data() + header, 4);
  EXPECT_EQ(first, 0.1f);
}

TEST(PlyIO, ReadsEveryScalarTypeAndSkipsUnknownData)
{
  for (PlyFormat format : AllFormats)
  {
    SCOPED_TRACE(formatName(format));
    const PlyBuilder b = mixedFile(format);
    const std::string path = scratch("mixed.ply");
    writeBytes(path, b.Bytes);
    expectMixedContent(readPly(path));
  }
}

TEST(PlyIO, HandWrittenBigEndianBytes)
{
  // Independent of PlyBuilder: one vertex x y z as big-endian float32, spelled out.
  std::string bytes = "ply\nformat binary_big_endian 1.0\nelement vertex 1\n"
                      "property float x\nproperty float y\nproperty float z\nend_header\n";
  const unsigned char body[] = { 0x3f, 0x80, 0x00, 0x00, 0xc0, 0x00, 0x00, 0x00, 0x40, 0x49,
    0x0f, 0xdb };
  bytes.append(reinterpret_cast<const char*>(body), sizeof(body));
  const std::string path = scratch("be.ply");
  writeBytes(path, bytes);
  const SurfelSet s = readPly(path);
  EXPECT_EQ(s.points, (std::vector<float>{ 1.f, -2.f, 3.14159274f }));
  EXPECT_FALSE(s.hasNormals());
  EXPECT_FALSE(s.hasRadii());
  EXPECT_FALSE(s.hasColors());
}

TEST(PlyIO, FloatColoursAreScaledFromUnitRange)
{
  const std::string text = "ply\r\nformat ascii 1.0\r\nelement vertex 2\r\nproperty float x\r\n"
                           "property float y\r\nproperty float z\r\nproperty float red\r\n"
                           "property float green\r\nproperty float blue\r\nend_header\r\n"
                           "0 0 0 1 0.5 0\r\n1 1 1 2 -1 0.2\r\n";
  const SurfelSet s = parsePly(text, "colours.ply");
  EXPECT_EQ(s.colors, (std::vector<std::uint8_t>{ 255, 128, 0, 255, 0, 51 }));
}

TEST(PlyIO, NaNCoordinatesAreReadForTheFiltersToReject)
{
  const std::string text = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                           "property float y\nproperty float z\nend_header\nnan 1 inf\n";
  const SurfelSet s = parsePly(text, "nan.ply");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(std::isnan(s.points[0]));
  EXPECT_EQ(s.points[1], 1.f);
  EXPECT_TRUE(std::isinf(s.points[2]));
}

TEST(PlyIO, VertexOnlyFileAndEmptyFaceElement)
{
  const std::string text = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                           "property float y\nproperty float z\nelement face 0\n"
                           "property list uchar int vertex_indices\nend_header\n1 2 3\n";
  const SurfelSet s = parsePly(text, "b9.ply");
  EXPECT_EQ(s.points, (std::vector<float>{ 1, 2, 3 }));
  EXPECT_EQ(s.faceCount(), 0u);
  EXPECT_TRUE(s.faceIndices.empty());
}

TEST(PlyIO, HeaderErrorsNameTheLine)
{
  const std::string vertex = "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n";
  expectError([] { parsePly("", "e.ply"); }, { "e.ply", "line 1", "empty" });
  expectError([] { parsePly("OFF\n3 1 0\n", "e.ply"); }, { "line 1", "not a PLY file" });
  expectError([&] { parsePly("ply\nformat binary_middle_endian 1.0\n" + vertex + "end_header\n", "e.ply"); },
    { "line 2", "unknown PLY format 'binary_middle_endian'" });
  expectError([&] { parsePly("ply\nformat ascii 2.0\n" + vertex + "end_header\n", "e.ply"); },
    { "line 2", "version" });
  expectError([] { parsePly("ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n", "e.ply"); },
    { "line 4", "unknown property type" });
  expectError([] { parsePly("ply\nformat ascii 1.0\nelement vertex -4\nend_header\n", "e.ply"); },
    { "line 3", "count" });
  expectError([] { parsePly("ply\nformat ascii 1.0\nelement vertex many\nend_header\n", "e.ply"); },
    { "line 3", "count" });
  expectError([] { parsePly("ply\nformat ascii 1.0\nproperty float x\nend_header\n", "e.ply"); },
    { "line 3", "before any element" });
  expectError([] { parsePly("ply\nformat ascii 1.0\nelement vertex 1\nproperty list float int x\nend_header\n", "e.ply"); },
    { "line 4", "integer" });
  expectError([&] { parsePly("ply\nformat ascii 1.0\n" + vertex + "vertices 3\nend_header\n", "e.ply"); },
    { "line 7", "unknown header keyword 'vertices'" });
  expectError([&] { parsePly("ply\nformat ascii 1.0\n" + vertex, "e.ply"); },
    { "line 7", "end_header" });
  expectError([&] { parsePly("ply\n" + vertex + "end_header\n", "e.ply"); },
    { "line 6", "no 'format'" });
  expectError([&] { parsePly("ply\nformat ascii 1.0\n" + vertex + vertex + "end_header\n", "e.ply"); },
    { "line 7", "second 'vertex'" });
  expectError([] { parsePly("ply\nformat ascii 1.0\nelement point 1\nproperty float x\nend_header\n1\n", "e.ply"); },
    { "no 'vertex' element" });
  expectError([] { parsePly("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n", "e.ply"); },
    { "line 3", "x, y, z" });
  expectError([&] { parsePly("ply\nformat ascii 1.0\n" + vertex + "element face 1\nproperty int n\nend_header\n0 0 0\n1\n", "e.ply"); },
    { "line 7", "vertex_indices" });
}

TEST(PlyIO, AsciiBodyErrorsNameTheLine)
{
  const PlyBuilder b = mixedFile(PlyFormat::Ascii);
  const std::size_t firstBodyLine = b.HeaderLines + 1;

  std::string badNumber = b.Bytes;
  badNumber.replace(badNumber.find(" 1.5 "), 5, " 1.5x ");
  expectError([&] { parsePly(badNumber, "bad.ply"); },
    { "bad.ply", "line " + std::to_string(firstBodyLine), "'1.5x'", "'vertex' 0 of 2, property 'x'" });

  // Cut after the first vertex: the second is missing.
  const std::string cut = b.Bytes.substr(0, b.Bytes.find('\n', b.HeaderSize) + 1);
  expectError([&] { parsePly(cut, "cut.ply"); },
    { "line " + std::to_string(firstBodyLine + 1), "unexpected end of file", "'vertex' 1 of 2" });

  // An element's name comes from the file: the message shows it escaped.
  const std::string odd = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                          "property float z\nelement bl\x01" "b 1\nproperty float w\nend_header\n0 0 0\nq\n";
  expectError([&] { parsePly(odd, "odd.ply"); }, { "line 11", "'bl\\x01b' 0 of 1, property 'w'", "got 'q'" });

  expectError([&] { parsePly(b.Bytes + "\n7 7 7\n", "long.ply"); },
    { "line " + std::to_string(firstBodyLine + 6), "more data than the header declares" });

  // The quad's last index on the last line names vertex 2 of a 2-vertex file.
  const PlyBuilder outOfRange = mixedFile(PlyFormat::Ascii, 2);
  expectError([&] { parsePly(outOfRange.Bytes, "range.ply"); },
    { "line " + std::to_string(firstBodyLine + 4), "'face' 1 of 2", "vertex index 2", "out of range" });

  const std::string text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                           "property float y\nproperty float z\nelement face 2\n"
                           "property list uchar int vertex_indices\nend_header\n"
                           "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  expectError([&] { parsePly(text + "3 0 -1 2\n", "neg.ply"); }, { "line 14", "vertex index -1", "out of range" });
  expectError([&] { parsePly(text + "2 0 1\n", "short.ply"); }, { "line 14", "at least 3" });
  expectError([&] { parsePly(text + "3 0 1.5 2\n", "frac.ply"); }, { "line 14", "vertex index 1.5" });
  // A count no count type holds (ascii values are not held to their type): the cast to
  // a 64-bit count was undefined for 1e19 and gave -9223372036854775808 for 1e300.
  expectError([&] { parsePly(text + "1e19 0 1 2\n", "huge.ply"); }, { "line 14", "invalid list length 1e+19" });
  // A finite coordinate that single precision cannot hold is refused, not read as
  // infinity (nan and inf in the file are read: NaNCoordinatesAreReadForTheFiltersToReject).
  std::string far = text + "3 0 1 2\n";
  far.replace(far.find("\n1 0 0\n"), 7, "\n1e39 0 0\n");
  expectError([&] { parsePly(far, "far.ply"); }, { "line 11", "'vertex' 1 of 3", "property 'x'", "1e+39 is beyond single precision" });
  expectError([&] { parsePly(text + "1e300 0 1 2\n", "huge.ply"); }, { "line 14", "invalid list length 1.0000000000000001e+300" });
}

TEST(PlyIO, BinaryBodyErrorsNameTheByteOffset)
{
  for (PlyFormat format : { PlyFormat::BinaryLittleEndian, PlyFormat::BinaryBigEndian })
  {
    SCOPED_TRACE(formatName(format));
    const PlyBuilder b = mixedFile(format);
    // flag (1 byte) and x (8) fit, y (4) starts at header + 9 with 1 byte left.
    const std::string truncated = b.Bytes.substr(0, b.HeaderSize + 10);
    expectError([&] { parsePly(truncated, "t.ply"); },
      { "t.ply", "byte offset " + std::to_string(b.HeaderSize + 9), "truncated",
        "'vertex' 0 of 2, property 'y'", "needs 4 bytes, 1 left" });

    const std::string headerOnly = b.Bytes.substr(0, b.HeaderSize);
    expectError([&] { parsePly(headerOnly, "t.ply"); },
      { "byte offset " + std::to_string(b.HeaderSize), "truncated", "property 'flag'" });

    expectError([&] { parsePly(b.Bytes + "xyz", "extra.ply"); },
      { "byte offset " + std::to_string(b.Bytes.size()), "3 bytes after the last element" });

    std::size_t at = 0;
    const PlyBuilder outOfRange = mixedFile(format, 7, &at);
    expectError([&] { parsePly(outOfRange.Bytes, "r.ply"); },
      { "byte offset " + std::to_string(at), "'face' 1 of 2", "vertex index 7", "out of range (the file has 2 vertices)" });
  }
}

TEST(PlyIO, HugeCountInCorruptHeaderFailsCleanly)
{
  // Must report the truncation, not try to allocate a billion points first.
  const std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                            "property float x\nproperty float y\nproperty float z\nend_header\n" +
    std::string(12, '\0');
  const std::size_t header = bytes.size() - 12;
  expectError([&] { parsePly(bytes, "huge.ply"); },
    { "byte offset " + std::to_string(header + 12), "'vertex' 1 of 4000000000" });
}

TEST(PlyIO, MissingFile)
{
  iotest::expectMissingFileRejected("does-not-exist.ply", readPly, canReadPly);
  iotest::expectNonFilesRejected(readPly);
}

TEST(PlyIO, CanReadChecksTheMagic)
{
  const std::string ply = scratch("magic.ply");
  writePly(ply, awkwardSurfels(false, false, false));
  EXPECT_TRUE(canReadPly(ply));
  EXPECT_FALSE(canReadPly(iotest::scratchFile("magic-not.ply", "OFF\n0 0 0\n")));
}

TEST(PlyIO, WriterRejectsInconsistentArraysAndKeepsTheOldFile)
{
  const std::string path = scratch("keep.ply");
  iotest::temporaryFilesBeside(path, true);
  writePly(path, awkwardSurfels(true, true, true));
  const std::string before = readBytes(path);
  ASSERT_FALSE(before.empty());

  SurfelSet badNormals = awkwardSurfels(true, true, true);
  badNormals.normals.pop_back();
  expectError([&] { writePly(path, badNormals); }, { path, "3 points but 2 normals" });
  SurfelSet badRadii = awkwardSurfels(true, true, true);
  badRadii.radii.push_back(1.f);
  expectError([&] { writePly(path, badRadii); }, { "3 points but 4 radii" });
  SurfelSet badColors = awkwardSurfels(false, false, true);
  badColors.colors.resize(3);
  expectError([&] { writePly(path, badColors); }, { "3 points but 1 colours" });
  SurfelSet badOffsets = awkwardSurfels(false, false, false);
  badOffsets.faceOffsets = { 0, 3 };
  badOffsets.faceIndices = { 0, 1 };
  expectError([&] { writePly(path, badOffsets); }, { "face offsets" });
  // A file the reader would refuse is not written (it needs 3 corners a face).
  SurfelSet edge = awkwardSurfels(false, false, false);
  edge.faceOffsets = { 0, 2 };
  edge.faceIndices = { 0, 1 };
  expectError([&] { writePly(path, edge); }, { "face 0 has 2 vertices", "at least 3" });

  EXPECT_EQ(readBytes(path), before);
  EXPECT_EQ(iotest::temporaryFilesBeside(path), 0);
}

TEST(PlyIO, FailureMidWriteLeavesTheOldFileAndNoTemporary)
{
  const std::string path = scratch("midway.ply");
  iotest::temporaryFilesBeside(path, true);
  writePly(path, awkwardSurfels(true, true, false), PlyFormat::Ascii);
  const std::string before = readBytes(path);

  // Many vertices are written before the bad index of the last face is reached.
  SurfelSet mesh;
  for (int i = 0; i < 100000; ++i)
  {
    mesh.points.insert(mesh.points.end(), { float(i), 0.f, 0.f });
  }
  mesh.faceOffsets = { 0, 3, 6 };
  mesh.faceIndices = { 0, 1, 2, 0, 1, 100000 };
  for (PlyFormat format : AllFormats)
  {
    SCOPED_TRACE(formatName(format));
    expectError([&] { writePly(path, mesh, format); },
      { path, "face 1 refers to vertex 100000", "100000 points" });
    EXPECT_EQ(readBytes(path), before);
    EXPECT_EQ(iotest::temporaryFilesBeside(path), 0);
  }
}

TEST(PlyIO, WriteIntoMissingFolderFailsAndCreatesNothing)
{
  const std::filesystem::path folder = std::filesystem::path(scratch("")) / "no-such-folder";
  std::filesystem::remove_all(folder);
  const std::string path = (folder / "out.ply").string();
  expectError([&] { writePly(path, awkwardSurfels(true, true, true)); },
    { "cannot write '" + path + "'", "temporary file", "No such file" });
  EXPECT_FALSE(std::filesystem::exists(folder));
}

TEST(AtomicFile, WritesThroughALinkAndRefusesWhatIsNoFile)
{
  const std::string target = scratch("linked-target.txt"), link = scratch("the-link.txt");
  std::filesystem::remove(link);
  writeFileAtomically(target, [](std::ostream& out) { out << "old"; });
  std::filesystem::create_symlink(std::filesystem::path(target).filename(), link);
  writeFileAtomically(link, [](std::ostream& out) { out << "new"; });
  EXPECT_TRUE(std::filesystem::is_symlink(std::filesystem::symlink_status(link)));
  EXPECT_EQ(readBytes(target), "new");
  EXPECT_EQ(iotest::temporaryFilesBeside(target), 0);

  const std::string pipe = scratch("a-pipe");
  std::filesystem::remove(pipe);
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
  expectError([&] { writeFileAtomically(pipe, [](std::ostream& out) { out << "x"; }); },
    { pipe, "not a regular file" });
  EXPECT_TRUE(std::filesystem::is_fifo(pipe));
  const std::string folder = scratch("a-folder-to-write");
  std::filesystem::create_directories(folder);
  expectError([&] { writeFileAtomically(folder, [](std::ostream& out) { out << "x"; }); },
    { folder, "a directory" });
}

TEST(AtomicFile, ReplacesOnlyWhenComplete)
{
  const std::string path = scratch("atomic.txt");
  iotest::temporaryFilesBeside(path, true);
  writeFileAtomically(path, [](std::ostream& out) { out << "first"; });
  EXPECT_EQ(readBytes(path), "first");

  expectError(
    [&] {
      writeFileAtomically(path, [](std::ostream& out) {
        out << "half of the second version";
        throw Error("simulated failure");
      });
    },
    { "simulated failure" });
  EXPECT_EQ(readBytes(path), "first");
  EXPECT_EQ(iotest::temporaryFilesBeside(path), 0);

  writeFileAtomically(path, [](std::ostream& out) { out << "second"; });
  EXPECT_EQ(readBytes(path), "second");
  EXPECT_EQ(iotest::temporaryFilesBeside(path), 0);

  expectError([] { writeFileAtomically("", [](std::ostream&) {}); }, { "no file name" });
}

TEST(AtomicFile, StreamFailureIsAnError)
{
  const std::string path = scratch("atomic-bad.txt");
  iotest::temporaryFilesBeside(path, true);
  writeFileAtomically(path, [](std::ostream& out) { out << "old"; });
  expectError([&] { writeFileAtomically(path, [](std::ostream& out) { out.setstate(std::ios::badbit); }); },
    { "writing failed" });
  EXPECT_EQ(readBytes(path), "old");
  EXPECT_EQ(iotest::temporaryFilesBeside(path), 0);
}
