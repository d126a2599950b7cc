// SPDX-License-Identifier: BSD-3-Clause
#include "IoTestHelpers.h"

#include "common/Error.h"
#include "io/OffIO.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

using namespace surfelkit;
using iotest::expectError;
using iotest::scratch;
using iotest::writeBytes;

TEST(OffIO, QuadAndTriangleWithCommentsAndBlankLines)
{
  const std::string text = "# a comment before the keyword\n"
                           "OFF\n"
                           "\n"
                           "5 2 0   # counts\n"
                           "0 0 0\n"
                           "1 0 0\n"
                           "   # an indented comment\n"
                           "1 1 0\n"
                           "0 1 0\n"
                           "0.5 0.5 1e1\n"
                           "4 0 1 2 3\n"
                           "3  3 2 4   255 0 0  # a face colour, ignored\n";
  const SurfelSet s = parseOff(text, "quad.off");
  EXPECT_EQ(s.points, (std::vector<float>{ 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5f, 0.5f, 10 }));
  EXPECT_EQ(s.faceOffsets, (std::vector<std::int64_t>{ 0, 4, 7 }));
  EXPECT_EQ(s.faceIndices, (std::vector<std::int64_t>{ 0, 1, 2, 3, 3, 2, 4 }));
  EXPECT_FALSE(s.hasNormals());
  EXPECT_FALSE(s.hasColors());
  EXPECT_FALSE(s.hasRadii());
}

TEST(OffIO, CountsOnTheKeywordLineAndNoKeyword)
{
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  for (const std::string& head : { "OFF 3 1 0\n", "OFF 3 1\n", "3 1 0\n", "OFF\r\n3 1 0\r\n" })
  {
    SCOPED_TRACE(head);
    const SurfelSet s = parseOff(head + body, "tri.off");
    EXPECT_EQ(s.points, (std::vector<float>{ 0, 0, 0, 1, 0, 0, 0, 1, 0 }));
    EXPECT_EQ(s.faceOffsets, (std::vector<std::int64_t>{ 0, 3 }));
    EXPECT_EQ(s.faceIndices, (std::vector<std::int64_t>{ 0, 1, 2 }));
  }
}

TEST(OffIO, VertexOnlyFileIsAPointSet)
{
  const SurfelSet s = parseOff("OFF\n2 0 0\n1 2 3\n-4 5.5 6\n", "points.off");
  EXPECT_EQ(s.points, (std::vector<float>{ 1, 2, 3, -4, 5.5f, 6 }));
  EXPECT_EQ(s.faceCount(), 0u);
  EXPECT_TRUE(s.faceOffsets.empty());
  EXPECT_TRUE(s.faceIndices.empty());
}

TEST(OffIO, NormalsColoursAndHomogeneousVariants)
{
  const SurfelSet n = parseOff("NOFF\n2 0 0\n1 2 3 0 0 1\n4 5 6 1 0 0\n", "n.off");
  EXPECT_EQ(n.points, (std::vector<float>{ 1, 2, 3, 4, 5, 6 }));
  EXPECT_EQ(n.normals, (std::vector<float>{ 0, 0, 1, 1, 0, 0 }));

  // Integer colours are 0..255, colours with a decimal point 0..1; alpha is dropped.
  const SurfelSet c = parseOff("COFF\n3 0 0\n0 0 0 192 10 0 255\n1 0 0 1.0 0.5 0\n2 0 0 0 0 255\n", "c.off");
  EXPECT_EQ(c.colors, (std::vector<std::uint8_t>{ 192, 10, 0, 255, 128, 0, 0, 0, 255 }));
  EXPECT_FALSE(c.hasNormals());

  const SurfelSet cn = parseOff("CNOFF 1 0 0\n1 2 3 0 1 0 7 8 9\n", "cn.off");
  EXPECT_EQ(cn.points, (std::vector<float>{ 1, 2, 3 }));
  EXPECT_EQ(cn.normals, (std::vector<float>{ 0, 1, 0 }));
  EXPECT_EQ(cn.colors, (std::vector<std::uint8_t>{ 7, 8, 9 }));

  const SurfelSet h = parseOff("4OFF\n1 0 0\n2 4 6 2\n", "h.off");
  EXPECT_EQ(h.points, (std::vector<float>{ 1, 2, 3 }));

  // Texture coordinates follow the colour and are skipped.
  const SurfelSet st = parseOff("STCOFF\n1 0 0\n1 2 3 4 5 6 255 0.25 0.75\n", "st.off");
  EXPECT_EQ(st.points, (std::vector<float>{ 1, 2, 3 }));
  EXPECT_EQ(st.colors, (std::vector<std::uint8_t>{ 4, 5, 6 }));
}

TEST(OffIO, HomogeneousWMustBeFiniteAndNonZero)
{
  // x/w with w = 0 would be an infinite point; the file is wrong, so say where.
  expectError([] { parseOff("4OFF\n2 0 0\n1 2 3 1\n2 4 6 0\n", "w.off"); },
    { "w.off, line 4", "vertex 1", "'0'", "finite non-zero" });
  expectError([] { parseOff("4OFF\n1 0 0\n1 2 3 nan\n", "w.off"); }, { "line 3", "'nan'" });
  expectError([] { parseOff("4OFF\n1 0 0\n1 2 3 inf\n", "w.off"); }, { "line 3", "'inf'" });
  expectError([] { parseOff("4OFF\n1 0 0\n1 2 3 -0.0\n", "w.off"); }, { "line 3", "'-0.0'" });
}

