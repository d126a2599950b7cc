// SPDX-License-Identifier: BSD-3-Clause
// Fast geodesics benchmark (issue: foundation): eSIG build time and size, one-to-all and
// point-to-point shortest-path times from ~36 K to ~1.3 M surfels, and the Table 2.2
// accuracy (RMS relative error of graph distances against exact geodesics).
//
//   BenchGraphGeodesics [--cgal-data DIR] [--quick]
//
// Prints one JSON object. DIR is where scripts/fetch-cgal-data.sh unpacked CGAL's data
// (real meshes and point sets); without it only generated surfaces are measured.
// Timings are wall-clock medians of repeated runs on this machine; compare ratios
// within one run, not across machines.
#include "BenchTiming.h"
#include "graph/ShortestPaths.h"
#include "graph/SurfelGraph.h"
#include "io/OffIO.h"
#include "io/PlyIO.h"
#include "io/PwnIO.h"
#include "normals/EstimateSurfels.h"
#include "surfaces/AnalyticSurfaces.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace surfelkit;

using benchtiming::median;
using benchtiming::seconds;

namespace
{
struct Dataset
{
  std::string Name;
  std::string Kind; // generated or real
  SurfelSet Surfels;
};

std::string performance(const Dataset& d, int repeats, int pairs)
{
  const SurfelView view = d.Surfels.view();
  std::vector<double> build;
  SurfelGraph graph;
  for (int r = 0; r < repeats; ++r)
  {
    build.push_back(seconds([&] { graph = SurfelGraph::build(view); }));
  }
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<std::uint32_t> pick(0, std::uint32_t(view.count - 1));
  std::vector<double> oneToAll;
  std::vector<double> distance;
  for (int r = 0; r < repeats; ++r)
  {
    const std::uint32_t s = pick(rng);
    oneToAll.push_back(seconds([&] { distance = distanceField(graph, { s }); }));
  }
  // Point-to-point: random pairs in one component, timed together.
  PointToPointSearch search(graph);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> queries;
  while (int(queries.size()) < pairs)
  {
    const std::uint32_t s = pick(rng), t = pick(rng);
    if (graph.componentOfInternal(graph.internalId(s)) == graph.componentOfInternal(graph.internalId(t)))
    {
      queries.push_back({ s, t });
    }
  }
  double settled = 0;
  const double p2p = seconds([&] {
    for (auto [s, t] : queries)
    {
      settled += double(search.find(s, t).Settled);
    }
  });
  // Peak of a distance field: the graph, the working distances (Morton order) and the
  // returned ones (input order) are alive together for a moment.
  const double bytes = double(graph.memoryBytes() + 2 * sizeof(double) * view.count);
  std::ostringstream o;
  o << "{\"name\": \"" << d.Name << "\", \"kind\": \"" << d.Kind << "\", \"surfels\": " << view.count
    << ", \"build_s\": " << median(build) << ", \"edges\": " << graph.edgeCount()
    << ", \"edges_per_surfel\": " << double(graph.edgeCount()) / view.count
    << ", \"components\": " << graph.componentCount() << ", \"one_to_all_s\": " << median(oneToAll)
    << ", \"point_to_point_ms\": " << 1e3 * p2p / pairs << ", \"point_to_point_settled_fraction\": "
    << settled / pairs / view.count << ", \"estimated_peak_bytes_per_surfel_graph_and_distances\": " << bytes / view.count
    << "}";
  return o.str();
}

// RMS over sources x all other surfels of (graph - exact) / exact.
std::string accuracy(const std::string& name, const SurfelSet& s, double thesis,
  const std::function<double(const Eigen::Vector3d&, const Eigen::Vector3d&)>& exact, int sources, int k)
{
  SurfelGraphOptions options;
  options.NeighborCount = k;
  const SurfelGraph graph = SurfelGraph::build(s.view(), options);
  std::mt19937_64 rng(2);
  std::uniform_int_distribution<std::uint32_t> pick(0, std::uint32_t(s.size() - 1));
  auto point = [&](std::size_t i) {
    return Eigen::Vector3d(s.points[3 * i], s.points[3 * i + 1], s.points[3 * i + 2]);
  };
  double sum2 = 0, maxErr = 0;
  std::size_t count = 0, unreachable = 0;
  for (int k = 0; k < sources; ++k)
  {
    const std::uint32_t src = pick(rng);
    const auto d = distanceField(graph, { src });
    for (std::size_t v = 0; v < s.size(); ++v)
    {
      const double g = exact(point(src), point(v));
      if (v == src || g <= 0)
      {
        continue;
      }
      if (!std::isfinite(d[v]))
      {
        ++unreachable; // another eSIG component: counted apart, not as an infinite error
        continue;
      }
      const double e = (d[v] - g) / g;
      sum2 += e * e;
      maxErr = std::max(maxErr, std::abs(e));
      ++count;
    }
  }
  std::ostringstream o;
  o << "{\"name\": \"" << name << "\", \"surfels\": " << s.size() << ", \"neighbor_count\": " << k
    << ", \"sources\": " << sources << ", \"unreachable_pairs\": " << unreachable;
  if (count)
  {
    o << ", \"rms_relative_error\": " << std::sqrt(sum2 / count) << ", \"max_relative_error\": " << maxErr;
  }
  else
  {
    o << ", \"rms_relative_error\": null, \"max_relative_error\": null";
  }
  o << ", \"thesis_rms\": " << thesis << ", \"edges_per_surfel\": " << double(graph.edgeCount()) / s.size() << "}";
  return o.str();
}

bool exists(const std::string& path)
{
  return std::ifstream(path).good();
}
} // namespace

