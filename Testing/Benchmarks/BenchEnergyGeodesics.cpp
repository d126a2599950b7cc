// SPDX-License-Identifier: BSD-3-Clause
// Accurate geodesics benchmark (issue 3): the thesis experiments of Tables 2.3-2.6 on
// generated surfaces with exact geodesics.
//
//   BenchEnergyGeodesics [--pairs N] [--mls-pairs M] [--quick] [--only TEXT] [--energy-only] [option flags]
//                        [--cgal-data DIR] [--verbose]
//
// For every row (surface, sampling, perturbation) N seeded random surfel pairs (default
// 100; --quick: fewer rows and 10 pairs, a smoke run) are solved by Energy on surfels,
// Energy on the MLS surface and Hofer-Pottmann (on the default sphere-fit MLS, and on the
// plane-fit MLS of the thesis' era as "hofer_pottmann_plane_mls"), all from the same eSIG
// initial path, and
// the initial path itself is scored as "Dijkstra"; Energy on MLS, 10-100x slower than the
// others, scores only the first M of the same pairs (default 20). Per method: RMS of
//   EG = |g* - g| / g                       (g the exact geodesic distance)
//   EP = max(d(P*, Pa), d(Pa, P*)) / g      (thesis eq. 2.9: d(A, B) the RMS distance of
//        the vertices of A to the polyline B; Pa the exact path sampled at 1001 points)
// in percent, the largest EG, the mean time per path and mean path vertex count. The
// thesis figures stand next to ours in each row. Then timing rows on ~134 K and ~1.3 M
// surfels (Energy on surfels only, fewer pairs).
//
// Pairs: uniform over the noise-free samples (never an outlier), in one eSIG component,
// at least 10 mean surfel radii apart (a neighbour pair's EP is its endpoints' noise
// offset over a tiny length: one such pair dominated a row's RMS), and away from the cut locus (sphere: less than 170 degrees apart; cylinder: less than
// 170 degrees around), where the geodesic is not unique and EP would compare against an
// arbitrary one of two paths. For noisy rows the exact geodesic joins the projections of
// the two noisy surfel centres onto the noise-free surface.
//
// With --cgal-data DIR (libcgal-demo's data, as scripts/fetch-cgal-data.sh unpacks it),
// three rows on a real file with a known answer: points_3/sphere_20k.xyz, 21,000 points of
// the unit sphere with Gaussian radial noise of about 0.04 (1.6 sample spacings; the
// radius has median 1.001, 1st and 99th percentiles 0.90 and 1.10), turned into surfels
// by estimateSurfels (the file's own normals are left aside). With the default
// NeighborCount 10 the noise swamps the PCA (normals 42 degrees off the radial line at
// the median, oriented no better than chance), and a row shows what that does;
// NeighborCount 120 gives 4 at the median, and NeighborCount 0 (chosen from the points,
// 80 here) 6. A fourth row is clean: points_3/
// sphere926.pwn, a latitude-longitude grid of the sphere of radius 10 (21 rings of 44
// points and the poles), at the default NeighborCount. The exact geodesic is the great-circle arc between the radial
// projections.
//
// --only keeps the rows whose name contains TEXT; --energy-only skips Energy-MLS and HP;
// --alpha, --beta, --distance-threshold, --curvature-threshold, --max-refinements,
// --noise-threshold, --denoise-bandwidth, --flat-disks, --penalty-rounds, --penalty-growth
// and --tolerance override the Energy-on-surfels
// defaults (GeodesicOptions) to explore them; --verbose prints every pair's g, EG and
// EP to stderr. Prints one JSON object on stdout; progress goes to stderr. Timings are wall-clock on
// this machine, one pair after another, each path's energy on "path_threads" threads
// (GeodesicSolver::solve's default); the timing rows add "one_thread" (each path on one
// thread) and "batch" (the pairs as one batch on every core).
#include "GeodesicReruns.h"
#include "common/Parallel.h"
#include "geodesics/GeodesicSolver.h"
#include "geodesics/Polyline.h"
#include "graph/ShortestPaths.h"
#include "graph/SurfelGraph.h"
#include "io/PwnIO.h"
#include "normals/EstimateSurfels.h"
#include "surfaces/AnalyticSurfaces.h"

