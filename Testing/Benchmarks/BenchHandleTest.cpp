// SPDX-License-Identifier: BSD-3-Clause
// The handle test that spherical mapping runs on point sets (graph/LevelSetHandles.h,
// HandleWarning) against the genus that the meshes' Euler characteristic gives exactly.
//
//   BenchHandleTest --meshes DIR [--count N] [--seed S] [--only a,b,...]
//
// Every closed, manifold, one-piece mesh of DIR (*.off, e.g. libcgal-demo's) is
// surfelized to N surfels (default 20,000) and handed to sphericalMapping as a bare
// point set (no mesh topology), stopped after step 2 (Iterations 0, and as many
// references as fields to sweep: the first references of farthest point sampling are
// the same for any ReferenceCount). Sets whose eSIG is not one piece, or that the
// boundary test refuses, are counted apart. The test runs with HandleSources 1, 6 (the
// default) and 10. Prints one JSON object: per mesh its genus and whether each warned
// (or why it was refused), then per HandleSources the handles found among the sets of
// genus > 0, the warnings on genus 0, and the seconds of the mapping calls (the graph
// and steps 1-2 included). Not a pass/fail test.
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
struct Way
{
  int HandleSources;
  int Found = 0, FalseFound = 0;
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
    else if (a == "--only" && i + 1 < argc)
    {
      only = "," + std::string(argv[++i]) + ",";
    }
    else
    {
      std::fprintf(stderr, "usage: BenchHandleTest --meshes DIR [--count N] [--seed S] [--only a,b,...]\n");
      return 2;
    }
  }
  if (dir.empty() || !fs::is_directory(dir))
  {
    std::fprintf(stderr, "BenchHandleTest: --meshes must name a folder of .off files\n");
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
  int tested = 0, withHandles = 0, refused = 0;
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
    if (s.boundaryEdges > 0 || s.nonManifoldEdges > 0 || s.components != 1 || s.eulerCharacteristic > 2)
    {
      continue;
    }
    const std::int64_t genus = (2 - s.eulerCharacteristic) / 2;
    std::ostringstream row;
    row << "    {\"mesh\": \"" << path.stem().string() << "\", \"surfels\": " << s.surfels.size()
        << ", \"genus\": " << genus;
    bool refusedHere = false;
    std::vector<bool> warned;
    for (Way& way : ways)
    {
      SphericalMappingOptions options;
      options.ReferenceCount = std::max(4, way.HandleSources); // the test sweeps at most n fields
      options.Iterations = 0;
      options.ErrorSampleCount = 1;
      options.ValidationSampleCount = 0;
      options.Seed = seed;
      options.HandleSources = way.HandleSources;
      try
      {
        SphericalMappingResult r;
        way.Seconds += benchtiming::seconds([&] { r = sphericalMapping(s.surfels.view(), options); });
        warned.push_back(!r.HandleWarning.empty());
      }
      catch (const std::exception& error)
      {
        refusedHere = true; // the eSIG is not one piece, or the boundary test refuses the set
        std::string why = std::string(error.what()).substr(0, 100);
        std::replace_if(why.begin(), why.end(), [](char c) { return c == '"' || c == '\\' || c < 0x20; }, '\'');
        row << ", \"refused\": \"" << why << "...\"";
        break;
      }
    }
    std::fprintf(stderr, "%s done\n", path.stem().string().c_str());
    if (refusedHere)
    {
      ++refused;
      rows << (tested + refused > 1 ? ",\n" : "") << row.str() << "}";
      continue;
    }
    ++tested;
    withHandles += genus > 0 ? 1 : 0;
    for (std::size_t k = 0; k < ways.size(); ++k)
    {
      (genus > 0 ? ways[k].Found : ways[k].FalseFound) += warned[k] ? 1 : 0;
      row << ", \"warned_" << ways[k].HandleSources << "\": " << (warned[k] ? "true" : "false");
    }
    rows << (tested + refused > 1 ? ",\n" : "") << row.str() << "}";
  }
  std::printf("{\n  \"benchmark\": \"handle_test\",\n  \"surfels_per_mesh\": %zu,\n  \"seed\": %llu,\n"
              "  \"sets_tested\": %d,\n  \"sets_with_handles\": %d,\n  \"sets_refused\": %d,\n"
              "  \"meshes\": [\n%s\n  ],\n  \"handle_sources\": [\n",
    count, (unsigned long long)seed, tested, withHandles, refused, rows.str().c_str());
  for (std::size_t k = 0; k < ways.size(); ++k)
  {
    std::printf("    {\"handle_sources\": %d, \"handles_found\": %d, \"warnings_on_genus_0\": %d, "
                "\"seconds\": %.3f}%s\n",
      ways[k].HandleSources, ways[k].Found, ways[k].FalseFound, ways[k].Seconds, k + 1 < ways.size() ? "," : "");
  }
  std::printf("  ]\n}\n");
  return 0;
}