int main(int argc, char* argv[])
{
  std::string cgal;
  bool quick = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--cgal-data" && i + 1 < argc)
    {
      cgal = argv[++i];
    }
    else if (a == "--quick")
    {
      quick = true;
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--cgal-data DIR] [--quick]\n", argv[0]);
      return 2;
    }
  }

  std::vector<std::string> perf;
  auto run = [&](Dataset&& d, int repeats, int pairs) { perf.push_back(performance(d, repeats, pairs)); };

  // Real scans: CGAL's meshes and point sets, surfels estimated from the vertices alone.
  if (!cgal.empty())
  {
    for (const char* file : { "meshes/bunny00.off", "meshes/refined_elephant.off", "points_3/cube.pwn" })
    {
      const std::string path = cgal + "/" + file;
      if (!exists(path))
      {
        continue;
      }
      SurfelSet raw = path.size() > 4 && path.substr(path.size() - 4) == ".off" ? readOff(path) : readPwn(path);
      SurfelSet cloud;
      cloud.points = std::move(raw.points);
      run({ file, "real", estimateSurfels(cloud.view()) }, 3, 200);
    }
  }
  run({ "plane 190x190", "generated", makePlane(190, 190) }, 3, 200);
  run({ "plane 367x367", "generated", makePlane(367, 367) }, 3, 200);
  run({ "sphere level 8", "generated", makeSphere(8) }, 3, 100);
  if (!quick)
  {
    run({ "sphere level 9", "generated", makeSphere(9) }, 3, 50);
    run({ "plane 1140x1140", "generated", makePlane(1140, 1140) }, 3, 50);
  }

  // Table 2.2 protocol as we read it: 50 random sources, every other surfel a target.
  // With the thesis default k = 4 and with k = 8 (twice the edges).
  std::vector<std::string> acc;
  for (int k : { 4, 8 })
  {
    acc.push_back(accuracy("plane 50x50", makePlane(50, 50), 0.0584,
      [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return planeGeodesicDistance(a, b); }, 50, k));
    acc.push_back(accuracy("sphere level 5", makeSphere(5), 0.0148,
      [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return sphereGeodesicDistance(a, b, 1.0); }, 50, k));
    acc.push_back(accuracy("cylinder 122x41 (50 m x 50 m)", makeCylinder(122, 41, 50.0, 50.0), 0.0593,
      [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return cylinderGeodesicDistance(a, b, 25.0); }, 50,
      k));
  }

  std::printf("{\n  \"benchmark\": \"graph_geodesics\",\n  \"threads\": %u,\n  \"thesis_table_2_1_build_s\": "
              "{\"bunny 35948\": 3.50, \"igea 134345\": 6.08, \"dragon 1279519\": 56.39},\n",
    std::max(1u, std::thread::hardware_concurrency()));
  std::printf("  \"performance\": [\n");
  for (std::size_t i = 0; i < perf.size(); ++i)
  {
    std::printf("    %s%s\n", perf[i].c_str(), i + 1 < perf.size() ? "," : "");
  }
  std::printf("  ],\n  \"table_2_2_accuracy\": [\n");
  for (std::size_t i = 0; i < acc.size(); ++i)
  {
    std::printf("    %s%s\n", acc[i].c_str(), i + 1 < acc.size() ? "," : "");
  }
  std::printf("  ]\n}\n");
  return 0;
}
