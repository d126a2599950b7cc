// SPDX-License-Identifier: BSD-3-Clause
#include "IoTestHelpers.h"

#include "common/Error.h"
#include "io/PwnIO.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using namespace surfelkit;
using iotest::expectError;
using iotest::scratch;
using iotest::writeBytes;

TEST(PwnIO, PointsOnly)
{
  const SurfelSet s = parsePwn("# header comment\n1 2 3\n\n-4.5 5e-1 +6\n7 8 9 # trailing\n", "p.xyz");
  EXPECT_EQ(s.points, (std::vector<float>{ 1, 2, 3, -4.5f, 0.5f, 6, 7, 8, 9 }));
  EXPECT_FALSE(s.hasNormals());
  EXPECT_FALSE(s.hasRadii());
  EXPECT_FALSE(s.hasColors());
  EXPECT_EQ(s.faceCount(), 0u);
}

TEST(PwnIO, PointsWithNormals)
{
  const SurfelSet s = parsePwn("0.1 0.2 0.3 0 0 1\r\n1 1 1 0.6 0.8 0\r\n", "p.pwn");
  EXPECT_EQ(s.points, (std::vector<float>{ 0.1f, 0.2f, 0.3f, 1, 1, 1 }));
  EXPECT_EQ(s.normals, (std::vector<float>{ 0, 0, 1, 0.6f, 0.8f, 0 }));
}

TEST(PwnIO, AllZeroNormalsAreNone)
{
  // A placeholder column (blobby.xyz): no normals. One zero normal among others is data,
  // for the filters to refuse by name.
  const SurfelSet none = parsePwn("0 0 0 0 0 0\n1 0 0 0 0 0\n", "z.xyz");
  EXPECT_EQ(none.points.size(), 6u);
  EXPECT_FALSE(none.hasNormals());
  const SurfelSet one = parsePwn("0 0 0 0 0 0\n1 0 0 0 0 1\n", "z.xyz");
  EXPECT_EQ(one.normals, (std::vector<float>{ 0, 0, 0, 0, 0, 1 }));
}

TEST(PwnIO, LeadingCountLine)
{
  const SurfelSet s = parsePwn("2\n1 2 3 0 0 1\n4 5 6 0 1 0\n", "c.xyz");
  EXPECT_EQ(s.points, (std::vector<float>{ 1, 2, 3, 4, 5, 6 }));
  EXPECT_EQ(s.normals, (std::vector<float>{ 0, 0, 1, 0, 1, 0 }));
  EXPECT_EQ(parsePwn("0\n", "empty.xyz").size(), 0u); // said so: no points (a file without lines is refused below)
}

TEST(PwnIO, NaNIsReadForTheFiltersToReject)
{
  const SurfelSet s = parsePwn("nan 0 0\n", "nan.xyz");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(std::isnan(s.points[0]));
}

TEST(PwnIO, ErrorsNameTheLine)
{
  expectError([] { parsePwn("3\n1 2 3\n4 5 6\n", "c.xyz"); },
    { "c.xyz", "line 1", "announces 3 points, the file has 2" });
  expectError([] { parsePwn("# c\n1\n1 2 3\n4 5 6\n", "c.xyz"); }, { "line 2", "announces 1 points" });
  expectError([] { parsePwn("-2\n", "c.xyz"); }, { "line 1", "point count" });
  expectError([] { parsePwn("1 2 3 0 0 1\n# c\n4 5 6\n", "m.pwn"); },
    { "m.pwn", "line 3", "point 1 has 3 values, but the points before it have 6" });
  expectError([] { parsePwn("1 2 3\n4 5 6 0 0 1\n", "m.xyz"); },
    { "line 2", "point 1 has 6 values, but the points before it have 3" });
  expectError([] { parsePwn("1 2 3 4 5 6 7 8 9\n", "t.xyz"); },
    { "line 1", "9 values, expected 3 (x y z) or 6 (x y z nx ny nz)" });
  expectError([] { parsePwn("1 2 3\n1 2\n", "t.xyz"); }, { "line 2", "2 values" });
  expectError([] { parsePwn("1 2 3\n\n1 2 x\n", "t.xyz"); }, { "line 3", "point 1", "'x'" });
  expectError([] { parsePwn("1 2 3\n1 2 3\n5\n", "t.xyz"); }, { "line 3", "1 values" });
  // As the OFF and PLY readers say (an empty file read as 0 points before).
  expectError([] { parsePwn("", "e.xyz"); }, { "e.xyz", "empty file" });
  // A finite value that single precision cannot hold is refused, not read as infinity.
  expectError([] { parsePwn("0 0 0\n1e39 0 0\n", "far.xyz"); }, { "line 2", "point 1", "1e39 is beyond single precision" });
  expectError([] { parsePwn("# only a comment\n\n", "e.xyz"); }, { "e.xyz", "empty file" });
}

TEST(PwnIO, FilesOnDisk)
{
  const std::string path = iotest::scratchFile("disk.pwn", "1 2 3 0 0 1\n");
  EXPECT_EQ(readPwn(path).normals, (std::vector<float>{ 0, 0, 1 }));
  EXPECT_TRUE(canReadPwn(path));
  EXPECT_TRUE(canReadPwn(iotest::scratchFile("counted.xyz", "1\n1 2 3\n")));
  EXPECT_FALSE(canReadPwn(iotest::scratchFile("not-points.xyz", "OFF\n3 1 0\n")));
  iotest::expectMissingFileRejected("missing.xyz", readPwn, canReadPwn);
  iotest::expectNonFilesRejected(readPwn);
}

TEST(PwnIO, SmallDataFileInTheRepository)
{
  const SurfelSet s = readPwn(std::string(SURFELKIT_DATA_DIR) + "/octahedron.pwn");
  EXPECT_EQ(s.points, (std::vector<float>{ 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1 }));
  EXPECT_EQ(s.normals, s.points);
}
