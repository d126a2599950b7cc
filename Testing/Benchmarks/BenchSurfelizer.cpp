// SPDX-License-Identifier: BSD-3-Clause
// Surfelizer benchmark (issue 4): CGAL's real meshes converted with the default options
// and with target counts, against the naive one-surfel-per-vertex conversion.
//
//   BenchSurfelizer --cgal-data DIR [--seed N] [--samples N] [--repeats N] [--quick]
//
// DIR is where scripts/fetch-cgal-data.sh unpacked CGAL's data (DIR/meshes/*.off), or
// a folder of .off files itself. Prints one JSON object: per mesh its vertices,
// triangles, preserved edges, and for both conversions the surfel count, wall-clock
// seconds (median of 3 runs, or of --repeats N, of the whole conversion from the loaded
// mesh: cleaning, vertex disks, rasterisation; reading the file not included), the CPU
// seconds of the same runs (median, all threads: on a shared machine wall-clock time
// depends on the other jobs, CPU time much less), throughput (surfels over wall-clock
// seconds), coverage and fidelity (see surfelize/SurfelQuality.h; distances relative to
// the bounding-box diagonal). Then the target-count runs (100 K and 1 M of every mesh; one
// run each, the search for the spacing included; the e_max and r_max used, relaxed when
// the features alone need more), a thesis-like run (bunny00 at the 283,604 surfels of
// the thesis' Bunny, 2.18 s there: by target count, and again at the spacing found) and
// one large run for throughput. The machine's load average (1 minute) is printed at the
// start of every timed run and at the end, since the timings mean little without it. Not a
// pass/fail test.
#include "BenchTiming.h"
#include "io/OffIO.h"
#include "surfelize/SurfelQuality.h"
#include "surfelize/Surfelizer.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>
#include <string>
#include <vector>

using namespace surfelkit;

using benchtiming::seconds;

namespace
{
// Wall-clock and CPU seconds (all threads of the process), each the median of repeats.
struct Timing
{
  double wall = 0.0, cpu = 0.0;
};

double cpuSeconds()
{
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

Timing timed(int repeats, const std::function<void()>& f)
{
  std::vector<double> wall, cpu;
  for (int i = 0; i < repeats; ++i)
  {
    const double c0 = cpuSeconds();
    wall.push_back(seconds(f));
    cpu.push_back(cpuSeconds() - c0);
  }
  return { benchtiming::median(wall), benchtiming::median(cpu) };
}

double load()
{
  double averages[1] = { -1.0 };
  return getloadavg(averages, 1) == 1 ? averages[0] : -1.0;
}

std::string quality(const SurfelQuality& q)
{
  char buf[512];
  std::snprintf(buf, sizeof buf,
    "\"coverage\": %.6f, \"centre_rms\": %.3e, \"centre_max\": %.3e, \"sample_rms\": %.3e, "
    "\"sample_max\": %.3e, \"normal_rms_deg\": %.3f, \"normal_max_deg\": %.3f, \"feature_samples\": %zu, "
    "\"feature_rms\": %.3e, \"feature_max\": %.3e",
    q.coverage, q.centreRms, q.centreMax, q.sampleRms, q.sampleMax, q.normalRmsDegrees, q.normalMaxDegrees,
    q.featureSamples, q.featureRms, q.featureMax);
  return buf;
}

// The face count from an OFF header, without reading the file (0 when unreadable).
long long offFaceCount(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  std::vector<long long> counts;
  bool keyword = false;
  while (counts.size() < 2 && std::getline(in, line))
  {
    std::istringstream words(line);
    std::string w;
    while (counts.size() < 2 && words >> w)
    {
      if (w[0] == '#')
      {
        break;
      }
      if (!keyword && w.find("OFF") != std::string::npos)
      {
        keyword = true;
        continue;
      }
      try
      {
        counts.push_back(std::stoll(w));
      }
      catch (...)
      {
        return 0;
      }
    }
  }
  return counts.size() == 2 ? counts[1] : 0;
}
} // namespace

int main(int argc, char* argv[])
{
  std::string dir;
  QualityOptions qo;
  bool quick = false;
  int repeatsGiven = 0; // timed runs per measurement (their median): more on a busy machine
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--cgal-data" && i + 1 < argc)
    {
      dir = argv[++i];
    }
    else if (a == "--seed" && i + 1 < argc)
    {
      qo.Seed = std::stoull(argv[++i]);
    }
    else if (a == "--samples" && i + 1 < argc)
    {
      qo.Samples = std::stoull(argv[++i]);
    }
    else if (a == "--repeats" && i + 1 < argc)
    {
      repeatsGiven = std::stoi(argv[++i]);
    }
    else if (a == "--quick")
    {
      quick = true;
    }
    else
    {
      std::fprintf(stderr, "usage: %s --cgal-data DIR [--seed N] [--samples N] [--repeats N] [--quick]\n", argv[0]);
      return 2;
    }
  }
  namespace fs = std::filesystem;
  if (dir.empty())
  {
    std::fprintf(stderr, "BenchSurfelizer: --cgal-data DIR is required (see scripts/fetch-cgal-data.sh)\n");
    return 2;
  }
  if (fs::is_directory(fs::path(dir) / "meshes"))
  {
    dir = (fs::path(dir) / "meshes").string();
  }
  // The meshes, then the largest .off of the folder by face count.
  std::vector<std::string> names = { "bunny00", "fandisk", "armadillo", "elephant", "cow", "man" };
  if (quick)
  {
    names = { "fandisk", "cow" };
  }
  std::string largest;
  long long largestFaces = 0;
  for (const auto& entry : fs::directory_iterator(dir))
  {
    if (entry.path().extension() == ".off")
    {
      const long long faces = offFaceCount(entry.path().string());
      if (faces > largestFaces)
      {
        largestFaces = faces;
        largest = entry.path().stem().string();
      }
    }
  }
  if (!quick && !largest.empty() && std::find(names.begin(), names.end(), largest) == names.end())
  {
    names.push_back(largest);
  }
  const SurfelizeOptions defaults;
  const int repeats = repeatsGiven > 0 ? repeatsGiven : quick ? 1 : 3;

