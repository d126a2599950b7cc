// SPDX-License-Identifier: BSD-3-Clause
// Accurate geodesics on real triangle meshes (issue 3): surfels at the mesh vertices,
// or made by the feature-preserving surfelizer (issue 4), scored against CGAL's exact
// polyhedral geodesic distances.
//
//   ExactMeshGeodesics MESH.off > MESH.tsv          (built only when CGAL is found)
//   BenchRealMeshGeodesics [--noise-threshold X] [--flat-disks] [--split-triangles K] [--unit-sphere] MESH.off MESH.tsv [MESH2.off MESH2.tsv ...]
//   BenchRealMeshGeodesics --write-sphere-mesh LEVEL OUT.off
//
// Surfelized meshes (the workflow recommended to users: a mesh's vertices are a poor
// sampling of its surface), in two passes around the ground truth:
//   BenchRealMeshGeodesics --surfelize [--target-count N] --write-points P.tsv MESH.off MESH.tsv
//   ExactMeshGeodesics MESH.off --points P.tsv > S.tsv
//   BenchRealMeshGeodesics --surfelize [--target-count N] MESH.off S.tsv [...]
// The first pass surfelizes the mesh (Surfelizer defaults but --crease-angle, lattice
// spacing searched for N surfels, 100,000 by default; --target-count 0 keeps the
// surfelizer's default spacing, 2e-3 of the diagonal, whatever the count: at 30,000 the
// feature rows alone exceed the count on CGAL's bull and armadillo, whose 30-degree
// creases are most edges, and the lattice all but vanishes; at 100,000 bull's count is
// still under what its rows need, so the surfelizer widens e_max and r_max 2.5x, and its
// lattice spacing is 0.035 of the diagonal) and replaces each vertex pair of MESH.tsv by the
// surfels nearest to its two vertices; CGAL then measures the exact distance between
// those surfel centres located on the mesh; the second pass surfelizes again (the
// surfelizer is deterministic; the centres in S.tsv are checked against the surfels) and
// scores Dijkstra and Energy on those pairs.
//
// The flags set GeodesicOptions::NoiseThreshold and CurvedDisks = false (to compare
// with the defaults), and --alpha, --beta, --penalty-rounds, --penalty-growth, --tolerance
// and --max-iterations the options of those names; the JSON reports the noise level the
// solver measured. --verbose
// prints each pair's signed errors; --dump-paths FILE writes each pair's graph and Energy
// polylines (`source target graph|energy x y z ...`, one set of surfels per run: the last
// scored set's, with several meshes) to compare with ExactMeshGeodesics --paths.
//
// What limits Energy on the surfelized bull and armadillo, whose 30-degree creases are
// most edges (measured with --verbose, --dump-paths and ExactMeshGeodesics --paths,
// 100 pairs): not outliers in another homotopy class (armadillo: median Hausdorff
// distance to CGAL's path 1.8 mean radii, no correlation with the error), but the
// density of the path's points. A polyline through points on the surface cuts every
// crease it crosses: CGAL's own paths resampled at the Energy paths' spacing are short by
// 0.15 % on average (armadillo, spacing 0.3) and 0.11 %, up to 0.64 % (bull, 0.001), and
// the minimiser cuts deeper. Refining further (without the multi-resolution guard) makes
// the paths long instead, +0.7 to +2.2 % on three armadillo pairs (+1.2 to +1.6 % even
// projected onto the mesh), although CGAL's path lies on the disks (99 % of its samples
// within 4e-6 of a flat disk): the dense path settles on the disks reaching over the
// unpreserved edges, a local minimum. So the round at which the guard stops sets each
// pair's error (camel, one vertex pair: -0.02 % at 163 points, -2.44 % at 37 after a
// small change of the surfels); the curved disks add a bias (armadillo mean signed
// -0.08 %, flat +0.01 %, RMS 0.254 / 0.249; bull RMS 0.833 -> 0.740 flat).
//
// Those figures are at 100,000 surfels, where bull's surfelization is degraded (its
// rows need more, so e_max and r_max grow 2.5x and the lattice spacing is 17x the
// default; one of its -2.9 % pairs rides 2.7 mean radii off the mesh on those disks).
// At the surfelizer's default spacing (--target-count 0) and with flat disks
// (--flat-disks, the setting for surfels made from a mesh), RMS EG % Dijkstra / Energy
// (ratio), 100 pairs, crease 30: elephant (225,530 surfels) 1.480 / 0.0634 (23.3x),
// bunny00 (89,670) 0.912 / 0.0724 (12.6x), armadillo (359,401) 0.884 / 0.141 (6.3x),
// camel (233,110) 1.131 / 0.217 (5.2x), bull (312,311) 1.165 / 0.238 (4.9x); curved
// disks: 22.4x, 11.1x, 5.5x, 3.6x, 3.8x. Bull's worst pair (-1.85 %, 60 % of its mean
// square) leaves the mesh near its end (up to 0.66 mean radii off it) and stays 1.5 %
// short even projected onto the mesh: it crosses between parts the disks bridge. Its
// second worst (-0.74 %) is chords alone: projected onto the mesh it is +0.01 %.
// With --crease-angle 20 (more edges preserved, so fewer disks reach over an edge by
// more than e_max), same pairs, flat disks: elephant (233,676) 1.462 / 0.0690 (21.2x),
// bunny00 (93,355) 0.935 / 0.0778 (12.0x), armadillo (474,566) 0.967 / 0.0856 (11.3x),
// camel (258,852) 1.237 / 0.225 (5.5x), bull (349,852) 1.172 / 0.216 (5.4x). That
// setting was picked on these pairs; on 100 others (ExactMeshGeodesics --seed 2) bull
// held (1.254 / 0.239, 5.2x) but camel did not: one graph path 30 % short (the eSIG
// crossed a fold) and Energy paths 38 % and 15 % short gave 3.247 / 4.139.
// The eSIG's chord tilt test (SurfelGraph.h) and the solver's check for paths that
// leave the surface (GeodesicSolver.cpp) mend those: crease 20, flat disks, camel
// 1.244 / 0.212 (5.9x), bull 1.172 / 0.128 (9.2x; its worst pair left the surface,
// -1.74 % before, +0.05 % minimised in pieces), the others unchanged (no pair left the
// surface); new pairs: camel 1.215 / 0.112 (10.9x, 3 pairs left the surface), bull
// 1.254 / 0.239 (5.2x); crease 30: camel 1.131 / 0.215 (5.3x), bull 1.165 / 0.216
// (5.4x: its -1.85 % pair is flagged but the pieces still cut across, -1.54 %).
//
// What the polyhedral ground truth measures at a coarse mesh's vertices: disks at the
// vertices describe the smooth surface the vertices sample, not the polyhedron, and
// Energy finds that surface's geodesics, so its error against CGAL is the polyhedron's
// own error. Shown on the unit sphere of the synthetic tables: --write-sphere-mesh L
// OUT.off writes makeSphere(L) as a mesh, and --unit-sphere scores against the great
// circles too (100 pairs, curved disks; EG %; polyhedral truth against the sphere |
// Dijkstra / Energy against the truth (ratio) | Energy against the sphere):
//   level 2 (66 vertices):  1.98   | 1.44 / 2.21 (0.65x)   | 1.19
//   level 3 (258):          0.563  | 1.42 / 0.632 (2.3x)   | 0.162
//   level 4 (1,026):        0.148  | 1.43 / 0.151 (9.4x)   | 0.0047
//   level 5 (4,098):        0.0377 | 1.69 / 0.0376 (45x)   | 0.00022
// --split-triangles K scores the vertex surfels of the mesh with every triangle split
// into four K times: the same polyhedron, more densely sampled, with the old vertex ids
// (so MESH.tsv still applies). Level 3 split twice (4,098 vertices): 1.56 / 0.163
// (9.5x), and Energy is now 0.443 % off the sphere, i.e. on the polyhedron. CGAL's
// meshes, flat disks (ratio, vertex count): elephant 1.2x at its vertices, 2.7x split
// twice (44,460), 5.1x three times (177,852); camel 1.0x, 7.7x split twice (156,290);
// bull 0.98x, 2.3x twice (99,170), 4.3x three times (396,674); armadillo 1.25x, 2.0x
// once (104,002), 4.8x twice (416,002). Split-mesh vertices on an old edge get the mean
// normal of its two faces, so their disks cut the crease; the surfelizer's feature
// rows do not, which is why its sets do better at similar counts (below).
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
// per path one pair after another (each path's energy on "path_threads" threads, solve()'s
// default; "one_thread": on one), and ("batch") wall time per path when the pairs run as
// one batch on every core. Prints one JSON object; progress to stderr.
#include "GeodesicReruns.h"
#include "common/Error.h"
#include "geodesics/GeodesicSolver.h"
#include "common/Parallel.h"
#include "geodesics/PathEnergy.h"
#include "io/OffIO.h"
#include "common/KdTree.h"
#include "normals/EstimateSurfels.h"
#include "surfaces/AnalyticSurfaces.h"
#include "surfaces/MeshSurfels.h"
#include "surfelize/Surfelizer.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <tuple>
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
  // ExactMeshGeodesics --points also echoes the two points it located (else NaN).
  Vec3 SourcePoint = Vec3::Constant(std::nan("")), TargetPoint = Vec3::Constant(std::nan(""));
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
    double c[6];
    if (row >> c[0] >> c[1] >> c[2] >> c[3] >> c[4] >> c[5])
    {
      p.SourcePoint = Vec3(c[0], c[1], c[2]);
      p.TargetPoint = Vec3(c[3], c[4], c[5]);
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
std::string dumpPaths;   // --dump-paths FILE: each pair's graph and Energy polylines
bool surfelizeMode = false;          // --surfelize: surfels from the surfelizer instead of the vertices
std::size_t targetCount = 100000;    // --target-count
std::string writePoints;             // --write-points: the first pass of --surfelize
double creaseAngle = SurfelizeOptions().CreaseAngle; // --crease-angle (degrees)
int splitTimes = 0;                  // --split-triangles: vertex surfels of the split mesh
bool unitSphere = false;             // --unit-sphere: also score against great-circle distances

// Pass 1 of --surfelize: the surfels nearest to each vertex pair's two vertices, as
// `source target sx sy sz tx ty tz` for ExactMeshGeodesics --points.
// Returns how many pairs were left out because both vertices are nearest to one surfel.
std::size_t writeSurfelPairs(const SurfelSet& mesh, const SurfelSet& surfels, const std::vector<ExactPair>& pairs)
{
  std::FILE* out = std::fopen(writePoints.c_str(), "w");
  if (!out)
  {
    throw Error("cannot write " + writePoints);
  }
  const KdTree tree(surfels.points.data(), surfels.size());
  const double radius = meanRadius(surfels.view());
  double largestOffset = 0;
  int written = 0;
  std::size_t dropped = 0;
  std::fprintf(out, "source\ttarget\tsx\tsy\tsz\ttx\tty\ttz\n");
  for (const ExactPair& p : pairs)
  {
    std::uint32_t ends[2];
    for (int k = 0; k < 2; ++k)
    {
      const float* vertex = &mesh.points[3 * std::size_t(k == 0 ? p.Source : p.Target)];
      float d2;
      tree.knn(vertex, 1, &ends[k], &d2);
      largestOffset = std::max(largestOffset, std::sqrt(double(d2)) / radius);
    }
    if (ends[0] == ends[1])
    {
      ++dropped;
      continue;
    }
    const float* a = tree.point(ends[0]);
    const float* b = tree.point(ends[1]);
    // %.9g prints a float exactly, so pass 2 can compare the centres bit for bit.
    std::fprintf(out, "%u\t%u\t%.9g\t%.9g\t%.9g\t%.9g\t%.9g\t%.9g\n", ends[0], ends[1], a[0], a[1], a[2], b[0], b[1], b[2]);
    ++written;
  }
  std::fclose(out);
  std::fprintf(stderr, "  %d surfel pairs written to %s (vertex to nearest surfel centre: at most %.3g mean radii)\n",
    written, writePoints.c_str(), largestOffset);
  return dropped;
}

// --write-sphere-mesh: the unit sphere of the synthetic tables (makeSphere's subdivided
// octahedron) as an OFF mesh for ExactMeshGeodesics. Scored with --unit-sphere, it shows
// what the polyhedral ground truth itself is worth against the smooth surface its
// vertices sample.
void writeSphereMesh(int level, const std::string& path)
{
  const SurfelSet sphere = makeSphere(level);
  std::FILE* out = std::fopen(path.c_str(), "w");
  if (!out)
  {
    throw Error("cannot write " + path);
  }
  std::fprintf(out, "OFF\n%zu %zu 0\n", sphere.size(), sphere.faceCount());
  for (std::size_t i = 0; i < sphere.size(); ++i)
  {
    // %.9g prints a float exactly.
    std::fprintf(out, "%.9g %.9g %.9g\n", sphere.points[3 * i], sphere.points[3 * i + 1], sphere.points[3 * i + 2]);
  }
  for (std::size_t f = 0; f < sphere.faceCount(); ++f)
  {
    std::fprintf(out, "%lld", static_cast<long long>(sphere.faceOffsets[f + 1] - sphere.faceOffsets[f]));
    for (std::int64_t k = sphere.faceOffsets[f]; k < sphere.faceOffsets[f + 1]; ++k)
    {
      std::fprintf(out, " %lld", static_cast<long long>(sphere.faceIndices[k]));
    }
    std::fprintf(out, "\n");
  }
  if (std::fclose(out) != 0)
  {
    throw Error("cannot write " + path);
  }
}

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
  Errors truthOnSphere, dijkstraOnSphere, energyOnSphere; // --unit-sphere
  int failed = 0, shortcuts = 0, leftSurface = 0;
  benchtiming::Pairs solved; // for the reruns
  std::vector<double> serialLengths;
  std::FILE* dump = nullptr;
  if (!dumpPaths.empty() && !(dump = std::fopen(dumpPaths.c_str(), "w")))
  {
    throw Error("cannot write " + dumpPaths);
  }
  // `source target graph|energy x y z x y z ...`, one line per path.
  auto writePath = [&](const ExactPair& p, const char* kind, const std::vector<Vec3>& path) {
    std::fprintf(dump, "%u\t%u\t%s", p.Source, p.Target, kind);
    for (const Vec3& q : path)
    {
      std::fprintf(dump, "\t%.9g\t%.9g\t%.9g", q.x(), q.y(), q.z());
    }
    std::fprintf(dump, "\n");
  };
  for (const ExactPair& p : pairs)
  {
    const auto t1 = std::chrono::steady_clock::now();
    try
    {
      const GeodesicResult r = solver.solve(p.Source, p.Target);
      const double t = seconds(t1);
      solved.emplace_back(p.Source, p.Target);
      serialLengths.push_back(r.Length);
      // The initial path is the eSIG search inside solve(); its time is not split out
      // (BenchGraphGeodesics times the search alone).
      dijkstra.add(r.InitialLength, p.Distance, 0.0);
      energy.add(r.Length, p.Distance, t);
      leftSurface += r.LeftSurface;
      if (unitSphere)
      {
        const Vec3 a = Eigen::Map<const Eigen::Vector3f>(&surfels.points[3 * std::size_t(p.Source)]).cast<double>();
        const Vec3 b = Eigen::Map<const Eigen::Vector3f>(&surfels.points[3 * std::size_t(p.Target)]).cast<double>();
        const double arc = std::atan2(a.cross(b).norm(), a.dot(b)); // the radius is 1 (checked in main)
        truthOnSphere.add(p.Distance, arc, 0.0);
        dijkstraOnSphere.add(r.InitialLength, arc, 0.0);
        energyOnSphere.add(r.Length, arc, 0.0);
      }
      if (verbose)
      {
        std::fprintf(stderr,
          "    %s %u-%u exact %.6g graph %+.3f %% energy %+.3f %% (%zu points, %.1f ms, largest gap %.3g radii%s)\n",
          name.c_str(), p.Source, p.Target, p.Distance, 100 * (r.InitialLength - p.Distance) / p.Distance,
          100 * (r.Length - p.Distance) / p.Distance, r.Path.size(), 1e3 * t, largestGap(r.Path),
          r.LeftSurface ? ", left the surface" : "");
      }
      if (dump)
      {
        writePath(p, "graph", r.InitialPath);
        writePath(p, "energy", r.Path);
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
  if (dump)
  {
    std::fclose(dump);
  }
  // The same pairs one by one with each path on one thread (the loop above gives each
  // path all of solve()'s threads), and as one batch on every core.
  const unsigned threads = hardwareThreads();
  const benchtiming::Rerun oneThread = benchtiming::oneThreadRerun(surfels.view(), options, solved, serialLengths);
  const benchtiming::Rerun batch = benchtiming::batchRerun(surfels.view(), options, solved, serialLengths, threads);
  std::ostringstream ratio; // null when Energy is exact on every pair
  if (energy.Sum2 > 0)
  {
    ratio << std::sqrt(dijkstra.Sum2 / energy.Sum2);
  }
  else
  {
    ratio << "null";
  }
  std::ostringstream o;
  o << "\"" << name << "\": {\"setup_s\": " << setup << ", \"noise_level\": " << solver.noiseLevel()
    << ", \"noise_averaged\": " << (solver.noiseAveraged() ? "true" : "false") << ", \"pairs\": " << energy.Count << ", \"failed\": " << failed
    << ", \"dijkstra\": " << dijkstra.json() << ", \"energy_surfels\": " << energy.json()
    << ", \"path_threads\": " << solver.pathThreads() << benchtiming::rerunJson(oneThread, batch, threads)
    << ", \"dijkstra_over_energy_EG\": " << ratio.str()
    << ", \"left_surface_pairs\": " << leftSurface << ", \"shortcut_pairs\": " << shortcuts
    << ", \"without_shortcuts\": {\"pairs\": " << energyClean.Count
    << ", \"dijkstra\": " << dijkstraClean.json() << ", \"energy_surfels\": " << energyClean.json() << "}";
  if (unitSphere)
  {
    o << ", \"against_great_circles\": {\"polyhedral_truth\": " << truthOnSphere.json() << ", \"dijkstra\": "
      << dijkstraOnSphere.json() << ", \"energy_surfels\": " << energyOnSphere.json() << "}";
  }
  o << "}";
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
    else if (a == "--dump-paths" && first + 1 < argc)
    {
      dumpPaths = argv[++first];
    }
    else if (a == "--tolerance" && first + 1 < argc)
    {
      options.Tolerance = std::atof(argv[++first]);
    }
    else if (a == "--max-iterations" && first + 1 < argc)
    {
      options.MaxIterations = std::atoi(argv[++first]);
    }
    else if (a == "--verbose")
    {
      verbose = true;
    }
    else if (a == "--mesh-only")
    {
      meshOnly = true;
    }
    else if (a == "--surfelize")
    {
      surfelizeMode = true;
    }
    else if (a == "--target-count" && first + 1 < argc)
    {
      targetCount = std::size_t(std::max(0L, std::atol(argv[++first])));
    }
    else if (a == "--crease-angle" && first + 1 < argc)
    {
      creaseAngle = std::atof(argv[++first]);
    }
    else if (a == "--write-points" && first + 1 < argc)
    {
      writePoints = argv[++first];
    }
    else if (a == "--split-triangles" && first + 1 < argc)
    {
      splitTimes = std::max(0, std::atoi(argv[++first]));
    }
    else if (a == "--unit-sphere")
    {
      unitSphere = true;
    }
    else if (a == "--write-sphere-mesh" && first + 2 < argc)
    {
      const int level = std::atoi(argv[++first]);
      const std::string out = argv[++first];
      try
      {
        writeSphereMesh(level, out);
      }
      catch (const Error& e)
      {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
      }
      return 0;
    }
    else
    {
      break;
    }
  }
  // --split-triangles and --unit-sphere are about the vertex surfels, whose ids the pairs name.
  if (argc - first < 2 || (argc - first) % 2 != 0 || (!writePoints.empty() && (!surfelizeMode || argc - first != 2)) ||
    (surfelizeMode && (splitTimes > 0 || unitSphere)))
  {
    std::fprintf(stderr,
      "usage: %s [--alpha A] [--beta B] [--noise-threshold X] [--flat-disks] [--penalty-rounds N] [--penalty-growth G] "
      "[--tolerance T] [--max-iterations N] "
      "[--mesh-only] [--verbose] [--dump-paths FILE] [--split-triangles K] [--unit-sphere] MESH.off EXACT.tsv [MESH.off EXACT.tsv ...]\n"
      "       %s --write-sphere-mesh LEVEL OUT.off\n"
      "       %s --surfelize [--target-count N] [--crease-angle DEG] --write-points POINTS.tsv MESH.off EXACT.tsv\n"
      "       %s --surfelize [--target-count N] [--crease-angle DEG] [flags as above] MESH.off SURFEL_EXACT.tsv [...]\n",
      argv[0], argv[0], argv[0], argv[0]);
    return 2;
  }
  std::vector<std::string> rows;
  for (int i = first; i + 1 < argc; i += 2)
  {
    const std::string meshFile = argv[i], exactFile = argv[i + 1];
    std::fprintf(stderr, "BenchRealMeshGeodesics: %s\n", meshFile.c_str());
    try
    {
      const SurfelSet mesh = splitTriangles(readOff(meshFile), splitTimes);
      const std::vector<ExactPair> pairs = readExact(exactFile);
      for (std::size_t k = 0; unitSphere && k < 2 * pairs.size(); ++k)
      {
        // The pairs' vertices, which the split keeps (its midpoints are inside the sphere).
        const std::uint32_t v = k % 2 ? pairs[k / 2].Target : pairs[k / 2].Source;
        if (v >= mesh.size() || std::abs(Eigen::Map<const Eigen::Vector3f>(&mesh.points[3 * std::size_t(v)]).cast<double>().norm() - 1) > 1e-6)
        {
          throw Error("--unit-sphere: vertex " + std::to_string(v) + " is not on the unit sphere");
        }
      }
      Eigen::AlignedBox3d box;
      for (std::size_t k = 0; k < mesh.size(); ++k)
      {
        box.extend(Vec3(mesh.points[3 * k], mesh.points[3 * k + 1], mesh.points[3 * k + 2]));
      }
      const std::string base = meshFile.substr(meshFile.find_last_of('/') + 1);
      SurfelizeResult surfelized;
      if (surfelizeMode)
      {
        SurfelizeOptions so;
        so.UseTargetCount = targetCount > 0; // 0: the surfelizer's default spacing
        so.TargetCount = targetCount;
        so.CreaseAngle = creaseAngle;
        surfelized = surfelize(meshView(mesh), so);
        std::fprintf(stderr, "  surfelized: %zu surfels (%zu feature, %zu vertex, %zu lattice; %zu repeated centres dropped), "
          "lattice spacing %.3g of the diagonal, feature relaxation %.3g\n", surfelized.surfels.size(), surfelized.featureSurfels,
          surfelized.vertexSurfels, surfelized.latticeSurfels, surfelized.repeatedCentresDropped,
          surfelized.latticeSpacing / box.diagonal().norm(),
          surfelized.featureRelaxation);
      }
      const SurfelSet& set = surfelizeMode ? surfelized.surfels : mesh;
      const char* what = surfelizeMode && writePoints.empty() ? " surfels" : " vertices";
      for (const ExactPair& p : pairs)
      {
        if (p.Source >= set.size() || p.Target >= set.size())
        {
          throw Error(exactFile + " names ids beyond the " + std::to_string(set.size()) + what + " of " + meshFile +
            ": not its ground truth");
        }
      }
      if (surfelizeMode && !writePoints.empty())
      {
        const std::size_t dropped = writeSurfelPairs(mesh, surfelized.surfels, pairs);
        rows.push_back("{\"mesh\": \"" + base + "\", \"surfels\": " + std::to_string(set.size()) + ", \"points_file\": \"" +
          writePoints + "\", \"pairs_written\": " + std::to_string(pairs.size() - dropped) +
          ", \"pairs_on_one_surfel_dropped\": " + std::to_string(dropped) + "}");
        continue;
      }
      if (surfelizeMode)
      {
        // The ground truth must be for these very surfels (same surfelizer, same count).
        for (const ExactPair& p : pairs)
        {
          const Vec3 a(set.points[3 * p.Source], set.points[3 * p.Source + 1], set.points[3 * p.Source + 2]);
          const Vec3 b(set.points[3 * p.Target], set.points[3 * p.Target + 1], set.points[3 * p.Target + 2]);
          if (!((a - p.SourcePoint).norm() <= 1e-6 * box.diagonal().norm()) ||
            !((b - p.TargetPoint).norm() <= 1e-6 * box.diagonal().norm()))
          {
            throw Error(exactFile + ": pair " + std::to_string(p.Source) + "-" + std::to_string(p.Target) +
              " is not at these surfels' centres (made for another surfelization or target count?)");
          }
        }
        std::ostringstream o;
        o << "{\"mesh\": \"" << base << "\", \"vertices\": " << mesh.size() << ", \"faces\": " << mesh.faceCount()
          << ", \"bbox_diagonal\": " << box.diagonal().norm() << ", \"target_count\": " << targetCount << ", \"crease_angle_deg\": " << creaseAngle
          << ", \"surfels\": " << set.size() << ", \"repeated_centres_dropped\": " << surfelized.repeatedCentresDropped
          << ", \"lattice_spacing\": " << surfelized.latticeSpacing
          << ", \"feature_surfels\": " << surfelized.featureSurfels << ", \"vertex_surfels\": " << surfelized.vertexSurfels
          << ", \"mean_radius\": " << meanRadius(set.view()) << ",\n      " << scoreSet("surfelized", set, pairs) << "}";
        rows.push_back(o.str());
        continue;
      }
      SurfelSet cloud;
      cloud.points = mesh.points;
      std::ostringstream o;
      o << "{\"mesh\": \"" << base << "\", \"split_triangles\": " << splitTimes << ", \"vertices\": " << mesh.size() << ", \"faces\": " << mesh.faceCount()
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