#include "common/Error.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace surfelkit;
using Vec3 = Eigen::Vector3d;

namespace
{
double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double pointSegmentDistance2(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

// RMS distance of the vertices of `from` to the polyline `to`. Brute force over the
// segments: paths have at most a few thousand vertices, and this is only the scoring.
double rmsToPolyline(const std::vector<Vec3>& from, const std::vector<Vec3>& to)
{
  double sum = 0;
  for (const Vec3& p : from)
  {
    double best = to.size() == 1 ? (p - to[0]).squaredNorm() : std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < to.size(); ++i)
    {
      best = std::min(best, pointSegmentDistance2(p, to[i], to[i + 1]));
    }
    sum += best;
  }
  return std::sqrt(sum / double(from.size()));
}


enum class Kind
{
  Sphere,
  Plane,
  Cylinder,
  SphereScan // a point file of a sphere about the origin (Row::Radius), surfels by estimateSurfels
};

// Published numbers of a row (negative: not in the thesis).
struct Thesis
{
  double EnergyEG = -1, EnergyEP = -1, HpEG = -1, HpEP = -1, DijkstraEG = -1, DijkstraEP = -1;
  double EnergySeconds = -1, HpSeconds = -1, DijkstraSeconds = -1;
};

struct Row
{
  std::string Name;
  std::string Table;
  Kind Surface;
  int A = 0, B = 0; // sphere: level; plane: nx, ny; cylinder: around, along; scan: NeighborCount
  std::string File; // scan: the point file
  double Radius = 1; // scan: of the sphere it samples, centred at the origin
  SurfacePerturbation Perturb;
  Thesis Published;
  int Pairs = 0;
  int MlsPairs = 0; // Energy on MLS is 10-100x slower: it scores the first MlsPairs pairs only
  bool AllMethods = true;
  std::string Note; // what the row's thesis_* figures are of, where the row only stands in for it
};

struct Scene
{
  SurfelSet Surfels;
  std::size_t Samples = 0; // noise-free sample count (outliers come after)
  std::function<ExactGeodesic(const Vec3&, const Vec3&)> Exact;
  std::function<bool(const Vec3&, const Vec3&)> Ambiguous;
};

constexpr double CylinderDiameter = 30.0, CylinderHeight = 30.0;

Scene makeScene(const Row& r)
{
  Scene s;
  const double cutLocus = std::cos(170.0 * M_PI / 180.0);
  // Spheres about the origin: pairs nearly antipodal have no unique geodesic.
  const auto nearAntipodal = [cutLocus](const Vec3& a, const Vec3& b) {
    return a.normalized().dot(b.normalized()) < cutLocus;
  };
  switch (r.Surface)
  {
    case Kind::Sphere:
      s.Surfels = makeSphere(r.A, 1.0, r.Perturb);
      s.Samples = 4 * (std::size_t(1) << (2 * r.A)) + 2;
      s.Exact = [](const Vec3& a, const Vec3& b) { return sphereGeodesic(a, b, 1.0); };
      s.Ambiguous = nearAntipodal;
      break;
    case Kind::Plane:
      s.Surfels = makePlane(r.A, r.B, 1.0, r.Perturb);
      s.Samples = std::size_t(r.A) * r.B;
      // Noise moves centres off z = 0: the exact path joins their projections.
      s.Exact = [](const Vec3& a, const Vec3& b) {
        return planeGeodesic(Vec3(a.x(), a.y(), 0), Vec3(b.x(), b.y(), 0));
      };
      s.Ambiguous = [](const Vec3&, const Vec3&) { return false; };
      break;
    case Kind::Cylinder:
      s.Surfels = makeCylinder(r.A, r.B, CylinderDiameter, CylinderHeight, r.Perturb);
      s.Samples = std::size_t(r.A) * r.B;
      s.Exact = [](const Vec3& a, const Vec3& b) { return cylinderGeodesic(a, b, 0.5 * CylinderDiameter); };
      s.Ambiguous = [cutLocus](const Vec3& a, const Vec3& b) {
        const Eigen::Vector2d u = a.head<2>().normalized(), v = b.head<2>().normalized();
        return u.dot(v) < cutLocus;
      };
      break;
    case Kind::SphereScan:
    {
      EstimateSurfelsOptions estimate;
      estimate.NeighborCount = r.A;
      s.Surfels = estimateSurfels(readPwn(r.File).view(), estimate);
      s.Samples = s.Surfels.size();
      s.Exact = [radius = r.Radius](const Vec3& a, const Vec3& b) { return sphereGeodesic(a, b, radius); };
      s.Ambiguous = nearAntipodal;
      break;
    }
  }
  return s;
}

Vec3 point(const SurfelSet& s, std::size_t i)
{
  return Vec3(s.points[3 * i], s.points[3 * i + 1], s.points[3 * i + 2]);
}

struct Score
{
  std::vector<double> EG, EP, Seconds, Vertices, Iterations; // EG signed: (g* - g) / g
  int Converged = 0;
  int LeftSurface = 0; // paths the solver minimised again in pieces (GeodesicResult::LeftSurface)
  int Failed = 0;
  double SetupSeconds = 0;
  unsigned PathThreads = 0; // the threads one path's energy is evaluated on (GeodesicSolver::solve)
  // Timing rows: the same pairs one by one on one thread and as one batch on every core.
  bool Rerun = false;
  benchtiming::Rerun OneThread, Batch;
  unsigned BatchThreads = 0;
  double NoiseLevel = 0; // measured by the solver (Energy on surfels)
  bool NoiseAveraged = false;

