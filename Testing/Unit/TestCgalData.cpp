// SPDX-License-Identifier: BSD-3-Clause
// The readers against real third-party files: CGAL's sample data from the Debian
// package libcgal-demo. Run scripts/fetch-cgal-data.sh <dir> and set
// SURFELKIT_CGAL_DATA=<dir>/data; without it these tests are skipped.
#include "common/Error.h"
#include "io/OffIO.h"
#include "io/PlyIO.h"
#include "io/PwnIO.h"
#include "mapping/SphericalMapping.h"
#include "surfelize/SurfelQuality.h"
#include "surfelize/Surfelizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace surfelkit;
namespace fs = std::filesystem;

namespace
{
std::string cgalData()
{
  const char* root = std::getenv("SURFELKIT_CGAL_DATA");
  return root ? std::string(root) : std::string();
}

SurfelSet readAny(const fs::path& path)
{
  const std::string extension = path.extension().string();
  if (extension == ".off")
  {
    return readOff(path.string());
  }
  if (extension == ".ply")
  {
    return readPly(path.string());
  }
  return readPwn(path.string());
}
} // namespace

TEST(CgalData, EveryMeshAndPointFileReads)
{
  const std::string root = cgalData();
  if (root.empty())
  {
    GTEST_SKIP() << "SURFELKIT_CGAL_DATA is not set (see scripts/fetch-cgal-data.sh)";
  }
  // Files that really are malformed for their format, with the reason the reader gives.
  const std::map<std::string, std::string> broken = {
    // The header declares 7 faces, the file lists 8.
    { "meshes/prim.off", "more data than the header declares (11 vertices, 7 faces)" },
    // Triangle soup, 3 points per line: not a point list.
    { "points_3/triangles.xyz", "9 values" },
  };
  std::vector<fs::path> files;
  for (const char* folder : { "meshes", "points_3" })
  {
    for (const auto& entry : fs::directory_iterator(fs::path(root) / folder))
    {
      const std::string extension = entry.path().extension().string();
      if (extension == ".off" || extension == ".ply" || extension == ".xyz" || extension == ".pwn")
      {
        files.push_back(entry.path());
      }
    }
  }
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 150u) << "fewer files than libcgal-demo 5.5 ships in " << root;

  int read = 0;
  for (const fs::path& file : files)
  {
    const std::string name = file.parent_path().filename().string() + "/" + file.filename().string();
    SCOPED_TRACE(name);
    const auto known = broken.find(name);
    try
    {
      const SurfelSet s = readAny(file);
      EXPECT_EQ(known, broken.end()) << "expected a failure: " << known->second;
      EXPECT_GT(s.size(), 0u);
      for (const std::int64_t index : s.faceIndices)
      {
        ASSERT_LT(index, static_cast<std::int64_t>(s.size()));
      }
      std::cout << "[ CGAL     ] " << name << ": " << s.size() << " vertices, " << s.faceCount()
                << " faces" << (s.hasNormals() ? ", normals" : "")
                << (s.hasColors() ? ", colours" : "") << "\n";
      ++read;
    }
    catch (const Error& error)
    {
      ASSERT_NE(known, broken.end()) << error.what();
      EXPECT_NE(std::string(error.what()).find(known->second), std::string::npos) << error.what();
      std::cout << "[ CGAL     ] " << name << ": rejected: " << error.what() << "\n";
    }
  }
  EXPECT_EQ(read + static_cast<int>(broken.size()), static_cast<int>(files.size()));
}

TEST(CgalData, SamePointsInDifferentFormats)
{
  const std::string root = cgalData();
  if (root.empty())
  {
    GTEST_SKIP() << "SURFELKIT_CGAL_DATA is not set (see scripts/fetch-cgal-data.sh)";
  }
  // The same point sets stored as binary double PLY and as text (6 decimals) or OFF.
  const std::pair<const char*, const char*> pairs[] = { { "points_3/oni.ply", "points_3/oni.pwn" },
    { "points_3/kitten.off", "points_3/kitten.xyz" } };
  for (const auto& pair : pairs)
  {
    SCOPED_TRACE(std::string(pair.first) + " vs " + pair.second);
    const SurfelSet a = readAny(fs::path(root) / pair.first);
    const SurfelSet b = readAny(fs::path(root) / pair.second);
    ASSERT_EQ(a.size(), b.size());
    double worst = 0;
    for (std::size_t i = 0; i < a.points.size(); ++i)
    {
      worst = std::max(worst, std::abs(double(a.points[i]) - double(b.points[i])));
    }
    EXPECT_LT(worst, 1e-5);
  }
}

