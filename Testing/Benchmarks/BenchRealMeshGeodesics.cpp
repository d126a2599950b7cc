// SPDX-License-Identifier: BSD-3-Clause
// Accurate geodesics on real triangle meshes (issue 3): surfels at the mesh vertices,
// scored against CGAL's exact polyhedral geodesic distances.
//
//   ExactMeshGeodesics MESH.off > MESH.tsv          (built only when CGAL is found)
//   BenchRealMeshGeodesics [--noise-threshold X] [--flat-disks] MESH.off MESH.tsv [MESH2.off MESH2.tsv ...]
//
// The flags set GeodesicOptions::NoiseThreshold and CurvedDisks = false (to compare
// with the defaults); the JSON reports the noise level the solver measured.
//
// The ground truth comes from a separate program so that this benchmark links only
// SurfelKitCore (BSD) and never CGAL (GPL). Each TSV row is `source target distance`
// (vertex ids in file order).
//
// Two surfel sets per mesh:
//  - "mesh": surfaces/MeshSurfels (normal = area-weighted average of the incident face
//    normals, radius = the largest covering radius of the incident triangles);
//  - "estimated": Core's estimateSurfels on the vertex positions alone (PCA normals,
//    covering radii), as for a scan without connectivity.
// Per set, EG = |g* - g| / g against the exact distance g for the eSIG initial path
// (Dijkstra) and for Energy on surfels: RMS and mean signed error in percent, mean time
// per path. Prints one JSON object; progress to stderr.
#include "common/Error.h"
#include "geodesics/GeodesicSolver.h"
#include "geodesics/PathEnergy.h"
#include "io/OffIO.h"
#include "normals/EstimateSurfels.h"
#include "surfaces/MeshSurfels.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace surfelkit;
using Vec3 = Eigen::Vector3d;

namespace
{
struct ExactPair
{
  std::uint32_t Source = 0, Target = 0;
  double Distance = 0;
};

std::vector<ExactPair> readExact(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw Error("cannot open " + path);
  }
  std::vector<ExactPair> pairs;
  std::string line;
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] == '#' || line.rfind("source", 0) == 0)
    {
      continue;
    }
    std::istringstream row(line);
    ExactPair p;
    if (!(row >> p.Source >> p.Target >> p.Distance))
    {
      throw Error(path + ": bad row '" + line + "'");
    }
    pairs.push_back(p);
  }
  return pairs;
}

double seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Errors
{
  double Sum2 = 0, Sum = 0, Max = 0, Time = 0;
  int Count = 0;
  void add(double computed, double exact, double t)
  {
    const double e = (computed - exact) / exact;
    Sum2 += e * e;
    Sum += e;
    Max = std::max(Max, std::abs(e));
    Time += t;
    ++Count;
  }
  std::string json() const
  {
    std::ostringstream o;
    o.precision(4);
    o << "{\"EG_percent\": " << 100 * std::sqrt(Sum2 / std::max(1, Count)) << ", \"mean_signed_percent\": "
      << 100 * Sum / std::max(1, Count) << ", \"max_EG_percent\": " << 100 * Max;
    if (Time > 0)
    {
      o << ", \"ms_per_path\": " << 1e3 * Time / std::max(1, Count);
    }
    o << "}";
    return o.str();
  }
};

GeodesicOptions options; // the defaults unless a flag changes them
bool meshOnly = false;   // --mesh-only: skip the estimated-normal surfels
bool verbose = false;    // --verbose: one stderr line per pair