  void add(double eg, double ep, double seconds, std::size_t vertices, int iterations, bool converged)
  {
    EG.push_back(eg);
    EP.push_back(ep);
    Seconds.push_back(seconds);
    Vertices.push_back(double(vertices));
    Iterations.push_back(iterations);
    Converged += converged ? 1 : 0;
  }

  static double rms(const std::vector<double>& v)
  {
    double s = 0;
    for (double x : v)
    {
      s += x * x;
    }
    return v.empty() ? 0 : std::sqrt(s / double(v.size()));
  }
  static double maxAbs(const std::vector<double>& v)
  {
    double m = 0;
    for (double x : v)
    {
      m = std::max(m, std::abs(x));
    }
    return m;
  }
  static double mean(const std::vector<double>& v)
  {
    double s = 0;
    for (double x : v)
    {
      s += x;
    }
    return v.empty() ? 0 : s / double(v.size());
  }

  std::string json(double thesisEG, double thesisEP, double thesisSeconds, bool iterative) const
  {
    std::ostringstream o;
    o.precision(4);
    o << "{\"pairs\": " << EG.size() << ", \"EG_percent\": " << 100 * rms(EG) << ", \"EP_percent\": " << 100 * rms(EP)
      << ", \"max_EG_percent\": " << 100 * maxAbs(EG) << ", \"mean_signed_EG_percent\": " << 100 * mean(EG)
      << ", \"ms_per_path\": " << 1e3 * mean(Seconds) << ", \"mean_vertices\": " << mean(Vertices);
    if (PathThreads > 0)
    {
      o << ", \"path_threads\": " << PathThreads;
    }
    if (iterative)
    {
      o << ", \"mean_iterations\": " << mean(Iterations) << ", \"converged\": " << Converged
        << ", \"left_surface\": " << LeftSurface << ", \"setup_s\": " << SetupSeconds;
      if (NoiseLevel > 0)
      {
        o << ", \"noise_level\": " << NoiseLevel << ", \"noise_averaged\": " << (NoiseAveraged ? "true" : "false");
      }
    }
    if (Rerun)
    {
      o << benchtiming::rerunJson(OneThread, Batch, BatchThreads);
    }
    if (Failed > 0)
    {
      o << ", \"failed\": " << Failed;
    }
    if (thesisEG >= 0)
    {
      o << ", \"thesis_EG_percent\": " << thesisEG;
    }
    if (thesisEP >= 0)
    {
      o << ", \"thesis_EP_percent\": " << thesisEP;
    }
    if (thesisSeconds >= 0)
    {
      o << ", \"thesis_s_per_path\": " << thesisSeconds;
    }
    o << "}";
    return o.str();
  }
};

bool verbose = false;
bool energyOnly = false; // --energy-only: skip Energy-MLS and HP (fast iteration on Energy on surfels)
// Energy-on-surfels options; the command line can override the defaults to explore them.
GeodesicOptions energyOptions;

std::string runRow(const Row& row)
{
  std::fprintf(stderr, "BenchEnergyGeodesics: %s ...\n", row.Name.c_str());
  const Scene scene = makeScene(row);
  const SurfelView view = scene.Surfels.view();

  // The solvers build this same default eSIG inside; this copy picks pairs in one
  // component and times the bare Dijkstra (bidirectional A*) path.
  const SurfelGraph graph = SurfelGraph::build(view);
  PointToPointSearch search(graph);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, scene.Samples - 1);
  double meanRadius = 0;
  for (std::size_t i = 0; i < scene.Samples; ++i)
  {
    meanRadius += scene.Surfels.radii[i] / double(scene.Samples);
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (int attempts = 0; int(pairs.size()) < row.Pairs && attempts < 1000 * row.Pairs; ++attempts)
  {
    const auto a = std::uint32_t(pick(rng)), b = std::uint32_t(pick(rng));
    if (a == b || graph.componentOfInternal(graph.internalId(a)) != graph.componentOfInternal(graph.internalId(b)) ||
      scene.Ambiguous(point(scene.Surfels, a), point(scene.Surfels, b)) ||
      scene.Exact(point(scene.Surfels, a), point(scene.Surfels, b)).length < 10.0 * meanRadius)
    {
      continue;
    }
    pairs.emplace_back(a, b);
  }

  struct Method
  {
    const char* Name;
    GeodesicOptions Options;
    Score Result;
    std::size_t Pairs;
  };
  std::vector<Method> methods;
  {
    GeodesicOptions energy = energyOptions;
    methods.push_back({ "energy_surfels", energy, {}, pairs.size() });
    if (row.AllMethods && !energyOnly)
    {
      GeodesicOptions mls;
      mls.Surface = SurfaceModel::MLS;
      methods.push_back({ "energy_mls", mls, {}, std::min(pairs.size(), std::size_t(row.MlsPairs)) });
      GeodesicOptions hp;
      hp.Method = GeodesicMethod::HoferPottmann;
      methods.push_back({ "hofer_pottmann", hp, {}, pairs.size() });
      // The thesis' HP ran on a plane-fit MLS; the same baseline on that operator.
      GeodesicOptions hpPlane = hp;
      hpPlane.Mls.Fit = MlsFit::Plane;
      methods.push_back({ "hofer_pottmann_plane_mls", hpPlane, {}, pairs.size() });
    }
  }

  std::vector<ExactGeodesic> exact;
  for (auto [a, b] : pairs)
  {
    exact.push_back(scene.Exact(point(scene.Surfels, a), point(scene.Surfels, b)));
  }

  Score dijkstra;
  for (std::size_t k = 0; k < pairs.size(); ++k)
  {
    const double t0 = now();
    const GraphPath p = search.find(pairs[k].first, pairs[k].second);
    const double t = now() - t0;
    std::vector<Vec3> path;
    for (auto id : p.Vertices)
    {
      path.push_back(point(scene.Surfels, id));
    }
    const double g = exact[k].length;
    dijkstra.add((polylineLength(path) - g) / g,
      std::max(rmsToPolyline(path, exact[k].path), rmsToPolyline(exact[k].path, path)) / g, t, path.size(), 0, true);
  }

  for (Method& m : methods)
  {
    const double t0 = now();
    GeodesicSolver solver(view, m.Options);
    m.Result.SetupSeconds = now() - t0;
    m.Result.PathThreads = m.Options.Method == GeodesicMethod::Energy ? solver.pathThreads() : 0;
    m.Result.NoiseLevel = solver.noiseLevel();
    m.Result.NoiseAveraged = solver.noiseAveraged();
    std::vector<double> lengths;
    for (std::size_t k = 0; k < m.Pairs; ++k)
    {
      const double t1 = now();
      GeodesicResult r;
      try
      {
        r = solver.solve(pairs[k].first, pairs[k].second);
      }
      catch (const Error& e)
      {
        // Counted, not hidden: a failed pair is reported in the row.
        std::fprintf(stderr, "  %s pair %zu: %s\n", m.Name, k, e.what());
        ++m.Result.Failed;
        continue;
      }
      const double t = now() - t1;
      lengths.push_back(r.Length);
      const double g = exact[k].length;
      m.Result.add((r.Length - g) / g,
        std::max(rmsToPolyline(r.Path, exact[k].path), rmsToPolyline(exact[k].path, r.Path)) / g, t, r.Path.size(),
        r.Iterations, r.Converged);
      m.Result.LeftSurface += r.LeftSurface;
      if (verbose)
      {
        std::fprintf(stderr, "  %s pair %zu (%u, %u): g %.6g, EG %.4g %%, EP %.4g %%, initial EG %.4g %%, %zu vertices\n",
          m.Name, k, pairs[k].first, pairs[k].second, g, 100 * m.Result.EG.back(), 100 * m.Result.EP.back(),
          100 * dijkstra.EG[k], r.Path.size());
      }
    }
    std::fprintf(stderr, "  %s: EG %.4f %%, %.2f ms/path\n", m.Name, 100 * Score::rms(m.Result.EG),
      1e3 * Score::mean(m.Result.Seconds));
    if (row.Table == "2.3" && m.Result.Failed == 0)
    {
      // Table 2.3 rows: also one by one on one thread, and as one batch on every core,
      // as Energy Geodesic runs a batch.
      const benchtiming::Pairs timed(pairs.begin(), pairs.begin() + m.Pairs);
      m.Result.Rerun = true;
      m.Result.BatchThreads = hardwareThreads();
      m.Result.Batch = benchtiming::batchRerun(view, m.Options, timed, lengths, m.Result.BatchThreads);
      m.Result.OneThread = benchtiming::oneThreadRerun(view, m.Options, timed, lengths);
      std::fprintf(stderr, "  %s as one batch on %u threads: %.2f ms/path\n", m.Name, m.Result.BatchThreads,
        1e3 * m.Result.Batch.SecondsPerPath);
      std::fprintf(stderr, "  %s one by one on 1 thread: %.2f ms/path\n", m.Name, 1e3 * m.Result.OneThread.SecondsPerPath);
    }
  }

  const Thesis& th = row.Published;
  std::ostringstream o;
  o << "{\"name\": \"" << row.Name << "\", \"table\": \"" << row.Table << "\", \"surfels\": " << view.count
    << ", \"noise_percent\": " << row.Perturb.NoiseLevel << ", \"normal_jitter_deg\": " << row.Perturb.NormalJitter
    << ", \"outlier_fraction\": " << row.Perturb.OutlierFraction << ", \"pairs\": " << pairs.size()
    << ", \"eSIG_edges_per_surfel\": " << double(graph.edgeCount()) / view.count;
  if (!row.Note.empty())
  {
    o << ", \"note\": \"" << row.Note << "\"";
  }
  for (const Method& m : methods)
  {
    // The thesis' HP ran on a plane-fit MLS: its figures go beside that baseline only, not
    // beside HP on this project's sphere-fit operator.
    const bool hp = m.Options.Method == GeodesicMethod::HoferPottmann && m.Options.Mls.Fit == MlsFit::Plane;
    const bool surfels = m.Options.Method == GeodesicMethod::Energy && m.Options.Surface == SurfaceModel::Surfels;
    // The thesis has Energy figures for surfels only; its MLS variant has no table.
    o << ",\n      \"" << m.Name << "\": "
      << m.Result.json(hp ? th.HpEG : surfels ? th.EnergyEG : -1, hp ? th.HpEP : surfels ? th.EnergyEP : -1,
           hp ? th.HpSeconds : surfels ? th.EnergySeconds : -1, true);
  }
  o << ",\n      \"dijkstra\": " << dijkstra.json(th.DijkstraEG, th.DijkstraEP, th.DijkstraSeconds, false) << "}";
  return o.str();
}
} // namespace