TEST(CgalData, SurfelizedMeshesPutNoTwoSurfelsOnOnePoint)
{
  // The eSIG refuses two surfels at one point. On elephant at 100,000 surfels, two rows
  // meeting on a corner's bisector (depths a few 1e-6 apart) gave two each time; at the
  // default spacing 22 of the 137 meshes had such pairs, among them man.off (rows of two
  // triangles beside a 1e-4 long edge), cube-meshed (168) and mpi (67). The coverage
  // must stay whole without them.
  const std::string root = cgalData();
  if (root.empty())
  {
    GTEST_SKIP() << "SURFELKIT_CGAL_DATA is not set (see scripts/fetch-cgal-data.sh)";
  }
  for (const char* name : { "elephant", "camel", "bull", "man", "cube-meshed", "mpi" })
  {
    const SurfelSet mesh = readOff(root + "/meshes/" + name + ".off");
    SurfelizeOptions options;
    options.UseTargetCount = std::string(name) == "elephant" || std::string(name) == "camel" ||
      std::string(name) == "bull"; // the others at the default spacing
    options.TargetCount = 100000;
    const SurfelizeResult result = surfelize(meshView(mesh), options);
    std::set<std::array<float, 3>> seen;
    std::size_t repeated = 0;
    for (std::size_t i = 0; i < result.surfels.size(); ++i)
    {
      const float* p = result.surfels.points.data() + 3 * i;
      repeated += !seen.insert({ p[0], p[1], p[2] }).second;
    }
    EXPECT_EQ(repeated, 0u) << name;
    EXPECT_EQ(result.featureSurfels + result.vertexSurfels + result.latticeSurfels, result.surfels.size()) << name;
    EXPECT_EQ(result.surfels.radii.size(), result.surfels.size()) << name;
    QualityOptions quality;
    quality.Samples = 20000;
    quality.FeatureSamples = 5000;
    EXPECT_EQ(measureQuality(prepareMesh(meshView(mesh), options.CreaseAngle), result.surfels, quality).coverage, 1.0)
      << name;
  }
}

namespace
{
// A libcgal-demo mesh surfelized to 20,000 and mapped as a bare point set, so that the
// point-set topology checks run (steps 1-2 only); throws what the mapping refuses.
SphericalMappingResult mapAsPointSet(const std::string& root, const std::string& name, bool closedGenusZero)
{
  const SurfelSet mesh = readOff((fs::path(root) / "meshes" / (name + ".off")).string());
  SurfelizeOptions surfelizing;
  surfelizing.UseTargetCount = true;
  surfelizing.TargetCount = 20000;
  const SurfelizeResult s = surfelize(meshView(mesh), surfelizing);
  EXPECT_EQ(s.boundaryEdges == 0 && s.eulerCharacteristic == 2, closedGenusZero) << name;
  SphericalMappingOptions o;
  o.ReferenceCount = 6;
  o.Iterations = 0;
  o.ErrorSampleCount = 1;
  o.ValidationSampleCount = 0;
  return sphericalMapping(s.surfels.view(), o);
}
} // namespace

// The handle test of point sets on meshes whose genus the Euler characteristic gives.
// Sweeping one field (HandleSources 1) it missed the handles of cheese, hole, joint,
// pinion and pipe (measured, BenchPointSetTopology, seed 0); sweeping the fields of the
// first six references (the default) it warns on them, and still not on the genus-0
// bunny00, bear and dino.
TEST(CgalData, HandleTestSweepsSeveralReferences)
{
  const std::string root = cgalData();
  if (root.empty())
  {
    GTEST_SKIP() << "SURFELKIT_CGAL_DATA is not set (see scripts/fetch-cgal-data.sh)";
  }
  const std::pair<const char*, bool> cases[] = { { "cheese", true }, { "hole", true }, { "joint", true },
    { "pinion", true }, { "pipe", true }, { "bunny00", false }, { "bear", false }, { "dino", false } };
  for (const auto& [name, hasHandle] : cases)
  {
    const SphericalMappingResult r = mapAsPointSet(root, name, !hasHandle);
    EXPECT_EQ(!r.HandleWarning.empty(), hasHandle) << name << ": " << r.HandleWarning;
  }
}

// The rim test refuses on boundary surfels in groups (rimSurfelCount). Counting them all,
// it refused these closed genus-0 sets, whose spikes and thin pleats show gaps in
// small groups, which now get a warning; open sets, whose rims make long groups, are
// refused as before.
TEST(CgalData, RimTestTellsHolesFromSpikes)
{
  const std::string root = cgalData();
  if (root.empty())
  {
    GTEST_SKIP() << "SURFELKIT_CGAL_DATA is not set (see scripts/fetch-cgal-data.sh)";
  }
  for (const char* closed : { "cactus", "cow", "hand", "homer", "icosahedron", "triceratops", "u" })
  {
    try
    {
      // They still have more boundary surfels than allowed, which a warning says.
      EXPECT_NE(mapAsPointSet(root, closed, true).GapWarning, "") << closed;
    }
    catch (const Error& error)
    {
      ADD_FAILURE() << closed << ": " << error.what();
    }
  }
  for (const char* open : { "lion-head", "mannequin-devil", "blade", "elephant-with-holes" })
  {
    try
    {
      mapAsPointSet(root, open, false);
      ADD_FAILURE() << open << " was mapped";
    }
    catch (const Error& error)
    {
      EXPECT_NE(std::string(error.what()).find("the rim of a hole"), std::string::npos) << error.what();
    }
  }
}