std::string scoreSet(const std::string& name, const SurfelSet& surfels, const std::vector<ExactPair>& pairs)
{
  const auto t0 = std::chrono::steady_clock::now();
  GeodesicSolver solver(surfels.view(), options);
  const double setup = seconds(t0);
  // --verbose: how far each path strays from the disks it should run on (the solver's own
  // surface model), sampled along the segments, in mean surfel radii.
  const double radius = meanRadius(surfels.view());
  const DiskDistance disks(surfels.view(), 0.5 * radius, nullptr, options.CurvedDisks);
  auto largestGap = [&](const std::vector<Vec3>& path) {
    CandidateCache cache;
    double largest = 0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
      for (int k = 0; k < 8; ++k)
      {
        const Vec3 q = path[i] + (k / 8.0) * (path[i + 1] - path[i]);
        largest = std::max(largest, std::sqrt(disks.squared(q, nullptr, nullptr, cache)));
      }
    }
    return largest / radius;
  };
  // A graph path of chords is a little shorter than the polyhedral geodesic wherever
  // it skips curvature or fine relief, but one 5 % or more shorter must use an eSIG
  // edge across a gap the mesh does not bridge (e.g. between an elephant's trunk and
  // leg). Such pairs measure the graph's topology, not the path optimisation, so the
  // others are also scored apart.
  Errors dijkstra, energy, dijkstraClean, energyClean;
  int failed = 0, shortcuts = 0;
  for (const ExactPair& p : pairs)
  {
    const auto t1 = std::chrono::steady_clock::now();
    try
    {
      const GeodesicResult r = solver.solve(p.Source, p.Target);
      const double t = seconds(t1);
      // The initial path is the eSIG search inside solve(); its time is not split out
      // (BenchGraphGeodesics times the search alone).
      dijkstra.add(r.InitialLength, p.Distance, 0.0);
      energy.add(r.Length, p.Distance, t);
      if (verbose)
      {
        std::fprintf(stderr,
          "    %s %u-%u exact %.6g graph %+.3f %% energy %+.3f %% (%zu points, %.1f ms, largest gap %.3g radii)\n",
          name.c_str(), p.Source, p.Target, p.Distance, 100 * (r.InitialLength - p.Distance) / p.Distance,
          100 * (r.Length - p.Distance) / p.Distance, r.Path.size(), 1e3 * t, largestGap(r.Path));
      }
      if (r.InitialLength < 0.95 * p.Distance)
      {
        ++shortcuts;
      }
      else
      {
        dijkstraClean.add(r.InitialLength, p.Distance, 0.0);
        energyClean.add(r.Length, p.Distance, t);
      }
    }
    catch (const Error& e)
    {
      // E.g. a pair the eSIG splits into two components although the mesh joins them.
      std::fprintf(stderr, "  %s %u-%u: %s\n", name.c_str(), p.Source, p.Target, e.what());
      ++failed;
    }
  }
  std::ostringstream o;
  o << "\"" << name << "\": {\"setup_s\": " << setup << ", \"noise_level\": " << solver.noiseLevel()
    << ", \"noise_averaged\": " << (solver.noiseAveraged() ? "true" : "false") << ", \"pairs\": " << energy.Count << ", \"failed\": " << failed
    << ", \"dijkstra\": " << dijkstra.json() << ", \"energy_surfels\": " << energy.json()
    << ", \"dijkstra_over_energy_EG\": "
    << (energy.Sum2 > 0 ? std::sqrt(dijkstra.Sum2 / energy.Sum2) : std::numeric_limits<double>::infinity())
    << ", \"shortcut_pairs\": " << shortcuts << ", \"without_shortcuts\": {\"pairs\": " << energyClean.Count
    << ", \"dijkstra\": " << dijkstraClean.json() << ", \"energy_surfels\": " << energyClean.json() << "}}";
  std::fprintf(stderr, "  %s (noise level %.3g): Dijkstra EG %.3f %%, Energy EG %.3f %%\n", name.c_str(), solver.noiseLevel(),
    100 * std::sqrt(dijkstra.Sum2 / std::max(1, dijkstra.Count)), 100 * std::sqrt(energy.Sum2 / std::max(1, energy.Count)));
  return o.str();
}
} // namespace

