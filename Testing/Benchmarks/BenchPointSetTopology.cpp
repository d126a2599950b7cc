// SPDX-License-Identifier: BSD-3-Clause
// The topology checks that spherical mapping runs on point sets (the rim test of
// boundarySurfels / rimSurfelCount, which refuses, and the handle test of
// graph/LevelSetHandles.h, which warns) against the meshes' exact topology.
//
//   BenchPointSetTopology --meshes DIR [--count N] [--seed S] [--only a,b,...] [--quick]
//   BenchPointSetTopology --cgal-data DIR ...   (DIR/meshes, as the other benchmarks take it)
//
// --quick: four meshes (an open one, two genus-0 ones, one with a handle) at 5,000
// surfels, for the test command's check of the JSON.
//
// Every one-piece manifold mesh of DIR (*.off, e.g. libcgal-demo's) is surfelized to N
// surfels (default 20,000) and handed to sphericalMapping as a bare point set (no mesh
// topology), stopped after step 2 (Iterations 0, and as many references as fields to
// sweep: the first references of farthest point sampling are the same for any
// ReferenceCount). Sets whose eSIG is not one piece are left out. The mesh says what
// the answer should be: open (boundary edges: refused), genus 0 (mapped, no warning) or
// genus > 0 (refused or warned). The handle test runs with HandleSources 1, 6 (the
// default) and 10. Prints one JSON object: per mesh its kind and, per HandleSources,
// what happened ("refused: rim", "refused: other", "handle warning", "gap warning",
// both warnings, "mapped"); then per HandleSources the tallies of refused, warned (either
// warning) and mapped. Not a pass/fail test.
#include "BenchTiming.h"
#include "io/OffIO.h"
#include "mapping/SphericalMapping.h"
#include "surfelize/Surfelizer.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace surfelkit;
namespace fs = std::filesystem;

namespace
{
enum Kind
{
  Open,
  GenusZero,
  Handles
};
const char* const KindNames[] = { "open", "genus_0", "handles" };

struct Way
{
  int HandleSources;
  int Tally[3][3] = {}; // [kind][outcome]
  double Seconds = 0;
};
} // namespace