TEST(OffIO, ErrorsNameTheLine)
{
  expectError([] { parseOff("", "e.off"); }, { "e.off", "line 1", "empty" });
  expectError([] { parseOff("# only a comment\n\n", "e.off"); }, { "line 1", "empty" });
  expectError([] { parseOff("ply\nformat ascii 1.0\n", "e.off"); }, { "line 1", "not an OFF file" });
  expectError([] { parseOff("OFF\n", "e.off"); }, { "line 1", "counts" });
  expectError([] { parseOff("OFF\nthree 1 0\n", "e.off"); }, { "line 2", "counts" });
  expectError([] { parseOff("OFF\n3\n", "e.off"); }, { "line 2", "counts" });
  expectError([] { parseOff("OFF\n-3 1 0\n", "e.off"); }, { "line 2", ">= 0" });
  expectError([] { parseOff("OFF BINARY\n", "e.off"); }, { "line 1", "binary OFF" });
  expectError([] { parseOff("nOFF\n4\n", "e.off"); }, { "line 1", "nOFF" });
  expectError([] { parseOff("XOFF\n1 0 0\n0 0 0\n", "e.off"); }, { "line 1", "unknown OFF variant 'XOFF'" });
  // A finite value that single precision cannot hold is refused, not read as infinity.
  expectError([] { parseOff("OFF\n3 1 0\n0 0 0\n1e39 0 0\n0 1 0\n3 0 1 2\n", "far.off"); },
    { "line 4", "vertex 1", "1e+39 is beyond single precision" });
  expectError([] { parseOff("NOFF\n1 0 0\n0 0 0 0 -1e300 0\n", "far.off"); }, { "line 3", "normal", "-1e+300" });
  expectError([] { parseOff("4OFF\n1 0 0\n1e300 0 0 1e-300\n", "far.off"); }, { "line 3", "1e+300 / 1e-300 is beyond single" });

  const std::string head = "OFF\n# comment\n3 1 0\n";
  expectError([&] { parseOff(head + "0 0 0\n1 0 0\n", "cut.off"); },
    { "cut.off", "line 5", "unexpected end of file", "3 vertices, the file has 2" });
  expectError([&] { parseOff(head + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "e.off"); },
    { "line 5", "vertex 1 has 2 values" });
  expectError([&] { parseOff(head + "0 0 0\n1 0 zero\n0 1 0\n3 0 1 2\n", "e.off"); },
    { "line 5", "vertex 1", "'zero'" });
  expectError([&] { parseOff(head + "0 0 0\n1 0 0\n0 1 0\n", "e.off"); },
    { "line 6", "1 faces, the file has 0" });
  expectError([&] { parseOff(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "e.off"); },
    { "line 7", "face 0", "vertex index 3 out of range (the file has 3 vertices)" });
  expectError([&] { parseOff(head + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "e.off"); },
    { "line 7", "vertex index -1 out of range" });
  expectError([&] { parseOff(head + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "e.off"); },
    { "line 7", "2 vertices, a face needs at least 3" });
  expectError([&] { parseOff(head + "0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", "e.off"); },
    { "line 7", "declares 4 vertices but lists 3" });
  expectError([&] { parseOff(head + "0 0 0\n1 0 0\n0 1 0\nthree 0 1 2\n", "e.off"); },
    { "line 7", "vertex count" });
  expectError([&] { parseOff(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n", "e.off"); },
    { "line 7", "'2.5'" });
  // Bytes that do not print are shown escaped, and a long token is cut.
  const std::string message = expectError(
    [&] { parseOff(head + "0 0 0\n1 0 \x01\xff\n0 1 0\n3 0 1 2\n", "e.off"); }, { "line 5", "got '\\x01\\xff'" });
  EXPECT_EQ(message.find('\x01'), std::string::npos);
  expectError([&] { parseOff(head + "0 0 0\n1 0 " + std::string(100, 'q') + "\n0 1 0\n3 0 1 2\n", "e.off"); },
    { "got '" + std::string(40, 'q') + "...'" });
  // Like CGAL's prim.off: one face more than the header declares.
  expectError([&] { parseOff(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n\n3 2 1 0\n", "e.off"); },
    { "line 9", "more data than the header declares (3 vertices, 1 faces)" });
  expectError([] { parseOff("COFF\n1 0 0\n0 0 0\n", "e.off"); }, { "line 3", "colour" });
  expectError([] { parseOff("NOFF\n1 0 0\n0 0 0 1 0\n", "e.off"); }, { "line 3", "expected at least 6" });
}

TEST(OffIO, FilesOnDisk)
{
  const std::string path = iotest::scratchFile("disk.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 2 1 0\n");
  EXPECT_EQ(readOff(path).faceIndices, (std::vector<std::int64_t>{ 2, 1, 0 }));
  EXPECT_TRUE(canReadOff(path));
  EXPECT_TRUE(canReadOff(
    iotest::scratchFile("headerless.off", "# comment\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 2 1 0\n")));
  EXPECT_FALSE(canReadOff(iotest::scratchFile("not-off.off", "ply\nformat ascii 1.0\n")));
  iotest::expectMissingFileRejected("missing.off", readOff, canReadOff);
  iotest::expectNonFilesRejected(readOff);
}

TEST(OffIO, SmallDataFileInTheRepository)
{
  const SurfelSet s = readOff(std::string(SURFELKIT_DATA_DIR) + "/tetrahedron.off");
  EXPECT_EQ(s.points, (std::vector<float>{ 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 }));
  EXPECT_EQ(s.faceOffsets, (std::vector<std::int64_t>{ 0, 3, 6, 9, 12 }));
  EXPECT_EQ(s.faceIndices, (std::vector<std::int64_t>{ 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3 }));
}