int main(int argc, char* argv[])
{
  int first = 1;
  for (; first < argc && argv[first][0] == '-'; ++first)
  {
    const std::string a = argv[first];
    if (a == "--noise-threshold" && first + 1 < argc)
    {
      options.NoiseThreshold = std::atof(argv[++first]);
    }
    else if (a == "--flat-disks")
    {
      options.CurvedDisks = false;
    }
    else if (a == "--alpha" && first + 1 < argc)
    {
      options.Alpha = std::atof(argv[++first]);
    }
    else if (a == "--beta" && first + 1 < argc)
    {
      options.Beta = std::atof(argv[++first]);
    }
    else if (a == "--penalty-rounds" && first + 1 < argc)
    {
      options.PenaltyRounds = std::atoi(argv[++first]);
    }
    else if (a == "--penalty-growth" && first + 1 < argc)
    {
      options.PenaltyGrowth = std::atof(argv[++first]);
    }
    else if (a == "--verbose")
    {
      verbose = true;
    }
    else if (a == "--mesh-only")
    {
      meshOnly = true;
    }
    else
    {
      break;
    }
  }
  if (argc - first < 2 || (argc - first) % 2 != 0)
  {
    std::fprintf(stderr, "usage: %s [--alpha A] [--beta B] [--noise-threshold X] [--flat-disks] [--penalty-rounds N] [--penalty-growth G] [--mesh-only] [--verbose] MESH.off EXACT.tsv [MESH.off EXACT.tsv ...]\n",
      argv[0]);
    return 2;
  }
  std::vector<std::string> rows;
  for (int i = first; i + 1 < argc; i += 2)
  {
    const std::string meshFile = argv[i], exactFile = argv[i + 1];
    std::fprintf(stderr, "BenchRealMeshGeodesics: %s\n", meshFile.c_str());
    try
    {
      const SurfelSet mesh = readOff(meshFile);
      const std::vector<ExactPair> pairs = readExact(exactFile);
      for (const ExactPair& p : pairs)
      {
        if (p.Source >= mesh.size() || p.Target >= mesh.size())
        {
          throw Error(exactFile + " names vertex ids beyond the " + std::to_string(mesh.size()) +
            " vertices of " + meshFile + ": not its ground truth");
        }
      }
      Eigen::AlignedBox3d box;
      for (std::size_t k = 0; k < mesh.size(); ++k)
      {
        box.extend(Vec3(mesh.points[3 * k], mesh.points[3 * k + 1], mesh.points[3 * k + 2]));
      }
      SurfelSet cloud;
      cloud.points = mesh.points;
      std::ostringstream o;
      const std::string base = meshFile.substr(meshFile.find_last_of('/') + 1);
      o << "{\"mesh\": \"" << base << "\", \"vertices\": " << mesh.size() << ", \"faces\": " << mesh.faceCount()
        << ", \"bbox_diagonal\": " << box.diagonal().norm() << ",\n      " << scoreSet("mesh_surfels", surfelsFromMesh(mesh), pairs)
        << (meshOnly ? std::string() : ",\n      " + scoreSet("estimated_surfels", estimateSurfels(cloud.view()), pairs)) << "}";
      rows.push_back(o.str());
    }
    catch (const Error& e)
    {
      std::fprintf(stderr, "  skipped: %s\n", e.what());
      // Said in the JSON, not dropped: e.g. cow.off has duplicate vertices, which the eSIG rejects.
      std::string reason = e.what();
      std::replace(reason.begin(), reason.end(), '"', '\'');
      rows.push_back("{\"mesh\": \"" + meshFile.substr(meshFile.find_last_of('/') + 1) + "\", \"skipped\": \"" +
        reason + "\"}");
    }
  }
  std::printf("{\n  \"benchmark\": \"real_mesh_geodesics\",\n  \"ground_truth\": \"CGAL Surface_mesh_shortest_path "
              "(exact polyhedral geodesics)\",\n  \"notes\": \"EG = RMS of (g* - g) / g in percent over the pairs; "
              "mean_signed < 0: shorter than the polyhedral geodesic\",\n  \"meshes\": [\n");
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    std::printf("    %s%s\n", rows[i].c_str(), i + 1 < rows.size() ? "," : "");
  }
  std::printf("  ]\n}\n");
  return 0;
}