int main(int argc, char** argv)
{
  std::string dir, only;
  std::size_t count = 20000;
  std::uint64_t seed = 0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--meshes" && i + 1 < argc)
    {
      dir = argv[++i];
    }
    else if (a == "--count" && i + 1 < argc)
    {
      count = std::stoul(argv[++i]);
    }
    else if (a == "--seed" && i + 1 < argc)
    {
      seed = std::stoull(argv[++i]);
    }
    else if (a == "--cgal-data" && i + 1 < argc)
    {
      dir = argv[++i];
      if (fs::is_directory(fs::path(dir) / "meshes"))
      {
        dir = (fs::path(dir) / "meshes").string();
      }
    }
    else if (a == "--only" && i + 1 < argc)
    {
      only = "," + std::string(argv[++i]) + ",";
    }
    else if (a == "--quick")
    {
      only = ",lion-head,cow,bunny00,torus_quad,";
      count = 5000;
    }
    else
    {
      std::fprintf(stderr,
        "usage: BenchPointSetTopology --meshes DIR | --cgal-data DIR [--count N] [--seed S] [--only a,b,...] [--quick]\n");
      return 2;
    }
  }
  if (dir.empty() || !fs::is_directory(dir))
  {
    std::fprintf(stderr, "BenchPointSetTopology: --meshes (or --cgal-data) must name a folder of .off files\n");
    return 2;
  }
  std::vector<fs::path> paths;
  for (const auto& entry : fs::directory_iterator(dir))
  {
    if (entry.path().extension() == ".off" &&
      (only.empty() || only.find("," + entry.path().stem().string() + ",") != std::string::npos))
    {
      paths.push_back(entry.path());
    }
  }
  std::sort(paths.begin(), paths.end());

  std::vector<Way> ways = { { 1 }, { 6 }, { 10 } };
  std::ostringstream rows;
  int sets = 0, notOnePiece = 0;
  for (const fs::path& path : paths)
  {
    SurfelizeResult s;
    try
    {
      const SurfelSet mesh = readOff(path.string());
      SurfelizeOptions options;
      options.UseTargetCount = true;
      options.TargetCount = count;
      s = surfelize(meshView(mesh), options);
    }
    catch (const std::exception&)
    {
      continue; // not a mesh the surfelizer takes
    }
    if (s.nonManifoldEdges > 0 || s.components != 1)
    {
      continue;
    }
    const Kind kind = s.boundaryEdges > 0 ? Open : s.eulerCharacteristic == 2 ? GenusZero : Handles;
    std::ostringstream row;
    row << "    {\"mesh\": \"" << path.stem().string() << "\", \"surfels\": " << s.surfels.size() << ", \"kind\": \""
        << KindNames[kind] << "\", \"euler_characteristic\": " << s.eulerCharacteristic;
    bool onePiece = true;
    std::vector<int> outcomes;
    std::vector<std::string> details;
    for (Way& way : ways)
    {
      SphericalMappingOptions options;
      options.ReferenceCount = std::max(4, way.HandleSources); // the test sweeps at most n fields
      options.Iterations = 0;
      options.ErrorSampleCount = 1;
      options.ValidationSampleCount = 0;
      options.Seed = seed;
      options.HandleSources = way.HandleSources;
      int outcome = 2;
      std::string detail = "mapped";
      try
      {
        SphericalMappingResult r;
        way.Seconds += benchtiming::seconds([&] { r = sphericalMapping(s.surfels.view(), options); });
        const bool handle = !r.HandleWarning.empty(), gaps = !r.GapWarning.empty();
        outcome = handle || gaps ? 1 : 2;
        detail = handle && gaps ? "handle and gap warnings" : handle ? "handle warning" : gaps ? "gap warning" : detail;
      }
      catch (const std::exception& error)
      {
        const std::string why = error.what();
        if (why.find("connected components") != std::string::npos)
        {
          onePiece = false;
          break;
        }
        outcome = 0;
        detail = why.find("the rim of a hole") != std::string::npos ? "refused: rim" : "refused: other";
      }
      outcomes.push_back(outcome);
      details.push_back(detail);
    }
    std::fprintf(stderr, "%s done\n", path.stem().string().c_str());
    if (!onePiece)
    {
      ++notOnePiece;
      continue;
    }
    for (std::size_t k = 0; k < ways.size(); ++k)
    {
      ++ways[k].Tally[kind][outcomes[k]];
      row << ", \"sources_" << ways[k].HandleSources << "\": \"" << details[k] << "\"";
    }
    rows << (sets++ > 0 ? ",\n" : "") << row.str() << "}";
  }
  std::printf("{\n  \"benchmark\": \"point_set_topology\",\n  \"surfels_per_mesh\": %zu,\n  \"seed\": %llu,\n"
              "  \"sets\": %d,\n  \"left_out_esig_not_one_piece\": %d,\n  \"meshes\": [\n%s\n  ],\n"
              "  \"handle_sources\": [\n",
    count, (unsigned long long)seed, sets, notOnePiece, rows.str().c_str());
  for (std::size_t k = 0; k < ways.size(); ++k)
  {
    std::printf("    {\"handle_sources\": %d", ways[k].HandleSources);
    for (int kind = 0; kind < 3; ++kind)
    {
      std::printf(", \"%s\": {\"refused\": %d, \"warned\": %d, \"mapped\": %d}", KindNames[kind],
        ways[k].Tally[kind][0], ways[k].Tally[kind][1], ways[k].Tally[kind][2]);
    }
    std::printf(", \"seconds\": %.3f}%s\n", ways[k].Seconds, k + 1 < ways.size() ? "," : "");
  }
  std::printf("  ]\n}\n");
  return 0;
}