  std::printf("{\n  \"benchmark\": \"surfelizer\",\n  \"threads\": %u,\n  \"seed\": %llu,\n  \"samples\": %zu,\n"
              "  \"repeats\": %d,\n",
    std::max(1u, std::thread::hardware_concurrency()), static_cast<unsigned long long>(qo.Seed), qo.Samples, repeats);
  std::printf("  \"options\": {\"crease_angle_deg\": %g, \"flatness\": %g, \"over_edge_error\": %g, \"min_radius\": %g, "
              "\"max_radius\": %g, \"lattice_spacing\": %g, \"coverage_off_plane_tolerance\": %g},\n",
    defaults.CreaseAngle, defaults.FlatnessThreshold, defaults.OverEdgeError, defaults.MinRadius, defaults.MaxRadius,
    defaults.LatticeSpacing, qo.OffPlaneTolerance);
  std::printf("  \"largest_mesh\": \"%s\",\n  \"meshes\": [\n", largest.c_str());
  for (std::size_t m = 0; m < names.size(); ++m)
  {
    const std::string path = (fs::path(dir) / (names[m] + ".off")).string();
    const SurfelSet mesh = readOff(path);
    const MeshView view = meshView(mesh);
    const PreparedMesh prepared = prepareMesh(view, defaults.CreaseAngle);
    SurfelizeResult result;
    const double loadBefore = load();
    const Timing t = timed(repeats, [&] { result = surfelize(view, defaults); });
    SurfelSet naive;
    const Timing tn = timed(repeats, [&] { naive = perVertexSurfels(prepareMesh(view, defaults.CreaseAngle)); });
    const bool closed = prepared.boundaryEdges == 0 && prepared.nonManifoldEdges == 0;
    std::printf("    {\"name\": \"%s\", \"vertices\": %zu, \"triangles\": %zu, \"closed\": %s, \"crease_edges\": %zu, "
                "\"boundary_edges\": %zu, \"non_manifold_edges\": %zu, \"dropped_triangles\": %zu,\n",
      names[m].c_str(), mesh.size(), prepared.triangles.size(), closed ? "true" : "false", prepared.creaseEdges,
      prepared.boundaryEdges, prepared.nonManifoldEdges, prepared.droppedTriangles);
    std::printf("     \"load_average\": %.2f,\n", loadBefore);
    std::printf("     \"surfelizer\": {\"surfels\": %zu, \"feature_surfels\": %zu, \"vertex_surfels\": %zu, "
                "\"lattice_surfels\": %zu, \"seconds\": %.4f, \"cpu_seconds\": %.4f, \"surfels_per_second\": %.0f, %s},\n",
      result.surfels.size(), result.featureSurfels, result.vertexSurfels, result.latticeSurfels, t.wall, t.cpu,
      result.surfels.size() / t.wall, quality(measureQuality(prepared, result.surfels, qo)).c_str());
    std::printf("     \"per_vertex\": {\"surfels\": %zu, \"seconds\": %.4f, \"cpu_seconds\": %.4f, %s}}%s\n",
      naive.size(), tn.wall, tn.cpu, quality(measureQuality(prepared, naive, qo)).c_str(),
      m + 1 < names.size() ? "," : "");
    std::fflush(stdout);
  }
  std::printf("  ],\n  \"target_counts\": [\n");
  std::vector<std::pair<std::string, std::size_t>> targets;
  for (const std::string& name : names)
  {
    targets.push_back({ name, 100000 });
    targets.push_back({ name, 1000000 });
  }
  for (std::size_t i = 0; i < targets.size(); ++i)
  {
    const SurfelSet mesh = readOff((fs::path(dir) / (targets[i].first + ".off")).string());
    SurfelizeOptions options;
    options.UseTargetCount = true;
    options.TargetCount = targets[i].second;
    SurfelizeResult result;
    const double loadBefore = load();
    const Timing t = timed(1, [&] { result = surfelize(meshView(mesh), options); });
    const double error = (double(result.surfels.size()) - double(targets[i].second)) / double(targets[i].second);
    const double D = prepareMesh(meshView(mesh), options.CreaseAngle).diagonal;
    std::printf("    {\"name\": \"%s\", \"load_average\": %.2f, \"target\": %zu, \"surfels\": %zu, \"relative_error\": %.4f, "
                "\"lattice_spacing\": %.4g, \"feature_relaxation\": %.3f, \"over_edge_error_used\": %.4g, "
                "\"max_radius_used\": %.4g, \"seconds\": %.4f, \"cpu_seconds\": %.4f}%s\n",
      targets[i].first.c_str(), loadBefore, targets[i].second, result.surfels.size(), error, result.latticeSpacing / D,
      result.featureRelaxation, result.overEdgeError / D, result.maxRadius / D, t.wall, t.cpu,
      i + 1 < targets.size() ? "," : "");
    std::fflush(stdout);
  }
  std::printf("  ],\n");
  // The thesis' Bunny: 283,604 surfels in 2.18 s. bunny00 at that count, by target count
  // (the spacing search included), then at the spacing found (the conversion alone).
  const std::string thesisMesh = quick ? names[0] : std::string("bunny00");
  {
    const SurfelSet mesh = readOff((fs::path(dir) / (thesisMesh + ".off")).string());
    SurfelizeOptions options;
    options.UseTargetCount = true;
    options.TargetCount = 283604;
    SurfelizeResult result;
    const double loadBefore = load();
    const Timing search = timed(repeats, [&] { result = surfelize(meshView(mesh), options); });
    SurfelizeOptions spacing;
    spacing.LatticeSpacing = result.latticeSpacing / prepareMesh(meshView(mesh), options.CreaseAngle).diagonal;
    SurfelizeResult direct;
    const Timing t = timed(repeats, [&] { direct = surfelize(meshView(mesh), spacing); });
    std::printf("  \"thesis_like\": {\"name\": \"%s\", \"load_average\": %.2f, \"target\": %zu, "
                "\"surfels\": %zu, \"search_seconds\": %.4f, \"search_cpu_seconds\": %.4f, \"lattice_spacing\": %.4g, "
                "\"seconds\": %.4f, \"cpu_seconds\": %.4f, \"surfels_per_second\": %.0f%s},\n",
      thesisMesh.c_str(), loadBefore, options.TargetCount, direct.surfels.size(), search.wall, search.cpu,
      spacing.LatticeSpacing, t.wall, t.cpu, direct.surfels.size() / t.wall,
      // The thesis' figures are for its Bunny: beside bunny00 only (--quick runs another mesh).
      thesisMesh == "bunny00" ? ", \"thesis_surfels\": 283604, \"thesis_seconds\": 2.18" : "");
    std::fflush(stdout);
  }
  // Throughput on a large output: the largest mesh at a fine lattice.
  {
    const SurfelSet mesh = readOff((fs::path(dir) / ((quick ? names[0] : largest) + ".off")).string());
    SurfelizeOptions options;
    options.LatticeSpacing = 5e-4;
    SurfelizeResult result;
    const double loadBefore = load();
    const Timing t = timed(repeats, [&] { result = surfelize(meshView(mesh), options); });
    std::printf("  \"large_run\": {\"name\": \"%s\", \"load_average\": %.2f, \"lattice_spacing\": %g, "
                "\"surfels\": %zu, \"seconds\": %.4f, \"cpu_seconds\": %.4f, \"surfels_per_second\": %.0f},\n",
      (quick ? names[0] : largest).c_str(), loadBefore, options.LatticeSpacing, result.surfels.size(), t.wall, t.cpu,
      result.surfels.size() / t.wall);
  }
  std::printf("  \"load_average_end\": %.2f\n}\n", load());
  return 0;
}