int main(int argc, char* argv[])
{
  auto number = [&](int& i) { return std::atof(argv[++i]); };
  int pairs = 100, mlsPairs = 20;
  std::string only;
  bool quick = false, pairsGiven = false;
  std::string cgalData;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--pairs" && i + 1 < argc)
    {
      pairs = std::max(1, std::atoi(argv[++i]));
      pairsGiven = true;
    }
    else if (a == "--mls-pairs" && i + 1 < argc)
    {
      mlsPairs = std::max(0, std::atoi(argv[++i]));
    }
    else if (a == "--only" && i + 1 < argc)
    {
      only = argv[++i];
    }
    else if (a == "--alpha" && i + 1 < argc)
    {
      energyOptions.Alpha = number(i);
    }
    else if (a == "--beta" && i + 1 < argc)
    {
      energyOptions.Beta = number(i);
    }
    else if (a == "--distance-threshold" && i + 1 < argc)
    {
      energyOptions.DistanceThreshold = number(i);
    }
    else if (a == "--curvature-threshold" && i + 1 < argc)
    {
      energyOptions.CurvatureThreshold = number(i);
    }
    else if (a == "--max-refinements" && i + 1 < argc)
    {
      energyOptions.MaxRefinements = int(number(i));
    }
    else if (a == "--noise-threshold" && i + 1 < argc)
    {
      energyOptions.NoiseThreshold = number(i);
    }
    else if (a == "--denoise-bandwidth" && i + 1 < argc)
    {
      energyOptions.DenoiseBandwidth = number(i);
    }
    else if (a == "--flat-disks")
    {
      energyOptions.CurvedDisks = false;
    }
    else if (a == "--penalty-rounds" && i + 1 < argc)
    {
      energyOptions.PenaltyRounds = int(number(i));
    }
    else if (a == "--penalty-growth" && i + 1 < argc)
    {
      energyOptions.PenaltyGrowth = number(i);
    }
    else if (a == "--tolerance" && i + 1 < argc)
    {
      energyOptions.Tolerance = number(i);
    }
    else if (a == "--energy-only")
    {
      energyOnly = true;
    }
    else if (a == "--cgal-data" && i + 1 < argc)
    {
      cgalData = argv[++i];
    }
    else if (a == "--verbose")
    {
      verbose = true;
    }
    else if (a == "--quick")
    {
      quick = true;
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--pairs N] [--mls-pairs M] [--quick] [--only TEXT] [--energy-only] [--alpha A] [--beta B] "
        "[--distance-threshold K] [--curvature-threshold DEG] [--max-refinements N] [--noise-threshold X] "
        "[--denoise-bandwidth F] [--flat-disks] [--penalty-rounds N] [--penalty-growth G] [--tolerance T] "
        "[--cgal-data DIR] [--verbose]\n",
        argv[0]);
      return 2;
    }
  }
  if (quick && !pairsGiven)
  {
    pairs = 10;
  }

  SurfacePerturbation noise50, noise100, outliers;
  noise50.NoiseLevel = 50;
  noise50.NormalJitter = 10;
  noise50.Seed = 1;
  noise100 = noise50;
  noise100.NoiseLevel = 100;
  // The thesis adds outliers (200 % noise) to 100 %-noise models without a count; we use 1 %.
  outliers = noise100;
  outliers.OutlierFraction = 0.01;

  auto sphere = [](int level, const Thesis& t, const SurfacePerturbation& p = {}, const char* table = "2.5") {
    Row r;
    r.Surface = Kind::Sphere;
    r.A = level;
    r.Perturb = p;
    r.Published = t;
    r.Table = table;
    r.Name = "sphere level " + std::to_string(level);
    return r;
  };
  auto plane = [](const Thesis& t, const SurfacePerturbation& p = {}, const char* table = "2.4") {
    Row r;
    r.Surface = Kind::Plane;
    r.A = r.B = 100;
    r.Perturb = p;
    r.Published = t;
    r.Table = table;
    r.Name = "plane 100x100";
    return r;
  };
  auto cylinder = [](const Thesis& t, const SurfacePerturbation& p = {}, const char* table = "2.4") {
    Row r;
    r.Surface = Kind::Cylinder;
    r.A = 201;
    r.B = 60;
    r.Perturb = p;
    r.Published = t;
    r.Table = table;
    r.Name = "cylinder 201x60 (30 m x 30 m)";
    return r;
  };
  auto withNoise = [](Row r, const char* what) {
    r.Name += std::string(", ") + what;
    return r;
  };

  // Thesis figures: Tables 2.4 (sphere 65,544, plane, cylinder: ours, HP, Dijkstra),
  // 2.5 (sphere levels: ours and Dijkstra), 2.6 (noise: ours and HP), 2.3 (seconds).
  std::vector<Row> rows;
  Thesis s3{ 0.873, 0.509, -1, -1, 1.163, 2.024 };
  Thesis s4{ 0.102, 0.322, -1, -1, 1.282, 1.310 };
  Thesis s5{ 0.081, 0.054, -1, -1, 1.530, 0.928 };
  Thesis s6{ 0.032, 0.052, -1, -1, 1.673, 0.720 };
  Thesis s7{ 0.023, 0.031, 0.040, 0.010, 1.661, 0.534 };
  Thesis pl{ 1.6e-5, 5.6e-4, 2.7e-5, 2.7e-7, 6.00, 1.07 };
  Thesis cy{ 7.3e-3, 1.6e-3, 0.46, 0.090, 6.12, 1.00 };
  Thesis s7n50{ 0.36, 0.27, 8.50, 0.10 };
  s7n50.EnergySeconds = 3.44;
  s7n50.HpSeconds = 1.83;
  s7n50.DijkstraSeconds = 0.190;
  Thesis s7n100{ 0.88, 0.31, 22.28, 0.15 };
  Thesis pln50{ 0.019, 0.097, 0.12, 0.24 };
  pln50.EnergySeconds = 0.68;
  pln50.HpSeconds = 1.21;
  pln50.DijkstraSeconds = 0.038;
  Thesis pln100{ 0.023, 0.11, 0.49, 0.48 };
  Thesis cyn50{ 0.69, 0.46, 2.50, 0.94 };
  cyn50.EnergySeconds = 7.11;
  cyn50.HpSeconds = 2.05;
  cyn50.DijkstraSeconds = 0.052;
  Thesis cyn100{ 1.04, 0.71, 16.38, 3.70 };
  Thesis none;

  if (quick)
  {
    rows.push_back(sphere(3, s3));
    rows.push_back(sphere(5, s5));
    rows.push_back(plane(pl));
    rows.push_back(cylinder(cy));
    rows.push_back(withNoise(sphere(5, none, noise100, "2.6"), "100 % noise (level 5, not the thesis' 7)"));
  }
  else
  {
    rows.push_back(sphere(3, s3));
    rows.push_back(sphere(4, s4));
    rows.push_back(sphere(5, s5));
    rows.push_back(sphere(6, s6));
    rows.push_back(sphere(7, s7, {}, "2.4, 2.5"));
    rows.push_back(plane(pl));
    rows.push_back(cylinder(cy));
    rows.push_back(withNoise(sphere(7, s7n50, noise50, "2.6, 2.3"), "50 % noise"));
    rows.push_back(withNoise(sphere(7, s7n100, noise100, "2.6"), "100 % noise"));
    rows.push_back(withNoise(plane(pln50, noise50, "2.6, 2.3"), "50 % noise"));
    rows.push_back(withNoise(plane(pln100, noise100, "2.6"), "100 % noise"));
    rows.push_back(withNoise(cylinder(cyn50, noise50, "2.6, 2.3"), "50 % noise"));
    rows.push_back(withNoise(cylinder(cyn100, noise100, "2.6"), "100 % noise"));
    rows.push_back(withNoise(sphere(7, none, outliers, "2.6 (Fig. 2.11)"), "100 % noise + 1 % outliers"));
    rows.push_back(withNoise(plane(none, outliers, "2.6 (Fig. 2.11)"), "100 % noise + 1 % outliers"));
    rows.push_back(withNoise(cylinder(none, outliers, "2.6 (Fig. 2.11)"), "100 % noise + 1 % outliers"));
  }
  if (!cgalData.empty())
  {
    for (int neighbours : { 120, 10, 0 })
    {
      Row scan;
      scan.Surface = Kind::SphereScan;
      scan.A = neighbours;
      scan.File = cgalData + "/points_3/sphere_20k.xyz";
      scan.Table = "real data (libcgal-demo)";
      scan.Name = "sphere_20k.xyz (Gaussian noise), NeighborCount " +
        (neighbours ? std::to_string(neighbours) : std::string("0 (chosen from the points)"));
      // The default neighbourhood's failure is shown for the Energy model and Dijkstra
      // only: Energy on MLS takes ~14 s per path on those surfels.
      scan.AllMethods = neighbours != 10;
      rows.push_back(scan);
    }
    Row clean;
    clean.Surface = Kind::SphereScan;
    clean.A = 10;
    clean.Radius = 10;
    clean.File = cgalData + "/points_3/sphere926.pwn";
    clean.Table = "real data (libcgal-demo)";
    clean.Name = "sphere926.pwn (clean latitude-longitude grid), NeighborCount 10";
    rows.push_back(clean);
  }
  for (Row& r : rows)
  {
    r.Pairs = pairs;
    r.MlsPairs = std::min(pairs, mlsPairs);
  }

  // Table 2.3 scale: Energy on surfels only, fewer pairs. The thesis' models there are
  // scans (Igea 134,345; Dragon 1,279,519); planes of the same size and noisy spheres of
  // similar size stand in for them.
  std::vector<Row> timing;
  {
    Row igea;
    igea.Surface = Kind::Plane;
    igea.A = igea.B = 367;
    igea.Name = "plane 367x367 (Igea-sized)";
    igea.Table = "2.3";
    igea.Published.EnergySeconds = 19.37;
    igea.Published.HpSeconds = 6.67;
    igea.Published.DijkstraSeconds = 0.129;
    igea.AllMethods = false;
    igea.Pairs = quick ? 3 : std::max(1, pairs / 5);
    igea.Note = "a flat plane, the easy case (no refinement round fires); thesis_s_per_path is of its Igea scan";
    timing.push_back(igea);
    if (!quick)
    {
      Row dragon = igea;
      dragon.A = dragon.B = 1140;
      dragon.Name = "plane 1140x1140 (Dragon-sized)";
      dragon.Published.EnergySeconds = 35.44;
      dragon.Published.HpSeconds = 19.13;
      dragon.Published.DijkstraSeconds = 0.218;
      dragon.Pairs = std::max(1, pairs / 10);
      dragon.Note = "a flat plane, the easy case (no refinement round fires); thesis_s_per_path is of its Dragon scan";
      timing.push_back(dragon);
    }
    // Planes are the easy case (no refinement round fires): curved, noisy spheres of the
    // same scale show the cost where the path must bend and noise must be smoothed.
    Row curved = igea;
    curved.Surface = Kind::Sphere;
    curved.A = 8;
    curved.Perturb.NoiseLevel = 100;
    curved.Perturb.NormalJitter = 10;
    curved.Perturb.Seed = 11;
    curved.Name = "sphere level 8 (262,146), 100 % noise: curved stand-in for Igea";
    curved.Note = "thesis_s_per_path is of its Igea scan (134,345 surfels)";
    timing.push_back(curved);
    if (!quick)
    {
      Row curvedLarge = curved;
      curvedLarge.A = 9;
      curvedLarge.Name = "sphere level 9 (1,048,578), 100 % noise: curved stand-in for Dragon";
      curvedLarge.Published = timing[1].Published;
      curvedLarge.Note = "thesis_s_per_path is of its Dragon scan (1,279,519 surfels)";
      curvedLarge.Pairs = std::max(1, pairs / 10);
      timing.push_back(curvedLarge);
    }
  }

  std::vector<std::string> out, outTiming;
  for (const Row& r : rows)
  {
    if (r.Name.find(only) != std::string::npos)
    {
      out.push_back(runRow(r));
    }
  }
  for (const Row& r : timing)
  {
    if (r.Name.find(only) != std::string::npos)
    {
      outTiming.push_back(runRow(r));
    }
  }

  std::printf("{\n  \"benchmark\": \"energy_geodesics\",\n  \"pairs\": %d,\n  \"quick\": %s,\n", pairs,
    quick ? "true" : "false");
  std::printf("  \"notes\": \"EG, EP: RMS over the pairs in percent (EP = thesis eq. 2.9); thesis_* are the "
              "published figures of the same row; the thesis sphere 65,544 is our level 7 (65,538); pairs at least 10 mean radii apart, off the cut locus; energy_mls scores the first --mls-pairs pairs.\",\n");
  std::printf("  \"accuracy\": [\n");
  for (std::size_t i = 0; i < out.size(); ++i)
  {
    std::printf("    %s%s\n", out[i].c_str(), i + 1 < out.size() ? "," : "");
  }
  std::printf("  ],\n  \"timing\": [\n");
  for (std::size_t i = 0; i < outTiming.size(); ++i)
  {
    std::printf("    %s%s\n", outTiming[i].c_str(), i + 1 < outTiming.size() ? "," : "");
  }
  std::printf("  ]\n}\n");
  return 0;
}
